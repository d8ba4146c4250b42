// The whole catalogue for glm in float (one translation unit per library and type: each takes
// minutes to compile, and separate files build in parallel).
#include "backends/glm.hpp"
#include "orientcheck/glm_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::glm_catalogue_float() {
  return make_backend_catalogue<backends::GlmBackend<float>>();
}
