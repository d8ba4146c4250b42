# ROS tf2 0.7.6 LinearMath (libtf2-dev, header-only here) as a backend, in double
# (backends/tf2.hpp). Its version is read from the package's package.xml (tf2 has no version macro).
find_file(ORIENTCHECK_TF2_PACKAGE_XML package.xml PATH_SUFFIXES share/tf2)
set(ORIENTCHECK_TF2_VERSION "")
if(ORIENTCHECK_TF2_PACKAGE_XML)
  file(STRINGS "${ORIENTCHECK_TF2_PACKAGE_XML}" ORIENTCHECK_TF2_VERSION_LINE REGEX "<version>")
  string(REGEX REPLACE ".*<version>([^<]+)</version>.*" "\\1" ORIENTCHECK_TF2_VERSION "${ORIENTCHECK_TF2_VERSION_LINE}")
endif()
set(ORIENTCHECK_TF2_FOUND FALSE)
if(ORIENTCHECK_TF2_VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  set(ORIENTCHECK_TF2_FOUND TRUE)
endif()
orientcheck_add_backend(NAME tf2 HEADER backends/tf2.hpp FOUND ${ORIENTCHECK_TF2_FOUND} MISSING "share/tf2/package.xml with a <version>"
                        FIND_HEADER tf2/LinearMath/Quaternion.h ros/macros.h
                        DEFINITIONS ORIENTCHECK_TF2_VERSION="${ORIENTCHECK_TF2_VERSION}"
                        BACKENDS orientcheck::backends::Tf2Backend<double> TEST tests/tf2_adapter_test.cpp)
