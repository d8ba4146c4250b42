# Ceres Solver 2.1 (libceres-dev) as a backend, in float and double (backends/ceres.hpp): only the
# header-only ceres/rotation.h, with glog (its DCHECKs). The adapter documents 2.1: another
# version is skipped rather than run with conventions nobody checked.
find_path(ORIENTCHECK_CERES_INCLUDE_DIR ceres/rotation.h)
set(ORIENTCHECK_CERES_21 FALSE)
if(ORIENTCHECK_CERES_INCLUDE_DIR AND EXISTS "${ORIENTCHECK_CERES_INCLUDE_DIR}/ceres/version.h")
  file(STRINGS "${ORIENTCHECK_CERES_INCLUDE_DIR}/ceres/version.h" ORIENTCHECK_CERES_VERSION_LINES
       REGEX "^#define CERES_VERSION_(MAJOR|MINOR) ")
  if(ORIENTCHECK_CERES_VERSION_LINES MATCHES "CERES_VERSION_MAJOR 2" AND ORIENTCHECK_CERES_VERSION_LINES MATCHES "CERES_VERSION_MINOR 1")
    set(ORIENTCHECK_CERES_21 TRUE)
  endif()
endif()
orientcheck_add_backend(NAME ceres HEADER backends/ceres.hpp PACKAGE glog CONFIG TARGETS glog::glog
                        FIND_HEADER ceres/rotation.h FOUND ${ORIENTCHECK_CERES_21} MISSING "Ceres 2.1 (ceres/version.h)"
                        BACKENDS orientcheck::backends::CeresBackend<float> orientcheck::backends::CeresBackend<double>
                        TEST tests/ceres_adapter_test.cpp)
