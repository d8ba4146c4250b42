# cmake/examples.cmake — the install rules and CMake package (cmake/install.cmake), and the test
# that uses them as another project would (label gate): install this build into a scratch
# prefix, configure and build examples/ against it with find_package(orientcheck), and run its
# tests — the good tinyquat's gate must pass, the broken tinyquat's must exit 1 with a
# counterexample (cmake/CheckInstalledExample.cmake; examples/README.md).
include("${CMAKE_CURRENT_LIST_DIR}/install.cmake")

# The test needs the gate; a sanitizer build's static libraries would need the sanitizer runtime
# in the example's link too, which it does not pass: no test there. When install.cmake could not
# generate the package (it warned why), the test fails and says so.
if(TARGET orientcheck_gate AND NOT ORIENTCHECK_SANITIZE)
  add_test(NAME examples_installed_package
    COMMAND ${CMAKE_COMMAND} -DPACKAGE_OK=${orientcheck_export_ok} -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples
            -DWORK_DIR=${CMAKE_BINARY_DIR}/examples-check -DGENERATOR=${CMAKE_GENERATOR}
            -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCTEST_COMMAND=${CMAKE_CTEST_COMMAND}
            -P ${PROJECT_SOURCE_DIR}/cmake/CheckInstalledExample.cmake)
  # About 40 s on 2 idle cores: building the example's two gates is most of it (each instantiates
  # the whole catalogue in one translation unit, ~30 s in Release); each gate runs in ~1 s.
  set_tests_properties(examples_installed_package PROPERTIES LABELS gate TIMEOUT 900 COST 65)
endif()
