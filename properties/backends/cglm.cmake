# cglm 0.8.8 (libcglm-dev, C, float only) as a backend (backends/cglm.hpp).
orientcheck_add_backend(NAME cglm HEADER backends/cglm.hpp FIND_HEADER cglm/cglm.h
                        BACKENDS orientcheck::backends::CglmBackend TEST tests/cglm_adapter_test.cpp)
