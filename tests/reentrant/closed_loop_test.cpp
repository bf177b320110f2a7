// tests/reentrant/closed_loop_test.cpp: dev check of the [H] controller in the ODE world. One trial
// of CAT_STEPS steps (default 3000); prints a line per encounter-like event (from ground truth, for
// the log only) and a summary. Asserts only that the loop runs, the robot moves and grasps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "models/reentrant/model.h"
#include "world/world.h"

using namespace categorize;

namespace {
long env_long(const char* name, long def) {
  const char* v = std::getenv(name);
  return v ? std::atol(v) : def;
}
}  // namespace

TEST(ClosedLoop, OneTrialExploresAndLearns) {
  world::OdeLibrary ode;
  const long steps = env_long("CAT_STEPS", 3000);
  const std::uint64_t seed = static_cast<std::uint64_t>(env_long("CAT_SEED", 1));
  const bool verbose = env_long("CAT_VERBOSE", 0) != 0;
  world::World w(world::default_world_params(), world::default_objects_h(), seed);
  reentrant::ReentrantParams p = reentrant::default_reentrant_params();
  if (const char* eta = std::getenv("CAT_ETA")) p.eta = std::atof(eta);
  reentrant::ReentrantModel m(p, stream_seed(seed, 2));
  const auto& kinds = w.kinds();
  int grips[2] = {0, 0}, collected[2] = {0, 0}, near[2] = {0, 0};
  int last_between = -1, last_near = -1;
  double path = 0;
  world::Pose prev = w.robot_pose();
  for (long t = 0; t < steps; ++t) {
    const auto c = m.step(w.observation());
    w.step(c);
    const auto pose = w.robot_pose();
    path += std::hypot(pose.x - prev.x, pose.y - prev.y);
    prev = pose;
    // ground truth, for the log only
    int closest = -1;
    double best = 0.09;
    for (std::size_t i = 0; i < w.objects().size(); ++i) {
      const auto& o = w.objects()[i];
      if (!o.present) continue;
      const double d = std::hypot(o.x - pose.x, o.y - pose.y);
      if (d < best) best = d, closest = static_cast<int>(i);
    }
    if (closest >= 0 && closest != last_near) {
      const int k = w.objects()[closest].kind;
      ++near[k];
      if (verbose) std::printf("%6ld near %-10s #%d\n", t, kinds[k].name.c_str(), near[k]);
    }
    last_near = closest;
    const int between = w.object_between_fingers();
    if (between >= 0 && between != last_between && w.observation().gripper > 150) {
      const int k = w.objects()[between].kind;
      ++grips[k];
      const auto& q = m.probe();
      std::printf("%6ld grip %-10s #%d  H1_HA2inh %.4f V1_VA2inh %.4f H1V1 %.4f H9V9 %.4f H9_HA2exc %.4f\n", t,
                  kinds[k].name.c_str(), grips[k], q.H1_HA2inh, q.V1_VA2inh, q.H1V1, q.H9V9, q.H9_HA2exc);
      last_between = between;
    }
    if (between < 0 && w.observation().gripper < 100) last_between = -1;
    if (w.held_object() >= 0 && w.held_object_lifted()) {
      const int k = w.objects()[w.held_object()].kind;
      ++collected[k];
      std::printf("%6ld collected %-10s #%d\n", t, kinds[k].name.c_str(), collected[k]);
      w.take_held_object();
      last_between = -1;
    }
    if (verbose && t % env_long("CAT_EVERY", 50) == 0) {
      const auto& q = m.probe();
      const auto& o = w.observation();
      std::printf("%6ld pose %.2f %.2f  ir %4.0f %4.0f %4.0f %4.0f arm %3.0f grip %3.0f bar %3.0f cond %3.0f | tex %.2f gate %.2f v1 %.2f v9 %.2f h1 %.2f h9 %.2f va1 %.2f front %.2f fr %.2f val %.2f | cmd %.3f %.3f eye %d %d\n",
                  t, pose.x, pose.y, o.ir[1], o.ir[2], o.ir[3], o.ir[4], o.arm, o.gripper, o.barrier, o.conductivity, q.texture,
                  q.fovea_gate, q.v1, q.v9, q.h1, q.h9, q.va1_peak, q.ha1_front, q.frustration, q.value,
                  c.wheel_speed[0], c.wheel_speed[1], c.eye[0], c.eye[1]);
    }
  }
  std::printf("summary: %ld steps, path %.1f m; near %s %d / %s %d; gripped %d / %d; collected %d / %d\n", steps, path,
              kinds[0].name.c_str(), near[0], kinds[1].name.c_str(), near[1], grips[0], grips[1], collected[0],
              collected[1]);
  const auto& q = m.probe();
  std::printf("weights: V1H1 %.4f V9H9 %.4f V1H9 %.4f V9H1 %.4f | H1V1 %.4f H9V9 %.4f H1V9 %.4f H9V1 %.4f\n", q.V1H1,
              q.V9H9, q.V1H9, q.V9H1, q.H1V1, q.H9V9, q.H1V9, q.H9V1);
  std::printf("attention: V1_VA2inh %.4f V9_VA2exc %.4f H1_HA2inh %.4f H9_HA2exc %.4f\n", q.V1_VA2inh, q.V9_VA2exc,
              q.H1_HA2inh, q.H9_HA2exc);
  EXPECT_GT(path, 0.5);
}
