// src/batch/batch.h: a run = many seeded trials, in parallel, each written atomically as it
// finishes, resumable after any kill, assembled into the run-level files in trial order.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/config.h"

namespace categorize::batch {

struct RunOptions {
  std::int64_t trials = -1;        // -1: experiment.trials
  std::int64_t seed = -1;          // -1: experiment.seed
  int jobs = 0;                    // 0: all cores
  std::string out;                 // "": experiment.output
  std::int64_t single_trial = -1;  // >= 0: run only this trial
  bool fresh = false;              // discard a run folder made with another configuration
  bool quiet = false;              // no progress output
  int shard_index = 0;             // --shard K/N: only trials with index % N == K
  int shard_count = 1;
};

// Parses "K/N" (0 <= K < N); throws BadInput otherwise.
void parse_shard(const std::string& text, RunOptions& o);

// Merges shard run folders (same configuration, every trial exactly once) into `out`, which then
// is byte-identical to a single-machine run (manifest timing aside). Returns the exit code.
int merge(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards, bool fresh);

// Runs the experiment; returns the exit code (0 ok, 1 a trial failed, 2 bad input, 130 interrupted).
int run(experiment::Experiment e, const RunOptions& options);

// The configuration text a run folder is tied to (resolved TOML without the output folder).
std::string run_identity(const experiment::Experiment& e);

}  // namespace categorize::batch
