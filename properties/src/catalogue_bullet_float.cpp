// The whole catalogue for Bullet in float (btScalar = float: this file is compiled WITHOUT
// BT_USE_DOUBLE_PRECISION; Bullet's inline LinearMath code is isolated in an unnamed namespace by
// backends/bullet.hpp, so it coexists with the double catalogue in one program).
#include "backends/bullet.hpp"
#include "orientcheck/bullet_catalogues.hpp"
#include "orientcheck/instantiate_backend.hpp"

static_assert(sizeof(btScalar) == sizeof(float), "the float Bullet catalogue needs btScalar = float");

orientcheck::BackendCatalogue orientcheck::bullet_catalogue_float() {
  return make_backend_catalogue<backends::BulletBackend<float>>();
}
