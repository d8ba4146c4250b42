// The whole catalogue for eigen in float (one translation unit per library and type: each takes
// minutes to compile, and separate files build in parallel).
#include "backends/eigen.hpp"
#include "orientcheck/eigen_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::eigen_catalogue_float() {
  return make_backend_catalogue<backends::Eigen3Backend<float>>();
}
