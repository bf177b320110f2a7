// tests/reentrant/eye_test.cpp: the [H] eye in the ODE world. A plain peg touches the body's front
// and a striped one stands farther on: the fovea must code the touched peg (the skin's pull on the
// eye, DEVIATION 10, needs the touched peg in view: camera.horizon_row).
#include <gtest/gtest.h>

#include "models/reentrant/model.h"
#include "world/world.h"

using namespace categorize;

namespace {
// V1 and V9 after 12 steps of the robot standing still, the eye following the model
std::pair<double, double> v1_v9_at_contact(double horizon_row) {
  world::OdeLibrary ode;
  world::WorldParams wp = world::default_world_params();
  wp.ir_noise_sd = wp.pixel_noise_sd = wp.ambient_noise_sd = wp.conductivity_error_prob = 0;
  wp.start_random = false;
  wp.start_x = 0.3, wp.start_y = 0.5, wp.start_heading = 0;
  wp.camera_horizon_row = horizon_row;
  world::World w(wp, {world::make_kind("conductive", 1, 0.015, 0.003, "striped", 0.9, true),
                      world::make_kind("plain", 1, 0.015, 0.003, "plain", 0.0, false)}, 1);
  w.place_object(1, 0.3 + 0.0275 + 0.0075 + 0.001, 0.5);  // 1 mm from the front
  w.place_object(0, 0.3 + 0.15, 0.5 + 0.06);              // 15 cm on, 6 cm to the left
  reentrant::ReentrantParams p = reentrant::default_reentrant_params();
  p.horizon_row = horizon_row;
  reentrant::ReentrantModel m(p, 7);
  robot::Command c;
  c.arm = p.arm_up;
  for (int i = 0; i < 12; ++i) {
    w.step(c);
    c.eye = m.step(w.observation()).eye;  // the body stands still, the eye follows the model
  }
  EXPECT_GT(w.observation().ir[2], 800);  // the skin reports the touched peg
  return {m.probe().v1, m.probe().v9};
}
}  // namespace

TEST(ReentrantEye, TheFoveaCodesThePegTouchingTheFront) {
  const auto [v1, v9] = v1_v9_at_contact(robot::kDefaultHorizonRow);
  EXPECT_GT(v1, 0.3);
  EXPECT_LT(v9, 0.05);
}

TEST(ReentrantEye, WithACentredLensTheTouchedPegIsOutOfViewAndTheEyeCodesTheOtherOne) {
  const auto [v1, v9] = v1_v9_at_contact(60);
  EXPECT_LT(v1, 0.05);
  EXPECT_GT(v9, 0.3);
}
