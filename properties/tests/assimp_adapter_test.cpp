// Unit tests of the assimp adapter (backends/assimp.hpp) on known rotations, in float and double:
// they pin the conversions (argument order (w, x, y, z), Hamilton product, row-major matrices,
// the argument order of the Euler constructor) before the catalogue is run against assimp.
// CTest label: conformance.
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
#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/assimp.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class AssimpAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(AssimpAdapter, Scalars);

template <class T>
using Backend = orientcheck::backends::AssimpBackend<T>;

TYPED_TEST(AssimpAdapter, VersionIsTheInstalledOne) {
  using B = Backend<TypeParam>;
  // Debian's 5.2.5~ds0 package reports 5.2.4 through aiGetVersion* (its library is libassimp.so.5.2.4).
  EXPECT_EQ(B::version().substr(0, 4), "5.2.");
  EXPECT_EQ(B::name, "assimp");
}

TYPED_TEST(AssimpAdapter, ArgumentOrderIsWXYZ) {
  using T = TypeParam;
  using B = Backend<T>;
  const Quat<T> q{T(0.5), T(-0.1), T(0.7), T(0.3)};  // four distinct components
  const aiQuaterniont<T> a = orientcheck::backends::assimp_detail::to_ai(q);
  EXPECT_EQ(a.w, q.w);
  EXPECT_EQ(a.x, q.x);
  EXPECT_EQ(a.y, q.y);
  EXPECT_EQ(a.z, q.z);
  // assimp's default quaternion is the identity (w = 1, quaternion.h:68).
  expect_quat(orientcheck::backends::assimp_detail::from_ai(aiQuaterniont<T>()), Quat<T>::identity());
  const Quat<T> k = B::conjugate(q);
  EXPECT_EQ(k.w, q.w);
  EXPECT_EQ(k.x, -q.x);
  EXPECT_EQ(k.y, -q.y);
  EXPECT_EQ(k.z, -q.z);
  expect_quat(B::normalize(Quat<T>{T(2), T(0), T(0), T(0)}), Quat<T>::identity());
}

TYPED_TEST(AssimpAdapter, HamiltonProductAndOrder) {
  using T = TypeParam;
  using B = Backend<T>;
  const Quat<T> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  const Quat<T> k = B::multiply(i, j);
  EXPECT_EQ(k.w, T(0));
  EXPECT_EQ(k.x, T(0));
  EXPECT_EQ(k.y, T(0));
  EXPECT_EQ(k.z, T(1));  // JPL would give −k
  // multiply(a, b) applies b first: 90° about z, then 90° about x, maps x to z.
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2), x90 = about(Axis::x, pi<T>() / 2);
  expect_vec(B::rotate(B::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  const Quat<T> a = asymmetric<T>(), b = orient::normalized(Quat<T>{T(0.3), T(-0.6), T(0.1), T(0.7)});
  expect_quat(B::multiply(a, b), a * b);
}

TYPED_TEST(AssimpAdapter, NinetyAboutZMapsXToY) {
  using T = TypeParam;
  using B = Backend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B::matrix_apply(B::to_matrix(q), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  const Vec3<T> p{T(0.2), T(-0.4), T(0.9)};
  expect_vec(B::rotate(asymmetric<T>(), p), orient::rotate(asymmetric<T>(), p));
}

TYPED_TEST(AssimpAdapter, MatrixLayoutIsOrientsRowMajor) {
  using T = TypeParam;
  using B = Backend<T>;
  const Mat3<T> rx = Mat3<T>::from_rows({1, 0, 0}, {0, 0, -1}, {0, 1, 0});  // R_x(90°), by rows
  expect_matrix(B::to_matrix(about(Axis::x, pi<T>() / 2)), rx);
  const Quat<T> a = asymmetric<T>();
  const Mat3<T> ma = orient::matrix_from_quat(a);
  expect_matrix(B::to_matrix(a), ma);  // a transposition would fail here
  expect_same_rotation(B::from_matrix(ma), a);
  const Vec3<T> v{T(0.3), T(-0.8), T(0.5)};
  expect_vec(B::matrix_apply(ma, v), ma * v);
  const Mat3<T> mz = orient::matrix_from_quat(about(Axis::z, T(0.4)));
  expect_matrix(B::matrix_multiply(ma, mz), ma * mz);
  expect_matrix(B::to_matrix(B::multiply(a, about(Axis::z, T(0.4)))), ma * mz);
}

TYPED_TEST(AssimpAdapter, AxisAngleOfQAndMinusQ) {
  using T = TypeParam;
  using B = Backend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  expect_same_rotation(B::from_axis_angle(Vec3<T>{0, 0, 1}, pi<T>() / 2), q);
  // −q: Decompose goes through the matrix, which is the same for q and −q.
  const orientcheck::AxisAngle<T> an = B::to_axis_angle(-q);
  expect_same_rotation(orient::quat_from_axis_angle(an.axis, an.angle), q);
  const Quat<T> a = asymmetric<T>();
  const orientcheck::AxisAngle<T> ag = B::to_axis_angle(a);
  EXPECT_NEAR(orient::norm(ag.axis), T(1), tol<T>());
  expect_same_rotation(B::from_axis_angle(ag.axis, ag.angle), a);
  expect_same_rotation(orient::quat_from_axis_angle(ag.axis, ag.angle), a);
}

TYPED_TEST(AssimpAdapter, EveryEulerConventionMatchesOrient) {
  using T = TypeParam;
  using B = Backend<T>;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 2U);
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  // Extrinsic x-y-z: R = Rz(0.7)·Ry(−0.5)·Rx(0.3).
  const Quat<T> want = about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3));
  for (const auto& c : cs) {
    SCOPED_TRACE(c.functions);
    EXPECT_TRUE(c.sequence == EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));
    expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
    expect_same_rotation(c.to_quat(e), want);
    if (c.from_quat) {
      const EulerAngles<T> got = c.from_quat(want);
      for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;
    }
  }
  EXPECT_TRUE(static_cast<bool>(cs[0].from_quat));  // Decompose inverts FromEulerAnglesXYZ
  // The constructor's own argument order: aiQuaterniont(roty, rotz, rotx).
  expect_same_rotation(orientcheck::backends::assimp_detail::from_ai(aiQuaterniont<T>(T(-0.5), T(0.7), T(0.3))), want);
}

TYPED_TEST(AssimpAdapter, RotationBetweenXAndY) {
  using T = TypeParam;
  using B = Backend<T>;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_same_rotation(B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}), z90);
  // Non-unit inputs: the adapter normalizes them (FromToMatrix requires normalized vectors).
  expect_same_rotation(B::rotation_between(Vec3<T>{3, 0, 0}, Vec3<T>{0, 5, 0}), z90);
}

TYPED_TEST(AssimpAdapter, InterpolateAtZeroHalfAndOne) {
  using T = TypeParam;
  using B = Backend<T>;
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2), z45 = about(Axis::z, pi<T>() / 4);
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1U);
  const auto& m = ms[0];
  expect_same_rotation(m.fn(id, z90, T(0)), id);
  expect_same_rotation(m.fn(id, z90, T(1)), z90);
  expect_same_rotation(m.fn(id, z90, T(0.5)), z45);
  EXPECT_NEAR(orient::norm(m.fn(id, z90, T(0.5))), T(1), tol<T>());
  // p·q < 0: Interpolate negates end, so it takes the short arc (shortest_path = true).
  const Quat<T> nq = -z90;
  expect_same_rotation(m.fn(id, nq, T(0)), id);
  expect_same_rotation(m.fn(id, nq, T(1)), z90);
  expect_same_rotation(m.fn(id, nq, T(0.5)), z45);
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(AssimpAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = Backend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

TYPED_TEST(AssimpAdapter, TransformsAreScaleRotateTranslateMatrices) {
  using T = TypeParam;
  using B = Backend<T>;
  using Tf = orientcheck::Transform<T>;
  // 90° about z, scale 2, translation (1, 2, 3): x ↦ 2y + t (scale, then rotation, then translation).
  const Tf a{Vec3<T>{T(1), T(2), T(3)}, about(Axis::z, pi<T>() / 2), T(2)};
  expect_vec(B::transform_apply(a, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(1), T(4), T(3)});
  expect_vec(B::transform_apply(a, Vec3<T>{T(0), T(0), T(1)}), Vec3<T>{T(1), T(2), T(5)});
  // compose(a, b) applies b first: b = 90° about x with translation (0, 0, 1).
  const Tf b{Vec3<T>{T(0), T(0), T(1)}, about(Axis::x, pi<T>() / 2), T(1)};
  const Tf ab = B::transform_compose(a, b);
  const Vec3<T> p{T(0.3), T(-1.2), T(0.5)};
  const auto close = [](const Vec3<T>& got, const Vec3<T>& want) {
    // 64 ε relative to |want| ≈ 6: a 4×4 product (or inverse), its decomposition and a re-assembly,
    // each a few roundings of values up to 6.
    const T t = T(64) * std::numeric_limits<T>::epsilon() * T(8);
    EXPECT_NEAR(got.x, want.x, t);
    EXPECT_NEAR(got.y, want.y, t);
    EXPECT_NEAR(got.z, want.z, t);
  };
  close(B::transform_apply(ab, p), orient::apply(a, orient::apply(b, p)));
  EXPECT_NEAR(ab.scale, T(2), T(4) * tol<T>());  // Decompose's column norm of 2·R: a few ε of 2
  expect_same_rotation(ab.rotation, a.rotation * b.rotation);
  const Tf ai = B::transform_inverse(a);
  close(B::transform_apply(ai, orient::apply(a, p)), p);
  EXPECT_NEAR(ai.scale, T(0.5), T(4) * tol<T>());  // 1/2 from the general inverse: a few ε
  expect_same_rotation(ai.rotation, orient::conjugate(a.rotation));
}

// api_functions() (backend.hpp, ApiFunction): well formed, every wrapped_by names what the backend
// has, every header line names the function, and every capability is claimed.
TYPED_TEST(AssimpAdapter, ApiFunctionsAreConsistentWithTheBackend) {
  expect_api_functions_consistent<Backend<TypeParam>>();
}

}  // namespace
