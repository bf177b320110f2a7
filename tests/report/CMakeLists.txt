# report on committed run folders (fixtures): report.md byte for byte, figures valid images of
# the expected size, a missing CSV named in the message
foreach(m h s)
  add_test(NAME report.fixture_${m}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report.sh $<TARGET_FILE:categorize> ${CMAKE_CURRENT_SOURCE_DIR} ${m})
endforeach()
# png then svg then png into one report folder: only the last format's figures are left
foreach(m h s)
  add_test(NAME report.formats_${m}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/formats.sh $<TARGET_FILE:categorize> ${CMAKE_CURRENT_SOURCE_DIR} ${m})
endforeach()
# scripts/claims-over-seeds.sh: the golden [H] case over two seeds
add_test(NAME report.claims_over_seeds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/claims_over_seeds.sh $<TARGET_FILE:categorize> ${PROJECT_SOURCE_DIR})
