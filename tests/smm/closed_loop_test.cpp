// tests/smm/closed_loop_test.cpp: development check of the [S] model in the ODE world (cat_world):
// one trial with the 20 small + 20 large pegs, lifted pegs taken from the gripper (the paper's
// plots), encounters scored from ground truth (scoring only; the model sees Observations).
// Prints the before / after table. SMM_CL_MINUTES scales the training phase (default 50).
#include "encounter_score.h"
#include "models/smm/smm_model.h"
#include "world/world.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace categorize;
using namespace categorize::smm;

namespace {

world::OdeLibrary& ode() {
  static world::OdeLibrary lib;
  return lib;
}

struct InputStats {
  double sum[18]{}, sq[18]{};
  long n = 0;
};
struct Phase {
  InputStats stats[2][2];     // kind x (left, right)
  Eigen::VectorXd act[2][2];  // summed SMM activation while circling
  dev::EncounterScore score;
  int lifted = 0, attempts = 0;
  long steps = 0;
  double trace_max = 0, trace_sum = 0;
  long value_steps = 0;
};

void run(SmmModel& m, world::World& w, long steps, Phase& ph, bool trace) {
  int carried = 0;
  bool was_grasping = false;
  const auto& kinds = w.kinds();
  for (long t = 0; t < steps; ++t) {
    const robot::Observation& o = w.observation();
    const robot::Command c = m.step(o);
    w.step(c);
    ++ph.steps;
    // ground truth for scoring only
    const world::Pose pose = w.robot_pose();
    int nearest = -1;
    double gap = 1e9;
    const auto& objs = w.objects();
    for (int i = 0; i < static_cast<int>(objs.size()); ++i) {
      if (!objs[i].present) continue;
      const double g = std::hypot(objs[i].x - pose.x, objs[i].y - pose.y) - 0.0275 - 0.5 * kinds[objs[i].kind].diameter;
      if (g < gap) {
        gap = g;
        nearest = i;
      }
    }
    const int kind = nearest >= 0 && kinds[objs[nearest].kind].name == "large" ? 1 : 0;
    ph.score.observe(m.probe(), nearest, gap, kind);
    if (m.probe().circling && gap < 0.03) {
      const int side = m.probe().direction > 0 ? 0 : 1;
      auto& st = ph.stats[kind][side];
      for (int d = 0; d < m.input().size(); ++d) {
        st.sum[d] += m.input()[d];
        st.sq[d] += m.input()[d] * m.input()[d];
      }
      ++st.n;
      if (ph.act[kind][side].size() == 0) ph.act[kind][side] = Eigen::VectorXd::Zero(m.map().units());
      ph.act[kind][side] += m.map().normalized().cast<double>();
    }
    if (m.probe().grasping && !was_grasping) ++ph.attempts;
    if (m.probe().value > 0.5) {
      ph.trace_max += m.circling_trace().maxCoeff();
      ph.trace_sum += m.circling_trace().sum();
      ++ph.value_steps;
    }
    was_grasping = m.probe().grasping;
    if (trace && (t % 10 == 0 || std::getenv("SMM_CL_TRACE")[0] == '2'))
      std::printf(
          "t %ld pose %.3f %.3f %.2f ph %d q %.2f L %.2f circ %d gap %.3f k %d ir %.0f %.0f %.0f %.0f "
          "%.0f %.0f | arm %.0f grip %.0f bar %.0f wt %.0f cmd %.3f %.3f\n",
          t, pose.x, pose.y, pose.heading, m.probe().phase, m.probe().q, m.probe().avoid_drive, m.probe().circling, gap,
          kind, o.ir[0], o.ir[1], o.ir[2], o.ir[3], o.ir[4], o.ir[5], o.arm, o.gripper, o.barrier, o.weight,
          c.wheel_speed[0], c.wheel_speed[1]);
    // the paper's plots: a lifted peg is removed from the gripper
    if (w.held_object() >= 0 && w.held_object_lifted()) {
      if (++carried == 10) {
        w.take_held_object();
        ++ph.lifted;
        carried = 0;
      }
    } else {
      carried = 0;
    }
  }
  ph.score.close();
}

}  // namespace

TEST(SmmClosedLoop, OneTrialBeforeAndAfterLearning) {
  ode();
  const double minutes = std::getenv("SMM_CL_MINUTES") ? std::atof(std::getenv("SMM_CL_MINUTES")) : 50.0;
  const bool trace = std::getenv("SMM_CL_TRACE") != nullptr;
  const std::uint64_t seed = std::getenv("SMM_CL_SEED") ? std::strtoull(std::getenv("SMM_CL_SEED"), nullptr, 10) : 1;
  world::World w(world::default_world_params(), world::default_objects_s(), seed);
  SmmParams params = smm_param_table().defaults();
  // SMM_CL_SET="model.key=value,model.key=value" overrides (development sweeps)
  if (const char* set = std::getenv("SMM_CL_SET")) {
    std::string all = set;
    std::size_t pos = 0;
    while (pos < all.size()) {
      std::size_t end = all.find(',', pos);
      if (end == std::string::npos) end = all.size();
      const std::string item = all.substr(pos, end - pos);
      const std::size_t eq = item.find('=');
      const std::string key = item.substr(0, eq);
      const double value = std::atof(item.c_str() + eq + 1);
      const ParamSpec* spec = smm_param_table().find(key);
      ASSERT_NE(spec, nullptr) << key;
      const Value v = spec->kind == Kind::integer ? Value{static_cast<std::int64_t>(value)} : Value{value};
      ASSERT_EQ(smm_param_table().set(params, key, v), "") << key;
      pos = end + 1;
    }
  }
  SmmModel m(params, seed);
  Phase before, training, after;
  const char* names[2] = {"small", "large"};
  const auto t0 = std::chrono::steady_clock::now();
  run(m, w, 6000, before, trace);
  run(m, w, static_cast<long>(minutes * 600), training, false);
  m.set_learning(false);
  run(m, w, 12000, after, false);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("before (first 10 min, learning): attempts %d lifted %d\n%s", before.attempts, before.lifted,
              before.score.table(names).c_str());
  std::printf("training (%.0f min): attempts %d lifted %d\n%s", minutes, training.attempts, training.lifted,
              training.score.table(names).c_str());
  std::printf("after (20 min, learning frozen): attempts %d lifted %d\n%s", after.attempts, after.lifted,
              after.score.table(names).c_str());
  for (int k = 0; k < 2; ++k)
    for (int sd = 0; sd < 2; ++sd) {
      const InputStats& st = before.stats[k][sd];
      std::printf("circling %s %s (n %ld): mean/sd", names[k], sd ? "right" : "left ", st.n);
      for (int d = 0; d < m.input().size(); ++d) {
        const double mu = st.n ? st.sum[d] / st.n : 0, var = st.n ? st.sq[d] / st.n - mu * mu : 0;
        std::printf(" %.2f/%.2f", mu, std::sqrt(std::max(0.0, var)));
      }
      std::printf("\n");
    }
  for (const Phase* ph : {&before, &after}) {
    std::printf("%s: cosine similarity of mean SMM activation while circling (sL sR lL lR):\n",
                ph == &before ? "before" : "after");
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const auto& a = ph->act[i / 2][i % 2];
        const auto& b = ph->act[j / 2][j % 2];
        const double c = a.size() && b.size() ? a.dot(b) / (a.norm() * b.norm() + 1e-12) : 0.0;
        std::printf(" %.3f", c);
      }
      std::printf("\n");
    }
  }
  std::printf("while v > 1/2 in training: %ld steps, mean max trace %.3f, mean trace sum %.3f\n", training.value_steps,
              training.trace_max / std::max(1L, training.value_steps),
              training.trace_sum / std::max(1L, training.value_steps));
  std::printf("|w_grasp| %.3f max %.3f  |w_avoid| %.3f max %.3f  ode messages %ld  wall %.1f s for %ld steps\n",
              m.grasp_weights().norm(), m.grasp_weights().maxCoeff(), m.avoid_weights().norm(),
              m.avoid_weights().maxCoeff(), world::ode_message_count(), secs,
              before.steps + training.steps + after.steps);
  EXPECT_GT(before.score.kind[0].encounters + before.score.kind[1].encounters, 0);
}
