# Benchmarks (Google Benchmark). Results and the commands that made them are in the README.
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE trackcover::sim trackcover::planners box2d::box2d
                                          benchmark::benchmark trackcover_warnings)
