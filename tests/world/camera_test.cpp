// tests/world/camera_test.cpp: the forward camera: geometry of the 90 degree lens, brightness,
// texture in the fovea.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "support.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

namespace {
cv::Mat image(const World& w) {
  return cv::Mat(robot::kCameraHeight, robot::kCameraWidth, CV_8UC1,
                 const_cast<std::uint8_t*>(w.observation().camera.data()))
      .clone();
}
// the row whose elevation meets mid-object height at depth d
int mid_row(const WorldParams& p, double d) {
  return static_cast<int>(p.camera_horizon_row + 80 * (p.camera_height - 0.01) / d);
}
// (first, last) column brighter than `level` in row r
std::pair<int, int> bright_span(const cv::Mat& m, int r, int level) {
  int first = -1, last = -1;
  for (int c = 0; c < m.cols; ++c)
    if (m.at<std::uint8_t>(r, c) > level) {
      if (first < 0) first = c;
      last = c;
    }
  return {first, last};
}
double edge_energy(const cv::Mat& patch) {
  cv::Mat gx, gy;
  cv::Sobel(patch, gx, CV_16S, 1, 0);
  cv::Sobel(patch, gy, CV_16S, 0, 1);
  cv::Mat ax, ay;
  gx.convertTo(ax, CV_32F);
  gy.convertTo(ay, CV_32F);
  return cv::sum(cv::abs(ax))[0] + cv::sum(cv::abs(ay))[0];
}
}  // namespace

TEST(Camera, ObjectAheadIsCentredAndShrinksAsTheLensPredicts) {
  WorldParams p = quiet_params(0.3, 0.5, 0);
  World w(p, {kind("peg", 1)}, 1);
  const double r = 0.0075;
  double last_width = 1e9;
  for (double d : {0.05, 0.07, 0.1, 0.15, 0.2, 0.3}) {  // camera to object centre
    w.place_object(0, 0.3 + p.camera_forward + d, 0.5);
    const cv::Mat m = image(w);
    const auto [c0, c1] = bright_span(m, mid_row(p, d), 150);
    ASSERT_GE(c0, 0) << d;
    const double width = c1 - c0 + 1;
    const double predicted = 2 * 80 * std::tan(std::asin(r / d));  // pinhole, f = 80 px for 90 degrees
    EXPECT_NEAR(0.5 * (c0 + c1), 79.5, 1.0) << d;
    EXPECT_NEAR(width, predicted, 1.5) << d;
    EXPECT_LT(width, last_width);
    last_width = width;
  }
  // 30 degrees to the left: at column 80 - 80 tan 30
  w.place_object(0, 0.3 + p.camera_forward + 0.1, 0.5 + 0.1 * std::tan(kPi / 6));
  const auto [c0, c1] = bright_span(image(w), mid_row(p, 0.1), 150);
  EXPECT_NEAR(0.5 * (c0 + c1), 80 - 80 * std::tan(kPi / 6), 1.5);
}

TEST(Camera, ObjectsAreClearlyBrighterThanFloorAndWalls) {
  WorldParams p = quiet_params(0.3, 0.5, 0);
  World w(p, {kind("plain", 1), kind("striped", 1, 0.015, 0.003, "striped", 0.9, true)}, 2);
  w.place_object(0, 0.45, 0.5);   // straight ahead, 0.13 m from the camera
  w.place_object(1, 0.45, 0.45);  // to the right
  const cv::Mat m = image(w);
  const double plain = cv::mean(m(cv::Rect(77, mid_row(p, 0.13) - 3, 6, 6)))[0];
  // the striped peg's mean over its columns at mid height (lit and dark cells)
  const int row = mid_row(p, 0.13);
  const auto [s0, s1] = bright_span(m.rowRange(row, row + 1).colRange(90, 160), 0, 120);
  ASSERT_GE(s0, 0);
  const double striped = cv::mean(m(cv::Rect(90 + s0, row - 6, s1 - s0 + 1, 12)))[0];
  // the brightest pixel of the same view without objects: walls, floor, background
  w.place_object(0, 0.9, 0.1);
  w.place_object(1, 0.9, 0.15);
  w.place_robot({0.3, 0.5, kPi});
  double scene_max = 0;
  cv::minMaxLoc(image(w), nullptr, &scene_max);
  EXPECT_GT(plain, 150);
  EXPECT_GT(plain, scene_max + 60);
  EXPECT_GT(striped, scene_max + 25);
}

// The fovea (20 x 20 at the eye) on a 1.5 cm peg 5-10 cm ahead. At 5 cm the peg fills the fovea;
// farther away its silhouette (bright peg on dark floor) enters the fovea for both kinds, so the
// whole-fovea ratio shrinks while the ratio inside the peg stays large.
TEST(Camera, StripedObjectsHaveMoreEdgeEnergyInTheFoveaThanPlainOnes) {
  for (double d : {0.05, 0.07, 0.1}) {
    double fovea[2], inside[2];
    for (int striped = 0; striped < 2; ++striped) {
      WorldParams p = quiet_params(0.3, 0.5, 0);
      p.pixel_noise_sd = 2;
      World w(p, {striped ? kind("conductive", 1, 0.015, 0.003, "striped", 0.9, true) : kind("plain", 1)}, 3);
      w.place_object(0, 0.3 + p.camera_forward + d, 0.5);
      robot::Command c = drive(0, 0);
      c.eye = {80, mid_row(p, d)};
      w.step(c);
      const auto& eye = w.observation().eye;
      const cv::Mat m = image(w);
      fovea[striped] = edge_energy(m(cv::Rect(eye[0] - 10, eye[1] - 10, 20, 20)));
      inside[striped] = edge_energy(m(cv::Rect(eye[0] - 4, eye[1] - 4, 8, 8)));
      // both edge orientations exist on the striped one
      if (striped) {
        cv::Mat gx, gy;
        cv::Mat f = m(cv::Rect(eye[0] - 5, eye[1] - 5, 10, 10)).clone();
        cv::Sobel(f, gx, CV_16S, 1, 0);
        cv::Sobel(f, gy, CV_16S, 0, 1);
        EXPECT_GT(cv::norm(gx, cv::NORM_L1), 2000) << d;
        EXPECT_GT(cv::norm(gy, cv::NORM_L1), 2000) << d;
      }
    }
    std::printf("fovea edge energy at %.2f m: striped %.0f plain %.0f (inside the peg: %.0f vs %.0f)\n", d,
                fovea[1], fovea[0], inside[1], inside[0]);
    EXPECT_GT(fovea[1], (d < 0.06 ? 5.0 : 1.6) * fovea[0]) << "distance " << d;
    EXPECT_GT(inside[1], 5.0 * inside[0]) << "distance " << d;
  }
}

TEST(Camera, TallerWallBehindAShortObjectShowsAboveIt) {
  WorldParams p = quiet_params(0.8, 0.5, 0);
  World w(p, {kind("peg", 1)}, 4);
  w.place_object(0, 0.8 + p.camera_forward + 0.06, 0.5);
  const cv::Mat m = image(w);
  // column 80: object rows bright, the wall visible above the object's top
  const int top_row = static_cast<int>(p.camera_horizon_row + 80 * (p.camera_height - 0.02) / 0.06);
  EXPECT_GT(m.at<std::uint8_t>(top_row + 3, 80), 150);
  EXPECT_LT(m.at<std::uint8_t>(top_row - 3, 80), 130);
  EXPECT_GT(m.at<std::uint8_t>(top_row - 3, 80), p.floor_level);
}

TEST(Camera, TheHorizonRowShiftsTheWholeImage) {
  // a lens shifted down by k rows: every row r of the centred lens's image is row r - k of the other
  WorldParams centred = quiet_params(0.3, 0.45, 0.3), low = centred;
  centred.camera_horizon_row = 60;
  low.camera_horizon_row = 25;
  World a(centred, {kind("plain", 1), kind("striped", 1, 0.015, 0.003, "striped", 0.9)}, 5);
  World b(low, {kind("plain", 1), kind("striped", 1, 0.015, 0.003, "striped", 0.9)}, 5);
  for (World* w : {&a, &b}) {
    w->place_object(0, 0.37, 0.47);
    w->place_object(1, 0.45, 0.52);
    w->step(drive(0, 0));
  }
  const cv::Mat ma = image(a), mb = image(b);
  EXPECT_EQ(cv::norm(ma.rowRange(35, 120), mb.rowRange(0, 85), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(ma, mb, cv::NORM_INF), 100);  // the scene itself has contrast
}

TEST(Camera, APegTouchingTheFrontShowsOnlyBelowALowHorizon) {
  // peg 1 mm from the body's front: its top is 50 deg below the camera, rows horizon + 94..
  for (const double horizon : {60.0, 10.0}) {
    WorldParams p = quiet_params(0.3, 0.5, 0);
    p.camera_horizon_row = horizon;
    World w(p, {kind("peg", 1)}, 1);
    w.place_object(0, 0.3 + 0.0275 + 0.0075 + 0.001, 0.5);
    w.step(drive(0, 0));
    const cv::Mat m = image(w);
    const auto [c0, c1] = bright_span(m, 119, 150);
    if (horizon == 60) {
      EXPECT_EQ(c0, -1) << "a centred lens shows no object pixel in the bottom row";
    } else {
      ASSERT_GE(c0, 0);
      EXPECT_NEAR(0.5 * (c0 + c1), 79.5, 2.0);
      EXPECT_GT(c1 - c0, 40);  // 1.5 cm wide, 1 cm ahead of the camera
    }
  }
}

TEST(Camera, PixelNoiseIsConfigurable) {
  WorldParams p = quiet_params(0.5, 0.5, 0);
  p.pixel_noise_sd = 5;
  World w(p, {}, 5);
  const cv::Mat a = image(w);
  w.step(drive(0, 0));
  const cv::Mat b = image(w);
  cv::Mat d;
  cv::absdiff(a, b, d);
  EXPECT_GT(cv::mean(d)[0], 2);
  EXPECT_LT(cv::mean(d)[0], 10);
}
