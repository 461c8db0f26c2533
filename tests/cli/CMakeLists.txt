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
# Rendering (render/): MP4 and PNG frames of a mission, bad render options, the still figures.
add_test(NAME cli.render_video
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_video.sh $<TARGET_FILE:trackcover>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml ${CMAKE_CURRENT_BINARY_DIR}/video)
add_test(NAME cli.render_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_bad_input.sh $<TARGET_FILE:trackcover>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml ${CMAKE_CURRENT_BINARY_DIR}/render_bad)
add_test(NAME cli.figure
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figure.sh $<TARGET_FILE:trackcover>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper_fig4.yaml ${CMAKE_CURRENT_BINARY_DIR}/figure)
# Monte-Carlo evaluation (eval/, through tools/cmd_montecarlo.cpp): threads, subsets, kill + resume, bad
# input, the closed loop (--loop), and mpirun -np 2 when Open MPI support was built.
foreach(mc_test montecarlo_determinism montecarlo_resume montecarlo_bad_input montecarlo_loop)
  add_test(NAME cli.${mc_test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${mc_test}.sh $<TARGET_FILE:trackcover>
                   ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml ${CMAKE_CURRENT_BINARY_DIR}/${mc_test})
  set_tests_properties(cli.${mc_test} PROPERTIES TIMEOUT 300)
endforeach()
foreach(mc_test montecarlo_direct_threads)
  add_test(NAME cli.${mc_test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${mc_test}.sh $<TARGET_FILE:trackcover>
                   ${PROJECT_SOURCE_DIR}/scenarios/paper_fig4.yaml ${CMAKE_CURRENT_BINARY_DIR}/${mc_test})
  set_tests_properties(cli.${mc_test} PROPERTIES TIMEOUT 300)
endforeach()
if(TRACKCOVER_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli.montecarlo_mpi
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_mpi.sh $<TARGET_FILE:trackcover>
                   ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/montecarlo_mpi ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli.montecarlo_mpi PROPERTIES TIMEOUT 300)
endif()
# Hardening (docs/hardening.md): numerical edges, resource limits, output safety.
add_test(NAME cli.edge_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/edge_cases.sh $<TARGET_FILE:trackcover>
                 ${CMAKE_CURRENT_BINARY_DIR}/edge_cases)
# Up-front refusal and output safety (issue 18): folders that cannot be made, validate agreeing
# with the commands, a failed write to stdout, output paths of the wrong kind or shared, bounded
# input reads; safe default names, valid JSON, temporaries after kills, one run per folder.
foreach(hardening_test resource_limits output_safety uncreatable_out validate_agrees stdout_full
                       output_kinds bounded_input output_names output_json output_interrupts
                       montecarlo_lock)
  add_test(NAME cli.${hardening_test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${hardening_test}.sh $<TARGET_FILE:trackcover>
                   ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/${hardening_test})
endforeach()
# Hangs and silent wrong numbers (docs/hardening.md): unstable or too fast vehicles, hours of
# precomputation, huge coverage radii, far-tail truncated normals; every command under a timeout.
add_test(NAME cli.no_hang
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_hang.sh $<TARGET_FILE:trackcover>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper_fig5.yaml ${CMAKE_CURRENT_BINARY_DIR}/no_hang)
set_tests_properties(cli.no_hang PROPERTIES TIMEOUT 300)
