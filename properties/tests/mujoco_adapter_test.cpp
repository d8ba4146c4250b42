// Unit tests of the MuJoCo adapter (backends/mujoco.hpp) on known rotations, in double (mjtNum,
// MuJoCo's only scalar type in this build). They pin the mapping of MuJoCo's conventions onto
// orient's — the (w, x, y, z) storage of quat[4], the Hamilton product and its order, the
// (res, vec, quat) argument order of mju_rotVecQuat, row-major active matrices, the rotation
// vector of mju_quat2Vel / mju_quatIntegrate — so that a property failure against MuJoCo is
// MuJoCo's and not the adapter's. Tolerances are adapter_test_support.hpp's 16 ε unless said.
// CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include <orient/axis_angle.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/mujoco.hpp"

namespace {

using orient::Axis;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class MujocoAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // mjtNum is double (mujoco/mjtnum.h:26)
TYPED_TEST_SUITE(MujocoAdapter, Scalars);

template <class T>
using B = orientcheck::backends::MujocoBackend<T>;

TYPED_TEST(MujocoAdapter, VersionAndScalar) {
  using T = TypeParam;
  static_assert(std::is_same_v<typename B<T>::scalar, mjtNum>);
  EXPECT_EQ(B<T>::name, "mujoco");
  EXPECT_EQ(B<T>::version().substr(0, 4), "2.2.");
  EXPECT_EQ(mj_version(), mjVERSION_HEADER);  // the library matches the header it was built against
}

TYPED_TEST(MujocoAdapter, StorageIsWFirst) {
  using T = TypeParam;
  // Four distinct components: reading quat[4] as (x, y, z, w) would permute them and give another
  // matrix.
  const Quat<T> q = asymmetric<T>();
  expect_matrix(B<T>::to_matrix(q), orient::matrix_from_quat(q));
  // 90° about z is (cos 45°, 0, 0, sin 45°): with w last it would be a turn about x by another angle.
  expect_vec(B<T>::rotate(about<T>(Axis::z, pi<T>() / 2), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  // The identity (1, 0, 0, 0) leaves vectors alone (with w last it would be a half turn about x).
  expect_vec(B<T>::rotate(Quat<T>::identity(), Vec3<T>{0, 1, 0}), Vec3<T>{0, 1, 0});
}

TYPED_TEST(MujocoAdapter, HamiltonProductAndOrder) {
  using T = TypeParam;
  const Quat<T> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  const Quat<T> k = B<T>::multiply(i, j);
  EXPECT_EQ(k.w, T(0));
  EXPECT_EQ(k.x, T(0));
  EXPECT_EQ(k.y, T(0));
  EXPECT_EQ(k.z, T(1));  // JPL would give −k
  // multiply(a, b) applies b first: 90° about z, then 90° about x, maps x to z.
  const Quat<T> z90 = about<T>(Axis::z, pi<T>() / 2), x90 = about<T>(Axis::x, pi<T>() / 2);
  expect_vec(B<T>::rotate(B<T>::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  // And agrees with orient's product on asymmetric factors.
  expect_quat(B<T>::multiply(asymmetric<T>(), x90), asymmetric<T>() * x90);
}

TYPED_TEST(MujocoAdapter, ConjugateKeepsW) {
  using T = TypeParam;
  // mju_negQuat is the conjugate, not the negation, despite its name.
  const Quat<T> c = B<T>::conjugate(Quat<T>{1, 2, 3, 4});
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(-2));
  EXPECT_EQ(c.y, T(-3));
  EXPECT_EQ(c.z, T(-4));
}

TYPED_TEST(MujocoAdapter, NormalizeDividesByTheNorm) {
  using T = TypeParam;
  expect_quat(B<T>::normalize(Quat<T>{0, 3, 0, 4}), Quat<T>{0, T(0.6), 0, T(0.8)});
}

TYPED_TEST(MujocoAdapter, RotateIsActiveAndTakesVectorThenQuaternion) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  const Vec3<T> p{T(0.3), T(-1.2), T(2.0)};
  // Passive rotation (q⁻¹ p q) or swapped arguments would not give orient's active q p q⁻¹.
  expect_vec(B<T>::rotate(q, p), orient::rotate(q, p));
  expect_vec(B<T>::rotate_sandwich(q, p), orient::rotate(q, p));
  expect_vec(B<T>::rotate_sandwich(about<T>(Axis::z, pi<T>() / 2), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
}

TYPED_TEST(MujocoAdapter, MatricesAreRowMajorAndActive) {
  using T = TypeParam;
  // R_z(90°) = [[0, −1, 0], [1, 0, 0], [0, 0, 1]] (rows): column 0, the image of x, is y.
  const Mat3<T> want = Mat3<T>::from_rows({0, -1, 0}, {1, 0, 0}, {0, 0, 1});
  expect_matrix(B<T>::to_matrix(about<T>(Axis::z, pi<T>() / 2)), want);
  expect_same_rotation(B<T>::from_matrix(want), about<T>(Axis::z, pi<T>() / 2));
  expect_vec(B<T>::matrix_apply(want, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  // An asymmetric matrix tells row-major from column-major (a transpose would rotate by q⁻¹).
  const Mat3<T> m = orient::matrix_from_quat(asymmetric<T>());
  expect_same_rotation(B<T>::from_matrix(m), asymmetric<T>());
  const Vec3<T> p{T(0.3), T(-1.2), T(2.0)};
  expect_vec(B<T>::matrix_apply(m, p), m * p);
  // matrix_multiply(a, b) = a·b: applies b first.
  const Mat3<T> x90 = orient::matrix_from_quat(about<T>(Axis::x, pi<T>() / 2));
  expect_matrix(B<T>::matrix_multiply(x90, want), x90 * want);
  expect_matrix(B<T>::matrix_multiply(m, x90), m * x90);
}

TYPED_TEST(MujocoAdapter, FromMatrixKeepsTheSignOfW) {
  using T = TypeParam;
  // Observed (header comment): mju_mat2Quat does not canonicalize w >= 0 on its diagonal branches;
  // the trace of this matrix is 0, so the trace branch is not taken.
  const Quat<T> q{T(-0.5), T(0.5), T(0.5), T(0.5)};
  expect_same_rotation(B<T>::from_matrix(orient::matrix_from_quat(q)), q);
  const Quat<T> got = B<T>::from_matrix(orient::matrix_from_quat(q));
  EXPECT_NEAR(got.w, T(-0.5), tol<T>());  // the representative with w = +0.5 would be −q
}

TYPED_TEST(MujocoAdapter, AxisAngleAndRotationVector) {
  using T = TypeParam;
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(0.5)});
  const T angle = T(1.1);
  const Quat<T> want = orient::quat_from_axis_angle(axis, angle);
  expect_quat(B<T>::from_axis_angle(axis, angle), want);
  // Radians and half angles: 90° about z.
  expect_quat(B<T>::from_axis_angle(Vec3<T>{0, 0, 1}, pi<T>() / 2), about<T>(Axis::z, pi<T>() / 2));
  // Rotation vector (angle · axis) both ways.
  const Vec3<T> r = angle * axis;
  expect_same_rotation(B<T>::from_rotation_vector(r), want);
  expect_vec(B<T>::to_rotation_vector(want), r);
  expect_vec(B<T>::to_rotation_vector(about<T>(Axis::z, pi<T>() / 2)), Vec3<T>{0, 0, pi<T>() / 2});
  // The short branch: w < 0 (a 240° turn about (1,1,1)/√3) gives −120° about it.
  const Vec3<T> d = orient::normalized(Vec3<T>{1, 1, 1});
  expect_vec(B<T>::to_rotation_vector(Quat<T>{T(-0.5), T(0.5), T(0.5), T(0.5)}), (-T(2) * pi<T>() / T(3)) * d);
  // Round trip.
  expect_same_rotation(B<T>::from_rotation_vector(B<T>::to_rotation_vector(asymmetric<T>())), asymmetric<T>());
  // The zero rotation vector is the identity.
  expect_quat(B<T>::from_rotation_vector(Vec3<T>{0, 0, 0}), Quat<T>::identity());
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent); every entry is in mujoco.h.
TYPED_TEST(MujocoAdapter, ApiFunctionsAreWrappedOrExplained) {
  EXPECT_GE(B<TypeParam>::api_functions().size(), 30U);
  for (const orientcheck::ApiFunction& f : B<TypeParam>::api_functions())
    EXPECT_EQ(f.header.rfind("mujoco/mujoco.h:", 0), 0U) << f.function << " at " << f.header;
  expect_api_functions_consistent<B<TypeParam>>();
}

TYPED_TEST(MujocoAdapter, NothingDeclared) {
  using T = TypeParam;
  expect_declared_conventions_well_formed(B<T>::declared_conventions());
  expect_declared_bad_input_well_formed<B<T>>();
  EXPECT_TRUE(B<T>::declared_conventions().empty());  // mujoco.h documents no differing convention
  EXPECT_TRUE(B<T>::declared_bad_input().empty());    // nor a bad-input result
}

}  // namespace
