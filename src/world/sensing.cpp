// src/world/sensing.cpp: analytic IR, ambient light and camera models (equations in sensing.h).
#include "world/sensing.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace categorize::world::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr int kW = robot::kCameraWidth;
constexpr int kH = robot::kCameraHeight;
constexpr double kFocal = kW / 2.0;  // px: tan(45 deg) * f = 80 px = half width (90 degree lens)
}  // namespace

const std::array<double, robot::kIrCount> kSensorAngles = {90 * kDeg,  45 * kDeg,  10 * kDeg,   -10 * kDeg,
                                                           -45 * kDeg, -90 * kDeg, -170 * kDeg, 170 * kDeg};

double ray_circle(double ox, double oy, double dx, double dy, double cx, double cy, double r) {
  const double px = cx - ox, py = cy - oy;
  const double b = px * dx + py * dy;
  const double c = px * px + py * py - r * r;
  if (c <= 0) return 0;  // origin inside
  if (b <= 0) return -1;
  const double disc = b * b - c;
  if (disc < 0) return -1;
  return b - std::sqrt(disc);
}

double ray_walls(double ox, double oy, double dx, double dy, double size) {
  double t = 1e9;
  if (dx > 1e-12) t = std::min(t, (size - ox) / dx);
  if (dx < -1e-12) t = std::min(t, -ox / dx);
  if (dy > 1e-12) t = std::min(t, (size - oy) / dy);
  if (dy < -1e-12) t = std::min(t, -oy / dy);
  return std::max(t, 0.0);
}

void read_ir(const WorldParams& p, const Scene& s, double x, double y, double heading, double body_radius,
             Rng& noise, IrResult& out) {
  // kIrBeams beams evenly over +-2 ir_cone with a Gaussian angular sensitivity that is 1/2 at
  // +-ir_cone (the old 5-beam model's weights 0.5, 0.8, 1 at 0, +-cone/2, +-cone are its samples):
  // a continuous cone, so a small object drifting across it changes the reading smoothly instead of
  // jumping between beam weights, and one touching the body between two sensors is still seen.
  constexpr int kIrBeams = 17;
  constexpr double kExtent = 2.0;  // beams cover +- kExtent * ir_cone
  static const auto weights = [] {
    std::array<double, kIrBeams> w{};
    for (int k = 0; k < kIrBeams; ++k) {
      const double u = kExtent * (2.0 * k / (kIrBeams - 1) - 1.0);  // offset in units of ir_cone
      w[k] = std::exp2(-u * u);                                     // 1/2 at u = +-1
    }
    return w;
  }();
  static const double weight_sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  const double start = body_radius + 0.0005;  // a hair outside the body
  for (int i = 0; i < robot::kIrCount; ++i) {
    const double a = heading + kSensorAngles[i];
    const double ox = x + start * std::cos(a), oy = y + start * std::sin(a);
    // objects outside the range test cannot be hit by any beam: test each object once per sensor,
    // then each beam against it (the same per-beam order of hits as beam by beam, so the same bits)
    std::array<double, kIrBeams> dx, dy, d;
    for (int k = 0; k < kIrBeams; ++k) {
      const double b = a + kExtent * (2.0 * k / (kIrBeams - 1) - 1.0) * p.ir_cone;
      dx[k] = std::cos(b), dy[k] = std::sin(b);
      d[k] = ray_walls(ox, oy, dx[k], dy[k], s.size);
    }
    for (int j = 0; j < s.count; ++j) {
      const SceneObject& o = s.objects[j];
      if (p.ir_height < o.zlo || p.ir_height > o.zhi) continue;
      const double ex = o.x - ox, ey = o.y - oy;
      const double reach = p.ir_range + o.r;
      if (ex * ex + ey * ey > reach * reach) continue;
      for (int k = 0; k < kIrBeams; ++k) {
        const double t = ray_circle(ox, oy, dx[k], dy[k], o.x, o.y, o.r);
        if (t >= 0 && t < d[k]) d[k] = t;
      }
    }
    double peak = 0, sum = 0;
    for (int k = 0; k < kIrBeams; ++k) {
      if (2 * k == kIrBeams - 1)
        out.beam[i] = {ox, oy, ox + std::min(d[k], p.ir_range) * dx[k], oy + std::min(d[k], p.ir_range) * dy[k]};
      if (d[k] < p.ir_range) {
        const double e = weights[k] * std::pow(1 - d[k] / p.ir_range, p.ir_exponent);
        peak = std::max(peak, e);
        sum += e;
      }
    }
    // sensors.ir_integrate: a share of the reading is the sensitivity-weighted mean over the cone
    const double level = p.ir_integrate > 0 ? (1 - p.ir_integrate) * peak + p.ir_integrate * sum / weight_sum : peak;
    double r = 1023 * level;
    if (r > 0 && p.ir_noise_sd > 0) r += noise.normal(0, p.ir_noise_sd);
    out.reading[i] = r > 0 ? std::clamp(std::round(r), 1.0, 1023.0) : 0.0;
  }
}

void read_ambient(const WorldParams& p, double x, double y, double heading, double body_radius, double z,
                  Rng& noise, std::array<double, robot::kAmbientCount>& out) {
  for (int i = 0; i < robot::kAmbientCount; ++i) {
    const double a = heading + kSensorAngles[i];
    const double sx = x + body_radius * std::cos(a), sy = y + body_radius * std::sin(a);
    const double lx = p.nest_x - sx, ly = p.nest_y - sy, lz = p.light_height - z;
    const double d2 = std::max(lx * lx + ly * ly + lz * lz, 1e-6);
    const double cosang = (lx * std::cos(a) + ly * std::sin(a)) / std::sqrt(d2);
    const double L = p.light_intensity * (0.15 + 0.85 * std::max(0.0, cosang)) / d2;
    double r = p.ambient_base + (1023 - p.ambient_base) * L / (1 + L);
    if (p.ambient_noise_sd > 0) r += noise.normal(0, p.ambient_noise_sd);
    out[i] = std::clamp(std::round(r), 0.0, 1023.0);
  }
}

CameraScratch::CameraScratch(const WorldParams& p)
    : hits(static_cast<std::size_t>(kW) * kMaxHits),
      hit_count(kW),
      col_tan(kW),
      row_tan(kH),
      floor_level(kH),
      base(kH) {
  for (int c = 0; c < kW; ++c) col_tan[c] = (kW / 2.0 - (c + 0.5)) / kFocal;
  for (int r = 0; r < kH; ++r) {
    row_tan[r] = (p.camera_horizon_row - (r + 0.5)) / kFocal;
    const double depth = row_tan[r] < 0 ? p.camera_height / -row_tan[r] : 1e9;
    floor_level[r] = static_cast<float>(p.floor_level / (1 + depth / p.shade_distance));
    base[r] = static_cast<std::uint8_t>(row_tan[r] < 0 ? floor_level[r] : p.background_level);
  }
  // noise[i] = sd * Phi^-1((i + 0.5) / 256), by bisection on the normal CDF
  for (int i = 0; i < 256; ++i) {
    const double target = (i + 0.5) / 256;
    double lo = -6, hi = 6;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < target ? lo : hi) = mid;
    }
    noise[i] = static_cast<std::int16_t>(std::lround(p.pixel_noise_sd * 0.5 * (lo + hi)));
  }
}

namespace {
// Insert keeping the list sorted by depth; when full, the farthest is dropped.
void insert_hit(CameraScratch::Hit* list, int& n, const CameraScratch::Hit& h) {
  int i = n < CameraScratch::kMaxHits ? n++ : CameraScratch::kMaxHits - 1;
  if (i == CameraScratch::kMaxHits - 1 && n == CameraScratch::kMaxHits && list[i].depth < h.depth) return;
  while (i > 0 && list[i - 1].depth > h.depth) {
    list[i] = list[i - 1];
    --i;
  }
  list[i] = h;
}
}  // namespace

void CameraScratch::fill_noise_pool(Rng& rng) {
  noise_pool.resize(kNoisePool);
  for (std::size_t i = 0; i < kNoisePool; i += 8) {
    std::uint64_t b = rng.next();
    for (int q = 0; q < 8; ++q, b >>= 8) noise_pool[i + q] = noise[b & 0xFF];
  }
}

void render_camera(const WorldParams& p, const Scene& s, double cam_x, double cam_y, double heading, Rng& noise,
                   CameraScratch& cs, std::uint8_t* image) {
  const double ch = std::cos(heading), sh = std::sin(heading);
  const double zc = p.camera_height;
  const double two_pi = 2 * kPi;
  // walls: one hit per column
  for (int c = 0; c < kW; ++c) {
    const double u = cs.col_tan[c];
    const double inv = 1 / std::sqrt(1 + u * u);
    const double dx = (ch - sh * u) * inv, dy = (sh + ch * u) * inv;
    const double depth = ray_walls(cam_x, cam_y, dx, dy, s.size) * inv;
    const float level = static_cast<float>(p.wall_level / (1 + depth / p.shade_distance));
    cs.hit_count[c] = 0;
    insert_hit(&cs.hits[static_cast<std::size_t>(c) * CameraScratch::kMaxHits], cs.hit_count[c],
               {static_cast<float>(depth), 0.0f, static_cast<float>(s.wall_height), level, level, 0.0f, 0.0f, 0});
  }
  // objects: only the columns their footprint can cover
  for (int j = 0; j < s.count; ++j) {
    const SceneObject& o = s.objects[j];
    const double rx = o.x - cam_x, ry = o.y - cam_y;
    const double fwd = rx * ch + ry * sh, lat = -rx * sh + ry * ch;  // camera frame
    if (fwd < -o.r) continue;
    int c0 = 0, c1 = kW - 1;
    if (fwd > o.r * 1.01) {
      const double dist = std::sqrt(fwd * fwd + lat * lat);
      const double phi = std::atan2(lat, fwd), half = std::asin(std::min(1.0, o.r / dist));
      if (phi - half > 0.5 * kPi || phi + half < -0.5 * kPi) continue;
      const double hi = std::min(phi + half, 1.5), lo = std::max(phi - half, -1.5);
      c0 = std::max(0, static_cast<int>(std::floor(kW / 2.0 - std::tan(hi) * kFocal - 1)));
      c1 = std::min(kW - 1, static_cast<int>(std::ceil(kW / 2.0 - std::tan(lo) * kFocal + 1)));
    }
    const bool textured = o.texture > 0;
    const double band_scale = textured ? p.stripe_bands / (o.zhi - o.zlo) : 0;
    for (int c = c0; c <= c1; ++c) {
      const double u = cs.col_tan[c];
      const double inv = 1 / std::sqrt(1 + u * u);
      const double dx = (ch - sh * u) * inv, dy = (sh + ch * u) * inv;
      const double t = ray_circle(cam_x, cam_y, dx, dy, o.x, o.y, o.r);
      if (t < 0) continue;
      const double hx = cam_x + t * dx - o.x, hy = cam_y + t * dy - o.y;
      const double cos_inc = std::max(0.0, -(hx * dx + hy * dy) / o.r);
      const double depth = std::max(t * inv, 1e-3);
      const double level = p.object_albedo * (0.85 + 0.15 * cos_inc) / (1 + depth / p.shade_distance);
      int odd = 0;
      if (textured) {
        double a = std::atan2(hy, hx) - o.yaw;
        a -= two_pi * std::floor(a / two_pi);
        odd = static_cast<int>(a / two_pi * p.stripe_sectors) & 1;
      }
      const double dark = textured ? level * (1 - p.stripe_depth * o.texture) : level;
      insert_hit(&cs.hits[static_cast<std::size_t>(c) * CameraScratch::kMaxHits], cs.hit_count[c],
                 {static_cast<float>(depth), static_cast<float>(o.zlo), static_cast<float>(o.zhi),
                  static_cast<float>(level), static_cast<float>(dark), static_cast<float>(band_scale),
                  static_cast<float>(o.zlo), odd});
    }
  }
  // rows, painter's order: the floor / background, then hits from far to near over the rows whose
  // elevation at the hit's depth lies within its height range (the nearest covering hit wins)
  for (int r = 0; r < kH; ++r) std::memset(image + r * kW, cs.base[r], kW);  // row-wise, not column by column
  for (int c = 0; c < kW; ++c) {
    const CameraScratch::Hit* list = &cs.hits[static_cast<std::size_t>(c) * CameraScratch::kMaxHits];
    for (int k = cs.hit_count[c] - 1; k >= 0; --k) {
      const CameraScratch::Hit& h = list[k];
      // row r sees elevation tan v_r = (camera.horizon_row - r - 0.5) / f; covered if zlo <= zc + v_r depth <= zhi
      const double v_top = (h.zhi - zc) / h.depth, v_bot = (h.zlo - zc) / h.depth;
      const int r0 = std::max(0, static_cast<int>(std::ceil(p.camera_horizon_row - 0.5 - kFocal * v_top)));
      const int r1 = std::min(kH - 1, static_cast<int>(std::floor(p.camera_horizon_row - 0.5 - kFocal * v_bot)));
      const auto lit = static_cast<std::uint8_t>(std::clamp(h.level, 0.0f, 255.0f));
      if (h.band_scale <= 0) {
        for (int r = r0; r <= r1; ++r) image[r * kW + c] = lit;
        continue;
      }
      const auto dark = static_cast<std::uint8_t>(std::clamp(h.dark, 0.0f, 255.0f));
      for (int r = r0; r <= r1; ++r) {
        const double z = zc + cs.row_tan[r] * h.depth;
        const int band = static_cast<int>((z - h.z0) * h.band_scale);
        image[r * kW + c] = ((band & 1) ^ h.sector_odd) != 0 ? dark : lit;
      }
    }
  }
  // pixel noise: a window of the world's noise pool at a random offset (vectorizable add)
  if (p.pixel_noise_sd > 0 && !cs.noise_pool.empty()) {
    const std::int16_t* n = cs.noise_pool.data() + noise.below(cs.noise_pool.size() - kW * kH);
    for (int i = 0; i < kW * kH; ++i) image[i] = static_cast<std::uint8_t>(std::clamp(image[i] + n[i], 0, 255));
  }
}

}  // namespace categorize::world::detail
