# Run a gate that must FAIL: exit code 1 (a property failed or a budget was exceeded — not 0, and
# not 2, a usage or configuration error), with a readable counterexample in its output.
#   cmake -DGATE=<exe> -DBUDGETS=<file> -DJUNIT=<file> -DLOG=<file> -DEXPECT=<text>,<text>,...
#         -P ExpectGateFailure.cmake
# EXPECT: comma-separated texts that must all appear in the gate's standard output (plain
# substrings, not regular expressions). The whole output is kept in LOG.
execute_process(COMMAND "${GATE}" --budgets "${BUDGETS}" --junit "${JUNIT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE "${LOG}" "${out}${err}")
if(NOT rc STREQUAL "1")
  message(FATAL_ERROR "${GATE} exited with ${rc}, expected 1 (a violation):\n${out}\n${err}")
endif()
string(REPLACE "," ";" expected "${EXPECT}")
foreach(text IN LISTS expected)
  string(FIND "${out}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${GATE} exited with 1 but its output lacks \"${text}\":\n${out}\n${err}")
  endif()
endforeach()
if(NOT EXISTS "${JUNIT}")
  message(FATAL_ERROR "${GATE} did not write ${JUNIT}")
endif()
file(READ "${JUNIT}" xml)
if(NOT xml MATCHES "<failure message=")
  message(FATAL_ERROR "${JUNIT} records no failure")
endif()
message(STATUS "the gate failed as it must (exit 1); its output (also in ${LOG}):\n${out}")
