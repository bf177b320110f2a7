// Run-level tables from synthetic trials: the Fig 7 cumulative means and sds, trials.csv.
#include "experiment/summary.h"

#include <gtest/gtest.h>

using namespace categorize::experiment;

namespace {

TrialResult trial(int index, const std::vector<std::string>& plain_outcomes) {
  TrialResult t;
  t.index = index;
  t.seed = 100 + index;
  t.steps = 1000;
  int n = 0;
  for (const auto& o : plain_outcomes) {
    Encounter x;
    x.index = ++n;
    x.kind_index = n;
    x.kind = "plain";
    x.outcome = o;
    t.encounters.push_back(x);
  }
  return t;
}

Experiment small_experiment() {
  Experiment e = load_experiment(std::nullopt);
  e.run.stop_encounters = 3;
  return e;
}

}  // namespace

TEST(Summary, CumulativeMeansAndSampleSd) {
  const auto e = small_experiment();
  // trial 0 explores, explores, ignores; trial 1 explores, ignores, ignores
  const std::vector<TrialResult> trials = {trial(0, {"explored", "collected", "ignored"}),
                                           trial(1, {"explored", "ignored", "ignored"})};
  EXPECT_EQ(cumulative_csv(e, trials),
            "plain_encounter,explored_mean,explored_sd,ignored_mean,ignored_sd\n"
            "1,1,0,0,0\n"
            "2,1.5,0.707107,0.5,0.707107\n"
            "3,1.5,0.707107,1.5,0.707107\n");
}

TEST(Summary, RowsNoTrialReachedAreLeftOut) {
  auto e = small_experiment();
  e.run.stop_encounters = 5;
  // trial 1 stopped (step cap) after one plain encounter, trial 0 after three: rows 1-3 only,
  // each over the trials that reached it
  const std::vector<TrialResult> trials = {trial(0, {"explored", "collected", "ignored"}), trial(1, {"ignored"})};
  EXPECT_EQ(cumulative_csv(e, trials),
            "plain_encounter,explored_mean,explored_sd,ignored_mean,ignored_sd\n"
            "1,0.5,0.707107,0.5,0.707107\n"
            "2,2,0,0,0\n"
            "3,2,0,1,0\n");
  Experiment s = load_experiment(std::nullopt, {"experiment.model=smm"});
  auto failed = trial(0, {"grasped"});
  failed.status = "failed";
  EXPECT_EQ(table1_csv(s, {failed}), "measure,peg,phase,mean,sd\n");
}

TEST(Summary, HeadlineSaysNoDataForEncountersNoTrialReached) {
  const auto e = small_experiment();
  const auto h = headline(e, {trial(0, {"explored", "ignored"})});
  EXPECT_NE(h.find("  plain encounters 1-5 explored: 50 % (paper: all)\n"), std::string::npos) << h;
  EXPECT_NE(h.find("  first plain encounter ignored: #2.0 on average, 1 of 1 trials"), std::string::npos) << h;
  EXPECT_NE(h.find("  plain encounters 13+ explored: no data ("), std::string::npos) << h;
  EXPECT_NE(h.find("  conductive encounters 11+ collected: no data ("), std::string::npos) << h;
}

TEST(Summary, TrialsTableCountsEachKindAndOutcome) {
  const auto e = small_experiment();
  auto t = trial(0, {"explored", "ignored", "ignored"});
  t.status = "failed";
  t.reason = "step cap 30000 reached, flagged";
  EXPECT_EQ(trials_csv(e, {t}),
            "trial,seed,steps,status,reason,conductive_explored,conductive_collected,conductive_ignored,"
            "plain_explored,plain_collected,plain_ignored\n"
            "0,100,1000,failed,\"step cap 30000 reached, flagged\",0,0,0,1,0,2\n");
}

TEST(Summary, EncountersRoundTripThroughTheirCsvRows) {
  const std::string rows = "3,99,1,1,120,7,plain,explored\n3,99,2,1,300,2,conductive,collected\n";
  const auto v = parse_encounters(rows);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].kind, "conductive");
  EXPECT_EQ(v[1].outcome, "collected");
  EXPECT_EQ(v[1].step, 300);
  EXPECT_EQ(v[0].object, 7);
}
