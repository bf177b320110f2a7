// tests/smm/toy_arena.h: a kinematic stand-in for the ODE world, for the [S] model's own tests.
// Unicycle robot (wheel base 53 mm, body radius 27.5 mm), square arena with walls, upright pegs
// that block the robot, IR with the world's law (1023 (1 - d/range)^2 over the 17-beam Gaussian cone, noise),
// an arm / gripper that follow their targets at bounded speed, and a "too heavy" rule by peg
// radius (the arm stays down on a large peg). Not physics: only enough to close the loop.
#pragma once
#include "core/random.h"
#include "models/smm/processes.h"
#include "robot/interface.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace categorize::smm::toy {

struct Peg {
  double x, y, r;
  bool large;
};

class Arena {
 public:
  static constexpr double kBody = 0.0275, kRange = 0.04, kBase = 0.053, kSize = 1.0;

  Arena(int small, int large, std::uint64_t seed) : rng_(seed) {
    for (int i = 0; i < small + large; ++i) pegs_.push_back(free_peg(i >= small));
    x_ = 0.5;
    y_ = 0.5;
    heading_ = rng_.uniform(-3.14, 3.14);
    while (blocked(x_, y_)) {
      x_ = rng_.uniform(0.1, 0.9);
      y_ = rng_.uniform(0.1, 0.9);
    }
  }

  const std::vector<Peg>& pegs() const { return pegs_; }
  int held() const { return held_; }
  double x() const { return x_; }
  double y() const { return y_; }

  // nearest peg and its surface gap to the robot body
  int nearest(double& gap) const {
    int best = -1;
    gap = 1e9;
    for (int i = 0; i < static_cast<int>(pegs_.size()); ++i) {
      const double g = std::hypot(pegs_[i].x - x_, pegs_[i].y - y_) - kBody - pegs_[i].r;
      if (g < gap) {
        gap = g;
        best = i;
      }
    }
    return best;
  }

  robot::Observation observe() {
    robot::Observation o;
    for (int i = 0; i < 8; ++i) {
      const double a0 = heading_ + kSensorBearing[i];
      const double sx = x_ + kBody * std::cos(a0), sy = y_ + kBody * std::sin(a0);
      double best = 0;
      for (int k = -8; k <= 8; ++k) {  // the world's IR law: 17 beams over +-2 cone, 2^-(u^2)
        const double u = k / 4.0;
        const double ang = a0 + u * 0.35, dx = std::cos(ang), dy = std::sin(ang);
        double t = wall_distance(sx, sy, dx, dy);
        for (int j = 0; j < static_cast<int>(pegs_.size()); ++j) {
          if (j == held_ && lifted_) continue;
          const double fx = sx - pegs_[j].x, fy = sy - pegs_[j].y;
          const double b = fx * dx + fy * dy, c = fx * fx + fy * fy - pegs_[j].r * pegs_[j].r;
          const double disc = b * b - c;
          if (disc < 0) continue;
          const double tj = -b - std::sqrt(disc);
          if (tj >= 0 && tj < t) t = tj;
        }
        if (t > kRange) continue;
        const double wk = std::exp2(-u * u);
        best = std::max(best, wk * std::pow(1 - t / kRange, 2.0));
      }
      o.ir[i] = best > 0 ? std::clamp(1023 * best + rng_.normal(0, 10), 0.0, 1023.0) : 0.0;
    }
    for (auto& a : o.ambient) a = 100 + rng_.normal(0, 2);
    o.arm = arm_;
    o.gripper = gripper_;
    o.barrier = (held_ >= 0 || in_fingers() >= 0) ? 255 : 0;
    o.weight = (held_ >= 0 && lifted_) ? 150 : 0;
    return o;
  }

  void step(const robot::Command& c, double dt = 0.1) {
    // arm and gripper servos; a large peg in the closed gripper keeps the arm down
    const bool heavy = held_ >= 0 && pegs_[held_].large;
    arm_ += std::clamp(c.arm - arm_, -25.0, 25.0);
    if (heavy) arm_ = std::max(arm_, 245.0);
    gripper_ += std::clamp(c.gripper - gripper_, -60.0, 60.0);
    if (held_ < 0 && gripper_ > 200) held_ = in_fingers();
    if (held_ >= 0 && gripper_ < 100) {
      held_ = -1;
      lifted_ = false;
    }
    lifted_ = held_ >= 0 && !heavy && arm_ < 160;
    // unicycle; a move into a wall is refused (the robot stalls); pegs in the way are pushed
    const double v = 0.5 * (c.wheel_speed[0] + c.wheel_speed[1]);
    const double w = (c.wheel_speed[1] - c.wheel_speed[0]) / kBase;
    const double h = heading_ + w * dt;
    const double nx = x_ + v * std::cos(h) * dt, ny = y_ + v * std::sin(h) * dt;
    heading_ = h;
    if (!blocked(nx, ny)) {
      x_ = nx;
      y_ = ny;
    } else if (!(nx < kBody || ny < kBody || nx > kSize - kBody || ny > kSize - kBody)) {
      bool ok = true;
      std::vector<Peg> moved = pegs_;
      for (int i = 0; i < static_cast<int>(moved.size()); ++i) {
        if (i == held_) continue;
        Peg& q = moved[i];
        const double d = std::hypot(q.x - nx, q.y - ny), need = kBody + q.r + 1e-4;
        if (d >= need) continue;
        q.x = nx + (q.x - nx) / d * need;
        q.y = ny + (q.y - ny) / d * need;
        ok = ok && q.x > q.r && q.y > q.r && q.x < kSize - q.r && q.y < kSize - q.r;
      }
      if (ok) {
        pegs_ = moved;
        x_ = nx;
        y_ = ny;
      }
    }
    if (held_ >= 0 && lifted_) {  // carried peg moves with the gripper
      pegs_[held_].x = x_ + (kBody + 0.012) * std::cos(heading_);
      pegs_[held_].y = y_ + (kBody + 0.012) * std::sin(heading_);
    }
  }

  // the harness's "remove the peg from the gripper": it reappears at a free place
  void take_held() {
    if (held_ < 0) return;
    const bool large = pegs_[held_].large;
    const int i = held_;
    held_ = -1;
    lifted_ = false;
    pegs_[i] = free_peg(large);
  }

 private:
  int in_fingers() const {
    if (arm_ < 240) return -1;
    for (int i = 0; i < static_cast<int>(pegs_.size()); ++i) {
      const double dx = pegs_[i].x - x_, dy = pegs_[i].y - y_;
      const double ahead = dx * std::cos(heading_) + dy * std::sin(heading_);
      const double side = -dx * std::sin(heading_) + dy * std::cos(heading_);
      if (ahead > kBody && ahead < kBody + 0.035 && std::fabs(side) < 0.012) return i;
    }
    return -1;
  }
  bool blocked(double x, double y) const {
    if (x < kBody || y < kBody || x > kSize - kBody || y > kSize - kBody) return true;
    for (int i = 0; i < static_cast<int>(pegs_.size()); ++i) {
      if (i == held_) continue;
      if (std::hypot(pegs_[i].x - x, pegs_[i].y - y) < kBody + pegs_[i].r) return true;
    }
    return false;
  }
  Peg free_peg(bool large) {
    for (;;) {
      Peg p{rng_.uniform(0.08, 0.92), rng_.uniform(0.08, 0.92), large ? 0.015 : 0.0075, large};
      bool ok = std::hypot(p.x - x_, p.y - y_) > kBody + p.r + 0.05;
      for (const Peg& q : pegs_) ok = ok && std::hypot(p.x - q.x, p.y - q.y) > p.r + q.r + 0.09;
      if (ok) return p;
    }
  }
  double wall_distance(double sx, double sy, double dx, double dy) const {
    double t = 1e9;
    if (dx > 1e-12) t = std::min(t, (kSize - sx) / dx);
    if (dx < -1e-12) t = std::min(t, -sx / dx);
    if (dy > 1e-12) t = std::min(t, (kSize - sy) / dy);
    if (dy < -1e-12) t = std::min(t, -sy / dy);
    return t;
  }

  Rng rng_;
  std::vector<Peg> pegs_;
  double x_ = 0.5, y_ = 0.5, heading_ = 0;
  double arm_ = 128, gripper_ = 0;
  int held_ = -1;
  bool lifted_ = false;
};

}  // namespace categorize::smm::toy
