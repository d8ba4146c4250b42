# The engine core: method registry and the rounding / approximation studies (accuracy/src/).
find_package(Threads REQUIRED)

# The working precision of the references (precision.hpp): decimal digits, >= 34 (113 bits).
set(ORIENTCHECK_REFERENCE_DIGITS 40 CACHE STRING "Decimal digits of the MPFR/MPFI references (>= 34; 40 = 134 bits)")
if(NOT ORIENTCHECK_REFERENCE_DIGITS MATCHES "^[0-9]+$" OR ORIENTCHECK_REFERENCE_DIGITS LESS 34)
  message(FATAL_ERROR "ORIENTCHECK_REFERENCE_DIGITS must be an integer >= 34 (binary128's 113 bits), got '${ORIENTCHECK_REFERENCE_DIGITS}'")
endif()
target_compile_definitions(orientcheck_accuracy INTERFACE ORIENTCHECK_REFERENCE_DIGITS=${ORIENTCHECK_REFERENCE_DIGITS})

# The "float+fma" twins (src/fma_twins.hpp says why they are a shared library of their own, with
# hidden visibility): lib/'s methods compiled once more with FMA contraction. x86-64 only (-mfma);
# on other targets the twins are not built and "float+fma" is not offered.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_library(orientcheck_fma_twins SHARED ${CMAKE_CURRENT_SOURCE_DIR}/src/fma_methods.cpp)
  # -O2 whatever the build's own level: GCC contracts a*b+c into an FMA only when it optimizes, so
  # at -O0 (the sanitizer build of CI) the "contracted" twins would be the plain methods again.
  target_compile_options(orientcheck_fma_twins PRIVATE -O2 -mfma -ffp-contract=fast)
  set_target_properties(orientcheck_fma_twins PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                                         LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  target_link_libraries(orientcheck_fma_twins PRIVATE orient::core orientcheck_methods orientcheck_warnings)
  set(ORIENTCHECK_FMA_TWINS orientcheck_fma_twins)
  set(ORIENTCHECK_FMA_FLAGS "-mfma -ffp-contract=fast")
else()
  set(ORIENTCHECK_FMA_TWINS "")
endif()

add_library(orientcheck_accuracy_engine STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/methods.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sampling.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/rounding_study.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/search_study.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/approximation_study.cpp)
target_link_libraries(orientcheck_accuracy_engine PUBLIC orientcheck::accuracy Threads::Threads PRIVATE ${ORIENTCHECK_FMA_TWINS} orientcheck_warnings)
# The exact-scalar printer (hex floats) is the property catalogue's, header-only
# (properties/include/orientcheck/show.hpp: std and orient only): one printer for every part.
target_include_directories(orientcheck_accuracy_engine PRIVATE ${PROJECT_SOURCE_DIR}/properties/include)
if(ORIENTCHECK_FMA_TWINS)
  target_compile_definitions(orientcheck_accuracy_engine PRIVATE ORIENTCHECK_HAVE_FMA_TWINS=1
                                                                 "ORIENTCHECK_FMA_FLAGS=\"${ORIENTCHECK_FMA_FLAGS}\"")
endif()

add_executable(accuracy_engine_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine_test.cpp)
target_link_libraries(accuracy_engine_test PRIVATE orientcheck_accuracy_engine orientcheck_warnings GTest::gtest_main)
orientcheck_gtest(accuracy_engine_test PROPERTIES LABELS accuracy)
