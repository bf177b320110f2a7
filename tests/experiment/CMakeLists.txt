add_executable(test_experiment config_test.cpp summary_test.cpp)
target_link_libraries(test_experiment PRIVATE cat_experiment GTest::gtest_main)
target_compile_definitions(test_experiment PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_experiment)

# the real binary on bad input: exact one-line messages, exit code 2, nothing written
add_executable(test_cli cli_test.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main fmt::fmt)
target_compile_definitions(test_cli PRIVATE CATEGORIZE_BIN="$<TARGET_FILE:categorize>"
                                            SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli categorize)
gtest_discover_tests(test_cli)
