# tuning: objectives and the NLopt driver of `categorize tune`
add_library(cat_tuning tuner.cpp)
target_include_directories(cat_tuning PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_tuning PUBLIC cat_experiment cat_batch PRIVATE cat_output NLopt::nlopt fmt::fmt)
