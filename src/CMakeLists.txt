# One library per module; the links below are the allowed dependency arrows.
#   core <- robot_interface <- {world <- robot} ; {vision, neural} <- models ; experiment <- batch
# neural and vision never link ODE; output never links world.
foreach(module core robot world vision neural models/reentrant models/smm experiment batch output tuning report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# version.h: regenerated at every build (src/version.cmake), rewritten only when it changes
add_custom_target(cat_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/version.h
          -DPROJECT_VERSION=${PROJECT_VERSION} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.h)
if(TARGET cat_batch)
  add_dependencies(cat_batch cat_version)
endif()
if(TARGET cat_batch)
  add_executable(categorize main.cpp)
  target_include_directories(categorize PRIVATE ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(categorize PRIVATE cat_batch cat_tuning cat_report cat_experiment cat_world CLI11::CLI11 opencv_core)
  set_target_properties(categorize PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(categorize cat_version)
endif()
