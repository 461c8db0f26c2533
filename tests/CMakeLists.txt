# One Catch2 executable per library; every TEST_CASE becomes a ctest test.
# Under the sanitizers, statistical tests run a slice of their seeds (support/workload.hpp).
if(TRACKCOVER_SANITIZE)
  add_compile_definitions(TRACKCOVER_SANITIZED_BUILD)
endif()
add_executable(test_sim
  sim/test_distribution.cpp
  sim/test_target_model.cpp
  sim/test_vehicle.cpp
  sim/test_scenario_loader.cpp
  sim/test_world.cpp
  sim/test_resources.cpp
  sim/test_output_files.cpp
  sim/test_temporaries.cpp
  sim/test_target_belief.cpp
  sim/test_sensor_model.cpp
  sim/test_belief_regularisation.cpp
)
target_link_libraries(test_sim PRIVATE trackcover::sim Catch2::Catch2WithMain trackcover_warnings)
target_include_directories(test_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_sim PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_sim)
# The full-disk case needs /dev/full: hidden from discovery ("[.dev_full]") and run here, so
# that where /dev/full is missing ctest reports it Skipped (the case then warns "skipped:
# /dev/full is missing") instead of Passed. TRACKCOVER_DEV_FULL=/nonexistent shows the skip;
# --warn NoTests fails the entry if the case is renamed.
add_test(NAME sim.output_files.dev_full
         COMMAND test_sim --warn NoTests
                 "output files: a full disk gives an error naming the file and leaves no temporary")
set_tests_properties(sim.output_files.dev_full PROPERTIES
                     SKIP_REGULAR_EXPRESSION "skipped: ")

add_executable(test_planners
  planners/test_registry.cpp
  planners/test_site_planners.cpp
  planners/test_potential.cpp
  planners/test_greedy.cpp
  planners/test_vim.cpp
  planners/test_control_problem.cpp
  planners/test_vim_optimizer.cpp
  planners/test_closed_loop.cpp
  planners/test_paper_vim.cpp
  planners/test_first_order_optimality.cpp
)
target_link_libraries(test_planners PRIVATE trackcover::planners trackcover::eval Catch2::Catch2WithMain
                                            trackcover_warnings)
# White-box: the planner families' private headers (planners/src/greedy/, sites/, potential/,
# optimal_control/: control_problem.hpp in test_control_problem.cpp, box_quasi_newton.hpp and
# vim_optimizer.hpp in test_vim_optimizer.cpp). The tables of docs/baselines.md, which assert
# nothing, are printed by bench/bench_baseline_table.cpp.
target_include_directories(test_planners PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/planners/src)
target_compile_definitions(test_planners PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_planners)

# The command-line grammar (tools/command_line.hpp), parsed without running anything.
# ... and the progress display (tools/progress.hpp), on files standing in for a terminal.
add_executable(test_tools tools/test_command_line.cpp tools/test_progress.cpp
                          ${PROJECT_SOURCE_DIR}/tools/progress.cpp)
target_include_directories(test_tools PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(test_tools PRIVATE trackcover_command_line trackcover::planners
                                         Catch2::Catch2WithMain trackcover_warnings)
catch_discover_tests(test_tools)

add_subdirectory(cli)
add_subdirectory(fuzz)  # replays of the fuzz targets' seeds and past findings

add_executable(test_render
  render/test_scene_building.cpp
  render/test_offscreen_renderer.cpp
  render/test_video.cpp
)
target_link_libraries(test_render PRIVATE trackcover::render Catch2::Catch2WithMain
                                          trackcover_warnings)
# White-box: the anti-aliasing geometry (render/src/tessellate.hpp) is tested directly.
target_include_directories(test_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${PROJECT_SOURCE_DIR}/render/src)
catch_discover_tests(test_render)

add_executable(test_coverage
  coverage/test_belief.cpp
  coverage/test_coverage_field.cpp
  coverage/test_cone_integral.cpp
  coverage/test_edge_cases.cpp
  coverage/test_exact_vs_sampling.cpp
  coverage/test_fast_coverage.cpp
  coverage/test_gradients.cpp
  coverage/test_probability_bounds.cpp
)
target_link_libraries(test_coverage PRIVATE trackcover::sim Catch2::Catch2WithMain
                                            trackcover_warnings)
# White-box: the cone integral (sim/src/coverage/cone.hpp) is tested directly.
target_include_directories(test_coverage PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/sim/src)
target_compile_definitions(test_coverage PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_coverage)

# The blank-frame guard, proven against the real failure: libGL linked before libOSMesa.
find_library(TRACKCOVER_LIBGL GL)
if(TRACKCOVER_LIBGL)
  add_executable(render_blank_frame_guard render/blank_frame_guard.cpp)
  target_link_libraries(render_blank_frame_guard PRIVATE -Wl,--no-as-needed ${TRACKCOVER_LIBGL}
                                                         trackcover::render trackcover_warnings)
  add_test(NAME render.blank_frame_guard COMMAND render_blank_frame_guard)
endif()

# Monte-Carlo evaluation (eval/): metrics against the coverage library,
# shared motion against the world with targets, the journal.
add_executable(test_montecarlo
  montecarlo/test_metrics.cpp
  montecarlo/test_shared_motion.cpp
  montecarlo/test_journal.cpp
  montecarlo/test_summary.cpp
  montecarlo/test_closed_loop.cpp
)
target_link_libraries(test_montecarlo PRIVATE trackcover::eval Catch2::Catch2WithMain
                                              trackcover_warnings)
target_include_directories(test_montecarlo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_montecarlo PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_montecarlo)

# Layering: no library includes one above it (sim < planners < eval < tools, render on sim
# only) and no two folders include each other (tests/layout/check_includes.py).
add_test(NAME layout.includes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_includes.py
                 ${PROJECT_SOURCE_DIR})

# The Python package (python/): pytest against the CLI's own numbers. Not in sanitized builds:
# an instrumented extension module cannot load into an uninstrumented python3.
if(TRACKCOVER_BUILD_PYTHON AND NOT TRACKCOVER_SANITIZE)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${TRACKCOVER_PYTHON_DIR};TRACKCOVER_SOURCE_DIR=${PROJECT_SOURCE_DIR};TRACKCOVER_BIN=$<TARGET_FILE:trackcover>"
    TIMEOUT 600)
endif()

# `cmake --install` and an out-of-tree project against the installed package
# (examples/custom_planner). Not in sanitized builds: the example is built without sanitizers.
if(NOT TRACKCOVER_SANITIZE)
  add_test(NAME install.custom_planner
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/custom_planner.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/custom_planner)
  set_tests_properties(install.custom_planner PROPERTIES TIMEOUT 900)
endif()
