// The whole catalogue for orocos KDL in double, the only scalar type KDL has (one translation
// unit per library and type: each takes minutes to compile).
#include "backends/kdl.hpp"
#include "orientcheck/instantiate_backend.hpp"
#include "orientcheck/kdl_catalogues.hpp"

orientcheck::BackendCatalogue orientcheck::kdl_catalogue_double() {
  return make_backend_catalogue<backends::KdlBackend>();
}
