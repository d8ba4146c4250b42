// The whole catalogue for tf2 in double (tf2Scalar is double only), one translation unit.
#include "backends/tf2.hpp"
#include "orientcheck/instantiate_backend.hpp"
#include "orientcheck/tf2_catalogues.hpp"

orientcheck::BackendCatalogue orientcheck::tf2_catalogue_double() {
  return make_backend_catalogue<backends::Tf2Backend<double>>();
}
