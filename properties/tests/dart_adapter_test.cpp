// Unit tests of the DART adapter (backends/dart.hpp) on known rotations, in double (DART's only
// scalar type). They pin the mapping of DART's conventions onto orient's — Eigen::Quaterniond's
// (w, x, y, z) constructor, Hamilton's product behind rotatePoint, active rotation of column
// vectors, the (row, column) Matrix3d, the rotation-vector maps, the meaning of each of the 12
// eulerABCToMatrix and 7 matrixToEulerABC functions — so that a property failure against DART is
// DART's and not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <type_traits>

#include <orient/euler.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/dart.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class DartAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // every DART rotation function takes Eigen::...d types
TYPED_TEST_SUITE(DartAdapter, Scalars);

template <class T>
using B = orientcheck::backends::DartBackend<T>;

TYPED_TEST(DartAdapter, VersionIs612) {
  EXPECT_EQ(B<TypeParam>::version().substr(0, 5), "6.12.");
  EXPECT_EQ(B<TypeParam>::name, "dart");
  static_assert(std::is_same_v<typename B<TypeParam>::scalar, TypeParam>);
}

TYPED_TEST(DartAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_vec(B<T>::rotate(z90, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});  // active: passive would give −y
  expect_vec(B<T>::rotate(z90, Vec3<T>{0, 1, 0}), Vec3<T>{-1, 0, 0});
}

TYPED_TEST(DartAdapter, RotatePointIsHamiltonWithRealPartFirst) {
  using T = TypeParam;
  // Four distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up permutes them into another
  // rotation, and a JPL product rotates by the transposed matrix.
  const Quat<T> q = asymmetric<T>();
  const Vec3<T> p{T(0.3), T(-1.2), T(0.7)};
  expect_vec(B<T>::rotate(q, p), orient::matrix_from_quat(q) * p);
  // Composition in orient's order: rotating by x90·z90 (z90 first) maps x to z.
  const Quat<T> x90 = about(Axis::x, pi<T>() / 2), z90 = about(Axis::z, pi<T>() / 2);
  expect_vec(B<T>::rotate(x90 * z90, Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  // rotatePoint is q·(0, p)·q⁻¹ with Eigen's true inverse: a scaled q rotates as q does.
  expect_vec(B<T>::rotate(Quat<T>{T(2) * q.w, T(2) * q.x, T(2) * q.y, T(2) * q.z}, p), B<T>::rotate(q, p));
}

TYPED_TEST(DartAdapter, RotationVectorMaps) {
  using T = TypeParam;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_same_rotation(B<T>::from_rotation_vector(Vec3<T>{0, 0, pi<T>() / 2}), z90);
  expect_vec(B<T>::to_rotation_vector(z90), Vec3<T>{0, 0, pi<T>() / 2});
  // expToQuat returns the (cos θ/2, sin θ/2 · axis) representative: w > 0 for θ < π.
  expect_quat(B<T>::from_rotation_vector(Vec3<T>{0, 0, pi<T>() / 2}), z90);
  // quatToExp of −q is the same rotation vector (angle in [0, π], orient's branch).
  expect_vec(B<T>::to_rotation_vector(Quat<T>(-z90)), Vec3<T>{0, 0, pi<T>() / 2});
  // Round trip of an asymmetric rotation, and agreement with orient's rotation vector.
  const Quat<T> q = asymmetric<T>();
  expect_vec(B<T>::to_rotation_vector(q), orient::rotation_vector_from_quat(q));
  expect_same_rotation(B<T>::from_rotation_vector(B<T>::to_rotation_vector(q)), q);
}

// Each of the 12 conventions is orient's intrinsic a-b-c with the angles in order, identified on
// two triples: the explicit product R_a(θ0)·R_b(θ1)·R_c(θ2) of orient quaternions, and orient's
// quat_from_euler. A reversed angle order, an extrinsic reading or a transposed matrix gives
// another rotation for these distinct angles.
TYPED_TEST(DartAdapter, EachEulerConventionIsIntrinsicInSequenceOrder) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  ASSERT_EQ(cs.size(), 12U);
  const std::set<std::string> with_inverse{"intrinsic xyx", "intrinsic xyz", "intrinsic xzy", "intrinsic yxz",
                                           "intrinsic yzx", "intrinsic zxy", "intrinsic zyx"};
  std::set<std::string> seen;
  for (const auto& c : cs) {
    const std::string n(orient::name(c.sequence));
    SCOPED_TRACE(n);
    EXPECT_TRUE(seen.insert(n).second) << "listed twice";
    EXPECT_TRUE(c.sequence.frame == orient::Frame::intrinsic);
    for (const EulerAngles<T>& e : {EulerAngles<T>{{T(0.1), T(0.2), T(0.3)}}, EulerAngles<T>{{T(-2.5), T(1.1), T(0.7)}}}) {
      const Quat<T> want = about(c.sequence.first, e[0]) * about(c.sequence.second, e[1]) * about(c.sequence.third, e[2]);
      expect_same_rotation(c.to_quat(e), want);
      expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
    }
    EXPECT_EQ(static_cast<bool>(c.from_quat), with_inverse.count(n) == 1U);
    if (c.from_quat) {
      // matrixToEuler returns the angles in the same order (inside orient's ranges here).
      const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}};
      const EulerAngles<T> got = c.from_quat(orient::quat_from_euler(c.sequence, e));
      for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;  // 4×16 ε: acos/asin of a rounded entry
      const Quat<T> q = asymmetric<T>();
      expect_same_rotation(c.to_quat(c.from_quat(q)), q);
      // A scaled quaternion is the same rotation: the adapter hands DART the rotation matrix of
      // q/|q| (Eigen's toRotationMatrix() alone would scale it).
      const EulerAngles<T> a = c.from_quat(q), a2 = c.from_quat(Quat<T>{T(1.5) * q.w, T(1.5) * q.x, T(1.5) * q.y, T(1.5) * q.z});
      for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a2[i], a[i], T(4) * tol<T>()) << i;  // 4×16 ε: normalization rounding through acos/asin/atan2
    }
  }
}

// A known value of the most used pair, written out: DART's eulerXYZToMatrix((0.1, 0.2, 0.3)) is
// Rx(0.1)·Ry(0.2)·Rz(0.3), whose entries (0, 2) and (1, 2) are sin(0.2) and −cos(0.2)·sin(0.1).
TYPED_TEST(DartAdapter, EulerXYZKnownMatrixEntry) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  ASSERT_TRUE(cs[1].sequence == EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z));
  const Mat3<T> m = orient::matrix_from_quat(cs[1].to_quat(EulerAngles<T>{{T(0.1), T(0.2), T(0.3)}}));
  EXPECT_NEAR(m.m[0][2], std::sin(T(0.2)), tol<T>());
  EXPECT_NEAR(m.m[1][2], -std::cos(T(0.2)) * std::sin(T(0.1)), tol<T>());
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent).
TYPED_TEST(DartAdapter, ApiFunctionsAreWrappedOrExplained) {
  EXPECT_GE(B<TypeParam>::api_functions().size(), 40U);
  expect_api_functions_consistent<B<TypeParam>>();
}

TYPED_TEST(DartAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  expect_declared_conventions_well_formed(B<TypeParam>::declared_conventions());
  expect_declared_bad_input_well_formed<B<TypeParam>>();
}

}  // namespace
