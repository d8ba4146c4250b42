// The whole catalogue for cglm in float, cglm's only scalar type (one translation unit per
// library and type: each takes minutes to compile).
#include "backends/cglm.hpp"
#include "orientcheck/cglm_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::cglm_catalogue_float() {
  return make_backend_catalogue<backends::CglmBackend>();
}
