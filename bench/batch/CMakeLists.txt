add_executable(bench_batch batch_bench.cpp)
target_link_libraries(bench_batch PRIVATE cat_batch benchmark::benchmark_main)
