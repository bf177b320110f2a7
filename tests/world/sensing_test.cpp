// tests/world/sensing_test.cpp: IR proximity, ambient light, analytic ray casts.
#include <gtest/gtest.h>

#include <algorithm>

#include "support.h"
#include "world/sensing.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

TEST(Rays, CircleAndWallsAnalytic) {
  EXPECT_NEAR(detail::ray_circle(0, 0, 1, 0, 1, 0, 0.25), 0.75, 1e-12);
  EXPECT_LT(detail::ray_circle(0, 0, 1, 0, 1, 0.3, 0.25), 0);
  EXPECT_LT(detail::ray_circle(0, 0, -1, 0, 1, 0, 0.25), 0);
  EXPECT_EQ(detail::ray_circle(1, 0, 1, 0, 1, 0, 0.25), 0);
  EXPECT_NEAR(detail::ray_walls(0.2, 0.5, 1, 0, 1), 0.8, 1e-12);
  EXPECT_NEAR(detail::ray_walls(0.5, 0.5, 0.6, -0.8, 1), 0.625, 1e-12);
}

// front sensors 2, 3 (+-10 degrees) as the robot is placed closer and closer to the right wall
TEST(Ir, RisesMonotonicallyTowardAWallAndIsZeroBeyondRange) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {}, 1);
  double last = -1;
  int in_range = 0;
  for (double gap = 0.08; gap >= 0.001; gap -= 0.001) {  // wall gap from the body surface
    w.place_robot({1.0 - 0.0275 - gap, 0.5, 0});
    const double r = w.observation().ir[2];
    EXPECT_EQ(r, w.observation().ir[3]);
    if (gap > p.ir_range + 0.001) {
      EXPECT_EQ(r, 0) << gap;
    }
    if (gap < p.ir_range - 0.002) {
      EXPECT_GT(r, last) << gap;  // strictly rising in range
      ++in_range;
    }
    EXPECT_GE(r, last) << gap;
    last = r;
    EXPECT_EQ(w.observation().ir[6], 0);  // back sensors see nothing
  }
  EXPECT_GT(in_range, 30);
  EXPECT_GT(last, 900);
}

TEST(Ir, RisesMonotonicallyTowardAnObject) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {kind("peg", 1)}, 2);
  w.place_object(0, 0.7, 0.5);
  double last = -1;
  for (double gap = 0.06; gap >= 0.002; gap -= 0.001) {
    w.place_robot({0.7 - 0.0075 - 0.0275 - gap, 0.5, 0});
    const double r = std::max(w.observation().ir[2], w.observation().ir[3]);
    if (gap > p.ir_range + 0.001) {
      EXPECT_EQ(r, 0) << gap;
    }
    EXPECT_GE(r, last) << gap;
    if (last > 10) {
      EXPECT_GT(r, last) << gap;  // strictly rising once clearly in range
    }
    last = r;
  }
  EXPECT_GT(last, 700);
  // an object at the left side is seen by sensor 0 only
  w.place_robot({0.7, 0.5 - 0.0275 - 0.0075 - 0.01, 0});
  EXPECT_GT(w.observation().ir[0], 200);
  EXPECT_EQ(w.observation().ir[5], 0);
}

// A 1.5 cm peg carried round the robot at a fixed gap, degree by degree: the best reading of sensors
// 0-2 never drops to 0 between two sensors' axes (no blind spot) and never halves from one degree to
// the next. The old 5-beam model (+-20 deg) read 0 over several degrees at every gap (e.g. 62-68 deg
// at a 1 cm gap); this one dips to 24-42 raw at ~68 deg, between sensor 1 (45) and sensor 0 (90).
TEST(Ir, SmallPegBesideTheBodyIsSeenEverywhereAndSmoothly) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {kind("peg", 1)}, 3);
  for (double gap : {0.002, 0.01, 0.02}) {
    double last = -1;
    double worst_ratio = 1;
    for (int deg = 0; deg <= 90; ++deg) {  // from the front-left (sensor 2 side) to the left (sensor 0)
      const double a = (10 + deg * 80.0 / 90.0) * kPi / 180;
      const double rc = 0.0275 + 0.0075 + gap;
      w.place_object(0, 0.5 + rc * std::cos(a), 0.5 + rc * std::sin(a));
      w.place_robot({0.5, 0.5, 0});
      const auto& ir = w.observation().ir;
      const double r = std::max({ir[0], ir[1], ir[2]});
      EXPECT_GE(r, 20) << "gap " << gap << " at " << a * 180 / kPi << " deg";
      if (last > 0) worst_ratio = std::min(worst_ratio, std::min(r, last) / std::max(r, last));
      last = r;
    }
    EXPECT_GT(worst_ratio, 0.5) << "gap " << gap;  // measured 0.54-0.76 (old model: 0)
  }
}

// sensors.ir_integrate: with the strongest beam only (0) a 1.5 cm and a 3 cm peg on the axis of the
// left sensor at the same gap read the same (the axis beam is nearest and weighs most for both); with
// the cone-weighted mean (1) the wider peg reads higher, the more so the farther away (measured wide /
// narrow 1.02, 1.09, 1.24, 1.27 at gaps of 5, 10, 20, 30 mm), and a share in between mixes the two.
TEST(Ir, IntegratingTheConeShowsThePegsWidth) {
  auto left_reading = [](double integrate, double diameter, double gap) {
    WorldParams p = quiet_params(0.5, 0.5, 0);
    p.ir_integrate = integrate;
    World w(p, {kind("peg", 1, diameter)}, 4);
    w.place_object(0, 0.5, 0.5 + 0.0275 + diameter / 2 + gap);
    w.place_robot({0.5, 0.5, 0});
    return w.observation().ir[0];
  };
  double last_ratio = 1;
  for (double gap : {0.005, 0.01, 0.02, 0.03}) {
    const double narrow0 = left_reading(0, 0.015, gap), wide0 = left_reading(0, 0.03, gap);
    const double narrow1 = left_reading(1, 0.015, gap), wide1 = left_reading(1, 0.03, gap);
    EXPECT_GT(narrow0, 50) << gap;
    EXPECT_EQ(narrow0, wide0) << gap;
    EXPECT_GT(wide1 / narrow1, last_ratio) << gap;  // the farther, the smaller a part of the cone the narrow peg fills
    last_ratio = wide1 / narrow1;
    if (gap >= 0.02) {
      EXPECT_GT(last_ratio, 1.2) << gap;
    }
    EXPECT_LT(wide1, wide0) << gap;  // the mean over the cone is below its strongest beam
    EXPECT_NEAR(left_reading(0.5, 0.03, gap), (wide0 + wide1) / 2, 1.0) << gap;
  }
}

TEST(Ir, NoiseIsConfigurableAndOnlyInRange) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  p.ir_noise_sd = 20;
  World w(p, {}, 3);
  w.place_robot({1.0 - 0.0275 - 0.015, 0.5, 0});
  std::vector<double> r;
  for (int i = 0; i < 50; ++i) {
    w.step(drive(0, 0));
    r.push_back(w.observation().ir[2]);
    EXPECT_EQ(w.observation().ir[6], 0);
  }
  double mean = 0, var = 0;
  for (double x : r) mean += x / r.size();
  for (double x : r) var += (x - mean) * (x - mean) / (r.size() - 1);
  EXPECT_NEAR(std::sqrt(var), 20, 8);
}

TEST(Ambient, SensorsFacingTheNestReadBrighter) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  World w(p, {}, 4);
  // nest at (0.12, 0.12): facing it (heading -135 deg) the front sensors are brighter than the back ones
  w.place_robot({0.5, 0.5, -0.75 * kPi});
  const auto& a = w.observation().ambient;
  EXPECT_GT(a[2], a[6] + 20);
  EXPECT_GT(a[3], a[7] + 20);
  const double far = a[2];
  w.place_robot({0.25, 0.25, -0.75 * kPi});
  EXPECT_GT(w.observation().ambient[2], far + 50);  // nearer is brighter
  for (double x : w.observation().ambient) {
    EXPECT_GE(x, 0);
    EXPECT_LE(x, 1023);
  }
}
