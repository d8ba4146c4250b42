# The property catalogue (RapidCheck + GoogleTest). CTest label: properties.
find_package(rapidcheck CONFIG REQUIRED)

# The generators and the laws, each compiled once per scalar type (src/generators_*.cpp,
# src/catalogue_<type>.cpp): every backend, orient's core and a user's adapter included, runs the
# same four instantiations of the catalogue through its table of functions (erased_backend.hpp).
# ORIENTCHECK_LONG_DOUBLE_CATALOGUE=OFF (scripts/test --reduced, CI's sanitized build) leaves the
# long double instantiation out: on x86-64 it is the double code in x87 precision, and its three
# files were 55 s of the sanitized build's compile and an eighth of its property run.
option(ORIENTCHECK_LONG_DOUBLE_CATALOGUE "Instantiate the property catalogue for long double too" ON)
set(long_double_sources)
set(long_double_core)
if(ORIENTCHECK_LONG_DOUBLE_CATALOGUE)
  set(long_double_sources src/generators_long_double.cpp src/catalogue_long_double.cpp)
  set(long_double_core src/catalogue_orient_long_double.cpp)
endif()
add_library(orientcheck_properties STATIC
  src/generators_float.cpp src/generators_double.cpp src/generators_mpfr100.cpp
  src/catalogue_float.cpp src/catalogue_double.cpp src/catalogue_mpfr100.cpp ${long_double_sources})
target_compile_definitions(orientcheck_properties PUBLIC
  ORIENTCHECK_LONG_DOUBLE_CATALOGUE=$<BOOL:${ORIENTCHECK_LONG_DOUBLE_CATALOGUE}>)
# orient's interpolators in the catalogue (properties/backends/orient_core.hpp): all 62 methods of
# the method catalogue in float and double, the 17 representatives (methods/, Selection) in long
# double and MPFR. ORIENTCHECK_ALL_METHODS_IN_PROPERTIES=OFF (scripts/test --reduced, CI's
# sanitized build) takes the representatives in float and double too: the same code paths, and
# all 62 there tripled the sanitized property run (4 shards of 26 s became 4 of 75 s).
option(ORIENTCHECK_ALL_METHODS_IN_PROPERTIES "orient's interpolators: all 62 methods in float and double" ON)
target_compile_definitions(orientcheck_properties PUBLIC
  ORIENTCHECK_ALL_METHODS_IN_PROPERTIES=$<BOOL:${ORIENTCHECK_ALL_METHODS_IN_PROPERTIES}>)

# orient's core as a backend, one file per scalar type (cheap: the laws are in orientcheck_properties).
add_library(orientcheck_core_catalogues STATIC
  src/catalogue_orient_float.cpp src/catalogue_orient_double.cpp src/catalogue_orient_mpfr100.cpp ${long_double_core})
target_link_libraries(orientcheck_core_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_warnings)
add_library(orientcheck::properties ALIAS orientcheck_properties)
target_include_directories(orientcheck_properties PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(orientcheck_properties PUBLIC orient::core orientcheck_methods orientcheck_multiprecision rapidcheck)
target_link_libraries(orientcheck_properties PRIVATE orientcheck_warnings)

# orientcheck::catalogue: what a user's adapter needs to run the whole catalogue with
# make_backend_catalogue<B>() (instantiate_backend.hpp): the headers, the generators and the laws. Exported
# by the installed package (cmake/install.cmake).
add_library(orientcheck_catalogue INTERFACE)
add_library(orientcheck::catalogue ALIAS orientcheck_catalogue)
target_link_libraries(orientcheck_catalogue INTERFACE orientcheck_properties)

add_executable(core_properties_test tests/core_properties_test.cpp)
target_link_libraries(core_properties_test PRIVATE orientcheck_core_catalogues orientcheck_warnings GTest::gtest)
# 8 shards of ~36 s (GoogleTest's sharding, one process each; a failure names its test): the
# whole catalogue against orient is 4020 tests, 4.8 min of CPU.
orientcheck_gtest(core_properties_test PROPERTIES LABELS properties COST 35 DISCOVERY_TIMEOUT 120 SHARDS 8 SANITIZED_SHARDS 4)

# The bad-input probes and orient's documented bad-input results.
add_executable(bad_input_probes_test tests/bad_input_probes_test.cpp)
target_link_libraries(bad_input_probes_test PRIVATE orientcheck_properties orientcheck_warnings GTest::gtest_main)
target_compile_definitions(bad_input_probes_test PRIVATE ORIENTCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
orientcheck_gtest(bad_input_probes_test PROPERTIES LABELS properties)

# The catalogue listing (properties/README.md embeds `orientcheck-properties --markdown`).
add_executable(orientcheck-properties tools/list_properties.cpp)
target_link_libraries(orientcheck-properties PRIVATE orientcheck_core_catalogues orientcheck_warnings)

# The type-erased backend: tables, capability detection, n/a registration.
add_executable(erased_backend_test tests/erased_backend_test.cpp)
target_link_libraries(erased_backend_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(erased_backend_test PROPERTIES LABELS properties)

add_executable(properties_generators_test tests/generators_test.cpp)
target_link_libraries(properties_generators_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest GTest::gtest_main)
orientcheck_gtest(properties_generators_test PROPERTIES LABELS properties)

# Every draw of a property is named: a broken backend is run through the whole catalogue and no
# counterexample entry may be described by its C++ type. One TU instantiates the catalogue.
add_executable(named_draws_test tests/named_draws_test.cpp)
target_link_libraries(named_draws_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(named_draws_test PROPERTIES LABELS properties COST 60)

# The README's table is the full catalogue's (all 62 methods in double): a build with
# ORIENTCHECK_ALL_METHODS_IN_PROPERTIES=OFF (scripts/test --reduced) lists the representatives
# only, so it does not check the table (the normal build of CI does).
if(ORIENTCHECK_ALL_METHODS_IN_PROPERTIES)
  add_test(NAME properties_readme_is_current
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck-properties>
            -DREADME=${CMAKE_CURRENT_SOURCE_DIR}/README.md -P ${PROJECT_SOURCE_DIR}/cmake/CheckReadmeTable.cmake)
  set_tests_properties(properties_readme_is_current PROPERTIES LABELS properties)
endif()

# Third-party library backends: each properties/backends/<lib>.cmake registers its library with
# orientcheck_add_backend (cmake/AddBackend.cmake): the adapter's unit tests (CTest label
# conformance) and its registration. A library that is not installed is skipped visibly.
option(ORIENTCHECK_BUILD_CONFORMANCE "Build the third-party library backends (properties/backends/)" ON)
if(ORIENTCHECK_BUILD_CONFORMANCE)
  include(${PROJECT_SOURCE_DIR}/cmake/AddBackend.cmake)
  # ORIENTCHECK_BACKENDS: the backends to build (a ;-list of file stems such as "eigen;glm"), or
  # "all" (the default) for every properties/backends/*.cmake.
  set(ORIENTCHECK_BACKENDS "all" CACHE STRING "Third-party backends to build: all, or a ;-list such as eigen;glm")
  file(GLOB ORIENTCHECK_BACKEND_SCRIPTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/backends/*.cmake")
  set(ORIENTCHECK_SELECTED_BACKENDS "")
  foreach(script IN LISTS ORIENTCHECK_BACKEND_SCRIPTS)
    get_filename_component(stem "${script}" NAME_WE)
    if(ORIENTCHECK_BACKENDS STREQUAL "all" OR stem IN_LIST ORIENTCHECK_BACKENDS)
      include("${script}")
      list(APPEND ORIENTCHECK_SELECTED_BACKENDS "${stem}")
    endif()
  endforeach()
  foreach(wanted IN LISTS ORIENTCHECK_BACKENDS)
    if(NOT wanted STREQUAL "all" AND NOT wanted IN_LIST ORIENTCHECK_SELECTED_BACKENDS)
      message(FATAL_ERROR "ORIENTCHECK_BACKENDS: no backend '${wanted}' (properties/backends/${wanted}.cmake)")
    endif()
  endforeach()
  # orientcheck_backends: every registered backend's catalogues, listed by third_party_catalogues()
  # (backend_list.hpp), and the skipped ones by skipped_backends(), in a file generated here.
  get_property(ORIENTCHECK_REGISTERED_BACKENDS GLOBAL PROPERTY ORIENTCHECK_REGISTERED_BACKENDS)
  get_property(backend_functions GLOBAL PROPERTY ORIENTCHECK_BACKEND_FUNCTIONS)
  get_property(skipped GLOBAL PROPERTY ORIENTCHECK_SKIPPED_BACKENDS)
  set(list_declarations "")
  set(list_calls "")
  foreach(fn IN LISTS backend_functions)
    string(APPEND list_declarations "std::vector<BackendCatalogue> ${fn}();\n")
    string(APPEND list_calls "  for (BackendCatalogue& c : generated::${fn}()) out.push_back(std::move(c));\n")
  endforeach()
  set(skipped_entries "")
  foreach(entry IN LISTS skipped)
    string(REGEX REPLACE "^([^=]*)=(.*)$" "\\1" skipped_name "${entry}")
    string(REGEX REPLACE "^([^=]*)=(.*)$" "\\2" skipped_why "${entry}")
    string(REPLACE "\"" "'" skipped_why "${skipped_why}")
    string(APPEND skipped_entries "      {\"${skipped_name}\", \"${skipped_why}\"},\n")
  endforeach()
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/backend_list.cpp" CONTENT
"// Generated by properties/CMakeLists.txt from the backends orientcheck_add_backend registered.
#include \"orientcheck/backend_list.hpp\"

namespace orientcheck {
namespace generated {
${list_declarations}}  // namespace generated

std::vector<BackendCatalogue> third_party_catalogues() {
  std::vector<BackendCatalogue> out;
${list_calls}  return out;
}

std::vector<std::pair<std::string, std::string>> skipped_backends() {
  return {
${skipped_entries}  };
}
}  // namespace orientcheck
" @ONLY)
  add_library(orientcheck_backends STATIC "${CMAKE_CURRENT_BINARY_DIR}/generated/backend_list.cpp")
  target_link_libraries(orientcheck_backends PUBLIC orientcheck_properties PRIVATE orientcheck_warnings)
  foreach(name IN LISTS ORIENTCHECK_REGISTERED_BACKENDS)
    target_link_libraries(orientcheck_backends PUBLIC orientcheck_${name}_catalogues)
  endforeach()
endif()

add_test(NAME backend_not_installed_is_skipped COMMAND ${CMAKE_COMMAND} -P ${PROJECT_SOURCE_DIR}/cmake/CheckBackendSkip.cmake)
set_tests_properties(backend_not_installed_is_skipped PROPERTIES LABELS properties)

# Traced<B>, the evidence of the conformance report: planted defects must be attributed.
if(ORIENTCHECK_BUILD_CONFORMANCE)
  add_executable(traced_test tests/traced_test.cpp)
  target_link_libraries(traced_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest_main)
  orientcheck_gtest(traced_test PROPERTIES LABELS conformance)
endif()
