# OpenSceneGraph 3.6.5 (libopenscenegraph-dev: headers in /usr/include/osg, libosg.so) as a
# backend: the adapter's unit tests and the catalogue instantiation (properties/backends/osg.hpp).
# Included from properties/CMakeLists.txt. CTest label: conformance.
# Debian ships no CMake config for OSG (CMake's own FindOpenSceneGraph module is a wrapper around
# the same two look-ups), so the header and the library are found directly.
find_path(ORIENTCHECK_OSG_INCLUDE_DIR osg/Quat REQUIRED)
find_library(ORIENTCHECK_OSG_LIBRARY NAMES osg REQUIRED)

# OSG's headers are not written for our warning set: SYSTEM includes (their warnings are
# suppressed; our own code keeps -Werror).
add_library(orientcheck_osg INTERFACE)
target_include_directories(orientcheck_osg SYSTEM INTERFACE ${ORIENTCHECK_OSG_INCLUDE_DIR})
target_link_libraries(orientcheck_osg INTERFACE ${ORIENTCHECK_OSG_LIBRARY})

add_executable(osg_adapter_test tests/osg_adapter_test.cpp)
target_link_libraries(osg_adapter_test PRIVATE orientcheck::properties orientcheck_osg orientcheck_warnings
                                               GTest::gtest_main)
orientcheck_gtest(osg_adapter_test PROPERTIES LABELS conformance)

# OSG's quaternions are double only (osg/Quat:35-39, OSG_USE_FLOAT_QUAT undefined in osg/Config).
add_library(orientcheck_osg_catalogues STATIC src/catalogue_osg_double.cpp)
target_link_libraries(orientcheck_osg_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_osg orientcheck_warnings)
