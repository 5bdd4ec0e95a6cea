find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(flock2_tests
  flight/body_state_test.cpp
  flight/wing_profile_test.cpp
  flight/flight_model_test.cpp
  flight/attitude_controller_test.cpp
  neighbours/neighbourhood_test.cpp
  social/social_terms_test.cpp
  social/target_integrator_test.cpp
  social/flock2_perception_test.cpp
  scene/scene_loader_test.cpp
  analysis/flock_metrics_test.cpp
  analysis/energy_test.cpp
  analysis/spectrum_test.cpp
  io/csv_reader_test.cpp
  analysis/flock_clusters_test.cpp
  analysis/flock_border_test.cpp
  analysis/flock_spacing_test.cpp
  analysis/flock_shape_test.cpp
  analysis/flock_order_test.cpp
  analysis/correlation_test.cpp
  analysis/turn_propagation_test.cpp
  analysis/kymograph_test.cpp
  analysis/field_observables_test.cpp
  run/scene_run_test.cpp
  bullet/broadphase_neighbours_test.cpp
  bullet/flock_test.cpp
  bullet/parallel_world_test.cpp
  bullet/tick_hook_test.cpp
  world/triangle_mesh_test.cpp
  world/obstacle_field_test.cpp
  world/hunter_test.cpp
  render/renderer_test.cpp
  fuzz/fuzz_regressions_test.cpp
  fuzz/fuzz_checks.cpp
)
target_link_libraries(flock2_tests PRIVATE flock2::flock2 GTest::gtest_main)
target_include_directories(flock2_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flock2_tests PRIVATE FLOCK2_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(flock2_tests DISCOVERY_TIMEOUT 60)

# The command-line program answers --help and --version.
add_test(NAME cli.help COMMAND flock2-cli --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "Usage")
add_test(NAME cli.version COMMAND flock2-cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION
  "flock2 ${PROJECT_VERSION} \\(commit [0-9a-f]+(-dirty)?|unknown\\)")
add_test(NAME cli.demo COMMAND flock2-cli demo --duration 3)
set_tests_properties(cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "bank")

# The installed CMake package works for another project: install to a scratch prefix, then
# configure, build and run tests/package/consumer against it. (Not in the sanitizer build: the
# consumer would need the sanitizer runtime too.)
if(NOT FLOCK2_SANITIZE)
add_test(NAME package.find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
set_tests_properties(package.find_package PROPERTIES PASS_REGULAR_EXPRESSION "consumer: 1 bird")
endif()

# The example program flies scenes/quick.toml in a world of its own.
add_test(NAME example.own_world COMMAND own_world ${PROJECT_SOURCE_DIR}/scenes/quick.toml 1.0)
set_tests_properties(example.own_world PROPERTIES PASS_REGULAR_EXPRESSION "1000 birds \\+ 1 tower")

# flock2 run: a bad scene is exit code 2 with the position; a short run writes its outputs.
add_test(NAME cli.run_bad_scene COMMAND flock2-cli run ${PROJECT_SOURCE_DIR}/scenes/quick.toml
  --set social.fov=400)
set_tests_properties(cli.run_bad_scene PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.run_bad_scene_message COMMAND flock2-cli run ${PROJECT_SOURCE_DIR}/scenes/quick.toml
  --set social.fov=400)
set_tests_properties(cli.run_bad_scene_message PROPERTIES PASS_REGULAR_EXPRESSION
  "--set social.fov: \\[social\\] fov: expected a number in \\[0.0, 360.0\\] degrees, got 400")
add_test(NAME cli.run_quick COMMAND flock2-cli run ${PROJECT_SOURCE_DIR}/scenes/quick.toml
  --set simulation.duration=0.5 simulation.settle_time=0 --out ${CMAKE_CURRENT_BINARY_DIR}/run-quick
  --quiet)
set_tests_properties(cli.run_quick PROPERTIES PASS_REGULAR_EXPRESSION "outputs: .*series.csv")

# flock2 energy end to end on small flocks: the table, and both figures drawn by gnuplot.
add_test(NAME cli.energy_small COMMAND ${CMAKE_COMMAND}
  -DFLOCK2=$<TARGET_FILE:flock2-cli> -DSCENES=${PROJECT_SOURCE_DIR}/scenes
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/energy-small -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_energy.cmake)
set_tests_properties(cli.energy_small PROPERTIES PASS_REGULAR_EXPRESSION "energy outputs complete")

# flock2 waves end to end on small flocks: both spectra, events and figures.
add_test(NAME cli.waves_small COMMAND ${CMAKE_COMMAND}
  -DFLOCK2=$<TARGET_FILE:flock2-cli> -DSCENES=${PROJECT_SOURCE_DIR}/scenes
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/waves-small -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_waves.cmake)
set_tests_properties(cli.waves_small PROPERTIES PASS_REGULAR_EXPRESSION "waves outputs complete")

# An unstable scene (attitude servo far faster than the step can integrate) stops with the bird,
# step, time and quantity that went non-finite, exit code 1.
add_test(NAME cli.non_finite_stops COMMAND ${CMAKE_COMMAND} -DFLOCK2=$<TARGET_FILE:flock2-cli>
  -DARGS=run,scenes/quick.toml,--quiet,--out,${CMAKE_CURRENT_BINARY_DIR}/run-unstable,--set,flight.attitude_bandwidth=400,simulation.duration=5,simulation.settle_time=1
  -DWORKDIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_exit.cmake)
set_tests_properties(cli.non_finite_stops PROPERTIES PASS_REGULAR_EXPRESSION
  "exit 1: [^\n]*\n.*the run stopped: non-finite [a-z ]+ of bird [0-9]+ at step [0-9]+ \\(t = ")

# Command-line mistakes are one-line errors with exit code 2 (checked by tests/run/check_exit.cmake).
foreach(case
    "unknown_flag|run;scenes/quick.toml;--frobnicate"
    "missing_value|run;scenes/quick.toml;--seed"
    "set_unknown_key|run;scenes/quick.toml;--set;social.boundry=1"
    "set_wrong_type|run;scenes/quick.toml;--set;social.fov=wide"
    "scene_is_folder|run;scenes"
    "unwritable_out|run;scenes/quick.toml;--out;/proc/flock2-out"
    "threads_zero|run;scenes/quick.toml;--threads;0"
    "render_threads_zero|render;scenes/quick.toml;--threads;0"
    "render_size|render;scenes/quick.toml;--size;20000x100"
    "scene_after_set|run;--set;social.boundary=0.4;scenes/quick.toml"
    "check_bad_scene|check;scenes/quick.toml;--set;social.fov=400")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(REMOVE_AT parts 0)
  string(REPLACE ";" "," args "${parts}")
  add_test(NAME cli.exit2_${name} COMMAND ${CMAKE_COMMAND} -DFLOCK2=$<TARGET_FILE:flock2-cli>
    -DARGS=${args} -DWORKDIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_exit.cmake)
  set_tests_properties(cli.exit2_${name} PROPERTIES PASS_REGULAR_EXPRESSION "exit 2: error: ")
endforeach()

# ... and each names what was typed and the fix.
foreach(case
    "threads_zero|error: --threads: expected a thread count from 1 to 1024, got 0 \\(leave --threads out to use all cores\\)"
    "render_threads_zero|error: --threads: expected a thread count from 1 to 1024, got 0"
    "render_size|error: --size 20000x100: \\[render\\] width: expected an integer in \\[16, [0-9]+\\] pixels, got 20000"
    "scene_after_set|error: --set took \"scenes/quick.toml\" as an override \\(it has no '='\\), so no scene was given; put the scene file before --set")
  string(FIND "${case}" "|" bar)
  string(SUBSTRING "${case}" 0 ${bar} name)
  math(EXPR from "${bar} + 1")
  string(SUBSTRING "${case}" ${from} -1 regex)
  set_tests_properties(cli.exit2_${name} PROPERTIES PASS_REGULAR_EXPRESSION "exit 2: ${regex}")
endforeach()
# A settle time longer than a --set duration is moved to half the run, with a notice.
add_test(NAME cli.short_run_settle_time COMMAND ${CMAKE_COMMAND} -DFLOCK2=$<TARGET_FILE:flock2-cli>
  -DARGS=run,scenes/quick.toml,--quiet,--out,${CMAKE_CURRENT_BINARY_DIR}/run-short,--set,simulation.duration=0.4,flock.0.count=50
  -DWORKDIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_exit.cmake)
set_tests_properties(cli.short_run_settle_time PROPERTIES PASS_REGULAR_EXPRESSION
  "exit 0: warning: --set simulation.duration=0.4: shorter than the scene's settle_time \\(5.0 s, scenes/quick.toml:[0-9]+:[0-9]+\\); settle_time 0.2 s \\(half the run\\) is used")
# A run into an earlier run's folder removes that run's files only, and says what to look at.
add_test(NAME cli.out_folder_holds_one_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/check_out_folder.sh
  $<TARGET_FILE:flock2-cli> ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${CMAKE_CURRENT_BINARY_DIR}/out-folder)
set_tests_properties(cli.out_folder_holds_one_run PROPERTIES PASS_REGULAR_EXPRESSION "out folder holds one run")
# flock2 check: the resolved scene, the files, the estimate; a bad scene; a still of the spawn.
add_test(NAME cli.check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/check_check.sh
  $<TARGET_FILE:flock2-cli> ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${CMAKE_CURRENT_BINARY_DIR}/check)
set_tests_properties(cli.check PROPERTIES PASS_REGULAR_EXPRESSION "check complete")
# SIGINT / SIGTERM mid-run: exit non-zero with a message, every file closed and parseable.
add_test(NAME cli.interrupted_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/check_interrupt.sh
  $<TARGET_FILE:flock2-cli> ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${CMAKE_CURRENT_BINARY_DIR}/interrupted)
set_tests_properties(cli.interrupted_run PROPERTIES PASS_REGULAR_EXPRESSION "interrupt outputs complete")

# flock2 sweep: runs every variant, and after losing some, reruns only those.
add_test(NAME cli.sweep_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/check_sweep.sh
  $<TARGET_FILE:flock2-cli> ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${CMAKE_CURRENT_BINARY_DIR}/sweep)
set_tests_properties(cli.sweep_resume PROPERTIES PASS_REGULAR_EXPRESSION "sweep resume complete")

# flock2 analyze: the field observables of a short run, from its trajectory and from the run's own
# observables.csv; a folder that is not a run is a usage error.
add_test(NAME cli.analyze_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/check_analyze.sh
  $<TARGET_FILE:flock2-cli> ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${CMAKE_CURRENT_BINARY_DIR}/analyze)
set_tests_properties(cli.analyze_run PROPERTIES PASS_REGULAR_EXPRESSION "analyze outputs complete")
add_test(NAME cli.analyze_not_a_run COMMAND ${CMAKE_COMMAND} -DFLOCK2=$<TARGET_FILE:flock2-cli>
  -DARGS=analyze,scenes -DWORKDIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_exit.cmake)
set_tests_properties(cli.analyze_not_a_run PROPERTIES PASS_REGULAR_EXPRESSION
  "exit 2: error: scenes: not a run folder \\(no scene.toml\\)")

# flock2 bench runs every model and layout (timings are not checked: they belong to benchmarks).
add_test(NAME cli.bench_smoke COMMAND flock2-cli bench --birds 200 --settle-steps 5 --steps 5
  --models flock2 reynolds --layouts sparse dense)
set_tests_properties(cli.bench_smoke PROPERTIES PASS_REGULAR_EXPRESSION "reynolds +dense +200")

# flock2 render: a still of a short run, and a bad size is a usage error naming the fix.
add_test(NAME cli.render_still COMMAND flock2-cli render ${PROJECT_SOURCE_DIR}/scenes/quick.toml
  --frame 0.5 --size 320x180 --set flock.0.count=200 --out ${CMAKE_CURRENT_BINARY_DIR}/render-still
  --quiet)
set_tests_properties(cli.render_still PROPERTIES PASS_REGULAR_EXPRESSION "still: .*still.png")
add_test(NAME cli.render_bad_size COMMAND flock2-cli render ${PROJECT_SOURCE_DIR}/scenes/quick.toml
  --size 99999x10)
set_tests_properties(cli.render_bad_size PROPERTIES PASS_REGULAR_EXPRESSION
  "error: --size 99999x10: \\[render\\] width: expected an integer in \\[16, 16384\\] pixels, got 99999")
