# The command-line grammar alone (command_line.hpp): CLI11 and the options structs, no
# library of ours, so the CLI fuzz target (tests/fuzz) links just this.
add_library(trackcover_command_line STATIC command_line.cpp)
target_include_directories(trackcover_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trackcover_command_line PUBLIC CLI11::CLI11 PRIVATE trackcover_warnings)
if(TRACKCOVER_FUZZ)
  return()  # the fuzz-only build needs nothing else from here
endif()

# tools: the `trackcover` executable, a thin CLI over the libraries.
add_executable(trackcover
  main.cpp
  cli_common.cpp
  progress.cpp
  cmd_validate.cpp
  cmd_run.cpp
  cmd_montecarlo.cpp
  cmd_plan.cpp
  render_cli.cpp
  staged_directory.cpp
  cmd_figure.cpp
  cmd_coverage.cpp
)
target_link_libraries(trackcover PRIVATE trackcover_command_line trackcover::sim
                                         trackcover::planners trackcover::eval
                                         trackcover::render
                                         trackcover_warnings)
