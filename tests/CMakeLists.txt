# One Catch2 executable per library; every TEST_CASE becomes a ctest test.
add_executable(test_sim
  sim/test_distribution.cpp
  sim/test_target_model.cpp
  sim/test_vehicle.cpp
  sim/test_scenario_loader.cpp
  sim/test_world.cpp
)
target_link_libraries(test_sim PRIVATE trackcover::sim Catch2::Catch2WithMain trackcover_warnings)
target_include_directories(test_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_sim PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_sim)

add_executable(test_planners
  planners/test_registry.cpp
  planners/test_site_planners.cpp
)
target_link_libraries(test_planners PRIVATE trackcover::planners Catch2::Catch2WithMain
                                            trackcover_warnings)
target_include_directories(test_planners PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_planners PRIVATE TRACKCOVER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(test_planners)

add_subdirectory(cli)
