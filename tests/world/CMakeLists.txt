add_executable(test_world support.cpp motion_test.cpp sensing_test.cpp camera_test.cpp gripper_test.cpp
               arena_test.cpp determinism_test.cpp)
target_link_libraries(test_world PRIVATE test_alloc_counter cat_world opencv_core opencv_imgproc GTest::gtest_main)
gtest_discover_tests(test_world PROPERTIES TIMEOUT 300)
