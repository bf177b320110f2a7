// tests/world/motion_test.cpp: wheels, turning, walls, pushing, long runs.
#include <gtest/gtest.h>

#include <cstdio>

#include "support.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

TEST(Motion, StraightRunWithinOnePercentOfCommandedDistance) {
  for (double dt : {0.01, 0.005}) {
    WorldParams p = quiet_params(0.3, 0.5, 0);
    p.dt = dt;
    World w(p, {}, 1);
    run(w, drive(0, 0), 5);  // settle
    const Pose a = w.robot_pose();
    const auto e0 = w.observation().encoders;
    run(w, drive(0.05, 0.05), 40);  // 4 s at 5 cm/s = 0.200 m
    const Pose b = w.robot_pose();
    const double d = std::hypot(b.x - a.x, b.y - a.y);
    EXPECT_NEAR(d, 0.200, 0.002) << "dt " << dt;
    EXPECT_NEAR(b.y, a.y, 0.002) << "dt " << dt;
    for (int i = 0; i < 2; ++i) {
      const double travelled = (w.observation().encoders[i] - e0[i]) * p.encoder_tick;
      EXPECT_NEAR(travelled, 0.200, 0.002) << "encoder " << i;
      EXPECT_NEAR(w.observation().wheel_speed[i], 0.05, 0.001);
    }
  }
}

TEST(Motion, TurningOnTheSpotMatchesWheelGeometry) {
  WorldParams p = quiet_params(0.5, 0.5, 0.3);
  World w(p, {}, 2);
  run(w, drive(0, 0), 5);
  const Pose a = w.robot_pose();
  const double v = 0.02;
  run(w, drive(-v, v), 20);  // 2 s counter-clockwise
  const Pose b = w.robot_pose();
  const double expected = 2 * v * 2.0 / p.wheel_base;  // omega = (v_r - v_l) / b
  EXPECT_NEAR(wrap(b.heading - a.heading), wrap(expected), 0.02 * expected);
  EXPECT_LT(std::hypot(b.x - a.x, b.y - a.y), 0.003);
}

TEST(Motion, WallsCannotBePassed) {
  WorldParams p = quiet_params(0.85, 0.5, 0);
  World w(p, {}, 3);
  for (int i = 0; i < 100; ++i) {
    w.step(drive(0.3, 0.3));
    EXPECT_LT(w.robot_pose().x, p.arena_size - 0.0275 + 0.002);
  }
  // and diagonally into a corner
  w.place_robot({0.8, 0.8, kPi / 4});
  for (int i = 0; i < 100; ++i) w.step(drive(0.3, 0.3));
  EXPECT_LT(w.robot_pose().x, p.arena_size - 0.0275 + 0.002);
  EXPECT_LT(w.robot_pose().y, p.arena_size - 0.0275 + 0.002);
}

TEST(Motion, ObjectsArePushedNotPassedThrough) {
  WorldParams p = quiet_params(0.3, 0.5, 0);
  World w(p, {kind("peg", 1)}, 4);
  w.place_object(0, 0.40, 0.502);
  double min_gap = 1;
  for (int i = 0; i < 60; ++i) {
    w.step(drive(0.1, 0.1, 128));
    const Pose r = w.robot_pose();
    const auto& o = w.objects()[0];
    min_gap = std::min(min_gap, std::hypot(o.x - r.x, o.y - r.y) - 0.0275 - 0.0075);
  }
  EXPECT_GT(w.objects()[0].x, 0.45);  // it was pushed ahead
  EXPECT_GT(min_gap, -0.002);         // and never inside the body
}

TEST(Motion, HeavyPegIsAnObstacleTheRobotCannotPassThrough) {
  WorldParams p = quiet_params(0.3, 0.5, 0);
  World w(p, {kind("large", 1, 0.03, 0.06)}, 5);
  w.place_object(0, 0.40, 0.5);
  for (int i = 0; i < 60; ++i) {
    w.step(drive(0.1, 0.1, 128));
    const Pose r = w.robot_pose();
    const auto& o = w.objects()[0];
    ASSERT_GT(std::hypot(o.x - r.x, o.y - r.y), 0.0275 + 0.015 - 0.002);
  }
}

class LongRun : public ::testing::TestWithParam<bool> {};

TEST_P(LongRun, NothingExplodesOverTenSimulatedMinutes) {
  WorldParams p = default_world_params();
  World w(p, GetParam() ? default_objects_h() : default_objects_s(), 6);
  const std::vector<ObjectState> start = w.objects();
  long toppled_max = 0;
  for (long s = 0; s < 6000; ++s) {
    w.step(scripted_command(s));
    if (s % 100 != 99) continue;
    const Pose r = w.robot_pose();
    ASSERT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.heading));
    ASSERT_GT(r.x, 0.02);
    ASSERT_LT(r.x, 0.98);
    ASSERT_GT(r.y, 0.02);
    ASSERT_LT(r.y, 0.98);
    ASSERT_LT(w.robot_tilt(), 0.3);
    long toppled = 0;
    for (const auto& o : w.objects()) {
      ASSERT_TRUE(std::isfinite(o.x) && std::isfinite(o.z));
      ASSERT_GE(o.x, 0.0);
      ASSERT_LE(o.x, 1.0);
      ASSERT_GE(o.y, 0.0);
      ASSERT_LE(o.y, 1.0);
      ASSERT_GT(o.z, 0.0);
      ASSERT_LT(o.z, 0.1);
      toppled += !o.upright;
    }
    toppled_max = std::max(toppled_max, toppled);
  }
  EXPECT_LE(toppled_max, 3);
  EXPECT_NEAR(w.time(), 600.0, 1e-9);
  int moved = 0;  // the run did push things around
  for (std::size_t i = 0; i < start.size(); ++i)
    moved += std::hypot(w.objects()[i].x - start[i].x, w.objects()[i].y - start[i].y) > 0.01;
  std::printf("objects moved: %d, toppled at most: %ld\n", moved, toppled_max);
  EXPECT_GE(moved, 1);
}

INSTANTIATE_TEST_SUITE_P(Motion, LongRun, ::testing::Values(true, false),
                         [](const ::testing::TestParamInfo<bool>& arena) { return arena.param ? "H_arena" : "S_arena"; });
