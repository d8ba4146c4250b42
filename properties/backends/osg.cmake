# OpenSceneGraph 3.6.5 (libopenscenegraph-dev: headers in /usr/include/osg, libosg.so) as a
# backend, in double (backends/osg.hpp).
orientcheck_add_backend(NAME osg HEADER backends/osg.hpp FIND_HEADER osg/Quat FIND_LIBRARIES osg
                        BACKENDS orientcheck::backends::OsgBackend<double> TEST tests/osg_adapter_test.cpp)
