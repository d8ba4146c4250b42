// The whole catalogue for glm in float and double.
#include "backends/glm.hpp"
#include "orientcheck/catalogue.hpp"
#include "orientcheck/glm_catalogues.hpp"
#include "orientcheck/scalars.hpp"

orientcheck::Registry orientcheck::glm_catalogue_float() { return catalogue<backends::GlmBackend<float>>(); }
orientcheck::Registry orientcheck::glm_catalogue_double() { return catalogue<backends::GlmBackend<double>>(); }
