// tests/support/alloc_counter.h: counts heap allocations (global operator new) between start and
// stop, for the tests that a simulation or model step allocates nothing.
#pragma once

namespace categorize::test {

void start_counting_allocations();
long stop_counting_allocations();  // allocations since start

}  // namespace categorize::test
