# FindMPFR: GMP, MPFR and MPFI, which Debian ships without CMake configs.
# Defines the imported targets MPFR::gmp, MPFR::mpfr and MPFR::mpfi.
find_path(MPFR_INCLUDE_DIR mpfr.h)
find_path(MPFI_INCLUDE_DIR mpfi.h)
find_path(GMP_INCLUDE_DIR gmp.h)
find_library(MPFR_LIBRARY mpfr)
find_library(MPFI_LIBRARY mpfi)
find_library(GMP_LIBRARY gmp)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MPFR
  REQUIRED_VARS MPFR_LIBRARY MPFR_INCLUDE_DIR MPFI_LIBRARY MPFI_INCLUDE_DIR GMP_LIBRARY GMP_INCLUDE_DIR)
if(MPFR_FOUND)
  foreach(lib gmp mpfr mpfi)
    string(TOUPPER ${lib} LIB)
    if(NOT TARGET MPFR::${lib})
      add_library(MPFR::${lib} UNKNOWN IMPORTED)
      set_target_properties(MPFR::${lib} PROPERTIES
        IMPORTED_LOCATION "${${LIB}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${${LIB}_INCLUDE_DIR}")
    endif()
  endforeach()
  set_property(TARGET MPFR::mpfr APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPFR::gmp)
  set_property(TARGET MPFR::mpfi APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPFR::mpfr)
endif()
mark_as_advanced(MPFR_INCLUDE_DIR MPFI_INCLUDE_DIR GMP_INCLUDE_DIR MPFR_LIBRARY MPFI_LIBRARY GMP_LIBRARY)
