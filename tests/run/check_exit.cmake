# Runs flock2 with ARGS (comma separated); prints "exit N: <first stderr line>" and then the whole
# of stderr, for the tests' regular expressions.
string(REPLACE "," ";" args "${ARGS}")
execute_process(COMMAND ${FLOCK2} ${args} WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err)
string(REGEX REPLACE "\n.*" "" first "${err}")
message("exit ${rc}: ${first}")
message("stderr: ${err}")
