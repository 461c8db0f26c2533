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
  src/resources.cpp
  # track coverage (issue 3): beliefs, exact and fast P_d
  src/belief.cpp
  src/belief_build.cpp
  src/coverage_cone.cpp
  src/coverage_exact.cpp
  src/coverage_fast.cpp
  src/coverage_field.cpp
  src/coverage_kernel.cpp
  src/coverage_marginal.cpp
  src/coverage_model.cpp
  src/coverage_quadrature.cpp
  src/coverage_spline.cpp
  src/coverage_stencil.cpp
)
target_include_directories(trackcover_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackcover_sim PUBLIC Eigen3::Eigen PRIVATE box2d::box2d yaml-cpp
                                     trackcover_warnings)
# FastCoverage precomputes time marginals on worker threads.
target_link_libraries(trackcover_sim PRIVATE Threads::Threads)
add_library(trackcover::sim ALIAS trackcover_sim)
