find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(flock2_tests
  flight/body_state_test.cpp
  flight/wing_profile_test.cpp
  flight/flight_model_test.cpp
  flight/attitude_controller_test.cpp
  neighbours/neighbourhood_test.cpp
  social/social_terms_test.cpp
  bullet/broadphase_neighbours_test.cpp
  bullet/flock_test.cpp
  bullet/tick_hook_test.cpp
)
target_link_libraries(flock2_tests PRIVATE flock2::flock2 GTest::gtest_main)
target_include_directories(flock2_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(flock2_tests DISCOVERY_TIMEOUT 60)

# The command-line program answers --help and --version.
add_test(NAME cli.help COMMAND flock2-cli --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "Usage")
add_test(NAME cli.version COMMAND flock2-cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "flock2 ${PROJECT_VERSION}")
add_test(NAME cli.demo COMMAND flock2-cli demo --duration 3)
set_tests_properties(cli.demo PROPERTIES PASS_REGULAR_EXPRESSION "bank")

# The installed CMake package works for another project: install to a scratch prefix, then
# configure, build and run tests/package/consumer against it.
add_test(NAME package.find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
set_tests_properties(package.find_package PROPERTIES PASS_REGULAR_EXPRESSION "consumer: 1 bird")
