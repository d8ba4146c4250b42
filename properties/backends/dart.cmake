# DART 6.12 (libdart-dev) as a backend, in double (backends/dart.hpp): dart::math's Euler, exp/log
# map and quaternion functions, on Eigen's double types.
orientcheck_add_backend(NAME dart HEADER backends/dart.hpp PACKAGE DART 6.12 CONFIG COMPONENTS dart TARGETS dart
                        BACKENDS orientcheck::backends::DartBackend<double> TEST tests/dart_adapter_test.cpp)
