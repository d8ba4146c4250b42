// Tests of orient/axis_angle.hpp, for every scalar type.
#include <orient/axis_angle.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class AxisAngleTest : public ::testing::Test {};
TYPED_TEST_SUITE(AxisAngleTest, ScalarTypes, ScalarNames);

TYPED_TEST(AxisAngleTest, NinetyAboutZ) {
  using T = TypeParam;
  const Quat<T> q = quat_from_axis_angle(Vec3<T>{T(0), T(0), T(2)}, deg<T>(90));  // axis need not be unit
  const T h = math::sqrt(T(0.5));
  EXPECT_TRUE(near(q, Quat<T>{h, T(0), T(0), h}, ulps<T>(2)));
  EXPECT_TRUE(near(matrix_from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, deg<T>(90)), matrix_from_quat(q), ulps<T>(4)));
}

TYPED_TEST(AxisAngleTest, RoundTripAcrossAngles) {
  using T = TypeParam;
  const Vec3<T> axis = normalized(Vec3<T>{T(1), T(-2), T(0.5)});
  for (double a : {0.5, 1.0, 2.0, 3.0, 3.14159}) {
    const T angle = T(a);
    const AxisAngle<T> back = axis_angle_from_quat(quat_from_axis_angle(axis, angle));
    // 8ε relative: cos/sin of θ/2 each round once; atan2 of the parts is well-conditioned at
    // every angle (that is why it is used).
    EXPECT_TRUE(near(back.angle, angle, T(ulps<T>(8) * angle))) << a;
    EXPECT_TRUE(near(back.axis, axis, ulps<T>(8))) << a;
    const AxisAngle<T> from_m = axis_angle_from_matrix(matrix_from_axis_angle(axis, angle));
    EXPECT_TRUE(near(from_m.angle, angle, ulps<T>(16))) << a;
    EXPECT_TRUE(near(from_m.axis, axis, ulps<T>(32))) << a;
  }
}

// Near 0 the angle keeps full relative accuracy (acos-based code returns 0 or loses half the
// digits); near π the axis stays accurate (trace-based code divides by sin θ → 0).
TYPED_TEST(AxisAngleTest, AccurateNearZeroAndNearPi) {
  using T = TypeParam;
  const Vec3<T> axis = normalized(Vec3<T>{T(0.2), T(0.3), T(-0.9)});
  const T tiny = T(eps<T>() * T(1e-3));
  const AxisAngle<T> small = axis_angle_from_quat(quat_from_axis_angle(axis, tiny));
  EXPECT_TRUE(near(small.angle, tiny, T(ulps<T>(4) * tiny)));
  EXPECT_TRUE(near(small.axis, axis, ulps<T>(4)));
  const AxisAngle<T> small_m = axis_angle_from_matrix(matrix_from_axis_angle(axis, T(1e-3)));
  // Through a matrix, the entries hold the angle only to absolute ε: relative error ε/θ.
  EXPECT_TRUE(near(small_m.angle, T(1e-3), ulps<T>(8)));
  const T almost_pi = T(pi<T>() - T(1e-3));
  const AxisAngle<T> big = axis_angle_from_matrix(matrix_from_axis_angle(axis, almost_pi));
  EXPECT_TRUE(near(big.angle, almost_pi, ulps<T>(16)));
  EXPECT_TRUE(near(big.axis, axis, ulps<T>(32)));
  // Exactly π: q and −q give the same canonical axis–angle.
  const Quat<T> half_turn = quat_from_axis_angle(axis, pi<T>());
  const AxisAngle<T> p1 = axis_angle_from_quat(half_turn), p2 = axis_angle_from_quat(-half_turn);
  EXPECT_TRUE(near(p1.angle, p2.angle, ulps<T>(1)));
  EXPECT_TRUE(near(p1.axis, p2.axis, ulps<T>(1)));
}

// Found by the property axis_angle.angle_in_range_and_sign_blind (shrunk counterexample in float:
// q = (1, 0x1p-149, 0, -0x1.6a8p-140), i.e. x = 1 and z = -724 smallest subnormals). |v| is then
// subnormal and holds only ~10 significant bits, so v/|v| came out with |axis| = 1 + 2^-20 (float)
// or 1 + 2^-48 (double); the axis must be normalized from the scaled v instead. For a type without
// subnormals (MPFR) the same numbers at the smallest normal are harmless, and the test still holds.
TYPED_TEST(AxisAngleTest, AxisIsUnitForSubnormalVectorPart) {
  using T = TypeParam;
  const T tiny = std::numeric_limits<T>::has_denorm == std::denorm_present ? std::numeric_limits<T>::denorm_min()
                                                                            : (std::numeric_limits<T>::min)();
  const Quat<T> q{T(1), tiny, T(0), T(T(-724) * tiny)};
  for (const Quat<T>& p : {q, Quat<T>(-q)}) {
    const AxisAngle<T> aa = axis_angle_from_quat(p);
    // 4ε: a unit vector computed by one scaling and one division by a correctly rounded norm.
    EXPECT_TRUE(near(norm(aa.axis), T(1), ulps<T>(4))) << hex(aa.axis);
    // The direction of v, (1, 0, −724)/|·|, to the same 4ε.
    EXPECT_TRUE(near(aa.axis, normalized(Vec3<T>{T(1), T(0), T(-724)}), ulps<T>(4))) << hex(aa.axis);
    EXPECT_GT(aa.angle, T(0));
  }
}

TYPED_TEST(AxisAngleTest, AngleOfQAndMinusQAgreeAndLieInZeroPi) {
  using T = TypeParam;
  const Quat<T> q = normalized(Quat<T>{T(-0.3), T(0.5), T(0.7), T(-0.2)});  // w < 0: angle > π as given
  const AxisAngle<T> a = axis_angle_from_quat(q), b = axis_angle_from_quat(-q);
  EXPECT_EQ(a.angle, b.angle);
  EXPECT_EQ(a.axis, b.axis);
  EXPECT_GE(a.angle, T(0));
  EXPECT_LE(a.angle, pi<T>());
}

TYPED_TEST(AxisAngleTest, RotationVector) {
  using T = TypeParam;
  const Vec3<T> r{T(0.4), T(-1.0), T(0.8)};
  // 8ε·|r|: norm, sinc, cos each round once or twice.
  EXPECT_TRUE(near(rotation_vector_from_quat(quat_from_rotation_vector(r)), r, ulps<T>(8 * 1.4)));
  EXPECT_TRUE(near(rotation_vector_from_matrix(matrix_from_rotation_vector(r)), r, ulps<T>(32)));
  EXPECT_EQ(quat_from_rotation_vector(Vec3<T>{}), Quat<T>::identity());
  const T sub = std::numeric_limits<T>::denorm_min() > T(0) ? std::numeric_limits<T>::denorm_min()
                                                             : std::numeric_limits<T>::min();
  const Quat<T> q = quat_from_rotation_vector(Vec3<T>{T(T(4) * sub), T(0), T(0)});  // x = 2·sub
  EXPECT_EQ(q.w, T(1));
  EXPECT_GT(q.x, T(0));  // a subnormal rotation vector is not lost
}

TYPED_TEST(AxisAngleTest, BadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  EXPECT_EQ(quat_from_axis_angle(Vec3<T>{}, T(1)), Quat<T>::identity());
  EXPECT_EQ(quat_from_axis_angle_checked(Vec3<T>{}, T(1)).error(), Error::zero_norm);
  EXPECT_EQ(quat_from_axis_angle_checked(Vec3<T>{nan, T(0), T(0)}, T(1)).error(), Error::non_finite);
  EXPECT_EQ(quat_from_axis_angle_checked(Vec3<T>{T(1), T(0), T(0)}, nan).error(), Error::non_finite);
  EXPECT_FALSE(isfinite(quat_from_axis_angle(Vec3<T>{T(1), T(0), T(0)}, nan)));
  EXPECT_TRUE(math::isnan(axis_angle_from_quat(Quat<T>{nan, T(0), T(0), T(0)}).angle));
  EXPECT_EQ(axis_angle_from_matrix_checked(T(2) * Mat3<T>::identity()).error(), Error::not_orthogonal);
  const AxisAngle<T> id = axis_angle_from_quat(Quat<T>::identity());
  EXPECT_EQ(id.angle, T(0));
  EXPECT_EQ(id.axis, (Vec3<T>{T(1), T(0), T(0)}));
}

}  // namespace
}  // namespace orient::test
