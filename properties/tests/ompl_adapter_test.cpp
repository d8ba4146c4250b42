// Unit tests of the OMPL adapter (backends/ompl.hpp) on known rotations, in double (the only
// scalar type of ompl::base::SO3StateSpace). They pin what the adapter relies on — the storage
// (x, y, z, w) behind the named members, setAxisAngle's (cos θ/2, sin θ/2 · r̂) in radians,
// enforceBounds as normalization, the metric acos|p·q| (half of orient's angle_between),
// SO3StateSpace::interpolate as short-arc slerp — so that a property failure against OMPL is
// OMPL's and not the adapter's. OMPL has no quaternion product, vector rotation or matrix, so
// Hamilton vs JPL, product order and matrix layout have nothing to be pinned on (see the header
// comment of backends/ompl.hpp). CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include <ompl/base/spaces/SO3StateSpace.h>

#include <orient/axis_angle.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>

#include "adapter_test_support.hpp"
#include "backends/ompl.hpp"

namespace {

using orient::Axis;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class OmplAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // SO3StateSpace::StateType holds double x, y, z, w
TYPED_TEST_SUITE(OmplAdapter, Scalars);

template <class T>
using B = orientcheck::backends::OmplBackend<T>;
using OmplQuat = ompl::base::SO3StateSpace::StateType;

/// An SO3StateSpace state holding q (State is not copyable: filled in place).
template <class T>
void set_ompl(OmplQuat& s, const Quat<T>& q) {
  s.x = q.x;
  s.y = q.y;
  s.z = q.z;
  s.w = q.w;
}

TYPED_TEST(OmplAdapter, VersionIs15) {
  EXPECT_EQ(B<TypeParam>::version().substr(0, 4), "1.5.");
  EXPECT_EQ(B<TypeParam>::name, "ompl");
  static_assert(std::is_same_v<typename B<TypeParam>::scalar, double>);
}

TYPED_TEST(OmplAdapter, StorageOrderIsXYZWAndIdentityIsWOne) {
  // getValueAddressAtIndex(i) is x, y, z, w for i = 0..3: real part last in memory. The adapter
  // uses the named members; a (w, x, y, z) reading of the storage would swap w and x.
  const ompl::base::SO3StateSpace space;
  OmplQuat s;
  EXPECT_EQ(space.getValueAddressAtIndex(&s, 0), &s.x);
  EXPECT_EQ(space.getValueAddressAtIndex(&s, 1), &s.y);
  EXPECT_EQ(space.getValueAddressAtIndex(&s, 2), &s.z);
  EXPECT_EQ(space.getValueAddressAtIndex(&s, 3), &s.w);
  s.setIdentity();
  EXPECT_EQ(s.w, 1.0);
  EXPECT_EQ(s.x, 0.0);
  EXPECT_EQ(s.y, 0.0);
  EXPECT_EQ(s.z, 0.0);
}

TYPED_TEST(OmplAdapter, SetAxisAngleIsHalfAngleInRadians) {
  using T = TypeParam;
  // 90° about z: (cos 45°, 0, 0, sin 45°), w read from .w.
  const Quat<T> z90 = B<T>::from_axis_angle(Vec3<T>{0, 0, 1}, pi<T>() / T(2));
  expect_quat(z90, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});
  // An asymmetric axis and angle: exactly orient's (cos θ/2, sin θ/2 · r̂), component by
  // component (a permuted or sign-flipped mapping would differ by O(1)).
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(0.3), T(-0.5), T(0.8)});
  expect_quat(B<T>::from_axis_angle(axis, T(1.1)), orient::quat_from_axis_angle(axis, T(1.1)));
  // OMPL divides the axis by its norm itself: a non-unit axis gives the same quaternion.
  const Vec3<T> long_axis{T(0.6), T(-1.0), T(1.6)};
  expect_quat(B<T>::from_axis_angle(long_axis, T(1.1)), orient::quat_from_axis_angle(axis, T(1.1)));
}

TYPED_TEST(OmplAdapter, EnforceBoundsNormalizes) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  expect_quat(B<T>::normalize(q * T(3)), q);
  expect_quat(B<T>::normalize(q * T(0.5)), q);
  expect_quat(B<T>::normalize(q), q);
  // The sign is kept: enforceBounds scales, it does not canonicalize.
  expect_quat(B<T>::normalize(-q * T(2)), -q);
}

// Observed behaviour the conformance report relies on (a finding of OMPL, not a convention of
// the adapter): a quaternion of norm below 1e-3 is replaced by the identity, not scaled to unit.
TYPED_TEST(OmplAdapter, EnforceBoundsTurnsASmallQuaternionIntoTheIdentity) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  expect_quat(B<T>::normalize(q * T(2e-3)), q);  // above the threshold: normalized
  expect_quat(B<T>::normalize(q * T(5e-4)), Quat<T>::identity());
}

TYPED_TEST(OmplAdapter, DistanceIsHalfOfOrientsAngleBetween) {
  using T = TypeParam;
  // Not wrapped (backend.hpp has no distance capability): pinned here for the report.
  // SO3StateSpace::distance is acos|p·q|, the angle on S³ with the sign ignored: π/4 for a
  // rotation by π/2, at most getMaximumExtent() = π/2.
  const ompl::base::SO3StateSpace space;
  const Quat<T> z90 = about(Axis::z, pi<T>() / T(2));
  OmplQuat id, a, na;
  set_ompl(id, Quat<T>::identity());
  set_ompl(a, z90);
  set_ompl(na, Quat<T>(-z90));
  EXPECT_NEAR(space.distance(&id, &a), pi<T>() / T(4), tol<T>());
  EXPECT_NEAR(space.distance(&id, &na), pi<T>() / T(4), tol<T>());
  EXPECT_NEAR(space.getMaximumExtent(), pi<T>() / T(2), tol<T>());
  const Quat<T> p = asymmetric<T>(), q = about(Axis::x, T(0.7)) * about(Axis::y, T(-2.1));
  OmplQuat sp, sq;
  set_ompl(sp, p);
  set_ompl(sq, q);
  EXPECT_NEAR(space.distance(&sp, &sq), orient::angle_between(p, q) / T(2), tol<T>());
}

TYPED_TEST(OmplAdapter, SlerpAtZeroHalfAndOne) {
  using T = TypeParam;
  const auto ms = B<T>::interpolators();
  ASSERT_EQ(ms.size(), 1U);
  const auto& m = ms[0];
  EXPECT_EQ(m.name, "slerp");
  EXPECT_TRUE(m.traits.exact_slerp && m.traits.shortest_path && m.traits.normalizes);
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / T(2));
  expect_quat(m.fn(id, z90, T(0)), id);
  expect_quat(m.fn(id, z90, T(0.5)), about(Axis::z, pi<T>() / T(4)));
  expect_quat(m.fn(id, z90, T(1)), z90);
  // An asymmetric pair at t = 1/4: orient's slerp, component by component.
  const Quat<T> p = asymmetric<T>(), q = about(Axis::x, T(0.7)) * about(Axis::y, T(1.3));
  expect_quat(m.fn(p, q, T(0.25)), orient::slerp(p, q, T(0.25), orient::Path::shortest));
}

TYPED_TEST(OmplAdapter, SlerpTakesTheShortArc) {
  using T = TypeParam;
  const auto m = B<T>::interpolators()[0];
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / T(2));
  // Toward −Rz(90°) (p·q < 0): the midpoint is +Rz(45°), continuous with p, and t = 1 gives
  // −(−Rz(90°)); the long way would pass through Rz(−135°).
  expect_quat(m.fn(id, -z90, T(0.5)), about(Axis::z, pi<T>() / T(4)));
  expect_quat(m.fn(id, -z90, T(1)), z90);
}

// Observed behaviour the conformance report relies on (a finding of OMPL): for rotations closer
// than 2·acos(1 − 1e-9) ≈ 8.94e-5 rad the distance is 0 and interpolate returns `from` for every
// t, so at t = 1 it misses q by the whole angle.
TYPED_TEST(OmplAdapter, SlerpOfCloseRotationsStaysAtTheStart) {
  using T = TypeParam;
  const auto m = B<T>::interpolators()[0];
  const Quat<T> id = Quat<T>::identity();
  const Quat<T> far = about(Axis::z, T(9e-5)), near = about(Axis::z, T(8e-5));
  expect_quat(m.fn(id, far, T(1)), far);  // above the threshold: reaches q
  expect_quat(m.fn(id, near, T(1)), id);  // below it: stays at p
}

TYPED_TEST(OmplAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  expect_declared_conventions_well_formed(B<TypeParam>::declared_conventions());
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent).
TYPED_TEST(OmplAdapter, ApiFunctionsAreWrappedOrExplained) {
  expect_api_functions_consistent<B<TypeParam>>();
}

}  // namespace
