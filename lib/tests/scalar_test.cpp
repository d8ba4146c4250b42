// Tests of orient/scalar.hpp: constants, math lookup and sinc, for every scalar type.
#include <orient/scalar.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class ScalarTest : public ::testing::Test {};
TYPED_TEST_SUITE(ScalarTest, ScalarTypes, ScalarNames);

TYPED_TEST(ScalarTest, PiIsCorrectlyRoundedInT) {
  using T = TypeParam;
  // sin(pi_T) = pi − pi_T to first order, so |sin(pi<T>())| < ulp(π)/2 = ε (π ∈ [2, 4)).
  EXPECT_LT(math::abs(math::sin(pi<T>())), eps<T>());
  EXPECT_TRUE(near(math::cos(pi<T>()), T(-1), ulps<T>(1)));
}

// MPFR must use its own sin, not std::sin through a conversion to double: at 100 digits,
// sin(1) agrees with the exact value far beyond double's 17 digits.
TEST(ScalarLookup, MultiprecisionUsesItsOwnFunctions) {
  const mpfr100 one(1);
  const mpfr100 s = math::sin(one);
  const mpfr100 ref("0.8414709848078965066525023216302989996225630607983710656727517099919104043912396689486397435430526958543");
  EXPECT_LT(math::abs(mpfr100(s - ref)), mpfr100("1e-95"));
}

TYPED_TEST(ScalarTest, DecimalConstantIsNearestT) {
  using T = TypeParam;
  const T k = ORIENT_CONSTANT(T, 0.7878088);
  // The constant is the nearest T to the decimal: within half an ulp of the exact decimal
  // (computed here in mpfr100, exact to 100 digits).
  const mpfr100 exact("0.7878088");
  const mpfr100 err = boost::multiprecision::abs(mpfr100(k) - exact);
  EXPECT_LE(err, mpfr100(eps<T>()) / 2);
}

TYPED_TEST(ScalarTest, SincAtZeroTinyAndModerate) {
  using T = TypeParam;
  EXPECT_EQ(math::sinc(T(0)), T(1));
  const T tiny = eps<T>();  // below the series threshold ε^(1/4) in every type
  EXPECT_TRUE(near(math::sinc(tiny), T(T(1) - tiny * tiny / T(6)), ulps<T>(1)));
  // Around the series threshold ε^(1/4) both branches agree to rounding (2ε: one or two roundings).
  const T th = math::sqrt(math::sqrt(eps<T>()));
  EXPECT_TRUE(near(math::sinc(T(th * T(0.999))), T(math::sin(T(th * T(0.999))) / T(th * T(0.999))), ulps<T>(2)));
  EXPECT_TRUE(near(math::sinc(T(1)), math::sin(T(1)), ulps<T>(1)));
}

TYPED_TEST(ScalarTest, WrapAngle) {
  using T = TypeParam;
  EXPECT_EQ(wrap_angle(pi<T>()), pi<T>());
  EXPECT_EQ(wrap_angle(T(-pi<T>())), pi<T>());  // −π maps to π: the range is (−π, π]
  EXPECT_EQ(wrap_angle(T(0.5)), T(0.5));
  // 3π/2 → −π/2: 4ε for the rounding of 2π and of 3π/2.
  EXPECT_TRUE(near(wrap_angle(T(T(3) * pi<T>() / T(2))), T(-pi<T>() / T(2)), ulps<T>(4)));
}

}  // namespace
}  // namespace orient::test
