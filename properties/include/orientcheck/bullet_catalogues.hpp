// orientcheck/bullet_catalogues.hpp — the catalogue instantiated for Bullet 3.24 LinearMath
// (backends/bullet.hpp) in the two precisions Debian ships: float (btScalar = float, Bullet's
// inline code only) and double (BT_USE_DOUBLE_PRECISION, libLinearMath-float64.so);
// src/catalogue_bullet_<type>.cpp. Both may be linked into one program: bullet.hpp gives the float
// translation unit's Bullet code internal linkage, so the two precisions' identically named
// classes cannot collide.
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue bullet_catalogue_float();
BackendCatalogue bullet_catalogue_double();
}  // namespace orientcheck
