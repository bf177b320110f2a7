// tests/smm/world_circling_test.cpp: moving along / circling a single peg in the ODE world. The
// robot starts beside a 1.5 cm or a 3 cm peg (lateral sensor on, grasping disabled); the
// turn-towards + avoid coordination must keep it on the peg and take it round.
#include "models/smm/smm_model.h"
#include "world/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace categorize;
using namespace categorize::smm;

namespace {
world::OdeLibrary& ode() {
  static world::OdeLibrary lib;
  return lib;
}
}  // namespace

TEST(SmmWorldCircling, KeepsALateralSensorOnAndGoesRound) {
  ode();
  for (int kind = 0; kind < 2; ++kind) {
    for (int side : {+1, -1}) {
      auto kinds = world::default_objects_s();
      kinds[0].count = kind == 0 ? 1 : 0;
      kinds[1].count = kind == 1 ? 1 : 0;
      if (kinds[0].count == 0)
        kinds.erase(kinds.begin());
      else
        kinds.pop_back();
      world::WorldParams wp = world::default_world_params();
      world::World w(wp, kinds, 7);
      const double r = 0.5 * kinds[0].diameter;
      w.place_object(0, 0.5, 0.5);
      w.place_robot({0.5, 0.5 - side * (0.0275 + r + 0.015), 0.0});  // peg on the `side`
      SmmParams p = smm_param_table().defaults();
      p.bias_rate = 0;
      SmmModel m(p, 3);
      double turned = 0, last = w.robot_pose().heading;
      int on = 0;
      double omega_sum = 0;
      const int steps = 400;
      for (int t = 0; t < steps; ++t) {
        const robot::Observation& o = w.observation();
        if (std::max(o.ir[side > 0 ? 0 : 5], o.ir[side > 0 ? 1 : 4]) > 20) ++on;
        const robot::Command c = m.step(o);
        omega_sum += c.wheel_speed[0] - c.wheel_speed[1];
        w.step(c);
        double h = w.robot_pose().heading - last;
        while (h > M_PI) h -= 2 * M_PI;
        while (h < -M_PI) h += 2 * M_PI;
        turned += h;
        last = w.robot_pose().heading;
      }
      const auto pose = w.robot_pose();
      const double gap = std::hypot(pose.x - w.objects()[0].x, pose.y - w.objects()[0].y) - 0.0275 - r;
      std::printf("%s peg on the %s: lateral on %d/%d steps, turned %.1f rad, mean omega %.4f m/s, final gap %.3f m\n",
                  kind ? "large" : "small", side > 0 ? "left " : "right", on, steps, turned, omega_sum / steps, gap);
      // measured with the defaults (15 Dec, turning in fading with the front sensor): 400/400 lateral
      // contact, turned 6.5-8.4 rad in 40 s (before it: 381-400/400, 5.3-7.5 rad). With the
      // slow contact speed of 13 Dec (forward_speed 0.03, turn_slowdown 0.02: ~0.01 m/s along the
      // peg) the robot goes round about once in 40 s; without the stall reaction (stall_steps 0) it
      // then stopped beside the peg in 3 of these 4 cases (2.4-7.0 rad). forward_speed 0.04 /
      // turn_slowdown 0.01 went round 2.5 times (15.7 rad) but grasped fewer pegs in the harness
      // (docs/model-smm.md, "Work of 13 Dec 04:15-05:15 UTC"). Known regression.
      EXPECT_GT(on, 0.85 * steps);
      EXPECT_GT(side * turned, 4.5);
      EXPECT_LT(gap, 0.03);                    // still beside the peg at the end
    }
  }
}
