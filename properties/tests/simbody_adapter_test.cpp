// Unit tests of the Simbody adapter (backends/simbody.hpp) on known rotations, in float and double
// (the two precisions of SimTK::Rotation_<P> / Quaternion_<P> in libSimTKcommon). They pin the
// mapping of Simbody's conventions onto orient's — [w x y z] storage, canonical w >= 0 results,
// (row, column) active matrices, the matrix product order, the signed angle of
// convertQuaternionToAngleAxis, Body/Space rotation sequences as intrinsic/extrinsic for all 24
// Euler conventions — so that a property failure against Simbody is Simbody's and not the
// adapter's. Tolerances are adapter_test_support.hpp's 16 ε unless said. CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/simbody.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class SimbodyAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SimbodyAdapter, Scalars);

template <class T>
using B = orientcheck::backends::SimbodyBackend<T>;

TYPED_TEST(SimbodyAdapter, VersionAndScalar) {
  using T = TypeParam;
  static_assert(std::is_same_v<typename B<T>::scalar, T>);
  EXPECT_EQ(B<T>::name, "simbody");
  EXPECT_EQ(B<T>::version().substr(0, 4), "3.7.");
}

TYPED_TEST(SimbodyAdapter, StorageIsWFirst) {
  using T = TypeParam;
  // Four distinct components: reading [w x y z] as (x, y, z, w) would give another matrix.
  const Quat<T> q = asymmetric<T>();
  expect_matrix(B<T>::to_matrix(q), orient::matrix_from_quat(q));
  // 90° about z is (cos 45°, 0, 0, sin 45°) and maps x to y.
  expect_vec(B<T>::rotate(about<T>(Axis::z, pi<T>() / 2), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  // from_matrix reads back the same components (w > 0 here, Simbody's canonical representative is q).
  expect_quat(B<T>::from_matrix(orient::matrix_from_quat(q)), q);
}

TYPED_TEST(SimbodyAdapter, FromMatrixIsCanonical) {
  using T = TypeParam;
  // convertRotationToQuaternion returns the representative with w >= 0 (Rotation.h:807-808):
  // the matrix of −q gives q back, not −q.
  const Quat<T> q = asymmetric<T>();
  expect_quat(B<T>::from_matrix(orient::matrix_from_quat(Quat<T>{-q.w, -q.x, -q.y, -q.z})), q);
  const Quat<T> got = B<T>::from_matrix(orient::matrix_from_quat(Quat<T>{T(-0.5), T(0.5), T(0.5), T(0.5)}));
  expect_quat(got, Quat<T>{T(0.5), T(-0.5), T(-0.5), T(-0.5)});
}

TYPED_TEST(SimbodyAdapter, MatricesAreRowColumnAndActive) {
  using T = TypeParam;
  // R_z(90°) = [[0, −1, 0], [1, 0, 0], [0, 0, 1]] (rows): column 0, the image of x, is y.
  const Mat3<T> want = Mat3<T>::from_rows({0, -1, 0}, {1, 0, 0}, {0, 0, 1});
  expect_matrix(B<T>::to_matrix(about<T>(Axis::z, pi<T>() / 2)), want);
  expect_same_rotation(B<T>::from_matrix(want), about<T>(Axis::z, pi<T>() / 2));
  expect_vec(B<T>::matrix_apply(want, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  // An asymmetric matrix tells a transposition (the inverse rotation) apart.
  const Mat3<T> m = orient::matrix_from_quat(asymmetric<T>());
  const Vec3<T> p{T(0.3), T(-1.2), T(2.0)};
  expect_vec(B<T>::matrix_apply(m, p), m * p);
  expect_vec(B<T>::rotate(asymmetric<T>(), p), orient::rotate(asymmetric<T>(), p));
  // matrix_multiply(a, b) = a·b: applies b first (90° about z, then 90° about x, maps x to z).
  const Mat3<T> x90 = orient::matrix_from_quat(about<T>(Axis::x, pi<T>() / 2));
  expect_matrix(B<T>::matrix_multiply(x90, want), x90 * want);
  expect_vec(B<T>::matrix_apply(B<T>::matrix_multiply(x90, want), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  expect_matrix(B<T>::matrix_multiply(m, x90), m * x90);
}

TYPED_TEST(SimbodyAdapter, NormalizeAsDocumented) {
  using T = TypeParam;
  expect_quat(B<T>::normalize(Quat<T>{0, 3, 0, 4}), Quat<T>{0, T(0.6), 0, T(0.8)});
  // Quaternion.h:127: exactly zero becomes [1 0 0 0]; :128-129: 0 < |q| < epsilon becomes NaN.
  const Quat<T> z = B<T>::normalize(Quat<T>{0, 0, 0, 0});
  EXPECT_EQ(z.w, T(1));
  EXPECT_EQ(z.x, T(0));
  const T tiny = std::numeric_limits<T>::epsilon() / T(4);
  EXPECT_TRUE(std::isnan(B<T>::normalize(Quat<T>{tiny, 0, 0, 0}).w));
  // The input reaches Simbody unnormalized (the adapter uses Quaternion_(Vec4, bool)): to_matrix of
  // 2·q is not the matrix of q — Simbody's formula assumes a unit quaternion.
  const Quat<T> q2{T(2) * asymmetric<T>().w, T(2) * asymmetric<T>().x, T(2) * asymmetric<T>().y,
                   T(2) * asymmetric<T>().z};
  EXPECT_GT(std::abs(B<T>::to_matrix(q2).m[0][0] - orient::matrix_from_quat(asymmetric<T>()).m[0][0]), T(0.1));
}

TYPED_TEST(SimbodyAdapter, AxisAngle) {
  using T = TypeParam;
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(0.5)});
  const T angle = T(1.1);
  const Quat<T> want = orient::quat_from_axis_angle(axis, angle);
  // [a vx vy vz]: angle first (an axis-first reading would give another rotation).
  expect_quat(B<T>::from_axis_angle(axis, angle), want);
  expect_quat(B<T>::from_axis_angle(Vec3<T>{0, 0, 1}, pi<T>() / 2), about<T>(Axis::z, pi<T>() / 2));
  const auto aa = B<T>::to_axis_angle(want);
  EXPECT_NEAR(aa.angle, angle, tol<T>());
  expect_vec(aa.axis, axis);
  // Canonical form (Quaternion.h:111): 3.5 rad about z comes back as the w >= 0 representative.
  const Quat<T> big = B<T>::from_axis_angle(Vec3<T>{0, 0, 1}, T(3.5));
  EXPECT_GE(big.w, T(0));
  expect_same_rotation(big, about<T>(Axis::z, T(3.5)));
  // Signed angle in (−π, π] (Quaternion.h:114-115): a quaternion with w < 0 gives a negative angle
  // about the axis of its vector part: (−0.5, 0.5, 0.5, 0.5) is −120° about (1, 1, 1)/√3.
  const auto neg = B<T>::to_axis_angle(Quat<T>{T(-0.5), T(0.5), T(0.5), T(0.5)});
  EXPECT_NEAR(neg.angle, -T(2) * pi<T>() / T(3), T(4) * tol<T>());  // acos-type extraction: a few ε more
  expect_vec(neg.axis, orient::normalized(Vec3<T>{1, 1, 1}));
  // Identity: angle 0, axis (1, 0, 0) (observed, as orient).
  const auto id = B<T>::to_axis_angle(Quat<T>::identity());
  EXPECT_EQ(id.angle, T(0));
  expect_vec(id.axis, Vec3<T>{1, 0, 0});
  // Zero axis: all NaN (Quaternion.h:106-107, declared).
  EXPECT_TRUE(std::isnan(B<T>::from_axis_angle(Vec3<T>{0, 0, 0}, T(1)).w));
}

TYPED_TEST(SimbodyAdapter, NearestRotationOfARotationIsItself) {
  using T = TypeParam;
  const Mat3<T> m = orient::matrix_from_quat(asymmetric<T>());
  expect_matrix(B<T>::nearest_rotation(m), m);
  // A non-orthogonal input comes back orthonormal.
  Mat3<T> a = m;
  a.m[0][1] += T(0.01);
  const Mat3<T> r = B<T>::nearest_rotation(a);
  const Mat3<T> rtr = orient::transpose(r) * r;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(rtr.m[i][j], i == j ? T(1) : T(0), tol<T>());
}

TYPED_TEST(SimbodyAdapter, BodyIsIntrinsicAndSpaceIsExtrinsic) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  ASSERT_EQ(cs.size(), 24U);
  const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}};
  // BodyRotationSequence X, Y, Z: R = Rx(0.1)·Ry(0.2)·Rz(0.3).
  const Quat<T> body = about<T>(Axis::x, T(0.1)) * about<T>(Axis::y, T(0.2)) * about<T>(Axis::z, T(0.3));
  // SpaceRotationSequence X, Y, Z: R = Rz(0.3)·Ry(0.2)·Rx(0.1) (0.1 about the fixed x first).
  const Quat<T> space = about<T>(Axis::z, T(0.3)) * about<T>(Axis::y, T(0.2)) * about<T>(Axis::x, T(0.1));
  int seen = 0;
  for (const auto& c : cs) {
    if (c.sequence == EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z)) {
      expect_same_rotation(c.to_quat(e), body);
      EXPECT_NE(c.functions.find("BodyRotationSequence"), std::string::npos);
      ++seen;
    }
    if (c.sequence == EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z)) {
      expect_same_rotation(c.to_quat(e), space);
      EXPECT_NE(c.functions.find("SpaceRotationSequence"), std::string::npos);
      ++seen;
    }
  }
  EXPECT_EQ(seen, 2);
}

// Each of the 24 conventions agrees with orient's composition for its sequence (angles (a, b, c)
// → the same rotation), every orient sequence appears once, and from_quat inverts to_quat.
TYPED_TEST(SimbodyAdapter, AllEulerConventionsIdentified) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  std::set<std::string> names;
  const EulerAngles<T> e{{T(0.7), T(-0.4), T(1.3)}};  // distinct angles, inside every canonical range
  const EulerAngles<T> ep{{T(0.7), T(0.4), T(1.3)}};  // proper Euler: middle in [0, π]
  for (const auto& c : cs) {
    SCOPED_TRACE(std::string(orient::name(c.sequence)));
    EXPECT_TRUE(names.insert(std::string(orient::name(c.sequence))).second);
    const EulerAngles<T>& a = orient::is_proper_euler(c.sequence) ? ep : e;
    const Quat<T> q = c.to_quat(a);
    expect_same_rotation(q, orient::quat_from_euler(c.sequence, a));
    const EulerAngles<T> back = c.from_quat(q);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back[i], a[i], T(8) * tol<T>()) << i;  // atan2/asin of rounded entries
  }
  EXPECT_EQ(names.size(), 24U);
}

// The canonical_ranges claim: from_quat of many rotations lies in orient's ranges (lib/README.md).
TYPED_TEST(SimbodyAdapter, EulerOutputsInOrientsRanges) {
  using T = TypeParam;
  std::uint64_t s = 0x9E3779B97F4A7C15ULL;
  const auto next = [&s]() {  // deterministic uniform in [-1, 1)
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 53) * 2.0 - 1.0;
  };
  const T p = pi<T>();
  for (const auto& c : B<T>::euler_conventions()) {
    SCOPED_TRACE(std::string(orient::name(c.sequence)));
    for (int i = 0; i < 200; ++i) {
      const Quat<T> q = orient::normalized(Quat<T>{T(next()), T(next()), T(next()), T(next())});
      const EulerAngles<T> a = c.from_quat(q);
      EXPECT_GT(a[0], -p);
      EXPECT_LE(a[0], p);
      EXPECT_GT(a[2], -p);
      EXPECT_LE(a[2], p);
      if (orient::is_proper_euler(c.sequence)) {
        EXPECT_GE(a[1], T(0));
        EXPECT_LE(a[1], p);
      } else {
        EXPECT_GE(a[1], -p / 2);
        EXPECT_LE(a[1], p / 2);
      }
      // And the angles are the rotation (to 64 ε: three rounded trigonometric angles recomposed).
      EXPECT_LE(orient::angle_between(c.to_quat(a), q), T(64) * std::numeric_limits<T>::epsilon());
    }
  }
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent): rotate is Rotation_(q) then the Mat33 product, entries wrapped by to_matrix and matrix_apply.
TYPED_TEST(SimbodyAdapter, ApiFunctionsAreWrappedOrExplained) {
  EXPECT_GE(B<TypeParam>::api_functions().size(), 40U);
  expect_api_functions_consistent<B<TypeParam>>({"rotate"});
}

TYPED_TEST(SimbodyAdapter, DeclarationsAreQuoted) {
  using T = TypeParam;
  expect_declared_conventions_well_formed(B<T>::declared_conventions());
  expect_declared_bad_input_well_formed<B<T>>();
}

}  // namespace
