# ODE 0.16 (libode-dev) as a backend, in double (backends/ode.hpp): Debian's libode is built with
# dDOUBLE (ode.pc's precision variable), the only precision the adapter wraps.
find_package(PkgConfig QUIET)
set(ORIENTCHECK_ODE_DOUBLE FALSE)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(ORIENTCHECK_ODE_PC QUIET ode>=0.16)
  if(ORIENTCHECK_ODE_PC_FOUND)
    pkg_get_variable(ORIENTCHECK_ODE_PRECISION ode precision)
    if(ORIENTCHECK_ODE_PRECISION STREQUAL "dDOUBLE")
      set(ORIENTCHECK_ODE_DOUBLE TRUE)
    endif()
  endif()
endif()
orientcheck_add_backend(NAME ode HEADER backends/ode.hpp FOUND ${ORIENTCHECK_ODE_DOUBLE} MISSING "ode >= 0.16 built with dDOUBLE (pkg-config ode)"
                        FIND_HEADER ode/rotation.h FIND_LIBRARIES ode
                        BACKENDS orientcheck::backends::OdeBackend TEST tests/ode_adapter_test.cpp)
