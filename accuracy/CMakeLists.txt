# accuracy/ — the accuracy engine: interpolation methods measured against high-precision
# references (Boost.Multiprecision MPFR, MPFI for certified enclosures). CTest label: accuracy.
add_library(orientcheck_accuracy INTERFACE)
add_library(orientcheck::accuracy ALIAS orientcheck_accuracy)
target_include_directories(orientcheck_accuracy INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                       $<INSTALL_INTERFACE:include>)
target_link_libraries(orientcheck_accuracy INTERFACE orient::core orientcheck_methods orientcheck_multiprecision)

# Each part of the engine adds its own tests (and sources) in accuracy/cmake/<part>.cmake.
file(GLOB ORIENTCHECK_ACCURACY_PARTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake")
list(SORT ORIENTCHECK_ACCURACY_PARTS)
foreach(part IN LISTS ORIENTCHECK_ACCURACY_PARTS)
  include("${part}")
endforeach()
