# The property catalogue (RapidCheck + GoogleTest). CTest label: properties.
find_package(rapidcheck CONFIG REQUIRED)

# The generators, compiled once per scalar type (src/generators_*.cpp); the catalogue headers
# only declare them.
add_library(orientcheck_properties STATIC
  src/generators_float.cpp src/generators_double.cpp src/generators_long_double.cpp src/generators_mpfr100.cpp)

# The catalogue for orient's core, one file per scalar type.
add_library(orientcheck_core_catalogues STATIC
  src/catalogue_orient_float.cpp src/catalogue_orient_double.cpp src/catalogue_orient_long_double.cpp
  src/catalogue_orient_mpfr100.cpp)
target_link_libraries(orientcheck_core_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_warnings)
add_library(orientcheck::properties ALIAS orientcheck_properties)
target_include_directories(orientcheck_properties PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(orientcheck_properties PUBLIC orient::core orientcheck_multiprecision rapidcheck)
target_link_libraries(orientcheck_properties PRIVATE orientcheck_warnings)

# orientcheck::catalogue: what a user's adapter needs to instantiate the whole catalogue with
# make_backend_catalogue<B>() (instantiate_backend.hpp): the headers and the generators. Exported
# by the installed package (cmake/install.cmake).
add_library(orientcheck_catalogue INTERFACE)
add_library(orientcheck::catalogue ALIAS orientcheck_catalogue)
target_link_libraries(orientcheck_catalogue INTERFACE orientcheck_properties)

add_executable(core_properties_test tests/core_properties_test.cpp)
target_link_libraries(core_properties_test PRIVATE orientcheck_core_catalogues orientcheck_warnings GTest::gtest)
orientcheck_gtest(core_properties_test PROPERTIES LABELS properties COST 35 DISCOVERY_TIMEOUT 120 SANITIZED_SHARDS 4)

# The bad-input probes and orient's documented bad-input results.
add_executable(bad_input_probes_test tests/bad_input_probes_test.cpp)
target_link_libraries(bad_input_probes_test PRIVATE orientcheck_properties orientcheck_warnings GTest::gtest_main)
target_compile_definitions(bad_input_probes_test PRIVATE ORIENTCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
orientcheck_gtest(bad_input_probes_test PROPERTIES LABELS properties)

# The catalogue listing (properties/README.md embeds `orientcheck-properties --markdown`).
add_executable(orientcheck-properties tools/list_properties.cpp)
target_link_libraries(orientcheck-properties PRIVATE orientcheck_core_catalogues orientcheck_warnings)

add_executable(properties_generators_test tests/generators_test.cpp)
target_link_libraries(properties_generators_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest GTest::gtest_main)
orientcheck_gtest(properties_generators_test PROPERTIES LABELS properties)

# Every draw of a property is named: a broken backend is run through the whole catalogue and no
# counterexample entry may be described by its C++ type. One TU instantiates the catalogue.
add_executable(named_draws_test tests/named_draws_test.cpp)
target_link_libraries(named_draws_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(named_draws_test PROPERTIES LABELS properties COST 60)

add_test(NAME properties_readme_is_current
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:orientcheck-properties>
          -DREADME=${CMAKE_CURRENT_SOURCE_DIR}/README.md -P ${PROJECT_SOURCE_DIR}/cmake/CheckReadmeTable.cmake)
set_tests_properties(properties_readme_is_current PROPERTIES LABELS properties)

# Third-party library backends: each properties/backends/<lib>.cmake adds its adapter's unit
# tests and catalogue instantiations (CTest label: conformance).
option(ORIENTCHECK_BUILD_CONFORMANCE "Build the third-party library backends (properties/backends/)" ON)
if(ORIENTCHECK_BUILD_CONFORMANCE)
  # ORIENTCHECK_BACKENDS: the backends to build (a ;-list of file stems such as "eigen;glm"), or
  # "all" (the default) for every properties/backends/*.cmake.
  set(ORIENTCHECK_BACKENDS "all" CACHE STRING "Third-party backends to build: all, or a ;-list such as eigen;glm")
  file(GLOB ORIENTCHECK_BACKEND_SCRIPTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/backends/*.cmake")
  set(ORIENTCHECK_ENABLED_BACKENDS "")
  foreach(script IN LISTS ORIENTCHECK_BACKEND_SCRIPTS)
    get_filename_component(stem "${script}" NAME_WE)
    if(ORIENTCHECK_BACKENDS STREQUAL "all" OR stem IN_LIST ORIENTCHECK_BACKENDS)
      include("${script}")
      list(APPEND ORIENTCHECK_ENABLED_BACKENDS "${stem}")
    endif()
  endforeach()
  # orientcheck_backends: every enabled backend's catalogues, listed by third_party_catalogues()
  # (backend_list.hpp) in a file generated here from the src/catalogue_<stem>_<type>.cpp names.
  set(list_includes "")
  set(list_entries "")
  foreach(stem IN LISTS ORIENTCHECK_ENABLED_BACKENDS)
    string(APPEND list_includes "#include \"orientcheck/${stem}_catalogues.hpp\"\n")
    file(GLOB stem_sources RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/src" CONFIGURE_DEPENDS
         "${CMAKE_CURRENT_SOURCE_DIR}/src/catalogue_${stem}_*.cpp")
    list(SORT stem_sources)
    foreach(src IN LISTS stem_sources)
      string(REGEX REPLACE "^catalogue_${stem}_(.*)\\.cpp$" "\\1" type "${src}")
      string(APPEND list_entries "      ${stem}_catalogue_${type}(),\n")
    endforeach()
  endforeach()
  file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/backend_list.cpp" CONTENT
"// Generated by properties/CMakeLists.txt from the enabled backends (ORIENTCHECK_BACKENDS).
#include \"orientcheck/backend_list.hpp\"
${list_includes}
std::vector<orientcheck::BackendCatalogue> orientcheck::third_party_catalogues() {
  return {
${list_entries}  };
}
" @ONLY)
  add_library(orientcheck_backends STATIC "${CMAKE_CURRENT_BINARY_DIR}/generated/backend_list.cpp")
  target_link_libraries(orientcheck_backends PUBLIC orientcheck_properties PRIVATE orientcheck_warnings)
  foreach(stem IN LISTS ORIENTCHECK_ENABLED_BACKENDS)
    target_link_libraries(orientcheck_backends PUBLIC orientcheck_${stem}_catalogues)
  endforeach()

  foreach(wanted IN LISTS ORIENTCHECK_BACKENDS)
    if(NOT wanted STREQUAL "all" AND NOT wanted IN_LIST ORIENTCHECK_ENABLED_BACKENDS)
      message(FATAL_ERROR "ORIENTCHECK_BACKENDS: no backend '${wanted}' (properties/backends/${wanted}.cmake)")
    endif()
  endforeach()
endif()

# Traced<B>, the evidence of the conformance report: planted defects must be attributed.
if(ORIENTCHECK_BUILD_CONFORMANCE)
  add_executable(traced_test tests/traced_test.cpp)
  target_link_libraries(traced_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest_main)
  orientcheck_gtest(traced_test PROPERTIES LABELS conformance)
endif()
