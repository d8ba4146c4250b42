# glm 0.9.9.8 (libglm-dev, header-only) as a backend, in float and double (backends/glm.hpp).
orientcheck_add_backend(NAME glm HEADER backends/glm.hpp PACKAGE glm CONFIG TARGETS glm::glm
                        BACKENDS orientcheck::backends::GlmBackend<float> orientcheck::backends::GlmBackend<double>
                        TEST tests/glm_adapter_test.cpp)
