add_executable(bench_world world_bench.cpp)
target_link_libraries(bench_world PRIVATE cat_world benchmark::benchmark_main)
