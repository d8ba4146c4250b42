// Unit tests of the Irrlicht adapter (backends/irrlicht.hpp) on known rotations, in float (Irrlicht's
// quaternion is f32 only): they pin every convention the adapter maps (argument and storage order,
// Irrlicht's reversed quaternion product, the row-vector matrix layout, the matrix product's order,
// axis–angle range, both Euler conventions, slerp's threshold) before the catalogue is run against
// Irrlicht. CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/irrlicht.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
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
namespace id = orientcheck::backends::irrlicht_detail;

template <class T>
class IrrlichtAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float>;  // the only type Irrlicht's quaternion has
TYPED_TEST_SUITE(IrrlichtAdapter, Scalars);

template <class T>
T half_pi() {
  return pi<T>() / T(2);
}

TYPED_TEST(IrrlichtAdapter, ArgumentAndStorageOrderIsRealPartLast) {
  // quaternion(x, y, z, w): the adapter's (w, x, y, z) = (1, 2, 3, 4) lands in W = 1, X = 2.
  const irr::core::quaternion q = id::to_irr(Quat<float>{1, 2, 3, 4});
  EXPECT_EQ(q.W, 1.0F);
  EXPECT_EQ(q.X, 2.0F);
  EXPECT_EQ(q.Y, 3.0F);
  EXPECT_EQ(q.Z, 4.0F);
  const Quat<float> back = id::from_irr(irr::core::quaternion(2, 3, 4, 1));
  EXPECT_EQ(back.w, 1.0F);
  EXPECT_EQ(back.x, 2.0F);
  EXPECT_EQ(back.z, 4.0F);
}

TYPED_TEST(IrrlichtAdapter, IrrlichtProductIsReversedHamiltonAndTimesEqualsIsNot) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  const irr::core::quaternion i(1, 0, 0, 0), j(0, 1, 0, 0);
  // Irrlicht's own i * j is −k (Hamilton j·i) ...
  const irr::core::quaternion ij = i * j;
  EXPECT_EQ(ij.Z, -1.0F);
  // ... while i *= j is +k (quaternion.h:327: *this = other * (*this)).
  irr::core::quaternion ie = i;
  ie *= j;
  EXPECT_EQ(ie.Z, 1.0F);
  // The adapter's multiply is Hamilton: ij = k exactly (JPL would give −k).
  const Quat<T> k = B::multiply(Quat<T>{0, 1, 0, 0}, Quat<T>{0, 0, 1, 0});
  EXPECT_EQ(k.w, T(0));
  EXPECT_EQ(k.x, T(0));
  EXPECT_EQ(k.y, T(0));
  EXPECT_EQ(k.z, T(1));
  // multiply(a, b) applies b first: 90° about z, then 90° about x, maps x to z.
  const Quat<T> z90 = about(Axis::z, half_pi<T>()), x90 = about(Axis::x, half_pi<T>());
  expect_vec(B::rotate(B::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  expect_quat(B::multiply(x90, z90), x90 * z90);
}

TYPED_TEST(IrrlichtAdapter, NinetyAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  const Quat<T> q = about(Axis::z, half_pi<T>());
  expect_vec(B::rotate(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B::matrix_apply(B::to_matrix(q), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_same_rotation(B::from_axis_angle(Vec3<T>{0, 0, 1}, half_pi<T>()), q);
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  EXPECT_NEAR(aa.angle, half_pi<T>(), tol<T>());
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  // Round trip of an asymmetric rotation through axis–angle.
  const Quat<T> a = asymmetric<T>();
  const orientcheck::AxisAngle<T> aa2 = B::to_axis_angle(a);
  expect_same_rotation(B::from_axis_angle(aa2.axis, aa2.angle), a);
}

TYPED_TEST(IrrlichtAdapter, AxisAngleRangeAndIdentityAxis) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  // 2 acosf(W) with no flip: −(90° about z) comes back as 270° about −z (angle in [0, 2π]).
  const orientcheck::AxisAngle<T> neg = B::to_axis_angle(-about(Axis::z, half_pi<T>()));
  EXPECT_NEAR(neg.angle, T(3) * half_pi<T>(), tol<T>());
  expect_vec(neg.axis, Vec3<T>{0, 0, -1});
  // The identity, and any rotation with |v| <= 1e-6 (ROUNDING_ERROR_f32), gives angle 0 about (0, 1, 0).
  const orientcheck::AxisAngle<T> id0 = B::to_axis_angle(Quat<T>::identity());
  EXPECT_EQ(id0.angle, T(0));
  expect_vec(id0.axis, Vec3<T>{0, 1, 0});
  const orientcheck::AxisAngle<T> tiny = B::to_axis_angle(about(Axis::x, T(1.5e-6)));  // |v| = 7.5e-7
  EXPECT_EQ(tiny.angle, T(0));
  expect_vec(tiny.axis, Vec3<T>{0, 1, 0});
}

TYPED_TEST(IrrlichtAdapter, MatrixLayoutIsTransposedRowVectors) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  // R_x(90°) = [[1, 0, 0], [0, 0, −1], [0, 1, 0]] (rows, column vectors): its column 1, the image of y, is z.
  const Quat<T> x90 = about(Axis::x, half_pi<T>());
  const Mat3<T> want = Mat3<T>::from_rows({1, 0, 0}, {0, 0, -1}, {0, 1, 0});
  expect_matrix(B::to_matrix(x90), want);
  // Irrlicht stores it transposed (row vectors): M(1, 2) = M[6] = +1, the image of y in row 1.
  const irr::core::matrix4 m = id::to_irr(x90).getMatrix();
  EXPECT_NEAR(m(1, 2), 1.0F, tol<T>());
  EXPECT_NEAR(m(2, 1), -1.0F, tol<T>());
  // An asymmetric rotation (a transposition would be a different matrix) against orient's.
  const Quat<T> a = asymmetric<T>();
  expect_matrix(B::to_matrix(a), orient::matrix_from_quat(a));
  expect_same_rotation(B::from_matrix(orient::matrix_from_quat(a)), a);
  expect_vec(B::matrix_apply(orient::matrix_from_quat(a), Vec3<T>{1, 2, 3}), orient::rotate(a, Vec3<T>{1, 2, 3}));
  // matrix_multiply(A, B) = A·B: B applied first.
  const Quat<T> z90 = about(Axis::z, half_pi<T>());
  const Mat3<T> ab = B::matrix_multiply(orient::matrix_from_quat(x90), orient::matrix_from_quat(z90));
  expect_matrix(ab, orient::matrix_from_quat(x90 * z90));
  expect_vec(B::matrix_apply(ab, Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  // Irrlicht's matrix product and its quaternion product compose in opposite orders:
  // getMatrix(p * q) = getMatrix(q) * getMatrix(p) in Irrlicht's own operators.
  const irr::core::quaternion ip = id::to_irr(a), iq = id::to_irr(z90);
  expect_matrix(id::from_irr((ip * iq).getMatrix()), id::from_irr(iq.getMatrix() * ip.getMatrix()));
}

TYPED_TEST(IrrlichtAdapter, UnwrappedMatrixFunctionsAreWhatApiFunctionsSays) {
  using T = TypeParam;
  const Quat<T> a = asymmetric<T>();
  const Mat3<T> r = orient::matrix_from_quat(a);
  // getMatrix_transposed is the transpose: the inverse rotation.
  irr::core::matrix4 t;
  id::to_irr(a).getMatrix_transposed(t);
  expect_matrix(id::from_irr(t), orient::transpose(r));
  // inverseRotateVect applies the transpose.
  irr::core::vector3df v(1, 2, 3);
  id::to_irr(r).inverseRotateVect(v);
  expect_vec(id::from_irr(v), orient::rotate(orient::conjugate(a), Vec3<T>{1, 2, 3}));
  // setRotationAxisRadians ("assuming left handed rotation") equals getMatrix(fromAngleAxis).
  const orient::AxisAngle<T> aa = orient::axis_angle_from_quat(a);
  irr::core::matrix4 ax;
  ax.setRotationAxisRadians(aa.angle, id::to_irr(aa.axis));
  expect_matrix(id::from_irr(ax), r);
  // setInverseRotationRadians is the transpose of setRotationRadians.
  irr::core::matrix4 e, ei;
  e.setRotationRadians(irr::core::vector3df(0.1F, 0.2F, 0.3F));
  ei.setInverseRotationRadians(irr::core::vector3df(0.1F, 0.2F, 0.3F));
  expect_matrix(id::from_irr(ei), orient::transpose(id::from_irr(e)));
  // buildRotateFromTo: x to y is 90° about z; for an antiparallel pair it returns −I (determinant −1,
  // not a rotation: cross product 0, "normalized" to 0, cos = −1), recorded here as measured.
  irr::core::matrix4 ft;
  ft.buildRotateFromTo(irr::core::vector3df(1, 0, 0), irr::core::vector3df(0, 1, 0));
  expect_matrix(id::from_irr(ft), orient::matrix_from_quat(about(Axis::z, half_pi<T>())));
  ft.buildRotateFromTo(irr::core::vector3df(1, 0, 0), irr::core::vector3df(-1, 0, 0));
  expect_matrix(id::from_irr(ft), Mat3<T>::from_rows({-1, 0, 0}, {0, -1, 0}, {0, 0, -1}));
}

TYPED_TEST(IrrlichtAdapter, InverseIsTheConjugateAndNormalizeScales) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  // makeInverse negates the vector part only: for |q| = 2 it is not q / |q|².
  const Quat<T> two{2, 0, 0, 0};
  expect_quat(B::inverse(two), two);
  expect_quat(B::conjugate(Quat<T>{1, 2, 3, 4}), Quat<T>{1, -2, -3, -4});
  expect_quat(B::normalize(Quat<T>{0, 3, 0, 4}), Quat<T>{0, T(0.6), 0, T(0.8)});
}

TYPED_TEST(IrrlichtAdapter, RotationFromXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  const Quat<T> z90 = about(Axis::z, half_pi<T>());
  expect_same_rotation(B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}), z90);
  // rotationFromTo normalizes its inputs itself.
  expect_same_rotation(B::rotation_between(Vec3<T>{3, 0, 0}, Vec3<T>{0, 5, 0}), z90);
  // Antiparallel: a half turn about an axis perpendicular to the source (x × v0 = 0, so y × v0).
  const Quat<T> h = B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{-1, 0, 0});
  expect_vec(B::rotate(h, Vec3<T>{1, 0, 0}), Vec3<T>{-1, 0, 0});
}

TYPED_TEST(IrrlichtAdapter, EulerConventionsIdentifiedNumerically) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 2U);
  // Both are extrinsic x-y-z with (x, y, z): R = Rz(0.3)·Ry(0.2)·Rx(0.1).
  const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}};
  const Quat<T> want = about(Axis::z, T(0.3)) * about(Axis::y, T(0.2)) * about(Axis::x, T(0.1));
  for (const auto& c : cs) {
    SCOPED_TRACE(c.functions);
    EXPECT_TRUE(c.sequence == EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));
    expect_same_rotation(c.to_quat(e), want);
    expect_same_rotation(c.to_quat(e), orient::quat_from_euler(c.sequence, e));
    const EulerAngles<T> got = c.from_quat(want);
    // 4 × 16 ε: the getters' atan2/asin of entries carrying a few ε (and a degrees round trip).
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(got[i], e[i], T(4) * tol<T>()) << i;
  }
  // The matrix getter returns [0, 2π): −0.1 about x comes back as 2π − 0.1.
  const Quat<T> neg = about(Axis::x, T(-0.1));
  EXPECT_NEAR(cs[0].from_quat(neg)[0], T(-0.1), T(4) * tol<T>());
  // 4 × 16 ε relative to 2π: the degrees getter's rounding at an angle of size 2π.
  EXPECT_NEAR(cs[1].from_quat(neg)[0], T(2) * pi<T>() - T(0.1), T(4) * tol<T>() * T(2) * pi<T>());
  // Not the intrinsic reading: Rx(0.1)·Ry(0.2)·Rz(0.3) differs by O(0.1) rad (0.01 rad separates an O(0.1)
  // convention error from float rounding, ~1e-6 rad).
  EXPECT_GT(orient::angle_between(cs[0].to_quat(e), orient::quat_from_euler(EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z), e)),
            T(0.01));
}

TYPED_TEST(IrrlichtAdapter, SlerpEndpointsMidpointAndThreshold) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 2U);
  const auto& slerp = ms[0];
  const auto& lerp = ms[1];
  EXPECT_EQ(slerp.name, "slerp");
  EXPECT_EQ(lerp.name, "lerp");
  const Quat<T> p = Quat<T>::identity(), q = about(Axis::z, half_pi<T>());
  // 90° apart: p·q = cos 45° < 0.95, the spherical branch.
  expect_same_rotation(slerp.fn(p, q, T(0)), p);
  expect_same_rotation(slerp.fn(p, q, T(1)), q);
  expect_quat(slerp.fn(p, q, T(0.5)), about(Axis::z, half_pi<T>() / T(2)));
  // Shortest path: toward −q the midpoint is still +45° about z (Irrlicht negates q1).
  expect_same_rotation(slerp.fn(p, -q, T(0.5)), about(Axis::z, half_pi<T>() / T(2)));
  // The threshold (.05) applies to the DOT PRODUCT: 20° apart (p·q = cos 10° > 0.95) slerp is
  // lerp for every t, not normalized: the midpoint has norm cos 5°.
  const Quat<T> q20 = about(Axis::z, T(20) * pi<T>() / T(180));
  const Quat<T> mid = slerp.fn(p, q20, T(0.5));
  expect_quat(mid, lerp.fn(p, q20, T(0.5)));
  EXPECT_NEAR(orient::norm(mid), std::cos(T(5) * pi<T>() / T(180)), tol<T>());
  // threshold 0 keeps the spherical branch up to p·q = 1, where sin θ = 0: 0 · (1/0) = NaN.
  irr::core::quaternion r;
  r.slerp(id::to_irr(p), id::to_irr(p), 0.5F, 0.0F);
  EXPECT_TRUE(std::isnan(r.W));
  // lerp: (1 − t) p + t q, not normalized, no flip.
  expect_quat(lerp.fn(p, q, T(0)), p);
  expect_quat(lerp.fn(p, q, T(1)), q);
  expect_quat(lerp.fn(p, q, T(0.5)), Quat<T>{(T(1) + q.w) / T(2), 0, 0, q.z / T(2)});
  expect_quat(lerp.fn(p, -q, T(1)), -q);
}

TYPED_TEST(IrrlichtAdapter, MatrixLerpIsElementwise) {
  using T = TypeParam;
  using B = orientcheck::backends::IrrlichtBackend<T>;
  const Mat3<T> a = orient::matrix_from_quat(Quat<T>::identity());
  const Mat3<T> b = orient::matrix_from_quat(about(Axis::z, half_pi<T>()));
  expect_matrix(B::lerp_matrices(a, b, T(0)), a);
  expect_matrix(B::lerp_matrices(a, b, T(1)), b);
  expect_matrix(B::lerp_matrices(a, b, T(0.5)), Mat3<T>::from_rows({T(0.5), T(-0.5), 0}, {T(0.5), T(0.5), 0}, {0, 0, 1}));
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent): conjugate is makeInverse, whose entry is wrapped by inverse.
TYPED_TEST(IrrlichtAdapter, ApiFunctionsAreWrappedOrExplained) {
  using B = orientcheck::backends::IrrlichtBackend<TypeParam>;
  EXPECT_GT(B::api_functions().size(), 40U);  // a floor, not a tolerance: the inventory has 45 to 57 entries
  orientcheck::adapter_test::expect_api_functions_consistent<B>({"conjugate"});
}

TYPED_TEST(IrrlichtAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::IrrlichtBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

}  // namespace
