# sim: the world, scenarios and target/vehicle models. Depends on nothing of ours.
add_library(trackcover_sim
  src/distribution.cpp
  src/random.cpp
  src/target_model.cpp
  src/vehicle.cpp
  src/scenario.cpp
  src/scenario_loader.cpp
  src/yaml_reader.cpp
  src/physics.cpp
  src/world.cpp
  src/mission.cpp
  src/mission_io.cpp
  src/output_files.cpp
)
target_include_directories(trackcover_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackcover_sim PUBLIC Eigen3::Eigen PRIVATE box2d::box2d yaml-cpp
                                     trackcover_warnings)
add_library(trackcover::sim ALIAS trackcover_sim)
