add_executable(test_core params_test.cpp random_test.cpp)
target_link_libraries(test_core PRIVATE cat_core GTest::gtest_main)
gtest_discover_tests(test_core)
