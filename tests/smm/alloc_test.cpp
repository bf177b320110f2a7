// tests/smm/alloc_test.cpp: SmmModel::step allocates nothing (global operator new hook).
#include "models/smm/smm_model.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace categorize;

TEST(SmmAllocation, HookCountsAllocations) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations.load(), 1);  // the hook works, so the zero below means something
}

TEST(SmmAllocation, StepAllocatesNothing) {
  smm::SmmModel m(smm::smm_param_table().defaults(), 1);
  Rng rng(5);
  robot::Observation o;
  o.arm = 128;
  g_allocations = 0;
  g_counting = true;
  for (int t = 0; t < 2000; ++t) {
    for (auto& r : o.ir) r = rng.bernoulli(0.5) ? rng.uniform(0, 1023) : 0;
    o.weight = rng.bernoulli(0.02) ? 200 : 0;
    o.barrier = rng.bernoulli(0.1) ? 255 : 0;
    o.arm = rng.uniform(0, 255);
    m.step(o);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}
