// orientcheck/osg_catalogues.hpp — the catalogue instantiated for OpenSceneGraph 3.6
// (backends/osg.hpp), in double only: osg::Quat has no float variant
// (src/catalogue_osg_double.cpp).
#pragma once

#include "backend_catalogue.hpp"

namespace orientcheck {
BackendCatalogue osg_catalogue_double();
}  // namespace orientcheck
