add_executable(test_neural field_test.cpp hebbian_test.cpp population_code_test.cpp)
target_link_libraries(test_neural PRIVATE cat_neural GTest::gtest_main)
gtest_discover_tests(test_neural)
