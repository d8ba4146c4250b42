# Run a command and require an exact exit code (a usage error must be 2, not any failure).
#   cmake -DEXPECTED=<code> -DCOMMAND="<exe>;<arg>;..." -P CheckExitCode.cmake
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECTED)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECTED}: ${COMMAND}\n${out}\n${err}")
endif()
if(err STREQUAL "")
  message(FATAL_ERROR "no message on stderr for: ${COMMAND}")
endif()
