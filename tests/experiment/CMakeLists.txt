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

# the encounter definition's drop of switched encounters, through the real binary
add_test(NAME experiment.drop_switched COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/encounters.sh $<TARGET_FILE:categorize>
                                               ${PROJECT_SOURCE_DIR})
set_tests_properties(experiment.drop_switched PROPERTIES LABELS "slow" TIMEOUT 600)

# objects.csv: the layout at the start, when 10 objects of each kind have been met (Fig 6), at the
# end of each [S] phase and at the end of the trial
add_test(NAME experiment.layout COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layout.sh $<TARGET_FILE:categorize>
                                        ${PROJECT_SOURCE_DIR})
set_tests_properties(experiment.layout PROPERTIES LABELS "slow" TIMEOUT 600)
