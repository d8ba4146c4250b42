# Boost.Math's quaternion (Boost 1.74, libboost-dev, header-only) as a backend: the adapter's unit
# tests and the catalogue instantiations (properties/backends/boost_quaternion.hpp), in float and
# double. Included from properties/CMakeLists.txt. CTest label: conformance.
# Boost::headers is an imported target, so its include directory is passed with -isystem
# (imported targets' INTERFACE_INCLUDE_DIRECTORIES are SYSTEM): Boost's headers do not trip our
# -Werror warning set.
find_package(Boost 1.74 REQUIRED)

add_library(orientcheck_boost_quaternion INTERFACE)
target_link_libraries(orientcheck_boost_quaternion INTERFACE Boost::headers)

add_executable(boost_quaternion_adapter_test tests/boost_quaternion_adapter_test.cpp)
target_link_libraries(boost_quaternion_adapter_test PRIVATE orientcheck::properties orientcheck_boost_quaternion
                                                            orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(boost_quaternion_adapter_test PROPERTIES LABELS conformance)

add_library(orientcheck_boost_quaternion_catalogues STATIC src/catalogue_boost_quaternion_float.cpp
                                                           src/catalogue_boost_quaternion_double.cpp)
target_link_libraries(orientcheck_boost_quaternion_catalogues PUBLIC orientcheck_properties
                      PRIVATE orientcheck_boost_quaternion orientcheck_warnings)
