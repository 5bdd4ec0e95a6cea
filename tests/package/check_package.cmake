# Installs the built project into WORK_DIR/prefix, then builds and runs a consumer project that
# uses find_package(flock2) and links flock2::flock2. With PYTHON (the interpreter) and
# PYTHON_DIR (the module's folder under the prefix), also imports the installed Python module
# from there and flies a few birds, and checks that PYTHON reads PYTHON_DIR under the default
# prefix /usr/local without being told.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build
  -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer configure failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer build failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer run failed: ${rc}")
endif()

if(PYTHON)
  set(site ${WORK_DIR}/prefix/${PYTHON_DIR})
  if(NOT EXISTS ${site}/flock2/__init__.py)
    message(FATAL_ERROR "the Python module is not installed in ${site}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} PYTHONDONTWRITEBYTECODE=1
    ${PYTHON} -c "import flock2, sys
assert flock2.__file__.startswith('${site}'), flock2.__file__
s = flock2.parse_scene('[[flock]]\\ncount = 3\\n')
sim = flock2.Simulation(s, threads=1)
sim.step(10)
print('python: %d birds at t = %.2f s from %s' % (sim.bird_count, sim.time, flock2.__file__))"
    RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "the installed Python module does not import: ${rc}")
  endif()
  execute_process(COMMAND ${PYTHON} -c
    "import sys; sys.exit(0 if '/usr/local/${PYTHON_DIR}' in sys.path else 1)"
    RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${PYTHON} does not read /usr/local/${PYTHON_DIR}; set FLOCK2_PYTHON_INSTALL_DIR")
  endif()
endif()
