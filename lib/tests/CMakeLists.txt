# Unit tests of the orientation core: one executable per header (same stem), each typed over
# float, double, long double and a 100-bit MPFR scalar. CTest label: core.
set(ORIENT_CORE_TESTS
  scalar vec3 quat mat3 quat_matrix axis_angle nearest_rotation euler two_vectors transform
  interpolate fast_slerp polyslerp)
foreach(stem IN LISTS ORIENT_CORE_TESTS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${stem}_test.cpp")
    add_executable(core_${stem}_test ${stem}_test.cpp)
    target_link_libraries(core_${stem}_test PRIVATE
      orient::core orientcheck_multiprecision orientcheck_warnings GTest::gtest GTest::gtest_main)
    orientcheck_gtest(core_${stem}_test PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
