# Run a command and require an exact exit code (a usage error must be 2, not any failure).
#   cmake -DEXPECTED=<code> -DCOMMAND="<exe>;<arg>;..." [-DMESSAGE=<regex>] [-DFORBID=<regex>]
#         [-DABSENT=<path>] -P CheckExitCode.cmake
# A usage error (exit 2) must say why on stderr. MESSAGE must match what the command printed (stdout
# and stderr), FORBID must not (e.g. a 309-digit number); ABSENT is a file the command must not
# have created.
if(DEFINED ABSENT)
  file(REMOVE "${ABSENT}")
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECTED)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECTED}: ${COMMAND}\n${out}\n${err}")
endif()
if(EXPECTED EQUAL 2 AND err STREQUAL "")
  message(FATAL_ERROR "no message on stderr for: ${COMMAND}")
endif()
if(DEFINED MESSAGE AND NOT "${out}${err}" MATCHES "${MESSAGE}")
  message(FATAL_ERROR "the output does not say '${MESSAGE}': ${COMMAND}\n${out}\n${err}")
endif()
if(DEFINED FORBID AND "${out}${err}" MATCHES "${FORBID}")
  message(FATAL_ERROR "the output matches '${FORBID}', which it must not: ${COMMAND}\n${out}\n${err}")
endif()
if(DEFINED ABSENT AND EXISTS "${ABSENT}")
  message(FATAL_ERROR "${ABSENT} was written by: ${COMMAND}")
endif()
message(STATUS "exit ${rc} as expected; the command said: ${err}")
