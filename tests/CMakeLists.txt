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
  scene/scene_schema_test.cpp
  analysis/flock_metrics_test.cpp
  analysis/energy_test.cpp
  analysis/spectrum_test.cpp
  io/csv_reader_test.cpp
  io/h5md_test.cpp
  io/state_stream_test.cpp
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
  bullet/world_state_test.cpp
  run/checkpoint_test.cpp
  bullet/tick_hook_test.cpp
  world/triangle_mesh_test.cpp
  world/obstacle_field_test.cpp
  world/hunter_test.cpp
  render/renderer_test.cpp
  render/scene_renderer_test.cpp
  fuzz/fuzz_regressions_test.cpp
  fuzz/fuzz_checks.cpp
)
target_link_libraries(flock2_tests PRIVATE flock2::flock2 GTest::gtest_main HDF5::HDF5)
target_include_directories(flock2_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(flock2_tests PRIVATE FLOCK2_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(flock2_tests DISCOVERY_TIMEOUT 60)

# flock2_cli_test(NAME EXIT REGEX COMMAND...): runs COMMAND in the source folder through
# run/check_exit.cmake; passes only when the exit code is EXIT and the output then matches
# REGEX (the text after "exit EXIT: ", which is the first line of stderr, then stderr, stdout).
function(flock2_cli_test name exit_code regex)
  string(REPLACE ";" "," command "${ARGN}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DCOMMAND=${command}
    -DWORKDIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run/check_exit.cmake)
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "^exit ${exit_code}: ${regex}")
endfunction()
set(FLOCK2 $<TARGET_FILE:flock2-cli>)
set(RUN ${CMAKE_CURRENT_SOURCE_DIR}/run)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

# The command-line program answers --help and --version.
flock2_cli_test(cli.help 0 ".*Usage" ${FLOCK2} --help)
flock2_cli_test(cli.version 0
  ".*flock2 ${PROJECT_VERSION} \\(commit ([0-9a-f]+(-dirty)?|unknown)\\)" ${FLOCK2} --version)
flock2_cli_test(cli.demo 0 ".*bank" ${FLOCK2} demo --duration 3)

# The installed CMake package works for another project: install to a scratch prefix, then
# configure, build and run tests/package/consumer against it. (Not in the sanitizer build: the
# consumer would need the sanitizer runtime too.)
if(NOT FLOCK2_SANITIZE)
if(FLOCK2_PYTHON)
  set(package_python -DPYTHON=${FLOCK2_PYTHON_EXECUTABLE} -DPYTHON_DIR=${FLOCK2_PYTHON_INSTALL_DIR})
  set(package_regex ".*consumer: 1 bird.*python: 3 birds at t = 0.05 s")
else()
  set(package_python "")
  set(package_regex ".*consumer: 1 bird")
endif()
flock2_cli_test(package.find_package 0 "${package_regex}" ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
  -DWORK_DIR=${OUT}/package-check ${package_python}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
endif()

# The example program flies scenes/quick.toml in a world of its own.
flock2_cli_test(example.own_world 0 ".*1000 birds \\+ 1 tower"
  $<TARGET_FILE:own_world> ${PROJECT_SOURCE_DIR}/scenes/quick.toml 1.0)

# flock2 run: a bad scene is exit code 2 with the position; a short run writes its outputs.
flock2_cli_test(cli.run_bad_scene 2
  "error: --set social.fov: \\[social\\] fov: expected a number in \\[0.0, 360.0\\] degrees, got 400"
  ${FLOCK2} run scenes/quick.toml --set social.fov=400)
flock2_cli_test(cli.run_quick 0 ".*outputs: .*series.csv" ${FLOCK2} run scenes/quick.toml
  --set simulation.duration=0.5 simulation.settle_time=0 --out ${OUT}/run-quick --quiet)

# flock2 energy and flock2 waves end to end on small flocks: every output, and values checked.
flock2_cli_test(cli.energy_small 0 ".*energy outputs complete"
  ${RUN}/check_energy.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes ${OUT}/energy-small)
flock2_cli_test(cli.waves_small 0 ".*waves outputs complete"
  ${RUN}/check_waves.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes ${OUT}/waves-small)

# An attitude servo too fast for its step is refused at load, naming dt, the bandwidth and the fix.
flock2_cli_test(cli.exit2_attitude_too_fast_for_dt 2
  "error: --set flight.attitude_bandwidth: \\[flight\\] attitude_bandwidth: 400.0 at dt 0.005 s \\(scenes/quick.toml:[0-9]+:[0-9]+\\) is too fast for the step to integrate: .*lower attitude_bandwidth below 14 or dt below 0.000174 s"
  ${FLOCK2} run scenes/quick.toml --set flight.attitude_bandwidth=400)
# An explicit servo above its limit but within the implicit one's: the message names that too.
flock2_cli_test(cli.exit2_attitude_names_the_implicit_servo 2
  "error: --set flight.attitude_bandwidth: \\[flight\\] attitude_bandwidth: 12.0 at dt 0.005 s .*above the stable 1.179. lower attitude_bandwidth below 9.13 or dt below 0.00381 s, or set attitude_servo = \"implicit\""
  ${FLOCK2} run scenes/quick.toml --set flight.attitude_servo=explicit flight.attitude_bandwidth=12)
# An unstable scene stops with the bird, step, time and quantity that went non-finite, exit code
# 1. (An explicit servo with almost no damping, 0.02, passes the load's linear check but diverges
# through the nonlinear terms within about a second.)
flock2_cli_test(cli.non_finite_stops 1
  "[^\n]*\n.*the run stopped: non-finite [a-z ]+ of bird [0-9]+ at step [0-9]+ \\(t = "
  ${FLOCK2} run scenes/quick.toml --quiet --out ${OUT}/run-unstable
  --set flight.attitude_servo=explicit flight.attitude_bandwidth=12 flight.attitude_damping=0.02 simulation.duration=5
  simulation.settle_time=1)

# Command-line mistakes are one-line errors with exit code 2, each naming what was typed (and,
# where there is one, the fix).
foreach(case
    "unknown_flag|error: |run;scenes/quick.toml;--frobnicate"
    "missing_value|error: |run;scenes/quick.toml;--seed"
    "set_unknown_key|error: |run;scenes/quick.toml;--set;social.boundry=1"
    "set_wrong_type|error: |run;scenes/quick.toml;--set;social.fov=wide"
    "scene_is_folder|error: |run;scenes"
    "unwritable_out|error: |run;scenes/quick.toml;--out;/proc/flock2-out"
    "threads_zero|error: --threads: expected a thread count from 1 to 1024, got 0 \\(leave --threads out to use all cores\\)|run;scenes/quick.toml;--threads;0"
    "render_threads_zero|error: --threads: expected a thread count from 1 to 1024, got 0|render;scenes/quick.toml;--threads;0"
    "render_size|error: --size 20000x100: \\[render\\] width: expected an integer in \\[16, [0-9]+\\] pixels, got 20000|render;scenes/quick.toml;--size;20000x100"
    "scene_after_set|error: --set took \"scenes/quick.toml\" as an override \\(it has no '='\\), so no scene was given. put the scene file before --set|run;--set;social.boundary=0.4;scenes/quick.toml"
    "check_bad_scene|error: |check;scenes/quick.toml;--set;social.fov=400"
    "checkpoint_not_whole_steps|error: .*checkpoint_every: must be a whole number of steps \\(dt 0.005 s\\): use 0.005 or 0.01|run;scenes/quick.toml;--set;output.checkpoint_every=0.0071"
    "resume_with_scene|error: --resume out continues the run in that folder with its own scene.toml. leave out the scene, --set, --seed and --out|run;scenes/quick.toml;--resume;out"
    "resume_not_a_run|error: --resume scenes: not a run folder \\(no scene.toml\\)|run;--resume;scenes"
    "delay_not_whole_substeps|error: --set social.perception_delay: \\[social\\] perception_delay: must be a whole number of substeps \\(dt 0.005 s\\): use 0.075 or 0.08|run;scenes/quick.toml;--set;social.perception_delay=0.076")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  list(REMOVE_AT parts 0 1)
  flock2_cli_test(cli.exit2_${name} 2 "${regex}" ${FLOCK2} ${parts})
endforeach()
# A settle time longer than a --set duration is moved to half the run, with a notice.
flock2_cli_test(cli.short_run_settle_time 0
  "warning: --set simulation.duration=0.4: shorter than the scene's settle_time \\(5.0 s, scenes/quick.toml:[0-9]+:[0-9]+\\); settle_time 0.2 s \\(half the run\\) is used"
  ${FLOCK2} run scenes/quick.toml --quiet --out ${OUT}/run-short
  --set simulation.duration=0.4 flock.0.count=50)
# A run into an earlier run's folder removes that run's files only, and says what to look at.
flock2_cli_test(cli.out_folder_holds_one_run 0 ".*out folder holds one run"
  ${RUN}/check_out_folder.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${OUT}/out-folder)
# flock2 check: the resolved scene, the files, the estimate; a bad scene; a still of the spawn.
flock2_cli_test(cli.check 0 ".*check complete"
  ${RUN}/check_check.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${OUT}/check)
# SIGINT / SIGTERM mid-run: exit non-zero with a message, every file closed and parseable.
flock2_cli_test(cli.interrupted_run 0 ".*interrupt outputs complete"
  ${RUN}/check_interrupt.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${OUT}/interrupted)

# Checkpoint and restart: SIGTERM writes a checkpoint, --resume continues byte for byte, a
# foreign checkpoint is refused.
flock2_cli_test(cli.checkpoint_resume 0 ".*checkpoint resume complete"
  ${RUN}/check_checkpoint.sh ${FLOCK2} ${CMAKE_CURRENT_SOURCE_DIR}/run/checkpoint.toml
  ${OUT}/checkpoint)

# flock2 sweep: runs every variant, and after losing some, reruns only those.
flock2_cli_test(cli.sweep_resume 0 ".*sweep resume complete"
  ${RUN}/check_sweep.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${OUT}/sweep)

# flock2 analyze: the field observables of a short run, from its trajectory and from the run's own
# observables.csv; a folder that is not a run is a usage error.
flock2_cli_test(cli.analyze_run 0 ".*analyze outputs complete"
  ${RUN}/check_analyze.sh ${FLOCK2} ${PROJECT_SOURCE_DIR}/scenes/quick.toml ${OUT}/analyze)
flock2_cli_test(cli.analyze_not_a_run 2 "error: scenes: not a run folder \\(no scene.toml\\)"
  ${FLOCK2} analyze scenes)

# flock2 bench runs every model and layout (timings are not checked: they belong to benchmarks).
flock2_cli_test(cli.bench_smoke 0 ".*reynolds +dense +200" ${FLOCK2} bench --birds 200
  --settle-steps 5 --steps 5 --models flock2 reynolds --layouts sparse dense)

# flock2 render: a still of a short run, and a bad size is a usage error naming the fix.
flock2_cli_test(cli.render_still 0 ".*still: .*still.png" ${FLOCK2} render scenes/quick.toml
  --frame 0.5 --size 320x180 --set flock.0.count=200 --out ${OUT}/render-still --quiet)
flock2_cli_test(cli.render_bad_size 2
  "error: --size 99999x10: \\[render\\] width: expected an integer in \\[16, 16384\\] pixels, got 99999"
  ${FLOCK2} render scenes/quick.toml --size 99999x10)

# Under the sanitizers, a report fails the process (and so its test): one canary per sanitizer
# must die with its report, not print "no report".
if(FLOCK2_SANITIZE)
  add_executable(report_canary sanitize/report_canary.cpp)
  flock2_cli_test(sanitize.undefined_report_fails "[^0][^:]*" ".*runtime error: signed integer overflow"
    $<TARGET_FILE:report_canary> undefined)
  flock2_cli_test(sanitize.address_report_fails "[^0][^:]*" ".*heap-buffer-overflow"
    $<TARGET_FILE:report_canary> address)
endif()

# The Python module: pytest (Debian's python3-pytest) on tests/python/, one ctest test per file,
# with the module from the build tree; and the two examples of tools/examples/python/, writing
# into the build folder.
if(FLOCK2_PYTHON)
  set(FLOCK2_PYTHON_ENV
    "PYTHONPATH=${FLOCK2_PYTHON_BUILD_DIR}" "PYTHONDONTWRITEBYTECODE=1"
    "FLOCK2_CLI=$<TARGET_FILE:flock2-cli>" "FLOCK2_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "MPLBACKEND=Agg")
  foreach(name scene simulation run trajectory analysis)
    add_test(NAME python.${name}
      COMMAND ${FLOCK2_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              --basetemp=${OUT}/pytest-${name}
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${FLOCK2_PYTHON_ENV}")
  endforeach()
  add_test(NAME example.python_quickstart
    COMMAND ${FLOCK2_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/examples/python/quickstart.py
            --out ${OUT}/example-quickstart
    WORKING_DIRECTORY ${OUT})
  add_test(NAME example.python_h5md
    COMMAND ${FLOCK2_PYTHON_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/tools/examples/python/h5md_own_quantity.py
            --out ${OUT}/example-h5md
    WORKING_DIRECTORY ${OUT})
  set_tests_properties(example.python_quickstart PROPERTIES ENVIRONMENT "${FLOCK2_PYTHON_ENV}"
    PASS_REGULAR_EXPRESSION "quickstart: 1000 birds for 5.0 s")
  set_tests_properties(example.python_h5md PROPERTIES ENVIRONMENT "${FLOCK2_PYTHON_ENV}"
    PASS_REGULAR_EXPRESSION "h5md: 21 frames of 1000 birds")
endif()
