# Unit test of the method catalogue (methods/include/orientcheck/methods/catalogue.hpp): its
# entries are complete and their traits are what the methods do. CTest label: core.
add_executable(methods_catalogue_test catalogue_test.cpp)
target_link_libraries(methods_catalogue_test PRIVATE orientcheck_methods orientcheck_warnings GTest::gtest GTest::gtest_main)
orientcheck_gtest(methods_catalogue_test PROPERTIES LABELS core)
