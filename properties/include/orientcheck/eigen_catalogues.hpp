// orientcheck/eigen_catalogues.hpp — the catalogue instantiated for Eigen 3.4
// (backends/eigen.hpp), in float and double, compiled once in src/catalogue_eigen.cpp.
#pragma once

#include "registry.hpp"

namespace orientcheck {
Registry eigen_catalogue_float();
Registry eigen_catalogue_double();
}  // namespace orientcheck
