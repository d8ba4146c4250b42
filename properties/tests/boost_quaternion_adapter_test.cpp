// Unit tests of the Boost.Math quaternion adapter (backends/boost_quaternion.hpp) on known
// rotations, in float and double. They prove the mapping of Boost's conventions onto orient's —
// (a, b, c, d) = (w, x, y, z), the Hamilton product, the right division a/b = a·b⁻¹ behind the
// inverse and the sandwich, abs (not the squared "Cayley" norm) behind normalize, exp(0, r/2)
// as the rotation of a rotation vector — so that a property failure against Boost is Boost's
// and not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/quat.hpp>

#include "adapter_test_support.hpp"
#include "backends/boost_quaternion.hpp"

namespace {

using orient::Axis;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class BoostQuaternionAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BoostQuaternionAdapter, Scalars);

TYPED_TEST(BoostQuaternionAdapter, VersionIs174) {
  using B = orientcheck::backends::BoostQuaternionBackend<TypeParam>;
  EXPECT_EQ(B::version(), "1.74.0");
  EXPECT_EQ(B::name, "boost_quaternion");
}

TYPED_TEST(BoostQuaternionAdapter, ComponentOrderIsRealPartFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  // Distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up would permute them.
  const Quat<T> q{T(1), T(2), T(3), T(4)};
  const Quat<T> c = B::conjugate(q);
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(-2));
  EXPECT_EQ(c.y, T(-3));
  EXPECT_EQ(c.z, T(-4));
  // 1/q = conj(q)/|q|² with |q|² = 30: the real part stays the real part.
  expect_quat(B::inverse(q), Quat<T>{T(1) / T(30), T(-2) / T(30), T(-3) / T(30), T(-4) / T(30)});
  // normalize divides by abs (|q| = √30), not by norm (Boost's Cayley norm |q|² = 30).
  const Quat<T> n = B::normalize(q);
  const T s = std::sqrt(T(30));
  expect_quat(n, Quat<T>{T(1) / s, T(2) / s, T(3) / s, T(4) / s});
  expect_quat(B::normalize(Quat<T>{T(0), T(3), T(0), T(4)}), Quat<T>{T(0), T(0.6), T(0), T(0.8)});
}

TYPED_TEST(BoostQuaternionAdapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);  // Hamilton: ij = k (JPL: −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
  expect_quat(B::multiply(i, B::multiply(j, k)), Quat<T>{T(-1), T(0), T(0), T(0)});  // ijk = −1
  // The full product on asymmetric operands equals orient's.
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_quat(B::multiply(a, b), a * b);
}

TYPED_TEST(BoostQuaternionAdapter, MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z (rotated by Boost's own sandwich).
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate_sandwich(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate_sandwich(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  expect_vec(B::rotate_sandwich(both, p), B::rotate_sandwich(rz, B::rotate_sandwich(rx, p)));
}

TYPED_TEST(BoostQuaternionAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate_sandwich(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate_sandwich(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  // −q rotates the same way (q·p·q⁻¹ is even in q).
  expect_vec(B::rotate_sandwich(Quat<T>(-q), Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  // The sandwich divides by q (a true inverse), so a non-unit q rotates by normalize(q).
  expect_vec(B::rotate_sandwich(T(3) * q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(BoostQuaternionAdapter, SandwichOfAnAsymmetricRotationIsOrients) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> q = asymmetric<T>();
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  // The inverse rotation (a conjugation mix-up, q⁻¹·p·q) would fail here.
  expect_vec(B::rotate_sandwich(q, p), orient::rotate(q, p));
}

TYPED_TEST(BoostQuaternionAdapter, RotationVectorByExp) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_quat(B::from_rotation_vector(Vec3<T>{T(0), T(0), pi<T>() / 2}), z90);
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(2)});
  expect_quat(B::from_rotation_vector(T(2.5) * axis), orient::quat_from_axis_angle(axis, T(2.5)));
  // exp(0) is the identity, and a tiny rotation vector keeps its relative accuracy
  // (sinc_pi's Taylor branch): (1, r/2) to the last bit.
  expect_quat(B::from_rotation_vector(Vec3<T>{T(0), T(0), T(0)}), Quat<T>::identity());
  const T tiny = T(1e-30);
  const Quat<T> t = B::from_rotation_vector(Vec3<T>{T(0), tiny, T(0)});
  EXPECT_EQ(t.w, T(1));
  EXPECT_NEAR(t.y / (tiny / T(2)), T(1), tol<T>());
  EXPECT_EQ(t.x, T(0));
  EXPECT_EQ(t.z, T(0));
}

TYPED_TEST(BoostQuaternionAdapter, InverseIsAnInverse) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> q{T(0.5), T(-1.5), T(2), T(0.25)};
  expect_quat(B::multiply(q, B::inverse(q)), Quat<T>::identity());
  expect_quat(B::multiply(B::inverse(q), q), Quat<T>::identity());
  const Quat<T> u = asymmetric<T>();
  expect_quat(B::inverse(u), B::conjugate(u));
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(BoostQuaternionAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::BoostQuaternionBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

TYPED_TEST(BoostQuaternionAdapter, ApiFunctionsAreWrappedOrGiveAReason) {
  expect_api_functions_consistent<orientcheck::backends::BoostQuaternionBackend<TypeParam>>();
}

}  // namespace
