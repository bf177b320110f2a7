# vision: camera image -> fovea, edge energy, periphery, bright-spot attention operator ([H] 3.2).
# OpenCV core/imgproc; never ODE, no I/O.
add_library(cat_vision retina.cpp)
target_include_directories(cat_vision PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_vision PUBLIC cat_core cat_robot_interface opencv_core opencv_imgproc)
