# planners: the registry and every planner. Depends on sim.
add_library(trackcover_planners
  src/context.cpp
  src/evaluation.cpp
  src/params.cpp
  src/registry.cpp
  src/preflight.cpp
  src/builtin_planners.cpp
  src/closed_loop/loop_params.cpp
  src/closed_loop/replan_schedule.cpp
  src/closed_loop/predictive.cpp
  src/sites/assignment.cpp
  src/sites/site_tracking.cpp
  src/sites/separation_keeper.cpp
  src/sites/site_planner.cpp
  src/sites/grid_planner.cpp
  src/sites/random_planner.cpp
  src/potential/potential_planner.cpp
  src/greedy/arrival_table.cpp
  src/greedy/greedy_placement.cpp
  src/greedy/greedy_planner.cpp
  src/optimal_control/control_problem.cpp
  src/optimal_control/first_order_optimality.cpp
  src/optimal_control/work_split.cpp
  src/optimal_control/plan_tracker.cpp
  src/optimal_control/optimal_control_planner.cpp
  src/optimal_control/belief_replan.cpp
  src/optimal_control/search_start.cpp
  src/optimal_control/box_quasi_newton.cpp
  src/optimal_control/vim_optimizer.cpp
  src/optimal_control/paper_vim.cpp
  src/optimal_control/vim_planner.cpp
  src/optimal_control/direct_rounds.cpp
  src/optimal_control/direct_nlp.cpp
  src/optimal_control/slsqp_direct.cpp
  src/optimal_control/direct_planner.cpp
)
target_include_directories(trackcover_planners PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>$<INSTALL_INTERFACE:include>
                                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# SQP for the direct method (slsqp_direct.hpp): Debian's libnlopt-cxx-dev.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
target_link_libraries(trackcover_planners PUBLIC trackcover::sim PRIVATE PkgConfig::IPOPT PkgConfig::NLOPT Threads::Threads
                                                                         $<BUILD_INTERFACE:trackcover_warnings>)
add_library(trackcover::planners ALIAS trackcover_planners)
