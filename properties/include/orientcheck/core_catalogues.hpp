// orientcheck/core_catalogues.hpp — the catalogue instantiated for orient's core, one function
// per scalar type, each compiled in its own file in src/ (so the instantiations compile in
// parallel, once, and are shared by the tests and the tools).
//
// In float and double, the precisions the conformance command and the gate run, the core is a
// BackendCatalogue made like every third-party backend's (make_backend_catalogue: traced, with
// its library functions, its documented bad-input results and the bad-input survey), so that
// orient's own failures are reported with the same evidence as a library's.
#pragma once

#include "backend_catalogue.hpp"
#include "registry.hpp"

namespace orientcheck {
BackendCatalogue orient_core_backend_float();
BackendCatalogue orient_core_backend_double();
inline Registry orient_core_catalogue_float() { return orient_core_backend_float().make(); }
inline Registry orient_core_catalogue_double() { return orient_core_backend_double().make(); }
Registry orient_core_catalogue_long_double();  // not in a build with ORIENTCHECK_LONG_DOUBLE_CATALOGUE=OFF
Registry orient_core_catalogue_mpfr100();
}  // namespace orientcheck
