add_executable(test_vision retina_test.cpp)
target_link_libraries(test_vision PRIVATE cat_vision cat_core GTest::gtest_main)
gtest_discover_tests(test_vision)
