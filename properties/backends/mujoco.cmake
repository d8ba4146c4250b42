# MuJoCo 2.2 (libmujoco-dev) as a backend, in double (mjtNum; backends/mujoco.hpp). The package is
# found for its version only: Debian's mujoco::mujoco target lists /usr/include/libqhull_r/, which
# is not installed, so the header and library are found by path.
orientcheck_add_backend(NAME mujoco HEADER backends/mujoco.hpp PACKAGE mujoco 2.2 CONFIG
                        FIND_HEADER mujoco/mujoco.h FIND_LIBRARIES mujoco
                        BACKENDS orientcheck::backends::MujocoBackend<double> TEST tests/mujoco_adapter_test.cpp)
