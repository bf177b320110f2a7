// Batch throughput: the same 4 [H] trials of 1500 steps on 1 and 2 worker threads (wall time).
// The README quotes the speedup of 2 jobs over 1.
#include <benchmark/benchmark.h>

#include <mutex>

#include "batch/pool.h"
#include "world/world.h"

using namespace categorize;

namespace {

experiment::Experiment short_experiment() {
  // every trial runs exactly 1500 steps (the cap), so the work splits evenly over the threads
  auto e = experiment::load_experiment(std::nullopt, {"experiment.stop_encounters=100000", "experiment.max_steps=1500"});
  return e;
}

void BM_FourTrials(benchmark::State& state) {
  world::OdeLibrary ode;
  const auto e = short_experiment();
  const std::vector<std::int64_t> trials = {0, 1, 2, 3};
  long steps = 0;
  for (auto _ : state) {
    batch::Progress progress;
    std::mutex m;
    batch::run_trials(e, trials, static_cast<int>(state.range(0)), progress, [&](experiment::TrialResult&& r) {
      std::lock_guard<std::mutex> lock(m);
      steps += r.steps;
    });
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FourTrials)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace
