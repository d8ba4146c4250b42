# Simbody 3.7 (libsimbody-dev) as a backend, in float and double (backends/simbody.hpp):
# SimTK::Rotation_ and SimTK::Quaternion_ of libSimTKcommon.
orientcheck_add_backend(NAME simbody HEADER backends/simbody.hpp PACKAGE Simbody 3.7 CONFIG TARGETS SimTKcommon
                        BACKENDS orientcheck::backends::SimbodyBackend<float> orientcheck::backends::SimbodyBackend<double>
                        TEST tests/simbody_adapter_test.cpp)
