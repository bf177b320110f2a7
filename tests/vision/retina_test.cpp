// tests/vision/retina_test.cpp: fovea, edge energy, periphery and the bright-spot operator.
#include "vision/retina.h"

#include <gtest/gtest.h>

#include "core/random.h"

using namespace categorize;
using namespace categorize::vision;

namespace {
constexpr int W = robot::kCameraWidth, H = robot::kCameraHeight;
Image filled(std::uint8_t v) {
  Image im;
  im.fill(v);
  return im;
}
void square(Image& im, int x0, int y0, int size, std::uint8_t v) {
  for (int y = y0; y < y0 + size; ++y)
    for (int x = x0; x < x0 + size; ++x) im[y * W + x] = v;
}
}  // namespace

TEST(Fovea, IsThe20x20PatchCentredOnTheEye) {
  Image im;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) im[y * W + x] = static_cast<std::uint8_t>((x * 7 + y * 13) % 251);
  FoveaPatch p;
  const std::array<int, 2> eye = {37, 81};
  extract_fovea(im, eye, p);
  for (int r = 0; r < kFovea; ++r)
    for (int c = 0; c < kFovea; ++c) {
      const int x = eye[0] - 10 + c, y = eye[1] - 10 + r;
      ASSERT_EQ(p[(r + 1) * kFoveaPadded + c + 1], im[y * W + x]) << r << "," << c;
    }
  // at the image border the eye is clamped so the fovea stays inside
  extract_fovea(im, {0, 0}, p);
  EXPECT_EQ(p[1 * kFoveaPadded + 1], im[0]);
  EXPECT_EQ(clamp_eye({0, 200})[1], H - 10);
}

TEST(EdgeEnergy, FlatIsZeroStripedIsHigh) {
  FoveaPatch flat;
  flat.fill(200);
  EXPECT_EQ(edge_energy(flat), 0.0);
  FoveaPatch striped, checker;
  for (int r = 0; r < kFoveaPadded; ++r)
    for (int c = 0; c < kFoveaPadded; ++c) {
      striped[r * kFoveaPadded + c] = (c / 3) % 2 ? 230 : 100;
      checker[r * kFoveaPadded + c] = ((c / 3) + (r / 3)) % 2 ? 230 : 100;
    }
  const double es = edge_energy(striped), ec = edge_energy(checker);
  EXPECT_GT(es, 0.2);
  EXPECT_GT(ec, es);  // horizontal + vertical edges
  // a plain patch with only slight noise stays low
  Rng rng(3);
  FoveaPatch noisy;
  for (auto& px : noisy) px = static_cast<std::uint8_t>(200 + rng.below(5));
  EXPECT_LT(edge_energy(noisy), 0.02);
}

TEST(EdgeEnergy, MatchesCvSobelInto16S) {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    FoveaPatch p;
    for (auto& px : p) px = static_cast<std::uint8_t>(rng.below(256));
    EXPECT_DOUBLE_EQ(edge_energy(p), edge_energy_opencv(p));
  }
}

TEST(Periphery, IsTheBlockMean) {
  Image im = filled(51);
  square(im, 8 * 3, 8 * 2, 8, 255);
  Periphery p;
  periphery_average(im, p);
  EXPECT_FLOAT_EQ(p[2 * kPeripheryW + 3], 1.0f);
  EXPECT_FLOAT_EQ(p[0], 0.2f);
}

TEST(BrightSpot, PeaksAtTheBrightCell) {
  Image im = filled(55);
  square(im, 8 * 15, 8 * 9, 8, 235);  // cell (15, 9)
  Periphery p, s;
  periphery_average(im, p);
  bright_spot(p, 2, 0.04, s);
  int best = 0;
  for (int k = 1; k < kPeripheryUnits; ++k)
    if (s[k] > s[best]) best = k;
  EXPECT_EQ(best, 9 * kPeripheryW + 15);
  EXPECT_NEAR(s[best], (235 - 55) / 255.0 - 0.04, 1e-5);
  EXPECT_EQ(s[0], 0.0f);
  // a uniform image has no bright spot
  periphery_average(filled(120), p);
  bright_spot(p, 2, 0.0, s);
  for (float v : s) EXPECT_EQ(v, 0.0f);
}

TEST(BrightSpot, CentroidFindsTheSpotInsideItsWindow) {
  Image im = filled(55);
  square(im, 40, 60, 4, 235);  // pixels 40..43, 60..63: centre 41.5, 61.5
  const auto c = bright_centroid(im, 44, 64, 8);
  EXPECT_NEAR(c[0], 42, 1);
  EXPECT_NEAR(c[1], 62, 1);
  EXPECT_EQ(cell_of_pixel({41, 61}), 7 * kPeripheryW + 5);
  EXPECT_EQ(cell_centre(7 * kPeripheryW + 5)[0], 44);
}

TEST(EdgeEnergy, InteriorIgnoresTheOutlineOfAPlainObject) {
  FoveaPatch plain, striped;
  for (int r = 0; r < kFoveaPadded; ++r)
    for (int c = 0; c < kFoveaPadded; ++c) {
      const bool object = c >= 5 && c < 17;  // a 12 px wide peg on a dark floor
      plain[r * kFoveaPadded + c] = object ? 235 : 55;
      striped[r * kFoveaPadded + c] = object ? (((c - 5) / 3 + r / 4) % 2 ? 110 : 235) : 55;
    }
  int n_plain = 0, n_striped = 0;
  EXPECT_GT(edge_energy(plain), 0.1);  // the outline alone is strong edge energy
  EXPECT_EQ(interior_edge_energy(plain, 0.3, n_plain), 0.0);
  EXPECT_EQ(n_plain, 10 * 20);  // columns 6..15 have a full 3x3 neighbourhood inside
  EXPECT_GT(interior_edge_energy(striped, 0.3, n_striped), 0.2);
  EXPECT_EQ(n_striped, 10 * 20);
  FoveaPatch floor;
  floor.fill(55);
  int n = 0;
  EXPECT_EQ(interior_edge_energy(floor, 0.3, n), 0.0);
  EXPECT_EQ(n, 0);
}
