# robot_interface: the Observation / Command structs the models see (no ODE).
add_library(cat_robot_interface INTERFACE)
target_include_directories(cat_robot_interface INTERFACE ${PROJECT_SOURCE_DIR}/src)
