#include "batch/pool.h"

#include <gtest/gtest.h>

#include <memory>

using namespace categorize::batch;

namespace {

// a job of `total` trials, `already` of them finished before this call, `done` since, whose
// finished trials ran `finished_steps` of the `steps` run so far
std::unique_ptr<Progress> progress(std::size_t total, std::size_t already, int done, long finished_steps, long steps) {
  auto p = std::make_unique<Progress>();
  p->total = total, p->already = already, p->done = done, p->finished_steps = finished_steps, p->steps = steps;
  return p;
}

}  // namespace

// 4 trials on 2 jobs: one finished after 1000 steps, the two running ones have 1500 between them,
// at 250 steps/s: 4000 steps expected, 1500 left, 6 s (counting finished trials, 30 s)
TEST(Progress, TheEtaCountsTheStepsLeftAtTheSpeedSoFar) {
  EXPECT_DOUBLE_EQ(eta_seconds(*progress(4, 0, 1, 1000, 2500), 10.0), 6.0);
}

TEST(Progress, TheEtaLeavesOutTrialsFinishedBeforeAResume) {
  EXPECT_DOUBLE_EQ(eta_seconds(*progress(10, 8, 1, 1000, 1500), 3.0), 1.0);
}

TEST(Progress, TheEtaIsUnknownUntilATrialFinishesAndNeverNegative) {
  EXPECT_LT(eta_seconds(*progress(2, 0, 0, 0, 500), 1.0), 0);
  // the running trial is longer than the finished one
  EXPECT_DOUBLE_EQ(eta_seconds(*progress(2, 0, 1, 100, 500), 1.0), 0.0);
}

TEST(Progress, DurationsReadAsSecondsMinutesOrHours) {
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(125), "2m05s");
  EXPECT_EQ(format_duration(7260), "2h01m");
}
