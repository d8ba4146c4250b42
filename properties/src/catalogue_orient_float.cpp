// The whole catalogue for orient's core in float.
#include "backends/orient_core.hpp"
#include "orientcheck/catalogue.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::orient_core_catalogue_float() {
  return catalogue<backends::OrientCore<float>>();
}
