// src/tuning/tuner.h: `categorize tune`: NLopt searches numeric experiment keys (by default
// model.alpha, beta, eta, epsilon) to minimise an objective measured on K seeded trials. Every
// evaluation uses the same K trial seeds (common random numbers); the best point is re-scored
// on K fresh seeds, since the best noisy value is optimistically biased.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/trial.h"

namespace categorize::tuning {

struct Param {
  std::string key;
  double low = 0, high = 0, start = 0;
  bool integer = false;  // the key takes integers: values are rounded
};

struct TuneOptions {
  std::vector<std::string> params;  // NAME=LOW:HIGH[:START]; empty = the model's defaults
  std::string algorithm = "sbplx";
  int max_evals = 30;
  int trials = 4;
  std::string objective;            // "" = the model's default objective
  std::int64_t seed = -1;           // -1 = experiment.seed
  int jobs = 0;
  std::string out;                  // "" = out/<name>-tune
  bool quiet = false;
};

// The algorithms and objectives offered, for --help and messages.
const std::vector<std::string>& algorithm_names();
std::vector<std::string> objective_names(const std::string& model);

// Parses and checks the --param specs against the experiment's keys; throws BadInput.
std::vector<Param> parse_params(const experiment::Experiment& e, const std::vector<std::string>& specs);

// Objective of a set of finished trials (lower is better); `penalty` if any trial failed or
// the value is not finite. Throws BadInput for an objective the model does not have.
double objective_value(const experiment::Experiment& e, const std::string& objective,
                       const std::vector<experiment::TrialResult>& trials);
constexpr double kPenalty = 100.0;

// The search itself, on any function (the tests give it a synthetic one): minimises f over the
// box, calls on_eval after every evaluation. Stops early (forced stop) when stop() is true.
struct SearchResult {
  std::vector<double> best;
  double best_value = 0;
  int evals = 0;
  bool interrupted = false;
};
SearchResult search(const std::vector<Param>& params, const std::string& algorithm, int max_evals,
                    std::uint64_t seed, const std::function<double(const std::vector<double>&)>& f,
                    const std::function<void(int, const std::vector<double>&, double)>& on_eval,
                    const std::function<bool()>& stop);

// The whole command; returns the exit code.
int tune(experiment::Experiment e, const TuneOptions& o);

}  // namespace categorize::tuning
