// The whole catalogue for eigen in double (one translation unit per library and type: each takes
// minutes to compile, and separate files build in parallel).
#include "backends/eigen.hpp"
#include "orientcheck/eigen_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::eigen_catalogue_double() {
  return make_backend_catalogue<backends::Eigen3Backend<double>>();
}
