// src/vision/retina.cpp: fovea, edge energy, periphery and the bright-spot operator ([H] 3.2).
#include "vision/retina.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdlib>

namespace categorize::vision {

namespace {
constexpr int W = robot::kCameraWidth;
constexpr int H = robot::kCameraHeight;
}  // namespace

std::array<int, 2> clamp_eye(std::array<int, 2> eye) {
  const int h = kFovea / 2;
  return {std::clamp(eye[0], h, W - h), std::clamp(eye[1], h, H - h)};
}

void extract_fovea(const Image& image, std::array<int, 2> eye, FoveaPatch& out) {
  eye = clamp_eye(eye);
  const int x0 = eye[0] - kFovea / 2 - 1, y0 = eye[1] - kFovea / 2 - 1;
  for (int r = 0; r < kFoveaPadded; ++r) {
    const int y = std::clamp(y0 + r, 0, H - 1);
    for (int c = 0; c < kFoveaPadded; ++c) {
      const int x = std::clamp(x0 + c, 0, W - 1);
      out[r * kFoveaPadded + c] = image[y * W + x];
    }
  }
}

double edge_energy(const FoveaPatch& p) {
  auto at = [&](int r, int c) { return static_cast<int>(p[r * kFoveaPadded + c]); };
  long sum = 0;
  for (int r = 1; r <= kFovea; ++r)
    for (int c = 1; c <= kFovea; ++c) {
      // 3x3 Sobel: gx responds to vertical edges, gy to horizontal ones
      const int gx = (at(r - 1, c + 1) + 2 * at(r, c + 1) + at(r + 1, c + 1)) -
                     (at(r - 1, c - 1) + 2 * at(r, c - 1) + at(r + 1, c - 1));
      const int gy = (at(r + 1, c - 1) + 2 * at(r + 1, c) + at(r + 1, c + 1)) -
                     (at(r - 1, c - 1) + 2 * at(r - 1, c) + at(r - 1, c + 1));
      sum += std::abs(gx) + std::abs(gy);
    }
  return static_cast<double>(sum) / (1020.0 * kFovea * kFovea);
}

double interior_edge_energy(const FoveaPatch& p, double level, int& count) {
  auto at = [&](int r, int c) { return static_cast<int>(p[r * kFoveaPadded + c]); };
  const int lv = static_cast<int>(level * 255.0);
  long sum = 0;
  count = 0;
  for (int r = 1; r <= kFovea; ++r)
    for (int c = 1; c <= kFovea; ++c) {
      bool inside = true;
      for (int dr = -1; dr <= 1 && inside; ++dr)
        for (int dc = -1; dc <= 1; ++dc)
          if (at(r + dr, c + dc) <= lv) { inside = false; break; }
      if (!inside) continue;
      const int gx = (at(r - 1, c + 1) + 2 * at(r, c + 1) + at(r + 1, c + 1)) -
                     (at(r - 1, c - 1) + 2 * at(r, c - 1) + at(r + 1, c - 1));
      const int gy = (at(r + 1, c - 1) + 2 * at(r + 1, c) + at(r + 1, c + 1)) -
                     (at(r - 1, c - 1) + 2 * at(r - 1, c) + at(r - 1, c + 1));
      sum += std::abs(gx) + std::abs(gy);
      ++count;
    }
  return count ? static_cast<double>(sum) / (1020.0 * count) : 0.0;
}

double edge_energy_opencv(const FoveaPatch& patch) {
  cv::Mat src(kFoveaPadded, kFoveaPadded, CV_8UC1, const_cast<std::uint8_t*>(patch.data()));
  cv::Mat gx, gy;
  cv::Sobel(src, gx, CV_16S, 1, 0, 3);
  cv::Sobel(src, gy, CV_16S, 0, 1, 3);
  const cv::Rect inner(1, 1, kFovea, kFovea);
  cv::Mat ax = cv::abs(gx(inner)), ay = cv::abs(gy(inner));
  const double sum = cv::sum(ax)[0] + cv::sum(ay)[0];
  return sum / (1020.0 * kFovea * kFovea);
}

void periphery_average(const Image& image, Periphery& out) {
  for (int by = 0; by < kPeripheryH; ++by)
    for (int bx = 0; bx < kPeripheryW; ++bx) {
      int s = 0;
      for (int y = by * kBlock; y < (by + 1) * kBlock; ++y) {
        const std::uint8_t* row = image.data() + y * W + bx * kBlock;
        for (int x = 0; x < kBlock; ++x) s += row[x];
      }
      out[by * kPeripheryW + bx] = static_cast<float>(s) / (255.0f * kBlock * kBlock);
    }
}

void bright_spot(const Periphery& p, int r, double threshold, Periphery& out) {
  for (int y = 0; y < kPeripheryH; ++y)
    for (int x = 0; x < kPeripheryW; ++x) {
      double s = 0;
      int n = 0;
      for (int yy = std::max(0, y - r); yy <= std::min(kPeripheryH - 1, y + r); ++yy)
        for (int xx = std::max(0, x - r); xx <= std::min(kPeripheryW - 1, x + r); ++xx) {
          if (xx == x && yy == y) continue;
          s += p[yy * kPeripheryW + xx];
          ++n;
        }
      const double centre = p[y * kPeripheryW + x];
      const double v = centre - (n > 0 ? s / n : centre) - threshold;
      out[y * kPeripheryW + x] = static_cast<float>(v > 0 ? v : 0.0);
    }
}

std::array<int, 2> bright_centroid(const Image& image, int cx, int cy, int radius) {
  const int x0 = std::max(0, cx - radius), x1 = std::min(W - 1, cx + radius);
  const int y0 = std::max(0, cy - radius), y1 = std::min(H - 1, cy + radius);
  long sum = 0, n = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) sum += image[y * W + x], ++n;
  const double mean = n ? static_cast<double>(sum) / n : 0;
  double sw = 0, sx = 0, sy = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double w = image[y * W + x] - mean;
      if (w <= 0) continue;
      sw += w, sx += w * x, sy += w * y;
    }
  if (sw <= 0) return {cx, cy};
  return {static_cast<int>(sx / sw + 0.5), static_cast<int>(sy / sw + 0.5)};
}

}  // namespace categorize::vision
