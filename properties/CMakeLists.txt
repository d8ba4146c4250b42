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
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(orientcheck_properties PUBLIC orient::core orientcheck_multiprecision rapidcheck)
target_link_libraries(orientcheck_properties PRIVATE orientcheck_warnings)

add_executable(core_properties_test tests/core_properties_test.cpp)
target_link_libraries(core_properties_test PRIVATE orientcheck_core_catalogues orientcheck_warnings GTest::gtest)
gtest_discover_tests(core_properties_test PROPERTIES LABELS properties DISCOVERY_TIMEOUT 120)

# The catalogue listing (properties/README.md embeds `orientcheck-properties --markdown`).
add_executable(orientcheck-properties tools/list_properties.cpp)
target_link_libraries(orientcheck-properties PRIVATE orientcheck_core_catalogues orientcheck_warnings)

add_executable(properties_generators_test tests/generators_test.cpp)
target_link_libraries(properties_generators_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest GTest::gtest_main)
gtest_discover_tests(properties_generators_test PROPERTIES LABELS properties)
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
  foreach(wanted IN LISTS ORIENTCHECK_BACKENDS)
    if(NOT wanted STREQUAL "all" AND NOT wanted IN_LIST ORIENTCHECK_ENABLED_BACKENDS)
      message(FATAL_ERROR "ORIENTCHECK_BACKENDS: no backend '${wanted}' (properties/backends/${wanted}.cmake)")
    endif()
  endforeach()
endif()
