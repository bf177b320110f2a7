# benchmark of one [S] control step
add_executable(bench_smm smm_bench.cpp)
target_link_libraries(bench_smm PRIVATE cat_smm benchmark::benchmark_main)
