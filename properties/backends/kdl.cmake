# orocos KDL 1.5 (liborocos-kdl-dev) as a backend: the adapter's unit tests and the catalogue
# instantiation (properties/backends/kdl.hpp). Included from properties/CMakeLists.txt.
# CTest label: conformance.
#
# Debian's orocos_kdl-config.cmake defines no imported target, only variables
# (orocos_kdl_LIBRARIES = "orocos-kdl", orocos_kdl_INCLUDE_DIRS = Boost's and Eigen's include
# directories), so it is used for the version check only; the header directory and the shared
# library are found by path, and wrapped in an INTERFACE target whose include directories are
# SYSTEM (KDL's and Eigen's headers do not trip our -Werror warning set).
find_package(orocos_kdl 1.5 CONFIG REQUIRED)
# kdl/rotational_interpolation_sa.hpp includes frames_io.hpp → jntarray.hpp → Eigen.
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_path(ORIENTCHECK_KDL_INCLUDE_DIR kdl/frames.hpp REQUIRED)
find_library(ORIENTCHECK_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} orocos-kdl REQUIRED)

add_library(orientcheck_kdl INTERFACE)
get_target_property(ORIENTCHECK_KDL_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(orientcheck_kdl SYSTEM INTERFACE ${ORIENTCHECK_KDL_INCLUDE_DIR} ${ORIENTCHECK_KDL_EIGEN_INCLUDES})
target_link_libraries(orientcheck_kdl INTERFACE ${ORIENTCHECK_KDL_LIBRARY})

add_executable(kdl_adapter_test tests/kdl_adapter_test.cpp)
target_link_libraries(kdl_adapter_test PRIVATE orientcheck::properties orientcheck_kdl orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(kdl_adapter_test PROPERTIES LABELS conformance)

# KDL computes in double only (KDL::Rotation::data is double[9]).
add_library(orientcheck_kdl_catalogues STATIC src/catalogue_kdl_double.cpp)
target_link_libraries(orientcheck_kdl_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_kdl orientcheck_warnings)
