// The whole catalogue for glm in double (one translation unit per library and type: each takes
// minutes to compile, and separate files build in parallel).
#include "backends/glm.hpp"
#include "orientcheck/glm_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::glm_catalogue_double() {
  return make_backend_catalogue<backends::GlmBackend<double>>();
}
