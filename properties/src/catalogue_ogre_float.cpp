// The whole catalogue for OGRE in float, its only precision (one translation unit per library
// and type: each takes minutes to compile).
#include "backends/ogre.hpp"
#include "orientcheck/instantiate_backend.hpp"
#include "orientcheck/ogre_catalogues.hpp"

orientcheck::BackendCatalogue orientcheck::ogre_catalogue_float() {
  return make_backend_catalogue<backends::OgreBackend<float>>();
}
