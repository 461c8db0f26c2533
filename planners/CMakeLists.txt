# planners: the registry and every planner. Depends on sim.
add_library(trackcover_planners
  src/context.cpp
  src/evaluation.cpp
  src/montecarlo.cpp
  src/montecarlo_tracks.cpp
  src/montecarlo_summary.cpp
  src/montecarlo_journal.cpp
  src/params.cpp
  src/registry.cpp
  src/assignment.cpp
  src/site_tracking.cpp
  src/site_planner.cpp
  src/grid_planner.cpp
  src/random_planner.cpp
  src/potential_planner.cpp
  src/arrival_table.cpp
  src/greedy_placement.cpp
  src/greedy_planner.cpp
  src/control_problem.cpp
  src/plan_tracker.cpp
  src/optimal_control_planner.cpp
  src/box_quasi_newton.cpp
  src/vim_optimizer.cpp
  src/vim_planner.cpp
  src/direct_nlp.cpp
  src/direct_planner.cpp
)
target_include_directories(trackcover_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
target_link_libraries(trackcover_planners PUBLIC trackcover::sim PRIVATE PkgConfig::IPOPT Threads::Threads
                                                                         trackcover_warnings)
add_library(trackcover::planners ALIAS trackcover_planners)
