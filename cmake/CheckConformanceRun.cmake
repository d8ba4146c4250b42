# A small conformance run, twice with the same seed: it must complete (exit 0: orient's own
# core passes every law; third-party findings do not fail it), write both reports, and give
# byte-identical JSON and Markdown both times (the report is deterministic).
#   cmake -DTOOL=<orientcheck> -DOUT=<dir> -DCASES=<n> -DSEARCH=<n> [-DRUNS=a] [-DPRECISIONS=float]
#         -P CheckConformanceRun.cmake
# (SEARCH: the worst-case search's random cases and climb evaluations per failed property, small
# here; RUNS=a: one run, no determinism check; PRECISIONS: --precisions)
if(NOT DEFINED RUNS)
  set(RUNS a b)
endif()
foreach(run IN LISTS RUNS)
  set(only)
  if(DEFINED PRECISIONS)
    set(only --precisions ${PRECISIONS})
  endif()
  execute_process(COMMAND "${TOOL}" conformance --cases ${CASES} --search-cases ${SEARCH} --climb ${SEARCH} --repro-dir - ${only}
                          --out-dir "${OUT}/${run}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "orientcheck conformance exited with ${rc}:\n${out}\n${err}")
  endif()
  foreach(f IN ITEMS conformance.json conformance.md)
    if(NOT EXISTS "${OUT}/${run}/${f}")
      message(FATAL_ERROR "orientcheck conformance did not write ${OUT}/${run}/${f}")
    endif()
  endforeach()
endforeach()
foreach(f IN ITEMS conformance.json conformance.md)
  list(FIND RUNS b second_run)
  if(second_run EQUAL -1)
    break()
  endif()
  file(READ "${OUT}/a/${f}" first)
  file(READ "${OUT}/b/${f}" second)
  if(NOT first STREQUAL second)
    message(FATAL_ERROR "two runs with the same seed wrote different ${f} (${OUT}/a, ${OUT}/b)")
  endif()
endforeach()
file(READ "${OUT}/a/conformance.json" json_text)
string(JSON schema GET "${json_text}" schema)
if(NOT schema STREQUAL "orientcheck-conformance/3")
  message(FATAL_ERROR "conformance.json has schema '${schema}'")
endif()
message(STATUS "conformance run deterministic; schema ${schema}")
