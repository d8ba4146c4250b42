# The engine core: method registry and the rounding / approximation studies (accuracy/src/).
find_package(Threads REQUIRED)
add_library(orientcheck_accuracy_engine STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/methods.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/study.cpp)
target_link_libraries(orientcheck_accuracy_engine PUBLIC orientcheck::accuracy Threads::Threads PRIVATE orientcheck_warnings)

add_executable(accuracy_engine_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine_test.cpp)
target_link_libraries(accuracy_engine_test PRIVATE orientcheck_accuracy_engine orientcheck_warnings GTest::gtest_main)
gtest_discover_tests(accuracy_engine_test PROPERTIES LABELS accuracy)
