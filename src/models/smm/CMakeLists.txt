# cat_smm: the [S] model (Extended Braitenberg Architecture + Sensory-Motor Map). No ODE.
add_library(cat_smm smm_params.cpp sensory_motor_map.cpp processes.cpp smm_model.cpp)
target_link_libraries(cat_smm PUBLIC cat_core cat_robot_interface Eigen3::Eigen)
