# The Python module flock2: a pybind11 extension (_flock2, src/) under a pure-Python package
# (flock2/), importable from the build tree (PYTHONPATH=<build>/python) and installed by
# `cmake --install` where Debian's python3 finds it.

# Debian's python3 (tools/setup.sh installs its numpy, h5py, pytest and matplotlib), not a
# python3 that happens to be first on PATH; -DFLOCK2_PYTHON_EXECUTABLE=... chooses another.
if(EXISTS /usr/bin/python3)
  set(_flock2_default_python /usr/bin/python3)
else()
  set(_flock2_default_python python3)
endif()
set(FLOCK2_PYTHON_EXECUTABLE ${_flock2_default_python} CACHE FILEPATH
  "The python3 the module is built for, tested with and installed for")
set(Python3_EXECUTABLE ${FLOCK2_PYTHON_EXECUTABLE})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# Where the package goes under the install prefix: Debian's python3 reads
# <prefix>/lib/python3.X/dist-packages for the prefixes /usr and /usr/local; other pythons
# their scheme's platlib.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import sys, sysconfig
v = '%d.%d' % sys.version_info[:2]
if any(p.endswith('dist-packages') for p in sys.path):
    print('lib/python' + v + '/dist-packages')
else:
    print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
  OUTPUT_VARIABLE _flock2_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _flock2_rc)
if(_flock2_rc)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot tell its package folder")
endif()
set(FLOCK2_PYTHON_INSTALL_DIR ${_flock2_site} CACHE STRING
  "Where `cmake --install` puts the flock2 package, relative to the prefix")

set(FLOCK2_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL
  "PYTHONPATH of the module in the build tree")
pybind11_add_module(_flock2 MODULE
  src/module.cpp
  src/scene_binding.cpp
  src/simulation_binding.cpp
  src/trajectory_binding.cpp
  src/analysis_binding.cpp
  src/run_binding.cpp)
target_link_libraries(_flock2 PRIVATE flock2::flock2 flock2_run_folder)
target_compile_options(_flock2 PRIVATE -Wall -Wextra)
set_target_properties(_flock2 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/flock2)

# The pure-Python part, copied beside the extension (copied again when it changes).
set(_flock2_py __init__.py _scene.py _simulation.py _trajectory.py _analysis.py)
foreach(f ${_flock2_py})
  configure_file(flock2/${f} ${CMAKE_CURRENT_BINARY_DIR}/flock2/${f} COPYONLY)
  install(FILES flock2/${f} DESTINATION ${FLOCK2_PYTHON_INSTALL_DIR}/flock2)
endforeach()
install(TARGETS _flock2 LIBRARY DESTINATION ${FLOCK2_PYTHON_INSTALL_DIR}/flock2)
