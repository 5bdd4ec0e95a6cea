# libFuzzer drivers, built only with -DFLOCK2_FUZZ=ON and clang (tools/fuzz.sh). The
# checks themselves are in fuzz_checks.cpp, which the test suite also runs on every input under
# regressions/ (tests/fuzz/fuzz_regressions_test.cpp).
foreach(harness scene mesh)
  add_executable(${harness}_loader_fuzz ${harness}_loader_fuzz.cpp fuzz_checks.cpp)
  target_link_libraries(${harness}_loader_fuzz PRIVATE flock2::flock2)
  target_include_directories(${harness}_loader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(${harness}_loader_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
