// bench/reentrant/step_bench.cpp: one control step of the full [H] network (target < 50 us).
#include <benchmark/benchmark.h>

#include "models/reentrant/model.h"

using namespace categorize;

namespace {
robot::Observation scene(bool holding) {
  robot::Observation o;
  o.camera.fill(55);
  for (int y = 60; y < 76; ++y)
    for (int x = 70; x < 84; ++x) o.camera[y * robot::kCameraWidth + x] = ((x / 3 + y / 4) % 2) ? 100 : 235;
  o.ir = {0, 200, 600, 600, 200, 0, 0, 0};
  o.arm = holding ? 255 : 130;
  o.gripper = holding ? 220 : 0;
  o.barrier = holding ? 255 : 0;
  o.conductivity = holding ? 250 : 0;
  return o;
}

void step(benchmark::State& state, bool holding, bool bound = true) {
  reentrant::ReentrantParams p = reentrant::default_reentrant_params();
  if (!bound) p.skin_eye_gain = 0, p.focus_memory = 0;  // without the skin's pull on the eye and the focus gate
  reentrant::ReentrantModel m(p, 1);
  const robot::Observation o = scene(holding);
  for (auto _ : state) {
    auto c = m.step(o);
    benchmark::DoNotOptimize(c);
  }
}
void BM_StepSeeing(benchmark::State& s) { step(s, false); }
void BM_StepHoldingAndLearning(benchmark::State& s) { step(s, true); }
void BM_StepSeeingUnbound(benchmark::State& s) { step(s, false, false); }
}  // namespace

BENCHMARK(BM_StepSeeing)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepHoldingAndLearning)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepSeeingUnbound)->Unit(benchmark::kMicrosecond);
