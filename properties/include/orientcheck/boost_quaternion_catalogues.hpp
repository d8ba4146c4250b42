// orientcheck/boost_quaternion_catalogues.hpp — the catalogue instantiated for Boost.Math's
// quaternion (backends/boost_quaternion.hpp), in float and double
// (src/catalogue_boost_quaternion_<type>.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue boost_quaternion_catalogue_float();
BackendCatalogue boost_quaternion_catalogue_double();
}  // namespace orientcheck
