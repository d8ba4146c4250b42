# Irrlicht 1.8 (libirrlicht-dev) as a backend, in float (backends/irrlicht.hpp): core::quaternion
# and core::matrix4 are header code (f32); nothing is linked.
orientcheck_add_backend(NAME irrlicht HEADER backends/irrlicht.hpp FIND_HEADER irrlicht/quaternion.h
                        BACKENDS orientcheck::backends::IrrlichtBackend<float> TEST tests/irrlicht_adapter_test.cpp)
