# Smoke test of build/bin/orientcheck-bench (accuracy/cmake/benchmark.cmake, label accuracy):
# run two methods at a tiny min time with JSON output, then require that the JSON parses, that
# it has the context the study report reads, and a finite positive ns_per_interp for every
# benchmark, nlerp/float among them.
#   cmake -DTOOL=<orientcheck-bench> -DOUT=<file.json> -P CheckBenchmarkJson.cmake
# Lives in accuracy/bench/, not accuracy/cmake/: every accuracy/cmake/*.cmake is include()d.
file(REMOVE "${OUT}")
execute_process(
  COMMAND "${TOOL}" --methods=nlerp,kapoulkine_k1 --benchmark_min_time=0.001
          "--benchmark_out=${OUT}" --benchmark_out_format=json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "orientcheck-bench exited with ${rc}\n${out}\n${err}")
endif()
if(NOT EXISTS "${OUT}")
  message(FATAL_ERROR "orientcheck-bench wrote no ${OUT}\n${out}\n${err}")
endif()
file(READ "${OUT}" json)

string(JSON batch ERROR_VARIABLE e GET "${json}" context orientcheck_batch_size)
if(e OR NOT batch STREQUAL "4096")
  message(FATAL_ERROR "context.orientcheck_batch_size is '${batch}' (${e}), expected 4096")
endif()
foreach(key IN ITEMS orientcheck_compiler orientcheck_cxx_flags orientcheck_seed library_build_type)
  string(JSON v ERROR_VARIABLE e GET "${json}" context ${key})
  if(e OR v STREQUAL "")
    message(FATAL_ERROR "context.${key} missing or empty: ${e}")
  endif()
endforeach()

string(JSON n ERROR_VARIABLE e LENGTH "${json}" benchmarks)
if(e)
  message(FATAL_ERROR "no benchmarks array in ${OUT}: ${e}")
endif()
# nlerp and kapoulkine_k1 in float and double, and nlerp [per-call] in both.
if(n LESS 6)
  message(FATAL_ERROR "${n} benchmarks in ${OUT}, expected 6\n${out}")
endif()
set(found_nlerp_float FALSE)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${json}" benchmarks ${i} name)
  string(JSON ns ERROR_VARIABLE e GET "${json}" benchmarks ${i} ns_per_interp)
  # A finite positive decimal number (CMake's GREATER would also accept "inf").
  if(e OR NOT ns MATCHES "^[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?$" OR NOT ns GREATER 0)
    message(FATAL_ERROR "benchmark '${name}': ns_per_interp is '${ns}' ${e}")
  endif()
  if(name STREQUAL "nlerp/float")
    set(found_nlerp_float TRUE)
  endif()
  message(STATUS "${name}: ${ns} ns per interpolation")
endforeach()
if(NOT found_nlerp_float)
  message(FATAL_ERROR "no benchmark named nlerp/float in ${OUT}")
endif()
