// The whole catalogue for Bullet in double (btScalar = double: this file is compiled WITH
// BT_USE_DOUBLE_PRECISION and linked with libLinearMath-float64.so, backends/bullet.cmake).
#include "backends/bullet.hpp"
#include "orientcheck/bullet_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

static_assert(sizeof(btScalar) == sizeof(double), "the double Bullet catalogue needs BT_USE_DOUBLE_PRECISION");

orientcheck::BackendCatalogue orientcheck::bullet_catalogue_double() {
  return make_backend_catalogue<backends::BulletBackend<double>>();
}
