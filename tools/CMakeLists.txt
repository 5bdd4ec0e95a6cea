# What `flock2 run` does in its output folder around a run (the earlier run's files, the figures,
# the video): a library the command line and the Python module share.
add_library(flock2_run_folder STATIC flock2/run_folder.cpp flock2/run_outputs.cpp flock2/plots.cpp)
target_include_directories(flock2_run_folder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/flock2)
target_link_libraries(flock2_run_folder PUBLIC flock2::flock2)
target_compile_options(flock2_run_folder PRIVATE -Wall -Wextra)
set_target_properties(flock2_run_folder PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(NOT FLOCK2_BUILD_TOOLS)
  return()
endif()

find_package(CLI11 REQUIRED)

add_executable(flock2-cli flock2/main.cpp flock2/demo.cpp flock2/run_command.cpp
  flock2/bench.cpp flock2/energy_command.cpp flock2/scene_set.cpp
  flock2/waves_command.cpp flock2/sweep_command.cpp flock2/analyze_command.cpp
  flock2/cli_checks.cpp flock2/check_command.cpp flock2/run_estimate.cpp)
set_target_properties(flock2-cli PROPERTIES OUTPUT_NAME flock2)
target_link_libraries(flock2-cli PRIVATE flock2_run_folder CLI11::CLI11)
target_compile_options(flock2-cli PRIVATE -Wall -Wextra)
# flock2 check estimates wall time from the repository's benchmark figures.
target_compile_definitions(flock2-cli PRIVATE
  FLOCK2_BENCHMARKS="${PROJECT_SOURCE_DIR}/benchmarks/results.csv")
install(TARGETS flock2-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Example: a scene loaded into a caller's own world (run by the tests).
add_executable(own_world examples/own_world.cpp)
target_link_libraries(own_world PRIVATE flock2::flock2)
