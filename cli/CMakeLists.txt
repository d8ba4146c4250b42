# build/bin/orientcheck: the suite's command line (CLI11, fmt, nlohmann-json from Debian).
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

find_package(toml11 CONFIG REQUIRED)
# The gate is a library: orientcheck's CLI links it, and so does a user's gate executable
# (orientcheck_add_conformance in the installed package).
add_library(orientcheck_gate STATIC gate.cpp)
target_include_directories(orientcheck_gate PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(orientcheck_gate PUBLIC orientcheck_accuracy_engine orientcheck_core_catalogues CLI11::CLI11
                                       PRIVATE fmt::fmt toml11::toml11 orientcheck_warnings)

# The parts of the command that its tests link too, compiled once: each used to be compiled again
# for every test that needs it (conformance.cpp twice, bad_input_survey.cpp three times, the
# report's two files twice; ~50 s of CPU per build, counted from the sanitizer build's log).
add_library(orientcheck_report_parts STATIC report_plots.cpp report_tables.cpp)
target_include_directories(orientcheck_report_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orientcheck_report_parts PUBLIC orientcheck_accuracy_engine fmt::fmt nlohmann_json::nlohmann_json
                                               PRIVATE orientcheck_warnings)
add_library(orientcheck_survey_parts STATIC bad_input_survey.cpp)
target_include_directories(orientcheck_survey_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orientcheck_survey_parts PUBLIC orientcheck_properties fmt::fmt nlohmann_json::nlohmann_json
                                               PRIVATE orientcheck_warnings)
add_library(orientcheck_conformance_parts STATIC conformance.cpp)
target_include_directories(orientcheck_conformance_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orientcheck_conformance_parts PUBLIC orientcheck_survey_parts orientcheck_backends orientcheck_core_catalogues
                                                    orientcheck_repro CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                                    PRIVATE orientcheck_warnings)

add_executable(orientcheck main.cpp accuracy.cpp report.cpp diff.cpp)
target_link_libraries(orientcheck PRIVATE orientcheck_conformance_parts orientcheck_report_parts orientcheck_backends
                                          orientcheck_core_catalogues CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                          orientcheck_accuracy_engine orientcheck_gate orientcheck_warnings)
# The compiler flags of this build, for the accuracy JSON's provenance.
string(TOUPPER "${CMAKE_BUILD_TYPE}" ORIENTCHECK_BUILD_TYPE_UPPER)
target_compile_definitions(orientcheck PRIVATE
  "ORIENTCHECK_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ORIENTCHECK_BUILD_TYPE_UPPER}}\"")
# GCC 12 reports a -Wnull-dereference false positive inside libstdc++'s std::string when it
# inlines CLI11's option parsing (basic_string.h:234, _M_dataplus._M_p): not our code and not a
# real null pointer; the rest of the warning set stays.
# (a source property, so that it comes after the warning set's -Wnull-dereference).
set_source_files_properties(main.cpp conformance.cpp bad_input_survey.cpp accuracy.cpp report.cpp report_plots.cpp report_tables.cpp diff.cpp gate.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

# The report's plots and text from small inputs (plots rendered by gnuplot when present; label accuracy).
add_executable(report_plots_test tests/report_plots_test.cpp)
target_link_libraries(report_plots_test PRIVATE orientcheck_report_parts GTest::gtest_main orientcheck_warnings)
orientcheck_gtest(report_plots_test PROPERTIES LABELS accuracy)
add_executable(report_tables_test tests/report_tables_test.cpp)
target_link_libraries(report_tables_test PRIVATE orientcheck_report_parts orientcheck_warnings GTest::gtest_main)
set_source_files_properties(tests/report_plots_test.cpp tests/report_tables_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
orientcheck_gtest(report_tables_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)

# The gate's contract (label gate, cmake/CheckGate.cmake): malformed budgets exit 2 naming file and
# line, a planted violation exits 1 first in the summary and in valid JUnit XML, diff reports a
# planted regression. The gate on orientcheck itself (reports/budgets.toml) is a step of .ci/run.
# USER_GATE: a user's gate (gate_main) for a hand-made backend whose laws end in every way a law
# can (tests/gate/user_gate.cpp): n/a, nothing checked, partly checked, a planted failure.
add_executable(gate_user_test tests/gate/user_gate.cpp)
target_link_libraries(gate_user_test PRIVATE orientcheck_gate orientcheck_warnings)
add_test(NAME gate_contract
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DUSER_GATE=$<TARGET_FILE:gate_user_test>
          -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/tests/gate
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gate-contract -DSANITIZED=${ORIENTCHECK_SANITIZE}
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckGate.cmake)
# COST: CTest starts the costliest tests first, so that on 2 cores the longest ones do not form
# the tail of the run (a clean clone has no timings of its own to schedule by). The values are
# the seconds these tests took in CI's sanitizer build.
set_tests_properties(gate_contract PROPERTIES LABELS gate TIMEOUT 300 COST 120)

# The small conformance run of CTest label conformance: every backend and property at 20 cases,
# twice, deterministic (cmake/CheckConformanceRun.cmake). Bad flags get exit 2.
# In a sanitizer build (-O0, CI's reduced size) one run of glm alone, in float, with a search of
# 10: two runs of both precisions with a search of 40 took 378 s there, one run of both 173 s,
# one of float with orient 181 s, of which orient's own laws 46 s (the determinism of the
# report is the normal build's to check; double runs the same templates; orient's laws run
# sanitized in core_properties_test, and the runner's paths for a third-party library are
# glm's: child processes, replay, search, survey).
# The cases stay at 20: at 5, orient's known-defective slide-46 literal happened to pass
# interp.shortest_path in double, which the run reports as a failure of orient's core.
set(conformance_run_size -DCASES=20 -DSEARCH=40)
if(ORIENTCHECK_SANITIZE)
  set(conformance_run_size -DCASES=20 -DSEARCH=10 -DRUNS=a -DPRECISIONS=float -DLIBRARIES=glm)
endif()
add_test(NAME conformance_small_run
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/conformance-run
          ${conformance_run_size} -P ${PROJECT_SOURCE_DIR}/cmake/CheckConformanceRun.cmake)
set_tests_properties(conformance_small_run PROPERTIES LABELS conformance TIMEOUT 1200 COST 100)
foreach(bad IN ITEMS "--cases;0" "--libraries;nosuchlib" "--precisions;half" "--no-such-flag" "--properties;nosuchlaw")
  string(REPLACE ";" "_" name "${bad}")
  string(REGEX REPLACE "[^A-Za-z0-9_]" "" name "${name}")
  add_test(NAME conformance_usage_error_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck>;conformance;${bad};--out-dir;-"
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(conformance_usage_error_${name} PROPERTIES LABELS conformance)
endforeach()

# The accuracy command: determinism across threads and shards, and usage errors (label accuracy).
# Sanitized (-O0), 1000 samples instead of 3000: the contract is the same at any size.
set(determinism_samples 3000)
if(ORIENTCHECK_SANITIZE)
  set(determinism_samples 1000)
endif()
add_test(NAME accuracy_deterministic_and_mergeable
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/accuracy-run
          -DSAMPLES=${determinism_samples} -P ${PROJECT_SOURCE_DIR}/cmake/CheckAccuracyDeterminism.cmake)
set_tests_properties(accuracy_deterministic_and_mergeable PROPERTIES LABELS accuracy TIMEOUT 600 COST 80)
# The engine reproduces its committed results (accuracy/tests/data/small_run.json; the script says
# how to regenerate it after a deliberate change). They are the optimized build's: at -O0 (the
# sanitizer build) the long double grid scan's values differ in their last bits (seen: the sums,
# means and histogram bins of all 20 approximation results of the file; every maximum and every
# rounding and search result identical), so that build does not compare them.
if(NOT ORIENTCHECK_SANITIZE)
  add_test(NAME accuracy_reproduces_committed_results
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/accuracy-committed
            -DCOMMITTED=${PROJECT_SOURCE_DIR}/accuracy/tests/data/small_run.json
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckAccuracyCommitted.cmake)
  set_tests_properties(accuracy_reproduces_committed_results PROPERTIES LABELS accuracy TIMEOUT 600 COST 40)
endif()
foreach(bad IN ITEMS "--methods;nosuch" "--precision;half" "--study;nosuch" "--shard;2/2" "--samples;0" "--bogus")
  string(REPLACE ";" "_" name "${bad}")
  string(REGEX REPLACE "[^A-Za-z0-9_]" "" name "${name}")
  add_test(NAME accuracy_usage_error_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck>;accuracy;${bad};--json;${CMAKE_CURRENT_BINARY_DIR}/never.json"
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(accuracy_usage_error_${name} PROPERTIES LABELS accuracy)
endforeach()
add_test(NAME accuracy_merge_rejects_malformed
  COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck>;accuracy;merge;${PROJECT_SOURCE_DIR}/CMakeLists.txt"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
set_tests_properties(accuracy_merge_rejects_malformed PROPERTIES LABELS accuracy)

# Reliability (label reliability, issue 13): each test reproduces one defect of the CLI under bad
# input or faults, named after it.
add_executable(output_files_test tests/output_files_test.cpp)
target_include_directories(output_files_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(output_files_test PRIVATE GTest::gtest_main orientcheck_warnings)
orientcheck_gtest(output_files_test PROPERTIES LABELS reliability)
foreach(bad IN ITEMS "threads_2147483647_aborted;--threads;2147483647"
                     "grid_50000_by_50000_overflowed_int;--study;approximation;--grid;50000;--grid-t;50000"
                     "grid_100000_by_20000_asked_for_48_GB;--study;approximation;--grid;100000;--grid-t;20000")
  list(POP_FRONT bad name)
  add_test(NAME reliability_accuracy_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck>;accuracy;${bad};--json;${CMAKE_CURRENT_BINARY_DIR}/never.json"
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(reliability_accuracy_${name} PROPERTIES LABELS reliability)
endforeach()
foreach(case IN ITEMS same_shard_twice full_run_plus_a_shard shards_of_different_n missing_shard other_samples
                     garbage_max_and_negative_count duplicate_key_in_one_file good_merge_keeps_drift_and_command
                     certificate_of_another_shard_kept)
  add_test(NAME reliability_merge_${case}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reliability-merge-${case}
            -DCASE=${case} -P ${PROJECT_SOURCE_DIR}/cmake/CheckMergeRejects.cmake)
  set_tests_properties(reliability_merge_${case} PROPERTIES LABELS reliability TIMEOUT 300)
endforeach()
foreach(bad IN ITEMS "0/2abc" "1/2/3" "1/4294967298")
  string(REGEX REPLACE "[^A-Za-z0-9]" "_" name "${bad}")
  add_test(NAME reliability_accuracy_shard_${name}_was_accepted
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck>;accuracy;--methods;nlerp;--study;rounding;--samples;10;--shard;${bad};--json;${CMAKE_CURRENT_BINARY_DIR}/never.json"
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(reliability_accuracy_shard_${name}_was_accepted PROPERTIES LABELS reliability)
endforeach()
add_test(NAME reliability_accuracy_failed_csv_replaced_the_json
  COMMAND ${CMAKE_COMMAND} -DPREVIOUS=${CMAKE_CURRENT_BINARY_DIR}/reliability-acc/prev.json
          "-DCOMMAND=$<TARGET_FILE:orientcheck>;accuracy;--study;approximation;--methods;nlerp;--grid;4;--grid-t;2;--json;${CMAKE_CURRENT_BINARY_DIR}/reliability-acc/prev.json;--csv;/proc/no-such-dir/x.csv"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckNothingReplaced.cmake)
set_tests_properties(reliability_accuracy_failed_csv_replaced_the_json PROPERTIES LABELS reliability)
add_test(NAME reliability_conformance_failed_markdown_replaced_the_json
  COMMAND ${CMAKE_COMMAND} -DPREVIOUS=${CMAKE_CURRENT_BINARY_DIR}/reliability-conf/prev.json
          "-DCOMMAND=$<TARGET_FILE:orientcheck>;conformance;--libraries;orient;--precisions;float;--properties;double_cover.rotate;--cases;5;--repro-dir;-;--json;${CMAKE_CURRENT_BINARY_DIR}/reliability-conf/prev.json;--markdown;/proc/no-such-dir/x.md"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckNothingReplaced.cmake)
set_tests_properties(reliability_conformance_failed_markdown_replaced_the_json PROPERTIES LABELS reliability)
# report commits every file of the report together: one it cannot write (study.tex, here a
# directory) leaves study.md as it was (it wrote file by file: a failure or a kill left a mix).
set(rel_report ${CMAKE_CURRENT_BINARY_DIR}/reliability-report)
add_test(NAME reliability_report_failed_output_replaced_the_others
  COMMAND ${CMAKE_COMMAND} -DPREVIOUS=${rel_report}/study.md -DBLOCK=${rel_report}/study.tex
          "-DCOMMAND=$<TARGET_FILE:orientcheck>;report;--accuracy;${PROJECT_SOURCE_DIR}/reports/accuracy.json;--conformance;${PROJECT_SOURCE_DIR}/reports/conformance.json;--bench;${PROJECT_SOURCE_DIR}/reports/bench.json;--fits;${PROJECT_SOURCE_DIR}/reports/fits.json;--out-dir;${rel_report}"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckNothingReplaced.cmake)
set_tests_properties(reliability_report_failed_output_replaced_the_others PROPERTIES LABELS reliability)
# A CLI test of one defect: reliability_<name>, exit <code>, output matching <regex> ("-": any).
#   orientcheck_reliability_test(<name> <code> <regex> <args>...)
set(rel_data ${CMAKE_CURRENT_SOURCE_DIR}/tests/gate/reliability)
function(orientcheck_reliability_test name code regex)
  set(extra)
  if(NOT regex STREQUAL "-")
    list(APPEND extra "-DMESSAGE=${regex}")
  endif()
  add_test(NAME reliability_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=${code} "-DCOMMAND=${CMAKE_COMMAND};-E;env;--unset=RC_PARAMS;$<TARGET_FILE:orientcheck>;${ARGN}"
            ${extra} ${RELIABILITY_EXTRA} -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(reliability_${name} PROPERTIES LABELS reliability TIMEOUT 300)
endfunction()
# The gate's budgets file: every table and key known, numbers bounded, integers taken as numbers.
orientcheck_reliability_test(gate_unknown_table_checked_nothing_and_passed 2 "unknown key \"budgets\" in \\[accuracy\\]"
  gate --budgets ${rel_data}/unknown_table.toml)
orientcheck_reliability_test(gate_unknown_key_fell_back_to_the_default 2 "unknown key \"sample\" in \\[accuracy\\]"
  gate --budgets ${rel_data}/unknown_key.toml)
orientcheck_reliability_test(gate_samples_1e20_ran_until_killed 2 "samples must be a whole number from 1 to 10\\^10"
  gate --budgets ${rel_data}/samples_float_1e20.toml)
orientcheck_reliability_test(gate_samples_9e18_ran_until_killed 2 "samples must be a whole number from 1 to 10\\^10"
  gate --budgets ${rel_data}/samples_huge_integer.toml)
orientcheck_reliability_test(gate_max_inf_could_not_be_exceeded 2 "max must be a finite number >= 0"
  gate --budgets ${rel_data}/max_inf.toml)
orientcheck_reliability_test(gate_negative_seed_became_2_64_minus_1 2 "seed must be a whole number from 0"
  gate --budgets ${rel_data}/negative_seed.toml)
orientcheck_reliability_test(gate_integer_max_failed_with_bad_cast 0 "1 check: 1 ran \\(1 passed"
  gate --budgets ${rel_data}/integer_max.toml)
orientcheck_reliability_test(gate_budgets_directory_said_bad_alloc 2 "is a directory, not a budgets file"
  gate --budgets ${rel_data})
orientcheck_reliability_test(gate_nothing_to_check_passed 2 "nothing to check"
  gate --budgets ${rel_data}/nothing_to_check.toml)
orientcheck_reliability_test(gate_violation_pointed_at_the_table_header 1 "violation_line\\.toml:13\\)"
  gate --budgets ${rel_data}/violation_line.toml)
set(RELIABILITY_EXTRA -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/reliability-never-budgets.toml)
orientcheck_reliability_test(gate_write_budgets_of_an_unknown_library_wrote_an_empty_file 2 "no backend is called 'nosuchlib'"
  gate --write-budgets ${CMAKE_CURRENT_BINARY_DIR}/reliability-never-budgets.toml --libraries nosuchlib)
set(RELIABILITY_EXTRA)
# Numeric options: digits only, bounded, the range said readably.
orientcheck_reliability_test(accuracy_seed_minus_1_became_2_64_minus_1 2 "'-1' is not a whole number from 0 to 2\\^64 - 1"
  accuracy --seed -1 --json ${CMAKE_CURRENT_BINARY_DIR}/never.json)
orientcheck_reliability_test(conformance_seed_minus_1_became_2_64_minus_1 2 "'-1' is not a whole number from 0 to 2\\^64 - 1"
  conformance --seed -1 --out-dir -)
set(RELIABILITY_EXTRA "-DFORBID=[0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9]")
orientcheck_reliability_test(accuracy_range_error_printed_309_digits 2 "0 is not a whole number from 1 to 10\\^10"
  accuracy --samples 0 --json ${CMAKE_CURRENT_BINARY_DIR}/never.json)
orientcheck_reliability_test(diff_threshold_accepted_nan 2 "is not a finite number >= 0"
  diff ${PROJECT_SOURCE_DIR}/reports/accuracy.json ${PROJECT_SOURCE_DIR}/reports/accuracy.json --threshold nan)
orientcheck_reliability_test(gate_margin_accepted_inf 2 "is not a finite number >= 1"
  gate --write-budgets ${CMAKE_CURRENT_BINARY_DIR}/never.toml --margin inf)
set(RELIABILITY_EXTRA)
# RC_PARAMS: the gate replays reproduce= as documented and says so; conformance refuses it and
# records any other key as not used.
add_test(NAME reliability_rc_params_reproduce_changed_what_conformance_ran
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/tests/gate
          -DUSER_GATE=$<TARGET_FILE:gate_user_test> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reliability-rc-params -P ${PROJECT_SOURCE_DIR}/cmake/CheckRcParams.cmake)
set_tests_properties(reliability_rc_params_reproduce_changed_what_conformance_ran PROPERTIES LABELS reliability TIMEOUT 300)
# Every reported maximum lies inside its own certificate: the committed study and a fresh small run
# of every method in every study that certifies.
add_executable(certified_maximum_test tests/certified_maximum_test.cpp)
target_link_libraries(certified_maximum_test PRIVATE GTest::gtest nlohmann_json::nlohmann_json orientcheck_warnings)
# (500 samples in a sanitizer build: 2000 took 91 s there.)
set(certified_run_samples 2000)
if(ORIENTCHECK_SANITIZE)
  set(certified_run_samples 500)
endif()
add_test(NAME reliability_accuracy_small_run_of_every_method
  COMMAND $<TARGET_FILE:orientcheck> accuracy --precision float,float+fma,double --study approximation,rounding,search
          --samples ${certified_run_samples} --grid 32 --grid-t 16 --json ${CMAKE_CURRENT_BINARY_DIR}/reliability-certified.json)
set_tests_properties(reliability_accuracy_small_run_of_every_method PROPERTIES LABELS reliability FIXTURES_SETUP certified_run TIMEOUT 900 COST 60)
add_test(NAME reliability_accuracy_maximum_outside_its_certificate
  COMMAND certified_maximum_test ${PROJECT_SOURCE_DIR}/reports/accuracy.json ${CMAKE_CURRENT_BINARY_DIR}/reliability-certified.json)
set_tests_properties(reliability_accuracy_maximum_outside_its_certificate PROPERTIES LABELS reliability FIXTURES_REQUIRED certified_run)
# conformance stages its repro directory with the JSON and the Markdown: a failed run leaves it.
add_test(NAME reliability_conformance_failed_markdown_replaced_the_repro_dir
  COMMAND ${CMAKE_COMMAND} -DPREVIOUS=${CMAKE_CURRENT_BINARY_DIR}/reliability-conf-repro/repro/kept.txt
          "-DCOMMAND=$<TARGET_FILE:orientcheck>;conformance;--libraries;orient;--precisions;float;--properties;double_cover.rotate;--cases;5;--repro-dir;${CMAKE_CURRENT_BINARY_DIR}/reliability-conf-repro/repro;--json;${CMAKE_CURRENT_BINARY_DIR}/reliability-conf-repro/c.json;--markdown;/proc/no-such-dir/x.md"
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckNothingReplaced.cmake)
set_tests_properties(reliability_conformance_failed_markdown_replaced_the_repro_dir PROPERTIES LABELS reliability)

# Standalone reproduction programs of the conformance findings (cli/repro.hpp): the generator
# (templates in cli/repro/), compiled with the compiler and library flags found here
# (cli/repro/flags.cmake → repro_flags.hpp). Its test compiles and runs a few repros (label
# conformance); ORIENTCHECK_REPRO_ALL=1 in the environment also runs every committed finding's.
include(repro/flags.cmake)
add_library(orientcheck_repro STATIC repro.cpp repro/templates.cpp)
target_include_directories(orientcheck_repro PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                             PRIVATE ${ORIENTCHECK_REPRO_FLAGS_DIR})
target_compile_definitions(orientcheck_repro PRIVATE "ORIENTCHECK_REPRO_CXX=\"${CMAKE_CXX_COMPILER}\"")
target_link_libraries(orientcheck_repro PRIVATE orient::core orientcheck_warnings)
# orientcheck::exact, the one hex-float printer (properties/include/orientcheck/show.hpp, header-only).
target_include_directories(orientcheck_repro PRIVATE ${PROJECT_SOURCE_DIR}/properties/include)
set_source_files_properties(repro.cpp repro/templates.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(orientcheck PRIVATE orientcheck_repro)
add_executable(repro_test tests/repro_test.cpp)
target_link_libraries(repro_test PRIVATE orientcheck_repro orient::core orientcheck_multiprecision nlohmann_json::nlohmann_json orientcheck_warnings
                                         GTest::gtest_main)
# traced.hpp's thresholds are checked against the generator's copy (traced.hpp's headers; MPFR for its initializer).
target_include_directories(repro_test PRIVATE $<TARGET_PROPERTY:orientcheck_properties,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(repro_test PRIVATE "ORIENTCHECK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
                                              "ORIENTCHECK_REPRO_SCRATCH=\"${CMAKE_CURRENT_BINARY_DIR}/repro-test\"")
set_source_files_properties(tests/repro_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
orientcheck_gtest(repro_test PROPERTIES LABELS conformance TIMEOUT 1800 DISCOVERY_TIMEOUT 60)

# The planted defects crash a probe's child process with SIGSEGV on purpose, and the tests check
# that the survey says "signal 11". ASan's own SEGV handler would turn the crash into its report
# and an abort (signal 6): in a sanitizer build these tests run with ASan's handle_segv=0.
set(planted_crash_env)
if(ORIENTCHECK_SANITIZE)
  set(planted_crash_env ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:handle_segv=0")
endif()

# The bad-input survey: probes in child processes, graded against documented results.
add_executable(bad_input_survey_test tests/bad_input_survey_test.cpp)
target_include_directories(bad_input_survey_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bad_input_survey_test PRIVATE orientcheck_survey_parts GTest::gtest_main orientcheck_warnings)
orientcheck_gtest(bad_input_survey_test PROPERTIES LABELS conformance ${planted_crash_env})

# The conformance report's sections: a backend with one planted defect per category (documented
# convention, a second defective Euler convention, a zero quaternion, a defect whose shrunk
# counterexample understates it, an extreme-magnitude-only defect) lands where it belongs.
add_executable(conformance_planted_test tests/conformance_planted_test.cpp)
target_include_directories(conformance_planted_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(conformance_planted_test PRIVATE orientcheck_conformance_parts GTest::gtest_main orientcheck_warnings)
set_source_files_properties(tests/conformance_planted_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# One process for the whole suite: its fixture runs the conformance command once.
add_test(NAME conformance_planted_defects COMMAND conformance_planted_test)
set_tests_properties(conformance_planted_defects PROPERTIES LABELS conformance TIMEOUT 600 COST 50 ${planted_crash_env})
