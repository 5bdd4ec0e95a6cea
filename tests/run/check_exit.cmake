# Runs flock2 with ARGS (comma separated) and prints "exit N: <first stderr line>".
string(REPLACE "," ";" args "${ARGS}")
execute_process(COMMAND ${FLOCK2} ${args} WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err)
string(REGEX REPLACE "\n.*" "" first "${err}")
message("exit ${rc}: ${first}")
