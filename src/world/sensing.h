// src/world/sensing.h (internal): the analytic sensor models. They see the world as a flat
// scene of vertical cylinders inside a square of walls, not as ODE bodies, so they are cheap,
// exact for upright objects and independent of the physics engine.
//
// IR proximity (per sensor, 17 beams over +-2 c, c = ir_cone, weights w_k = 2^-(angle_k / c)^2):
//   reading = 1023 * max_k w_k (1 - d_k / range)^e   for d_k < range, else 0; + N(0, sd) if > 0
// Ambient light (lamp at (nest_x, nest_y, light_height)):
//   L = intensity * (0.15 + 0.85 max(0, cos angle)) / d^2,  reading = base + (1023 - base) L / (1 + L)
// Camera (pinhole, level, f = 80 px for a 90 degree horizontal field over 160 columns):
//   each column is a horizontal ray; all hits (cylinders, walls) sorted by depth; each row takes the
//   nearest hit whose height range covers the row's elevation at that depth, else floor (below the
//   horizon) or background (painted far to near, which is the same). Pixel noise: Gaussian with
//   sd camera.pixel_noise_sd, quantised to 256 levels, drawn once into a
//   pool of 2^18 values per world; each image adds the pool window at a fresh random offset. Brightness = level * (0.85 + 0.15 cos incidence) / (1 + depth / d_shade);
//   striped objects carry a checker of `sectors` x `bands` with dark cells at 1 - depth * texture.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/random.h"
#include "robot/interface.h"
#include "world/world.h"

namespace categorize::world::detail {

struct SceneObject {
  double x, y, r;      // m, centre and radius of the footprint
  double zlo, zhi;     // m, vertical extent
  double yaw;          // rad, rotation about z (stripes turn with the object)
  double texture;      // 0..1 stripe contrast (0 for plain)
  int index;           // object index in the world
};

struct Scene {
  double size = 1;                          // m, arena side, walls' inner faces at 0 and size
  double wall_height = 0.08;                // m
  const SceneObject* objects = nullptr;     // (count)
  int count = 0;
};

// Distance along the unit ray (ox, oy) + t (dx, dy) to the circle (cx, cy, r); < 0 if missed.
// An origin inside the circle gives 0.
double ray_circle(double ox, double oy, double dx, double dy, double cx, double cy, double r);
// Distance along the unit ray from inside the square [0, size]^2 to its boundary.
double ray_walls(double ox, double oy, double dx, double dy, double size);

// Sensor angles relative to the heading (rad): 0..5 front left to right, 6 back right, 7 back left.
extern const std::array<double, robot::kIrCount> kSensorAngles;

struct IrResult {
  std::array<double, robot::kIrCount> reading{};
  std::array<World::IrBeam, robot::kIrCount> beam{};  // centre beam to its hit (or range end)
};
void read_ir(const WorldParams&, const Scene&, double x, double y, double heading, double body_radius,
             Rng& noise, IrResult& out);
void read_ambient(const WorldParams&, double x, double y, double heading, double body_radius, double z,
                  Rng& noise, std::array<double, robot::kAmbientCount>& out);

// Scratch for the camera, allocated once per world.
struct CameraScratch {
  struct Hit {
    float depth;        // m, along the optical axis
    float zlo, zhi;     // m
    float level;        // raw, lit colour at this column
    float dark;         // raw, dark stripe colour (== level if untextured)
    float band_scale;   // bands per m of height (0 if untextured)
    float z0;           // m, bottom of the band pattern
    int sector_odd;     // stripe sector parity at this column
  };
  static constexpr int kMaxHits = 24;  // per column; the nearest are kept
  std::vector<Hit> hits;               // (kCameraWidth x kMaxHits)
  std::vector<int> hit_count;          // (kCameraWidth)
  std::vector<double> col_tan;         // (kCameraWidth) tan of the column's bearing (left positive)
  std::vector<double> row_tan;         // (kCameraHeight) tan of the row's elevation (up positive)
  std::vector<float> floor_level;      // (kCameraHeight) shaded floor per row
  std::vector<std::uint8_t> base;      // (kCameraHeight) floor below the horizon, background above
  std::array<std::int16_t, 256> noise{};  // pixel noise quantiles: sd * Phi^-1((i + 0.5) / 256)
  // Gaussian pixel noise drawn once per world; each image adds a window at a random offset
  static constexpr std::size_t kNoisePool = 1 << 18;
  std::vector<std::int16_t> noise_pool;  // (kNoisePool)
  explicit CameraScratch(const WorldParams&);
  void fill_noise_pool(Rng&);
};
void render_camera(const WorldParams&, const Scene&, double cam_x, double cam_y, double heading, Rng& noise,
                   CameraScratch&, std::uint8_t* image /* (kCameraHeight x kCameraWidth) */);

}  // namespace categorize::world::detail
