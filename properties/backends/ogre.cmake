# OGRE 1.12 (libogre-1.12-dev: headers in /usr/include/OGRE, libOgreMain.so) as a backend: the
# adapter's unit tests and the catalogue instantiation (properties/backends/ogre.hpp). Included
# from properties/CMakeLists.txt. CTest label: conformance.
# Debian ships OGRE's CMake config (/usr/lib/x86_64-linux-gnu/OGRE/cmake/OGREConfig.cmake) with
# the imported target OgreMain (include directory /usr/include/OGRE, which the headers need:
# they include each other as "OgrePrerequisites.h" etc.). Only OgreMain is used.
find_package(OGRE 1.12 CONFIG REQUIRED)

# OGRE's headers are not written for our warning set: take OgreMain's include directory as a
# SYSTEM include (warnings from it are suppressed; our own code keeps -Werror).
add_library(orientcheck_ogre INTERFACE)
get_target_property(ORIENTCHECK_OGRE_INCLUDES OgreMain INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(orientcheck_ogre SYSTEM INTERFACE ${ORIENTCHECK_OGRE_INCLUDES})
target_link_libraries(orientcheck_ogre INTERFACE OgreMain)

add_executable(ogre_adapter_test tests/ogre_adapter_test.cpp)
target_link_libraries(ogre_adapter_test PRIVATE orientcheck::properties orientcheck_ogre orientcheck_warnings
                                                GTest::gtest_main)
orientcheck_gtest(ogre_adapter_test PROPERTIES LABELS conformance)

# Ogre::Real, Quaternion and Radian are float (OGRE_DOUBLE_PRECISION 0 in OgreBuildSettings.h).
add_library(orientcheck_ogre_catalogues STATIC src/catalogue_ogre_float.cpp)
target_link_libraries(orientcheck_ogre_catalogues PUBLIC orientcheck_properties PRIVATE orientcheck_ogre orientcheck_warnings)
