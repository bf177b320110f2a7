add_executable(test_tuning tuner_test.cpp)
target_link_libraries(test_tuning PRIVATE cat_tuning GTest::gtest_main)
gtest_discover_tests(test_tuning)

# a short real tuning run through the binary: improves on or equals its start; tune.csv repeatable
add_test(NAME tuning.real_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/real_run.sh $<TARGET_FILE:categorize>
         ${PROJECT_SOURCE_DIR}/tests/batch/short.toml)
set_tests_properties(tuning.real_run PROPERTIES LABELS "slow" TIMEOUT 600)
