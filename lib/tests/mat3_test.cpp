// Tests of orient/mat3.hpp, for every scalar type.
#include <orient/mat3.hpp>
#include <orient/quat_matrix.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class Mat3Test : public ::testing::Test {};
TYPED_TEST_SUITE(Mat3Test, ScalarTypes, ScalarNames);

template <class T>
Mat3<T> rot_z(const T& a) {
  return Mat3<T>::from_rows({math::cos(a), T(-math::sin(a)), T(0)}, {math::sin(a), math::cos(a), T(0)}, {T(0), T(0), T(1)});
}
template <class T>
Mat3<T> rot_x(const T& a) {
  return Mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), math::cos(a), T(-math::sin(a))}, {T(0), math::sin(a), math::cos(a)});
}

TYPED_TEST(Mat3Test, ProductTransposeDeterminantApply) {
  using T = TypeParam;
  const Mat3<T> a = Mat3<T>::from_rows({T(1), T(2), T(3)}, {T(0), T(1), T(4)}, {T(5), T(6), T(0)});
  EXPECT_EQ(determinant(a), T(1));  // exact small integers
  EXPECT_EQ(transpose(transpose(a)), a);
  EXPECT_EQ(a * Mat3<T>::identity(), a);
  const Vec3<T> v{T(1), T(-1), T(2)};
  EXPECT_EQ(apply(a, v), (Vec3<T>{T(5), T(7), T(-1)}));
  EXPECT_EQ(a.column(2), (Vec3<T>{T(3), T(4), T(0)}));
  // (AB)ᵀ = BᵀAᵀ, exact for integer matrices.
  const Mat3<T> b = Mat3<T>::from_rows({T(2), T(0), T(1)}, {T(1), T(3), T(0)}, {T(0), T(1), T(1)});
  EXPECT_EQ(transpose(a * b), transpose(b) * transpose(a));
  // Composition order: (A·B)·v = A·(B·v).
  EXPECT_EQ((a * b) * v, a * (b * v));
}

TYPED_TEST(Mat3Test, RotationChecks) {
  using T = TypeParam;
  const Mat3<T> r = rot_z(T(0.7)) * rot_x(T(-1.1));
  EXPECT_TRUE(is_rotation(r));
  EXPECT_TRUE(rotation_checked(r).has_value());
  Mat3<T> reflect = r;
  for (int i = 0; i < 3; ++i) reflect(i, 2) = T(-reflect(i, 2));
  EXPECT_EQ(rotation_checked(reflect).error(), Error::reflection);
  EXPECT_EQ(rotation_checked(T(1.01) * r).error(), Error::not_orthogonal);
  Mat3<T> nan = r;
  nan(1, 1) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(rotation_checked(nan).error(), Error::non_finite);
}

// The seed's slides 13–14: halfway between two rotation matrices, the element-wise lerp is not
// a rotation (its basis vectors are shorter); Gram–Schmidt repairs it to a rotation.
TYPED_TEST(Mat3Test, GramSchmidtRepairsLerpedMatrix) {
  using T = TypeParam;
  const Mat3<T> a = Mat3<T>::identity();
  const Mat3<T> b = rot_z(deg<T>(90));
  const Mat3<T> mid = T(0.5) * a + T(0.5) * b;
  EXPECT_FALSE(is_rotation(mid));
  EXPECT_TRUE(near(norm(mid.column(0)), math::sqrt(T(0.5)), ulps<T>(4)));  // shorter: cos 45°
  const Mat3<T> fixed = orthonormalized(mid);
  EXPECT_TRUE(is_rotation(fixed));
  // Here the repair happens to be exactly the halfway rotation (45° about z), by symmetry.
  EXPECT_TRUE(near(fixed, rot_z(deg<T>(45)), ulps<T>(8)));
}

TYPED_TEST(Mat3Test, GramSchmidtKeepsRotationsAndFixesReflections) {
  using T = TypeParam;
  const Mat3<T> r = rot_z(T(2.5)) * rot_x(T(0.3));
  // 8ε: normalizing already-unit columns and one cross product.
  EXPECT_TRUE(near(orthonormalized(r), r, ulps<T>(8)));
  Mat3<T> reflect = r;
  for (int i = 0; i < 3; ++i) reflect(i, 2) = T(-reflect(i, 2));
  EXPECT_TRUE(is_rotation(orthonormalized(reflect)));
}

TYPED_TEST(Mat3Test, GramSchmidtDegenerateInput) {
  using T = TypeParam;
  // Zero column 0 and parallel column 1: documented replacements, still a rotation.
  const Mat3<T> z = Mat3<T>::zero();
  EXPECT_TRUE(is_rotation(orthonormalized(z)));
  EXPECT_EQ(orthonormalized_checked(z).error(), Error::singular);
  const Mat3<T> par = Mat3<T>::from_columns({T(1), T(2), T(3)}, {T(2), T(4), T(6)}, {T(0), T(0), T(1)});
  EXPECT_TRUE(is_rotation(orthonormalized(par)));
  EXPECT_EQ(orthonormalized_checked(par).error(), Error::singular);
  Mat3<T> nan = Mat3<T>::identity();
  nan(0, 0) = std::numeric_limits<T>::quiet_NaN();
  EXPECT_FALSE(isfinite(orthonormalized(nan)));
  EXPECT_EQ(orthonormalized_checked(nan).error(), Error::non_finite);
  // Column 2 is replaced by c0 × c1, but a NaN or Inf there still propagates (found by the
  // bad-input probe of orient's documented result, bad_input.documented.non_finite_matrix[orthonormalize]).
  for (int row = 0; row < 3; ++row)
    for (const T& bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
      Mat3<T> m = Mat3<T>::identity();
      m(row, 2) = bad;
      EXPECT_FALSE(isfinite(orthonormalized(m))) << row;
    }
}

}  // namespace
}  // namespace orient::test
