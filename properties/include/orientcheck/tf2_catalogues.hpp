// orientcheck/tf2_catalogues.hpp — the catalogue instantiated for ROS tf2 0.7.6 LinearMath
// (backends/tf2.hpp), in its only scalar type, double (tf2Scalar); src/catalogue_tf2_double.cpp.
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue tf2_catalogue_double();
}  // namespace orientcheck
