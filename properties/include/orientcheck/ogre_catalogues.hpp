// orientcheck/ogre_catalogues.hpp — the catalogue instantiated for OGRE 1.12 (backends/ogre.hpp),
// in float only: Ogre::Real, Quaternion and Radian are float (src/catalogue_ogre_float.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue ogre_catalogue_float();
}  // namespace orientcheck
