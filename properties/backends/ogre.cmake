# OGRE 1.12 (libogre-1.12-dev: headers in /usr/include/OGRE, libOgreMain.so) as a backend, in
# float (backends/ogre.hpp).
orientcheck_add_backend(NAME ogre HEADER backends/ogre.hpp PACKAGE OGRE 1.12 CONFIG TARGETS OgreMain
                        BACKENDS orientcheck::backends::OgreBackend<float> TEST tests/ogre_adapter_test.cpp)
