# Runs COMMAND (a program and its arguments, comma separated) in WORKDIR and prints
# "exit N: <first line of stderr>", then the whole of stderr and of stdout. The tests' regular
# expressions start with "^exit N: ", so each checks the exit code and the output together
# (ctest's PASS_REGULAR_EXPRESSION alone ignores the exit code).
string(REPLACE "," ";" command "${COMMAND}")
execute_process(COMMAND ${command} WORKING_DIRECTORY ${WORKDIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err)
string(REGEX REPLACE "\n.*" "" first "${err}")
message("exit ${rc}: ${first}")
message("stderr: ${err}")
message("stdout: ${out}")
