// orientcheck/glm_catalogues.hpp — the catalogue instantiated for glm (backends/glm.hpp), in
// the two scalar types glm supports (its quaternion functions static_assert is_iec559);
// src/catalogue_glm_<type>.cpp.
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue glm_catalogue_float();
BackendCatalogue glm_catalogue_double();
}  // namespace orientcheck
