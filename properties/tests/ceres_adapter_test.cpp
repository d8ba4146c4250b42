// Unit tests of the Ceres adapter (backends/ceres.hpp) on known rotations, in float and double
// (the two instantiations of ceres/rotation.h's templates the catalogue runs). They pin Ceres's
// conventions as the adapter maps them — q[0] the scalar part, Hamilton's i·j = k, which factor of
// QuaternionProduct acts first, the ROW-major output of QuaternionToRotation against the
// COLUMN-major input of RotationMatrixToQuaternion, active rotation of column vectors, the
// rotation vector ("angle_axis") and its branch, the degrees and the axis order of
// EulerAnglesToRotationMatrix — so that a property failure against Ceres is Ceres's and not the
// adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/ceres.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class CeresAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CeresAdapter, Scalars);

template <class T>
using B = orientcheck::backends::CeresBackend<T>;

TYPED_TEST(CeresAdapter, VersionIs21) {
  EXPECT_EQ(B<TypeParam>::version(), "2.1.0");
  EXPECT_EQ(B<TypeParam>::name, "ceres");
  static_assert(std::is_same_v<typename B<TypeParam>::scalar, TypeParam>);
}

TYPED_TEST(CeresAdapter, ScalarPartFirstAndHamiltonIJIsK) {
  using T = TypeParam;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  // Exact: one product term survives in each component. JPL would give −k; a w-last layout would
  // read i as the scalar 1 and give j.
  expect_quat(B<T>::multiply(i, j), k);
  expect_quat(B<T>::multiply(j, k), i);
  expect_quat(B<T>::multiply(k, i), j);
  // Four distinct components: a permuted layout gives another product.
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_quat(B<T>::multiply(a, b), a * b);
  // The identity is (1, 0, 0, 0): q[0] is the scalar part (rotation.h:38).
  expect_quat(B<T>::multiply(Quat<T>::identity(), a), a);
}

TYPED_TEST(CeresAdapter, MultiplyAppliesSecondFactorFirst) {
  using T = TypeParam;
  // 90° about z, then 90° about x: x ↦ y ↦ z. The other order would give x ↦ x ↦ y.
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2), x90 = about(Axis::x, pi<T>() / 2);
  expect_vec(B<T>::rotate(B<T>::multiply(x90, z90), Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

TYPED_TEST(CeresAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  const Vec3<T> x{T(1), T(0), T(0)}, y{T(0), T(1), T(0)};
  expect_vec(B<T>::rotate(q, x), y);  // active: the vector moves, the frame stays
  expect_vec(B<T>::rotate(q, y), Vec3<T>{T(-1), T(0), T(0)});
  expect_vec(B<T>::rotate_sandwich(q, x), y);
  expect_matrix(B<T>::to_matrix(q), Mat3<T>::from_rows({T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)}));
  expect_same_rotation(B<T>::from_matrix(orient::matrix_from_quat(q)), q);
  expect_same_rotation(B<T>::from_rotation_vector(Vec3<T>{T(0), T(0), pi<T>() / 2}), q);
  expect_vec(B<T>::to_rotation_vector(q), Vec3<T>{T(0), T(0), pi<T>() / 2});
}

TYPED_TEST(CeresAdapter, RotateOfAnAsymmetricRotation) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  expect_vec(B<T>::rotate(q, p), orient::rotate(q, p));
  expect_vec(B<T>::rotate(Quat<T>(-q), p), orient::rotate(q, p));  // −q: the same rotation
  // QuaternionRotatePoint takes any nonzero q (rotation.h:190): 3q rotates as q. The closed form
  // UnitQuaternionRotatePoint does not (rotation.h:180-183): the difference shows the two are
  // really different functions.
  const Quat<T> q3{T(3) * q.w, T(3) * q.x, T(3) * q.y, T(3) * q.z};
  expect_vec(B<T>::rotate_sandwich(q3, p), orient::rotate(q, p));
  EXPECT_GT(orient::norm(B<T>::rotate(q3, p) - orient::rotate(q, p)), T(0.1));
}

TYPED_TEST(CeresAdapter, MatrixLayoutsRowMajorOutColumnMajorIn) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  const T w = q.w, x = q.x, y = q.y, z = q.z;
  // The Hamilton active matrix of q, written out row by row.
  const Mat3<T> want = Mat3<T>::from_rows({T(1 - 2 * (y * y + z * z)), T(2 * (x * y - w * z)), T(2 * (x * z + w * y))},
                                          {T(2 * (x * y + w * z)), T(1 - 2 * (x * x + z * z)), T(2 * (y * z - w * x))},
                                          {T(2 * (x * z - w * y)), T(2 * (y * z + w * x)), T(1 - 2 * (x * x + y * y))});
  ASSERT_GT(std::abs(want.m[0][1] - want.m[1][0]), T(0.1));  // really asymmetric: a transpose shows
  expect_matrix(B<T>::to_matrix(q), want);
  expect_quat(B<T>::from_matrix(want), q);  // trace > 0, so Ceres's representative has w > 0, as q
  // The raw layouts themselves: QuaternionToRotation writes R[3r + c] (row-major, rotation.h:168)...
  const std::array<T, 4> cq{q.w, q.x, q.y, q.z};
  std::array<T, 9> r{};
  ceres::QuaternionToRotation(cq.data(), r.data());
  EXPECT_NEAR(r[1], want.m[0][1], tol<T>());
  EXPECT_NEAR(r[3], want.m[1][0], tol<T>());
  // ... and RotationMatrixToQuaternion reads R[r + 3c] (column-major, rotation.h:99): fed the
  // row-major array unchanged it returns the INVERSE rotation (the conjugate).
  std::array<T, 4> back{};
  ceres::RotationMatrixToQuaternion(r.data(), back.data());
  expect_same_rotation(Quat<T>{back[0], back[1], back[2], back[3]}, orient::conjugate(q));
  // to_matrix of a non-unit q is the rotation of q/|q| (QuaternionToRotation divides by |q|²).
  const Quat<T> q2{T(2) * q.w, T(2) * q.x, T(2) * q.y, T(2) * q.z};
  expect_matrix(B<T>::to_matrix(q2), want);
}

TYPED_TEST(CeresAdapter, FromMatrixOnEachShoemakeBranch) {
  using T = TypeParam;
  // Trace ≥ 0 and each of the three largest-diagonal branches (rotation.h:333-358): 150° about an
  // axis dominated by x, y or z gives a negative trace with that diagonal entry largest.
  for (const Vec3<T>& axis : {Vec3<T>{T(0.2), T(0.3), T(0.9)}, Vec3<T>{T(0.9), T(0.2), T(-0.3)},
                              Vec3<T>{T(-0.3), T(0.9), T(0.2)}, Vec3<T>{T(0.1), T(-0.2), T(0.95)}}) {
    for (const T angle : {T(0.8), T(2.6)}) {
      const Quat<T> q = orient::quat_from_axis_angle(orient::normalized(axis), angle);
      expect_same_rotation(B<T>::from_matrix(orient::matrix_from_quat(q)), q);
    }
  }
}

TYPED_TEST(CeresAdapter, RotationVectorRoundTripAndBranch) {
  using T = TypeParam;
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(2)});
  const Quat<T> r = orient::quat_from_axis_angle(axis, T(2.5));
  expect_same_rotation(B<T>::from_rotation_vector(T(2.5) * axis), r);
  expect_vec(B<T>::to_rotation_vector(r), T(2.5) * axis);
  // −r (w < 0), the same rotation: 2·atan2(|v|, w) would give the angle 2π − 2.5 about −axis; the
  // atan2(−sin, −cos) branch (rotation.h:303-305) gives the vector of norm 2.5 ≤ π about axis. The
  // adapter passes the sign through unchanged, so this pins Ceres's branch.
  expect_vec(B<T>::to_rotation_vector(Quat<T>(-r)), T(2.5) * axis);
  // The zero rotation vector and the identity (the Taylor branches at the origin, rotation.h:264-274,
  // 310-317).
  expect_quat(B<T>::from_rotation_vector(Vec3<T>{T(0), T(0), T(0)}), Quat<T>::identity());
  expect_vec(B<T>::to_rotation_vector(Quat<T>::identity()), Vec3<T>{T(0), T(0), T(0)});
}

// EulerAnglesToRotationMatrix is identified numerically: for two triples of distinct angles,
// exactly the orient conventions (sequence, angle order) that give the same rotation are extrinsic
// x-y-z with the angles in order and — the same rotation by construction — intrinsic z-y-x with
// them reversed.
TYPED_TEST(CeresAdapter, EulerConventionIsExtrinsicXYZInRadiansThroughDegrees) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  ASSERT_EQ(cs.size(), 1U);
  const auto& c = cs[0];
  EXPECT_EQ(c.sequence, EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));
  EXPECT_FALSE(static_cast<bool>(c.from_quat));  // Ceres 2.1 has no matrix → Euler function
  EXPECT_FALSE(c.reports_gimbal_lock);
  // Known product: (pitch, roll, yaw) = (0.3, −0.5, 0.7) rad is Rz(0.7)·Ry(−0.5)·Rx(0.3).
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  expect_same_rotation(c.to_quat(e), about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3)));
  // Degrees: a quarter turn passed as π/2 rad must be a quarter turn (1.57° if the adapter forgot
  // the conversion, 90 rad if Ceres took radians).
  expect_same_rotation(c.to_quat(EulerAngles<T>{{pi<T>() / 2, T(0), T(0)}}), about(Axis::x, pi<T>() / 2));
  expect_same_rotation(c.to_quat(EulerAngles<T>{{T(0), T(0), pi<T>() / 2}}), about(Axis::z, pi<T>() / 2));
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const EulerAngles<T>& a : {e, EulerAngles<T>{{T(-1.1), T(0.4), T(2.3)}}}) {
    std::set<std::string> matches;
    for (const EulerSequence& s : orient::all_euler_sequences)
      for (const auto& p : perms) {
        const EulerAngles<T> pa{{a[static_cast<std::size_t>(p[0])], a[static_cast<std::size_t>(p[1])],
                                 a[static_cast<std::size_t>(p[2])]}};
        // 1e-3 rad: a match agrees to rounding (a few ε), a wrong convention is off by O(0.1) rad
        // for these angles.
        if (orient::angle_between(c.to_quat(a), orient::quat_from_euler(s, pa)) < T(1e-3))
          matches.insert(std::string(orient::name(s)) + " " + std::to_string(p[0]) + std::to_string(p[1]) +
                         std::to_string(p[2]));
      }
    EXPECT_EQ(matches, (std::set<std::string>{"extrinsic xyz 012", "intrinsic zyx 210"}));
    expect_same_rotation(c.to_quat(a), orient::quat_from_euler(c.sequence, a));
  }
}

TYPED_TEST(CeresAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  expect_declared_conventions_well_formed(B<TypeParam>::declared_conventions());
  expect_declared_bad_input_well_formed<B<TypeParam>>();
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent).
TYPED_TEST(CeresAdapter, ApiFunctionsAreWrappedOrExplained) {
  expect_api_functions_consistent<B<TypeParam>>();
}

}  // namespace
