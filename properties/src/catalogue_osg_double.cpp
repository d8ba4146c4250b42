// The whole catalogue for OpenSceneGraph in double, its only quaternion type (one translation
// unit per library and type: each takes minutes to compile).
#include "backends/osg.hpp"
#include "orientcheck/instantiate_backend.hpp"
#include "orientcheck/osg_catalogues.hpp"

orientcheck::BackendCatalogue orientcheck::osg_catalogue_double() {
  return make_backend_catalogue<backends::OsgBackend<double>>();
}
