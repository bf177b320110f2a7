// src/batch/batch.cpp: parallel trials, atomic per-trial folders, resume, progress, Ctrl-C.
//
// Run folder layout:
//   config.toml          the resolved configuration the folder is tied to
//   trials/NNNNNN/       one folder per finished trial (renamed into place when complete):
//                        result.csv (the trials.csv row) and that trial's rows of each CSV
//   encounters.csv ...   run-level files, assembled from the finished trials in index order
#include "batch/batch.h"

#include "batch/pool.h"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <thread>

#include "core/hash.h"
#include "experiment/summary.h"
#include "experiment/trial.h"
#include "output/files.h"
#include "version.h"

namespace categorize::batch {

namespace fs = std::filesystem;
using experiment::Experiment;
using experiment::TrialResult;

namespace {

std::string trial_dir_name(std::int64_t i) { return fmt::format("{:06d}", i); }

void write_trial(const fs::path& trials_dir, const Experiment& e, const TrialResult& r) {
  const fs::path final_dir = trials_dir / trial_dir_name(r.index);
  const fs::path tmp = trials_dir / fmt::format(".tmp-{}-{}", trial_dir_name(r.index), ::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  for (const auto& t : experiment::trial_tables(e)) output::write_atomic(tmp / t.file, r.tables.at(t.file));
  output::write_atomic(tmp / "result.csv", fmt::format("{},{},{},{},{}\n", r.index, r.seed, r.steps, r.status,
                                                       output::csv_quote(r.reason)));
  fs::remove_all(final_dir);
  fs::rename(tmp, final_dir);
}

std::optional<TrialResult> read_trial(const fs::path& trials_dir, const Experiment& e, std::int64_t index) {
  const fs::path dir = trials_dir / trial_dir_name(index);
  if (!fs::exists(dir / "result.csv")) return std::nullopt;
  TrialResult r;
  const auto rows = output::parse_csv(output::read_file(dir / "result.csv"));
  if (rows.empty() || rows[0].size() < 4) return std::nullopt;
  r.index = index;
  r.seed = std::stoull(rows[0][1]);
  r.steps = std::stol(rows[0][2]);
  r.status = rows[0][3];
  r.reason = rows[0].size() > 4 ? rows[0][4] : "";
  for (const auto& t : experiment::trial_tables(e)) r.tables[t.file] = output::read_file(dir / t.file);
  r.encounters = experiment::parse_encounters(r.tables["encounters.csv"]);
  experiment::label_phases(r);
  return r;
}

// Fails before any trial starts if the folder cannot be written.
void check_writable(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out / "trials", ec);
  if (ec) throw experiment::bad_input(out.string(), fmt::format("cannot create the run folder ({})", ec.message()));
  const fs::path probe = out / fmt::format(".write-test-{}", ::getpid());
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw experiment::bad_input(out.string(), "the run folder is not writable");
  std::fclose(f);
  fs::remove(probe);
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string iso_time(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}


// Writes the run-level files from the finished trials, in trial order.
// `trials_run`, `steps_run`: the trials this invocation ran and their steps (the timing block covers
// only those).
void assemble(const Experiment& e, const fs::path& out, const std::vector<TrialResult>& finished_trials, int jobs,
              std::size_t trials_run, long steps_run, std::chrono::system_clock::time_point start, double cpu0,
              std::chrono::steady_clock::time_point t0) {
  const std::string identity = run_identity(e);
  for (const auto& t : experiment::trial_tables(e)) {
    std::string text = t.header + "\n";
    for (const auto& r : finished_trials) text += r.tables.at(t.file);
    output::write_atomic(out / t.file, text);
  }
  output::write_atomic(out / "trials.csv", experiment::trials_csv(e, finished_trials));
  if (e.run.model == "reentrant")
    output::write_atomic(out / "cumulative.csv", experiment::cumulative_csv(e, finished_trials));
  else
    output::write_atomic(out / "table1.csv", experiment::table1_csv(e, finished_trials));

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  long total_steps = 0;
  std::string seeds;
  for (const auto& r : finished_trials) {
    total_steps += r.steps;
    seeds += fmt::format("{}{}", seeds.empty() ? "" : ", ", r.seed);
  }
  const double simulated = total_steps * e.world.control_dt;
  const double simulated_run = steps_run * e.world.control_dt;
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  const std::string manifest = fmt::format(
      "{{\n  \"program\": \"categorize\",\n  \"version\": {},\n  \"revision\": {},\n  \"build_type\": {},\n"
      "  \"experiment\": {},\n  \"model\": {},\n  \"config_hash\": \"{:016x}\",\n  \"base_seed\": {},\n"
      "  \"trials\": {},\n  \"trial_seeds\": [{}],\n  \"simulated_seconds\": {:.1f},\n  \"config\": {},\n"
      "  \"timing\": {{\n    \"host\": {},\n    \"jobs\": {},\n    \"trials_run\": {},\n    \"start\": \"{}\",\n"
      "    \"end\": \"{}\",\n"
      "    \"wall_seconds\": {:.3f},\n    \"cpu_seconds\": {:.3f},\n    \"simulated_seconds_run\": {:.1f},\n"
      "    \"simulated_per_cpu_second\": {:.1f}\n  }}\n}}\n",
      output::json_string(kVersion), output::json_string(kGitRevision), output::json_string(kBuildType),
      output::json_string(e.run.name), output::json_string(e.run.model), Fnv1a().text(identity).digest(), e.run.seed,
      e.run.trials, seeds, simulated, output::json_string(identity), output::json_string(host), jobs, trials_run,
      iso_time(start),
      iso_time(std::chrono::system_clock::now()), wall, cpu, simulated_run, cpu > 0 ? simulated_run / cpu : 0.0);
  output::write_atomic(out / "manifest.json", manifest);

}

// Prints where the outputs are and the headline figures; the exit code says whether a trial failed.
int report(const Experiment& e, const fs::path& out, const std::vector<TrialResult>& finished_trials) {
  int n_failed = 0;
  for (const auto& r : finished_trials) n_failed += r.status != "ok";
  std::printf("run %s: outputs in %s/ (encounters.csv, trials.csv%s, manifest.json)\n", e.run.name.c_str(),
              out.c_str(), e.run.model == "reentrant" ? ", cumulative.csv, sync.csv, weights.csv, trajectory.csv, objects.csv"
                                          : ", table1.csv, phases.csv, smm.csv, trajectory.csv, objects.csv");
  std::fputs(experiment::headline(e, finished_trials).c_str(), stdout);
  std::printf("the paper's claims and figures: categorize report %s\n", out.c_str());
  if (n_failed)
    std::printf("%d trial(s) failed; see the status and reason columns of %s/trials.csv\n", n_failed, out.c_str());
  return n_failed ? 1 : 0;
}

}  // namespace

std::string run_identity(const Experiment& e) {
  Experiment copy = e;
  copy.run.output = "";
  copy.source = "";
  return experiment::resolved_toml(copy);
}

int run(Experiment e, const RunOptions& o) {
  if (o.trials > 0) e.run.trials = o.trials;
  if (o.seed >= 0) e.run.seed = o.seed;
  if (!o.out.empty()) e.run.output = o.out;
  if (o.single_trial >= e.run.trials)
    throw experiment::bad_input("--trial", fmt::format("trial {} does not exist (allowed: 0 .. {})",
                                                                      o.single_trial, e.run.trials - 1));
  const fs::path out = e.run.output;
  const std::string identity = run_identity(e);

  // the folder belongs to one configuration
  const fs::path config_file = out / "config.toml";
  if (fs::exists(config_file) && output::read_file(config_file) != identity) {
    if (!o.fresh)
      throw experiment::bad_input(out.string(), "holds a run of another configuration (its config.toml differs); "
                                   "add --fresh to discard it, or choose another --out");
    for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
  }
  // ... and to one build of the program: results of another build are not mixed in
  const std::string program = fmt::format("categorize {} ({}, {})\n", kVersion, kGitRevision, kBuildType);
  const fs::path program_file = out / "program.txt";
  if (!o.fresh && fs::exists(program_file) && output::read_file(program_file) != program) {
    std::string made_by = output::read_file(program_file);
    if (!made_by.empty() && made_by.back() == '\n') made_by.pop_back();
    throw experiment::bad_input(out.string(), fmt::format("was made by another build ({}); add --fresh to run it "
                                                          "again with this one, or choose another --out", made_by));
  }
  if (o.fresh && fs::exists(program_file) && output::read_file(program_file) != program)
    for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
  check_writable(out);
  output::write_atomic(config_file, identity);
  output::write_atomic(program_file, program);
  const fs::path trials_dir = out / "trials";
  for (const fs::path& dir : {out, trials_dir})  // temporaries left by a killed run
    for (const auto& entry : fs::directory_iterator(dir)) {
      const auto name = entry.path().filename().string();
      if (name.rfind(".tmp-", 0) == 0 || (name[0] == '.' && name.find(".tmp") != std::string::npos))
        fs::remove_all(entry.path());
    }

  // what is already done
  std::vector<std::optional<TrialResult>> results(static_cast<std::size_t>(e.run.trials));
  std::vector<std::int64_t> todo;
  std::size_t mine = 0;  // trials of this shard
  for (std::int64_t i = 0; i < e.run.trials; ++i) {
    if (i % o.shard_count != o.shard_index) continue;
    ++mine;
    if (o.single_trial >= 0 && i != o.single_trial) {
      results[i] = read_trial(trials_dir, e, i);
      continue;
    }
    if (o.single_trial < 0) results[i] = read_trial(trials_dir, e, i);
    if (!results[i]) todo.push_back(i);
  }

  const int jobs = job_count(o.jobs, todo.size());
  const auto start = std::chrono::system_clock::now();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  Progress progress;
  progress.total = mine;
  progress.already = mine - todo.size();
  if (!o.quiet && progress.already > 0 && !todo.empty())
    std::fprintf(stderr, "resuming %s: %zu trials already finished\n", out.c_str(), progress.already);
  install_interrupt_handlers();
  {
    ProgressLine line(progress, o.quiet || todo.empty(), "");
    run_trials(e, todo, jobs, progress, [&](TrialResult&& r) {
      write_trial(trials_dir, e, r);
      results[r.index] = std::move(r);
    });
  }
  restore_interrupt_handlers();

  std::vector<TrialResult> finished_trials;
  for (auto& r : results)
    if (r) finished_trials.push_back(*r);
  if (interrupted()) {
    std::fprintf(stderr,
                 "interrupted: %zu of %lld trials finished and kept in %s; run the same command again to resume\n",
                 finished_trials.size(), static_cast<long long>(e.run.trials), out.c_str());
    return 130;
  }
  if (o.shard_count > 1) {
    std::printf("shard %d/%d: %zu trials in %s; combine the shards with: categorize merge OUT SHARD_DIR...\n",
                o.shard_index, o.shard_count, finished_trials.size(), out.c_str());
    int n_failed = 0;
    for (const auto& r : finished_trials) n_failed += r.status != "ok";
    return n_failed ? 1 : 0;
  }
  if (finished_trials.size() < static_cast<std::size_t>(e.run.trials)) {
    if (!o.quiet)
      std::fprintf(stderr, "trial %lld written to %s; %zu of %lld trials finished\n",
                   static_cast<long long>(o.single_trial), (trials_dir / trial_dir_name(o.single_trial)).c_str(),
                   finished_trials.size(), static_cast<long long>(e.run.trials));
    return finished_trials.back().status == "ok" ? 0 : 1;
  }

  // all trials were finished before this call (the same command again): nothing was run, and the
  // manifest keeps the timing of the run that made them
  if (todo.empty() && fs::exists(out / "manifest.json")) {
    if (!o.quiet)
      std::fprintf(stderr,
                   "all %lld trials of %s were already finished: nothing run (its manifest.json keeps the timing "
                   "of the run that made them; another --out, or deleting the folder, runs them again)\n",
                   static_cast<long long>(e.run.trials), out.c_str());
    return report(e, out, finished_trials);
  }
  assemble(e, out, finished_trials, jobs, todo.size(), progress.finished_steps.load(), start, cpu0, t0);
  return report(e, out, finished_trials);
}

void parse_shard(const std::string& text, RunOptions& o) {
  int k = -1, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || k < 0 || k >= n)
    throw experiment::bad_input("--shard", fmt::format("\"{}\" is not K/N with 0 <= K < N (e.g. --shard 0/4)", text));
  o.shard_index = k, o.shard_count = n;
}

int merge(const fs::path& out, const std::vector<fs::path>& shards, bool fresh) {
  auto bad = [](const fs::path& where, std::string what) {
    return experiment::bad_input(where.string(), std::move(what));
  };
  std::string identity, program;
  fs::path first;
  for (const auto& dir : shards) {
    if (!fs::exists(dir / "config.toml")) throw bad(dir, "is not a run folder (no config.toml)");
    const std::string text = output::read_file(dir / "config.toml");
    const std::string made_by = fs::exists(dir / "program.txt") ? output::read_file(dir / "program.txt") : "";
    if (identity.empty()) identity = text, program = made_by, first = dir;
    if (text != identity) throw bad(dir, fmt::format("has another configuration than {}", first.string()));
    if (made_by != program) throw bad(dir, fmt::format("was made by another build than {}", first.string()));
  }
  const fs::path tmp_config = fs::temp_directory_path() / fmt::format("categorize-merge-{}.toml", ::getpid());
  output::write_atomic(tmp_config, identity);
  Experiment e;
  try {
    e = experiment::load_experiment(tmp_config);
  } catch (...) {
    fs::remove(tmp_config);
    throw;
  }
  fs::remove(tmp_config);
  // every trial exactly once
  std::vector<fs::path> owner(static_cast<std::size_t>(e.run.trials));
  for (const auto& dir : shards) {
    if (!fs::exists(dir / "trials")) continue;
    for (const auto& entry : fs::directory_iterator(dir / "trials")) {
      const auto name = entry.path().filename().string();
      if (name[0] == '.' || !fs::exists(entry.path() / "result.csv")) continue;
      const long i = std::stol(name);
      if (i < 0 || i >= e.run.trials) throw bad(entry.path(), "is a trial the configuration does not have");
      if (!owner[i].empty())
        throw bad(dir, fmt::format("trial {} is also in {}: each trial must be in one shard", i, owner[i].string()));
      owner[i] = dir;
    }
  }
  std::string missing;
  for (std::size_t i = 0; i < owner.size(); ++i)
    if (owner[i].empty()) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", i);
  if (!missing.empty()) throw bad(out, fmt::format("trials missing from the shards: {}", missing));
  if (fs::exists(out / "config.toml") && output::read_file(out / "config.toml") != identity && !fresh)
    throw bad(out, "holds a run of another configuration (its config.toml differs); add --fresh to discard it, or "
                   "choose another folder");
  if (fs::exists(out) && fresh)
    for (const auto& entry : fs::directory_iterator(out)) fs::remove_all(entry.path());
  check_writable(out);
  output::write_atomic(out / "config.toml", identity);
  if (!program.empty()) output::write_atomic(out / "program.txt", program);
  const auto start = std::chrono::system_clock::now();
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  std::vector<TrialResult> trials;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    const auto target = out / "trials" / trial_dir_name(static_cast<std::int64_t>(i));
    if (fs::weakly_canonical(owner[i]) != fs::weakly_canonical(out)) {
      fs::remove_all(target);
      fs::copy(owner[i] / "trials" / trial_dir_name(static_cast<std::int64_t>(i)), target, fs::copy_options::recursive);
    }
    trials.push_back(*read_trial(out / "trials", e, static_cast<std::int64_t>(i)));
  }
  e.run.output = out.string();
  assemble(e, out, trials, 0, 0, 0, start, cpu0, t0);
  return report(e, out, trials);
}

}  // namespace categorize::batch
