// Tests of orient/nearest_rotation.hpp, for every scalar type.
#include <orient/nearest_rotation.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class NearestRotationTest : public ::testing::Test {};
TYPED_TEST_SUITE(NearestRotationTest, ScalarTypes, ScalarNames);

TYPED_TEST(NearestRotationTest, RotationIsUnchanged) {
  using T = TypeParam;
  for (const Quat<T>& q : {Quat<T>::identity(), normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}),
                           Quat<T>{T(0), T(0), T(1), T(0)}, normalized(Quat<T>{T(1e-4), T(1), T(1), T(-1)})}) {
    const Mat3<T> m = matrix_from_quat(q);
    // 16ε: K's top eigenvalue 3 is separated from the others (−1) by 4, so the eigenvector is
    // accurate to a few ε, and matrix_from_quat adds a few more.
    EXPECT_TRUE(near(nearest_rotation(m), m, ulps<T>(16))) << hex(q);
    EXPECT_TRUE(same_rotation(nearest_rotation_quat(m), q, ulps<T>(16))) << hex(q);
  }
}

TYPED_TEST(NearestRotationTest, PerturbedRotationGoesBackToIt) {
  using T = TypeParam;
  const Quat<T> q = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const Mat3<T> r = matrix_from_quat(q);
  // A symmetric perturbation S (R·(I + S)) is removed exactly by the polar factor: the nearest
  // rotation to R(I + S) with S symmetric and small is R.
  const Mat3<T> s = Mat3<T>::from_rows({T(1e-3), T(2e-3), T(0)}, {T(2e-3), T(-1e-3), T(5e-4)}, {T(0), T(5e-4), T(3e-3)});
  const Mat3<T> m = r * (Mat3<T>::identity() + s);
  EXPECT_TRUE(near(nearest_rotation(m), r, ulps<T>(32)));
  // Gram–Schmidt does not do that (it depends on the column order): it moves by O(|S|).
  const T gs_err = angle_between(quat_from_matrix(orthonormalized(m)), q);
  EXPECT_GT(gs_err, T(1e-4));
}

TYPED_TEST(NearestRotationTest, ReflectionGetsARotation) {
  using T = TypeParam;
  const Mat3<T> r = matrix_from_quat(normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}));
  Mat3<T> reflect = r;
  for (int i = 0; i < 3; ++i) reflect(i, 0) = T(-reflect(i, 0));
  const Mat3<T> fixed = nearest_rotation(reflect);
  EXPECT_TRUE(is_rotation(fixed));
  // The nearest rotation to R·diag(−1, 1, 1) is R·diag(−1, −1, 1)... or R·diag(−1, 1, −1): both
  // are at Frobenius distance 2, so the problem is degenerate and the checked form says so.
  EXPECT_EQ(nearest_rotation_checked(reflect).error(), Error::singular);
  // A reflection with a clear nearest rotation: diag(1, 1, −0.5) → identity.
  const Mat3<T> d = Mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(-0.5)});
  ASSERT_TRUE(nearest_rotation_checked(d).has_value());
  EXPECT_TRUE(near(*nearest_rotation_checked(d), Mat3<T>::identity(), ulps<T>(8)));
}

TYPED_TEST(NearestRotationTest, BadInput) {
  using T = TypeParam;
  EXPECT_TRUE(is_rotation(nearest_rotation(Mat3<T>::zero())));
  EXPECT_EQ(nearest_rotation_checked(Mat3<T>::zero()).error(), Error::singular);
  Mat3<T> nan = Mat3<T>::identity();
  nan(2, 1) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_FALSE(isfinite(nearest_rotation(nan)));
  EXPECT_EQ(nearest_rotation_checked(nan).error(), Error::non_finite);
  Mat3<T> inf = Mat3<T>::identity();
  inf(0, 0) = std::numeric_limits<T>::infinity();
  EXPECT_EQ(nearest_rotation_checked(inf).error(), Error::non_finite);
}

}  // namespace
}  // namespace orient::test
