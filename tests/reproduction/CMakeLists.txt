# Learning, not a schedule, makes the papers' behaviour: reduced-scale runs with and without
# learning (model.eta = 0), checked through the real binary.
foreach(t h_learning s_learning)
  add_test(NAME reproduction.${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:categorize>
                                          ${PROJECT_SOURCE_DIR})
  set_tests_properties(reproduction.${t} PROPERTIES LABELS "slow" TIMEOUT 900)
endforeach()
