// orientcheck/cglm_catalogues.hpp — the catalogue instantiated for cglm 0.8.8
// (backends/cglm.hpp), in float only: cglm has no other scalar type (src/catalogue_cglm_float.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue cglm_catalogue_float();
}  // namespace orientcheck
