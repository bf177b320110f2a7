// tests/world/determinism_test.cpp: same seed -> same state, alone and beside other worlds on
// other threads; no allocation inside World::step.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "support.h"
#include "support/alloc_counter.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

// the sanitizers own operator new: allocation counting runs only in the plain builds
#if !defined(__SANITIZE_ADDRESS__)
#define CATEGORIZE_COUNT_ALLOCATIONS 1
#endif

namespace {
std::uint64_t run_trial(std::uint64_t seed, long steps) {
  World w(default_world_params(), default_objects_h(), seed);
  for (long s = 0; s < steps; ++s) w.step(scripted_command(s));
  return w.state_hash();
}
}  // namespace

TEST(Determinism, SameSeedSameHashAloneAndWithOtherThreads) {
  const long steps = 10000;
  const std::uint64_t alone = run_trial(42, steps);
  EXPECT_EQ(run_trial(42, 200), run_trial(42, 200));
  EXPECT_NE(run_trial(43, 200), run_trial(42, 200));
  std::uint64_t threaded[2] = {0, 0};
  std::thread a([&] { threaded[0] = run_trial(42, steps); });
  std::thread b([&] { threaded[1] = run_trial(7, steps); });  // a different world alongside
  a.join();
  b.join();
  EXPECT_EQ(threaded[0], alone);
  EXPECT_NE(threaded[1], alone);
}

// the [S] fast path: with the camera off every other reading and the motion stay bit-identical
// and the image stays black
TEST(Determinism, CameraOffChangesNothingButTheImage) {
  World on(default_world_params(), default_objects_s(), 5), off(default_world_params(), default_objects_s(), 5);
  off.set_camera(false);
  for (long s = 0; s < 3000; ++s) {
    on.step(scripted_command(s)), off.step(scripted_command(s));
    const robot::Observation &a = on.observation(), &b = off.observation();
    ASSERT_TRUE(std::all_of(b.camera.begin(), b.camera.end(), [](std::uint8_t v) { return v == 0; }));
    ASSERT_TRUE(a.ir == b.ir && a.ambient == b.ambient && a.arm == b.arm && a.gripper == b.gripper &&
                a.barrier == b.barrier && a.conductivity == b.conductivity && a.weight == b.weight &&
                a.encoders == b.encoders && a.wheel_speed == b.wheel_speed && a.eye == b.eye && a.time == b.time)
        << "step " << s;
    ASSERT_EQ(on.robot_pose().x, off.robot_pose().x);
    ASSERT_EQ(on.robot_pose().heading, off.robot_pose().heading);
  }
  for (std::size_t i = 0; i < on.objects().size(); ++i) EXPECT_EQ(on.objects()[i].x, off.objects()[i].x);
}

TEST(Determinism, StepAllocatesNothing) {
#ifdef CATEGORIZE_COUNT_ALLOCATIONS
  World w(default_world_params(), default_objects_h(), 9);
  for (long s = 0; s < 50; ++s) w.step(scripted_command(s));  // warm ODE's pools
  categorize::test::start_counting_allocations();
  for (long s = 50; s < 550; ++s) w.step(scripted_command(s));
  w.set_camera(false);
  for (long s = 550; s < 650; ++s) w.step(scripted_command(s));
  EXPECT_EQ(categorize::test::stop_counting_allocations(), 0);
#else
  GTEST_SKIP() << "allocation counting is off under the sanitizers";
#endif
}
