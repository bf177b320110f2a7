# docs/PARAMETERS.md is generated from the parameter tables: it must match them (make docs)
add_test(NAME docs.parameters_reference
         COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:categorize> -DDOC=${PROJECT_SOURCE_DIR}/docs/PARAMETERS.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.cmake)
