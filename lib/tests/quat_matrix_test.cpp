// Tests of orient/quat_matrix.hpp, for every scalar type.
#include <orient/quat_matrix.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class QuatMatrixTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuatMatrixTest, ScalarTypes, ScalarNames);

template <class T>
std::vector<Quat<T>> sample_rotations() {
  const T h = math::sqrt(T(0.5));
  return {Quat<T>::identity(),
          {h, T(0), T(0), h},                                  // 90° about z
          {T(0), T(1), T(0), T(0)},                            // 180° about x: trace = −1
          {T(0), h, h, T(0)},                                  // 180° about (1,1,0)
          normalized(Quat<T>{T(1e-3), T(0.6), T(-0.8), T(0.1)}),  // near 180°
          normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}),
          normalized(Quat<T>{T(-0.9), T(0.1), T(0.05), T(-0.4)}),
          normalized(Quat<T>{T(1), T(1e-7), T(-2e-7), T(3e-8)})};  // near identity
}

TYPED_TEST(QuatMatrixTest, MatrixActsLikeQuaternion) {
  using T = TypeParam;
  const Vec3<T> p{T(0.3), T(-1.2), T(2)};
  for (const Quat<T>& q : sample_rotations<T>()) {
    const Mat3<T> m = matrix_from_quat(q);
    // 16ε·|p| (|p| ≈ 2.4): matrix entries carry ~3ε, the product sums three terms.
    EXPECT_TRUE(near(m * p, rotate(q, p), ulps<T>(16 * 2.4))) << hex(q);
    EXPECT_TRUE(is_rotation(m)) << hex(q);
  }
}

TYPED_TEST(QuatMatrixTest, RoundTripsIncludingNear180) {
  using T = TypeParam;
  for (const Quat<T>& q : sample_rotations<T>()) {
    // q → matrix → q: equal as rotations. 16ε: Shepperd's branch keeps the radicand ≥ 1, so the
    // error is a few ε in each component; angle_between measures it in radians.
    EXPECT_TRUE(same_rotation(quat_from_matrix(matrix_from_quat(q)), q, ulps<T>(16))) << hex(q);
    // matrix → q → matrix.
    const Mat3<T> m = matrix_from_quat(q);
    EXPECT_TRUE(near(matrix_from_quat(quat_from_matrix(m)), m, ulps<T>(16))) << hex(q);
  }
}

TYPED_TEST(QuatMatrixTest, ProductOrderMatchesMatrixProduct) {
  using T = TypeParam;
  const auto qs = sample_rotations<T>();
  for (const Quat<T>& a : qs)
    for (const Quat<T>& b : qs)
      // 24ε: both sides are ~3 rounded products deep.
      EXPECT_TRUE(near(matrix_from_quat(a * b), matrix_from_quat(a) * matrix_from_quat(b), ulps<T>(24)));
}

TYPED_TEST(QuatMatrixTest, NonUnitQuaternionGivesItsRotation) {
  using T = TypeParam;
  const Quat<T> q = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  EXPECT_TRUE(near(matrix_from_quat(T(3) * q), matrix_from_quat(q), ulps<T>(8)));
  EXPECT_TRUE(near(matrix_from_quat(T(1e-30) * q), matrix_from_quat(q), ulps<T>(8)));
}

TYPED_TEST(QuatMatrixTest, BadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_FALSE(isfinite(matrix_from_quat(Quat<T>{T(0), T(0), T(0), T(0)})));
  EXPECT_FALSE(isfinite(matrix_from_quat(Quat<T>{nan, T(0), T(0), T(0)})));
  Mat3<T> m = Mat3<T>::identity();
  m(0, 0) = nan;
  EXPECT_FALSE(isfinite(quat_from_matrix(m)));
  EXPECT_EQ(quat_from_matrix_checked(m).error(), Error::non_finite);
  EXPECT_EQ(quat_from_matrix_checked(T(2) * Mat3<T>::identity()).error(), Error::not_orthogonal);
  EXPECT_EQ(quat_from_matrix_checked(T(-1) * Mat3<T>::identity()).error(), Error::reflection);
  // Slightly non-orthogonal: the plain form still returns a unit quaternion near the rotation.
  Mat3<T> near_rot = matrix_from_quat(normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}));
  near_rot(0, 1) += T(1e-4);
  EXPECT_TRUE(is_unit(quat_from_matrix(near_rot)));
}

}  // namespace
}  // namespace orient::test
