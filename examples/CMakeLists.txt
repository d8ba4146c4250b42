# examples/ — orientcheck used from another project, as its README says: a tiny quaternion
# library (tinyquat/), its orientcheck adapter and budgets file, and a copy of it with two bugs
# (tinyquat_broken/), and a library with conventions other than orient's (flightquat/), whose
# adapter maps the notation and declares the behaviour. A standalone project: it finds an
# INSTALLED orientcheck.
#
#   cmake --install build --prefix /tmp/oc                        # in orientcheck's checkout
#   cmake -S examples -B /tmp/oc-examples -Dorientcheck_DIR=/tmp/oc/lib/cmake/orientcheck
#   cmake --build /tmp/oc-examples && ctest --test-dir /tmp/oc-examples --output-on-failure
#
# orientcheck's own build runs exactly this as the CTest test examples_installed_package
# (cmake/examples.cmake, cmake/CheckInstalledExample.cmake; label gate).
cmake_minimum_required(VERSION 3.20)
project(orientcheck_examples LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(orientcheck REQUIRED)
enable_testing()

# The good library: its gate must pass (exit 0). CTest test tinyquat_gate, JUnit XML in
# <build>/tinyquat_gate.junit.xml.
orientcheck_add_conformance(NAME tinyquat_gate
                            ADAPTER tinyquat/tinyquat_backend.hpp
                            BACKEND examples::TinyquatBackend
                            BUDGETS tinyquat/budgets.toml
                            LABELS gate)

# The broken library, with the same expectations: its gate must FAIL. Built by the same
# function without BUDGETS (so no test of its own that would simply fail), then run by
# cmake/ExpectGateFailure.cmake, which requires exit code 1 (not 0, not a configuration error 2),
# a counterexample for each of the two bugs and the exceeded slerp budget in the output, and a
# failure in the JUnit XML.
orientcheck_add_conformance(NAME tinyquat_broken_gate
                            ADAPTER tinyquat_broken/tinyquat_backend.hpp
                            BACKEND examples::TinyquatBackend)
set(expected_in_output
    # (a) the sign error in to_matrix
    "VIOLATED conformance.tinyquat.float matrix.of_quat_is_orthonormal"
    # (b) the missing shortest-path flip in slerp: a law, and the accuracy budget
    "VIOLATED conformance.tinyquat.float interp.shortest_path[slerp]"
    "VIOLATED accuracy tinyquat.slerp float full angle_error_max"
    # a readable counterexample: the shrunk inputs as hex floats, and the line that replays it
    "(w=0x" "reproduce: RC_PARAMS=")
string(REPLACE ";" "," expected_in_output "${expected_in_output}")
add_test(NAME tinyquat_broken_gate_fails
         COMMAND ${CMAKE_COMMAND} -DGATE=$<TARGET_FILE:tinyquat_broken_gate>
                 -DBUDGETS=${CMAKE_CURRENT_SOURCE_DIR}/tinyquat_broken/budgets.toml
                 -DJUNIT=${CMAKE_CURRENT_BINARY_DIR}/tinyquat_broken_gate.junit.xml
                 -DLOG=${CMAKE_CURRENT_BINARY_DIR}/tinyquat_broken_gate.log
                 "-DEXPECT=${expected_in_output}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ExpectGateFailure.cmake)
set_tests_properties(tinyquat_broken_gate_fails PROPERTIES LABELS gate)

# A library whose conventions are NOT orient's (flightquat/: (x, y, z, w) storage, a * b applies a
# first, column-major matrices, yaw-pitch-roll with its own argument order). Its adapter maps the
# notation and declares the behaviour it must not change (declared_conventions(): angle ranges,
# inverse = conjugate, ...); the laws those conventions break are its expected_failures. CTest
# test flightquat_gate: the gate must exit 0.
orientcheck_add_conformance(NAME flightquat_gate
                            ADAPTER flightquat/flightquat_backend.hpp
                            BACKEND examples::FlightquatBackend
                            BUDGETS flightquat/budgets.toml
                            LABELS gate)
# ... and every listed expected failure must really fail, nothing else may: exit 0, "0 violated,
# 0 improved" and as many known failures as budgets.toml lists, each one in the JUnit XML.
add_test(NAME flightquat_gate_declared_failures
         COMMAND ${CMAKE_COMMAND} -DGATE=$<TARGET_FILE:flightquat_gate>
                 -DBUDGETS=${CMAKE_CURRENT_SOURCE_DIR}/flightquat/budgets.toml
                 -DJUNIT=${CMAKE_CURRENT_BINARY_DIR}/flightquat_gate_declared.junit.xml
                 -DLOG=${CMAKE_CURRENT_BINARY_DIR}/flightquat_gate.log
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/flightquat/ExpectDeclaredFailures.cmake)
set_tests_properties(flightquat_gate_declared_failures PROPERTIES LABELS gate)
# The adapter's unit tests: each mapping at known rotations, the declared conventions passed
# through unchanged, and each declaration's evidence quoted verbatim from flightquat.hpp.
add_executable(flightquat_adapter_test flightquat/flightquat_adapter_test.cpp)
target_link_libraries(flightquat_adapter_test PRIVATE orientcheck::catalogue)
target_compile_definitions(flightquat_adapter_test
                           PRIVATE FLIGHTQUAT_HEADER="${CMAKE_CURRENT_SOURCE_DIR}/flightquat/flightquat.hpp")
add_test(NAME flightquat_adapter_test COMMAND flightquat_adapter_test)
set_tests_properties(flightquat_adapter_test PROPERTIES LABELS gate)
