# Boost.Math's quaternion (Boost 1.74, libboost-dev, header-only) as a backend, in float and
# double (backends/boost_quaternion.hpp).
orientcheck_add_backend(NAME boost_quaternion HEADER backends/boost_quaternion.hpp PACKAGE Boost 1.74 TARGETS Boost::headers
                        BACKENDS orientcheck::backends::BoostQuaternionBackend<float>
                                 orientcheck::backends::BoostQuaternionBackend<double>
                        TEST tests/boost_quaternion_adapter_test.cpp)
