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

add_executable(orientcheck main.cpp conformance.cpp accuracy.cpp report.cpp report_plots.cpp report_tables.cpp diff.cpp)
target_link_libraries(orientcheck PRIVATE orientcheck_backends orientcheck_core_catalogues CLI11::CLI11 fmt::fmt
                                          nlohmann_json::nlohmann_json orientcheck_accuracy_engine orientcheck_gate orientcheck_warnings)
# The compiler flags of this build, for the accuracy JSON's provenance.
string(TOUPPER "${CMAKE_BUILD_TYPE}" ORIENTCHECK_BUILD_TYPE_UPPER)
target_compile_definitions(orientcheck PRIVATE
  "ORIENTCHECK_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ORIENTCHECK_BUILD_TYPE_UPPER}}\"")
# GCC 12 reports a -Wnull-dereference false positive inside libstdc++'s std::string when it
# inlines CLI11's option parsing (basic_string.h:234, _M_dataplus._M_p): not our code and not a
# real null pointer; the rest of the warning set stays.
# (a source property, so that it comes after the warning set's -Wnull-dereference).
set_source_files_properties(main.cpp conformance.cpp accuracy.cpp report.cpp report_plots.cpp report_tables.cpp diff.cpp gate.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

# The report's plots and text from small inputs (plots rendered by gnuplot when present; label accuracy).
add_executable(report_plots_test tests/report_plots_test.cpp report_plots.cpp)
target_link_libraries(report_plots_test PRIVATE orientcheck_accuracy_engine fmt::fmt nlohmann_json::nlohmann_json
                                                GTest::gtest_main orientcheck_warnings)
gtest_discover_tests(report_plots_test PROPERTIES LABELS accuracy)
add_executable(report_tables_test tests/report_tables_test.cpp report_tables.cpp)
target_link_libraries(report_tables_test PRIVATE orientcheck_accuracy_engine fmt::fmt nlohmann_json::nlohmann_json
                                                 orientcheck_warnings GTest::gtest_main)
set_source_files_properties(tests/report_plots_test.cpp tests/report_tables_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
gtest_discover_tests(report_tables_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)

# The gate's contract (label gate, cmake/CheckGate.cmake): malformed budgets exit 2 naming file and
# line, a planted violation exits 1 first in the summary and in valid JUnit XML, diff reports a
# planted regression. The gate on orientcheck itself (reports/budgets.toml) is a step of .ci/run.
add_test(NAME gate_contract
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/tests/gate
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gate-contract -P ${PROJECT_SOURCE_DIR}/cmake/CheckGate.cmake)
set_tests_properties(gate_contract PROPERTIES LABELS gate TIMEOUT 300)

# The small conformance run of CTest label conformance: every backend and property at 20 cases,
# twice, deterministic (cmake/CheckConformanceRun.cmake). Bad flags get exit 2.
add_test(NAME conformance_small_run
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/conformance-run
          -DCASES=20 -P ${PROJECT_SOURCE_DIR}/cmake/CheckConformanceRun.cmake)
set_tests_properties(conformance_small_run PROPERTIES LABELS conformance TIMEOUT 1200)
foreach(bad IN ITEMS "--cases;0" "--libraries;nosuchlib" "--precisions;half" "--no-such-flag" "--properties;nosuchlaw")
  string(REPLACE ";" "_" name "${bad}")
  string(REGEX REPLACE "[^A-Za-z0-9_]" "" name "${name}")
  add_test(NAME conformance_usage_error_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck>;conformance;${bad};--out-dir;-"
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(conformance_usage_error_${name} PROPERTIES LABELS conformance)
endforeach()

# The accuracy command: determinism across threads and shards, and usage errors (label accuracy).
add_test(NAME accuracy_deterministic_and_mergeable
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/accuracy-run
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckAccuracyDeterminism.cmake)
set_tests_properties(accuracy_deterministic_and_mergeable PROPERTIES LABELS accuracy TIMEOUT 600)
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
