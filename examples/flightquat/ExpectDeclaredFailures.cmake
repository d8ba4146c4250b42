# Run a gate that must PASS with known failures only: exit 0, no violation, no improvement, and
# every id in the budgets file's expected_failures reported as a known failure — so each listed
# failure really fails (else it would be "improved") and nothing else fails (else "violated").
#   cmake -DGATE=<exe> -DBUDGETS=<file> -DJUNIT=<file> -DLOG=<file> -P ExpectDeclaredFailures.cmake
# The ids are read from the budgets file's (single) expected_failures list.
file(READ "${BUDGETS}" budgets)
string(REGEX REPLACE "#[^\n]*" "" budgets "${budgets}")  # drop the comments (no '#' inside the strings)
# The list: '[', then non-']' text or quoted strings (an id may contain ']'), then ']'.
string(REGEX MATCH "expected_failures = \\[([^]\"]|\"[^\"]*\")*\\]" list "${budgets}")
string(REGEX MATCHALL "\"[^\"]+\"" ids "${list}")
list(LENGTH ids n)
if(n EQUAL 0)
  message(FATAL_ERROR "${BUDGETS} lists no expected_failures")
endif()
execute_process(COMMAND "${GATE}" --budgets "${BUDGETS}" --junit "${JUNIT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(WRITE "${LOG}" "${out}${err}")
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "${GATE} exited with ${rc}, expected 0:\n${out}\n${err}")
endif()
# The summary line's counts, read by their words (not by the line's layout).
string(REGEX MATCH "orientcheck gate: [^\n]*" summary "${out}")
set(counts "")
foreach(what IN ITEMS "violated" "improved" "known failure")
  string(REGEX MATCH "([0-9]+) ${what}" m "${summary}")
  list(APPEND counts "${CMAKE_MATCH_1}")
endforeach()
if(NOT counts STREQUAL "0;0;${n}")
  message(FATAL_ERROR "${GATE}: expected 0 violated, 0 improved and ${n} known failures (the expected_failures "
                      "of ${BUDGETS}), got:\n${summary}\n${out}\n${err}")
endif()
file(READ "${JUNIT}" xml)
foreach(quoted IN LISTS ids)
  string(REPLACE "\"" "" id "${quoted}")
  string(FIND "${xml}" "name=\"${id}\">\n      <system-out>known failure" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${JUNIT}: ${id} is not reported as a known failure")
  endif()
endforeach()
message(STATUS "the gate passed with exactly its ${n} declared-convention failures:\n${summary}")
