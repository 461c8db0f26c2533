# Fuzz targets (docs/hardening.md, "Sanitizers and fuzzing"). Each fuzz_*.cpp defines
# LLVMFuzzerTestOneInput only, and is built twice: with libFuzzer in the clang fuzz build
# (TRACKCOVER_FUZZ, tools/fuzz.sh), and in every normal build into a replay driver that runs
# the seeds and the committed corpus of past findings (corpus/loader-crashes; the CLI fuzzer
# has found nothing yet, so its edge cases live with its seeds) as ctest tests.
set(fuzz_seeds_loader ${PROJECT_SOURCE_DIR}/scenarios)
set(fuzz_seeds_cli ${CMAKE_CURRENT_SOURCE_DIR}/seeds/cli)

if(TRACKCOVER_FUZZ)
  add_executable(fuzz_scenario_loader fuzz_scenario_loader.cpp)
  target_link_libraries(fuzz_scenario_loader PRIVATE trackcover::sim trackcover_warnings)
  add_executable(fuzz_cli fuzz_cli.cpp)
  target_link_libraries(fuzz_cli PRIVATE trackcover_command_line trackcover_warnings)
  foreach(target fuzz_scenario_loader fuzz_cli)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

add_executable(replay_scenario_loader fuzz_scenario_loader.cpp replay_main.cpp)
target_link_libraries(replay_scenario_loader PRIVATE trackcover::sim trackcover_warnings)
add_test(NAME fuzz.replay.scenario_loader
         COMMAND replay_scenario_loader ${fuzz_seeds_loader}
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/loader-crashes)

add_executable(replay_cli fuzz_cli.cpp replay_main.cpp)
target_link_libraries(replay_cli PRIVATE trackcover_command_line trackcover_warnings)
add_test(NAME fuzz.replay.cli COMMAND replay_cli ${fuzz_seeds_cli})
