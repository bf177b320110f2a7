// tests/world/determinism_test.cpp: same seed -> same state, alone and beside other worlds on
// other threads; no allocation inside World::step.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <thread>

#include "support.h"

using namespace categorize;
using namespace categorize::world;
using namespace categorize::world::test;

// count heap allocations while armed (not under the sanitizers, which own operator new)
#if !defined(__SANITIZE_ADDRESS__)
#define CATEGORIZE_COUNT_ALLOCATIONS 1
static std::atomic<bool> g_armed{false};
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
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

TEST(Determinism, StepAllocatesNothing) {
#ifdef CATEGORIZE_COUNT_ALLOCATIONS
  World w(default_world_params(), default_objects_h(), 9);
  for (long s = 0; s < 50; ++s) w.step(scripted_command(s));  // warm ODE's pools
  g_allocations = 0;
  g_armed = true;
  for (long s = 50; s < 550; ++s) w.step(scripted_command(s));
  g_armed = false;
  EXPECT_EQ(g_allocations.load(), 0);
#else
  GTEST_SKIP() << "allocation counting is off under the sanitizers";
#endif
}
