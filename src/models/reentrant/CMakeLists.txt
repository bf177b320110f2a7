# reentrant: the [H] visual-haptic categorization controller (Observation -> Command).
add_library(cat_reentrant params.cpp model.cpp)
target_include_directories(cat_reentrant PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_reentrant PUBLIC cat_neural cat_vision cat_robot_interface cat_core)
