// Tests of orient/two_vectors.hpp, for every scalar type.
#include <orient/two_vectors.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class TwoVectorsTest : public ::testing::Test {};
TYPED_TEST_SUITE(TwoVectorsTest, ScalarTypes, ScalarNames);

// Checks that q maps v1's direction onto v2's, is unit, and is minimal (axis ⟂ both).
template <class T>
void expect_minimal_rotation(const Vec3<T>& v1, const Vec3<T>& v2, const T& tol) {
  const Quat<T> q = rotation_between(v1, v2);
  EXPECT_TRUE(near(norm(q), T(1), ulps<T>(4))) << hex(v1) << " " << hex(v2);
  EXPECT_TRUE(near(rotate(q, normalized(v1)), normalized(v2), tol)) << hex(v1) << " " << hex(v2);
  const Vec3<T> axis = q.vec();
  EXPECT_TRUE(near(dot(axis, normalized(v1)), T(0), tol)) << hex(v1) << " " << hex(v2);
  EXPECT_TRUE(near(dot(axis, normalized(v2)), T(0), tol)) << hex(v1) << " " << hex(v2);
}

TYPED_TEST(TwoVectorsTest, GenericPairs) {
  using T = TypeParam;
  // 16ε: normalizations, one half-way vector, one rotation; all well-conditioned here.
  expect_minimal_rotation(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)}, ulps<T>(16));
  expect_minimal_rotation(Vec3<T>{T(3), T(-1), T(2)}, Vec3<T>{T(-0.5), T(4), T(1)}, ulps<T>(16));
  const T h = math::sqrt(T(0.5));
  EXPECT_TRUE(near(rotation_between(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(5), T(0)}), Quat<T>{h, T(0), T(0), h},
                   ulps<T>(4)));
}

TYPED_TEST(TwoVectorsTest, NearlyParallelAndNearlyAntiparallel) {
  using T = TypeParam;
  const Vec3<T> v{T(0.6), T(0.8), T(0)};
  for (double d : {1e-3, 1e-6, 1e-12}) {
    const Vec3<T> w{T(T(0.6) - T(d)), T(T(0.8) + T(d)), T(d)};
    // Near parallel: everything well-conditioned, 16ε.
    expect_minimal_rotation(v, w, ulps<T>(16));
    // Near antiparallel: the mapping stays within a few ε thanks to the bisector correction
    // (see the header; without it the error was ~ε/d), and the axis stays orthogonal to v,
    // though its direction within the plane ⟂ v is ill-conditioned: 32ε.
    const Quat<T> q = rotation_between(v, -w);
    EXPECT_TRUE(near(rotate(q, normalized(v)), normalized(-w), ulps<T>(32))) << d;
    EXPECT_TRUE(near(dot(q.vec(), v), T(0), ulps<T>(32))) << d;
  }
}

TYPED_TEST(TwoVectorsTest, ExactlyAntiparallelIs180AboutOrthogonalAxis) {
  using T = TypeParam;
  const Vec3<T> v{T(0), T(0), T(2)};
  const Quat<T> q = rotation_between(v, -v);
  EXPECT_EQ(q.w, T(0));
  EXPECT_TRUE(near(dot(q.vec(), normalized(v)), T(0), ulps<T>(1)));
  EXPECT_TRUE(near(rotate(q, normalized(v)), normalized(-v), ulps<T>(4)));
  // Identical vectors: the identity.
  EXPECT_TRUE(near(rotation_between(v, v), Quat<T>::identity(), ulps<T>(1)));
}

TYPED_TEST(TwoVectorsTest, BadInput) {
  using T = TypeParam;
  const Vec3<T> zero{}, x{T(1), T(0), T(0)};
  EXPECT_EQ(rotation_between(zero, x), Quat<T>::identity());
  EXPECT_EQ(rotation_between(x, zero), Quat<T>::identity());
  EXPECT_EQ(rotation_between_checked(zero, x).error(), Error::zero_norm);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_FALSE(isfinite(rotation_between(Vec3<T>{nan, T(0), T(0)}, x)));
  EXPECT_EQ(rotation_between_checked(x, Vec3<T>{nan, T(0), T(0)}).error(), Error::non_finite);
  // Vectors of very different, extreme lengths are fine.
  const T tiny = std::numeric_limits<T>::min(), huge = std::numeric_limits<T>::max();
  expect_minimal_rotation(Vec3<T>{tiny, tiny, T(0)}, Vec3<T>{T(0), huge, T(0)}, ulps<T>(16));
}

}  // namespace
}  // namespace orient::test
