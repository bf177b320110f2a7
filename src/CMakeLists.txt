# One library per module; the links below are the allowed dependency arrows.
#   core <- robot_interface <- {world <- robot} ; {vision, neural} <- models ; experiment <- batch
# neural and vision never link ODE; output never links world.
foreach(module core robot world vision neural models/reentrant models/smm experiment batch output tuning)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(TARGET cat_app)
  add_executable(categorize main.cpp)
  target_link_libraries(categorize PRIVATE cat_app)
  set_target_properties(categorize PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
