// The tuner finds the known optimum of a cheap synthetic objective through the same search
// code `categorize tune` uses; bad --param specs get exact messages.
#include "tuning/tuner.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace categorize;
using namespace categorize::tuning;

namespace {

// a shifted quadratic bowl with its minimum 0.25 at (0.3, 0.7, 0.2, 0.05)
double bowl(const std::vector<double>& x) {
  const double c[] = {0.3, 0.7, 0.2, 0.05};
  double s = 0.25;
  for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - c[i]) * (x[i] - c[i]) * (1.0 + i);
  return s;
}

std::vector<Param> box() {
  return {{"a", 0.01, 0.99, 0.5}, {"b", 0.01, 0.99, 0.5}, {"c", 0.0, 1.0, 0.5}, {"d", 0.0, 0.5, 0.25}};
}

}  // namespace

class Algorithms : public ::testing::TestWithParam<std::string> {};

TEST_P(Algorithms, FindTheKnownOptimum) {
  int calls = 0;
  const auto r = search(box(), GetParam(), 400, 1, bowl, [&](int, const std::vector<double>&, double) { ++calls; },
                        [] { return false; });
  EXPECT_EQ(calls, r.evals);
  EXPECT_LE(r.evals, 400);
  EXPECT_NEAR(r.best_value, 0.25, 2e-3) << GetParam();
  EXPECT_NEAR(r.best[0], 0.3, 0.05) << GetParam();
  EXPECT_NEAR(r.best[1], 0.7, 0.05) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Tuner, Algorithms,
                         ::testing::Values("sbplx", "neldermead", "direct_l", "bobyqa", "cobyla", "crs2"));

TEST(Tuner, SameSeedSameEvaluations) {
  std::vector<double> first, second;
  search(box(), "crs2", 60, 9, bowl, [&](int, const std::vector<double>& x, double) { first.push_back(x[0]); },
         [] { return false; });
  search(box(), "crs2", 60, 9, bowl, [&](int, const std::vector<double>& x, double) { second.push_back(x[0]); },
         [] { return false; });
  EXPECT_EQ(first, second);
}

TEST(Tuner, StopsWhenAskedAndKeepsTheBestSoFar) {
  int calls = 0;
  const auto r = search(box(), "sbplx", 400, 1, bowl, [&](int, const std::vector<double>&, double) { ++calls; },
                        [&] { return calls >= 5; });
  EXPECT_EQ(r.evals, 5);
  EXPECT_TRUE(r.interrupted);
  EXPECT_LT(r.best_value, bowl({0.5, 0.5, 0.5, 0.25}) + 1e-12);
}

namespace {
std::string problem(const std::vector<std::string>& specs) {
  const auto e = experiment::load_experiment(std::nullopt);
  try {
    parse_params(e, specs);
  } catch (const experiment::BadInput& b) {
    return b.problems().front().format();
  }
  return "";
}
}  // namespace

TEST(Tuner, BadParamSpecs) {
  EXPECT_EQ(problem({"model.beta=0.9:0.2"}), "--param model.beta=0.9:0.2: LOW 0.9 must be below HIGH 0.2");
  EXPECT_EQ(problem({"model.beta=0:0.9"}),
            "--param model.beta=0:0.9: 0 is outside the allowed range of model.beta (a number (0, 1))");
  EXPECT_EQ(problem({"model.bta=0.1:0.9"}),
            "--param model.bta=0.1:0.9: model.bta is not a key of this experiment (see categorize validate)");
  EXPECT_EQ(problem({"model.beta"}), "--param model.beta: expected NAME=LOW:HIGH[:START], e.g. model.beta=0.2:0.9");
  EXPECT_EQ(problem({"model.beta=a:0.9"}), "--param model.beta=a:0.9: \"a\" is not a number");
  EXPECT_EQ(problem({"model.beta=0.2:0.9:0.95"}), "--param model.beta=0.2:0.9:0.95: START 0.95 is outside [0.2, 0.9]");
  EXPECT_EQ(problem({"model.reentry=0:1"}),
            "--param model.reentry=0:1: model.reentry is not numeric (allowed: true or false)");
  EXPECT_EQ(problem({"model.beta=0.2:0.9", "model.beta=0.3:0.8"}), "--param model.beta=0.3:0.8: model.beta is given twice");
  EXPECT_EQ(problem({"experiment.trials=1:5"}),
            "--param experiment.trials=1:5: experiment.trials is set by tune itself (--trials, --seed), not searched");
  EXPECT_EQ(problem({"model.beta=0.2:0.9"}), "");
}

TEST(Tuner, DefaultParamsAreTheModelsLearningConstants) {
  const auto e = experiment::load_experiment(std::nullopt);
  const auto p = parse_params(e, {});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].key, "model.alpha");
  EXPECT_EQ(p[3].key, "model.epsilon");
  for (const auto& x : p) EXPECT_LT(x.low, x.high);
  // the search starts from the experiment's current values, inside half..twice them
  EXPECT_EQ(p[1].start, e.reentrant.beta);
  EXPECT_EQ(p[1].low, e.reentrant.beta / 2);
  EXPECT_LT(p[1].high, 1.0);
  EXPECT_EQ(p[2].start, e.reentrant.eta);
  EXPECT_EQ(p[2].high, 2 * e.reentrant.eta);
  const auto q = parse_params(e, {"model.beta=0.2:0.5"});
  EXPECT_EQ(q[0].start, 0.5);  // the current value clamped into the bounds
}

TEST(Tuner, ObjectivesOfSyntheticTrials) {
  const auto e = experiment::load_experiment(std::nullopt);
  experiment::TrialResult t;
  for (int k = 1; k <= 12; ++k) {
    experiment::Encounter plain;
    plain.kind = "plain", plain.kind_index = k, plain.outcome = k <= 10 ? "explored" : k == 11 ? "ignored" : "explored";
    experiment::Encounter cond;
    cond.kind = "conductive", cond.kind_index = k, cond.outcome = k == 12 ? "explored" : "collected";
    t.encounters.push_back(plain);
    t.encounters.push_back(cond);
  }
  // after the burn-in of 10 of each kind: plain 11 ignored (right), plain 12 explored (error),
  // conductive 11 collected (right), conductive 12 explored (error): 2 errors of 4
  EXPECT_DOUBLE_EQ(objective_value(e, "categorization_error", {t}), 0.5);
  t.status = "failed";
  EXPECT_EQ(objective_value(e, "categorization_error", {t}), kPenalty);
  EXPECT_THROW(objective_value(e, "misgrasp", {t}), experiment::BadInput);
}
