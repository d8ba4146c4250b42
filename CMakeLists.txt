# orientcheck — property-based verification and accuracy study suite for 3D orientation math.
cmake_minimum_required(VERSION 3.20)
project(orientcheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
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
endif()

# ---- dependencies (Debian packages, installed by scripts/setup) -------------------------------
find_package(GTest REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(MPFR REQUIRED)   # cmake/FindMPFR.cmake: MPFR, MPFI and GMP (no CMake config in Debian)
include(GoogleTest)
enable_testing()

# mpfr_float and mpfi_float from Boost.Multiprecision, with the libraries they need.
add_library(orientcheck_multiprecision INTERFACE)
target_link_libraries(orientcheck_multiprecision INTERFACE Boost::headers MPFR::mpfi MPFR::mpfr MPFR::gmp)

if(ORIENTCHECK_BUILD_CORE_TESTS)
  add_subdirectory(lib/tests)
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
