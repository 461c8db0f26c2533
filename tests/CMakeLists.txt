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
