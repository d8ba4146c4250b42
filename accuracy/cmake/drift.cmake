# The drift study (accuracy/include/orientcheck/accuracy/drift.hpp): header-only, so only its
# test executable is built here. CTest label: accuracy.
add_executable(accuracy_drift_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/drift_test.cpp)
target_link_libraries(accuracy_drift_test PRIVATE
  orientcheck::accuracy orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(accuracy_drift_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)
