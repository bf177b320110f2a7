add_library(cat_core params.cpp)
target_include_directories(cat_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_core PUBLIC fmt::fmt)
