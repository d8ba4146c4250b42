// The whole catalogue for orient's core in double, made like a third-party backend's (traced).
#include "backends/orient_core.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::orient_core_backend_double() {
  return make_backend_catalogue<backends::OrientCore<double>>();
}
