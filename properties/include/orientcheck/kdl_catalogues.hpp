// orientcheck/kdl_catalogues.hpp — the catalogue instantiated for orocos KDL 1.5
// (backends/kdl.hpp), in double, KDL's only scalar type (src/catalogue_kdl_double.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue kdl_catalogue_double();
}  // namespace orientcheck
