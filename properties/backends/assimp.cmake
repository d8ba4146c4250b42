# assimp 5.2 (libassimp-dev): the adapter's unit tests and the catalogue instantiations in float
# and double (properties/backends/assimp.hpp; aiQuaterniont<TReal> is a template). Included from
# properties/CMakeLists.txt. CTest label: conformance.
# The quaternion and matrix code is inline (.inl headers); libassimp is linked for the version
# functions aiGetVersion* (version.h), which are compiled into it.
find_package(assimp 5.2 CONFIG REQUIRED)

# assimp::assimp is an imported target, so its include directory is SYSTEM (warnings from
# assimp's headers are suppressed; our own code keeps -Werror). The math headers also declare
# themselves system headers (#pragma GCC system_header).
add_library(orientcheck_assimp INTERFACE)
get_target_property(ORIENTCHECK_ASSIMP_INCLUDES assimp::assimp INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(orientcheck_assimp SYSTEM INTERFACE ${ORIENTCHECK_ASSIMP_INCLUDES})
target_link_libraries(orientcheck_assimp INTERFACE assimp::assimp)

add_executable(assimp_adapter_test tests/assimp_adapter_test.cpp)
target_link_libraries(assimp_adapter_test PRIVATE orientcheck::properties orientcheck_assimp orientcheck_warnings
                                                  GTest::gtest_main)
orientcheck_gtest(assimp_adapter_test PROPERTIES LABELS conformance)

add_library(orientcheck_assimp_catalogues STATIC src/catalogue_assimp_float.cpp src/catalogue_assimp_double.cpp)
target_link_libraries(orientcheck_assimp_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_assimp
                                                                                          orientcheck_warnings)
