# ROS tf2 0.7.6 LinearMath (libtf2-dev) as a backend: the adapter's unit tests and the catalogue
# instantiations (properties/backends/tf2.hpp). Included from properties/CMakeLists.txt. CTest
# label: conformance.
#
# find_package(tf2 CONFIG) is not usable outside catkin (tf2Config.cmake find_package()s tf2_msgs,
# whose config needs catkin), so the headers are found directly. Every tf2 function the adapter
# calls is inline in tf2/LinearMath/*.h (nm shows no undefined tf2:: symbol in the adapter test or
# the catalogue objects): libtf2.so is not linked. The headers include <ros/macros.h>
# (libroscpp-core-dev) for ROS_DEPRECATED.
find_path(ORIENTCHECK_TF2_INCLUDE_DIR tf2/LinearMath/Quaternion.h REQUIRED)
find_path(ORIENTCHECK_ROS_MACROS_INCLUDE_DIR ros/macros.h REQUIRED)
# tf2 has no version macro or function: take the version from the installed package's manifest.
find_file(ORIENTCHECK_TF2_PACKAGE_XML package.xml PATH_SUFFIXES share/tf2 REQUIRED)
file(STRINGS "${ORIENTCHECK_TF2_PACKAGE_XML}" ORIENTCHECK_TF2_VERSION_LINE REGEX "<version>")
string(REGEX REPLACE ".*<version>([^<]+)</version>.*" "\\1" ORIENTCHECK_TF2_VERSION "${ORIENTCHECK_TF2_VERSION_LINE}")
if(NOT ORIENTCHECK_TF2_VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "tf2: no <version> in ${ORIENTCHECK_TF2_PACKAGE_XML}")
endif()

# SYSTEM includes: tf2's headers do not pass our warning set (-Wold-style-cast, -Wshadow, ...).
add_library(orientcheck_tf2 INTERFACE)
target_include_directories(orientcheck_tf2 SYSTEM INTERFACE ${ORIENTCHECK_TF2_INCLUDE_DIR}
                                                            ${ORIENTCHECK_ROS_MACROS_INCLUDE_DIR})
target_compile_definitions(orientcheck_tf2 INTERFACE ORIENTCHECK_TF2_VERSION="${ORIENTCHECK_TF2_VERSION}")

add_executable(tf2_adapter_test tests/tf2_adapter_test.cpp)
target_link_libraries(tf2_adapter_test PRIVATE orientcheck::properties orientcheck_tf2 orientcheck_warnings
                                               GTest::gtest_main)
orientcheck_gtest(tf2_adapter_test PROPERTIES LABELS conformance)

add_library(orientcheck_tf2_catalogues STATIC src/catalogue_tf2_double.cpp)
target_link_libraries(orientcheck_tf2_catalogues PUBLIC orientcheck_properties
                      PRIVATE orientcheck_tf2 orientcheck_warnings)
