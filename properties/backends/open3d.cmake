# Open3D 0.16 (libopen3d-dev) as a backend, in double (backends/open3d.hpp): the rotation helpers
# of geometry::Geometry3D and the registration's rotation estimate. GLOBAL (CMake >= 3.24): the
# imported Open3D::Open3D is linked from other directories (cli/, accuracy/), where its link
# options must still evaluate. No version is requested: Open3D's version file accepts only an
# exact match.
orientcheck_add_backend(NAME open3d HEADER backends/open3d.hpp PACKAGE Open3D CONFIG GLOBAL TARGETS Open3D::Open3D
                        BACKENDS orientcheck::backends::Open3dBackend<double> TEST tests/open3d_adapter_test.cpp)
