// src/vision/retina.h: the retina of [H] 3.2. The 160x120 camera image is split into
//  - the fovea: a 20x20 patch centred on the eye position (400 units), read with a 1-pixel
//    border so that its edge energy is defined on every fovea pixel;
//  - the periphery: the image spatially averaged over 8x8 blocks to 20x15 = 300 units;
//  - the bright-spot attention operator on the periphery (centre minus surround brightness).
// Edge energy is horizontal + vertical Sobel magnitude. The step-time path works on
// preallocated arrays and allocates nothing; `edge_energy_opencv` is the cv::Sobel (CV_16S)
// reference it is tested against bit for bit.
#pragma once
#include <array>
#include <cstdint>

#include "robot/interface.h"

namespace categorize::vision {

constexpr int kFovea = robot::kFoveaSize;             // 20
constexpr int kFoveaPadded = kFovea + 2;              // 22: fovea plus a 1-pixel border
constexpr int kBlock = 8;                             // periphery averaging block, pixels
constexpr int kPeripheryW = robot::kCameraWidth / kBlock;   // 20
constexpr int kPeripheryH = robot::kCameraHeight / kBlock;  // 15
constexpr int kPeripheryUnits = kPeripheryW * kPeripheryH;  // 300

using Image = std::array<std::uint8_t, robot::kCameraWidth * robot::kCameraHeight>;
using FoveaPatch = std::array<std::uint8_t, kFoveaPadded * kFoveaPadded>;  // row-major 22x22
using Periphery = std::array<float, kPeripheryUnits>;                      // row-major 20x15, 0..1

// Eye positions the fovea can take: the 20x20 window stays inside the image.
std::array<int, 2> clamp_eye(std::array<int, 2> eye);

// The 22x22 patch whose inner 20x20 is the fovea centred on `eye` (after clamp_eye); pixels
// outside the image replicate the border (as cv::BORDER_REPLICATE).
void extract_fovea(const Image& image, std::array<int, 2> eye, FoveaPatch& out);

// Mean over the 20x20 fovea of (|Gx| + |Gy|) / 1020, Gx and Gy the 3x3 Sobel responses:
// 0 for a flat patch, 1 for the largest possible contrast. Allocates nothing.
double edge_energy(const FoveaPatch& patch);
// The same through cv::Sobel into CV_16S (allocates; tests and tools only).
double edge_energy_opencv(const FoveaPatch& patch);

// Edge energy inside the object: the mean of (|Gx| + |Gy|) / 1020 over the fovea pixels whose
// whole 3x3 neighbourhood is brighter than `level` (0..1), i.e. texture on the attended surface
// without its outline against the floor. `count` receives the number of such pixels; 0 if none.
double interior_edge_energy(const FoveaPatch& patch, double level, int& count);

// 8x8 block means of the image, scaled to 0..1.
void periphery_average(const Image& image, Periphery& out);

// Bright-spot operator: out_i = max(0, p_i - mean of p over the (2r+1)^2 window around i
// (centre excluded, clipped at the border) - threshold), in brightness units 0..1.
void bright_spot(const Periphery& periphery, int surround_radius, double threshold, Periphery& out);

// Brightness-weighted centroid, in image pixels, of pixels brighter than the window mean in
// a (2r+1)^2 window centred on (cx, cy); (cx, cy) if the window is flat.
std::array<int, 2> bright_centroid(const Image& image, int cx, int cy, int radius);

// Centre pixel of periphery cell k.
inline std::array<int, 2> cell_centre(int k) {
  return {(k % kPeripheryW) * kBlock + kBlock / 2, (k / kPeripheryW) * kBlock + kBlock / 2};
}
inline int cell_of_pixel(std::array<int, 2> px) {
  int cx = px[0] / kBlock, cy = px[1] / kBlock;
  cx = cx < 0 ? 0 : (cx >= kPeripheryW ? kPeripheryW - 1 : cx);
  cy = cy < 0 ? 0 : (cy >= kPeripheryH ? kPeripheryH - 1 : cy);
  return cy * kPeripheryW + cx;
}

}  // namespace categorize::vision
