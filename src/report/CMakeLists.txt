# report: run folder -> claims, tables, figures (gnuplot, OpenCV); never re-runs a trial
add_library(cat_report run_data.cpp claims.cpp figures.cpp report.cpp)
target_include_directories(cat_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cat_report PUBLIC cat_experiment PRIVATE cat_output fmt::fmt opencv_core opencv_imgproc
                      opencv_imgcodecs)
