// Unit tests of the Eigen adapter (backends/eigen.hpp) on known rotations, in float and double.
// They prove the mapping of Eigen's conventions onto orient's (storage order, Hamilton product,
// active rotation, matrix layout, Euler meaning, slerp direction), so that a property failure
// against Eigen is Eigen's and not the adapter's. CTest label: conformance.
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
#include <orient/quat.hpp>

#include "adapter_test_support.hpp"
#include "backends/eigen.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;

template <class T>
class EigenAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(EigenAdapter, Scalars);

template <class T>
T tol() {
  return T(16) * std::numeric_limits<T>::epsilon();
}
template <class T>
T pi() {
  return T(3.14159265358979323846L);
}
template <class T>
Quat<T> about(Axis a, T angle) {
  const Vec3<T> axis{a == Axis::x ? T(1) : T(0), a == Axis::y ? T(1) : T(0), a == Axis::z ? T(1) : T(0)};
  return orient::quat_from_axis_angle(axis, angle);  // orient's (cos θ/2, sin θ/2 · axis)
}
template <class T>
void expect_quat(const Quat<T>& got, const Quat<T>& want) {
  EXPECT_NEAR(got.w, want.w, tol<T>());
  EXPECT_NEAR(got.x, want.x, tol<T>());
  EXPECT_NEAR(got.y, want.y, tol<T>());
  EXPECT_NEAR(got.z, want.z, tol<T>());
}
template <class T>
void expect_vec(const Vec3<T>& got, const Vec3<T>& want) {
  EXPECT_NEAR(got.x, want.x, tol<T>());
  EXPECT_NEAR(got.y, want.y, tol<T>());
  EXPECT_NEAR(got.z, want.z, tol<T>());
}
template <class T>
void expect_same_rotation(const Quat<T>& got, const Quat<T>& want) {
  EXPECT_LE(orient::angle_between(got, want), tol<T>()) << "got (" << got.w << ", " << got.x << ", " << got.y << ", "
                                                       << got.z << ")";
}

TYPED_TEST(EigenAdapter, VersionIs34) {
  using B = orientcheck::backends::Eigen3Backend<TypeParam>;
  EXPECT_EQ(B::version().substr(0, 4), "3.4.");
  EXPECT_EQ(B::name, "eigen");
}

TYPED_TEST(EigenAdapter, StorageOrderRoundTripsComponentByComponent) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  // Distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up would permute them.
  const Quat<T> q{T(1), T(2), T(3), T(4)};
  const Quat<T> c = B::conjugate(q);
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(-2));
  EXPECT_EQ(c.y, T(-3));
  EXPECT_EQ(c.z, T(-4));
  expect_quat(B::inverse(q), Quat<T>{T(1) / 30, T(-2) / 30, T(-3) / 30, T(-4) / 30});
  const Quat<T> n = B::normalize(q);
  EXPECT_NEAR(n.w, T(1) / std::sqrt(T(30)), tol<T>());
  EXPECT_NEAR(n.z, T(4) / std::sqrt(T(30)), tol<T>());
}

TYPED_TEST(EigenAdapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);                            // Hamilton: ij = k (JPL: −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
}

TYPED_TEST(EigenAdapter, MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z.
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

TYPED_TEST(EigenAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const Quat<T> q = B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2);
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  expect_vec(aa.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  // Of −q too (AngleAxis.h:181 flips the axis for w < 0): the same rotation.
  const orientcheck::AxisAngle<T> an = B::to_axis_angle(Quat<T>{-q.w, -q.x, -q.y, -q.z});
  expect_vec(an.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(an.angle, pi<T>() / 2, tol<T>());
}

TYPED_TEST(EigenAdapter, MatrixOfNinetyDegreesAboutX) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const Mat3<T> m = B::to_matrix(about(Axis::x, pi<T>() / 2));
  // Active, row-major: columns are the images of the axes; y ↦ z, z ↦ −y.
  const T want[3][3] = {{T(1), T(0), T(0)}, {T(0), T(0), T(-1)}, {T(0), T(1), T(0)}};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(m.m[r][c], want[r][c], tol<T>()) << r << "," << c;
  expect_same_rotation(B::from_matrix(m), about(Axis::x, pi<T>() / 2));
  // An asymmetric matrix: a transposition mix-up would give the inverse rotation.
  const Quat<T> q = orient::normalized(Quat<T>{T(0.9), T(0.1), T(-0.3), T(0.2)});
  expect_same_rotation(B::from_matrix(B::to_matrix(q)), q);
  expect_vec(B::matrix_apply(m, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  const Mat3<T> mz = B::to_matrix(about(Axis::z, pi<T>() / 2));
  expect_vec(B::matrix_apply(B::matrix_multiply(mz, m), Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(EigenAdapter, EulerAnglesAreIntrinsicInSequenceOrder) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 24u);  // 12 from Matrix3::eulerAngles, 12 from the unsupported module
  // A known product: intrinsic z-y-x with (0.3, 0.2, 0.1) is Rz(0.3)·Ry(0.2)·Rx(0.1).
  const EulerAngles<T> e{{T(0.3), T(0.2), T(0.1)}};
  const Quat<T> known = about(Axis::z, T(0.3)) * about(Axis::y, T(0.2)) * about(Axis::x, T(0.1));
  // Proper Euler z-x-z with (1.0, 0.5, −0.7): Rz(1.0)·Rx(0.5)·Rz(−0.7).
  const EulerAngles<T> p{{T(1.0), T(0.5), T(-0.7)}};
  const Quat<T> known_p = about(Axis::z, T(1.0)) * about(Axis::x, T(0.5)) * about(Axis::z, T(-0.7));
  int checked = 0;
  for (const auto& c : cs) {
    EXPECT_EQ(c.sequence.frame, orient::Frame::intrinsic);
    EXPECT_FALSE(c.canonical_ranges);
    const bool zyx = c.sequence == EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x);
    const bool zxz = c.sequence == EulerSequence::intrinsic(Axis::z, Axis::x, Axis::z);
    if (!zyx && !zxz) continue;
    const EulerAngles<T>& in = zyx ? e : p;
    const Quat<T>& want = zyx ? known : known_p;
    expect_same_rotation(c.to_quat(in), want);
    expect_same_rotation(c.to_quat(in), orient::quat_from_euler(c.sequence, in));
    const EulerAngles<T> got = c.from_quat(want);  // all angles inside both libraries' ranges
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], in[i], T(64) * std::numeric_limits<T>::epsilon()) << i;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // Every convention reproduces orient's rotation for the same angles.
  const EulerAngles<T> g{{T(0.4), T(-0.9), T(1.3)}};
  for (const auto& c : cs) expect_same_rotation(c.to_quat(g), orient::quat_from_euler(c.sequence, g));
}

TYPED_TEST(EigenAdapter, EulerAnglesFirstAngleRangeIsEigens) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  // Matrix3::eulerAngles returns the first angle in [0, π] (EulerAngles.h:31): for a negative
  // first angle it returns the twin triple (a0 + π, π − a1, a2 + π) of the same rotation.
  const auto cs = B::euler_conventions();
  const auto& c = cs.front();  // intrinsic x-y-z, Matrix3::eulerAngles(0, 1, 2)
  ASSERT_EQ(c.sequence, EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z));
  const EulerAngles<T> e{{T(-0.5), T(0.2), T(0.1)}};
  const EulerAngles<T> got = c.from_quat(c.to_quat(e));
  EXPECT_GE(got[0], T(0));
  expect_same_rotation(c.to_quat(got), c.to_quat(e));
}

TYPED_TEST(EigenAdapter, FromTwoVectorsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const Quat<T> q = B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)});
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});  // 90° about +z
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  // Not normalized inputs (Quaternion.h:641-642 normalizes them).
  const Quat<T> r = B::rotation_between(Vec3<T>{T(0), T(3), T(0)}, Vec3<T>{T(0), T(0), T(0.5)});
  expect_same_rotation(r, about(Axis::x, pi<T>() / 2));
}

TYPED_TEST(EigenAdapter, SlerpMidpointIsFortyFiveDegrees) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1u);
  const auto& s = ms.front();
  EXPECT_TRUE(s.traits.shortest_path);
  EXPECT_TRUE(s.traits.exact_slerp);
  const Quat<T> id{T(1), T(0), T(0), T(0)};
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_quat(s.fn(id, z90, T(0.5)), about(Axis::z, pi<T>() / 4));
  expect_quat(s.fn(id, z90, T(0)), id);  // t = 0 is the first argument
  expect_quat(s.fn(id, z90, T(1)), z90);
  expect_quat(s.fn(id, z90, T(0.25)), about(Axis::z, pi<T>() / 8));
  // Shortest path: toward −z90 it still turns +45° at the midpoint.
  expect_same_rotation(s.fn(id, Quat<T>{-z90.w, -z90.x, -z90.y, -z90.z}, T(0.5)), about(Axis::z, pi<T>() / 4));
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(EigenAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::Eigen3Backend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

// Each documented bad-input result (backend.hpp, DeclaredBadInput) quotes its header line and has a
// probe. Whether Eigen keeps it is the catalogue's law, not this test's.
TYPED_TEST(EigenAdapter, DeclaredBadInputIsQuotedAndProbed) {
  orientcheck::adapter_test::expect_declared_bad_input_well_formed<orientcheck::backends::Eigen3Backend<TypeParam>>();
}

TYPED_TEST(EigenAdapter, SandwichOfAnAsymmetricRotationIsOrients) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  const Quat<T> q = orient::normalized(Quat<T>{T(0.9), T(0.1), T(-0.3), T(0.2)});
  const Vec3<T> p{T(0.3), T(-1.2), T(2.0)};
  expect_vec(B::rotate_sandwich(q, p), orient::rotate(q, p));
  // 90° about z maps x to y (active, Hamilton; the JPL or passive sandwich gives −y).
  expect_vec(B::rotate_sandwich(about(Axis::z, pi<T>() / 2), Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  // A non-unit q: q (0, p) q⁻¹ is still the rotation of p (inverse() divides by the squared norm).
  const Quat<T> big{T(2) * q.w, T(2) * q.x, T(2) * q.y, T(2) * q.z};
  expect_vec(B::rotate_sandwich(big, Vec3<T>{T(1), T(0), T(0)}), orient::rotate(q, Vec3<T>{T(1), T(0), T(0)}));
}

TYPED_TEST(EigenAdapter, TransformsScaleAndRotateThenTranslateAndComposeRightFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::Eigen3Backend<T>;
  orientcheck::Transform<T> a;
  a.translation = Vec3<T>{T(1), T(2), T(3)};
  a.rotation = about(Axis::z, pi<T>() / 2);
  a.scale = T(2);
  // p ↦ s·rotate(r, p) + t: x ↦ 2y + t.
  expect_vec(B::transform_apply(a, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(1), T(4), T(3)});
  orientcheck::Transform<T> b;
  b.translation = Vec3<T>{T(0), T(0), T(1)};
  b.rotation = about(Axis::x, pi<T>() / 2);
  b.scale = T(0.5);
  // compose(a, b) applies b first: x ↦ (0.5, 0, 1) ↦ 2·(0, 0.5, 1) + (1, 2, 3) = (1, 3, 5).
  const orientcheck::Transform<T> ab = B::transform_compose(a, b);
  expect_vec(B::transform_apply(ab, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(1), T(3), T(5)});
  // Read back by computeRotationScaling: rotation r_a r_b, scale s_a s_b, translation s_a r_a t_b + t_a.
  expect_same_rotation(ab.rotation, a.rotation * b.rotation);
  EXPECT_NEAR(ab.scale, T(1), tol<T>());
  expect_vec(ab.translation, Vec3<T>{T(1), T(2), T(5)});
  // The inverse undoes a, and reads back as scale 1/2, rotation r_a⁻¹.
  const orientcheck::Transform<T> ai = B::transform_inverse(a);
  expect_vec(B::transform_apply(ai, Vec3<T>{T(1), T(4), T(3)}), Vec3<T>{T(1), T(0), T(0)});
  EXPECT_NEAR(ai.scale, T(0.5), tol<T>());
  expect_same_rotation(ai.rotation, orient::conjugate(a.rotation));
}

TYPED_TEST(EigenAdapter, ApiFunctionsAreWrappedOrGiveAReason) {
  orientcheck::adapter_test::expect_api_functions_consistent<orientcheck::backends::Eigen3Backend<TypeParam>>(
      {"rotate_sandwich"});  // Quaternion::operator* and inverse(), each listed under its own capability
}

}  // namespace
