# experiment: experiment files -> validated Experiment; one seeded trial wires world + model
add_library(cat_experiment settings.cpp config.cpp trial.cpp summary.cpp)
target_include_directories(cat_experiment PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_experiment PUBLIC cat_core cat_world cat_reentrant cat_smm cat_output
                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
