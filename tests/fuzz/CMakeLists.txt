# libFuzzer harnesses (issue 9), built only with -DFLOCK2_FUZZ=ON and clang (tools/fuzz.sh).
add_executable(scene_loader_fuzz scene_loader_fuzz.cpp)
target_link_libraries(scene_loader_fuzz PRIVATE flock2::flock2)
target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer)
