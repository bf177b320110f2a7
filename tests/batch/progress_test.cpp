#include "batch/pool.h"

#include <gtest/gtest.h>

using namespace categorize::batch;

// 4 trials on 2 jobs: one finished after 1000 steps, the two running ones have 1500 between them,
// at 250 steps/s: 4000 steps expected, 1500 left, 6 s (counting finished trials, 30 s)
TEST(Progress, TheEtaCountsTheStepsLeftAtTheSpeedSoFar) {
  Progress p;
  p.total = 4;
  p.done = 1;
  p.finished_steps = 1000;
  p.steps = 2500;
  EXPECT_DOUBLE_EQ(eta_seconds(p, 10.0), 6.0);
}

TEST(Progress, TheEtaLeavesOutTrialsFinishedBeforeAResume) {
  Progress p;
  p.total = 10;
  p.already = 8;
  p.done = 1;
  p.finished_steps = 1000;
  p.steps = 1500;
  EXPECT_DOUBLE_EQ(eta_seconds(p, 3.0), 1.0);
}

TEST(Progress, TheEtaIsUnknownUntilATrialFinishesAndNeverNegative) {
  Progress p;
  p.total = 2;
  p.steps = 500;
  EXPECT_LT(eta_seconds(p, 1.0), 0);
  p.done = 1;
  p.finished_steps = 100;  // the running trial is longer than the finished one
  EXPECT_DOUBLE_EQ(eta_seconds(p, 1.0), 0.0);
}

TEST(Progress, DurationsReadAsSecondsMinutesOrHours) {
  EXPECT_EQ(format_duration(42.4), "42s");
  EXPECT_EQ(format_duration(125), "2m05s");
  EXPECT_EQ(format_duration(7260), "2h01m");
}
