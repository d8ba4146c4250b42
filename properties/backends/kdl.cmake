# orocos KDL 1.5 (liborocos-kdl-dev) as a backend, in double (backends/kdl.hpp). KDL's headers
# include Eigen's.
find_package(Eigen3 3.3 CONFIG QUIET)
orientcheck_add_backend(NAME kdl HEADER backends/kdl.hpp PACKAGE orocos_kdl 1.5 CONFIG TARGETS Eigen3::Eigen
                        FIND_HEADER kdl/frames.hpp FIND_LIBRARIES orocos-kdl
                        BACKENDS orientcheck::backends::KdlBackend TEST tests/kdl_adapter_test.cpp)
