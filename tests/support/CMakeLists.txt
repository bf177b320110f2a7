# shared test support: the heap-allocation counter behind the "step allocates nothing" tests
add_library(test_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(test_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR}/tests)
