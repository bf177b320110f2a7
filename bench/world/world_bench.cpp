// bench/world/world_bench.cpp: cost of the world's parts on one core: a physics substep of the
// [H] arena (robot + 40 objects), one camera image, one full sensor read, one 0.1 s control step.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "core/random.h"
#include "world/sensing.h"
#include "world/world.h"

using namespace categorize;
using namespace categorize::world;

namespace {
OdeLibrary ode_library;

// a [H] ([S]: 20 small + 20 large pegs) world that has run 30 s under the scripted commands
// (objects asleep, robot moving)
std::unique_ptr<World> warm_world(double dt = 0.01, bool s_arena = false, bool camera = true,
                                  bool rest_arm = true) {
  WorldParams p = default_world_params();
  p.dt = dt;
  p.rest_arm = rest_arm;
  auto w = std::make_unique<World>(p, s_arena ? default_objects_s() : default_objects_h(), 1);
  w->set_camera(camera);
  for (long s = 0; s < 300; ++s) w->step(scripted_command(s));
  return w;
}
}  // namespace

// one control step: 10 substeps of 10 ms + all sensors + camera (the 150 us target)
static void BM_ControlStep(benchmark::State& state) {
  auto w = warm_world();
  long s = w->steps();
  for (auto _ : state) w->step(scripted_command(s++));
}
BENCHMARK(BM_ControlStep)->Unit(benchmark::kMicrosecond);

// the same with physics.dt = 5 ms (20 substeps)
static void BM_ControlStep_dt5ms(benchmark::State& state) {
  auto w = warm_world(0.005);
  long s = w->steps();
  for (auto _ : state) w->step(scripted_command(s++));
}
BENCHMARK(BM_ControlStep_dt5ms)->Unit(benchmark::kMicrosecond);

// the [S] arena's control step with the camera (as before) and without it (the [S] trials)
static void BM_ControlStep_S(benchmark::State& state) {
  auto w = warm_world(0.01, true, state.range(0) != 0);
  long s = w->steps();
  for (auto _ : state) w->step(scripted_command(s++));
}
BENCHMARK(BM_ControlStep_S)->ArgName("camera")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// one physics substep of the [H] arena (robot driving + 40 objects, most asleep), with the
// still arm-gripper resting on the chassis (physics.rest_arm, the default) and without
static void BM_PhysicsSubstep(benchmark::State& state) {
  auto w = warm_world(0.01, false, true, state.range(0) != 0);
  for (auto _ : state) w->physics_substep_for_benchmark();
}
BENCHMARK(BM_PhysicsSubstep)->ArgName("rest_arm")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// one physics substep with every object awake (auto-disable off): the cost auto-disable saves
static void BM_PhysicsSubstep_NoAutoDisable(benchmark::State& state) {
  WorldParams p = default_world_params();
  p.autodisable_linear = 0;
  p.autodisable_angular = 0;
  World w(p, default_objects_h(), 1);
  for (long s = 0; s < 50; ++s) w.step(scripted_command(s));
  for (auto _ : state) w.physics_substep_for_benchmark();
}
BENCHMARK(BM_PhysicsSubstep_NoAutoDisable)->Unit(benchmark::kMicrosecond);

// one full sensor read: IR, ambient, proprioception, barrier, conductivity, weight, encoders, camera
static void BM_FullSensorRead(benchmark::State& state) {
  auto w = warm_world();
  for (auto _ : state) w->sense_for_benchmark();
}
BENCHMARK(BM_FullSensorRead)->Unit(benchmark::kMicrosecond);

// one camera image of 40 objects, with and without pixel noise
static void BM_CameraImage(benchmark::State& state) {
  auto w = warm_world();
  WorldParams p = w->params();
  p.pixel_noise_sd = static_cast<double>(state.range(0));
  std::vector<detail::SceneObject> objects;
  for (std::size_t i = 0; i < w->objects().size(); ++i) {
    const auto& o = w->objects()[i];
    const auto& k = w->kinds()[o.kind];
    objects.push_back({o.x, o.y, k.diameter / 2, 0, k.height, 0, k.surface == "striped" ? k.texture : 0,
                       static_cast<int>(i)});
  }
  detail::Scene scene{p.arena_size, p.wall_height, objects.data(), static_cast<int>(objects.size())};
  detail::CameraScratch scratch(p);
  Rng rng(1);
  if (p.pixel_noise_sd > 0) scratch.fill_noise_pool(rng);
  std::vector<std::uint8_t> image(robot::kCameraWidth * robot::kCameraHeight);
  const Pose r = w->robot_pose();
  for (auto _ : state) {
    detail::render_camera(p, scene, r.x, r.y, r.heading, rng, scratch, image.data());
    benchmark::DoNotOptimize(image.data());
  }
}
BENCHMARK(BM_CameraImage)->Arg(2)->Arg(0)->Unit(benchmark::kMicrosecond);

// the 8 IR sensors (17 beams each) against 40 objects and the walls
static void BM_IrRead(benchmark::State& state) {
  auto w = warm_world();
  const WorldParams& p = w->params();
  std::vector<detail::SceneObject> objects;
  for (std::size_t i = 0; i < w->objects().size(); ++i) {
    const auto& o = w->objects()[i];
    objects.push_back({o.x, o.y, 0.0075, 0, 0.02, 0, 0, static_cast<int>(i)});
  }
  detail::Scene scene{p.arena_size, p.wall_height, objects.data(), static_cast<int>(objects.size())};
  Rng rng(1);
  detail::IrResult out;
  const Pose r = w->robot_pose();
  for (auto _ : state) {
    detail::read_ir(p, scene, r.x, r.y, r.heading, 0.0275, rng, out);
    benchmark::DoNotOptimize(out.reading.data());
  }
}
BENCHMARK(BM_IrRead)->Unit(benchmark::kMicrosecond);

// a whole 10-minute [H] trial under the scripted commands: mean and worst control step (wall clock)
static void BM_TenMinuteTrial(benchmark::State& state) {
  for (auto _ : state) {
    World w(default_world_params(), default_objects_h(), 1);
    double worst = 0, total = 0;
    for (long s = 0; s < 6000; ++s) {
      const auto t0 = std::chrono::steady_clock::now();
      w.step(scripted_command(s));
      const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      worst = std::max(worst, us);
      total += us;
    }
    state.counters["mean_step_us"] = total / 6000;
    state.counters["worst_step_us"] = worst;
  }
}
BENCHMARK(BM_TenMinuteTrial)->Unit(benchmark::kMillisecond)->Iterations(1);
