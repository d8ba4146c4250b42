# A command that fails on one of its outputs replaces none of them (cli/output_files.hpp).
#   cmake -DPREVIOUS=<file> -DCOMMAND="<exe>;<arg>;..." [-DBLOCK=<path>] -P CheckNothingReplaced.cmake
# PREVIOUS is created with known content first (and BLOCK as a directory, where the command
# wants to write a file: an output it cannot write); the command must exit 2, leave PREVIOUS as
# it was, and leave no temporary file beside it.
get_filename_component(dir "${PREVIOUS}" DIRECTORY)
file(REMOVE_RECURSE "${dir}")
file(MAKE_DIRECTORY "${dir}")
file(WRITE "${PREVIOUS}" "previous contents\n")
if(DEFINED BLOCK)
  file(MAKE_DIRECTORY "${BLOCK}")
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "exit code ${rc}, expected 2: ${COMMAND}\n${out}\n${err}")
endif()
file(READ "${PREVIOUS}" now)
if(NOT now STREQUAL "previous contents\n")
  message(FATAL_ERROR "${PREVIOUS} was replaced by a run that failed:\n${err}")
endif()
file(GLOB left "${dir}/.*")
if(left)
  message(FATAL_ERROR "temporary files left behind: ${left}")
endif()
message(STATUS "nothing replaced; the command said: ${err}")
