// Unit tests of the Open3D adapter (backends/open3d.hpp) on known rotations, in double (the only
// scalar type of Open3D's rotation functions). They pin the mapping of Open3D's conventions onto
// orient's — the (w, x, y, z) order of GetRotationMatrixFromQuaternion's Vector4d, Hamilton's
// matrix, the (row, column) Matrix3d, active rotation by PointCloud::Rotate, the rotation vector of
// GetRotationMatrixFromAxisAngle, the meaning of each GetRotationMatrixFromABC and of
// TransformVector6dToMatrix4d / TransformMatrix4dToVector6d, the nearest rotation by point-to-point
// registration — so that a property failure against Open3D is Open3D's and not the adapter's.
// CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <type_traits>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/open3d.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class Open3dAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // Eigen::...d in every rotation signature
TYPED_TEST_SUITE(Open3dAdapter, Scalars);

template <class T>
using B = orientcheck::backends::Open3dBackend<T>;

TYPED_TEST(Open3dAdapter, VersionIs016) {
  EXPECT_EQ(B<TypeParam>::version().substr(0, 5), "0.16.");
  EXPECT_EQ(B<TypeParam>::name, "open3d");
  static_assert(std::is_same_v<typename B<TypeParam>::scalar, TypeParam>);
}

TYPED_TEST(Open3dAdapter, QuaternionVectorIsRealPartFirstAndHamilton) {
  using T = TypeParam;
  // Four distinct components: reading (x, y, z, w) where Open3D wants (w, x, y, z) permutes them
  // into another matrix; a JPL matrix is the transpose.
  const Quat<T> q = asymmetric<T>();
  expect_matrix(B<T>::to_matrix(q), orient::matrix_from_quat(q));
  // The homomorphism of Hamilton's product: to_matrix(a·b) = to_matrix(a)·to_matrix(b).
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_matrix(B<T>::to_matrix(a * b), B<T>::to_matrix(a) * B<T>::to_matrix(b));
  // Hamilton's i·j = k as half turns.
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_matrix(B<T>::to_matrix(i) * B<T>::to_matrix(j), B<T>::to_matrix(k));
}

TYPED_TEST(Open3dAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_vec(B<T>::rotate(z90, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});  // active: passive would give −y
  // R_z(90°) by rows: column 0, the image of x, is y.
  const Mat3<T> rz = Mat3<T>::from_rows({0, -1, 0}, {1, 0, 0}, {0, 0, 1});
  expect_matrix(B<T>::to_matrix(z90), rz);
  expect_vec(B<T>::matrix_apply(rz, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  // matrix_apply is R·p for a general matrix and point (center 0 adds nothing).
  const Quat<T> q = asymmetric<T>();
  const Vec3<T> p{T(0.3), T(-1.2), T(0.7)};
  expect_vec(B<T>::matrix_apply(orient::matrix_from_quat(q), p), orient::matrix_from_quat(q) * p);
  expect_vec(B<T>::rotate(q, p), orient::matrix_from_quat(q) * p);
}

TYPED_TEST(Open3dAdapter, AxisAngleFunctionTakesARotationVector) {
  using T = TypeParam;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  // The vector's norm is the angle: (0, 0, π/2) is 90° about z, (0, 0, 1) is 1 rad, not 90°.
  expect_same_rotation(B<T>::from_rotation_vector(Vec3<T>{0, 0, pi<T>() / 2}), z90);
  expect_same_rotation(B<T>::from_rotation_vector(Vec3<T>{0, 0, T(1)}), about(Axis::z, T(1)));
  const Vec3<T> r{T(0.4), T(-1.1), T(0.9)};
  expect_same_rotation(B<T>::from_rotation_vector(r), orient::quat_from_rotation_vector(r));
}

// Each of the 7 conventions identified on two triples: the explicit product of orient's
// single-axis quaternions in the frame's order, and orient's quat_from_euler. A reversed angle
// order, the other frame or a transposed matrix gives another rotation for these distinct angles.
TYPED_TEST(Open3dAdapter, EachEulerConventionIsIdentified) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  ASSERT_EQ(cs.size(), 7U);
  std::set<std::string> seen;
  for (const auto& c : cs) {
    const std::string n(orient::name(c.sequence));
    SCOPED_TRACE(n);
    EXPECT_TRUE(seen.insert(n).second) << "listed twice";
    for (const EulerAngles<T>& e : {EulerAngles<T>{{T(0.1), T(0.2), T(0.3)}}, EulerAngles<T>{{T(-2.5), T(1.1), T(0.7)}}}) {
      const Quat<T> q0 = about(c.sequence.first, e[0]), q1 = about(c.sequence.second, e[1]), q2 = about(c.sequence.third, e[2]);
      const Quat<T> want = c.sequence.frame == orient::Frame::intrinsic ? q0 * q1 * q2 : q2 * q1 * q0;
      expect_same_rotation(c.to_quat(e), want);
      expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
    }
  }
  const std::set<std::string> want{"intrinsic xyz", "intrinsic yzx", "intrinsic zxy", "intrinsic xzy",
                                   "intrinsic zyx", "intrinsic yxz", "extrinsic xyz"};
  EXPECT_EQ(seen, want);
  // Only TransformMatrix4dToVector6d is an inverse; the last convention. Its angles come back in
  // the input order (α, β, γ).
  for (std::size_t i = 0; i + 1 < cs.size(); ++i) EXPECT_FALSE(static_cast<bool>(cs[i].from_quat)) << i;
  const auto& v6 = cs.back();
  ASSERT_TRUE(static_cast<bool>(v6.from_quat));
  const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}};
  const EulerAngles<T> got = v6.from_quat(orient::quat_from_euler(v6.sequence, e));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;  // 4×16 ε: atan2 of rounded entries
  const Quat<T> q = asymmetric<T>();
  expect_same_rotation(v6.to_quat(v6.from_quat(q)), q);
  // A scaled quaternion is the same rotation: the adapter hands Open3D the rotation matrix of
  // q/|q| (Eigen's toRotationMatrix() alone would scale it).
  const EulerAngles<T> a = v6.from_quat(q), a2 = v6.from_quat(Quat<T>{T(1.5) * q.w, T(1.5) * q.x, T(1.5) * q.y, T(1.5) * q.z});
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a2[i], a[i], T(4) * tol<T>()) << i;  // 4×16 ε: normalization rounding through atan2
}

TYPED_TEST(Open3dAdapter, NearestRotationByPointToPointRegistration) {
  using T = TypeParam;
  const Mat3<T> r = orient::matrix_from_quat(asymmetric<T>());
  // A rotation is its own nearest rotation; so is any positive multiple of it.
  expect_matrix(B<T>::nearest_rotation(r), r);
  expect_matrix(B<T>::nearest_rotation(T(2.5) * r), r);
  // A general matrix: orient's nearest rotation (Frobenius), not a Gram–Schmidt of the columns.
  const Mat3<T> m = Mat3<T>::from_rows({T(1), T(0.2), T(0.1)}, {T(-0.1), T(0.9), T(0.3)}, {T(0.05), T(-0.2), T(1.1)});
  expect_matrix(B<T>::nearest_rotation(m), orient::nearest_rotation(m));
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent): rotate is GetRotationMatrixFromQuaternion then PointCloud::Rotate, entries wrapped by to_matrix and matrix_apply.
TYPED_TEST(Open3dAdapter, ApiFunctionsAreWrappedOrExplained) {
  EXPECT_GE(B<TypeParam>::api_functions().size(), 25U);
  expect_api_functions_consistent<B<TypeParam>>({"rotate"});
}

TYPED_TEST(Open3dAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  expect_declared_conventions_well_formed(B<TypeParam>::declared_conventions());
  expect_declared_bad_input_well_formed<B<TypeParam>>();
}

}  // namespace
