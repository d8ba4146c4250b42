// orientcheck/assimp_catalogues.hpp — the catalogue instantiated for assimp 5.2
// (backends/assimp.hpp), in float and double (aiQuaterniont<TReal> is a template;
// src/catalogue_assimp_<type>.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue assimp_catalogue_float();
BackendCatalogue assimp_catalogue_double();
}  // namespace orientcheck
