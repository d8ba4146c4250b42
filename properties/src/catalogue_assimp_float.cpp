// The whole catalogue for assimp in float (one translation unit per library and type: each takes
// minutes to compile, and separate files build in parallel).
#include "backends/assimp.hpp"
#include "orientcheck/assimp_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::assimp_catalogue_float() {
  return make_backend_catalogue<backends::AssimpBackend<float>>();
}
