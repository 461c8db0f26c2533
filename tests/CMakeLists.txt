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
)
target_link_libraries(test_sim PRIVATE trackcover::sim Catch2::Catch2WithMain trackcover_warnings)
target_include_directories(test_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_sim PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_sim)

add_executable(test_planners
  planners/test_registry.cpp
  planners/test_site_planners.cpp
  planners/test_potential.cpp
  planners/test_greedy.cpp
  planners/test_baseline_table.cpp
  planners/test_vim.cpp
  planners/test_control_problem.cpp
)
target_link_libraries(test_planners PRIVATE trackcover::planners Catch2::Catch2WithMain
                                            trackcover_warnings)
# White-box: the optimal-control core (planners/src/control_problem.hpp, box_quasi_newton.hpp).
target_include_directories(test_planners PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${PROJECT_SOURCE_DIR}/planners/src)
target_compile_definitions(test_planners PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_planners)

# The command-line grammar (tools/command_line.hpp), parsed without running anything.
add_executable(test_tools tools/test_command_line.cpp)
target_link_libraries(test_tools PRIVATE trackcover_command_line Catch2::Catch2WithMain
                                         trackcover_warnings)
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
)
target_link_libraries(test_coverage PRIVATE trackcover::sim Catch2::Catch2WithMain
                                            trackcover_warnings)
# White-box: the cone integral (sim/src/coverage_cone.hpp) is tested directly.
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

# Monte-Carlo evaluation (planners/montecarlo*.hpp): metrics against the coverage library,
# shared motion against the world with targets, the journal.
add_executable(test_montecarlo
  montecarlo/test_metrics.cpp
  montecarlo/test_shared_motion.cpp
  montecarlo/test_journal.cpp
  montecarlo/test_summary.cpp
)
target_link_libraries(test_montecarlo PRIVATE trackcover::planners Catch2::Catch2WithMain
                                              trackcover_warnings)
target_include_directories(test_montecarlo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_montecarlo PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_montecarlo)
