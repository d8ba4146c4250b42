# accuracy/cmake/fit.cmake — part "fit": the minimax fits (include/orientcheck/accuracy/fit.hpp),
# the tool orientcheck-fit that runs them and writes lib/include/orient/polyslerp_coefficients.hpp,
# the tests of the fits (label accuracy), and the core test of the generated method
# orient::slerp_polyslerp (lib/tests/polyslerp_test.cpp, label core), which lib/tests/CMakeLists.txt
# registers; the fallback below only serves a build without the core tests.

add_executable(orientcheck-fit ${CMAKE_CURRENT_SOURCE_DIR}/src/fit_tool.cpp)
find_package(nlohmann_json CONFIG REQUIRED)
target_link_libraries(orientcheck-fit PRIVATE orientcheck::accuracy nlohmann_json::nlohmann_json orientcheck_warnings)

add_executable(accuracy_fit_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/fit_test.cpp)
target_link_libraries(accuracy_fit_test PRIVATE orientcheck::accuracy orientcheck_warnings GTest::gtest GTest::gtest_main)
orientcheck_gtest(accuracy_fit_test PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)

# Guarded: if lib/tests/CMakeLists.txt ever lists polyslerp itself, its target wins.
if(NOT TARGET core_polyslerp_test)
  add_executable(core_polyslerp_test ${PROJECT_SOURCE_DIR}/lib/tests/polyslerp_test.cpp)
  target_link_libraries(core_polyslerp_test PRIVATE
    orient::core orientcheck_multiprecision orientcheck_warnings GTest::gtest GTest::gtest_main)
  orientcheck_gtest(core_polyslerp_test PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
endif()
