# neural: leaky-integrator fields, value-gated Hebbian projections, population codes ([H] Eqs. 1-3).
# Eigen only: never ODE, never OpenCV.
add_library(cat_neural field.cpp hebbian.cpp population_code.cpp)
target_include_directories(cat_neural PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_neural PUBLIC cat_core Eigen3::Eigen)
