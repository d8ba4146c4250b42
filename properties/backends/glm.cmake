# glm 0.9.9.8 (header-only) as a backend: the adapter's unit tests and the catalogue
# instantiations. Included from properties/CMakeLists.txt. CTest label: conformance.
find_package(glm CONFIG REQUIRED)

# glm's headers are not written for our warning set: take them as SYSTEM includes (warnings
# from them are suppressed; our own code keeps -Werror).
add_library(orientcheck_glm INTERFACE)
get_target_property(ORIENTCHECK_GLM_INCLUDES glm::glm INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(orientcheck_glm SYSTEM INTERFACE ${ORIENTCHECK_GLM_INCLUDES})
target_link_libraries(orientcheck_glm INTERFACE glm::glm)

add_executable(glm_adapter_test tests/glm_adapter_test.cpp)
target_link_libraries(glm_adapter_test PRIVATE orientcheck::properties orientcheck_glm orientcheck_warnings
                                               GTest::gtest_main)
orientcheck_gtest(glm_adapter_test PROPERTIES LABELS conformance)

add_library(orientcheck_glm_catalogues STATIC src/catalogue_glm_float.cpp src/catalogue_glm_double.cpp)
target_link_libraries(orientcheck_glm_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_glm orientcheck_warnings)
