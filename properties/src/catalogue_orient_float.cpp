// The whole catalogue for orient's core in float, made like a third-party backend's (traced).
#include "backends/orient_core.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::orient_core_backend_float() {
  return make_backend_catalogue<backends::OrientCore<float>>();
}
