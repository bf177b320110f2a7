// tests/smm/encounter_probe.cpp: development probe (not a test). Runs trial K of an [S] experiment
// exactly as the harness does (same world, layout and model seeds, same protocol) and prints one
// line per encounter with what happened in it, to find out why encounters end without a grasp.
// The encounter definition is a copy of the harness's EncounterBook (src/experiment/trial.cpp):
// starts when a peg's centre is within encounter.attend_distance and encounter.attend_angle of the
// robot's heading, ends beyond encounter.leave_distance or when the gripper closes on another peg.
// Ground truth is used for the printout only.
// Usage: smm_encounter_probe EXPERIMENT.toml [trial=0] [phases=1|3] [key=value ...]
//   per encounter: phase kind steps_around duration Qmax Lmax attempts(orient starts) lowered
//   outcome, the peg's displacement (mm), its wall distance, the nearest other peg, the end reason
#include "core/random.h"
#include "experiment/config.h"
#include "models/smm/smm_model.h"
#include "world/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace categorize;

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  world::OdeLibrary lib;
  const int trial = argc > 2 ? std::atoi(argv[2]) : 0;
  const int phases_to_run = argc > 3 ? std::atoi(argv[3]) : 1;
  std::vector<std::string> overrides;
  for (int i = 4; i < argc; ++i) overrides.push_back(argv[i]);
  const auto e = experiment::load_experiment(std::string(argv[1]), overrides);
  const auto seed = trial_seed(static_cast<std::uint64_t>(e.run.seed), static_cast<std::uint64_t>(trial));
  const auto layout = e.run.same_layout ? trial_seed(static_cast<std::uint64_t>(e.run.seed), 0) : seed;
  world::World w(e.world, e.objects, seed, layout);
  smm::SmmModel m(e.smm, stream_seed(seed, 2));
  m.set_learning(false);
  const double size = e.world.arena_size;

  int current = -1, phase = 0, learned = 0;
  long start = 0, circ = 0;
  double qmax = 0, lmax = 0, x0 = 0, y0 = 0;
  int attempts = 0, lowered = 0, last_phase = 0, dir_sum = 0;
  double head_turn = 0, prev_heading = 0;  // signed heading turned over the circling steps before the first grasp movement
  bool gripped = false;
  int measured[8]{};
  std::string chain;
  double in_sum[18]{}, in_last[18]{};  // SMM input summed over the circling steps, and the last one
  const long first_k = std::getenv("SMM_ENC_FIRST") ? std::atol(std::getenv("SMM_ENC_FIRST")) : 13;
  double in_first[18]{};               // ... summed over the first first_k of those steps (SMM_ENC_FIRST, 13)
  double in_pre[18]{};                 // ... summed over the circling steps before the first grasp movement
  long circ_pre = 0;
  double ga_pre[2]{};                  // G and A summed over the circling steps before the first grasp movement
  // SMM_ENC_MAP=FILE appends per encounter: trial phase kind attempts circ-before-first-grasp, the map's normalized
  //   activity summed over those steps / their number (units), the circling trace when the first grasp starts (units);
  //   and at the end lines "W" and "U": the grasp and avoid weights
  FILE* map_out = std::getenv("SMM_ENC_MAP") ? std::fopen(std::getenv("SMM_ENC_MAP"), "a") : nullptr;
  Eigen::VectorXf a_pre = Eigen::VectorXf::Zero(m.map().units()), trace_at_grasp = a_pre;
  // SMM_ENC_INPUTS=FILE appends per encounter: trial phase kind direction circ mean-input(18) last-input(18)
  //   attempts circ-before-first-grasp mean-input-before-first-grasp(18) mean-input-over-the-first-13-of-them(18)
  //   mean G and A (the two association read-outs) before the first grasp
  FILE* inputs = std::getenv("SMM_ENC_INPUTS") ? std::fopen(std::getenv("SMM_ENC_INPUTS"), "a") : nullptr;
  // SMM_ENC_STEPS=FILE appends per step (for offline replay of the map and Eq. 4, docs/variants/s_replay.py):
  //   trial phase learning encounter kind(or -) circling pre-grasp map-gate contact value Q/threshold G F L A input(dim)
  //   preceded by one line "M" with the map's initial weights (dim x units, column by column)
  FILE* steps_out = std::getenv("SMM_ENC_STEPS") ? std::fopen(std::getenv("SMM_ENC_STEPS"), "a") : nullptr;
  if (steps_out) {
    std::fprintf(steps_out, "M");
    const Eigen::MatrixXf& mw = m.map().weights();
    for (Eigen::Index i = 0; i < mw.cols(); ++i)
      for (Eigen::Index d = 0; d < mw.rows(); ++d) std::fprintf(steps_out, " %.9g", mw(d, i));
    std::fprintf(steps_out, "\n");
  }
  int stats[3][2][2]{};  // phase x kind x grasped
  auto open = [&](int i) {
    for (double* v : {in_sum, in_last, in_pre, in_first}) std::fill(v, v + 18, 0.0);
    circ_pre = 0, ga_pre[0] = ga_pre[1] = 0;
    a_pre.setZero(), trace_at_grasp.setZero();
    current = i, start = w.steps(), circ = 0, qmax = lmax = 0, attempts = lowered = 0, gripped = false, dir_sum = 0;
    head_turn = 0;
    chain.clear();
    x0 = w.objects()[i].x, y0 = w.objects()[i].y;
  };
  auto close = [&](const char* why, bool collected) {
    const auto& o = w.objects()[current];
    const bool grasped = collected || gripped;
    double other = 9;
    for (std::size_t j = 0; j < w.objects().size(); ++j)
      if (static_cast<int>(j) != current && w.objects()[j].present)
        other = std::min(other, std::hypot(w.objects()[j].x - x0, w.objects()[j].y - y0));
    const double wall = std::min({x0, y0, size - x0, size - y0});
    const int kind = o.kind;
    std::printf("%6ld %-8s %-5s circ %4ld dur %5ld q %.2f L %.2f att %d low %d %-9s moved %5.1f wall %5.1f other %5.1f dir %+4d "
                "turned %+.3f %-7s %s\n",
                start, phase == 0 ? "before" : phase == 1 ? "learning" : "after", w.kinds()[kind].name.c_str(), circ,
                w.steps() - start, qmax, lmax, attempts, lowered, collected ? "collected" : gripped ? "gripped" : "left",
                1000 * std::hypot(o.x - x0, o.y - y0), 1000 * wall, 1000 * other, dir_sum, head_turn, why, chain.c_str());
    ++stats[phase][kind][grasped ? 1 : 0];
    if (map_out && circ_pre > 0) {
      std::fprintf(map_out, "%d %d %s %d %ld", trial, phase, w.kinds()[kind].name.c_str(), attempts, circ_pre);
      for (float x : a_pre) std::fprintf(map_out, " %.4g", x / static_cast<double>(circ_pre));
      for (float x : trace_at_grasp) std::fprintf(map_out, " %.4g", x);
      std::fprintf(map_out, "\n");
    }
    if (inputs && circ > 0) {
      std::fprintf(inputs, "%d %d %s %d %ld", trial, phase, w.kinds()[kind].name.c_str(), dir_sum > 0 ? 1 : -1, circ);
      for (double x : in_sum) std::fprintf(inputs, " %.3f", x / static_cast<double>(circ));
      for (double x : in_last) std::fprintf(inputs, " %.3f", x);
      // then: attempts, circling steps before the first grasp movement, mean input over them (18)
      std::fprintf(inputs, " %d %ld", attempts, circ_pre);
      for (double x : in_pre) std::fprintf(inputs, " %.3f", circ_pre > 0 ? x / static_cast<double>(circ_pre) : 0.0);
      const long nf = std::min<long>(circ_pre, first_k);  // then: mean input over the first first_k of them (18)
      for (double x : in_first) std::fprintf(inputs, " %.3f", nf > 0 ? x / static_cast<double>(nf) : 0.0);
      for (double x : ga_pre) std::fprintf(inputs, " %.4f", circ_pre > 0 ? x / static_cast<double>(circ_pre) : 0.0);  // then G, A
      std::fprintf(inputs, "\n");
    }
    current = -1;
    if (phase == 1) {
      if (++learned >= e.run.learning_encounters) phase = 2, std::fill(measured, measured + 8, 0);
      return;
    }
    ++measured[kind];
    bool done = true;
    for (std::size_t k = 0; k < w.kinds().size(); ++k) done = done && measured[k] >= e.run.measure_encounters;
    if (done) ++phase, m.set_learning(true), std::fill(measured, measured + 8, 0);
  };
  // SMM_ENC_TRACE=FROM:TO prints every step in that range (SMM_ENC_OUTPUTS=1: also each process's output)
  long trace_from = -1, trace_to = -1;
  const int take_delay = std::getenv("SMM_ENC_TAKE_DELAY") ? std::atoi(std::getenv("SMM_ENC_TAKE_DELAY")) : 1;
  int lifted_steps = 0;
  if (const char* t = std::getenv("SMM_ENC_TRACE")) std::sscanf(t, "%ld:%ld", &trace_from, &trace_to);
  for (long step = 0; step < e.run.max_steps && phase < phases_to_run; ++step) {
    const robot::Observation& obs = w.observation();
    const robot::Command cmd = m.step(obs);
    const auto& p = m.probe();
    if (step >= trace_from && step <= trace_to) {
      const auto pose = w.robot_pose();
      std::printf("t %ld enc %d pose %.3f %.3f %+.2f ir %4.0f %4.0f %4.0f %4.0f %4.0f %4.0f | circ %d dir %+d q %.2f L %.2f ph %d "
                  "| arm %3.0f grip %3.0f bar %3.0f wt %3.0f | cmd %+.3f %+.3f\n",
                  step, current, pose.x, pose.y, pose.heading, obs.ir[0], obs.ir[1], obs.ir[2], obs.ir[3], obs.ir[4],
                  obs.ir[5], p.circling, p.direction, p.q, p.avoid_drive, p.phase, obs.arm, obs.gripper, obs.barrier,
                  obs.weight, cmd.wheel_speed[0], cmd.wheel_speed[1]);
      if (std::getenv("SMM_ENC_OUTPUTS")) {  // each process's (left right) contribution
        const auto& o = m.outputs();
        std::printf("    fwd %+.3f %+.3f avoid %+.3f %+.3f turn %+.3f %+.3f leave %+.3f %+.3f nest %+.3f %+.3f grasp %+.3f %+.3f\n",
                    o.forward.left, o.forward.right, o.avoid.left, o.avoid.right, o.turn.left, o.turn.right,
                    o.leave.left, o.leave.right, o.nest.left, o.nest.right, o.grasp.left, o.grasp.right);
      }
    }
    if (steps_out) {
      std::fprintf(steps_out, "%d %d %d %d %s %d %d %.6g %.6g %.6g %.6g %.6g", trial, phase, phase > 0 ? 1 : 0, current,
                   current >= 0 ? w.kinds()[w.objects()[current].kind].name.c_str() : "-", p.circling ? 1 : 0,
                   current >= 0 && attempts == 0 ? 1 : 0, p.map_gate, p.contact, p.value, p.q / e.smm.q_threshold,
                   p.grasp_assoc);
      std::fprintf(steps_out, " %.6g %.6g %.6g", p.fail_value, p.avoid_drive, p.avoid_assoc);
      for (Eigen::Index d = 0; d < m.input().size(); ++d) std::fprintf(steps_out, " %.6g", m.input()[d]);
      std::fprintf(steps_out, "\n");
    }
    w.step(cmd);
    const auto pose = w.robot_pose();
    const double dheading = std::remainder(pose.heading - prev_heading, 2 * M_PI);
    prev_heading = pose.heading;
    const auto& objects = w.objects();
    if (current >= 0) {
      const auto& o = objects[current];
      if (!o.present) close("gone", false);
      else if (std::hypot(o.x - pose.x, o.y - pose.y) > e.run.leave_distance) close("far", false);
    }
    if (current < 0) {
      double best = e.run.attend_distance;
      int pick = -1;
      for (std::size_t i = 0; i < objects.size(); ++i) {
        const auto& o = objects[i];
        if (!o.present) continue;
        const double d = std::hypot(o.x - pose.x, o.y - pose.y);
        const double b = std::remainder(std::atan2(o.y - pose.y, o.x - pose.x) - pose.heading, 2 * M_PI);
        if (d < best && std::fabs(b) < e.run.attend_angle) best = d, pick = static_cast<int>(i);
      }
      if (pick >= 0) open(pick);
    }
    int gripping = w.held_object();
    if (gripping < 0 && w.observation().gripper > 200) gripping = w.object_between_fingers();
    if (gripping >= 0 && gripping != current) {
      if (current >= 0 && (gripped || !e.run.drop_switched)) close("other", false);  // else dropped, as the harness
      open(gripping);
    }
    if (current >= 0) {
      if (gripping == current) gripped = true;
      if (p.circling) {
        if (attempts == 0) {
          head_turn += dheading, ++circ_pre;
          ga_pre[0] += p.grasp_assoc, ga_pre[1] += p.avoid_assoc;
          a_pre += m.map().normalized();
          for (int d = 0; d < 18 && d < m.input().size(); ++d) in_pre[d] += m.input()[d];
          if (circ_pre <= first_k)
            for (int d = 0; d < 18 && d < m.input().size(); ++d) in_first[d] += m.input()[d];
        }
        ++circ, dir_sum += p.direction;
        for (int d = 0; d < 18 && d < m.input().size(); ++d) in_sum[d] += m.input()[d], in_last[d] = m.input()[d];
      }
      qmax = std::max(qmax, p.q), lmax = std::max(lmax, p.avoid_drive);
      if (p.phase != last_phase) {
        if (p.phase == 1) {  // what is nearest when the grasp starts: this peg (c), another (o), a wall (w)
          if (attempts == 0) trace_at_grasp = m.circling_trace();
          ++attempts;
          double gap = 9;
          int near = -1;
          for (std::size_t j = 0; j < objects.size(); ++j) {
            if (!objects[j].present) continue;
            const double g = std::hypot(objects[j].x - pose.x, objects[j].y - pose.y) -
                             0.5 * w.kinds()[objects[j].kind].diameter;
            if (g < gap) gap = g, near = static_cast<int>(j);
          }
          const double wall = std::min({pose.x, pose.y, size - pose.x, size - pose.y});
          chain += wall < gap ? 'w' : near == current ? 'c' : 'o';
        }
        if (p.phase == 2) ++lowered;
        if (chain.size() < 40) chain += std::to_string(p.phase);
      }
    }
    last_phase = p.phase;
    // the harness takes a lifted peg one step after the lift (take_delay 1); SMM_ENC_TAKE_DELAY=k takes it after k
    // more steps lifted, so that the model receives at least one observation with the weight on
    lifted_steps = w.held_object() >= 0 && w.held_object_lifted() ? lifted_steps + 1 : 0;
    if (lifted_steps > take_delay) {
      lifted_steps = 0;
      w.take_held_object();
      if (current >= 0) close("lifted", true);
    }
  }
  if (map_out) {
    for (const auto* v : {&m.grasp_weights(), &m.avoid_weights()}) {
      std::fprintf(map_out, "%s", v == &m.grasp_weights() ? "W" : "U");
      for (float x : *v) std::fprintf(map_out, " %.4g", x);
      std::fprintf(map_out, "\n");
    }
  }
  for (int ph = 0; ph < 3; ++ph)
    for (int k = 0; k < 2; ++k)
      if (stats[ph][k][0] + stats[ph][k][1])
        std::printf("phase %d %s: grasped %d of %d\n", ph, w.kinds()[k].name.c_str(), stats[ph][k][1],
                    stats[ph][k][0] + stats[ph][k][1]);
}
