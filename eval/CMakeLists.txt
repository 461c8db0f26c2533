# eval: Monte-Carlo evaluation (the engine, its journal, summaries, outputs and plots, the
# worker pool and the transport between ranks). Depends on sim and planners.
add_library(trackcover_eval
  src/montecarlo.cpp
  src/closed_loop.cpp
  src/tracks.cpp
  src/summary.cpp
  src/journal.cpp
  src/condition_pool.cpp
  src/local_transport.cpp
  src/mpi_transport.cpp
  src/run_folder.cpp
  src/run_request.cpp
  src/run.cpp
  src/outputs.cpp
  src/detection_outputs.cpp
  src/plots.cpp
  src/plan_report.cpp
)
target_include_directories(trackcover_eval PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>$<INSTALL_INTERFACE:include>
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(trackcover_eval PUBLIC trackcover::planners trackcover::sim
                                      PRIVATE Threads::Threads $<BUILD_INTERFACE:trackcover_warnings>)
add_library(trackcover::eval ALIAS trackcover_eval)

# Monte-Carlo across processes (mpi_transport.hpp): built when Open MPI is present; a program
# linking it still runs without mpirun (it joins MPI only when a launcher started it).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_compile_definitions(trackcover_eval PRIVATE TRACKCOVER_HAVE_MPI=1)
  target_link_libraries(trackcover_eval PRIVATE MPI::MPI_CXX)
endif()
set(TRACKCOVER_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)
