# cmake/install.cmake — what `cmake --install <build> --prefix P` installs, and the CMake package
# P/lib/cmake/orientcheck/ that lets another project check its own rotation library:
#
#   find_package(orientcheck REQUIRED)
#   orientcheck_add_conformance(NAME mylib_gate ADAPTER mylib_backend.hpp BACKEND MyLibBackend
#                               BUDGETS budgets.toml LABELS gate)
#
# Targets of the package (namespace orientcheck::):
#   core        orient, the header-only core (lib/include/orient)
#   methods     the method catalogue (methods/include/orientcheck/methods, over core)
#   catalogue   everything a user's adapter needs to instantiate the property catalogue
#               (properties/include/orientcheck, the generators library, RapidCheck, Boost, MPFR)
#   gate        the CI gate (cli/gate.hpp, installed as <orientcheck/gate.hpp>) with orient's
#               own catalogues and the accuracy engine
# and the ones these depend on (methods, multiprecision, properties, core_catalogues, accuracy,
# accuracy_engine, fma_twins). orientcheck_warnings is never a usage requirement: it is the
# project's own warning set, and is dropped from the exported link interfaces below. The
# backends' catalogue libraries (properties/backends/) are not installed: a user brings an adapter.
#
# Also installed: the command-line executables (orientcheck, orientcheck-bench, orientcheck-fit)
# and the FMA twins' shared library, which the executables find through their install RPATH.
#
# Nothing here changes the build: install rules are only read by `cmake --install`. Targets that
# a build does not have (a partial build: -DORIENTCHECK_BUILD_ACCURACY=OFF, ...) are left out, and
# if an exported target ever links something the package cannot provide (a target outside the
# export set, an imported target of a package the Config file does not find), the package is not
# generated and CMake warns, naming the target: configuring and building go on as before, and the
# test of the package (examples_installed_package, cmake/examples.cmake) fails and says so.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ORIENTCHECK_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/orientcheck")

# ---- headers ---------------------------------------------------------------------------------
install(DIRECTORY "${PROJECT_SOURCE_DIR}/lib/include/orient" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/methods/include/orientcheck/methods" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/orientcheck")
if(TARGET orientcheck_properties)
  # The catalogue headers, without the list of our own backends (backend_list.hpp: not installed).
  set(excluded PATTERN "backend_list.hpp" EXCLUDE)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/properties/include/orientcheck" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
          ${excluded})
endif()
if(TARGET orientcheck_accuracy)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/accuracy/include/orientcheck/accuracy"
          DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/orientcheck")
endif()
if(TARGET orientcheck_gate)
  install(FILES "${PROJECT_SOURCE_DIR}/cli/gate.hpp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/orientcheck")
endif()

# ---- the exported targets ----------------------------------------------------------------------
# <build target> → orientcheck::<export name>, in dependency order; those the build has.
set(orientcheck_exported "")
foreach(pair IN ITEMS orient_core:core orientcheck_methods:methods orientcheck_multiprecision:multiprecision orientcheck_properties:properties
                      orientcheck_catalogue:catalogue orientcheck_core_catalogues:core_catalogues
                      orientcheck_accuracy:accuracy orientcheck_fma_twins:fma_twins
                      orientcheck_accuracy_engine:accuracy_engine orientcheck_gate:gate)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 target)
  list(GET pair 1 export_name)
  if(TARGET ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
    list(APPEND orientcheck_exported ${target})
  endif()
endforeach()
# A target the gate needs but this build lacks would make the gate unexportable: check below.

# The package's dependencies: the imported targets the exported ones link, by package. The
# Config file find_dependency()s exactly these (an imported target of any other package stops
# the export, see the top of this file).
set(orientcheck_package_of_Boost "Boost 1.74")
set(orientcheck_package_of_MPFR "MPFR")  # cmake/FindMPFR.cmake, installed beside the Config
set(orientcheck_package_of_rapidcheck "rapidcheck CONFIG")
set(orientcheck_package_of_Threads "Threads")
set(orientcheck_package_of_CLI11 "CLI11 CONFIG")
set(orientcheck_package_of_fmt "fmt CONFIG")
set(orientcheck_package_of_nlohmann_json "nlohmann_json CONFIG")
set(orientcheck_package_of_toml11 "toml11 CONFIG")
set(orientcheck_package_of_GTest "GTest")
set(orientcheck_package_of_benchmark "benchmark CONFIG")

set(orientcheck_export_ok TRUE)
set(orientcheck_dependencies "")
foreach(target IN LISTS orientcheck_exported)
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  if(NOT links)
    continue()
  endif()
  set(kept "")
  foreach(item IN LISTS links)
    # A static library's PRIVATE dependencies appear as $<LINK_ONLY:x>; the warning set has no
    # link content, so it is dropped from the interface (it stays on the targets' own sources).
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" name "${item}")
    if(name STREQUAL "orientcheck_warnings")
      continue()
    endif()
    list(APPEND kept "${item}")
    if(name MATCHES "\\$<")
      continue()  # a generator expression: $<BUILD_INTERFACE:...> is not exported
    endif()
    if(TARGET "${name}")
      get_target_property(aliased "${name}" ALIASED_TARGET)
      if(aliased)
        set(name "${aliased}")
      endif()
      get_target_property(imported "${name}" IMPORTED)
      if(NOT imported)
        if(NOT name IN_LIST orientcheck_exported)
          message(WARNING "cmake/install.cmake: ${target} links ${name}, which is not exported: "
                          "the orientcheck CMake package is not generated (add ${name} to the exported targets)")
          set(orientcheck_export_ok FALSE)
        endif()
        continue()
      endif()
    endif()
    # An imported target (of a package found here or, out of sight of this directory, in a
    # subdirectory): <package>::<name>, or a known package's un-namespaced target (rapidcheck).
    if(name MATCHES "^([A-Za-z0-9_]+)::")
      set(package "${CMAKE_MATCH_1}")
    elseif(DEFINED orientcheck_package_of_${name})
      set(package "${name}")
    else()
      continue()  # a plain library name or a linker flag
    endif()
    if(DEFINED orientcheck_package_of_${package})
      list(APPEND orientcheck_dependencies "${orientcheck_package_of_${package}}")
    else()
      message(WARNING "cmake/install.cmake: ${target} links the imported target ${name}, whose package the "
                      "orientcheck Config file does not find: the package is not generated "
                      "(add it to orientcheck_package_of_<package> in cmake/install.cmake)")
      set(orientcheck_export_ok FALSE)
    endif()
  endforeach()
  set_property(TARGET ${target} PROPERTY INTERFACE_LINK_LIBRARIES "${kept}")
endforeach()
list(REMOVE_DUPLICATES orientcheck_dependencies)

if(orientcheck_export_ok)
  install(TARGETS ${orientcheck_exported} EXPORT orientcheckTargets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
          INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(EXPORT orientcheckTargets NAMESPACE orientcheck:: DESTINATION "${ORIENTCHECK_INSTALL_CMAKEDIR}")

  set(ORIENTCHECK_FIND_DEPENDENCIES "")
  foreach(dep IN LISTS orientcheck_dependencies)
    string(APPEND ORIENTCHECK_FIND_DEPENDENCIES "find_dependency(${dep})\n")
  endforeach()
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/orientcheckConfig.cmake.in"
                                "${PROJECT_BINARY_DIR}/package/orientcheckConfig.cmake"
                                INSTALL_DESTINATION "${ORIENTCHECK_INSTALL_CMAKEDIR}")
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/package/orientcheckConfigVersion.cmake"
                                   VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/package/orientcheckConfig.cmake"
                "${PROJECT_BINARY_DIR}/package/orientcheckConfigVersion.cmake"
                "${PROJECT_SOURCE_DIR}/cmake/orientcheckFunctions.cmake"
                "${PROJECT_SOURCE_DIR}/cmake/FindMPFR.cmake"
          DESTINATION "${ORIENTCHECK_INSTALL_CMAKEDIR}")
elseif(TARGET orientcheck_fma_twins)
  install(TARGETS orientcheck_fma_twins LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")  # the executables need it
endif()

# ---- the command line --------------------------------------------------------------------------
# The executables find liborientcheck_fma_twins.so beside them: $ORIGIN/../lib.
file(RELATIVE_PATH bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
foreach(exe IN ITEMS orientcheck orientcheck-bench orientcheck-fit)
  if(TARGET ${exe})
    set_target_properties(${exe} PROPERTIES INSTALL_RPATH "$ORIGIN/${bin_to_lib}")
    install(TARGETS ${exe} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif()
endforeach()
