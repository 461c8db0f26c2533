# planners: the registry and every planner. Depends on sim.
add_library(trackcover_planners
  src/params.cpp
  src/registry.cpp
  src/assignment.cpp
  src/site_tracking.cpp
  src/site_planner.cpp
  src/grid_planner.cpp
  src/random_planner.cpp
)
target_include_directories(trackcover_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackcover_planners PUBLIC trackcover::sim PRIVATE trackcover_warnings)
add_library(trackcover::planners ALIAS trackcover_planners)
