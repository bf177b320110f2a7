// src/robot/interface.h: the wall between the models and the world. A model sees an Observation
// (the robot's own sensor readings, at their raw scales) and returns a Command. Nothing here
// names an object, its kind, or any ODE type. Header only; links nothing.
#pragma once
#include <array>
#include <cstdint>

namespace categorize::robot {

constexpr int kIrCount = 8;        // 0..5 front (left to right), 6..7 back (right, left)
constexpr int kAmbientCount = 8;   // same placement as the IR sensors
constexpr int kCameraWidth = 160;  // pixels
constexpr int kCameraHeight = 120;
constexpr int kFoveaSize = 20;     // pixels, square
// image row of the horizon by default (camera.horizon_row: the lens looks down; 60 = centred)
constexpr double kDefaultHorizonRow = 25;

struct Observation {
  std::array<double, kIrCount> ir{};            // proximity, raw 0..1023 (0 = nothing in range)
  std::array<double, kAmbientCount> ambient{};  // light, raw 0..1023 (higher = brighter)
  double arm = 0;           // arm position, raw 0 (bottom back) .. 255 (bottom forward)
  double gripper = 0;       // gripper position, raw 0 (open) .. 255 (closed)
  double barrier = 0;       // optical barrier between the fingers, raw 0 (empty) .. 255 (object)
  double conductivity = 0;  // conductivity between the fingers, raw 0 (none) .. 255 (metal)
  double weight = 0;        // load carried by the arm, raw 0 (nothing lifted) .. 255
  std::array<std::int64_t, 2> encoders{};  // left, right wheel odometry, ticks of 0.08 mm
  std::array<double, 2> wheel_speed{};     // left, right measured wheel surface speed, m/s
  std::array<int, 2> eye{kCameraWidth / 2, kCameraHeight / 2};  // fovea centre, pixels (x, y)
  // 8-bit grayscale camera image, row-major, row 0 at the top.
  std::array<std::uint8_t, kCameraWidth * kCameraHeight> camera{};
  double time = 0;          // simulated time, s
};

struct Command {
  std::array<double, 2> wheel_speed{};  // left, right wheel surface speed setpoints, m/s
  double arm = 0;       // arm position target, raw 0..255
  double gripper = 0;   // gripper position target, raw 0..255
  std::array<int, 2> eye{kCameraWidth / 2, kCameraHeight / 2};  // fovea centre target, pixels
};

}  // namespace categorize::robot
