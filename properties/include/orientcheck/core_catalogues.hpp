// orientcheck/core_catalogues.hpp — the catalogue instantiated for orient's core, one function
// per scalar type, each compiled in its own file in src/ (so the instantiations compile in
// parallel, once, and are shared by the tests and the tools).
#pragma once

#include "registry.hpp"

namespace orientcheck {
Registry orient_core_catalogue_float();
Registry orient_core_catalogue_double();
Registry orient_core_catalogue_long_double();
Registry orient_core_catalogue_mpfr100();
}  // namespace orientcheck
