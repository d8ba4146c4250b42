// The whole catalogue for orient's core in orientcheck::mpfr100.
#include "backends/orient_core.hpp"
#include "orientcheck/catalogue.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::orient_core_catalogue_mpfr100() {
  return catalogue<backends::OrientCore<orientcheck::mpfr100>>();
}
