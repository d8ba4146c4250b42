# Bullet 3.24 LinearMath (libbullet-dev) as a backend: the adapter's unit tests and the catalogue
# instantiations (properties/backends/bullet.hpp). Included from properties/CMakeLists.txt. CTest
# label: conformance.
#
# Debian ships two builds of Bullet side by side: float (libLinearMath.so; bullet.pc and
# BulletConfig.cmake: no definitions) and double (libLinearMath-float64.so; bullet-float64.pc and
# BulletConfig-float64.cmake: -DBT_USE_DOUBLE_PRECISION). btScalar is chosen by that macro in each
# translation unit, so each precision's files are compiled as their own OBJECT library with the
# matching definition, and both are combined into one catalogue library and one test executable:
#  * double: BT_USE_DOUBLE_PRECISION and libLinearMath-float64.so (polarDecompose is out of line;
#    a double unit calling the float library's polarDecompose reads garbage, measured);
#  * float: no definition, and NO library: bullet.hpp includes Bullet's headers in an unnamed
#    namespace for float (so that the float and double classes, which have the same names, cannot
#    collide in one program), which only works for inline code; libLinearMath.so must not be linked
#    either, since its polarDecompose has the same symbol name as the double one.
# BulletConfig*.cmake only set variables with relative paths (BULLET_INCLUDE_DIR "include/bullet"),
# so the headers and the library are found directly.
find_path(ORIENTCHECK_BULLET_INCLUDE_DIR LinearMath/btQuaternion.h PATH_SUFFIXES bullet REQUIRED)
find_library(ORIENTCHECK_BULLET_LINEARMATH_FLOAT64 LinearMath-float64 REQUIRED)

# SYSTEM includes: Bullet's headers do not pass our warning set (-Wold-style-cast, -Wshadow, ...).
add_library(orientcheck_bullet_float INTERFACE)
target_include_directories(orientcheck_bullet_float SYSTEM INTERFACE ${ORIENTCHECK_BULLET_INCLUDE_DIR})

add_library(orientcheck_bullet_double INTERFACE)
target_include_directories(orientcheck_bullet_double SYSTEM INTERFACE ${ORIENTCHECK_BULLET_INCLUDE_DIR})
target_compile_definitions(orientcheck_bullet_double INTERFACE BT_USE_DOUBLE_PRECISION)
target_link_libraries(orientcheck_bullet_double INTERFACE ${ORIENTCHECK_BULLET_LINEARMATH_FLOAT64})

# The adapter tests: one source, compiled once per precision (it tests BulletBackend<btScalar>,
# suite BulletAdapterFloat or BulletAdapterDouble), both in one executable — which also shows that
# the two precisions coexist in one program.
foreach(precision IN ITEMS float double)
  add_library(orientcheck_bullet_${precision}_test_objects OBJECT tests/bullet_adapter_test.cpp)
  target_link_libraries(orientcheck_bullet_${precision}_test_objects PRIVATE orientcheck::properties
                        orientcheck_bullet_${precision} orientcheck_warnings GTest::gtest)
endforeach()
add_executable(bullet_adapter_test $<TARGET_OBJECTS:orientcheck_bullet_float_test_objects>
                                   $<TARGET_OBJECTS:orientcheck_bullet_double_test_objects>)
target_link_libraries(bullet_adapter_test PRIVATE orientcheck::properties orientcheck_bullet_double GTest::gtest_main)
orientcheck_gtest(bullet_adapter_test PROPERTIES LABELS conformance)

# The catalogues, one object file per precision.
foreach(precision IN ITEMS float double)
  add_library(orientcheck_bullet_${precision}_catalogue OBJECT src/catalogue_bullet_${precision}.cpp)
  target_link_libraries(orientcheck_bullet_${precision}_catalogue PRIVATE orientcheck_properties
                        orientcheck_bullet_${precision} orientcheck_warnings)
endforeach()
add_library(orientcheck_bullet_catalogues STATIC $<TARGET_OBJECTS:orientcheck_bullet_float_catalogue>
                                                 $<TARGET_OBJECTS:orientcheck_bullet_double_catalogue>)
# PRIVATE on a static library still hands libLinearMath-float64 on to whatever links it.
target_link_libraries(orientcheck_bullet_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_bullet_double)
