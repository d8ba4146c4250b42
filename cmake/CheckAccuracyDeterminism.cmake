# The accuracy engine's determinism contract, end to end through the command line:
#  1. the same seed gives byte-identical JSON with 1 and with 2 threads;
#  2. three shards merged with `orientcheck accuracy merge` give the same results as one run.
#   cmake -DTOOL=<orientcheck> -DOUT=<dir> [-DSAMPLES=<n>, default 3000] -P CheckAccuracyDeterminism.cmake
if(NOT DEFINED SAMPLES)
  set(SAMPLES 3000)
endif()
# --drift-steps 10000: the drift study's default of 10^6 steps was 80 % of each run (42 s of 50
# sanitized); its determinism is the same at any length.
set(args accuracy --methods nlerp,kapoulkine_k1,eberly_4 --samples ${SAMPLES} --grid 32 --grid-t 16 --drift-steps 10000)
file(MAKE_DIRECTORY "${OUT}")
foreach(threads IN ITEMS 1 2)
  execute_process(COMMAND "${TOOL}" ${args} --threads ${threads} --json "${OUT}/t${threads}.json"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "orientcheck accuracy --threads ${threads} exited with ${rc}: ${err}")
  endif()
endforeach()
file(READ "${OUT}/t1.json" one)
file(READ "${OUT}/t2.json" two)
if(NOT one STREQUAL two)
  message(FATAL_ERROR "1 and 2 threads gave different JSON (${OUT}/t1.json, ${OUT}/t2.json)")
endif()
set(parts "")
foreach(shard IN ITEMS 0 1 2)
  execute_process(COMMAND "${TOOL}" ${args} --threads 2 --shard ${shard}/3 --json "${OUT}/s${shard}.json"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "orientcheck accuracy --shard ${shard}/3 exited with ${rc}: ${err}")
  endif()
  list(APPEND parts "${OUT}/s${shard}.json")
endforeach()
execute_process(COMMAND "${TOOL}" accuracy merge ${parts} --json "${OUT}/merged.json" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "orientcheck accuracy merge exited with ${rc}: ${err}")
endif()
file(READ "${OUT}/merged.json" merged)
string(JSON single_results GET "${one}" results)
string(JSON merged_results GET "${merged}" results)
if(NOT single_results STREQUAL merged_results)
  message(FATAL_ERROR "merged shards differ from the single run (${OUT}/merged.json vs ${OUT}/t1.json)")
endif()
message(STATUS "accuracy: identical for 1 and 2 threads, and for 3 merged shards")
