// The whole catalogue for orient's core in orientcheck::mpfr100.
#include "backends/orient_core.hpp"
#include "orientcheck/erased_catalogue.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::orient_core_catalogue_mpfr100() {
  return erased_catalogue(erase_backend<backends::OrientCore<orientcheck::mpfr100>>());
}
