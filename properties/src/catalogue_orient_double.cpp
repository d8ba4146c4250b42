// The whole catalogue for orient's core in double.
#include "backends/orient_core.hpp"
#include "orientcheck/catalogue.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::orient_core_catalogue_double() {
  return catalogue<backends::OrientCore<double>>();
}
