// tests/smm/alloc_test.cpp: SmmModel::step allocates nothing (global operator new hook).
#include "models/smm/smm_model.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "support/alloc_counter.h"

using namespace categorize;

TEST(SmmAllocation, HookCountsAllocations) {
  test::start_counting_allocations();
  auto* v = new std::vector<int>(100);
  const long n = test::stop_counting_allocations();
  delete v;
  EXPECT_GE(n, 1);  // the hook works, so the zero below means something
}

TEST(SmmAllocation, StepAllocatesNothing) {
  smm::SmmModel m(smm::smm_param_table().defaults(), 1);
  Rng rng(5);
  robot::Observation o;
  o.arm = 128;
  test::start_counting_allocations();
  for (int t = 0; t < 2000; ++t) {
    for (auto& r : o.ir) r = rng.bernoulli(0.5) ? rng.uniform(0, 1023) : 0;
    o.weight = rng.bernoulli(0.02) ? 200 : 0;
    o.barrier = rng.bernoulli(0.1) ? 255 : 0;
    o.arm = rng.uniform(0, 255);
    m.step(o);
  }
  EXPECT_EQ(test::stop_counting_allocations(), 0);
}
