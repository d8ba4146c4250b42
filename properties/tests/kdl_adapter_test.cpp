// Unit tests of the orocos KDL adapter (backends/kdl.hpp) on known rotations, in double (KDL's
// only scalar type). They prove the mapping of KDL's conventions onto orient's — the (x, y, z, w)
// argument order of Rotation::Quaternion / GetQuaternion, the row-major Rotation, active rotation
// of column vectors, the matrix product order, the meaning of RPY / EulerZYX / EulerZYZ, the
// single-axis interpolation — so that a property failure against KDL is KDL's and not the
// adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>
#include <type_traits>

#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/kdl.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class KdlAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // KDL::Rotation is double[9]
TYPED_TEST_SUITE(KdlAdapter, Scalars);

using B = orientcheck::backends::KdlBackend;

TYPED_TEST(KdlAdapter, VersionIs15) {
  EXPECT_EQ(B::version().substr(0, 4), "1.5.");
  EXPECT_EQ(B::name, "kdl");
  static_assert(std::is_same_v<B::scalar, TypeParam>);
}

TYPED_TEST(KdlAdapter, QuaternionArgumentOrderIsXYZW) {
  using T = TypeParam;
  // Four distinct components: passing (w, x, y, z) where KDL wants (x, y, z, w) would permute
  // them and give another matrix.
  const Quat<T> q = asymmetric<T>();
  expect_matrix(B::to_matrix(q), orient::matrix_from_quat(q));
  // GetQuaternion reads back the same components (w > 0 here, so KDL's representative is q).
  expect_quat(B::from_matrix(orient::matrix_from_quat(q)), q);
  // It returns a representative of the rotation, not a sign: −q comes back as q.
  expect_quat(B::from_matrix(orient::matrix_from_quat(Quat<T>(-q))), q);
}

TYPED_TEST(KdlAdapter, QuaternionMatrixIsHamiltons) {
  using T = TypeParam;
  // KDL has no quaternion product; its quaternion → matrix map must be the homomorphism of
  // Hamilton's product (orient's), so to_matrix(a·b) = to_matrix(a)·to_matrix(b). With a JPL
  // (transposed) matrix the right side would be the product in the other order.
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_matrix(B::to_matrix(a * b), B::matrix_multiply(B::to_matrix(a), B::to_matrix(b)));
  // Hamilton's i·j = k as 180° rotations: R(i)·R(j) = R(k).
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_matrix(B::matrix_multiply(B::to_matrix(i), B::to_matrix(j)), B::to_matrix(k));
}

TYPED_TEST(KdlAdapter, MatrixMultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z.
  const Mat3<T> rx = B::to_matrix(about(Axis::x, pi<T>() / 2)), rz = B::to_matrix(about(Axis::z, pi<T>() / 2));
  const Mat3<T> both = B::matrix_multiply(rz, rx);
  expect_vec(B::matrix_apply(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::matrix_apply(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  // And KDL's quaternion path composes the same way as orient's product.
  const Quat<T> qz = about(Axis::z, pi<T>() / 2), qx = about(Axis::x, pi<T>() / 2);
  expect_vec(B::rotate(qz * qx, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(KdlAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  const Mat3<T> m = B::to_matrix(q);
  expect_matrix(m, Mat3<T>::from_rows({T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)}));
  expect_vec(B::matrix_apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(KdlAdapter, MatrixLayoutOfAnAsymmetricRotation) {
  using T = TypeParam;
  // The Hamilton active matrix of an asymmetric q, written out: a transposition mix-up (column-
  // major read as row-major, or the passive matrix) gives the inverse rotation and fails here.
  const Quat<T> q = asymmetric<T>();
  const T w = q.w, x = q.x, y = q.y, z = q.z;
  const Mat3<T> want = Mat3<T>::from_rows({T(1 - 2 * (y * y + z * z)), T(2 * (x * y - w * z)), T(2 * (x * z + w * y))},
                                          {T(2 * (x * y + w * z)), T(1 - 2 * (x * x + z * z)), T(2 * (y * z - w * x))},
                                          {T(2 * (x * z - w * y)), T(2 * (y * z + w * x)), T(1 - 2 * (x * x + y * y))});
  const Mat3<T> m = B::to_matrix(q);
  expect_matrix(m, want);
  EXPECT_GT(std::abs(m.m[0][1] - m.m[1][0]), T(0.1));  // really asymmetric
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  expect_vec(B::matrix_apply(m, p), orient::rotate(q, p));
  expect_vec(B::rotate(q, p), orient::rotate(q, p));
  expect_same_rotation(B::from_matrix(want), q);
}

TYPED_TEST(KdlAdapter, AxisAngleOfQAndMinusQ) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_quat(B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2), q);
  const auto aa = B::to_axis_angle(q);
  expect_vec(aa.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  // −q is the same rotation: the same axis and angle (a matrix has no sign).
  const auto an = B::to_axis_angle(Quat<T>(-q));
  expect_vec(an.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(an.angle, pi<T>() / 2, tol<T>());
  // An oblique axis and an angle above π/2.
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(2)});
  const Quat<T> r = orient::quat_from_axis_angle(axis, T(2.5));
  expect_same_rotation(B::from_axis_angle(axis, T(2.5)), r);
  const auto ar = B::to_axis_angle(r);
  expect_vec(ar.axis, axis);
  EXPECT_NEAR(ar.angle, T(2.5), tol<T>());
  // Rotation vectors: KDL::Rot(Vector) and Rotation::GetRot().
  expect_same_rotation(B::from_rotation_vector(Vec3<T>{T(0), T(0), pi<T>() / 2}), q);
  expect_vec(B::to_rotation_vector(q), Vec3<T>{T(0), T(0), pi<T>() / 2});
  expect_vec(B::to_rotation_vector(Quat<T>(-q)), Vec3<T>{T(0), T(0), pi<T>() / 2});
  expect_same_rotation(B::from_rotation_vector(T(2.5) * axis), r);
}

TYPED_TEST(KdlAdapter, EulerConventionsMeanWhatTheAdapterSays) {
  using T = TypeParam;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 3u);
  EXPECT_EQ(cs[0].sequence, EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));  // RPY
  EXPECT_EQ(cs[1].sequence, EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x));  // EulerZYX
  EXPECT_EQ(cs[2].sequence, EulerSequence::intrinsic(Axis::z, Axis::y, Axis::z));  // EulerZYZ
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  // Known products: RPY(0.3, −0.5, 0.7) = Rz(0.7)·Ry(−0.5)·Rx(0.3) (fixed axes, roll first);
  // EulerZYX(0.3, −0.5, 0.7) = Rz(0.3)·Ry(−0.5)·Rx(0.7); EulerZYZ = Rz(0.3)·Ry(−0.5)·Rz(0.7).
  expect_same_rotation(cs[0].to_quat(e), about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3)));
  expect_same_rotation(cs[1].to_quat(e), about(Axis::z, T(0.3)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.7)));
  expect_same_rotation(cs[2].to_quat(e), about(Axis::z, T(0.3)) * about(Axis::y, T(-0.5)) * about(Axis::z, T(0.7)));
  for (const auto& c : cs) {
    SCOPED_TRACE(std::string(orient::name(c.sequence)));
    EXPECT_FALSE(c.reports_gimbal_lock);
    const Quat<T> q = orient::quat_from_euler(c.sequence, e);
    expect_same_rotation(c.to_quat(e), q);
    ASSERT_TRUE(static_cast<bool>(c.from_quat));
    const EulerAngles<T> got = c.from_quat(q);
    expect_same_rotation(c.to_quat(got), q);
    // The angles themselves: (0.3, −0.5, 0.7) is in the Tait–Bryan ranges; for z-y-z the middle
    // angle −0.5 is outside [0, π] and the canonical triple is orient's (the twin
    // (0.3 + π, 0.5, 0.7 + π), wrapped).
    const EulerAngles<T> want = orient::is_tait_bryan(c.sequence) ? e : orient::euler_from_quat(c.sequence, q).angles;
    if (!orient::is_tait_bryan(c.sequence)) {
      EXPECT_NEAR(want[1], T(0.5), tol<T>());
    }
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], T(4) * tol<T>()) << "angle " << i;
  }
  // Another generic triple, every convention against orient's reading of it.
  const EulerAngles<T> g{{T(-2.1), T(1.2), T(2.9)}};
  for (const auto& c : cs) expect_same_rotation(c.to_quat(g), orient::quat_from_euler(c.sequence, g));
}

TYPED_TEST(KdlAdapter, SingleAxisInterpolationOnANinetyDegreePair) {
  using T = TypeParam;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1u);
  const auto& m = ms.front();
  EXPECT_EQ(m.name, "single_axis");
  EXPECT_TRUE(m.traits.normalizes);
  EXPECT_TRUE(m.traits.shortest_path);
  EXPECT_TRUE(m.traits.exact_slerp);
  EXPECT_FALSE(m.traits.monotone);
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2);
  expect_same_rotation(m.fn(id, z90, T(0)), id);  // t = 0 is the first argument
  expect_same_rotation(m.fn(id, z90, T(0.5)), about(Axis::z, pi<T>() / 4));
  expect_same_rotation(m.fn(id, z90, T(1)), z90);
  expect_same_rotation(m.fn(id, z90, T(0.25)), about(Axis::z, pi<T>() / 8));
  // An oblique pair: the midpoint is orient's slerp midpoint.
  const Quat<T> p = asymmetric<T>(), q = about(Axis::y, T(1.1)) * p;
  expect_same_rotation(m.fn(p, q, T(0.5)), orient::slerp(p, q, T(0.5), orient::Path::shortest));
}

TYPED_TEST(KdlAdapter, SingleAxisInterpolationIsShortestPathWhateverTheSigns) {
  using T = TypeParam;
  const auto m = B::interpolators().front();
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2);
  const Quat<T> neg = -z90;  // id · neg < 0: the same rotation, the long way as quaternions
  ASSERT_LT(orient::dot(id, neg), T(0));
  expect_same_rotation(m.fn(id, neg, T(0)), id);
  expect_same_rotation(m.fn(id, neg, T(0.5)), about(Axis::z, pi<T>() / 4));  // +45°: the short way
  expect_same_rotation(m.fn(id, neg, T(1)), z90);
  // The output is GetQuaternion's representative (w > 0 here), not the sign of p: from −id the
  // start comes back as +id (why monotone, a 4D-angle law, is not claimed).
  expect_quat(m.fn(Quat<T>(-id), z90, T(0)), id);
}

TYPED_TEST(KdlAdapter, InterpolateMatricesAtZeroHalfOne) {
  using T = TypeParam;
  const Mat3<T> m0 = orient::matrix_from_quat(Quat<T>::identity());
  const Mat3<T> m1 = orient::matrix_from_quat(about(Axis::z, pi<T>() / 2));
  expect_matrix(B::interpolate_matrices(m0, m1, T(0)), m0);
  expect_matrix(B::interpolate_matrices(m0, m1, T(0.5)), orient::matrix_from_quat(about(Axis::z, pi<T>() / 4)));
  expect_matrix(B::interpolate_matrices(m0, m1, T(1)), m1);
  // A 150° pair about an oblique axis: still the single axis, at constant rate.
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(2), T(1), T(-2)});
  const Quat<T> p = asymmetric<T>(), q = orient::quat_from_axis_angle(axis, T(2.6)) * p;
  expect_matrix(B::interpolate_matrices(orient::matrix_from_quat(p), orient::matrix_from_quat(q), T(0.5)),
                orient::matrix_from_quat(orient::quat_from_axis_angle(axis, T(1.3)) * p));
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(KdlAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

// Each documented bad-input result (backend.hpp, DeclaredBadInput) quotes its header line and has a
// probe. Whether KDL keeps it is the catalogue's law, not this test's.
TYPED_TEST(KdlAdapter, DeclaredBadInputIsQuotedAndProbed) {
  orientcheck::adapter_test::expect_declared_bad_input_well_formed<B>();
}

// The api_functions() reasons for diff and addDelta (kdl.hpp): from the identity they are the
// mapped GetRot and Rot(Vector) with extra matrix products, so they agree to a few ε.
TYPED_TEST(KdlAdapter, DiffAndAddDeltaFromTheIdentityAreGetRotAndRot) {
  const Quat<double> q = asymmetric<double>();
  const KDL::Rotation rq = orientcheck::backends::kdl_detail::to_kdl(q);
  const KDL::Vector d = KDL::diff(KDL::Rotation::Identity(), rq), g = rq.GetRot();
  // 4·16 ε: the products with the identity and the division by dt = 1 are exact, so both sides are
  // GetRot / Rot of the same matrix or vector; the margin only covers a reassociated product.
  EXPECT_NEAR(d.x(), g.x(), 4 * tol<double>());
  EXPECT_NEAR(d.y(), g.y(), 4 * tol<double>());
  EXPECT_NEAR(d.z(), g.z(), 4 * tol<double>());
  const KDL::Vector v(0.3, -0.7, 0.4);
  const KDL::Rotation a = KDL::addDelta(KDL::Rotation::Identity(), v), b = KDL::Rot(v);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(i, j), b(i, j), 4 * tol<double>()) << i << "," << j;  // as above
}

// api_functions() (backend.hpp, ApiFunction): well formed, every wrapped_by names what the backend
// has, every header line names the function, and every capability is claimed.
TYPED_TEST(KdlAdapter, ApiFunctionsAreConsistentWithTheBackend) {
  // rotate is Rotation::Quaternion then Rotation::operator*(Vector), listed under to_matrix and
  // matrix_apply.
  expect_api_functions_consistent<B>({"rotate"});
}

}  // namespace
