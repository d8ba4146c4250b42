// Unit tests of the glm adapter (backends/glm.hpp) on known rotations, in float and double:
// they pin the conversions (argument order, Hamilton product, column-major matrices, Euler
// mapping) before the catalogue is run against glm. CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/glm.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;

template <class T>
class GlmAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(GlmAdapter, Scalars);

template <class T>
T tol() {
  return T(16) * std::numeric_limits<T>::epsilon();
}
template <class T>
T half_pi() {
  return T(1.57079632679489661923L);
}
template <class T>
Quat<T> about(const Vec3<T>& axis, T angle) {
  return orient::quat_from_axis_angle(axis, angle);
}
template <class T>
void expect_vec(const Vec3<T>& a, const Vec3<T>& b) {
  EXPECT_NEAR(a.x, b.x, tol<T>());
  EXPECT_NEAR(a.y, b.y, tol<T>());
  EXPECT_NEAR(a.z, b.z, tol<T>());
}
template <class T>
void expect_same_rotation(const Quat<T>& a, const Quat<T>& b) {
  EXPECT_LE(orient::angle_between(a, b), T(64) * std::numeric_limits<T>::epsilon());
}

TYPED_TEST(GlmAdapter, NinetyAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> q = about(Vec3<T>{0, 0, 1}, half_pi<T>());
  expect_vec(B::rotate(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B::rotate_sandwich(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  const auto aa = B::to_axis_angle(q);
  EXPECT_NEAR(aa.angle, half_pi<T>(), tol<T>());
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  expect_same_rotation(B::from_axis_angle(Vec3<T>{0, 0, 1}, half_pi<T>()), q);
  expect_same_rotation(B::from_rotation_vector(Vec3<T>{0, 0, half_pi<T>()}), q);
  expect_vec(B::to_rotation_vector(q), Vec3<T>{0, 0, half_pi<T>()});
}

TYPED_TEST(GlmAdapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  const Quat<T> k = B::multiply(i, j);
  EXPECT_EQ(k.w, T(0));
  EXPECT_EQ(k.x, T(0));
  EXPECT_EQ(k.y, T(0));
  EXPECT_EQ(k.z, T(1));  // JPL would give −k
  // multiply(a, b) applies b first: 90° about z then 90° about x maps x to z.
  const Quat<T> z90 = about(Vec3<T>{0, 0, 1}, half_pi<T>()), x90 = about(Vec3<T>{1, 0, 0}, half_pi<T>());
  expect_vec(B::rotate(B::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  const Quat<T> c = B::conjugate(Quat<T>{1, 2, 3, 4});
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(-2));
}

TYPED_TEST(GlmAdapter, MatrixOfNinetyAboutXIsOrientsRowMajorMatrix) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> q = about(Vec3<T>{1, 0, 0}, half_pi<T>());
  const Mat3<T> m = B::to_matrix(q);
  // R_x(90°) = [[1, 0, 0], [0, 0, −1], [0, 1, 0]] (rows): its column 1, the image of y, is z.
  const Mat3<T> want = Mat3<T>::from_rows({1, 0, 0}, {0, 0, -1}, {0, 1, 0});
  const Mat3<T> orient_m = orient::matrix_from_quat(q);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(m.m[r][c], want.m[r][c], tol<T>()) << r << "," << c;
      EXPECT_NEAR(m.m[r][c], orient_m.m[r][c], tol<T>()) << r << "," << c;
    }
  expect_same_rotation(B::from_matrix(want), q);
  expect_vec(B::matrix_apply(want, Vec3<T>{0, 1, 0}), Vec3<T>{0, 0, 1});
  const Mat3<T> mm = B::matrix_multiply(want, want);  // 180° about x
  EXPECT_NEAR(mm.m[1][1], T(-1), tol<T>());
  EXPECT_NEAR(mm.m[2][2], T(-1), tol<T>());
}

TYPED_TEST(GlmAdapter, EulerAnglesOfAKnownRotation) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  // glm::eulerAngles is extrinsic x-y-z with (pitch, yaw, roll): R = Rz(0.3)·Ry(0.2)·Rx(0.1).
  const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}};
  const Quat<T> q = about(Vec3<T>{0, 0, 1}, T(0.3)) * about(Vec3<T>{0, 1, 0}, T(0.2)) * about(Vec3<T>{1, 0, 0}, T(0.1));
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 13U);
  EXPECT_TRUE(cs[0].sequence == EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));
  const EulerAngles<T> got = cs[0].from_quat(q);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;
  expect_same_rotation(cs[0].to_quat(e), q);
  // gtx eulerAngleXYZ is intrinsic x-y-z: R = Rx(0.1)·Ry(0.2)·Rz(0.3).
  EXPECT_TRUE(cs[1].sequence == EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z));
  const Quat<T> qi = about(Vec3<T>{1, 0, 0}, T(0.1)) * about(Vec3<T>{0, 1, 0}, T(0.2)) * about(Vec3<T>{0, 0, 1}, T(0.3));
  expect_same_rotation(cs[1].to_quat(e), qi);
  const EulerAngles<T> gi = cs[1].from_quat(qi);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(gi[i], e[i], T(4) * tol<T>()) << i;
  // Every convention agrees with orient's for the same angles.
  for (const auto& c : cs) expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
}

TYPED_TEST(GlmAdapter, RotationFromXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> q = B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0});
  expect_same_rotation(q, about(Vec3<T>{0, 0, 1}, half_pi<T>()));
  // Non-unit inputs: the adapter normalizes them (glm::rotation assumes unit vectors).
  expect_same_rotation(B::rotation_between(Vec3<T>{3, 0, 0}, Vec3<T>{0, 5, 0}), q);
}

TYPED_TEST(GlmAdapter, SlerpMidpointIsFortyFiveDegrees) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> id = Quat<T>::identity(), z90 = about(Vec3<T>{0, 0, 1}, half_pi<T>());
  const Quat<T> z45 = about(Vec3<T>{0, 0, 1}, half_pi<T>() / T(2));
  for (const auto& m : B::interpolators()) {
    const Quat<T> mid = m.fn(id, z90, T(0.5));
    if (m.traits.normalizes) {
      expect_same_rotation(mid, z45);
    } else {  // lerp: (id + z90)/2, the direction of z45
      expect_same_rotation(orient::normalized(mid), z45);
    }
  }
  // glm::slerp takes the short way, glm::mix the given way.
  const auto ms = B::interpolators();
  const Quat<T> neg = -z90;
  expect_same_rotation(ms[0].fn(id, neg, T(0.5)), z45);
  EXPECT_GT(orient::angle_between(ms[1].fn(id, neg, T(0.5)), z45), T(1));
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(GlmAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::GlmBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

}  // namespace
