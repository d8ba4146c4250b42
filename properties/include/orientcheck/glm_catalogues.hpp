// orientcheck/glm_catalogues.hpp — the catalogue instantiated for glm (backends/glm.hpp), in
// the two scalar types glm supports (its quaternion functions static_assert is_iec559).
#pragma once

#include "registry.hpp"

namespace orientcheck {
Registry glm_catalogue_float();
Registry glm_catalogue_double();
}  // namespace orientcheck
