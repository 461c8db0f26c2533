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
  montecarlo_pool.cpp
  montecarlo_mpi.cpp
  montecarlo_outputs.cpp
  montecarlo_plots.cpp
  cmd_plan.cpp
  render_cli.cpp
  staged_directory.cpp
  heatmap.cpp
  cmd_figure.cpp
  cmd_coverage.cpp
)
target_link_libraries(trackcover PRIVATE trackcover_command_line trackcover::sim
                                         trackcover::planners trackcover::render
                                         trackcover_warnings)

# Monte-Carlo across processes (tools/montecarlo_mpi.hpp): built when Open MPI is present; the
# executable still runs without mpirun (it joins MPI only when a launcher started it).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_compile_definitions(trackcover PRIVATE TRACKCOVER_HAVE_MPI=1)
  target_link_libraries(trackcover PRIVATE MPI::MPI_CXX)
endif()
set(TRACKCOVER_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)
