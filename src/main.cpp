// src/main.cpp: the command line only. Subcommands parse their options (CLI11), load the
// experiment, and hand over to the batch runner, the snapshot writer or the validator.
// Exit codes: 0 success, 1 internal failure (or a failed trial), 2 bad input, 130 interrupted.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <opencv2/core/utility.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "batch/batch.h"
#include "experiment/config.h"
#include "experiment/summary.h"
#include "report/report.h"
#include "tuning/tuner.h"
#include "version.h"
#include "world/world.h"

namespace fs = std::filesystem;
using namespace categorize;

namespace {

constexpr int kBadInput = 2;

std::optional<fs::path> optional_path(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return fs::path(s);
}

int print_bad_input(const experiment::BadInput& e) {
  for (const auto& p : e.problems()) std::fprintf(stderr, "%s\n", p.format().c_str());
  return kBadInput;
}

// A command-line option that stands for an experiment key is checked by that key's own spec.
CLI::Validator key_check(const std::string& key) {
  return CLI::Validator(
      [key](std::string& text) -> std::string {
        std::vector<experiment::Problem> problems;
        experiment::Settings settings;
        experiment::apply_override(settings, key + "=" + text, 1, problems);
        if (!problems.empty()) return key + ": " + problems.front().message;
        const auto& s = settings.begin()->second;
        const auto problem = s.value ? experiment::run_param_table().find(key)->check(*s.value)
                                     : fmt::format("must be an integer, not {}", text);
        return problem.empty() ? "" : key + ": " + problem;
      },
      "", "");
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(0);  // OpenCV must not start its own threads: trials are our threads
  CLI::App app{"categorize: robot categorization experiments of Scheier & Lambrinos in an ODE simulation"};
  app.set_version_flag("--version", fmt::format("categorize {} ({})", kVersion, kGitRevision));
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 internal failure or a failed trial, 2 bad input, 130 interrupted.");

  // run
  auto* run = app.add_subcommand("run", "Run the seeded trials of an experiment and write its CSVs");
  std::string run_file;
  batch::RunOptions options;
  std::vector<std::string> sets;
  run->add_option("EXPERIMENT", run_file, "experiment file (TOML); none = the built-in default");
  run->add_option("--trials", options.trials, "number of trials (overrides experiment.trials)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--seed", options.seed, "base seed (overrides experiment.seed)")->check(key_check("experiment.seed"));
  run->add_option("--jobs,-j", options.jobs, "trials run in parallel (default: all cores)")
      ->check(CLI::Range(1, 1024));
  run->add_option("--out", options.out, "run folder (overrides experiment.output)");
  run->add_option("--set", sets, "override a key: --set model.beta=0.6 (repeatable)")->expected(1)->allow_extra_args(false)->take_all();
  run->add_option("--trial", options.single_trial, "run only trial K (0-based) into the run folder")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--fresh", options.fresh,
                "discard an existing run folder made with another configuration or another build (a folder of "
                "the same configuration and build is resumed)");
  run->add_flag("--quiet,-q", options.quiet, "no progress output");
  std::string shard;
  run->add_option("--shard", shard,
                  "run only the trials with index % N == K, e.g. --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT")
      ->type_name("K/N");

  // merge
  auto* merge = app.add_subcommand("merge", "Combine shard run folders into one run folder, as if run on one machine");
  std::string merge_out;
  std::vector<std::string> merge_shards;
  bool merge_fresh = false;
  merge->add_option("OUT", merge_out, "the merged run folder")->required();
  merge->add_option("SHARD_DIR", merge_shards, "run folders of `run --shard K/N`")->required();
  merge->add_flag("--fresh", merge_fresh, "discard an existing OUT made with another configuration");

  // validate
  auto* validate = app.add_subcommand("validate", "Check an experiment file and print its resolved configuration");
  std::string validate_file;
  bool reference = false;
  validate->add_option("EXPERIMENT", validate_file, "experiment file (TOML); none = the built-in default");
  validate->add_option("--set", sets, "override a key: --set model.beta=0.6 (repeatable)")->expected(1)->allow_extra_args(false)->take_all();
  validate->add_flag("--reference", reference, "print the reference table of every key (markdown) instead");

  // tune
  auto* tune = app.add_subcommand("tune", "Tune numeric keys with NLopt (default: the model's alpha, beta, eta, epsilon; smm: eta, epsilon)");
  std::string tune_file;
  tuning::TuneOptions tune_options;
  tune->add_option("EXPERIMENT", tune_file, "experiment file (TOML); none = the built-in default");
  tune->add_option("--param", tune_options.params,
                   "a key and its bounds, NAME=LOW:HIGH[:START] (repeatable; default: the model's alpha, beta, eta, "
                   "epsilon (smm: eta, epsilon) from half to twice their values)")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  tune->add_option("--algorithm", tune_options.algorithm, "NLopt algorithm")
      ->check(CLI::IsMember(tuning::algorithm_names()))
      ->capture_default_str();
  tune->add_option("--max-evals", tune_options.max_evals,
                   "evaluations of the search, after evaluation 0 (the start point); one revisiting the start point "
                   "reuses its score")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  tune->add_option("--trials", tune_options.trials, "trials per evaluation (the same seeds at every evaluation)")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  tune->add_option("--objective", tune_options.objective,
                   "reentrant: categorization_error (default), fig7_distance; smm: misgrasp_rate");
  tune->add_option("--seed", tune_options.seed, "base seed (overrides experiment.seed)")->check(key_check("experiment.seed"));
  tune->add_option("--jobs,-j", tune_options.jobs, "trials run in parallel (default: all cores)")
      ->check(CLI::Range(1, 1024));
  tune->add_option("--out", tune_options.out, "folder for tune.csv and best.toml (default: out/<name>-tune)");
  tune->add_option("--set", sets, "override a key before tuning (repeatable)")->expected(1)->allow_extra_args(false)->take_all();
  tune->add_flag("--quiet,-q", tune_options.quiet, "no progress output");

  // report
  auto* report = app.add_subcommand("report", "Write the papers' claims, tables and figures for a finished run folder");
  std::string report_dir, report_format = "png";
  bool report_quiet = false;
  report->add_option("RUN_DIR", report_dir, "a finished run folder (of `run` or `merge`)")->required();
  report->add_option("--format", report_format, "figure format (every figure)")
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  report->add_flag("--quiet,-q", report_quiet, "do not print the claims");

  // snapshot
  auto* snapshot = app.add_subcommand("snapshot", "Write what the robot senses: camera, fovea, arena top view, sensors");
  std::string snapshot_file, snapshot_out = "out/snapshot";
  std::int64_t snapshot_seed = -1, snapshot_steps = 0;
  snapshot->add_option("EXPERIMENT", snapshot_file, "experiment file (TOML); none = the built-in default");
  snapshot->add_option("--seed", snapshot_seed, "placement seed (default: the seed of trial 0)")
      ->check(CLI::NonNegativeNumber);
  snapshot->add_option("--steps", snapshot_steps, "drive a fixed scripted command sequence for N steps first")
      ->check(CLI::Range(0, 1000000));
  snapshot->add_option("--out", snapshot_out, "folder for camera.png, fovea.png, arena.png, sensors.csv")
      ->capture_default_str();
  std::optional<std::array<int, 2>> snapshot_eye;
  constexpr int kHalfFovea = robot::kFoveaSize / 2;
  snapshot
      ->add_option_function<std::string>(
          "--eye",
          [&](const std::string& text) {
            std::array<int, 2> eye{};
            char rest = 0;
            if (std::sscanf(text.c_str(), "%d,%d%c", &eye[0], &eye[1], &rest) != 2 || eye[0] < kHalfFovea ||
                eye[0] > robot::kCameraWidth - kHalfFovea || eye[1] < kHalfFovea ||
                eye[1] > robot::kCameraHeight - kHalfFovea)
              throw CLI::ValidationError(
                  "--eye", fmt::format("\"{}\" is not X,Y with X in [{}, {}] and Y in [{}, {}] (camera pixels, the "
                                       "fovea inside the image)",
                                       text, kHalfFovea, robot::kCameraWidth - kHalfFovea, kHalfFovea,
                                       robot::kCameraHeight - kHalfFovea));
            snapshot_eye = eye;
          },
          "point the eye (the fovea's centre) at camera pixel X,Y during the scripted steps (needs --steps 1 or more; "
          "default: the image centre)")
      ->type_name("X,Y");
  snapshot->add_option("--set", sets, "override a key: --set objects.plain.count=5 (repeatable)")->expected(1)->allow_extra_args(false)->take_all();

  std::string names;
  bool known = false;
  for (const auto* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::fprintf(stderr, "categorize: unknown subcommand '%s' (one of: %s; see --help)\n", argv[1], names.c_str());
    return kBadInput;
  }
  // (set after the subcommands were made, which keep the footer above)
  app.footer("`categorize SUBCOMMAND --help` shows a subcommand's options.\n"
             "Exit codes: 0 success, 1 internal failure or a failed trial, 2 bad input, 130 interrupted.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }

  try {
    if (*validate) {
      if (reference) {
        std::fputs(experiment::parameter_reference_markdown().c_str(), stdout);
        return 0;
      }
      const auto e = experiment::load_experiment(optional_path(validate_file), sets);
      std::fputs(experiment::describe_size(e).c_str(), stdout);
      std::fputs(experiment::resolved_toml(e).c_str(), stdout);
      return 0;
    }
    if (*report) return report::write_report(report_dir, report_format, report_quiet);
    if (*merge) {
      std::vector<fs::path> dirs(merge_shards.begin(), merge_shards.end());
      return batch::merge(merge_out, dirs, merge_fresh);
    }
    world::OdeLibrary ode;
    if (*tune) {
      const auto e = experiment::load_experiment(optional_path(tune_file), sets);
      return tuning::tune(e, tune_options);
    }
    if (*snapshot) {
      if (snapshot_eye && snapshot_steps == 0)
        throw experiment::bad_input("--eye", "needs --steps 1 or more: the eye moves to a commanded point in a step");
      const auto e = experiment::load_experiment(optional_path(snapshot_file), sets);
      std::error_code ec;
      if (fs::exists(snapshot_out) && !fs::is_directory(snapshot_out))
        throw experiment::bad_input(snapshot_out, "cannot create the snapshot folder (a file of that name exists)");
      fs::create_directories(snapshot_out, ec);
      if (ec) throw experiment::bad_input(snapshot_out, fmt::format("cannot create the snapshot folder ({})", ec.message()));
      const std::uint64_t seed = snapshot_seed >= 0 ? static_cast<std::uint64_t>(snapshot_seed)
                                                    : trial_seed(static_cast<std::uint64_t>(e.run.seed), 0);
      world::World w(e.world, e.objects, seed);
      for (std::int64_t s = 0; s < snapshot_steps; ++s) {
        auto command = world::scripted_command(s);
        if (snapshot_eye) command.eye = *snapshot_eye;
        w.step(command);
      }
      world::write_snapshot(w, snapshot_out);
      std::printf("snapshot of %s (seed %llu, %lld steps) written to %s/: camera.png fovea.png arena.png sensors.csv\n",
                  e.source.c_str(), static_cast<unsigned long long>(seed), static_cast<long long>(snapshot_steps),
                  snapshot_out.c_str());
      return 0;
    }
    if (!shard.empty()) batch::parse_shard(shard, options);
    const auto e = experiment::load_experiment(optional_path(run_file), sets);
    return batch::run(e, options);
  } catch (const experiment::BadInput& e) {
    return print_bad_input(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "categorize: internal error: %s\n", e.what());
    return 1;
  }
}
