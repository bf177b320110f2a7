// tests/world/support.h: helpers shared by the world tests.
#pragma once
#include <cmath>
#include <vector>

#include "world/world.h"

namespace categorize::world::test {

constexpr double kPi = 3.14159265358979323846;

// Default parameters with every sensor noise and error switched off and a fixed start pose.
inline WorldParams quiet_params(double x = 0.5, double y = 0.5, double heading = 0) {
  WorldParams p = default_world_params();
  p.ir_noise_sd = 0;
  p.ambient_noise_sd = 0;
  p.pixel_noise_sd = 0;
  p.conductivity_error_prob = 0;
  p.start_random = false;
  p.start_x = x;
  p.start_y = y;
  p.start_heading = heading;
  return p;
}

// One object kind with `count` objects (defaults: 1.5 x 2 cm, 3 g).
inline ObjectKind kind(std::string name, int count, double diameter = 0.015, double mass = 0.003,
                       std::string surface = "plain", double texture = 0, bool conductive = false) {
  return make_kind(std::move(name), count, diameter, mass, std::move(surface), texture, conductive);
}

inline robot::Command drive(double left, double right, double arm = 128, double gripper = 0) {
  robot::Command c;
  c.wheel_speed = {left, right};
  c.arm = arm;
  c.gripper = gripper;
  return c;
}

inline void run(World& w, const robot::Command& c, int steps) {
  for (int i = 0; i < steps; ++i) w.step(c);
}

inline double wrap(double a) { return std::remainder(a, 2 * kPi); }

}  // namespace categorize::world::test
