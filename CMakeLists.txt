cmake_minimum_required(VERSION 3.25)
project(flock2 VERSION 0.1.0 DESCRIPTION "Flock2 orientation-based flocking on Bullet" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOCK2_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLOCK2_BUILD_TOOLS "Build the flock2 command-line tools" ON)
option(FLOCK2_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FLOCK2_SANITIZE)
  # Any report aborts the process, so a test with a finding fails (leak checking is on too).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(FLOCK2_FUZZ "Build the libFuzzer harnesses (clang only; see tools/fuzz.sh)" OFF)
if(FLOCK2_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOCK2_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything instrumented for coverage and checked by ASan + UBSan; harnesses add the driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Bullet through pkg-config, single precision (docs/design.md, "Measured facts about Bullet 3.24").
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # off-screen GL 3.3 core (llvmpipe)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(assimp REQUIRED)
# H5MD trajectories through HDF5's C API (Debian's libhdf5-dev, serial); FindHDF5 test-compiles
# C, so the C compiler is enabled for it (no source of the project is C).
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)

option(FLOCK2_PYTHON "Build the Python module flock2 (pybind11; python/)" ON)
if(FLOCK2_PYTHON AND (FLOCK2_SANITIZE OR FLOCK2_FUZZ))
  # An instrumented extension module cannot be loaded into an uninstrumented python3.
  message(STATUS "flock2: the Python module is not built with FLOCK2_SANITIZE or FLOCK2_FUZZ")
  set(FLOCK2_PYTHON OFF)
endif()

add_subdirectory(plugin)
if(FLOCK2_BUILD_TOOLS OR FLOCK2_PYTHON)
  add_subdirectory(tools)  # the command line; the run-folder library the Python module uses too
endif()
if(FLOCK2_PYTHON)
  add_subdirectory(python)
endif()
if(FLOCK2_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLOCK2_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Installable CMake package: find_package(flock2) gives flock2::flock2.
install(EXPORT flock2Targets NAMESPACE flock2:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flock2)
configure_package_config_file(cmake/flock2Config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/flock2Config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flock2)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flock2ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flock2Config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/flock2ConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flock2)
