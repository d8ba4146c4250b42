// Tests of orient/quat.hpp, for every scalar type.
#include <orient/quat.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class QuatTest : public ::testing::Test {};
TYPED_TEST_SUITE(QuatTest, ScalarTypes, ScalarNames);

// The seed's slide 32: 90° about z is (cos 45°, 0, 0, sin 45°) and takes x to y.
TYPED_TEST(QuatTest, NinetyDegreesAboutZ) {
  using T = TypeParam;
  const T h = math::sqrt(T(0.5));
  const Quat<T> q{h, T(0), T(0), h};
  // 4ε: sqrt(0.5) is correctly rounded and each output is a short sum of rounded products.
  EXPECT_TRUE(near(rotate(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)}, ulps<T>(4)));
  EXPECT_TRUE(near(rotate_sandwich(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)}, ulps<T>(4)));
  EXPECT_TRUE(near(rotate(q, Vec3<T>{T(0), T(0), T(1)}), Vec3<T>{T(0), T(0), T(1)}, ulps<T>(4)));
}

TYPED_TEST(QuatTest, HamiltonProductTable) {
  using T = TypeParam;
  const Quat<T> one{T(1), T(0), T(0), T(0)}, i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)},
      k{T(0), T(0), T(0), T(1)};
  // Exact: products of 0 and ±1.
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);
  EXPECT_EQ(i * j, k);   // Hamilton: ij = k (JPL would give −k)
  EXPECT_EQ(j * i, -k);  // non-commutative
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
}

// The seed's slide 40: q1·(q0·p·q0⁻¹)·q1⁻¹ = (q1·q0)·p·(q1·q0)⁻¹, i.e. q1·q0 applies q0 first.
TYPED_TEST(QuatTest, ConcatenationOrderAppliesRightFactorFirst) {
  using T = TypeParam;
  const T h = math::sqrt(T(0.5));
  const Quat<T> q0{h, h, T(0), T(0)};  // 90° about x
  const Quat<T> q1{h, T(0), T(0), h};  // 90° about z
  const Vec3<T> p{T(0), T(1), T(0)};
  // x-rotation takes y to z; z-rotation leaves z alone. The other order would give -x... then z->?:
  // z-rotation takes y to −x, x-rotation leaves −x alone.
  // 8ε: two rotations, each a few rounded operations on values ≤ 1.
  EXPECT_TRUE(near(rotate(q1 * q0, p), Vec3<T>{T(0), T(0), T(1)}, ulps<T>(8)));
  EXPECT_TRUE(near(rotate(q1, rotate(q0, p)), rotate(q1 * q0, p), ulps<T>(8)));
  EXPECT_TRUE(near(rotate(q0 * q1, p), Vec3<T>{T(-1), T(0), T(0)}, ulps<T>(8)));
  EXPECT_TRUE(near(rotate_sandwich(q1 * q0, p), rotate_sandwich(q1, rotate_sandwich(q0, p)), ulps<T>(16)));
}

// The seed's slide 41: q and −q rotate a vector to the same place.
TYPED_TEST(QuatTest, NegatedQuaternionRotatesToSamePlace) {
  using T = TypeParam;
  const Quat<T> q = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const Vec3<T> p{T(1.5), T(-2), T(0.25)};
  // 16ε·|p|: two closed-form evaluations, each ~6 rounded steps on values of size |p| ≈ 2.5.
  EXPECT_TRUE(near(rotate(-q, p), rotate(q, p), ulps<T>(16 * 2.5)));
  EXPECT_TRUE(near(rotate_sandwich(-q, p), rotate(q, p), ulps<T>(32 * 2.5)));
  EXPECT_EQ(angle_between(q, -q), T(0));
}

TYPED_TEST(QuatTest, SandwichAndClosedFormAgree) {
  using T = TypeParam;
  const Quat<T> q = normalized(Quat<T>{T(-0.1), T(0.9), T(0.3), T(-0.4)});
  const Vec3<T> p{T(-3), T(0.5), T(2)};
  // 64ε·|p| (|p| ≈ 3.6): the sandwich is two quaternion products and an inverse (~20 rounded
  // steps); the closed form ~6.
  EXPECT_TRUE(near(rotate_sandwich(q, p), rotate(q, p), ulps<T>(64 * 3.6)));
}

TYPED_TEST(QuatTest, InverseOfNonUnitQuaternion) {
  using T = TypeParam;
  const Quat<T> q{T(2), T(-4), T(1), T(3)};  // |q|² = 30
  const Quat<T> inv = inverse(q);
  // 8ε: one product of two exact-ish 4-vectors, q·q⁻¹ has 4 products summed per component.
  EXPECT_TRUE(near(q * inv, Quat<T>::identity(), ulps<T>(8)));
  EXPECT_TRUE(near(inv * q, Quat<T>::identity(), ulps<T>(8)));
  // The inverse of a unit quaternion is its conjugate.
  const Quat<T> u = normalized(q);
  EXPECT_TRUE(near(inverse(u), conjugate(u), ulps<T>(4)));
}

TYPED_TEST(QuatTest, NormIsRobustAcrossTheRange) {
  using T = TypeParam;
  // The smallest positive value: a subnormal where T has them (MPFR has none: its min()).
  const T tiny = std::numeric_limits<T>::denorm_min() > T(0) ? std::numeric_limits<T>::denorm_min()
                                                              : std::numeric_limits<T>::min();
  const T huge = std::numeric_limits<T>::max() / T(4);
  // A quaternion of subnormals has a nonzero norm and normalizes to unit.
  const Quat<T> small{tiny, tiny, T(0), T(0)};
  EXPECT_GT(norm(small), T(0));
  EXPECT_TRUE(near(norm(normalized(Quat<T>{tiny, T(0), T(0), T(0)})), T(1), ulps<T>(2)));
  // Near overflow: |q|² would be Inf, the scaled norm is not.
  const Quat<T> big{huge, huge, T(0), T(0)};
  EXPECT_TRUE(math::isfinite(norm(big)));
  // 4ε: scaling by the largest component is exact up to one rounding per component.
  EXPECT_TRUE(near(norm(normalized(big)), T(1), ulps<T>(4)));
  EXPECT_TRUE(near(big * inverse(big), Quat<T>::identity(), ulps<T>(8)));
  // The inverse of a subnormal quaternion is not representable (1/|q| overflows); the smallest
  // quaternion whose inverse is: components 8/max.
  const Quat<T> smallest_invertible{T(T(8) / std::numeric_limits<T>::max()), T(0), T(0), T(0)};
  EXPECT_TRUE(near(smallest_invertible * inverse(smallest_invertible), Quat<T>::identity(), ulps<T>(8)));
}

// Bad input: every case has a documented result and a checked variant that reports it.
TYPED_TEST(QuatTest, BadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Quat<T> zero{T(0), T(0), T(0), T(0)};
  EXPECT_EQ(normalized(zero), Quat<T>::identity());
  EXPECT_EQ(normalized_checked(zero).error(), Error::zero_norm);
  EXPECT_TRUE(math::isnan(inverse(zero).w));
  EXPECT_EQ(inverse_checked(zero).error(), Error::zero_norm);
  const Quat<T> bad{nan, T(0), T(0), T(0)};
  EXPECT_TRUE(math::isnan(normalized(bad).w));
  EXPECT_EQ(normalized_checked(bad).error(), Error::non_finite);
  EXPECT_EQ(inverse_checked(Quat<T>{inf, T(0), T(0), T(0)}).error(), Error::non_finite);
  EXPECT_THROW((void)normalized_checked(bad).value(), BadAccess);
  // A NaN among zeros is not hidden by the scaling (the largest |component| is NaN, not 0).
  const Quat<T> nan_among_zeros{T(0), nan, T(0), T(0)};
  EXPECT_TRUE(math::isnan(norm(nan_among_zeros)));
  EXPECT_FALSE(isfinite(normalized(nan_among_zeros)));
  EXPECT_FALSE(isfinite(inverse(nan_among_zeros)));
  // Non-unit where unit is expected: the closed form is then not a rotation, the checked
  // variant says so, and the sandwich form rotates by normalized(q).
  const Quat<T> twice = T(2) * normalized(Quat<T>{T(1), T(1), T(0), T(0)});
  const Vec3<T> p{T(0), T(1), T(0)};
  EXPECT_EQ(rotate_checked(twice, p).error(), Error::not_unit);
  EXPECT_EQ(rotate_checked(Quat<T>::identity(), Vec3<T>{nan, T(0), T(0)}).error(), Error::non_finite);
  EXPECT_GT(norm(rotate(twice, p)), T(1.5));  // not length-preserving
  EXPECT_TRUE(near(rotate_sandwich(twice, p), rotate(normalized(twice), p), ulps<T>(16)));
  EXPECT_TRUE(rotate_checked(normalized(twice), p).has_value());
  // Subnormal components are ordinary finite input.
  const T sub = std::numeric_limits<T>::denorm_min() > T(0) ? std::numeric_limits<T>::denorm_min()
                                                             : std::numeric_limits<T>::min();
  EXPECT_TRUE(is_unit(normalized(Quat<T>{sub, sub, sub, sub})));
}

// Shrunk counterexamples of the property bad_input.non_unit_where_unit_expected: the sandwich
// rotation with a quaternion of extreme norm overflowed (|q|·|p| → Inf, then NaN) or lost bits
// to a subnormal q⁻¹. It now scales q first.
TYPED_TEST(QuatTest, SandwichWithExtremeNorms) {
  using T = TypeParam;
  const Quat<T> u = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const Vec3<T> p{T(0), T(0), T(-8)};
  for (int e : {std::numeric_limits<T>::max_exponent - 3, std::numeric_limits<T>::min_exponent + 2}) {
    const Quat<T> q = math::ldexp(T(1), e) * u;
    // 64ε·|p|: the sandwich (two products and an inverse) against the closed form.
    EXPECT_TRUE(near(rotate_sandwich(q, p), rotate(u, p), T(ulps<T>(64) * T(8)))) << e;
  }
}

// Angles: rotation_angle and angle_between are accurate at 0 and π, and blind to the sign.
TYPED_TEST(QuatTest, RotationAngleAtZeroAndPi) {
  using T = TypeParam;
  const Quat<T> half_turn{T(0), T(0), T(1), T(0)};
  EXPECT_TRUE(near(rotation_angle(half_turn), pi<T>(), ulps<T>(2)));
  EXPECT_TRUE(near(rotation_angle(-half_turn), pi<T>(), ulps<T>(2)));
  const T tiny = eps<T>();  // far below √ε: 2·acos(w) would return 0 here, and tiny³ ≪ ε·tiny
  const Quat<T> small = normalized(Quat<T>{T(1), tiny, T(0), T(0)});
  EXPECT_TRUE(near(rotation_angle(small), T(2) * tiny, T(2) * tiny * ulps<T>(4)));
  EXPECT_TRUE(near(angle_between(Quat<T>::identity(), small), T(2) * tiny, T(2) * tiny * ulps<T>(4)));
}

}  // namespace
}  // namespace orient::test
