# assimp 5.2 (libassimp-dev) as a backend, in float and double (backends/assimp.hpp;
# aiQuaterniont<TReal> is a template).
orientcheck_add_backend(NAME assimp HEADER backends/assimp.hpp PACKAGE assimp 5.2 CONFIG TARGETS assimp::assimp
                        BACKENDS orientcheck::backends::AssimpBackend<float> orientcheck::backends::AssimpBackend<double>
                        TEST tests/assimp_adapter_test.cpp)
