# cmake -P script of the CTest tests of label gate (cli/CMakeLists.txt):
#   -DTOOL=<orientcheck> -DDATA=<cli/tests/gate> -DOUT=<scratch dir>
# 1. Each malformed budgets file exits 2 with a message naming the file and line.
# 2. A planted violation exits 1, names the budget first, and writes JUnit XML that xmllint accepts.
# 3. `orientcheck diff` of a result with itself exits 0; with a planted regression exits 1 and names it;
#    with a malformed file exits 2.
file(MAKE_DIRECTORY "${OUT}")
function(expect_exit code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "expected exit ${code}, got ${rc}: ${ARGN}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

# 1. Malformed budgets: exit 2, file and line named.
foreach(bad IN ITEMS syntax_error:2 unknown_metric:7 wrong_type:4 unknown_method:4 unknown_backend:3 wrong_schema:1)
  string(REPLACE ":" ";" parts "${bad}")
  list(GET parts 0 name)
  list(GET parts 1 line)
  expect_exit(2 "${TOOL}" gate --budgets "${DATA}/${name}.toml")
  if(NOT last_err MATCHES "${name}\\.toml" OR NOT last_err MATCHES "(${line} \\|)|(:${line}:)")
    message(FATAL_ERROR "${name}.toml: the message does not name the file and line ${line}:\n${last_err}")
  endif()
endforeach()
expect_exit(2 "${TOOL}" gate --budgets "${OUT}/no-such-file.toml")
expect_exit(2 "${TOOL}" gate --no-such-option)

# 2. A planted violation.
expect_exit(1 "${TOOL}" gate --budgets "${DATA}/violated.toml" --junit "${OUT}/violated.xml")
if(NOT last_out MATCHES "^VIOLATED accuracy nlerp float full angle_error_max")
  message(FATAL_ERROR "the violated budget is not listed first:\n${last_out}")
endif()
if(NOT last_out MATCHES "VIOLATED accuracy slerp double full angle_error_max")
  message(FATAL_ERROR "the second violated budget is missing:\n${last_out}")
endif()
if(NOT last_out MATCHES "IMPROVED conformance.orient.float quat.no_such_property")
  message(FATAL_ERROR "a stale expected failure is not reported as an improvement:\n${last_out}")
endif()
find_program(XMLLINT xmllint REQUIRED)
expect_exit(0 "${XMLLINT}" --noout "${OUT}/violated.xml")
file(READ "${OUT}/violated.xml" xml)
if(NOT xml MATCHES "<testsuites[^>]* failures=\"2\"" OR NOT xml MATCHES "<failure message=\"angle_error_max = 1.4223e-01 exceeds")
  message(FATAL_ERROR "the JUnit XML does not report the 2 failures:\n${xml}")
endif()

# 3. diff.
expect_exit(0 "${TOOL}" accuracy --methods nlerp,slerp --study rounding --precision float --samples 500 --json "${OUT}/old.json")
expect_exit(0 "${TOOL}" diff "${OUT}/old.json" "${OUT}/old.json")
file(READ "${OUT}/old.json" doc)
# Plant a regression: the first result's angle_error_max raised to 1 rad.
string(JSON method GET "${doc}" results 0 method)
string(JSON doc SET "${doc}" results 0 angle_error_max "1.0")  # larger than either method's real max (<= 0.143)
file(WRITE "${OUT}/new.json" "${doc}")
expect_exit(1 "${TOOL}" diff "${OUT}/old.json" "${OUT}/new.json")
if(NOT last_out MATCHES "REGRESSION  ${method}\\|float\\|rounding\\|full angle_error_max")
  message(FATAL_ERROR "the planted regression is not reported:\n${last_out}")
endif()
# ... and the other way round it is an improvement, not a regression.
expect_exit(0 "${TOOL}" diff "${OUT}/new.json" "${OUT}/old.json")
if(NOT last_out MATCHES "improvement ${method}")
  message(FATAL_ERROR "the improvement is not reported:\n${last_out}")
endif()
file(WRITE "${OUT}/malformed.json" "{\"schema\": \"orientcheck-accuracy/1\", \"results\": [ {\"method\": 1} ]}")
expect_exit(2 "${TOOL}" diff "${OUT}/old.json" "${OUT}/malformed.json")
expect_exit(2 "${TOOL}" diff "${OUT}/old.json" "${DATA}/violated.toml")
