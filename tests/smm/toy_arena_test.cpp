// tests/smm/toy_arena_test.cpp: the [S] model in a closed loop with the kinematic toy arena
// (tests/smm/toy_arena.h), no ODE. Prints the before / training / after encounter table.
#include "toy_arena.h"
#include "encounter_score.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

using namespace categorize;
using namespace categorize::smm;

namespace {

struct Phase {
  dev::EncounterScore score;
  int lifted = 0;
};

void run(SmmModel& m, toy::Arena& arena, long steps, Phase& ph) {
  int carried = 0;
  for (long t = 0; t < steps; ++t) {
    const robot::Observation o = arena.observe();
    const robot::Command c = m.step(o);
    if (std::getenv("SMM_TRACE") && t % std::atol(std::getenv("SMM_TRACE")) == 0)
      std::printf(
          "held %d gap %.4f t %ld pos %.3f %.3f ph %d q %.2f L %.2f circ %d ir %.0f %.0f %.0f %.0f %.0f %.0f %.0f %.0f "
          "cmd %.3f %.3f arm %.0f grip %.0f\n",
          arena.held(),
          [&] {
            double g;
            arena.nearest(g);
            return g;
          }(),
          t, arena.x(), arena.y(), m.probe().phase, m.probe().q, m.probe().avoid_drive, m.probe().circling, o.ir[0],
          o.ir[1], o.ir[2], o.ir[3], o.ir[4], o.ir[5], o.ir[6], o.ir[7], c.wheel_speed[0], c.wheel_speed[1], o.arm,
          o.gripper);
    arena.step(c);
    double gap = 0;
    const int peg = arena.nearest(gap);
    ph.score.observe(m.probe(), peg, gap, peg >= 0 && arena.pegs()[peg].large ? 1 : 0);
    // the paper's plots: a lifted peg is taken from the gripper
    if (arena.held() >= 0 && m.probe().value > 0.5) {
      if (++carried == 10) {
        arena.take_held();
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

// The paper's Table 1 effect is NOT asserted here (it is not reproduced yet, see docs/model-smm.md):
// only that the loop runs, both kinds are met and grasped by the bias, small pegs get lifted, and
// both associations learn from their own value signals (the avoid one only with a failure value:
// model.fail_value_gain, 0 by default, the paper's single value system).
TEST(ToyArena, ClosedLoopRunsAndBothAssociationsLearn) {
  SmmParams p = smm_param_table().defaults();
  p.fail_value_gain = 1;
  SmmModel m(p, 17);
  toy::Arena arena(20, 20, 23);
  Phase before, training, after;
  const char* names[2] = {"small", "large"};
  run(m, arena, 6000, before);
  run(m, arena, 30000, training);
  m.set_learning(false);
  run(m, arena, 12000, after);
  std::printf("before (first 10 min):\n%s", before.score.table(names).c_str());
  std::printf("training (50 min): lifted %d\n%s", training.lifted, training.score.table(names).c_str());
  std::printf("after (20 min, learning frozen):\n%s", after.score.table(names).c_str());
  std::printf("|w_grasp| %.3f max %.3f  |w_avoid| %.3f max %.3f\n", m.grasp_weights().norm(),
              m.grasp_weights().maxCoeff(), m.avoid_weights().norm(), m.avoid_weights().maxCoeff());
  for (const auto* ph : {&before, &training, &after})
    for (int k = 0; k < 2; ++k) EXPECT_GT(ph->score.kind[k].encounters, 3);
  EXPECT_GT(before.score.kind[0].grasps + before.score.kind[1].grasps, 0);  // the bias grasps
  EXPECT_GT(training.lifted, 0);                                            // small pegs lift
  EXPECT_GT(m.grasp_weights().maxCoeff(), 0.0f);                            // v (weight) taught Q
  EXPECT_GT(m.avoid_weights().maxCoeff(), 0.0f);                            // failed lifts taught L
}
