# The installed package, used as another project uses it (CTest examples_installed_package, label
# gate): install this build into a scratch prefix, configure examples/ against it with
# find_package(orientcheck), build it, and run its tests — the good tinyquat's gate must exit 0,
# the broken tinyquat's must exit 1 with a counterexample (examples/CMakeLists.txt).
#   cmake -DPACKAGE_OK=<TRUE|FALSE> -DBUILD_DIR=<orientcheck build> -DLIBDIR=<lib> -DSOURCE_DIR=<examples/> -DWORK_DIR=<scratch>
#         -DGENERATOR=<generator> -DCXX_COMPILER=<c++> -DCTEST_COMMAND=<ctest> -P CheckInstalledExample.cmake
# Everything happens under WORK_DIR (removed first): prefix/ (the installation) and build/.
cmake_minimum_required(VERSION 3.20)
if(NOT PACKAGE_OK)
  message(FATAL_ERROR "the orientcheck CMake package was not generated: cmake/install.cmake warned why when "
                      "${BUILD_DIR} was configured (an exported target links something the package cannot provide)")
endif()
set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
cmake_host_system_information(RESULT jobs QUERY NUMBER_OF_LOGICAL_CORES)

# Run one step; on failure print its output and stop. Prints the step's time.
function(step name)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(TIMESTAMP t1 "%s")
  math(EXPR secs "${t1} - ${t0}")
  file(WRITE "${WORK_DIR}/${name}.log" "${out}\n${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (exit ${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok (${secs} s; ${WORK_DIR}/${name}.log)")
endfunction()

step(install "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f IN ITEMS bin/orientcheck bin/orientcheck-bench bin/orientcheck-fit include/orient/quat.hpp
                   include/orientcheck/backend.hpp include/orientcheck/instantiate_backend.hpp include/orientcheck/gate.hpp
                   include/orientcheck/accuracy/methods.hpp ${LIBDIR}/cmake/orientcheck/orientcheckConfig.cmake
                   ${LIBDIR}/cmake/orientcheck/orientcheckConfigVersion.cmake
                   ${LIBDIR}/cmake/orientcheck/orientcheckTargets.cmake
                   ${LIBDIR}/cmake/orientcheck/orientcheckFunctions.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "cmake --install did not install ${f} (in ${prefix})")
  endif()
endforeach()
# The installed command line runs from the prefix: it finds liborientcheck_fma_twins.so through
# its install RPATH ($ORIGIN/../<libdir>), not through the build tree.
file(GLOB twins "${prefix}/${LIBDIR}/liborientcheck_fma_twins.so")
file(GLOB twins_in_build "${BUILD_DIR}/lib/liborientcheck_fma_twins.so")
if(twins_in_build AND NOT twins)
  message(FATAL_ERROR "cmake --install did not install liborientcheck_fma_twins.so (in ${prefix}/${LIBDIR})")
endif()
step(installed_orientcheck_runs "${prefix}/bin/orientcheck" --help)

step(configure "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${build}" -G "${GENERATOR}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
     -DCMAKE_BUILD_TYPE=Release "-Dorientcheck_DIR=${prefix}/${LIBDIR}/cmake/orientcheck")
step(build "${CMAKE_COMMAND}" --build "${build}" --parallel ${jobs})
step(ctest "${CTEST_COMMAND}" --test-dir "${build}" --output-on-failure --parallel ${jobs})

file(READ "${build}/tinyquat_broken_gate.log" broken)
message(STATUS "the broken tinyquat's gate (exit 1, as it must):\n${broken}")
