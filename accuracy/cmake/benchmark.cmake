# accuracy/cmake/benchmark.cmake — part "benchmark": build/bin/orientcheck-bench, the throughput of
# every interpolation method in ns per interpolation (Google Benchmark, Debian libbenchmark-dev;
# accuracy/bench/README.md), and its smoke test (label accuracy). The libraries' interpolators
# are timed when the backends are built (ORIENTCHECK_BUILD_CONFORMANCE): properties/ is added
# before accuracy/, so orientcheck_backends exists here if it exists at all.
find_package(benchmark REQUIRED)

add_executable(orientcheck-bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/interpolation_benchmark.cpp)
target_link_libraries(orientcheck-bench PRIVATE orientcheck_accuracy_engine benchmark::benchmark orientcheck_warnings)
if(TARGET orientcheck_backends)
  target_link_libraries(orientcheck-bench PRIVATE orientcheck_backends)
  target_compile_definitions(orientcheck-bench PRIVATE ORIENTCHECK_BENCH_HAVE_BACKENDS=1)
else()
  target_compile_definitions(orientcheck-bench PRIVATE ORIENTCHECK_BENCH_HAVE_BACKENDS=0)
endif()
# The compiler and flags of this build, for the JSON context (AddCustomContext). The flags are
# the ones every target of the project gets; the engine's methods are compiled with them.
string(TOUPPER "${CMAKE_BUILD_TYPE}" ORIENTCHECK_BENCH_BUILD_TYPE_UPPER)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ORIENTCHECK_BENCH_BUILD_TYPE_UPPER}}" ORIENTCHECK_BENCH_FLAGS)
target_compile_definitions(orientcheck-bench PRIVATE
  "ORIENTCHECK_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\""
  "ORIENTCHECK_BENCH_CXX_FLAGS=\"${ORIENTCHECK_BENCH_FLAGS}\""
  "ORIENTCHECK_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\""
  "ORIENTCHECK_BENCH_BENCHMARK_VERSION=\"${benchmark_VERSION}\"")

# Smoke test: two methods at a tiny min time, JSON out; the JSON must parse and give a positive
# ns_per_interp for nlerp/float (the script is in bench/, not cmake/, which is globbed above).
add_test(NAME accuracy_bench_smoke
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck-bench> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-smoke.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/CheckBenchmarkJson.cmake)
set_tests_properties(accuracy_bench_smoke PROPERTIES LABELS accuracy TIMEOUT 120)
# Usage errors exit with 2 and a message (cmake/CheckExitCode.cmake).
foreach(bad IN ITEMS "--methods=nosuch" "--methods=" "--no-such-flag")
  string(REGEX REPLACE "[^A-Za-z0-9_]" "" name "${bad}")
  add_test(NAME accuracy_bench_usage_error_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:orientcheck-bench>;${bad}"
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckExitCode.cmake)
  set_tests_properties(accuracy_bench_usage_error_${name} PROPERTIES LABELS accuracy)
endforeach()
