// bench/smm/smm_bench.cpp: cost of one SmmModel::step (10x10 SMM, 18 inputs), learning on and off.
#include "models/smm/smm_model.h"

#include <benchmark/benchmark.h>

#include <vector>

using namespace categorize;

static void run(benchmark::State& state, bool learning) {
  smm::SmmParams p = smm::smm_param_table().defaults();
  p.smm_rows = p.smm_cols = static_cast<int>(state.range(0));
  smm::SmmModel m(p, 1);
  m.set_learning(learning);
  // a fixed cycle of observations: circling a peg on the right with IR noise
  Rng rng(3);
  std::vector<robot::Observation> obs(256);
  for (auto& o : obs) {
    o.ir = {0, 0, rng.uniform(0, 50), rng.uniform(0, 80), rng.uniform(50, 250), rng.uniform(150, 450), 0, 0};
    for (auto& a : o.ambient) a = rng.uniform(50, 400);
    o.arm = 128;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.step(obs[i++ & 255]));
  }
  state.SetItemsProcessed(state.iterations());
}
static void BM_SmmStep(benchmark::State& s) { run(s, true); }
static void BM_SmmStepFrozen(benchmark::State& s) { run(s, false); }
BENCHMARK(BM_SmmStep)->Arg(10)->Arg(20);
BENCHMARK(BM_SmmStepFrozen)->Arg(10);
