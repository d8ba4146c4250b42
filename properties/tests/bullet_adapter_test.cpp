// Unit tests of the Bullet adapter (backends/bullet.hpp) on known rotations. They pin the mapping
// of Bullet's conventions onto orient's ((x, y, z, w) constructor, Hamilton product, row-stored
// matrices, the meaning of every Euler function, slerp direction) so that a property failure
// against Bullet is Bullet's and not the adapter's. CTest label: conformance.
//
// btScalar is fixed per translation unit (BT_USE_DOUBLE_PRECISION), so backends/bullet.cmake
// compiles this file twice, float and double, into the one bullet_adapter_test: the suites are
// BulletAdapterFloat and BulletAdapterDouble, each typed over its unit's btScalar.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/bullet.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::AxisAngle;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using orientcheck::adapter_test::about;
using orientcheck::adapter_test::asymmetric;
using orientcheck::adapter_test::expect_matrix;
using orientcheck::adapter_test::expect_quat;
using orientcheck::adapter_test::expect_same_rotation;
using orientcheck::adapter_test::expect_vec;
using orientcheck::adapter_test::pi;
using orientcheck::adapter_test::tol;

// The suite's name depends on the precision; gtest's macros paste their suite argument unexpanded,
// so they are called through one more macro level that expands it first.
#if defined(BT_USE_DOUBLE_PRECISION)
#define ORIENTCHECK_BULLET_SUITE BulletAdapterDouble
#else
#define ORIENTCHECK_BULLET_SUITE BulletAdapterFloat
#endif
#define ORIENTCHECK_TYPED_TEST_SUITE(suite, types) TYPED_TEST_SUITE(suite, types)
#define ORIENTCHECK_TYPED_TEST(suite, name) TYPED_TEST(suite, name)
#define BULLET_TEST(name) ORIENTCHECK_TYPED_TEST(ORIENTCHECK_BULLET_SUITE, name)

template <class T>
class ORIENTCHECK_BULLET_SUITE : public ::testing::Test {};
using Scalars = ::testing::Types<btScalar>;
ORIENTCHECK_TYPED_TEST_SUITE(ORIENTCHECK_BULLET_SUITE, Scalars);

/// Angles equal modulo 2π, component by component.
template <class T>
void expect_angles(const EulerAngles<T>& got, const EulerAngles<T>& want, T tolerance) {
  for (std::size_t i = 0; i < 3; ++i) {
    const T d = std::remainder(T(got[i] - want[i]), T(2) * pi<T>());
    EXPECT_LE(std::fabs(d), tolerance) << "angle " << i << ": got " << got[i] << ", want " << want[i];
  }
}

BULLET_TEST(VersionAndPrecision) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  EXPECT_EQ(B::version(), "3.24");
  EXPECT_EQ(B::name, "bullet");
  // The translation unit's btScalar, as the compile definition chose it.
  EXPECT_EQ(btIsDoublePrecision() != 0, (std::is_same_v<T, double>));
}

BULLET_TEST(StorageOrderRoundTripsComponentByComponent) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  // Distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up would permute them.
  const T r = std::sqrt(T(30));
  expect_quat(B::normalize(Quat<T>{T(1), T(2), T(3), T(4)}), Quat<T>{T(1) / r, T(2) / r, T(3) / r, T(4) / r});
  // inverse() is the conjugate (btQuaternion.h:497): the inverse of a UNIT quaternion, tested on one.
  const Quat<T> q = asymmetric<T>();
  expect_quat(B::inverse(q), Quat<T>{q.w, -q.x, -q.y, -q.z});
  expect_quat(B::inverse(q), orient::inverse(q));
}

BULLET_TEST(HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);  // Hamilton: ij = k (JPL: −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
  // A general product, against orient's.
  const Quat<T> a = asymmetric<T>(), b = about(Axis::y, T(0.4));
  expect_quat(B::multiply(a, b), a * b);
}

BULLET_TEST(MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z.
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

BULLET_TEST(NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  const Mat3<T> m = B::to_matrix(q);
  expect_vec(B::matrix_apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_matrix(m, Mat3<T>::from_rows({T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)}));
}

BULLET_TEST(MatrixLayoutOfAnAsymmetricRotation) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  // A transposition or a row/column mix-up in the conversions would give the inverse rotation.
  const Quat<T> q = asymmetric<T>();
  const Mat3<T> want = orient::matrix_from_quat(q);
  expect_matrix(B::to_matrix(q), want);
  expect_same_rotation(B::from_matrix(want), q);
  const Vec3<T> v{T(0.3), T(-1.2), T(0.7)};
  expect_vec(B::matrix_apply(want, v), want * v);
  const Mat3<T> other = orient::matrix_from_quat(about(Axis::x, T(0.6)));
  expect_matrix(B::matrix_multiply(want, other), want * other);
  expect_matrix(B::matrix_multiply(other, want), other * want);
}

BULLET_TEST(AxisAngleOfQAndOfMinusQ) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  const Quat<T> q = B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2);
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});
  const AxisAngle<T> aa = B::to_axis_angle(q);
  expect_vec(aa.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  // getAngle() = 2 acos(w) ∈ [0, 2π] (btQuaternion.h:468): −q gives 3π/2 about −z, the same rotation.
  const AxisAngle<T> an = B::to_axis_angle(-q);
  expect_vec(an.axis, Vec3<T>{T(0), T(0), T(-1)});
  EXPECT_NEAR(an.angle, T(3) * pi<T>() / 2, T(4) * tol<T>());
  expect_same_rotation(orient::quat_from_axis_angle(an.axis, an.angle), q);
  // A generic rotation.
  const Quat<T> g = asymmetric<T>();
  const AxisAngle<T> ag = B::to_axis_angle(g);
  expect_same_rotation(orient::quat_from_axis_angle(ag.axis, ag.angle), g);
  expect_same_rotation(B::from_axis_angle(ag.axis, ag.angle), g);
}

BULLET_TEST(EveryEulerConventionMatchesOrient) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 5U);
  // The identified meanings (bullet.hpp, euler_conventions()).
  EXPECT_TRUE(cs[0].sequence == EulerSequence::intrinsic(Y, X, Z));  // btQuaternion::setEuler
  EXPECT_TRUE(cs[1].sequence == EulerSequence::intrinsic(Z, Y, X));  // btQuaternion::setEulerZYX/getEulerZYX
  EXPECT_TRUE(cs[2].sequence == EulerSequence::intrinsic(Z, Y, X));  // btMatrix3x3::setEulerYPR/getEulerYPR
  EXPECT_TRUE(cs[3].sequence == EulerSequence::extrinsic(X, Y, Z));  // btMatrix3x3::setEulerZYX/getEulerZYX(1)
  EXPECT_TRUE(cs[4].sequence == EulerSequence::extrinsic(X, Y, Z));  // ... getEulerZYX(2)
  EXPECT_FALSE(static_cast<bool>(cs[0].from_quat));
  EXPECT_FALSE(cs[4].canonical_ranges);
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  for (const auto& c : cs) {
    SCOPED_TRACE(c.functions);
    const Quat<T> want = orient::quat_from_euler(c.sequence, e);
    const Quat<T> q = c.to_quat(e);
    expect_same_rotation(q, want);
    if (!c.from_quat) continue;
    const EulerAngles<T> got = c.from_quat(want);
    expect_same_rotation(c.to_quat(got), want);
    if (c.canonical_ranges) {
      expect_angles(got, e, T(4) * tol<T>());
    } else {  // getEulerZYX solution 2: the twin triple (a0 + π, π − a1, a2 + π)
      expect_angles(got, EulerAngles<T>{{T(e[0] + pi<T>()), T(pi<T>() - e[1]), T(e[2] + pi<T>())}}, T(4) * tol<T>());
    }
  }
  // The same angles through each setter by hand: the argument order of every function.
  btQuaternion a;
  a.setEuler(T(0.3), T(-0.5), T(0.7));  // yaw about y, pitch about x, roll about z
  expect_same_rotation(orientcheck::backends::bullet_detail::from_bt<T>(a),
                       about(Axis::y, T(0.3)) * about(Axis::x, T(-0.5)) * about(Axis::z, T(0.7)));
  btMatrix3x3 m;
  m.setEulerYPR(T(0.3), T(-0.5), T(0.7));  // documented "YXZ", computed Rz(yaw) Ry(pitch) Rx(roll)
  expect_same_rotation(orientcheck::backends::bullet_detail::quat_of<T>(m),
                       about(Axis::z, T(0.3)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.7)));
  m.setEulerZYX(T(0.3), T(-0.5), T(0.7));  // (eulerX, eulerY, eulerZ): x first, then y, then z
  expect_same_rotation(orientcheck::backends::bullet_detail::quat_of<T>(m),
                       about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3)));
}

BULLET_TEST(SlerpEndpointsMidpointAndShortestPath) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1U);
  const auto& slerp = ms[0];
  EXPECT_TRUE(slerp.traits.shortest_path);
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2), z45 = about(Axis::z, pi<T>() / 4);
  expect_quat(slerp.fn(id, z90, T(0)), id);
  expect_quat(slerp.fn(id, z90, T(0.5)), z45);
  expect_quat(slerp.fn(id, z90, T(1)), z90);
  // p·q < 0: Bullet blends towards −q (btQuaternion.h:592-594), the short way, so the components are
  // those of +z90's path.
  const Quat<T> neg = -z90;
  expect_quat(slerp.fn(id, neg, T(0)), id);
  expect_quat(slerp.fn(id, neg, T(0.5)), z45);
  expect_quat(slerp.fn(id, neg, T(1)), z90);
}

BULLET_TEST(RotationBetweenVectors) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_same_rotation(B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)}), z90);
  // Non-unit inputs: shortestArcQuatNormalize2 normalizes them itself.
  expect_same_rotation(B::rotation_between(Vec3<T>{T(3), T(0), T(0)}, Vec3<T>{T(0), T(5), T(0)}), z90);
  // Opposite vectors: a half turn about an axis perpendicular to them.
  const Quat<T> h = B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(-1), T(0), T(0)});
  expect_vec(orient::rotate(h, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
}

#if defined(BT_USE_DOUBLE_PRECISION)  // float has no nearest_rotation (bullet.hpp: polarDecompose is out of line)
BULLET_TEST(NearestRotationIsThePolarFactor) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  const Mat3<T> r = orient::matrix_from_quat(asymmetric<T>());
  expect_matrix(B::nearest_rotation(r), r);
  // R·diag(1.1, 0.9, 1) = R·H: the orthogonal factor is R (the symmetric one, H, is the diagonal).
  // To 1e-6 only: polarDecompose stops at its default tolerance 1e-4 (btPolarDecomposition.h), which
  // leaves about 2e-10 in double — a library limitation the catalogue reports, not a mapping error.
  const Mat3<T> m = r * Mat3<T>::from_rows({T(1.1), T(0), T(0)}, {T(0), T(0.9), T(0)}, {T(0), T(0), T(1)});
  const Mat3<T> u = B::nearest_rotation(m);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_NEAR(u.m[i][j], r.m[i][j], T(1e-6)) << i << "," << j;
}
#endif

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
BULLET_TEST(DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::BulletBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

BULLET_TEST(RotationVectorIsTheShortLogarithm) {
  using T = TypeParam;
  using B = orientcheck::backends::BulletBackend<T>;
  // 90° about z: (0, 0, π/2). A few ε: 2 acos(w) at w = cos(π/4) amplifies w's rounding by 2/sin(π/4).
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_vec(B::to_rotation_vector(z90), Vec3<T>{T(0), T(0), pi<T>() / 2});
  // −q: calculateDiffAxisAngleQuaternion takes orn1.nearest(identity), so the same short vector
  // (not 3π/2 about −z, as getAngle/getAxis of −q give).
  expect_vec(B::to_rotation_vector(-z90), Vec3<T>{T(0), T(0), pi<T>() / 2});
  // The identity: orn0 == orn1 exactly gives angVel = 0 (btTransformUtil.h:94-97).
  expect_vec(B::to_rotation_vector(Quat<T>::identity()), Vec3<T>{T(0), T(0), T(0)});
  // A generic rotation: orient's rotation vector of the same q (length < π), to 4·16 ε since its
  // angle comes from acos (see above) and is multiplied into each component.
  const Quat<T> g = asymmetric<T>();
  const Vec3<T> r = B::to_rotation_vector(g), want = orient::rotation_vector_from_quat(g);
  EXPECT_NEAR(r.x, want.x, T(4) * tol<T>());
  EXPECT_NEAR(r.y, want.y, T(4) * tol<T>());
  EXPECT_NEAR(r.z, want.z, T(4) * tol<T>());
  expect_same_rotation(orient::quat_from_rotation_vector(r), g);
}

// api_functions() (backend.hpp, ApiFunction): well formed, every wrapped_by names what the backend
// has, every header line names the function, and every capability is claimed.
BULLET_TEST(ApiFunctionsAreConsistentWithTheBackend) {
  using B = orientcheck::backends::BulletBackend<TypeParam>;
  orientcheck::adapter_test::expect_api_functions_consistent<B>();
  // The mapped functions by name (a swap of two entries would pass the generic check).
  const auto api = B::api_functions();
  const auto wrapped = [&api](const std::string& function) {
    for (const auto& f : api)
      if (f.function == function) return f.wrapped_by;
    return std::string("(not listed)");
  };
  EXPECT_EQ(wrapped("btQuaternion::slerp(const btQuaternion& q, const btScalar& t)"), "interpolate[slerp]");
  EXPECT_EQ(wrapped("quatRotate(const btQuaternion& rotation, const btVector3& v)"), "rotate");
  EXPECT_EQ(wrapped("btMatrix3x3::setEulerZYX(eulerX, eulerY, eulerZ)"),
            "euler.to_quat[extrinsic xyz]; euler.to_quat[extrinsic xyz #2]");  // both solutions of getEulerZYX
#if defined(BT_USE_DOUBLE_PRECISION)
  EXPECT_EQ(wrapped("polarDecompose(const btMatrix3x3& a, btMatrix3x3& u, btMatrix3x3& h)"), "nearest_rotation");
#else
  EXPECT_EQ(wrapped("polarDecompose(const btMatrix3x3& a, btMatrix3x3& u, btMatrix3x3& h)"), "");
#endif
}

}  // namespace
