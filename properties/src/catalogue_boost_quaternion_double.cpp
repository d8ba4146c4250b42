// The whole catalogue for Boost.Math's quaternion in double (one translation unit per library and
// type: each takes minutes to compile, and separate files build in parallel).
#include "backends/boost_quaternion.hpp"
#include "orientcheck/boost_quaternion_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

orientcheck::BackendCatalogue orientcheck::boost_quaternion_catalogue_double() {
  return make_backend_catalogue<backends::BoostQuaternionBackend<double>>();
}
