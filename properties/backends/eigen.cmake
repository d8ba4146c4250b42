# Eigen 3.4 (libeigen3-dev): the adapter's unit tests and the catalogue instantiations
# (properties/backends/eigen.hpp). Included from properties/CMakeLists.txt.
# Eigen3::Eigen is an imported target, so CMake passes its include directory with -isystem
# (imported targets' INTERFACE_INCLUDE_DIRECTORIES are SYSTEM unless NO_SYSTEM_FROM_IMPORTED):
# Eigen's own headers do not trip our -Werror warning set, which stays as it is.
find_package(Eigen3 3.3 CONFIG REQUIRED)

add_library(orientcheck_eigen_catalogues STATIC src/catalogue_eigen_float.cpp src/catalogue_eigen_double.cpp)
target_link_libraries(orientcheck_eigen_catalogues PUBLIC orientcheck_properties PRIVATE Eigen3::Eigen orientcheck_warnings)

add_executable(eigen_adapter_test tests/eigen_adapter_test.cpp)
target_link_libraries(eigen_adapter_test PRIVATE orientcheck::properties Eigen3::Eigen orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(eigen_adapter_test PROPERTIES LABELS conformance)
