// tests/world/arena_test.cpp: parameters, placement, snapshot.
#include <gtest/gtest.h>

#include <fstream>

#include "support.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

TEST(Params, TableKeysHaveModulePrefixesAndDefaultsValidate) {
  for (const auto& s : world_param_table().specs()) {
    const bool prefixed = s.key.rfind("arena.", 0) == 0 || s.key.rfind("physics.", 0) == 0 ||
                          s.key.rfind("robot.", 0) == 0 || s.key.rfind("sensors.", 0) == 0 ||
                          s.key.rfind("camera.", 0) == 0;
    EXPECT_TRUE(prefixed) << s.key;
    EXPECT_FALSE(s.doc.empty()) << s.key;
    EXPECT_EQ(s.check(s.default_value), "") << s.key;
  }
  EXPECT_NO_THROW(validate(default_world_params(), default_objects_h()));
  EXPECT_NO_THROW(validate(default_world_params(), default_objects_s()));
  EXPECT_NE(object_kind_table().find("diameter"), nullptr);
}

TEST(Params, InconsistentSettingsAreRejectedTogether) {
  WorldParams p = default_world_params();
  p.control_dt = 0.105;
  p.stripe_sectors = 7;
  try {
    World w(p, default_objects_h(), 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("physics.control_dt"), std::string::npos) << m;
    EXPECT_NE(m.find("stripe_sectors"), std::string::npos) << m;
  }
}

TEST(Placement, SeededSpacedInsideWallsAwayFromRobotAndNest) {
  const WorldParams p = default_world_params();
  for (std::uint64_t seed : {1, 2, 3}) {
    World w(p, default_objects_s(), seed);
    const auto& o = w.objects();
    ASSERT_EQ(o.size(), 40u);
    const Pose r = w.robot_pose();
    for (std::size_t i = 0; i < o.size(); ++i) {
      const double ri = w.kinds()[o[i].kind].diameter / 2;
      EXPECT_GE(o[i].x - ri, p.wall_margin - 1e-3);
      EXPECT_LE(o[i].x + ri, 1 - p.wall_margin + 1e-3);
      EXPECT_GE(o[i].y - ri, p.wall_margin - 1e-3);
      EXPECT_GE(std::hypot(o[i].x - r.x, o[i].y - r.y), 0.065 + p.robot_clearance + ri - 1e-3);
      EXPECT_GE(std::hypot(o[i].x - p.nest_x, o[i].y - p.nest_y), p.nest_radius + ri - 1e-3);
      for (std::size_t j = 0; j < i; ++j) {
        const double rj = w.kinds()[o[j].kind].diameter / 2;
        EXPECT_GE(std::hypot(o[i].x - o[j].x, o[i].y - o[j].y), ri + rj + p.min_spacing - 1e-3);
      }
    }
    World again(p, default_objects_s(), seed);
    EXPECT_EQ(again.objects()[7].x, o[7].x);
    EXPECT_EQ(again.state_hash(), w.state_hash());
  }
  World a(p, default_objects_s(), 1), b(p, default_objects_s(), 2);
  EXPECT_NE(a.objects()[0].x, b.objects()[0].x);
}

TEST(Placement, ALayoutSeedFixesThePlacementButNotTheNoise) {
  WorldParams p = default_world_params();
  p.start_random = true;
  p.ir_noise_sd = 20;
  World a(p, default_objects_h(), 1, 99), b(p, default_objects_h(), 2, 99);
  for (std::size_t i = 0; i < a.objects().size(); ++i) {
    EXPECT_EQ(a.objects()[i].x, b.objects()[i].x);
    EXPECT_EQ(a.objects()[i].y, b.objects()[i].y);
  }
  EXPECT_EQ(a.robot_pose().heading, b.robot_pose().heading);
  // the noise streams differ: a few steps driving towards the wall give different readings
  robot::Command go;
  go.wheel_speed = {0.05, 0.05};
  bool differ = false;
  for (int s = 0; s < 200 && !differ; ++s) {
    a.step(go), b.step(go);
    differ = a.observation().ir != b.observation().ir || a.observation().camera != b.observation().camera;
  }
  EXPECT_TRUE(differ);
}

TEST(Placement, TooCrowdedArenaIsReported) {
  WorldParams p = default_world_params();
  p.min_spacing = 0.3;  // 40 objects, each keeping 0.3 m from the next: over 4x the floor
  try {
    World w(p, default_objects_h(), 1);
    ADD_FAILURE() << "a crowded arena was built";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("objects: 40 objects with their arena.min_spacing cover"), std::string::npos)
        << e.what();
  }
}

TEST(Placement, RestingObjectsFallAsleep) {
  World w(default_world_params(), default_objects_h(), 4);
  run(w, drive(0, 0), 10);
  for (const auto& o : w.objects()) {
    EXPECT_TRUE(o.upright);
    EXPECT_NEAR(o.z, 0.01, 0.001);
  }
}

TEST(Snapshot, WritesAllFilesAndFailsClearly) {
  World w(default_world_params(), default_objects_h(), 5);
  for (long s = 0; s < 20; ++s) w.step(scripted_command(s));
  const auto dir = std::filesystem::temp_directory_path() / "categorize_world_snapshot_test";
  std::filesystem::remove_all(dir);
  write_snapshot(w, dir);
  for (const char* f : {"camera.png", "fovea.png", "arena.png", "sensors.csv"})
    EXPECT_GT(std::filesystem::file_size(dir / f), 100u) << f;
  std::ifstream csv(dir / "sensors.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) rows += line.find(',') != std::string::npos;
  EXPECT_GT(rows, 30);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(write_snapshot(w, "/proc/definitely/not/writable"), std::runtime_error);
}
