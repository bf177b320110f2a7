# output: files, CSV, JSON; knows nothing of physics (never links cat_world)
add_library(cat_output files.cpp)
target_include_directories(cat_output PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_output PUBLIC fmt::fmt)
