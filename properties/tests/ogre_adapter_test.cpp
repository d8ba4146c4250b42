// Unit tests of the OGRE adapter (backends/ogre.hpp) on known rotations, in float (OGRE's only
// precision). They prove the mapping of OGRE's conventions onto orient's — the (w, x, y, z)
// constructor, the Hamilton product, row-major column-vector matrices, the intrinsic meaning of
// Matrix3::FromEulerAngles*, the extrinsic meaning of getPitch/getYaw/getRoll(false), the default
// shortestPath = false of Slerp and nlerp — so that a property failure against OGRE is OGRE's and
// not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/ogre.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class OgreAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float>;  // Ogre::Real (OGRE_DOUBLE_PRECISION 0)
TYPED_TEST_SUITE(OgreAdapter, Scalars);

TYPED_TEST(OgreAdapter, VersionIs112) {
  using B = orientcheck::backends::OgreBackend<TypeParam>;
  EXPECT_EQ(B::version().substr(0, 5), "1.12.");
  EXPECT_EQ(B::name, "ogre");
}

TYPED_TEST(OgreAdapter, ArgumentOrderRoundTripsComponentByComponent) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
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
  EXPECT_NEAR(n.x, T(2) / std::sqrt(T(30)), tol<T>());
  EXPECT_NEAR(n.z, T(4) / std::sqrt(T(30)), tol<T>());
}

TYPED_TEST(OgreAdapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);  // Hamilton: ij = k (JPL: −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
  const Quat<T> a = asymmetric<T>(), b = orient::normalized(Quat<T>{T(0.2), T(-0.5), T(0.7), T(0.4)});
  expect_quat(B::multiply(a, b), a * b);
}

TYPED_TEST(OgreAdapter, MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z.
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  expect_vec(B::rotate_sandwich(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

TYPED_TEST(OgreAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const Quat<T> q = B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2);
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  expect_vec(B::rotate_sandwich(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  const Mat3<T> m = B::to_matrix(q);
  expect_vec(orient::apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::matrix_apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(OgreAdapter, AxisAngleAndRotationVectorOfQAndOfMinusQ) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  expect_vec(aa.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  // ToAngleAxis does not flip for w < 0: −q reads as 270° about −z (the same rotation).
  const orientcheck::AxisAngle<T> an = B::to_axis_angle(-q);
  expect_vec(an.axis, Vec3<T>{T(0), T(0), T(-1)});
  EXPECT_NEAR(an.angle, T(3) * pi<T>() / 2, tol<T>());
  expect_same_rotation(B::from_axis_angle(an.axis, an.angle), q);
  // The identity: angle 0, axis (1, 0, 0).
  const orientcheck::AxisAngle<T> id = B::to_axis_angle(Quat<T>::identity());
  EXPECT_EQ(id.angle, T(0));
  expect_vec(id.axis, Vec3<T>{T(1), T(0), T(0)});
  // Rotation vectors through Exp/Log: (0, 0, π/2) is q; −q gives the long vector (0, 0, −3π/2).
  expect_same_rotation(B::from_rotation_vector(Vec3<T>{T(0), T(0), pi<T>() / 2}), q);
  expect_vec(B::to_rotation_vector(q), Vec3<T>{T(0), T(0), pi<T>() / 2});
  expect_vec(B::to_rotation_vector(-q), Vec3<T>{T(0), T(0), T(-3) * pi<T>() / 2});
}

TYPED_TEST(OgreAdapter, MatrixIsRowMajorColumnVectors) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const Mat3<T> m = B::to_matrix(about(Axis::x, pi<T>() / 2));
  // Active, row-major: columns are the images of the axes; y ↦ z, z ↦ −y.
  expect_matrix(m, Mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), T(0), T(-1)}, {T(0), T(1), T(0)}));
  // An asymmetric rotation: a transposition mix-up would give the inverse rotation.
  const Quat<T> q = asymmetric<T>();
  expect_matrix(B::to_matrix(q), orient::matrix_from_quat(q));
  expect_same_rotation(B::from_matrix(orient::matrix_from_quat(q)), q);
  const Vec3<T> p{T(0.3), T(-1.2), T(0.5)};
  expect_vec(B::matrix_apply(orient::matrix_from_quat(q), p), orient::rotate(q, p));
  const Quat<T> b = about(Axis::y, T(0.4));
  expect_matrix(B::matrix_multiply(orient::matrix_from_quat(q), orient::matrix_from_quat(b)), orient::matrix_from_quat(q * b));
}

TYPED_TEST(OgreAdapter, OrthonormalisedKeepsRotationsAndTheFirstColumn) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  // On cases where OGRE's Gram-Schmidt is right: a rotation is returned unchanged, and a matrix
  // whose third column is already orthogonal to the second (only the sign of that projection is
  // wrong in OgreMatrix3.h:211) is orthonormalized column by column, first column first.
  const Mat3<T> r = orient::matrix_from_quat(asymmetric<T>());
  expect_matrix(B::orthonormalize(r), r);
  const Mat3<T> m = Mat3<T>::from_rows({T(2), T(1), T(0.5)}, {T(0), T(1), T(0)}, {T(0), T(0), T(3)});
  // Columns (2, 0, 0), (1, 1, 0), (0.5, 0, 3) ↦ x, y, z.
  expect_matrix(B::orthonormalize(m), Mat3<T>::identity());
}

TYPED_TEST(OgreAdapter, EveryEulerConvention) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 7u);
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  for (const auto& c : cs) {
    SCOPED_TRACE(std::string(orient::name(c.sequence)) + ": " + c.functions);
    expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
    ASSERT_TRUE(static_cast<bool>(c.from_quat));
    const EulerAngles<T> got = c.from_quat(orient::quat_from_euler(c.sequence, e));
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;
  }
  // Known products: FromEulerAnglesXYZ(0.3, −0.5, 0.7) is Rx(0.3)·Ry(−0.5)·Rz(0.7) (intrinsic), and
  // getPitch/getYaw/getRoll(false) read Rz(0.7)·Ry(−0.5)·Rx(0.3) (extrinsic x-y-z) as (0.3, −0.5, 0.7).
  EXPECT_EQ(cs[0].sequence, EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z));
  expect_same_rotation(cs[0].to_quat(e), about(Axis::x, T(0.3)) * about(Axis::y, T(-0.5)) * about(Axis::z, T(0.7)));
  EXPECT_EQ(cs[6].sequence, EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));
  const EulerAngles<T> g =
      cs[6].from_quat(about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3)));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(g[i], e[i], T(4) * tol<T>()) << i;
}

TYPED_TEST(OgreAdapter, ToEulerAnglesFlagsGimbalLock) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const auto cs = B::euler_conventions();
  for (std::size_t i = 0; i < 6; ++i) {
    SCOPED_TRACE(std::string(orient::name(cs[i].sequence)));
    EXPECT_TRUE(cs[i].reports_gimbal_lock);
    EXPECT_FALSE(cs[i].gimbal_lock(orient::quat_from_euler(cs[i].sequence, EulerAngles<T>{{T(0.3), T(-0.5), T(0.7)}})));
  }
  EXPECT_FALSE(cs[6].reports_gimbal_lock);
  // The lock branch, on cases where OGRE is right: XYZ, YZX and ZXY at a middle angle of +π/2
  // (orient's float quaternion, whose float matrix has |m[0][2]| rounded to 1, so Math::ASin
  // saturates). OGRE then sets the third angle to 0 and puts θ1 + θ3 into the first. Not
  // asserted, because OGRE is wrong there (reported): the lock branch of XZY and YXZ (both signs)
  // and of ZYX at −π/2 returns a first angle of the wrong sign/offset; and near lock, where the
  // float matrix entry stays just below 1 (e.g. OGRE's own FromEulerAngles + Quaternion round
  // trip at exactly π/2), the flag stays clear and the asin-based middle angle and the atan2 of
  // two vanishing entries lose the rotation about the aligned axes (errors up to 0.5 rad).
  for (std::size_t i : {std::size_t(0), std::size_t(3), std::size_t(4)}) {
    const auto& c = cs[i];
    SCOPED_TRACE(std::string(orient::name(c.sequence)));
    const Quat<T> q = orient::quat_from_euler(c.sequence, EulerAngles<T>{{T(0.3), pi<T>() / 2, T(0.2)}});
    EXPECT_TRUE(c.gimbal_lock(q));
    const EulerAngles<T> got = c.from_quat(q);
    EXPECT_EQ(got[2], T(0));
    EXPECT_NEAR(got[1], pi<T>() / 2, tol<T>());
    EXPECT_NEAR(got[0], T(0.5), tol<T>());
    expect_same_rotation(c.to_quat(got), q);
  }
}

TYPED_TEST(OgreAdapter, GetRotationToFromXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const Quat<T> q = B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)});
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});  // 90° about +z
  // Non-unit inputs of size ~1 (getRotationTo uses sqrt(|u|²|v|²)).
  expect_same_rotation(B::rotation_between(Vec3<T>{T(0), T(3), T(0)}, Vec3<T>{T(0), T(0), T(0.5)}),
                       about(Axis::x, pi<T>() / 2));
}

/// Checks one interpolator at t = 0, 1/2, 1 on the 90° pair (identity, 90° about z) and on the
/// pair (identity, −(90° about z)) with negative dot: the short way passes +45° about z and ends
/// at +90°; the long way (as given) passes (cos 67.5°, 0, 0, −sin 67.5°), a 135° turn about −z,
/// and ends at −(90° about z) itself.
template <class T, class M>
void check_interpolator(const M& m) {
  SCOPED_TRACE(m.name);
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2), z45 = about(Axis::z, pi<T>() / 4);
  expect_quat(m.fn(id, z90, T(0)), id);
  expect_quat(m.fn(id, z90, T(0.5)), z45);
  expect_quat(m.fn(id, z90, T(1)), z90);
  const Quat<T> neg = -z90;
  expect_quat(m.fn(id, neg, T(0)), id);
  if (m.traits.shortest_path) {
    expect_quat(m.fn(id, neg, T(0.5)), z45);
    expect_quat(m.fn(id, neg, T(1)), z90);
  } else {
    // Along the given sign: halfway from (1, 0) to (−cos 45°, −sin 45°) in the (w, z) plane.
    const T c = std::cos(T(3) * pi<T>() / 8), s = std::sin(T(3) * pi<T>() / 8);
    expect_quat(m.fn(id, neg, T(0.5)), Quat<T>{c, T(0), T(0), -s});
    expect_quat(m.fn(id, neg, T(1)), neg);
  }
}

TYPED_TEST(OgreAdapter, EveryInterpolatorAtZeroHalfOne) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 6u);
  EXPECT_EQ(ms[0].name, "slerp");
  EXPECT_FALSE(ms[0].traits.shortest_path);  // Slerp's default shortestPath = false
  EXPECT_EQ(ms[1].name, "slerp_shortest");
  EXPECT_TRUE(ms[1].traits.shortest_path);
  EXPECT_EQ(ms[2].name, "nlerp");
  EXPECT_FALSE(ms[2].traits.shortest_path);  // nlerp's default shortestPath = false
  EXPECT_EQ(ms[3].name, "nlerp_shortest");
  EXPECT_TRUE(ms[3].traits.shortest_path);
  EXPECT_EQ(ms[4].name, "squad_endpoint_controls");
  EXPECT_FALSE(ms[4].traits.shortest_path);  // Squad's default shortestPath = false
  EXPECT_EQ(ms[5].name, "slerp_extra_spins_0");
  EXPECT_FALSE(ms[5].traits.shortest_path);
  for (const auto& m : ms) check_interpolator<T>(m);
  // The nlerps are not slerp: at t = 1/4 on the 90° pair they lag behind 22.5° (a linear blend
  // is slow at the ends and fast in the middle); Slerp is on time.
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2);
  EXPECT_LT(orient::angle_between(ms[2].fn(id, z90, T(0.25)), id), pi<T>() / 8 - T(1e-3));
  expect_quat(ms[0].fn(id, z90, T(0.25)), about(Axis::z, pi<T>() / 8));
  // Squad with endpoint controls is Slerp along the given sign at every t, not only at 0, 1/2, 1:
  // on an asymmetric pair at t = 0.3 (where 2t(1 − t) = 0.42, so a wrong reduction would show), and
  // toward −q (the long way, as Slerp's default).
  const Quat<T> p = asymmetric<T>(), q = orient::normalized(Quat<T>{T(0.2), T(-0.5), T(0.7), T(0.4)});
  expect_quat(ms[4].fn(p, q, T(0.3)), ms[0].fn(p, q, T(0.3)));
  expect_quat(ms[4].fn(p, -q, T(0.3)), ms[0].fn(p, -q, T(0.3)));
  expect_quat(ms[4].fn(id, z90, T(0.25)), about(Axis::z, pi<T>() / 8));
}

TYPED_TEST(OgreAdapter, TransformsAreAffine3ScaleRotateTranslate) {
  using T = TypeParam;
  using B = orientcheck::backends::OgreBackend<T>;
  using Tf = orientcheck::Transform<T>;
  // 90° about z, scale 2, translation (1, 2, 3): x ↦ 2y + t, the scale before the rotation and the
  // translation last (makeTransform's "scale, rotate, translation").
  const Tf a{Vec3<T>{T(1), T(2), T(3)}, about(Axis::z, pi<T>() / 2), T(2)};
  expect_vec(B::transform_apply(a, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(1), T(4), T(3)});
  expect_vec(B::transform_apply(a, Vec3<T>{T(0), T(0), T(1)}), Vec3<T>{T(1), T(2), T(5)});
  // compose(a, b) applies b first: b = 90° about x with translation (0, 0, 1).
  const Tf b{Vec3<T>{T(0), T(0), T(1)}, about(Axis::x, pi<T>() / 2), T(1)};
  const Tf ab = B::transform_compose(a, b);
  const Vec3<T> p{T(0.3), T(-1.2), T(0.5)};
  const auto close = [](const Vec3<T>& got, const Vec3<T>& want) {
    // 64 ε relative to |want| ≈ 6: the 3×4 product, its QDU decomposition and a re-assembly, each
    // a few roundings in float of values up to 6.
    const T t = T(64) * std::numeric_limits<T>::epsilon() * T(8);
    EXPECT_NEAR(got.x, want.x, t);
    EXPECT_NEAR(got.y, want.y, t);
    EXPECT_NEAR(got.z, want.z, t);
  };
  close(B::transform_apply(ab, p), orient::apply(a, orient::apply(b, p)));
  EXPECT_NEAR(ab.scale, T(2), T(4) * tol<T>());  // decomposition's column norm of 2·R: a few ε of 2
  expect_same_rotation(ab.rotation, a.rotation * b.rotation);
  // The inverse undoes a: inverse(a) applied to apply(a, p) is p.
  const Tf ai = B::transform_inverse(a);
  close(B::transform_apply(ai, orient::apply(a, p)), p);
  EXPECT_NEAR(ai.scale, T(0.5), T(4) * tol<T>());  // 1/2, a few ε
  expect_same_rotation(ai.rotation, orient::conjugate(a.rotation));
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(OgreAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::OgreBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

// api_functions() (backend.hpp, ApiFunction): well formed, every wrapped_by names what the backend
// has, every header line names the function, and every capability is claimed.
TYPED_TEST(OgreAdapter, ApiFunctionsAreConsistentWithTheBackend) {
  using B = orientcheck::backends::OgreBackend<TypeParam>;
  // rotate_sandwich is o * (0, p) * o.Inverse() with operator*(Quaternion) and Inverse(), listed
  // under multiply and inverse.
  expect_api_functions_consistent<B>({"rotate_sandwich"});
}

// The api_functions() reasons of the second functions (ogre.hpp): FromAxes is FromRotationMatrix of
// the matrix with those columns and ToAxes gives ToRotationMatrix's columns, exactly (EXPECT_EQ),
// both compiled in libOgreMain; the xAxis/yAxis/zAxis columns agree to 16 ε (separate formulas).
TYPED_TEST(OgreAdapter, AxesFunctionsAreTheMatrixFunctions) {
  const Ogre::Quaternion q = orientcheck::backends::ogre_detail::to_ogre(asymmetric<float>());
  Ogre::Matrix3 m;
  q.ToRotationMatrix(m);
  Ogre::Quaternion from_axes, from_matrix;
  from_axes.FromAxes(m.GetColumn(0), m.GetColumn(1), m.GetColumn(2));
  from_matrix.FromRotationMatrix(m);
  EXPECT_EQ(from_axes.w, from_matrix.w);
  EXPECT_EQ(from_axes.x, from_matrix.x);
  EXPECT_EQ(from_axes.y, from_matrix.y);
  EXPECT_EQ(from_axes.z, from_matrix.z);
  Ogre::Vector3 ax, ay, az;
  q.ToAxes(ax, ay, az);
  const Ogre::Vector3 cols[3] = {ax, ay, az}, direct[3] = {q.xAxis(), q.yAxis(), q.zAxis()};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t r = 0; r < 3; ++r) {
      EXPECT_EQ(cols[c][r], m[r][c]) << r << "," << c;
      EXPECT_NEAR(direct[c][r], m[r][c], tol<float>()) << r << "," << c;
    }
}

}  // namespace
