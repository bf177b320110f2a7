// src/batch/pool.h: trials on worker threads, Ctrl-C, and the progress line. Shared by
// `run` and `tune`. Results are handed back per trial index, never in finishing order.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "experiment/trial.h"

namespace categorize::batch {

struct Progress {
  std::atomic<int> running{0}, done{0}, failed{0};
  std::atomic<long> steps{0};           // steps of every trial of this process, running ones included
  std::atomic<long> finished_steps{0};  // steps of the trials that finished
  std::size_t total = 0;    // trials of the whole job
  std::size_t already = 0;  // finished before this process started
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

// SIGINT / SIGTERM set a flag that every trial polls between steps.
void install_interrupt_handlers();
void restore_interrupt_handlers();
bool interrupted();

// Runs trials `indices` of `e` on `jobs` threads; on_finished(result) is called on the worker
// thread as each trial finishes (it must be thread-safe). Returns early once interrupted; an
// internal error (not a failed trial) stops the pool and is rethrown.
void run_trials(const experiment::Experiment& e, const std::vector<std::int64_t>& indices, int jobs,
                Progress& progress, const std::function<void(experiment::TrialResult&&)>& on_finished);

// The number of worker threads for `requested` (0 = all cores) and `work` items.
int job_count(int requested, std::size_t work);

// Prints progress on stderr while alive: a live line on a terminal, a line every 5 s otherwise.
class ProgressLine {
 public:
  ProgressLine(const Progress& p, bool quiet, std::string label);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

 private:
  const Progress& p_;
  std::string label_;
  std::atomic<bool> finished_{false};
  std::thread thread_;
};

std::string format_duration(double seconds);

// Seconds left, from the steps still to run (the finished trials' mean length for each trial of
// the job, less the steps run) at the speed so far; negative while no trial has finished.
double eta_seconds(const Progress& p, double elapsed);

}  // namespace categorize::batch
