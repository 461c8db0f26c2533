# tools: the `trackcover` executable, a thin CLI over the libraries.
add_executable(trackcover
  main.cpp
  cli_common.cpp
  progress.cpp
  cmd_validate.cpp
  cmd_run.cpp
)
target_link_libraries(trackcover PRIVATE trackcover::sim trackcover::planners CLI11::CLI11
                                         trackcover_warnings)
