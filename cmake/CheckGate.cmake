# cmake -P script of the CTest tests of label gate (cli/CMakeLists.txt):
#   -DTOOL=<orientcheck> -DUSER_GATE=<gate_user_test> -DDATA=<cli/tests/gate> -DOUT=<scratch dir> [-DSANITIZED=ON]
# 1. Each malformed budgets file exits 2 with a message naming the file and line (an unknown
#    expected_failures id too, with its key); so does an invalid RC_PARAMS.
# 2. A planted violation exits 1, names the budget first, and writes JUnit XML that xmllint accepts.
# 3. `orientcheck diff` of a result with itself exits 0; with a planted regression exits 1 and names it;
#    with a malformed file exits 2.
# 4. The gate tells what it ran (USER_GATE, cli/tests/gate/user_gate.cpp): an n/a law and a law
#    with nothing to check are counted as such, never as passes, in the summary line, the listing
#    and the JUnit XML (<skipped/>); a partly checked law says how many cases it checked; a
#    violation prints its tolerance's reason; RapidCheck's "Using configuration: seed=..." line
#    (a seed the gate does not use) is not printed; RC_PARAMS reproduce= runs only the property it
#    names, and the others are reported as not checked.
# 5. --write-budgets of a user's gate writes that backend and its own methods only, under a header
#    naming the command run; the file it writes passes. orientcheck's own names its command too.
file(MAKE_DIRECTORY "${OUT}")
# Every run starts without RC_PARAMS (CI exports RC_PARAMS=seed=...); a test that wants one sets it.
unset(ENV{RC_PARAMS})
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
# An expected failure that is not a property of its backend (a typo, a renamed or split law) is a
# malformed file, not an improvement: exit 2, naming the file, the line of the id and the key.
expect_exit(2 "${TOOL}" gate --budgets "${DATA}/unknown_expected_failure.toml")
if(NOT last_err MATCHES "unknown_expected_failure\\.toml" OR NOT last_err MATCHES " 8 \\|"
   OR NOT last_err MATCHES "expected_failures: \"quat\\.no_such_property\" is not a property of orient float")
  message(FATAL_ERROR "an unknown expected_failures id is not named with its file, line 8 and key:\n${last_err}")
endif()
# An invalid RC_PARAMS is a usage error of its own (not RapidCheck's abort, not a silent default).
set(ENV{RC_PARAMS} "max_success=many")
expect_exit(2 "${TOOL}" gate --budgets "${DATA}/violated.toml")
unset(ENV{RC_PARAMS})
if(NOT last_err MATCHES "RC_PARAMS=\"max_success=many\" is not a valid RapidCheck configuration")
  message(FATAL_ERROR "an invalid RC_PARAMS is not reported:\n${last_err}")
endif()

# 2. A planted violation.
expect_exit(1 "${TOOL}" gate --budgets "${DATA}/violated.toml" --junit "${OUT}/violated.xml")
if(NOT last_out MATCHES "^VIOLATED accuracy nlerp float full angle_error_max")
  message(FATAL_ERROR "the violated budget is not listed first:\n${last_out}")
endif()
if(NOT last_out MATCHES "VIOLATED accuracy slerp double full angle_error_max")
  message(FATAL_ERROR "the second violated budget is missing:\n${last_out}")
endif()
if(NOT last_out MATCHES "IMPROVED conformance.orient.float double_cover\\.rotate: listed as an expected failure but pass")
  message(FATAL_ERROR "a listed expected failure that passes is not reported as an improvement:\n${last_out}")
endif()
if(last_err MATCHES "Using configuration")
  message(FATAL_ERROR "RapidCheck's configuration line (a seed the gate does not use) is printed:\n${last_err}")
endif()
# The summary line counts what ran: the orient float catalogue, 2 accuracy budgets (violated).
if(NOT last_out MATCHES "\norientcheck gate: [0-9]+ checks: [0-9]+ ran \\([0-9]+ passed, 2 violated, 0 known failures, 1 improved\\), [0-9]+ n/a, [0-9]+ nothing checked \\(")
  message(FATAL_ERROR "the summary line does not count ran / n/a / nothing checked:\n${last_out}")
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

# 4. What the gate ran, on a user's gate (cli/tests/gate/user_gate.cpp, backend "partial"): 5 laws
#    (one passes, one n/a, one with nothing to check in any case, one with nothing to check in some
#    cases, a planted failure listed as known) and 1 accuracy budget.
function(expect_text haystack needle what)
  string(FIND "${haystack}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: \"${needle}\" is missing from:\n${haystack}")
  endif()
endfunction()
expect_exit(0 "${USER_GATE}" --budgets "${DATA}/user_gate.toml" --junit "${OUT}/user_gate.xml")
expect_text("${last_out}" "orientcheck gate: 6 checks: 4 ran (3 passed, 0 violated, 1 known failure, 0 improved), 1 n/a, 1 nothing checked (5 properties on 1 backend at 50 cases, 1 accuracy budget at 500 samples;"
            "the summary line of the user gate")
expect_text("${last_out}" "N/A      conformance.partial.float (1): backend has no frobnicate: partial.needs_frobnicate\n"
            "the n/a law is not listed")
expect_text("${last_out}" "NOTHING CHECKED conformance.partial.float partial.nothing_to_check: nothing checked: all 50 cases had nothing to check (backend lists no convention: nothing to check)\n"
            "the law with nothing to check is not listed")
if(NOT last_out MATCHES "PARTLY CHECKED conformance\\.partial\\.float partial\\.sometimes_nothing_to_check: checked ([0-9]+) of 50 cases; ([0-9]+) had nothing to check \\(not flagged: no choice to check\\)\n")
  message(FATAL_ERROR "the partly checked law does not say how many cases it checked:\n${last_out}")
endif()
math(EXPR partly_total "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
if(NOT partly_total EQUAL 50 OR CMAKE_MATCH_1 EQUAL 0 OR CMAKE_MATCH_2 EQUAL 0)
  message(FATAL_ERROR "checked ${CMAKE_MATCH_1} + not checked ${CMAKE_MATCH_2} cases is not a partial 50:\n${last_out}")
endif()
if(last_err MATCHES "Using configuration")
  message(FATAL_ERROR "RapidCheck's configuration line (a seed the gate does not use) is printed:\n${last_err}")
endif()
# JUnit: the n/a and the nothing-checked law are <skipped/> with their reason, counted as skipped.
expect_exit(0 "${XMLLINT}" --noout "${OUT}/user_gate.xml")
foreach(query_want IN ITEMS
    "count(//testcase[skipped]) => 2"
    "string(/testsuites/@skipped) => 2"
    "string(//testsuite[@name='conformance.partial.float']/@skipped) => 2"
    "string(//testsuite[@name='conformance.partial.float']/@tests) => 5"
    "string(//testcase[@name='partial.needs_frobnicate']/skipped/@message) => n/a: backend has no frobnicate"
    "string(//testcase[@name='partial.nothing_to_check']/skipped/@message) => nothing checked: all 50 cases had nothing to check (backend lists no convention: nothing to check)"
    "count(//testcase[@name='partial.checks_something']/*) => 0"
    "count(//testcase[@name='partial.sometimes_nothing_to_check']/skipped) => 0")
  string(FIND "${query_want}" " => " at)
  string(SUBSTRING "${query_want}" 0 ${at} query)
  math(EXPR at "${at} + 4")
  string(SUBSTRING "${query_want}" ${at} -1 want)
  execute_process(COMMAND "${XMLLINT}" --xpath "${query}" "${OUT}/user_gate.xml" OUTPUT_VARIABLE got ERROR_VARIABLE err)
  string(STRIP "${got}" got)
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "JUnit XML: ${query} is \"${got}\", expected \"${want}\" (${err}): ${OUT}/user_gate.xml")
  endif()
endforeach()
# --quiet: only the violations and the summary, which still counts n/a and nothing checked.
expect_exit(0 "${USER_GATE}" --budgets "${DATA}/user_gate.toml" -q)
if(last_out MATCHES "N/A|NOTHING CHECKED|PARTLY" OR NOT last_out MATCHES "^orientcheck gate: 6 checks: 4 ran .*, 1 n/a, 1 nothing checked")
  message(FATAL_ERROR "--quiet does not print the summary only:\n${last_out}")
endif()
# RC_PARAMS seed=: not used by the gate (the budgets file's seed is), and it says so.
set(ENV{RC_PARAMS} "seed=5")
expect_exit(0 "${USER_GATE}" --budgets "${DATA}/user_gate.toml")
unset(ENV{RC_PARAMS})
if(last_err MATCHES "Using configuration" OR NOT last_err MATCHES "RC_PARAMS seed not used")
  message(FATAL_ERROR "an RC_PARAMS seed is not explained:\n${last_err}")
endif()
# A violation prints its law's tolerance and the reason for it.
expect_exit(1 "${USER_GATE}" --budgets "${DATA}/user_gate_violated.toml")
expect_text("${last_out}" "VIOLATED conformance.partial.float partial.planted_failure\n  new failure: 2 x = x for an integer x in [1, 100) (false: a planted failure)\n  tolerance: exact: PLANTED-TOLERANCE-REASON, integers are exact\n"
            "the violation does not print its tolerance")
# Replaying it (RC_PARAMS reproduce=) runs that property only: the others are not checked, and say so.
if(NOT last_out MATCHES "reproduce: RC_PARAMS=\"(reproduce=[^\"]+)\"")
  message(FATAL_ERROR "the violation has no reproduce line:\n${last_out}")
endif()
set(ENV{RC_PARAMS} "${CMAKE_MATCH_1}")
expect_exit(1 "${USER_GATE}" --budgets "${DATA}/user_gate_violated.toml")
unset(ENV{RC_PARAMS})
expect_text("${last_out}" "VIOLATED conformance.partial.float partial.planted_failure\n" "the replayed violation")
expect_text("${last_out}" "NOTHING CHECKED conformance.partial.float partial.checks_something: nothing checked: not run (RC_PARAMS reproduce= replays only the properties it names)\n"
            "a property a replay skips is not reported as not run")
expect_text("${last_out}" "orientcheck gate: 5 checks: 1 ran (0 passed, 1 violated, 0 known failures, 0 improved), 1 n/a, 3 nothing checked ("
            "the summary of a replay")

# 5. --write-budgets of a user's gate: only its backend and its own methods, the command in the header.
file(REMOVE "${OUT}/user_budgets.toml")
expect_exit(0 "${USER_GATE}" --write-budgets "${OUT}/user_budgets.toml" --cases 50 --samples 500)
file(READ "${OUT}/user_budgets.toml" written)
expect_text("${written}" "#   ${USER_GATE} --write-budgets ${OUT}/user_budgets.toml --cases 50 --samples 500\n"
            "the header does not name the command run")
expect_text("${written}" "library = \"partial\"\nprecision = \"float\"\nexpected_failures = [\n  \"partial.planted_failure\",\n]\n"
            "the backend's failures")
expect_text("${written}" "method = \"partial.nlerp\"\nprecision = \"float\"\n" "the backend's own method")
if(written MATCHES "library = \"orient\"" OR written MATCHES "method = \"[^\".]+\"" OR written MATCHES "build/bin/orientcheck")
  message(FATAL_ERROR "--write-budgets of a user's gate writes orient's backends or methods, or names another command:\n${written}")
endif()
expect_exit(0 "${USER_GATE}" --budgets "${OUT}/user_budgets.toml" -q)
# ... and orientcheck's own (orient's lib/ methods and the backends asked for), under the same kind of header.
# Not in the sanitized build (SANITIZED): there the exact-arithmetic sweep of all 62 methods that
# this file's budgets need (a 128 x 64 grid each) was most of the test's 114 s at -O0; the writer
# is the one the user's gate above went through, sanitized, and the sweep runs sanitized in the
# accuracy tests (reliability_accuracy_small_run_of_every_method).
if(NOT SANITIZED)
  file(REMOVE "${OUT}/cli_budgets.toml")
  expect_exit(0 "${TOOL}" gate --write-budgets "${OUT}/cli_budgets.toml" --libraries orient --cases 5 --samples 100)
  file(READ "${OUT}/cli_budgets.toml" written)
  expect_text("${written}" "#   ${TOOL} gate --write-budgets ${OUT}/cli_budgets.toml --libraries orient --cases 5 --samples 100\n"
              "the header of orientcheck's budgets does not name the command run")
  expect_text("${written}" "method = \"nlerp\"\nprecision = \"exact\"\n" "orient's own methods")
  if(NOT written MATCHES "\n# [0-9]+ properties: [0-9]+ ran \\([0-9]+ failed\\), [0-9]+ n/a, [0-9]+ nothing checked at these cases and seed\nlibrary = \"orient\"\nprecision = \"float\"\n")
    message(FATAL_ERROR "the backend's counts are not written:\n${written}")
  endif()
endif()
