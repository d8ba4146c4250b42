# orientcheck_add_backend(): register a library backend of the property catalogue — the one
# CMake call a new backend needs (properties/backends/<name>.cmake; docs/using-orientcheck.md).
#
#   orientcheck_add_backend(NAME <name>                 # "glm": the library's name in the reports
#                           HEADER <adapter header>      # relative to properties/ or absolute
#                           BACKENDS <C++ type>...       # one per scalar type: "orientcheck::backends::GlmBackend<float>"
#                           [TEST <unit-test source>]    # the adapter's GoogleTest file (CTest label conformance)
#                           [PACKAGE <find_package args>...]  # found QUIET, e.g. PACKAGE glm CONFIG
#                           [TARGETS <target>...]        # what provides the library (imported or our own INTERFACE targets)
#                           [FIND_HEADER <file>...] [FIND_HEADER_SUFFIXES <dir>...]  # find_path for each file
#                           [FIND_LIBRARIES <name>...]   # find_library for each name
#                           [DEFINITIONS <definition>...]  # compile definitions the library's headers need
#                           [FOUND <bool>] [MISSING <what>]  # when the caller finds the library itself
#                           [REPRO_KEY <key>])           # the entry of the findings' standalone programs
#                                                        # (cli/repro/flags.cmake): NAME, or <name>/<precision>
#
# The library is found (PACKAGE, then every TARGETS entry must exist, and FOUND must be true
# when given). A library that is not found is skipped VISIBLY: configuration goes on, a status
# line says what is missing, and the backend is listed by orientcheck::skipped_backends(), which
# the conformance command prints and writes into its report. A found library gets:
#   * orientcheck_<name>          INTERFACE: the TARGETS, their include directories as SYSTEM
#                                 (library headers are not written for our -Werror warning set);
#   * orientcheck_<name>_catalogues STATIC: a generated file calling make_backend_catalogue<B>()
#                                 for each BACKENDS entry (instantiate_backend.hpp). It compiles the
#                                 adapter and Traced<B> only: the laws are compiled once per scalar
#                                 type for every backend (erased_catalogue.hpp);
#   * <name>_adapter_test         from TEST, linked to the library and GTest::gtest_main.
# The call may be repeated for the same NAME with other BACKENDS and TARGETS (a library whose
# precisions need different compile definitions, such as Bullet's BT_USE_DOUBLE_PRECISION);
# each call's generated file is compiled with its own TARGETS (into a library of its own).
include_guard(GLOBAL)

function(orientcheck_add_backend)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;HEADER;TEST;FOUND;MISSING;REPRO_KEY" "BACKENDS;PACKAGE;TARGETS;FIND_HEADER;FIND_HEADER_SUFFIXES;FIND_LIBRARIES;DEFINITIONS")
  if(NOT arg_NAME OR NOT arg_HEADER OR NOT arg_BACKENDS)
    message(FATAL_ERROR "orientcheck_add_backend: NAME, HEADER and BACKENDS are required")
  endif()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "orientcheck_add_backend(${arg_NAME}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  set(name "${arg_NAME}")
  if(NOT name MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "orientcheck_add_backend: NAME '${name}' must be a C identifier in lower case")
  endif()

  # ---- find the library ----
  set(missing "")
  if(arg_PACKAGE)
    find_package(${arg_PACKAGE} QUIET)
    list(GET arg_PACKAGE 0 package)
    if(NOT ${package}_FOUND)
      set(missing "package ${package}")
    endif()
  endif()
  if(NOT missing)
    foreach(target IN LISTS arg_TARGETS)
      if(NOT TARGET ${target})
        set(missing "target ${target}")
        break()
      endif()
    endforeach()
  endif()
  set(found_includes "")
  if(NOT missing)
    foreach(file IN LISTS arg_FIND_HEADER)
      string(MAKE_C_IDENTIFIER "ORIENTCHECK_${name}_${file}_DIR" var)
      find_path(${var} ${file} PATH_SUFFIXES ${arg_FIND_HEADER_SUFFIXES})
      if(NOT ${var})
        set(missing "header ${file}")
        break()
      endif()
      list(APPEND found_includes "${${var}}")
    endforeach()
  endif()
  set(found_libraries "")
  if(NOT missing)
    foreach(lib IN LISTS arg_FIND_LIBRARIES)
      string(MAKE_C_IDENTIFIER "ORIENTCHECK_${name}_${lib}_LIBRARY" var)
      find_library(${var} NAMES ${lib})
      if(NOT ${var})
        set(missing "library ${lib}")
        break()
      endif()
      list(APPEND found_libraries "${${var}}")
    endforeach()
  endif()
  if(NOT missing AND DEFINED arg_FOUND AND NOT arg_FOUND)
    set(missing "${arg_MISSING}")
    if(NOT missing)
      set(missing "the library")
    endif()
  endif()
  if(missing)
    message(STATUS "orientcheck: backend ${name} skipped: ${missing} not found (scripts/setup installs it)")
    set_property(GLOBAL APPEND PROPERTY ORIENTCHECK_SKIPPED_BACKENDS "${name}=${missing} not found at configure time")
    return()
  endif()

  # ---- the library, with its headers as SYSTEM includes ----
  get_property(part GLOBAL PROPERTY ORIENTCHECK_BACKEND_${name}_PARTS)
  if(NOT part)
    set(part 0)
  endif()
  math(EXPR part "${part} + 1")
  set_property(GLOBAL PROPERTY ORIENTCHECK_BACKEND_${name}_PARTS ${part})
  set(library orientcheck_${name})
  if(part GREATER 1)
    set(library orientcheck_${name}_${part})
  endif()
  add_library(${library} INTERFACE)
  foreach(target IN LISTS arg_TARGETS)
    get_target_property(includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
    if(includes)
      target_include_directories(${library} SYSTEM INTERFACE ${includes})
    endif()
    target_link_libraries(${library} INTERFACE ${target})
  endforeach()
  if(found_includes)
    list(REMOVE_DUPLICATES found_includes)
    target_include_directories(${library} SYSTEM INTERFACE ${found_includes})
  endif()
  if(found_libraries)
    target_link_libraries(${library} INTERFACE ${found_libraries})
  endif()
  if(arg_DEFINITIONS)
    target_compile_definitions(${library} INTERFACE ${arg_DEFINITIONS})
  endif()

  # ---- what a finding's standalone reproduction program compiles with (cli/repro/flags.cmake) ----
  set(repro_links ${found_libraries})
  foreach(target IN LISTS arg_TARGETS)
    get_target_property(type ${target} TYPE)
    # The file itself: an imported target is not visible from cli/, where the entry is written.
    if(type MATCHES "^(SHARED|STATIC|UNKNOWN|MODULE)_LIBRARY$")
      get_target_property(location ${target} LOCATION)
      if(location)
        list(APPEND repro_links "${location}")
      endif()
    endif()
  endforeach()
  set(repro_key "${arg_REPRO_KEY}")
  if(NOT repro_key)
    set(repro_key "${name}")
  endif()
  string(MAKE_C_IDENTIFIER "${repro_key}" repro_id)
  set_property(GLOBAL APPEND PROPERTY ORIENTCHECK_REPRO_KEYS "${repro_key}")
  set_property(GLOBAL PROPERTY ORIENTCHECK_REPRO_${repro_id}_INCLUDES
               "$<TARGET_PROPERTY:${library},INTERFACE_INCLUDE_DIRECTORIES>")
  set_property(GLOBAL PROPERTY ORIENTCHECK_REPRO_${repro_id}_LINKS "${repro_links}")

  # ---- the registration: one generated file per call ----
  if(IS_ABSOLUTE "${arg_HEADER}")
    set(header "${arg_HEADER}")
  else()
    set(header "${CMAKE_CURRENT_SOURCE_DIR}/${arg_HEADER}")
  endif()
  set(function "${name}_backends_${part}")
  set(entries "")
  foreach(backend IN LISTS arg_BACKENDS)
    string(APPEND entries "      make_backend_catalogue<${backend}>(),\n")
  endforeach()
  set(source "${CMAKE_CURRENT_BINARY_DIR}/generated/backend_${name}_${part}.cpp")
  file(CONFIGURE OUTPUT "${source}" CONTENT
"// Generated by orientcheck_add_backend(NAME ${name}) (cmake/AddBackend.cmake).
#include \"${header}\"
#include \"orientcheck/instantiate_backend.hpp\"

namespace orientcheck::generated {
std::vector<BackendCatalogue> ${function}();
std::vector<BackendCatalogue> ${function}() {
  return {
${entries}  };
}
}  // namespace orientcheck::generated
" @ONLY)
  if(part EQUAL 1)
    add_library(orientcheck_${name}_catalogues STATIC "${source}")
    target_link_libraries(orientcheck_${name}_catalogues PUBLIC orientcheck_properties)
    set_property(GLOBAL APPEND PROPERTY ORIENTCHECK_REGISTERED_BACKENDS ${name})
  else()
    # A library of its own, so that this call's TARGETS (their definitions) compile this file only.
    add_library(orientcheck_${name}_catalogues_${part} STATIC "${source}")
    target_link_libraries(orientcheck_${name}_catalogues_${part} PUBLIC orientcheck_properties
                          PRIVATE ${library} orientcheck_warnings)
    target_link_libraries(orientcheck_${name}_catalogues PUBLIC orientcheck_${name}_catalogues_${part})
  endif()
  if(part EQUAL 1)
    # PRIVATE: a static library passes its libraries on to whoever links it, not their headers.
    target_link_libraries(orientcheck_${name}_catalogues PRIVATE ${library} orientcheck_warnings)
  endif()
  set_property(GLOBAL APPEND PROPERTY ORIENTCHECK_BACKEND_FUNCTIONS ${function})

  # ---- the adapter's unit tests ----
  if(arg_TEST)
    add_executable(${name}_adapter_test ${arg_TEST})
    target_link_libraries(${name}_adapter_test PRIVATE orientcheck::properties ${library} orientcheck_warnings
                                                       GTest::gtest_main)
    orientcheck_gtest(${name}_adapter_test PROPERTIES LABELS conformance)
  endif()
endfunction()
