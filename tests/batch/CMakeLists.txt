# batch runs through the real binary: determinism across --jobs, kill-and-resume, refusal, quiet
foreach(t determinism resume quiet shard slurm isolation)
  add_test(NAME batch.${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:categorize>)
  set_tests_properties(batch.${t} PROPERTIES LABELS "batch;slow" TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()

add_executable(test_batch progress_test.cpp)
target_link_libraries(test_batch PRIVATE cat_batch GTest::gtest_main)
gtest_discover_tests(test_batch)
