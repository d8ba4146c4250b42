// Unit tests of the glm adapter (backends/glm.hpp) on known rotations, in float and double:
// they pin the conversions (argument order, Hamilton product, column-major matrices, Euler
// mapping) before the catalogue is run against glm. CTest label: conformance.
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
  ASSERT_EQ(cs.size(), 14U);  // eulerAngles, the 12 gtx eulerAngleABC, yawPitchRoll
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

TYPED_TEST(GlmAdapter, YawPitchRollIsIntrinsicYXZInArgumentOrder) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 14U);
  const auto& c = cs.back();
  EXPECT_TRUE(c.sequence == EulerSequence::intrinsic(Axis::y, Axis::x, Axis::z));
  EXPECT_FALSE(static_cast<bool>(c.from_quat));
  // yawPitchRoll(0.4, -0.9, 1.3) = Ry(0.4)·Rx(-0.9)·Rz(1.3): yaw about y first in the product.
  const EulerAngles<T> e{{T(0.4), T(-0.9), T(1.3)}};
  const Quat<T> want =
      about(Vec3<T>{0, 1, 0}, T(0.4)) * about(Vec3<T>{1, 0, 0}, T(-0.9)) * about(Vec3<T>{0, 0, 1}, T(1.3));
  expect_same_rotation(c.to_quat(e), want);
  // The same rotation as eulerAngleYXZ with the same angles (cs[2]): two formulas, one convention.
  EXPECT_TRUE(cs[2].sequence == EulerSequence::intrinsic(Axis::y, Axis::x, Axis::z));
  expect_same_rotation(c.to_quat(e), cs[2].to_quat(e));
  // 90° of pitch alone is a quarter turn about x: y ↦ z.
  expect_vec(B::rotate(c.to_quat(EulerAngles<T>{{T(0), half_pi<T>(), T(0)}}), Vec3<T>{0, 1, 0}), Vec3<T>{0, 0, 1});
}

TYPED_TEST(GlmAdapter, NewInterpolatorsEndpointsAndPath) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> id = Quat<T>::identity(), z90 = about(Vec3<T>{0, 0, 1}, half_pi<T>());
  const Quat<T> z45 = about(Vec3<T>{0, 0, 1}, half_pi<T>() / T(2));
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 7U);
  for (std::size_t i = 3; i < ms.size(); ++i) {
    const auto& m = ms[i];
    SCOPED_TRACE(m.name);
    expect_same_rotation(m.fn(id, z90, T(0)), id);  // t = 0 is the first argument
    expect_same_rotation(m.fn(id, z90, T(1)), z90);
    expect_same_rotation(m.fn(id, z90, T(0.5)), z45);
    // Toward −z90 (p·q < 0): the short way (45° about +z) only if the method flips the sign.
    const Quat<T> mid = m.fn(id, -z90, T(0.5));
    if (m.traits.shortest_path) {
      expect_same_rotation(mid, z45);
    } else {
      EXPECT_GT(orient::angle_between(mid, z45), T(1)) << "the long way: 135° about −z";
    }
  }
  EXPECT_EQ(ms[3].name, "slerp_spin0");
  EXPECT_TRUE(ms[3].traits.shortest_path);
  EXPECT_EQ(ms[4].name, "shortMix");
  EXPECT_TRUE(ms[4].traits.shortest_path);
  EXPECT_EQ(ms[5].name, "fastMix");
  EXPECT_FALSE(ms[5].traits.shortest_path);
  EXPECT_TRUE(ms[5].traits.linear_blend);
  EXPECT_EQ(ms[6].name, "squad_endpoint_controls");
  EXPECT_FALSE(ms[6].traits.shortest_path);
  // fastMix at t = 1/4 is nlerp, not slerp: normalize(3/4 id + 1/4 z90), angle 2·atan2(s/4, 3/4 + c/4).
  const T c = std::cos(half_pi<T>() / T(2)), s = std::sin(half_pi<T>() / T(2));
  const Quat<T> nl = orient::normalized(Quat<T>{T(0.75) + T(0.25) * c, T(0), T(0), T(0.25) * s});
  expect_same_rotation(ms[5].fn(id, z90, T(0.25)), nl);
}

TYPED_TEST(GlmAdapter, MatrixInterpolationStartsAtTheFirstMatrixAndTurnsAboutTheRelativeAxis) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Quat<T> a = about(Vec3<T>{0, 0, 1}, T(0.3)), b = about(Vec3<T>{0, 0, 1}, T(1.1));
  const Mat3<T> ma = orient::matrix_from_quat(a), mb = orient::matrix_from_quat(b);
  orientcheck::adapter_test::expect_matrix(B::interpolate_matrices(ma, mb, T(0)), ma);
  // The midpoint turns about +z from a toward b (interpolate(m1, m2, δ) starts at m1; the axis of
  // m2·m1ᵀ is +z). Its angle is not pinned here: glm's axisAngle sets the angle to π/4 whenever
  // angleCos − 1 < 0.01 (gtx/matrix_interpolation.inl), i.e. always — a library defect for the
  // catalogue's interpolate_matrices laws to report, not a mapping of the adapter.
  const Quat<T> mid = orient::quat_from_matrix(B::interpolate_matrices(ma, mb, T(0.5)));
  const orient::AxisAngle<T> aa = orient::axis_angle_from_quat(mid);
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  EXPECT_GT(aa.angle, T(0.3));
  EXPECT_LT(aa.angle, T(1.1));
}

TYPED_TEST(GlmAdapter, TransformsScaleAndRotateThenTranslateAndComposeRightFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  orientcheck::Transform<T> a;
  a.translation = Vec3<T>{1, 2, 3};
  a.rotation = about(Vec3<T>{0, 0, 1}, half_pi<T>());
  a.scale = T(2);
  // p ↦ s·rotate(r, p) + t: x ↦ 2y + t.
  expect_vec(B::transform_apply(a, Vec3<T>{1, 0, 0}), Vec3<T>{1, 4, 3});
  orientcheck::Transform<T> b;
  b.translation = Vec3<T>{0, 0, 1};
  b.rotation = about(Vec3<T>{1, 0, 0}, half_pi<T>());
  b.scale = T(0.5);
  // compose(a, b) applies b first: x ↦ (0.5, 0, 1) ↦ 2·(0, 0.5, 1) + (1, 2, 3) = (1, 3, 5).
  const orientcheck::Transform<T> ab = B::transform_compose(a, b);
  expect_vec(B::transform_apply(ab, Vec3<T>{1, 0, 0}), Vec3<T>{1, 3, 5});
  // Read back by glm::decompose: rotation r_a r_b, scale s_a s_b, translation s_a r_a t_b + t_a.
  expect_same_rotation(ab.rotation, a.rotation * b.rotation);
  EXPECT_NEAR(ab.scale, T(1), tol<T>());
  expect_vec(ab.translation, Vec3<T>{1, 2, 5});
  // An asymmetric rotation survives the mat4 round trip (a transposition would invert it).
  orientcheck::Transform<T> c;
  c.rotation = orient::normalized(Quat<T>{T(0.9), T(0.1), T(-0.3), T(0.2)});
  expect_same_rotation(B::transform_compose(c, orientcheck::Transform<T>{}).rotation, c.rotation);
  const orientcheck::Transform<T> ai = B::transform_inverse(a);
  expect_vec(B::transform_apply(ai, Vec3<T>{1, 4, 3}), Vec3<T>{1, 0, 0});
  EXPECT_NEAR(ai.scale, T(0.5), tol<T>());
  expect_same_rotation(ai.rotation, orient::conjugate(a.rotation));
}

TYPED_TEST(GlmAdapter, ApiFunctionsAreWrappedOrGiveAReason) {
  orientcheck::adapter_test::expect_api_functions_consistent<orientcheck::backends::GlmBackend<TypeParam>>(
      {"rotate_sandwich"});  // operator*(qua, qua) and inverse(qua), each listed under its own capability
}

TYPED_TEST(GlmAdapter, MatrixLerpIsElementwiseFromTheFirstMatrix) {
  using T = TypeParam;
  using B = orientcheck::backends::GlmBackend<T>;
  const Mat3<T> ma = orient::matrix_from_quat(orient::normalized(Quat<T>{T(0.9), T(0.1), T(-0.3), T(0.2)}));
  const Mat3<T> mb = orient::matrix_from_quat(about(Vec3<T>{0, 0, 1}, half_pi<T>()));
  orientcheck::adapter_test::expect_matrix(B::lerp_matrices(ma, mb, T(0)), ma);
  orientcheck::adapter_test::expect_matrix(B::lerp_matrices(ma, mb, T(1)), mb);
  // t = 1/4: 3/4 of a plus 1/4 of b entry by entry (row-major orient and column-major glm kept apart).
  Mat3<T> want;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) want.m[r][c] = T(0.75) * ma.m[r][c] + T(0.25) * mb.m[r][c];
  orientcheck::adapter_test::expect_matrix(B::lerp_matrices(ma, mb, T(0.25)), want);
}

}  // namespace
