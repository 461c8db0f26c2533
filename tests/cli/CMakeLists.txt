# End-to-end tests of the `trackcover` executable: every scenario file validates and runs,
# bad input exits 2 and writes nothing, and a run is byte-for-byte reproducible.
file(GLOB scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${scenario_files})
  get_filename_component(stem ${scenario} NAME_WE)
  add_test(NAME cli.validate.${stem} COMMAND trackcover validate ${scenario})
  add_test(NAME cli.run.${stem}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.sh $<TARGET_FILE:trackcover>
                   ${scenario} ${CMAKE_CURRENT_BINARY_DIR}/run_${stem})
endforeach()
add_test(NAME cli.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh $<TARGET_FILE:trackcover>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml ${CMAKE_CURRENT_BINARY_DIR}/det)
add_test(NAME cli.bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:trackcover>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml ${CMAKE_CURRENT_BINARY_DIR}/bad)
