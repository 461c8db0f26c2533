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
  src/output_folders.cpp
  src/temporaries.cpp
  src/resources.cpp
  src/input_files.cpp
  # closed loop (issue 20): the particle belief over each target and its predictive
  src/target_belief.cpp
  src/belief_predictive.cpp
  # track coverage (issue 3): beliefs, exact and fast P_d
  src/coverage/belief.cpp
  src/coverage/belief_build.cpp
  src/coverage/cone.cpp
  src/coverage/exact.cpp
  src/coverage/fast.cpp
  src/coverage/field.cpp
  src/coverage/kernel.cpp
  src/coverage/marginal.cpp
  src/coverage/model.cpp
  src/coverage/quadrature.cpp
  src/coverage/spline.cpp
  src/coverage/stencil.cpp
)
target_include_directories(trackcover_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>$<INSTALL_INTERFACE:include>
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackcover_sim PUBLIC Eigen3::Eigen PRIVATE box2d::box2d yaml-cpp
                                     $<BUILD_INTERFACE:trackcover_warnings>)
# FastCoverage precomputes time marginals on worker threads.
target_link_libraries(trackcover_sim PRIVATE Threads::Threads)
add_library(trackcover::sim ALIAS trackcover_sim)
