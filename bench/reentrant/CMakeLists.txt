add_executable(bench_reentrant step_bench.cpp)
target_link_libraries(bench_reentrant PRIVATE cat_reentrant benchmark::benchmark_main)

# developer diagnostic: one [H] trial in the ODE world, one line per encounter (not a benchmark)
if(TARGET cat_world)
  add_executable(reentrant_diag diag_trial.cpp)
  target_link_libraries(reentrant_diag PRIVATE cat_reentrant cat_world)
endif()
