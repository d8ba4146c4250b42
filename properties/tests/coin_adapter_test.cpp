// Unit tests of the Coin3D adapter (backends/coin.hpp) on known rotations, in float (SbRotation /
// SbMatrix) and double (SbDPRotation / SbDPMatrix): they pin every probed convention (storage order,
// the normalizing constructor, Open Inventor's "a then b" product, the row-vector matrix layout,
// axis–angle range, transforms, getTransform as polar decomposition, factor being a stub) before the
// catalogue is run against Coin. CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include <orient/axis_angle.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/transform.hpp>

#include "adapter_test_support.hpp"
#include "backends/coin.hpp"

namespace {

using orient::Axis;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Transform;
using orientcheck::Vec3;
using orientcheck::adapter_test::about;
using orientcheck::adapter_test::asymmetric;
using orientcheck::adapter_test::expect_matrix;
using orientcheck::adapter_test::expect_quat;
using orientcheck::adapter_test::expect_same_rotation;
using orientcheck::adapter_test::expect_vec;
using orientcheck::adapter_test::pi;
using orientcheck::adapter_test::tol;
namespace cd = orientcheck::backends::coin_detail;

template <class T>
class CoinAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CoinAdapter, Scalars);

template <class T>
T half_pi() {
  return pi<T>() / T(2);
}

TYPED_TEST(CoinAdapter, StorageIsRealPartLastAndTheConstructorNormalizes) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  using Rot = typename B::Rot;
  // 90° about z stores (x, y, z, w) = (0, 0, sin 45°, cos 45°).
  const Rot z90(typename B::Vec(0, 0, 1), half_pi<T>());
  const T* s = z90.getValue();
  EXPECT_NEAR(s[2], std::sqrt(T(0.5)), tol<T>());
  EXPECT_NEAR(s[3], std::sqrt(T(0.5)), tol<T>());
  EXPECT_EQ(s[0], T(0));
  // The (q0, q1, q2, q3) constructor is (x, y, z, w), and it normalizes: (w = 2) is stored as w = 1.
  const Quat<T> back = cd::from_coin<T>(Rot(T(0), T(0), T(0), T(2)));
  expect_quat(back, Quat<T>::identity());
  expect_quat(B::normalize(Quat<T>{0, 3, 0, 4}), Quat<T>{0, T(0.6), 0, T(0.8)});
  // setValue(q0, q1, q2, q3) is the same normalizing assignment.
  Rot r;
  r.setValue(T(0), T(3), T(0), T(4));  // (x, y, z, w): orient's (w, x, y, z) = (0.8, 0, 0.6, 0)
  expect_quat(cd::from_coin<T>(r), Quat<T>{T(0.8), 0, T(0.6), 0});
  // The asymmetric test rotation round-trips through the conversion.
  expect_quat(cd::from_coin<T>(cd::to_coin(asymmetric<T>())), asymmetric<T>());
}

TYPED_TEST(CoinAdapter, CoinProductIsReversedHamilton) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  using Rot = typename B::Rot;
  // Coin's own i * j is −k (Hamilton j·i); i *= j is the same.
  const Rot i(T(1), T(0), T(0), T(0)), j(T(0), T(1), T(0), T(0));
  EXPECT_NEAR(cd::from_coin<T>(i * j).z, T(-1), tol<T>());
  Rot ie = i;
  ie *= j;
  EXPECT_NEAR(cd::from_coin<T>(ie).z, T(-1), tol<T>());
  // The adapter's multiply is Hamilton: ij = k (JPL would give −k).
  expect_quat(B::multiply(Quat<T>{0, 1, 0, 0}, Quat<T>{0, 0, 1, 0}), Quat<T>{0, 0, 0, 1});
  // multiply(a, b) applies b first: 90° about z, then 90° about x, maps x to z.
  const Quat<T> z90 = about(Axis::z, half_pi<T>()), x90 = about(Axis::x, half_pi<T>());
  expect_vec(B::rotate(B::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  expect_same_rotation(B::multiply(asymmetric<T>(), z90), asymmetric<T>() * z90);
}

TYPED_TEST(CoinAdapter, NinetyAboutZMapsXToYAndAxisAngleRange) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  const Quat<T> q = about(Axis::z, half_pi<T>());
  expect_vec(B::rotate(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B::matrix_apply(B::to_matrix(q), Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_same_rotation(B::from_axis_angle(Vec3<T>{0, 0, 1}, half_pi<T>()), q);
  // The axis is normalized by the constructor.
  expect_same_rotation(B::from_axis_angle(Vec3<T>{0, 0, 2}, half_pi<T>()), q);
  const orientcheck::AxisAngle<T> aa = B::to_axis_angle(q);
  EXPECT_NEAR(aa.angle, half_pi<T>(), tol<T>());
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  // No flip for w < 0: −(90° about z) is 270° about −z (angle in [0, 2π]); the identity's axis is z.
  const orientcheck::AxisAngle<T> neg = B::to_axis_angle(-q);
  EXPECT_NEAR(neg.angle, T(3) * half_pi<T>(), T(4) * tol<T>());  // 4 × 16 ε: acos-type angle of size 3π/2
  expect_vec(neg.axis, Vec3<T>{0, 0, -1});
  const orientcheck::AxisAngle<T> id = B::to_axis_angle(Quat<T>::identity());
  EXPECT_EQ(id.angle, T(0));
  expect_vec(id.axis, Vec3<T>{0, 0, 1});
  // Round trip of an asymmetric rotation.
  const orientcheck::AxisAngle<T> a = B::to_axis_angle(asymmetric<T>());
  expect_same_rotation(B::from_axis_angle(a.axis, a.angle), asymmetric<T>());
}

TYPED_TEST(CoinAdapter, MatrixLayoutIsTransposedRowVectors) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  // R_x(90°) = [[1, 0, 0], [0, 0, −1], [0, 1, 0]] (rows, column vectors): its column 1, the image of y, is z.
  const Quat<T> x90 = about(Axis::x, half_pi<T>());
  expect_matrix(B::to_matrix(x90), Mat3<T>::from_rows({1, 0, 0}, {0, 0, -1}, {0, 1, 0}));
  // Coin stores it transposed: row 1 is the image of y, (0, 0, 1).
  typename B::Mat m;
  cd::to_coin(x90).getValue(m);
  EXPECT_NEAR(m[1][2], T(1), tol<T>());
  EXPECT_NEAR(m[2][1], T(-1), tol<T>());
  // An asymmetric rotation against orient's matrix, and back.
  const Quat<T> a = asymmetric<T>();
  const Mat3<T> r = orient::matrix_from_quat(a);
  expect_matrix(B::to_matrix(a), r);
  expect_same_rotation(B::from_matrix(r), a);
  expect_vec(B::matrix_apply(r, Vec3<T>{1, 2, 3}), orient::rotate(a, Vec3<T>{1, 2, 3}));
  // matrix_multiply(A, B) = A·B (B first); Coin's own Mx * Mz applies Mx first.
  const Quat<T> z90 = about(Axis::z, half_pi<T>());
  const Mat3<T> ab = B::matrix_multiply(orient::matrix_from_quat(x90), orient::matrix_from_quat(z90));
  expect_matrix(ab, orient::matrix_from_quat(x90 * z90));
  expect_vec(B::matrix_apply(ab, Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  // setRotate gives the same matrix as getValue(SbMatrix&); multMatrixVec applies the inverse rotation.
  typename B::Mat sr, gv;
  sr.setRotate(cd::to_coin(a));
  cd::to_coin(a).getValue(gv);
  expect_matrix(cd::from_coin_mat<T>(sr), cd::from_coin_mat<T>(gv));
  typename B::Vec dst;
  cd::to_coin(r).multMatrixVec(typename B::Vec(1, 2, 3), dst);
  expect_vec(cd::from_coin_vec<T>(dst), orient::rotate(orient::conjugate(a), Vec3<T>{1, 2, 3}));
}

TYPED_TEST(CoinAdapter, InverseInvertAndScaleAngle) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  const Quat<T> a = asymmetric<T>();
  expect_quat(B::inverse(a), orient::conjugate(a));
  typename B::Rot r = cd::to_coin(a);
  r.invert();
  expect_quat(cd::from_coin<T>(r), B::inverse(a));
  // scaleAngle(0.5) of 90° about z is 45° about z.
  typename B::Rot s = cd::to_coin(about(Axis::z, half_pi<T>()));
  s.scaleAngle(T(0.5));
  expect_same_rotation(cd::from_coin<T>(s), about(Axis::z, half_pi<T>() / T(2)));
}

TYPED_TEST(CoinAdapter, RotationFromXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  const Quat<T> z90 = about(Axis::z, half_pi<T>());
  expect_same_rotation(B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{0, 1, 0}), z90);
  expect_same_rotation(B::rotation_between(Vec3<T>{3, 0, 0}, Vec3<T>{0, 5, 0}), z90);
  // Antiparallel: a half turn that maps x to −x.
  expect_vec(B::rotate(B::rotation_between(Vec3<T>{1, 0, 0}, Vec3<T>{-1, 0, 0}), Vec3<T>{1, 0, 0}),
             Vec3<T>{-1, 0, 0});
}

TYPED_TEST(CoinAdapter, TransformsScaleRotateTranslateAndComposeBFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  Transform<T> a;
  a.translation = Vec3<T>{1, 2, 3};
  a.rotation = about(Axis::z, half_pi<T>());
  a.scale = T(2);
  // s R p + t: x ↦ 2 (0, 1, 0) + (1, 2, 3).
  expect_vec(B::transform_apply(a, Vec3<T>{1, 0, 0}), Vec3<T>{1, 4, 3});
  Transform<T> b;
  b.translation = Vec3<T>{0, 0, 1};
  b.rotation = about(Axis::x, half_pi<T>());
  b.scale = T(0.5);
  const Vec3<T> p{1, 2, 3};
  const Transform<T> ab = B::transform_compose(a, b);
  // 4 × 16 ε relative to the size of the values (|result| ≈ 4): a composition and two applications.
  const Vec3<T> want = orient::apply(a, orient::apply(b, p)), got = B::transform_apply(ab, p);
  for (const auto& [g, w] : {std::pair{got.x, want.x}, std::pair{got.y, want.y}, std::pair{got.z, want.z}})
    EXPECT_NEAR(g, w, T(4) * tol<T>() * T(4));
  EXPECT_NEAR(ab.scale, T(1), T(4) * tol<T>());  // 4 × 16 ε: the decomposed product of two scales
  expect_same_rotation(ab.rotation, a.rotation * b.rotation);
  const Transform<T> ai = B::transform_inverse(a);
  EXPECT_NEAR(ai.scale, T(0.5), T(4) * tol<T>());  // 4 × 16 ε: a 4×4 inverse and a decomposition
  expect_same_rotation(ai.rotation, orient::conjugate(a.rotation));
  const Vec3<T> back = B::transform_apply(ai, B::transform_apply(a, p));
  for (const auto& [g, w] : {std::pair{back.x, p.x}, std::pair{back.y, p.y}, std::pair{back.z, p.z}})
    EXPECT_NEAR(g, w, T(4) * tol<T>() * T(4));  // 4 × 16 ε of |values| ≈ 4, as above
}

TYPED_TEST(CoinAdapter, NearestRotationIsGetTransformsPolarFactorAndFactorIsAStub) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  // A rotation perturbed by a few percent: the polar factor is orient's nearest_rotation.
  Mat3<T> m = orient::matrix_from_quat(asymmetric<T>());
  m.m[0][1] += T(0.01);
  m.m[2][0] -= T(0.02);
  m.m[1][1] *= T(1.03);
  expect_matrix(B::nearest_rotation(m), orient::nearest_rotation(m));
  // A rotation is its own nearest rotation.
  const Mat3<T> r = orient::matrix_from_quat(asymmetric<T>());
  expect_matrix(B::nearest_rotation(r), r);
  // SbMatrix::factor returns FALSE for a rotation matrix (a stub in this libCoin).
  typename B::Mat fr, fu, proj;
  typename B::Vec fs, ft;
  EXPECT_FALSE(cd::to_coin(r).factor(fr, fs, fu, ft, proj));
}

TYPED_TEST(CoinAdapter, SlerpEndpointsMidpointAndShortestPath) {
  using T = TypeParam;
  using B = orientcheck::backends::CoinBackend<T>;
  const auto ms = B::interpolators();
  ASSERT_EQ(ms.size(), 1U);
  const auto& s = ms[0];
  const Quat<T> p = Quat<T>::identity(), q = about(Axis::z, half_pi<T>());
  const Quat<T> q45 = about(Axis::z, half_pi<T>() / T(2));
  expect_same_rotation(s.fn(p, q, T(0)), p);
  expect_same_rotation(s.fn(p, q, T(1)), q);
  expect_same_rotation(s.fn(p, q, T(0.5)), q45);
  // Toward −q the midpoint is still +45° about z.
  expect_same_rotation(s.fn(p, -q, T(0.5)), q45);
  const Quat<T> a = asymmetric<T>();
  expect_same_rotation(s.fn(a, a * q, T(0.5)), a * q45);
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent): nearest_rotation is composed (its getTransform entry is wrapped by transform_compose).
TYPED_TEST(CoinAdapter, ApiFunctionsAreWrappedOrExplained) {
  using B = orientcheck::backends::CoinBackend<TypeParam>;
  EXPECT_GT(B::api_functions().size(), 40U);  // a floor, not a tolerance: the inventory has 45 to 57 entries
  orientcheck::adapter_test::expect_api_functions_consistent<B>({"nearest_rotation"});
}

TYPED_TEST(CoinAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::CoinBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

}  // namespace
