// Unit tests of the cglm adapter (backends/cglm.hpp) on known rotations, in float (cglm's only
// scalar type): they pin the conversions (storage [x, y, z, w], Hamilton product, column-major
// matrices, the [X, Y, Z] angle slots of the Euler builders) before the catalogue is run against
// cglm. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/cglm.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;
using B = orientcheck::backends::CglmBackend;

template <class T>
class CglmAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float>;  // cglm computes in float only
TYPED_TEST_SUITE(CglmAdapter, Scalars);

TYPED_TEST(CglmAdapter, VersionIsTheInstalledOne) {
  static_assert(std::is_same_v<TypeParam, B::scalar>);
  EXPECT_EQ(B::version(), "0.8.8");
  EXPECT_EQ(B::name, "cglm");
}

TYPED_TEST(CglmAdapter, StorageIsXYZWWithTheRealPartLast) {
  using T = TypeParam;
  const Quat<T> q{T(0.5), T(-0.1), T(0.7), T(0.3)};  // four distinct components
  orientcheck::backends::cglm_detail::CVersor c = orientcheck::backends::cglm_detail::to_cglm(q);
  EXPECT_EQ(glm_quat_real(c.v), q.w);  // quat.h:352: q[3]
  vec3 imag;
  glm_quat_imag(c.v, imag);
  EXPECT_EQ(imag[0], q.x);
  EXPECT_EQ(imag[1], q.y);
  EXPECT_EQ(imag[2], q.z);
  // cglm's own identity (GLM_QUAT_IDENTITY_INIT {0, 0, 0, 1}) reads back as orient's identity.
  versor id;
  glm_quat_identity(id);
  expect_quat(orientcheck::backends::cglm_detail::from_cglm(id), Quat<T>::identity());
  // Round trip and a library operation that sees every slot: the conjugate keeps only w.
  expect_quat(orientcheck::backends::cglm_detail::from_cglm(c.v), q);
  const Quat<T> k = B::conjugate(q);
  EXPECT_EQ(k.w, q.w);
  EXPECT_EQ(k.x, -q.x);
  EXPECT_EQ(k.y, -q.y);
  EXPECT_EQ(k.z, -q.z);
}

TYPED_TEST(CglmAdapter, HamiltonProductAndOrder) {
  using T = TypeParam;
  const Quat<T> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  const Quat<T> k = B::multiply(i, j);
  EXPECT_EQ(k.w, T(0));
  EXPECT_EQ(k.x, T(0));
  EXPECT_EQ(k.y, T(0));
  EXPECT_EQ(k.z, T(1));  // JPL would give −k
  // multiply(a, b) applies b first: 90° about z, then 90° about x, maps x to z.
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2), x90 = about(Axis::x, pi<T>() / 2);
  expect_vec(B::rotate(B::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  // Agrees with orient's product on generic operands.
  const Quat<T> a = asymmetric<T>(), b = orient::normalized(Quat<T>{T(0.3), T(-0.6), T(0.1), T(0.7)});
  expect_quat(B::multiply(a, b), a * b);
  expect_quat(B::inverse(Quat<T>{T(2), T(0), T(0), T(0)}), Quat<T>{T(0.5), T(0), T(0), T(0)});
  expect_quat(B::multiply(B::inverse(b), b), Quat<T>::identity());
  expect_quat(B::normalize(Quat<T>{T(2), T(0), T(0), T(0)}), Quat<T>::identity());
}

TYPED_TEST(CglmAdapter, NinetyAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B::rotate_sandwich(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B::matrix_apply(B::to_matrix(q), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  const Vec3<T> p{T(0.2), T(-0.4), T(0.9)};
  expect_vec(B::rotate(asymmetric<T>(), p), orient::rotate(asymmetric<T>(), p));
  expect_vec(B::rotate_sandwich(asymmetric<T>(), p), orient::rotate(asymmetric<T>(), p));
}

TYPED_TEST(CglmAdapter, MatrixLayoutIsOrientsRowMajor) {
  using T = TypeParam;
  // R_x(90°) = [[1, 0, 0], [0, 0, −1], [0, 1, 0]] (rows): its column 1, the image of y, is z.
  const Mat3<T> rx = Mat3<T>::from_rows({1, 0, 0}, {0, 0, -1}, {0, 1, 0});
  expect_matrix(B::to_matrix(about(Axis::x, pi<T>() / 2)), rx);
  // An asymmetric rotation: a transposition (or a wrong storage order) changes the matrix.
  const Quat<T> a = asymmetric<T>();
  const Mat3<T> ma = orient::matrix_from_quat(a);
  expect_matrix(B::to_matrix(a), ma);
  expect_same_rotation(B::from_matrix(ma), a);
  const Vec3<T> v{T(0.3), T(-0.8), T(0.5)};
  expect_vec(B::matrix_apply(ma, v), ma * v);
  const Mat3<T> mz = orient::matrix_from_quat(about(Axis::z, T(0.4)));
  expect_matrix(B::matrix_multiply(ma, mz), ma * mz);
  expect_matrix(B::to_matrix(B::multiply(a, about(Axis::z, T(0.4)))), ma * mz);
}

TYPED_TEST(CglmAdapter, AxisAngleOfQAndMinusQ) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  EXPECT_NEAR(aa.angle, pi<T>() / 2, tol<T>());
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  expect_same_rotation(B::from_axis_angle(Vec3<T>{0, 0, 1}, pi<T>() / 2), q);
  // −q: glm_quat_angle = 2 atan2(|v|, w) = 3π/2 about −z, the same rotation.
  const orientcheck::AxisAngle<T> an = B::to_axis_angle(-q);
  EXPECT_NEAR(an.angle, T(3) * pi<T>() / 2, tol<T>());
  expect_vec(an.axis, Vec3<T>{0, 0, -1});
  expect_same_rotation(orient::quat_from_axis_angle(an.axis, an.angle), q);
  // A generic rotation round-trips.
  const Quat<T> a = asymmetric<T>();
  const orientcheck::AxisAngle<T> ag = B::to_axis_angle(a);
  expect_same_rotation(B::from_axis_angle(ag.axis, ag.angle), a);
  expect_same_rotation(orient::quat_from_axis_angle(ag.axis, ag.angle), a);
}

TYPED_TEST(CglmAdapter, EveryEulerConventionMatchesOrient) {
  using T = TypeParam;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 12U);  // 6 named builders + 6 glm_euler_by_order orders
  const EulerAngles<T> e{{T(0.3), T(-0.5), T(0.7)}};
  int with_extractor = 0;
  for (const auto& c : cs) {
    SCOPED_TRACE(std::string(orient::name(c.sequence)) + " [" + c.functions + "]");
    EXPECT_EQ(c.sequence.frame, orient::Frame::intrinsic);
    const Quat<T> want = orient::quat_from_euler(c.sequence, e);
    expect_same_rotation(c.to_quat(e), want);
    if (c.from_quat) {
      ++with_extractor;
      const EulerAngles<T> got = c.from_quat(want);
      for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;
    }
  }
  EXPECT_EQ(with_extractor, 1);  // glm_euler_angles (xyz) is cglm's only extractor
  // The slots: glm_euler_zyx takes [X, Y, Z] but means Rz(Z)·Ry(Y)·Rx(X).
  const Quat<T> zyx = about(Axis::z, T(0.7)) * about(Axis::y, T(-0.5)) * about(Axis::x, T(0.3));
  EXPECT_TRUE(cs[5].sequence == EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x));
  expect_same_rotation(cs[5].to_quat(EulerAngles<T>{{T(0.7), T(-0.5), T(0.3)}}), zyx);
}

TYPED_TEST(CglmAdapter, RotationBetweenXAndY) {
  using T = TypeParam;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_same_rotation(B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}), z90);
  // Non-unit inputs: the adapter normalizes them (glm_quat_from_vecs requires unit vectors).
  expect_same_rotation(B::rotation_between(Vec3<T>{3, 0, 0}, Vec3<T>{0, 5, 0}), z90);
}

TYPED_TEST(CglmAdapter, InterpolatorsAtZeroHalfAndOne) {
  using T = TypeParam;
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, pi<T>() / 2), z45 = about(Axis::z, pi<T>() / 4);
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 4U);
  for (const auto& m : ms) {
    SCOPED_TRACE(m.name);
    // The 90° pair (p·q > 0): every method passes through 45° about z.
    expect_same_rotation(m.fn(id, z90, T(0)), id);
    expect_same_rotation(m.fn(id, z90, T(1)), z90);
    expect_same_rotation(orient::normalized(m.fn(id, z90, T(0.5))), z45);
    if (m.traits.normalizes) {
      EXPECT_NEAR(orient::norm(m.fn(id, z90, T(0.5))), T(1), tol<T>());
    }
    // A pair with p·q < 0 (−z90 is the same rotation as z90).
    const Quat<T> nq = -z90;
    expect_same_rotation(m.fn(id, nq, T(0)), id);
    expect_same_rotation(m.fn(id, nq, T(1)), z90);
    const Quat<T> mid = orient::normalized(m.fn(id, nq, T(0.5)));
    if (m.traits.shortest_path) {
      expect_same_rotation(mid, z45);  // slerp (flips from), nlerp (flips to): the short arc
    } else {
      // lerp, lerpc: the long way, the as-given midpoint (135° about −z), far from z45.
      expect_same_rotation(mid, orient::slerp(id, nq, T(0.5), orient::Path::as_given));
      EXPECT_GT(orient::angle_between(mid, z45), T(1));
    }
  }
  // How each takes the short arc: glm_quat_slerp negates FROM (quat.h:701-704), so for p·q < 0 its
  // result at t = 0 is −p (the same rotation; its 4D path starts at −p), while glm_quat_nlerp
  // negates TO (quat.h:673) and starts at p itself.
  ASSERT_EQ(ms[0].name, "slerp");
  ASSERT_EQ(ms[1].name, "nlerp");
  expect_quat(ms[0].fn(id, -z90, T(0)), -id);
  expect_quat(ms[1].fn(id, -z90, T(0)), id);
  expect_quat(ms[1].fn(id, -z90, T(1)), z90);
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(CglmAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

TYPED_TEST(CglmAdapter, TransformsScaleAndRotateThenTranslateAndComposeRightFirst) {
  using T = TypeParam;
  const T half = pi<T>() / T(2);
  orientcheck::Transform<T> a;
  a.translation = Vec3<T>{T(1), T(2), T(3)};
  a.rotation = about(Axis::z, half);
  a.scale = T(2);
  // p ↦ s·rotate(r, p) + t (T·R·S, column vectors): x ↦ 2y + t.
  expect_vec(B::transform_apply(a, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(1), T(4), T(3)});
  orientcheck::Transform<T> b;
  b.translation = Vec3<T>{T(0), T(0), T(1)};
  b.rotation = about(Axis::x, half);
  b.scale = T(0.5);
  // compose(a, b) = glm_mul(A, B) applies b first: x ↦ (0.5, 0, 1) ↦ 2·(0, 0.5, 1) + (1, 2, 3).
  const orientcheck::Transform<T> ab = B::transform_compose(a, b);
  expect_vec(B::transform_apply(ab, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(1), T(3), T(5)});
  // Read back by glm_decompose + glm_mat4_quat: rotation r_a r_b, scale s_a s_b, translation.
  expect_same_rotation(ab.rotation, a.rotation * b.rotation);
  EXPECT_NEAR(ab.scale, T(1), tol<T>());
  expect_vec(ab.translation, Vec3<T>{T(1), T(2), T(5)});
  // An asymmetric rotation survives the mat4 round trip (a transposition would invert it).
  orientcheck::Transform<T> c;
  c.rotation = asymmetric<T>();
  expect_same_rotation(B::transform_compose(c, orientcheck::Transform<T>{}).rotation, c.rotation);
  const orientcheck::Transform<T> ai = B::transform_inverse(a);
  expect_vec(B::transform_apply(ai, Vec3<T>{T(1), T(4), T(3)}), Vec3<T>{T(1), T(0), T(0)});
  EXPECT_NEAR(ai.scale, T(0.5), tol<T>());
  expect_same_rotation(ai.rotation, orient::conjugate(a.rotation));
}

TYPED_TEST(CglmAdapter, ApiFunctionsAreWrappedOrGiveAReason) {
  expect_api_functions_consistent<B>({"rotate_sandwich"});  // glm_quat_mul and glm_quat_inv, each listed under its own capability
}

}  // namespace
