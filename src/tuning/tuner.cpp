// src/tuning/tuner.cpp
#include "tuning/tuner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <nlopt.hpp>

#include "batch/pool.h"
#include "core/random.h"
#include "output/files.h"

namespace categorize::tuning {

namespace fs = std::filesystem;
using experiment::BadInput;
using experiment::bad_input;
using experiment::Experiment;
using experiment::TrialResult;

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = {"sbplx", "neldermead", "direct_l", "bobyqa", "cobyla", "crs2"};
  return names;
}

std::vector<std::string> objective_names(const std::string& model) {
  if (model == "smm") return {"misgrasp_rate"};
  return {"categorization_error", "fig7_distance"};
}

namespace {

nlopt::algorithm to_nlopt(const std::string& a) {
  if (a == "sbplx") return nlopt::LN_SBPLX;
  if (a == "neldermead") return nlopt::LN_NELDERMEAD;
  if (a == "direct_l") return nlopt::GN_DIRECT_L;
  if (a == "bobyqa") return nlopt::LN_BOBYQA;
  if (a == "cobyla") return nlopt::LN_COBYLA;
  return nlopt::GN_CRS2_LM;
}


double number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || text.empty()) throw bad_input(where, fmt::format("\"{}\" is not a number", text));
  return v;
}

bool gripped(const experiment::Encounter& x) { return x.outcome == "explored" || x.outcome == "collected"; }

// The Fig 7 curve as the paper describes it: every plain object explored up to about the 6th,
// about half of them up to the 12th, then only sensor errors (taken as 5 %).
double fig7_reference_increment(int k) { return k <= 6 ? 1.0 : k <= 12 ? 0.5 : 0.05; }

}  // namespace

std::vector<Param> parse_params(const Experiment& e, const std::vector<std::string>& specs) {
  std::vector<std::string> given = specs;
  if (given.empty()) {
    // [H] and [S] share eta and epsilon; alpha and beta are [H]'s leaky-integrator constants.
    // Bounds: half to twice the current value, inside the key's allowed range.
    for (const char* k : {"model.alpha", "model.beta", "model.eta", "model.epsilon"}) {
      const auto* spec = experiment::find_param(e, k);
      if (!spec) continue;
      const double d = std::get<double>(experiment::get_param(e, k));
      double lo = d / 2, hi = d * 2;
      while (!spec->bounds.contains(hi) && hi > d) hi = 0.5 * (hi + d);
      given.push_back(fmt::format("{}={}:{}", k, lo, hi));
    }
  }
  std::vector<Param> params;
  for (const auto& s : given) {
    const std::string where = "--param " + s;
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw bad_input(where, "expected NAME=LOW:HIGH[:START], e.g. model.beta=0.2:0.9");
    Param p;
    p.key = s.substr(0, eq);
    if (p.key == "experiment.trials" || p.key == "experiment.seed")
      throw bad_input(where, fmt::format("{} is set by tune itself (--trials, --seed), not searched", p.key));
    if (std::any_of(params.begin(), params.end(), [&](const Param& q) { return q.key == p.key; }))
      throw bad_input(where, fmt::format("{} is given twice", p.key));
    const auto* spec = experiment::find_param(e, p.key);
    if (!spec) {
      throw bad_input(where, fmt::format("{} is not a key of this experiment (see categorize validate)", p.key));
    }
    if (spec->kind != Kind::real && spec->kind != Kind::integer)
      throw bad_input(where, fmt::format("{} is not numeric (allowed: {})", p.key, spec->allowed()));
    p.integer = spec->kind == Kind::integer;
    const std::string range = s.substr(eq + 1);
    const auto c1 = range.find(':');
    if (c1 == std::string::npos) throw bad_input(where, "expected NAME=LOW:HIGH[:START], e.g. model.beta=0.2:0.9");
    const auto c2 = range.find(':', c1 + 1);
    p.low = number(range.substr(0, c1), where);
    p.high = number(range.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1), where);
    if (!(p.low < p.high)) throw bad_input(where, fmt::format("LOW {} must be below HIGH {}", p.low, p.high));
    for (double v : {p.low, p.high})
      if (!spec->bounds.contains(v))
        throw bad_input(where, fmt::format("{} is outside the allowed range of {} ({})", v, p.key, spec->allowed()));
    // START defaults to the experiment's current value (clamped into the bounds)
    const Value current = experiment::get_param(e, p.key);
    const double now = std::holds_alternative<double>(current) ? std::get<double>(current)
                                                               : static_cast<double>(std::get<std::int64_t>(current));
    p.start = c2 == std::string::npos ? std::clamp(now, p.low, p.high) : number(range.substr(c2 + 1), where);
    if (p.start < p.low || p.start > p.high)
      throw bad_input(where, fmt::format("START {} is outside [{}, {}]", p.start, p.low, p.high));
    params.push_back(p);
  }
  return params;
}

double objective_value(const Experiment& e, const std::string& objective, const std::vector<TrialResult>& trials) {
  const auto names = objective_names(e.run.model);
  if (std::find(names.begin(), names.end(), objective) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw bad_input("--objective", fmt::format("\"{}\" is not an objective of model {} (allowed: one of: {})",
                                               objective, e.run.model, list));
  }
  for (const auto& t : trials)
    if (t.status != "ok") return kPenalty;
  double value = kPenalty;
  if (objective == "categorization_error") {
    // errors after a burn-in of 10 encounters of each kind: plain explored + conductive not collected
    int errors = 0, counted = 0;
    for (const auto& t : trials)
      for (const auto& x : t.encounters) {
        if (x.kind_index <= 10) continue;
        ++counted;
        errors += x.kind == e.run.stop_kind ? gripped(x) : x.outcome != "collected";
      }
    value = counted ? static_cast<double>(errors) / counted : kPenalty;
  } else if (objective == "fig7_distance") {
    // RMS distance of the mean cumulative explored curve from the paper's Fig 7 description
    double sum = 0;
    for (int k = 1; k <= e.run.stop_encounters; ++k) {
      double reference = 0, measured = 0;
      for (int i = 1; i <= k; ++i) reference += fig7_reference_increment(i);
      for (const auto& t : trials) {
        int seen = 0, explored = 0;
        for (const auto& x : t.encounters)
          if (x.kind == e.run.stop_kind && ++seen <= k) explored += gripped(x);
        measured += explored;
      }
      measured /= static_cast<double>(trials.size());
      sum += (measured - reference) * (measured - reference);
    }
    value = std::sqrt(sum / e.run.stop_encounters);
  } else if (objective == "misgrasp_rate") {
    // after learning: large pegs grasped + small pegs left, per encounter
    int errors = 0, counted = 0;
    for (const auto& t : trials)
      for (const auto& x : t.encounters) {
        if (x.phase != "after") continue;
        ++counted;
        errors += (x.kind == "large") == (x.outcome == "grasped");
      }
    value = counted ? static_cast<double>(errors) / counted : kPenalty;
  }
  return std::isfinite(value) ? value : kPenalty;
}

SearchResult search(const std::vector<Param>& params, const std::string& algorithm, int max_evals, std::uint64_t seed,
                    const std::function<double(const std::vector<double>&)>& f,
                    const std::function<void(int, const std::vector<double>&, double)>& on_eval,
                    const std::function<bool()>& stop) {
  const unsigned n = static_cast<unsigned>(params.size());
  nlopt::opt opt(to_nlopt(algorithm), n);
  std::vector<double> lo(n), hi(n), x(n), step(n);
  for (unsigned i = 0; i < n; ++i) {
    lo[i] = params[i].low, hi[i] = params[i].high, x[i] = params[i].start;
    step[i] = 0.25 * (hi[i] - lo[i]);
  }
  nlopt::srand(seed);  // the stochastic algorithms (crs2) draw from NLopt's generator
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_maxeval(max_evals);
  opt.set_xtol_rel(1e-4);
  if (algorithm != "direct_l" && algorithm != "crs2") opt.set_initial_step(step);
  SearchResult r;
  r.best = x;
  r.best_value = HUGE_VAL;
  struct Context {
    const std::function<double(const std::vector<double>&)>* f;
    const std::function<void(int, const std::vector<double>&, double)>* on_eval;
    const std::function<bool()>* stop;
    SearchResult* r;
    int max_evals;
    nlopt::opt* opt;
  } ctx{&f, &on_eval, &stop, &r, max_evals, &opt};
  opt.set_min_objective(
      [](unsigned, const double* xs, double*, void* data) -> double {
        auto& c = *static_cast<Context*>(data);
        if ((*c.stop)() || c.r->evals >= c.max_evals) {  // maxeval is not a strict cap in NLopt
          c.opt->force_stop();
          return c.r->best_value;
        }
        std::vector<double> point(xs, xs + c.r->best.size());
        const double v = (*c.f)(point);
        ++c.r->evals;
        if (v < c.r->best_value) c.r->best_value = v, c.r->best = point;
        (*c.on_eval)(c.r->evals, point, v);
        return v;
      },
      &ctx);
  double fmin = 0;
  try {
    opt.optimize(x, fmin);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  }
  r.interrupted = stop();
  return r;
}

int tune(Experiment e, const TuneOptions& o) {
  if (o.seed >= 0) e.run.seed = o.seed;
  const auto params = parse_params(e, o.params);
  const std::string objective = o.objective.empty() ? objective_names(e.run.model)[0] : o.objective;
  objective_value(e, objective, {});  // rejects an unknown objective before any trial
  const fs::path out = o.out.empty() ? fs::path("out") / (e.run.name + "-tune") : fs::path(o.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw bad_input(out.string(), fmt::format("cannot create the folder ({})", ec.message()));

  auto with = [&](const std::vector<double>& x) {
    Experiment p = e;
    for (std::size_t i = 0; i < params.size(); ++i) {
      const Value v = params[i].integer ? Value{static_cast<std::int64_t>(std::llround(x[i]))} : Value{x[i]};
      if (auto problem = experiment::set_param(p, params[i].key, v); !problem.empty())
        throw std::runtime_error(params[i].key + ": " + problem);
    }
    return p;
  };
  batch::Progress progress;
  progress.total = static_cast<std::size_t>(o.max_evals + 1) * static_cast<std::size_t>(o.trials);
  auto score = [&](const Experiment& p, std::int64_t first_trial) {
    std::vector<std::int64_t> indices;
    for (int k = 0; k < o.trials; ++k) indices.push_back(first_trial + k);
    std::vector<TrialResult> results(indices.size());
    std::mutex m;
    batch::run_trials(p, indices, batch::job_count(o.jobs, indices.size()), progress, [&](TrialResult&& r) {
      std::lock_guard<std::mutex> lock(m);
      results[static_cast<std::size_t>(r.index - first_trial)] = std::move(r);
    });
    if (batch::interrupted()) return kPenalty;
    return objective_value(p, objective, results);
  };

  std::string csv = "eval";
  for (const auto& p : params) csv += "," + p.key;
  csv += ",objective,seconds\n";
  output::write_atomic(out / "tune.csv", csv);
  std::vector<double> start;
  for (const auto& p : params) start.push_back(p.start);

  batch::install_interrupt_handlers();
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  auto record = [&](int eval, const std::vector<double>& x, double v) {
    const auto now = std::chrono::steady_clock::now();
    csv += fmt::format("{}", eval);
    for (std::size_t i = 0; i < x.size(); ++i)  // the value run: integer keys rounded
      csv += fmt::format(",{:.17g}", params[i].integer ? std::round(x[i]) : x[i]);
    csv += fmt::format(",{:.17g},{:.3f}\n", v, std::chrono::duration<double>(now - last).count());
    last = now;
    output::write_atomic(out / "tune.csv", csv);
  };
  SearchResult r;
  double start_value = kPenalty;
  {
    batch::ProgressLine line(progress, o.quiet, fmt::format("tune {}: ", objective));
    // evaluation 0 is the start point, so the summary compares like with like
    start_value = score(with(start), 0);
    if (!batch::interrupted()) record(0, start, start_value);
    r = search(
        params, o.algorithm, o.max_evals, splitmix64(static_cast<std::uint64_t>(e.run.seed)),
        [&](const std::vector<double>& x) { return x == start ? start_value : score(with(x), 0); }, record,
        [] { return batch::interrupted(); });
  }
  batch::restore_interrupt_handlers();
  if (start_value <= r.best_value) r.best = start, r.best_value = start_value;
  if (r.evals == 0 && batch::interrupted()) {
    std::fprintf(stderr, "tune: interrupted before the first evaluation finished; nothing to keep\n");
    return 130;
  }
  Experiment best = with(r.best);
  best.source = fmt::format("categorize tune ({} on {}, best of {} evaluations)", objective, e.source, r.evals);
  output::write_atomic(out / "best.toml", experiment::resolved_toml(best));
  if (r.interrupted) {
    std::fprintf(stderr,
                 "interrupted after the start point and %d search evaluations: %s/tune.csv kept, %s/best.toml holds "
                 "the best so far\n",
                 r.evals, out.c_str(), out.c_str());
    return 130;
  }
  // re-score on fresh seeds: trial indices after the ones used for the search
  batch::install_interrupt_handlers();
  const double rescored = score(best, o.trials);
  batch::restore_interrupt_handlers();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("tune %s (%s, %s, %d evaluations of %d trials, %s):\n", e.run.name.c_str(), objective.c_str(),
              o.algorithm.c_str(), r.evals, o.trials, batch::format_duration(wall).c_str());
  for (std::size_t i = 0; i < params.size(); ++i)
    std::printf("  %-24s start %-10.6g best %.6g\n", params[i].key.c_str(), start[i], r.best[i]);
  std::printf("  objective: start %.6g, best %.6g, best re-scored on %d fresh seeds %.6g\n", start_value, r.best_value,
              o.trials, rescored);
  std::printf("  outputs: %s/tune.csv, %s/best.toml (run it with: categorize run %s/best.toml)\n", out.c_str(),
              out.c_str(), out.c_str());
  return 0;
}

}  // namespace categorize::tuning
