# The accuracy engine reproduces its committed results: a small run of lib/'s methods, one of each
# family, in float and double, compared result by result with accuracy/tests/data/small_run.json.
# Changing a formula, a constant, a reference or a statistic fails it (the message names the
# first result that differs). The committed file is this toolchain's (g++ 12.2, glibc 2.36 libm,
# Debian 12): another libm or compiler may move last bits, and a deliberate change must
# regenerate it with REGENERATE below and say why in its commit.
# float+fma is left out: GCC's contraction depends on the code around a formula
# (accuracy/README.md, float+fma), so it is not a property of the formula to pin.
#   cmake -DTOOL=<orientcheck> -DOUT=<dir> -DCOMMITTED=<small_run.json> -P CheckAccuracyCommitted.cmake
set(args accuracy --methods lerp,nlerp,slerp_textbook,slerp,blow_code,kapoulkine_k2_notebook,polyslerp_2,eberly_revised_8,eberly_restricted_4,slide46_literal
         --precision float,double --study approximation,rounding,search --samples 2000 --grid 32 --grid-t 16 --seed 20261213)
string(REPLACE ";" " " shown "${args}")
set(REGENERATE "build/bin/orientcheck ${shown} --json accuracy/tests/data/small_run.json")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${TOOL}" ${args} --json "${OUT}/small_run.json" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "orientcheck accuracy exited with ${rc}: ${err}")
endif()
file(READ "${OUT}/small_run.json" now)
file(READ "${COMMITTED}" committed)
foreach(section IN ITEMS methods results)
  string(JSON a GET "${committed}" ${section})
  string(JSON b GET "${now}" ${section})
  if(a STREQUAL b)
    continue()
  endif()
  string(JSON na LENGTH "${committed}" ${section})
  string(JSON nb LENGTH "${now}" ${section})
  if(NOT na EQUAL nb)
    message(FATAL_ERROR "${section}: ${nb} entries now, ${na} committed (${OUT}/small_run.json vs ${COMMITTED}).\n"
                        "A deliberate change regenerates the committed file with\n  ${REGENERATE}")
  endif()
  math(EXPR last "${na} - 1")
  foreach(i RANGE ${last})
    string(JSON ea GET "${committed}" ${section} ${i})
    string(JSON eb GET "${now}" ${section} ${i})
    if(NOT ea STREQUAL eb)
      if(section STREQUAL "results")
        string(JSON m GET "${eb}" method)
        string(JSON p GET "${eb}" precision)
        string(JSON s GET "${eb}" study)
        string(JSON r GET "${eb}" range)
        string(JSON va GET "${ea}" angle_error_max)
        string(JSON vb GET "${eb}" angle_error_max)
        set(what "${m} ${p} ${s} ${r}: angle_error_max ${vb} now, ${va} committed")
      else()
        string(JSON what GET "${eb}" name)
      endif()
      message(FATAL_ERROR "${section} entry ${i} differs from the committed one (${what}; first difference of "
                          "${OUT}/small_run.json vs ${COMMITTED}).\nA deliberate change regenerates the committed file with\n"
                          "  ${REGENERATE}")
    endif()
  endforeach()
endforeach()
message(STATUS "accuracy: the small run reproduces ${COMMITTED}")
