// Unit tests of the tf2 adapter (backends/tf2.hpp) on known rotations, in tf2's only scalar type,
// double. They pin the mapping of tf2's conventions onto orient's ((x, y, z, w) constructor,
// Hamilton product, row-stored matrices, the meaning of every Euler function, slerp direction) so
// that a property failure against tf2 is tf2's and not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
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
#include "backends/tf2.hpp"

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

template <class T>
class Tf2Adapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;
TYPED_TEST_SUITE(Tf2Adapter, Scalars);

/// Angles equal modulo 2π, component by component.
template <class T>
void expect_angles(const EulerAngles<T>& got, const EulerAngles<T>& want, T tolerance) {
  for (std::size_t i = 0; i < 3; ++i) {
    const T d = std::remainder(T(got[i] - want[i]), T(2) * pi<T>());
    EXPECT_LE(std::fabs(d), tolerance) << "angle " << i << ": got " << got[i] << ", want " << want[i];
  }
}

TYPED_TEST(Tf2Adapter, VersionAndPrecision) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  EXPECT_EQ(B::version(), "0.7.6");  // /usr/share/tf2/package.xml
  EXPECT_EQ(B::name, "tf2");
  EXPECT_TRUE((std::is_same_v<tf2Scalar, double>));
}

TYPED_TEST(Tf2Adapter, StorageOrderRoundTripsComponentByComponent) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  // Distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up would permute them.
  const T r = std::sqrt(T(30));
  expect_quat(B::normalize(Quat<T>{T(1), T(2), T(3), T(4)}), Quat<T>{T(1) / r, T(2) / r, T(3) / r, T(4) / r});
  // inverse() is the conjugate (Quaternion.h:259): the inverse of a UNIT quaternion, tested on one.
  const Quat<T> q = asymmetric<T>();
  expect_quat(B::inverse(q), Quat<T>{q.w, -q.x, -q.y, -q.z});
  expect_quat(B::inverse(q), orient::inverse(q));
}

TYPED_TEST(Tf2Adapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);  // Hamilton: ij = k (JPL: −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
  // A general product, against orient's.
  const Quat<T> a = asymmetric<T>(), b = about(Axis::y, T(0.4));
  expect_quat(B::multiply(a, b), a * b);
}

TYPED_TEST(Tf2Adapter, MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z.
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

TYPED_TEST(Tf2Adapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  const Mat3<T> m = B::to_matrix(q);
  expect_vec(B::matrix_apply(m, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_matrix(m, Mat3<T>::from_rows({T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)}));
}

TYPED_TEST(Tf2Adapter, MatrixLayoutOfAnAsymmetricRotation) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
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

TYPED_TEST(Tf2Adapter, AxisAngleOfQAndOfMinusQ) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  const Quat<T> q = B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2);
  expect_quat(q, Quat<T>{std::sqrt(T(0.5)), T(0), T(0), std::sqrt(T(0.5))});
  const AxisAngle<T> aa = B::to_axis_angle(q);
  expect_vec(aa.axis, Vec3<T>{T(0), T(0), T(1)});
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  // getAngle() = 2 acos(w) ∈ [0, 2π] (Quaternion.h:230): −q gives 3π/2 about −z, the same rotation.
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

TYPED_TEST(Tf2Adapter, EveryEulerConventionMatchesOrient) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 4U);
  // The identified meanings (tf2.hpp, euler_conventions()).
  EXPECT_TRUE(cs[0].sequence == EulerSequence::intrinsic(Y, X, Z));  // Quaternion::setEuler
  EXPECT_TRUE(cs[1].sequence == EulerSequence::extrinsic(X, Y, Z));  // Quaternion::setRPY, Matrix3x3::getRPY
  EXPECT_TRUE(cs[2].sequence == EulerSequence::intrinsic(Z, Y, X));  // Matrix3x3::setEulerYPR/getEulerYPR
  EXPECT_TRUE(cs[3].sequence == EulerSequence::extrinsic(X, Y, Z));  // Matrix3x3::setRPY/getRPY(2)
  EXPECT_FALSE(static_cast<bool>(cs[0].from_quat));
  EXPECT_FALSE(cs[3].canonical_ranges);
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
    } else {  // getRPY solution 2: the twin triple (a0 + π, π − a1, a2 + π)
      expect_angles(got, EulerAngles<T>{{T(e[0] + pi<T>()), T(pi<T>() - e[1]), T(e[2] + pi<T>())}}, T(4) * tol<T>());
    }
  }
  // The same angles through each setter by hand: the argument order of every function.
  namespace td = orientcheck::backends::tf2_detail;
  tf2::Quaternion a;
  a.setEuler(T(0.3), T(-0.5), T(0.7));  // yaw about y, pitch about x, roll about z
  expect_same_rotation(td::from_tf2(a), about(Axis::y, T(0.3)) * about(Axis::x, T(-0.5)) * about(Axis::z, T(0.7)));
  a.setRPY(T(0.3), T(-0.5), T(0.7));  // roll about x first, then pitch about y, then yaw about z (fixed axes)
  expect_same_rotation(td::from_tf2(a), about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3)));
  tf2::Matrix3x3 m;
  m.setEulerYPR(T(0.3), T(-0.5), T(0.7));  // Rz(yaw) Ry(pitch) Rx(roll)
  expect_same_rotation(td::quat_of(m), about(Axis::z, T(0.3)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.7)));
  m.setRPY(T(0.3), T(-0.5), T(0.7));
  expect_same_rotation(td::quat_of(m), about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3)));
}

TYPED_TEST(Tf2Adapter, SlerpEndpointsMidpointAndShortestPath) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1U);
  const auto& slerp = ms[0];
  EXPECT_TRUE(slerp.traits.shortest_path);
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2), z45 = about(Axis::z, pi<T>() / 4);
  expect_quat(slerp.fn(id, z90, T(0)), id);
  expect_quat(slerp.fn(id, z90, T(0.5)), z45);
  expect_quat(slerp.fn(id, z90, T(1)), z90);
  // p·q < 0: tf2 blends with −q (Quaternion.h:324-328), the short way, so the components are those
  // of +z90's path.
  const Quat<T> neg = -z90;
  expect_quat(slerp.fn(id, neg, T(0)), id);
  expect_quat(slerp.fn(id, neg, T(0.5)), z45);
  expect_quat(slerp.fn(id, neg, T(1)), z90);
}

TYPED_TEST(Tf2Adapter, RotationBetweenVectors) {
  using T = TypeParam;
  using B = orientcheck::backends::Tf2Backend<T>;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_same_rotation(B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)}), z90);
  // Non-unit inputs: tf2::shortestArcQuatNormalize2 normalizes them itself.
  expect_same_rotation(B::rotation_between(Vec3<T>{T(3), T(0), T(0)}, Vec3<T>{T(0), T(5), T(0)}), z90);
  // Opposite vectors: a half turn about an axis perpendicular to them.
  const Quat<T> h = B::rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(-1), T(0), T(0)});
  expect_vec(orient::rotate(h, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(Tf2Adapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::Tf2Backend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

TYPED_TEST(Tf2Adapter, ApiFunctionsAreWrappedOrGiveAReason) {
  orientcheck::adapter_test::expect_api_functions_consistent<orientcheck::backends::Tf2Backend<TypeParam>>();
}

}  // namespace
