# Eigen 3.4 (libeigen3-dev) as a backend, in float and double (backends/eigen.hpp).
orientcheck_add_backend(NAME eigen HEADER backends/eigen.hpp PACKAGE Eigen3 3.3 CONFIG TARGETS Eigen3::Eigen
                        BACKENDS orientcheck::backends::Eigen3Backend<float> orientcheck::backends::Eigen3Backend<double>
                        TEST tests/eigen_adapter_test.cpp)
