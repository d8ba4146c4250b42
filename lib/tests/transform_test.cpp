// Tests of orient/transform.hpp, for every scalar type.
#include <orient/transform.hpp>
#include <orient/quat_matrix.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class TransformTest : public ::testing::Test {};
TYPED_TEST_SUITE(TransformTest, ScalarTypes, ScalarNames);

template <class T>
Transform<T> sample_a() {
  return {{T(1), T(-2), T(0.5)}, normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}), T(2)};
}
template <class T>
Transform<T> sample_b() {
  return {{T(-0.25), T(3), T(1)}, normalized(Quat<T>{T(-0.9), T(0.1), T(0.05), T(-0.4)}), T(0.5)};
}

TYPED_TEST(TransformTest, ApplyScalesRotatesThenTranslates) {
  using T = TypeParam;
  const T h = math::sqrt(T(0.5));
  const Transform<T> a{{T(10), T(0), T(0)}, Quat<T>{h, T(0), T(0), h}, T(3)};
  // (1,0,0) → rotate 90° about z → (0,1,0) → ×3 → (0,3,0) → +t → (10,3,0).
  EXPECT_TRUE(near(apply(a, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(10), T(3), T(0)}, ulps<T>(40)));
}

// The seed's slide 53: rotation and scale act on the inner translation.
TYPED_TEST(TransformTest, ComposeAppliesRightFirst) {
  using T = TypeParam;
  const Transform<T> a = sample_a<T>(), b = sample_b<T>();
  const Vec3<T> p{T(0.7), T(-1.1), T(2.3)};
  // 64ε·|result| (≈ 10): two applications (~10 rounded steps each) against one composed.
  EXPECT_TRUE(near(apply(compose(a, b), p), apply(a, apply(b, p)), ulps<T>(64 * 10)));
  const Transform<T> c{{T(0), T(1), T(-1)}, normalized(Quat<T>{T(0.1), T(0.2), T(0.3), T(0.9)}), T(1.5)};
  // Associativity.
  EXPECT_TRUE(near(apply(compose(compose(a, b), c), p), apply(compose(a, compose(b, c)), p), ulps<T>(64 * 10)));
}

TYPED_TEST(TransformTest, InverseUndoes) {
  using T = TypeParam;
  const Transform<T> a = sample_a<T>();
  const Vec3<T> p{T(0.7), T(-1.1), T(2.3)};
  EXPECT_TRUE(near(apply(inverse(a), apply(a, p)), p, ulps<T>(64 * 4)));
  const Transform<T> id = compose(a, inverse(a));
  EXPECT_TRUE(near(id.translation, Vec3<T>{}, ulps<T>(64 * 4)));
  EXPECT_TRUE(same_rotation(id.rotation, Quat<T>::identity(), ulps<T>(8)));
  EXPECT_TRUE(near(id.scale, T(1), ulps<T>(1)));
}

TYPED_TEST(TransformTest, Matrix4MatchesApply) {
  using T = TypeParam;
  const Transform<T> a = sample_a<T>();
  const auto m = to_matrix4(a);
  const Vec3<T> p{T(0.7), T(-1.1), T(2.3)};
  const Vec3<T> via_m{T(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3]),
                      T(m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3]),
                      T(m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3])};
  EXPECT_TRUE(near(via_m, apply(a, p), ulps<T>(64 * 4)));
  EXPECT_EQ(m[3][3], T(1));
  EXPECT_EQ(m[3][0], T(0));
}

TYPED_TEST(TransformTest, BadInput) {
  using T = TypeParam;
  Transform<T> a = sample_a<T>();
  a.scale = T(0);
  EXPECT_EQ(inverse_checked(a).error(), Error::zero_norm);
  EXPECT_FALSE(math::isfinite(inverse(a).scale));
  a = sample_a<T>();
  a.rotation = T(2) * a.rotation;
  EXPECT_EQ(inverse_checked(a).error(), Error::not_unit);
  a = sample_a<T>();
  a.translation.y = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(inverse_checked(a).error(), Error::non_finite);
  EXPECT_TRUE(inverse_checked(sample_a<T>()).has_value());
}

}  // namespace
}  // namespace orient::test
