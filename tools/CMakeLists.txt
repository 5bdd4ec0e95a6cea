find_package(CLI11 REQUIRED)

add_executable(flock2-cli flock2/main.cpp flock2/demo.cpp flock2/run_command.cpp
  flock2/bench.cpp flock2/energy_command.cpp flock2/plots.cpp flock2/scene_set.cpp
  flock2/waves_command.cpp flock2/sweep_command.cpp flock2/analyze_command.cpp
  flock2/cli_checks.cpp flock2/run_outputs.cpp flock2/check_command.cpp flock2/run_estimate.cpp)
set_target_properties(flock2-cli PROPERTIES OUTPUT_NAME flock2)
target_link_libraries(flock2-cli PRIVATE flock2::flock2 CLI11::CLI11)
target_compile_options(flock2-cli PRIVATE -Wall -Wextra)
# flock2 check estimates wall time from the repository's benchmark figures.
target_compile_definitions(flock2-cli PRIVATE
  FLOCK2_BENCHMARKS="${PROJECT_SOURCE_DIR}/benchmarks/results.csv")
install(TARGETS flock2-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Example: a scene loaded into a caller's own world (run by the tests).
add_executable(own_world examples/own_world.cpp)
target_link_libraries(own_world PRIVATE flock2::flock2)
