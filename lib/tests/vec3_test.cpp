// Tests of orient/vec3.hpp, for every scalar type.
#include <orient/vec3.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class Vec3Test : public ::testing::Test {};
TYPED_TEST_SUITE(Vec3Test, ScalarTypes, ScalarNames);

TYPED_TEST(Vec3Test, RightHandedCross) {
  using T = TypeParam;
  const Vec3<T> x{T(1), T(0), T(0)}, y{T(0), T(1), T(0)}, z{T(0), T(0), T(1)};
  EXPECT_EQ(cross(x, y), z);
  EXPECT_EQ(cross(y, z), x);
  EXPECT_EQ(cross(z, x), y);
  EXPECT_EQ(cross(y, x), -z);
  EXPECT_EQ(dot(x, y), T(0));
}

TYPED_TEST(Vec3Test, NormWithoutOverflowOrUnderflow) {
  using T = TypeParam;
  const T big = std::numeric_limits<T>::max() / T(2);
  EXPECT_TRUE(math::isfinite(norm(Vec3<T>{big, big, T(0)})));
  // 2ε: scaling is exact, sqrt and the final product round once each.
  EXPECT_TRUE(near(T(norm(Vec3<T>{big, big, T(0)}) / big), math::sqrt(T(2)), ulps<T>(2)));
  const T tiny = std::numeric_limits<T>::min();
  EXPECT_GT(norm(Vec3<T>{tiny, tiny, tiny}), T(0));
  EXPECT_TRUE(near(norm(normalized(Vec3<T>{tiny, T(0), tiny})), T(1), ulps<T>(2)));
  EXPECT_TRUE(near(norm(Vec3<T>{T(3), T(4), T(12)}), T(13), ulps<T>(13 * 2)));
}

TYPED_TEST(Vec3Test, BadInput) {
  using T = TypeParam;
  const Vec3<T> zero{};
  EXPECT_EQ(normalized(zero), zero);  // documented: no direction, zero stays zero
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_FALSE(isfinite(normalized(Vec3<T>{nan, T(1), T(0)})));
  EXPECT_TRUE(math::isnan(norm(Vec3<T>{nan, T(1), T(0)})));
  EXPECT_TRUE(math::isnan(norm(Vec3<T>{T(0), nan, T(0)})));  // not hidden among zeros
  EXPECT_FALSE(isfinite(normalized(Vec3<T>{T(0), nan, T(0)})));
  const T inf = std::numeric_limits<T>::infinity();
  EXPECT_FALSE(math::isfinite(norm(Vec3<T>{inf, T(1), T(0)})));
}

TYPED_TEST(Vec3Test, AnyOrthogonalIsUnitAndOrthogonal) {
  using T = TypeParam;
  for (const Vec3<T>& a : {Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(0), T(-1)}, normalized(Vec3<T>{T(1), T(2), T(3)})}) {
    const Vec3<T> o = any_orthogonal(a);
    EXPECT_TRUE(near(norm(o), T(1), ulps<T>(2)));
    EXPECT_TRUE(near(dot(a, o), T(0), ulps<T>(4)));  // 4ε: one cross and one dot of unit vectors
  }
}

}  // namespace
}  // namespace orient::test
