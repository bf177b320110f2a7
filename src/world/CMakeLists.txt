# world: the ODE arena, objects, Khepera body, arm-gripper and the analytic sensors + camera.
add_library(cat_world world.cpp params.cpp sensing.cpp snapshot.cpp)
target_include_directories(cat_world PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_world
  PUBLIC cat_core cat_robot_interface
  PRIVATE PkgConfig::ODE opencv_core opencv_imgproc opencv_imgcodecs fmt::fmt)
