# Bullet 3.24 LinearMath (libbullet-dev) as a backend (backends/bullet.hpp), in float (header
# code only) and in double: the double build is BT_USE_DOUBLE_PRECISION with Debian's
# libLinearMath-float64, so each precision is its own registration with its own definitions.
orientcheck_add_backend(NAME bullet HEADER backends/bullet.hpp FIND_HEADER LinearMath/btQuaternion.h
                        FIND_HEADER_SUFFIXES bullet BACKENDS orientcheck::backends::BulletBackend<float>)
orientcheck_add_backend(NAME bullet HEADER backends/bullet.hpp FIND_HEADER LinearMath/btQuaternion.h
                        FIND_HEADER_SUFFIXES bullet FIND_LIBRARIES LinearMath-float64
                        DEFINITIONS BT_USE_DOUBLE_PRECISION REPRO_KEY bullet/double
                        BACKENDS orientcheck::backends::BulletBackend<double>)
# The adapter test is compiled once per precision (one file, two definitions) into one binary.
if(TARGET orientcheck_bullet_catalogues)
  foreach(library IN ITEMS orientcheck_bullet orientcheck_bullet_2)
    add_library(${library}_test_objects OBJECT tests/bullet_adapter_test.cpp)
    target_link_libraries(${library}_test_objects PRIVATE orientcheck::properties ${library} orientcheck_warnings GTest::gtest)
    orientcheck_test_optimization(${library}_test_objects)
  endforeach()
  add_executable(bullet_adapter_test $<TARGET_OBJECTS:orientcheck_bullet_test_objects>
                                     $<TARGET_OBJECTS:orientcheck_bullet_2_test_objects>)
  target_link_libraries(bullet_adapter_test PRIVATE orientcheck::properties orientcheck_bullet_2 GTest::gtest_main)
  orientcheck_gtest(bullet_adapter_test PROPERTIES LABELS conformance)
endif()
