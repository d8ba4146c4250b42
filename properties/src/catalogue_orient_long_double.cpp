// The whole catalogue for orient's core in long double.
#include "backends/orient_core.hpp"
#include "orientcheck/erased_catalogue.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::orient_core_catalogue_long_double() {
  return erased_catalogue(erase_backend<backends::OrientCore<long double>>());
}
