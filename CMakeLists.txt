# orientcheck — property-based verification and accuracy study suite for 3D orientation math.
cmake_minimum_required(VERSION 3.20)
# The default build is Release at -O2 (not CMake's -O3), without debug info: the reports were
# measured at -O2, and -g made every catalogue translation unit ~50 % slower to compile (43 s
# against 29 s for catalogue_eigen_float.cpp, measured) without changing the code generated.
# Set before project(), this is only the cache's initial value: -DCMAKE_CXX_FLAGS_RELEASE=...
# or -DCMAKE_BUILD_TYPE=RelWithDebInfo (for a debugger) still choose otherwise.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of the Release build (orientcheck: -O2, as its reports were measured)")
project(orientcheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Every executable the project builds lands in build/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

option(ORIENTCHECK_BUILD_CORE_TESTS "Build the unit tests of the orientation core (lib/)" ON)
option(ORIENTCHECK_BUILD_PROPERTIES "Build the property catalogue and its tests (properties/)" ON)
option(ORIENTCHECK_BUILD_ACCURACY "Build the accuracy engine and its tests (accuracy/)" ON)
option(ORIENTCHECK_WERROR "Treat compiler warnings as errors" OFF)
option(ORIENTCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# ---- the orientation core: header-only, no dependencies ------------------------------------
add_library(orient_core INTERFACE)
add_library(orient::core ALIAS orient_core)
target_include_directories(orient_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lib/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(orient_core INTERFACE cxx_std_20)

# ---- the method catalogue: lib/'s interpolation methods and their metadata (methods/) ---------
# Header-only, depends on lib/ only; the accuracy engine, the property catalogue, the fits and
# the report all take their list of methods from it.
add_library(orientcheck_methods INTERFACE)
add_library(orientcheck::methods ALIAS orientcheck_methods)
target_include_directories(orientcheck_methods INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/methods/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(orientcheck_methods INTERFACE orient::core)

# ---- linker: GNU gold where the compiler takes it -----------------------------------------------
# The links are a tenth of a build's time with the default linker (bin/orientcheck: 2.6 s with
# ld.bfd, 0.8 s with gold, measured); gold ships with binutils, so g++ always has it on Debian.
include(CheckLinkerFlag)
option(ORIENTCHECK_GOLD "Link with GNU gold when the compiler accepts -fuse-ld=gold" ON)
if(ORIENTCHECK_GOLD)
  check_linker_flag(CXX "-fuse-ld=gold" ORIENTCHECK_HAVE_GOLD)
  if(ORIENTCHECK_HAVE_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

# ---- warnings and sanitizers for the project's own code --------------------------------------
add_library(orientcheck_warnings INTERFACE)
target_compile_options(orientcheck_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(ORIENTCHECK_WERROR)
  target_compile_options(orientcheck_warnings INTERFACE -Werror)
endif()
if(ORIENTCHECK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's manual (Instrumentation Options): "sanitizers tend to increase the rate of false
  # positive warnings, most notably those around -Wmaybe-uninitialized. We recommend against
  # combining -Werror and [the use of] sanitizers." Seen here: GCC 12 at -O1 with ASan flags
  # libstdc++'s own std::regex (std_function.h) in report_plots_test. That one warning stays a
  # warning in the sanitizer build; the normal build keeps it an error.
  if(ORIENTCHECK_WERROR AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(orientcheck_warnings INTERFACE -Wno-error=maybe-uninitialized)
  endif()
endif()

# ---- dependencies (Debian packages, installed by scripts/setup) -------------------------------
find_package(GTest REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(MPFR REQUIRED)   # cmake/FindMPFR.cmake: MPFR, MPFI and GMP (no CMake config in Debian)
include(GoogleTest)
enable_testing()

# orientcheck_gtest(<target> [PROPERTIES ...] [DISCOVERY_TIMEOUT s] [SHARDS n] [SANITIZED_SHARDS n]):
# the CTest tests of a GoogleTest binary. Normally one CTest test per GoogleTest test
# (gtest_discover_tests). In a sanitizer build, one CTest test for the whole binary, or n
# (GoogleTest's own sharding) for a long one: a sanitized process takes ~0.5 s to start (seen:
# 2964 tests of 0.5 s each, 12 min on 2 cores, almost all of it start-up), and the binary
# reports which of its tests failed. SHARDS n does the same in the normal build, for a binary
# whose start-up is a large part of each test (core_properties_test registers 4020 properties
# before it runs one: 0.08 s per process, 5.4 min of CPU over its tests one per process, against
# 4.8 min for all of them in 2 processes).
#
# A test binary's own files are compiled at -O1 in a Release build (ORIENTCHECK_TEST_OPTIMIZATION):
# they hold the test cases, while the code they test (the catalogue, the accuracy engine, the
# tools) is in libraries compiled at -O2, as the reports are; lib/ is header-only, and its results
# are the same at -O1 (no -ffast-math: every operation is rounded as written, GCC's default
# -ffp-contract=off in ISO mode fuses nothing). -O1 compiles the heaviest test files 20-25 %
# faster (catalogue-sized files measured: 19.6 s against 14.6 s). Set it empty for -O2 throughout.
set(ORIENTCHECK_TEST_OPTIMIZATION "-O1" CACHE STRING "Optimization of the test binaries' own files in a Release build")
function(orientcheck_test_optimization target)
  if(ORIENTCHECK_TEST_OPTIMIZATION)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:${ORIENTCHECK_TEST_OPTIMIZATION}>)
  endif()
endfunction()
function(orientcheck_gtest target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "DISCOVERY_TIMEOUT;SHARDS;SANITIZED_SHARDS" "PROPERTIES")
  orientcheck_test_optimization(${target})
  if(ORIENTCHECK_SANITIZE OR arg_SHARDS)
    set(shards 1)
    if(ORIENTCHECK_SANITIZE AND arg_SANITIZED_SHARDS)
      set(shards ${arg_SANITIZED_SHARDS})
    elseif(NOT ORIENTCHECK_SANITIZE)
      set(shards ${arg_SHARDS})
    endif()
    math(EXPR last "${shards} - 1")
    foreach(i RANGE 0 ${last})
      set(name ${target})
      if(shards GREATER 1)
        set(name ${target}_shard${i})
      endif()
      add_test(NAME ${name} COMMAND ${target})
      set_tests_properties(${name} PROPERTIES ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${i}")
      if(arg_PROPERTIES)
        set_tests_properties(${name} PROPERTIES ${arg_PROPERTIES})
      endif()
    endforeach()
  else()
    set(pass)
    if(arg_PROPERTIES)
      list(APPEND pass PROPERTIES ${arg_PROPERTIES})
    endif()
    if(arg_DISCOVERY_TIMEOUT)
      list(APPEND pass DISCOVERY_TIMEOUT ${arg_DISCOVERY_TIMEOUT})
    endif()
    gtest_discover_tests(${target} ${pass})
  endif()
endfunction()

# mpfr_float and mpfi_float from Boost.Multiprecision, with the libraries they need.
add_library(orientcheck_multiprecision INTERFACE)
target_link_libraries(orientcheck_multiprecision INTERFACE Boost::headers MPFR::mpfi MPFR::mpfr MPFR::gmp)

if(ORIENTCHECK_BUILD_CORE_TESTS)
  add_subdirectory(lib/tests)
  add_subdirectory(methods/tests)
endif()
if(ORIENTCHECK_BUILD_PROPERTIES)
  add_subdirectory(properties)
endif()
if(ORIENTCHECK_BUILD_ACCURACY)
  add_subdirectory(accuracy)
endif()
# The command line needs the catalogues of every backend (properties/, ORIENTCHECK_BUILD_CONFORMANCE)
# and the accuracy engine (accuracy/).
if(TARGET orientcheck_backends AND TARGET orientcheck_accuracy_engine)
  add_subdirectory(cli)
endif()

# `cmake --install`, the CMake package for other projects, and the test that builds examples/
# against an installed copy (cmake/examples.cmake, which includes cmake/install.cmake).
include(cmake/examples.cmake)
