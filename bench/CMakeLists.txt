# Benchmarks (Google Benchmark). Results and the commands that made them are in the README.
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE trackcover::sim trackcover::planners box2d::box2d
                                          benchmark::benchmark trackcover_warnings)

# Rendering: 1280x720 frames built, drawn by OSMesa and read back (docs/render.md).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE trackcover::render trackcover::sim trackcover::planners
                                           benchmark::benchmark trackcover_warnings)
target_compile_definitions(bench_render PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Track coverage: precompute, fast J + gradient, exact P_d, sampling (docs/coverage.md).
add_executable(bench_coverage bench_coverage.cpp)
target_link_libraries(bench_coverage PRIVATE trackcover::sim benchmark::benchmark
                                             trackcover_warnings)
target_compile_definitions(bench_coverage PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# VIM against the direct method, n x K table (README, "VIM and the direct method").
add_executable(bench_planners bench_planners.cpp)
target_link_libraries(bench_planners PRIVATE trackcover::planners trackcover::eval trackcover::sim
                                             benchmark::benchmark trackcover_warnings)
target_compile_definitions(bench_planners PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One VIM iteration's evaluation against K: O(n K) (docs/vim.md). White-box: planners/src.
add_executable(bench_control_problem bench_control_problem.cpp)
target_link_libraries(bench_control_problem PRIVATE trackcover::planners trackcover::sim
                                                    benchmark::benchmark trackcover_warnings)
target_include_directories(bench_control_problem PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
target_compile_definitions(bench_control_problem PRIVATE
                           TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One closed-loop vim re-plan on the belief's predictive, n = 20 (docs/closed-loop.md, "Cost").
# White-box: planners/src.
add_executable(bench_replan bench_replan.cpp)
target_link_libraries(bench_replan PRIVATE trackcover::planners trackcover::sim
                                           benchmark::benchmark trackcover_warnings)
target_include_directories(bench_replan PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
target_compile_definitions(bench_replan PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a timing benchmark: prints the tables of docs/baselines.md on paper_fig5 through
# planners::FlyPlan (formerly the hidden test cases "[.baselines]" and "[.tuning]", which
# asserted nothing). The baseline table (seed 1 and the mean (SD) over seeds 1-20):
#   build/bin/bench_baseline_table
# the potential field's gain search (about half an hour on 2 cores):
#   build/bin/bench_baseline_table --tuning
# Loads the scenario through the tests' fixture (tests/support/paper_fig5.hpp).
add_executable(bench_baseline_table bench_baseline_table.cpp)
target_link_libraries(bench_baseline_table PRIVATE trackcover::planners trackcover::sim
                                                   trackcover_warnings)
target_include_directories(bench_baseline_table PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_baseline_table PRIVATE
                           TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a timing benchmark of Google's kind: the direct comparison's tables and figure (the paper's
# VIM against the default and the baselines; CPU per iteration against n and K with fitted
# slopes; J against CPU time), docs/benchmarks.md, "The paper's VIM and the direct methods".
# White-box: planners/src.
#   build/bin/bench_direct paper | growth | figure DIR
add_executable(bench_direct bench_direct.cpp)
target_link_libraries(bench_direct PRIVATE trackcover::planners trackcover::sim trackcover_warnings)
target_include_directories(bench_direct PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
target_compile_definitions(bench_direct PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
