// orientcheck/eigen_catalogues.hpp — the catalogue instantiated for Eigen 3.4
// (backends/eigen.hpp), in float and double (src/catalogue_eigen_<type>.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue eigen_catalogue_float();
BackendCatalogue eigen_catalogue_double();
}  // namespace orientcheck
