# cglm 0.8.8 (libcglm-dev, C, float only): the adapter's unit tests and the catalogue
# instantiation (properties/backends/cglm.hpp). Included from properties/CMakeLists.txt.
# CTest label: conformance.
# The adapter uses cglm's header-only inline API (cglm/cglm.h, CGLM_INLINE = static inline),
# never the compiled glmc_* functions of cglm/call.h, so libcglm is not linked; the inline
# functions need only libm (sinf, acosf, ...), which the C++ driver links anyway. Debian ships no
# CMake config for cglm (only cglm.pc), hence find_path on the install path.
find_path(ORIENTCHECK_CGLM_INCLUDE_DIR cglm/cglm.h PATHS /usr/include REQUIRED)

# cglm's headers are C and not written for our warning set: SYSTEM includes (warnings from them
# are suppressed; our own code keeps -Werror). For /usr/include the compiler treats them as
# system headers already and CMake drops the implicit directory from the command line.
add_library(orientcheck_cglm INTERFACE)
target_include_directories(orientcheck_cglm SYSTEM INTERFACE ${ORIENTCHECK_CGLM_INCLUDE_DIR})

add_executable(cglm_adapter_test tests/cglm_adapter_test.cpp)
target_link_libraries(cglm_adapter_test PRIVATE orientcheck::properties orientcheck_cglm orientcheck_warnings
                                                GTest::gtest_main)
orientcheck_gtest(cglm_adapter_test PROPERTIES LABELS conformance)

add_library(orientcheck_cglm_catalogues STATIC src/catalogue_cglm_float.cpp)
target_link_libraries(orientcheck_cglm_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_cglm orientcheck_warnings)
