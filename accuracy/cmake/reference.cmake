# The reference and certification part of the accuracy engine: header-only
# (include/orientcheck/accuracy/reference.hpp, certify.hpp and fast_angle.hpp); its test
# executables.
foreach(part IN ITEMS reference certify fast_angle)
  add_executable(accuracy_${part}_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/${part}_test.cpp)
  target_link_libraries(accuracy_${part}_test PRIVATE orientcheck::accuracy orientcheck_warnings GTest::gtest_main)
  orientcheck_gtest(accuracy_${part}_test PROPERTIES LABELS accuracy)
endforeach()
