# The property catalogue (RapidCheck + GoogleTest). CTest label: properties.
find_package(rapidcheck CONFIG REQUIRED)

# The generators, compiled once per scalar type (src/generators_*.cpp); the catalogue headers
# only declare them.
add_library(orientcheck_properties STATIC
  src/generators_float.cpp src/generators_double.cpp src/generators_long_double.cpp src/generators_mpfr100.cpp)
add_library(orientcheck::properties ALIAS orientcheck_properties)
target_include_directories(orientcheck_properties PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(orientcheck_properties PUBLIC orient::core orientcheck_multiprecision rapidcheck)
target_link_libraries(orientcheck_properties PRIVATE orientcheck_warnings)

add_executable(core_properties_test tests/core_properties_test.cpp)
target_link_libraries(core_properties_test PRIVATE orientcheck::properties orientcheck_warnings GTest::gtest)
gtest_discover_tests(core_properties_test PROPERTIES LABELS properties DISCOVERY_TIMEOUT 120)
