# OMPL 1.5 (libompl-dev) as a backend, in double (backends/ompl.hpp). OMPL's headers include Eigen's.
find_package(Eigen3 3.3 CONFIG QUIET)
orientcheck_add_backend(NAME ompl HEADER backends/ompl.hpp PACKAGE ompl 1.5 CONFIG TARGETS Eigen3::Eigen
                        FIND_HEADER ompl/base/spaces/SO3StateSpace.h FIND_HEADER_SUFFIXES ompl-1.5 FIND_LIBRARIES ompl
                        BACKENDS orientcheck::backends::OmplBackend<double> TEST tests/ompl_adapter_test.cpp)
