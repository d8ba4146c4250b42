// Unit tests of the OpenSceneGraph adapter (backends/osg.hpp) on known rotations, in double (OSG's
// only quaternion type). They prove the mapping of OSG's conventions onto orient's — the (x, y,
// z, w) constructor, the reversed product (osg a * b = Hamilton b·a), the row-vector matrices
// (transposed), the extrinsic meaning of makeRotate(θ1, a1, θ2, a2, θ3, a3), slerp's direction —
// so that a property failure against OSG is OSG's and not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/osg.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class OsgAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // osg::Quat::value_type (osg/Quat:35-39)
TYPED_TEST_SUITE(OsgAdapter, Scalars);

TYPED_TEST(OsgAdapter, VersionIs365) {
  using B = orientcheck::backends::OsgBackend<TypeParam>;
  EXPECT_EQ(B::version(), "3.6.5");
  EXPECT_EQ(B::name, "osg");
}

TYPED_TEST(OsgAdapter, ArgumentOrderRoundTripsComponentByComponent) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  // Distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up would permute them.
  const Quat<T> q{T(1), T(2), T(3), T(4)};
  const Quat<T> c = B::conjugate(q);
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(-2));
  EXPECT_EQ(c.y, T(-3));
  EXPECT_EQ(c.z, T(-4));
  expect_quat(B::inverse(q), Quat<T>{T(1) / 30, T(-2) / 30, T(-3) / 30, T(-4) / 30});
}

TYPED_TEST(OsgAdapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);  // Hamilton: ij = k (OSG's own i * j is −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
  // Generic operands: the adapter's multiply is orient's Hamilton product, component by component.
  const Quat<T> a = asymmetric<T>(), b = orient::normalized(Quat<T>{T(0.2), T(-0.5), T(0.7), T(0.4)});
  expect_quat(B::multiply(a, b), a * b);
}

TYPED_TEST(OsgAdapter, MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z.
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  expect_vec(B::rotate_sandwich(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

TYPED_TEST(OsgAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const Quat<T> q = B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2);
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  expect_vec(B::rotate_sandwich(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  const Mat3<T> m = B::to_matrix(q);
  expect_vec(orient::apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::matrix_apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(OsgAdapter, AxisAngleOfQAndOfMinusQ) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  expect_vec(aa.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  // getRotate does not flip for w < 0: −q reads as 270° about −z (the same rotation).
  const orientcheck::AxisAngle<T> an = B::to_axis_angle(-q);
  expect_vec(an.axis, Vec3<T>{T(0), T(0), T(-1)});
  EXPECT_NEAR(an.angle, T(3) * pi<T>() / 2, tol<T>());
  expect_same_rotation(B::from_axis_angle(an.axis, an.angle), q);
  // The identity: angle 0, axis (0, 0, 1).
  const orientcheck::AxisAngle<T> id = B::to_axis_angle(Quat<T>::identity());
  EXPECT_EQ(id.angle, T(0));
  expect_vec(id.axis, Vec3<T>{T(0), T(0), T(1)});
  // makeRotate normalizes the axis itself.
  expect_same_rotation(B::from_axis_angle(Vec3<T>{T(0), T(0), T(2)}, pi<T>() / 2), q);
}

TYPED_TEST(OsgAdapter, MatrixIsTransposedFromRowVectors) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const Mat3<T> m = B::to_matrix(about(Axis::x, pi<T>() / 2));
  // Active, column vectors, row-major: columns are the images of the axes; y ↦ z, z ↦ −y.
  expect_matrix(m, Mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), T(0), T(-1)}, {T(0), T(1), T(0)}));
  // An asymmetric rotation: a missing transposition would give the inverse rotation.
  const Quat<T> q = asymmetric<T>();
  expect_matrix(B::to_matrix(q), orient::matrix_from_quat(q));
  expect_same_rotation(B::from_matrix(orient::matrix_from_quat(q)), q);
  const Vec3<T> p{T(0.3), T(-1.2), T(0.5)};
  expect_vec(B::matrix_apply(orient::matrix_from_quat(q), p), orient::rotate(q, p));
  // Products: orient's a·b applies b first, also through OSG's row-vector product.
  const Quat<T> b = about(Axis::y, T(0.4));
  expect_matrix(B::matrix_multiply(orient::matrix_from_quat(q), orient::matrix_from_quat(b)), orient::matrix_from_quat(q * b));
}

TYPED_TEST(OsgAdapter, OrthoNormalizeRescalesOnlyAndLeavesRotationsAlone) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  // A rotation matrix is returned unchanged.
  const Mat3<T> r = orient::matrix_from_quat(asymmetric<T>());
  expect_matrix(B::orthonormalize(r), r);
  // Matrixd::orthoNormalize rescales the columns of OSG's stored matrix, which are the ROWS of
  // orient's (the transposition of the adapter), and does not orthogonalize: pinned on a matrix
  // whose rows are (2, 0.5, 0), (0, 1, 0), (0, 0, 3).
  const Mat3<T> m = Mat3<T>::from_rows({T(2), T(0.5), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(3)});
  const T n = std::sqrt(T(4.25));
  expect_matrix(B::orthonormalize(m),
                Mat3<T>::from_rows({T(2) / n, T(0.5) / n, T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}));
}

TYPED_TEST(OsgAdapter, EveryEulerConventionIsExtrinsicInArgumentOrder) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 12u);
  // A known product: makeRotate(0.3, x, −0.5, y, 0.7, z) is Rz(0.7)·Ry(−0.5)·Rx(0.3) (x first).
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  const Quat<T> known = about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3));
  int checked = 0;
  for (const auto& c : cs) {
    EXPECT_EQ(c.sequence.frame, orient::Frame::extrinsic);
    EXPECT_FALSE(static_cast<bool>(c.from_quat));  // OSG has no decomposition
    EXPECT_FALSE(c.reports_gimbal_lock);
    expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
    if (c.sequence == EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z)) {
      expect_same_rotation(c.to_quat(e), known);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1);
}

TYPED_TEST(OsgAdapter, MakeRotateFromXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const Quat<T> q = B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)});
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});  // 90° about +z
  // Non-unit inputs: makeRotate normalizes them itself.
  expect_same_rotation(B::rotation_between(Vec3<T>{T(0), T(3), T(0)}, Vec3<T>{T(0), T(0), T(0.5)}),
                       about(Axis::x, pi<T>() / 2));
}

TYPED_TEST(OsgAdapter, SlerpEndpointsMidpointAndShortestPath) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1u);
  const auto& s = ms.front();
  EXPECT_TRUE(s.traits.shortest_path);
  EXPECT_TRUE(s.traits.exact_slerp);
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2);
  expect_quat(s.fn(id, z90, T(0)), id);  // t = 0 is `from`
  expect_quat(s.fn(id, z90, T(0.5)), about(Axis::z, pi<T>() / 4));
  expect_quat(s.fn(id, z90, T(1)), z90);
  // Toward −z90 (dot < 0) slerp flips the target: the short way, +45° at the midpoint, and the
  // end point is z90 itself (the flipped target).
  expect_quat(s.fn(id, -z90, T(0)), id);
  expect_quat(s.fn(id, -z90, T(0.5)), about(Axis::z, pi<T>() / 4));
  expect_quat(s.fn(id, -z90, T(1)), z90);
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(OsgAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::OsgBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

TYPED_TEST(OsgAdapter, NearestRotationIsThePolarFactorOfDecompose) {
  using T = TypeParam;
  using B = orientcheck::backends::OsgBackend<T>;
  // A rotation is its own nearest rotation.
  const Mat3<T> r = orient::matrix_from_quat(asymmetric<T>());
  expect_matrix(B::nearest_rotation(r), r);
  // R·(I + S) with S symmetric (I + S positive definite) is a polar decomposition: the rotation
  // is R. A missing transposition in the adapter would give the polar factor of (I + S)·R^T...
  // transposed, i.e. a different matrix.
  const Mat3<T> s = Mat3<T>::from_rows({T(1.1), T(0.2), T(0)}, {T(0.2), T(0.9), T(0.1)}, {T(0), T(0.1), T(1.3)});
  expect_matrix(B::nearest_rotation(r * s), r);
  // A general matrix of positive determinant: orient's nearest rotation (Bar-Itzhack), to 64 ε per
  // entry (two different polar solvers on a matrix with singular values 1.4 ... 4.1, whose polar
  // factor is conditioned by 2/(s2 + s3) < 1).
  const Mat3<T> g = Mat3<T>::from_rows({T(1), T(2), T(3)}, {T(-1), T(0.5), T(2)}, {T(0.3), T(-2), T(1)});
  const Mat3<T> got = B::nearest_rotation(g), want = orient::nearest_rotation(g);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(got.m[i][j], want.m[i][j], T(4) * tol<T>()) << i << "," << j;
}

// The api_functions() reasons "same code, checked bit for bit" (osg.hpp): the Matrixd forms of
// makeRotate and Quat::set/get give exactly (EXPECT_EQ) what the Quat function followed by
// Matrixd::makeRotate(Quat) / getRotate() gives.
TYPED_TEST(OsgAdapter, MatrixFormsAreTheQuatFunctions) {
  const auto same = [](const osg::Matrixd& a, const osg::Matrixd& b) {
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_EQ(a(i, j), b(i, j)) << i << "," << j;
  };
  const osg::Vec3d axis(0.3, -0.5, 0.8), v1(1, 2, 3), v2(-1, 0.5, 2);
  osg::Quat q;
  osg::Matrixd a, b;
  a.makeRotate(0.7, axis);
  q.makeRotate(0.7, axis);
  b.makeRotate(q);
  same(a, b);
  a.makeRotate(0.3, osg::Vec3d(1, 0, 0), -0.5, osg::Vec3d(0, 1, 0), 0.7, osg::Vec3d(0, 0, 1));
  q.makeRotate(0.3, osg::Vec3d(1, 0, 0), -0.5, osg::Vec3d(0, 1, 0), 0.7, osg::Vec3d(0, 0, 1));
  b.makeRotate(q);
  same(a, b);
  a.makeRotate(v1, v2);
  q.makeRotate(v1, v2);
  b.makeRotate(q);
  same(a, b);
  osg::Matrixd g;
  q.get(g);
  same(g, b);
  // makeRotate(Quat) is makeIdentity + setRotate(Quat) (Matrixd::setRotate's api_functions() entry).
  osg::Matrixd id_then_set;
  id_then_set.makeIdentity();
  id_then_set.setRotate(q);
  same(id_then_set, b);
  // The scalar-axis overloads are the Vec3d ones.
  osg::Quat qs, qv;
  qs.makeRotate(0.7, 0.3, -0.5, 0.8);
  qv.makeRotate(0.7, axis);
  EXPECT_EQ(qs.x(), qv.x());
  EXPECT_EQ(qs.y(), qv.y());
  EXPECT_EQ(qs.z(), qv.z());
  EXPECT_EQ(qs.w(), qv.w());
  double angle_s = 0, ax = 0, ay = 0, az = 0, angle_v = 0;
  osg::Vec3d axis_v;
  qv.getRotate(angle_s, ax, ay, az);
  qv.getRotate(angle_v, axis_v);
  EXPECT_EQ(angle_s, angle_v);
  EXPECT_EQ(ax, axis_v.x());
  EXPECT_EQ(ay, axis_v.y());
  EXPECT_EQ(az, axis_v.z());
  osg::Quat s;
  s.set(b);
  const osg::Quat r = b.getRotate();
  EXPECT_EQ(s.x(), r.x());
  EXPECT_EQ(s.y(), r.y());
  EXPECT_EQ(s.z(), r.z());
  EXPECT_EQ(s.w(), r.w());
}

// api_functions() (backend.hpp, ApiFunction): well formed, every wrapped_by names what the backend
// has, every header line names the function, and every capability is claimed.
TYPED_TEST(OsgAdapter, ApiFunctionsAreConsistentWithTheBackend) {
  using B = orientcheck::backends::OsgBackend<TypeParam>;
  // rotate_sandwich is q^-1 * (p * q) with Quat::operator* and Quat::inverse(), listed under
  // multiply and inverse.
  expect_api_functions_consistent<B>({"rotate_sandwich"});
}

}  // namespace
