# batch: parallel seeded trials, resume, progress; writes through output
add_library(cat_batch batch.cpp pool.cpp)
target_include_directories(cat_batch PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(cat_batch PUBLIC cat_experiment cat_output PRIVATE fmt::fmt Threads::Threads)
