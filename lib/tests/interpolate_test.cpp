// Tests of orient/interpolate.hpp, for every scalar type.
#include <orient/interpolate.hpp>

#include <array>
#include <span>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/mat3.hpp>
#include <orient/quat_matrix.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class InterpolateTest : public ::testing::Test {};
TYPED_TEST_SUITE(InterpolateTest, ScalarTypes, ScalarNames);

/// The 4D angle between a and b as given (no sign flip): 2·atan2(|a − b|, |a + b|), accurate at
/// 0 and π. For unit a, b it is acos(a·b) ∈ [0, π].
template <class T>
T angle4(const Quat<T>& a, const Quat<T>& b) {
  return T(T(2) * math::atan2(norm(a - b), norm(a + b)));
}

/// A few generic unit quaternions (no component special) to start from.
template <class T>
std::array<Quat<T>, 3> starts() {
  return {normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}), normalized(Quat<T>{T(-0.1), T(0.9), T(0.3), T(-0.4)}),
          Quat<T>::identity()};
}

/// q = rotation(axis, angle)·p: the rotation from p to q has the 3D angle `angle` (≤ π:
/// then p·q ≥ 0, the pair is "short").
template <class T>
Quat<T> rotated(const Quat<T>& p, const Vec3<T>& axis, const T& angle) {
  return quat_from_axis_angle(axis, angle) * p;
}

template <class T>
Vec3<T> generic_axis() {
  return normalized(Vec3<T>{T(1), T(2), T(-2)});
}

// ---- endpoints --------------------------------------------------------------------------

TYPED_TEST(InterpolateTest, EndpointsAreExact) {
  using T = TypeParam;
  for (const Quat<T>& p : starts<T>()) {
    for (const T& angle : {deg<T>(0.5), deg<T>(60), deg<T>(179), deg<T>(250), deg<T>(340)}) {
      // Angles beyond 180° give p·q < 0: there as_given and shortest differ.
      const Quat<T> q = rotated(p, generic_axis<T>(), angle);
      for (const Path path : {Path::as_given, Path::shortest}) {
        const Quat<T> q2 = path == Path::shortest ? shortest_path(p, q) : q;
        // Exact (documented): the weights are exactly 1 and 0 at t = 0 and t = 1.
        EXPECT_EQ(slerp(p, q, T(0), path), p);
        EXPECT_EQ(slerp(p, q, T(1), path), q2);
        EXPECT_EQ(slerp_textbook(p, q, T(0), path), p);
        EXPECT_EQ(slerp_textbook(p, q, T(1), path), q2);
        EXPECT_EQ(lerp(p, q, T(0), path), p);
        EXPECT_EQ(lerp(p, q, T(1), path), q2);
        // nlerp renormalizes the (rounded, unit to ~2ε) endpoint: 2ε for the rounding of the
        // reciprocal square root and the product, 2ε for the input's own |p|² − 1.
        EXPECT_TRUE(near(nlerp(p, q, T(0), path), p, ulps<T>(4)));
        EXPECT_TRUE(near(nlerp(p, q, T(1), path), q2, ulps<T>(4)));
      }
    }
  }
}

TYPED_TEST(InterpolateTest, ShortestPathChoosesNonNegativeDot) {
  using T = TypeParam;
  const Quat<T> p = starts<T>()[0];
  const Quat<T> q = rotated(p, generic_axis<T>(), deg<T>(300));  // p·q = cos 150° < 0
  EXPECT_LT(dot(p, q), T(0));
  EXPECT_EQ(shortest_path(p, q), -q);
  EXPECT_GE(dot(p, shortest_path(p, q)), T(0));
  EXPECT_EQ(shortest_path(p, -q), -q);  // already short: unchanged
}

// ---- slerp: constant angular velocity ---------------------------------------------------

// The defining property: the rotation angle from p to slerp(t) is t times the angle from p
// to q. Error budget (absolute, radians): slerp's weights carry a few ε (atan2, two sincs, a
// division), the weighted sum 2ε per component, so the result is within ≈ 6ε of the exact
// point; angle_between is ≈ 2·(4D distance) and adds its own ≈ 2ε, and the reference
// t·angle_between(p, q) ≈ 2ε more: about 16ε in all.
TYPED_TEST(InterpolateTest, SlerpHasConstantAngularVelocity) {
  using T = TypeParam;
  const T near_half_turn = T(pi<T>() - T(1e-6));  // 180° − 1e-6 rad: the edge of the short range
  for (const Quat<T>& p : starts<T>()) {
    for (const T& angle : {T(1e-3), T(0.5), T(1), T(2), T(3), near_half_turn}) {
      const Quat<T> q = rotated(p, generic_axis<T>(), angle);
      const T total = angle_between(p, q);
      for (const T& t : {T(0.1), T(0.25), T(0.5), T(0.75), T(0.9)}) {
        const Quat<T> s = slerp(p, q, t, Path::shortest);
        EXPECT_TRUE(near(angle_between(p, s), T(t * total), ulps<T>(16))) << "angle " << hex(angle) << " t " << hex(t);
        EXPECT_TRUE(near(angle_between(s, q), T(T(T(1) - t) * total), ulps<T>(16)));
        // Unit: ≈ 6ε in the components (above) gives |‖s‖² − 1| ≤ 12ε; 16ε.
        EXPECT_TRUE(near(norm2(s), T(1), ulps<T>(16)));
      }
    }
  }
}

// Tiny angles: ε·ε^¼ rad (2e-20 in double, 2e-9 in float, 1e-125 in MPFR), far below √ε, where
// acos(p·q) cannot see the angle at all (p·q rounds to 1). Starting from quaternions whose
// small components are representable (identity and j), the interpolated angle keeps full
// relative accuracy: the error budget of the test above holds *relative* to the angle (the
// sinc weights are exact to rounding here, and the small components carry relative errors of
// a few ε), so 16ε relative.
TYPED_TEST(InterpolateTest, SlerpIsRelativelyAccurateAtTinyAngles) {
  using T = TypeParam;
  const T tiny = T(eps<T>() * math::sqrt(math::sqrt(eps<T>())));
  const T h = T(tiny / T(2));
  const Quat<T> j{T(0), T(0), T(1), T(0)};
  const std::array<std::array<Quat<T>, 2>, 2> pairs = {{
      {Quat<T>::identity(), Quat<T>{math::cos(h), math::sin(h), T(0), T(0)}},  // tiny turn about x
      {j, Quat<T>{T(0), T(0), math::cos(h), math::sin(h)}},                      // exp(h·i)·j
  }};
  for (const auto& pq : pairs) {
    const Quat<T>& p = pq[0];
    const Quat<T>& q = pq[1];
    EXPECT_EQ(dot(p, q), T(1));  // the dot product cannot see the angle
    const T total = angle_between(p, q);
    EXPECT_TRUE(near(total, tiny, T(tiny * ulps<T>(4))));
    for (const T& t : {T(0.1), T(0.25), T(0.5), T(0.75), T(0.9)}) {
      const Quat<T> s = slerp(p, q, t, Path::shortest);
      EXPECT_TRUE(near(angle_between(p, s), T(t * total), T(t * total * ulps<T>(16)))) << "t " << hex(t);
    }
  }
}

// With Path::as_given and p·q < 0 (the obtuse branch, 4D angle > π/2): the 4D angle from p grows
// linearly, t·α, up to nearly antipodal pairs. Budget as above (16ε absolute), plus the
// conditioning of the plane near the antipode: u is accurate to ≈ ε/sin α (sin α ≥ 1e-4 here
// → 1e4·ε in direction, but a direction error does not change the angle from p to first order,
// only the plane; the angle and norm budgets stay 16ε).
TYPED_TEST(InterpolateTest, SlerpAsGivenTakesTheLongArcAtConstantSpeed) {
  using T = TypeParam;
  for (const Quat<T>& p : starts<T>()) {
    // 3D angles 200°..360° − 2e-4 rad: 4D angles 100°..π − 1e-4 rad.
    for (const T& angle : {deg<T>(200), deg<T>(270), deg<T>(350), T(T(2) * pi<T>() - T(2e-4))}) {
      const Quat<T> q = rotated(p, generic_axis<T>(), angle);
      ASSERT_LT(dot(p, q), T(0));
      const T alpha = angle4(p, q);
      for (const T& t : {T(0.1), T(0.25), T(0.5), T(0.75), T(0.9)}) {
        const Quat<T> s = slerp(p, q, t, Path::as_given);
        EXPECT_TRUE(near(angle4(p, s), T(t * alpha), ulps<T>(16))) << "angle " << hex(angle) << " t " << hex(t);
        EXPECT_TRUE(near(angle4(s, q), T(T(T(1) - t) * alpha), ulps<T>(16)));
        EXPECT_TRUE(near(norm2(s), T(1), ulps<T>(16)));
      }
    }
  }
}

// The textbook formula agrees with the robust one over the whole short range, small angles
// included (the brief's "away from small angles" is not needed: the ε fallback covers α ≲ √(2ε)
// and above it the weights barely depend on α). Budget: an error of ≈ 2ε in d = p·q' moves
// acos(d) by 2ε/sin α; the weights sin(tα)/sin α have |∂/∂α| ≤ 0.36·sin α on α ∈ (0, π/2]
// (maximum at α = π/2, t ≈ 0.55), so they move by ≤ 0.72ε; each evaluation is otherwise within
// ≈ 6ε of the exact point (see the velocity test): ≲ 14ε, so 16ε.
TYPED_TEST(InterpolateTest, TextbookSlerpAgreesWithRobustSlerpOnTheShortRange) {
  using T = TypeParam;
  for (const Quat<T>& p : starts<T>()) {
    for (const T& angle : {T(1e-6), T(1e-3), T(0.1), T(0.5), T(1), T(2), T(3), T(pi<T>() - T(1e-6))}) {
      const Quat<T> q = rotated(p, generic_axis<T>(), angle);
      for (const T& t : {T(0.1), T(0.25), T(0.5), T(0.75), T(0.9)}) {
        EXPECT_TRUE(near(slerp_textbook(p, q, t, Path::shortest), slerp(p, q, t, Path::shortest), ulps<T>(16)))
            << "angle " << hex(angle) << " t " << hex(t);
      }
    }
  }
}

// ---- the seed's slides 43, 49, 50 ---------------------------------------------------------

// Slide 43: lerp "cuts across the sphere" (not unit) and "moves faster in the middle".
TYPED_TEST(InterpolateTest, LerpIsNotUnitAndMovesFasterInTheMiddle) {
  using T = TypeParam;
  const Quat<T> p = starts<T>()[0];
  const T angle = deg<T>(120);
  const Quat<T> q = rotated(p, generic_axis<T>(), angle);
  // |lerp(½)|² = (1 + p·q)/2 = cos²(α/2), α = 60° the 4D angle: |lerp(½)| = cos 30° = 0.866.
  // 8ε: the lerp and its norm, a handful of roundings each.
  EXPECT_TRUE(near(norm(lerp(p, q, T(0.5), Path::shortest)), math::cos(deg<T>(30)), ulps<T>(8)));
  EXPECT_FALSE(is_unit(lerp(p, q, T(0.5), Path::shortest)));
  // Angle covered in t ∈ [0.4, 0.6]: the lerp points at t = ½ ± δ are ½(p + q') ± δ(q' − p), two
  // orthogonal vectors of norms cos(α/2) and sin(α/2) (times 2), so each is at the 4D angle
  // ψ = atan(2δ·tan(α/2)) from the midpoint; with δ = 0.1 and α/2 = 30° nlerp covers the 3D
  // angle 4ψ = 4·atan(0.2·tan 30°) = 0.45984 rad = 0.21956 of the total 2.0944 rad, slerp
  // exactly 0.2 of it. The margin 0.0196·total ≫ any rounding.
  // 0.4, 0.6 and 0.2 as the nearest T (a double literal would be off by 1e-17 in long double
  // and MPFR, far more than their ε).
  const T t0 = ORIENT_CONSTANT(T, 0.4), t1 = ORIENT_CONSTANT(T, 0.6), fifth = ORIENT_CONSTANT(T, 0.2);
  const T total = angle_between(p, q);
  const T nlerp_mid = angle_between(nlerp(p, q, t0, Path::shortest), nlerp(p, q, t1, Path::shortest));
  const T slerp_mid = angle_between(slerp(p, q, t0, Path::shortest), slerp(p, q, t1, Path::shortest));
  EXPECT_GT(nlerp_mid, T(fifth * total));
  const T expected = T(T(4) * math::atan2(T(fifth * math::tan(deg<T>(30))), T(1)));
  // 16ε: two nlerps and an angle_between, as in the slerp budget.
  EXPECT_TRUE(near(nlerp_mid, expected, ulps<T>(16)));
  // The 0.2 is rounded in T (ε/2 relative) and t = 0.4, 0.6 too: 16ε as in the velocity test.
  EXPECT_TRUE(near(slerp_mid, T(fifth * total), ulps<T>(16)));
}

// Slide 49: q and −q are the same rotation, but interpolating toward −q as given takes the long
// way round; Path::shortest (or the keyframe preprocessing) avoids it.
TYPED_TEST(InterpolateTest, NegatedTargetTakesTheLongWayUnlessShortestIsAsked) {
  using T = TypeParam;
  const Quat<T> p = starts<T>()[1];
  const Vec3<T> axis = generic_axis<T>();
  const Quat<T> q = rotated(p, axis, deg<T>(60));
  const Quat<T> qn = -q;
  EXPECT_EQ(angle_between(q, qn), T(0));  // the same rotation
  const Quat<T> short_mid = slerp(p, qn, T(0.5), Path::shortest);
  const Quat<T> long_mid = slerp(p, qn, T(0.5), Path::as_given);
  // 16ε: the slerp budget of SlerpHasConstantAngularVelocity.
  EXPECT_TRUE(near(angle_between(p, short_mid), deg<T>(30), ulps<T>(16)));
  EXPECT_TRUE(same_rotation(short_mid, slerp(p, q, T(0.5), Path::shortest), ulps<T>(16)));
  // The long way: half of 360° − 60°, turning about −axis.
  EXPECT_TRUE(near(angle_between(p, long_mid), deg<T>(150), ulps<T>(16)));
  const AxisAngle<T> turn = axis_angle_from_quat(long_mid * conjugate(p));
  EXPECT_TRUE(near(turn.angle, deg<T>(150), ulps<T>(16)));
  EXPECT_TRUE(near(turn.axis, -axis, ulps<T>(16)));
  // nlerp has the same double-cover behaviour.
  EXPECT_TRUE(same_rotation(nlerp(p, qn, T(0.5), Path::shortest), short_mid, ulps<T>(16)));
  EXPECT_TRUE(same_rotation(nlerp(p, qn, T(0.5), Path::as_given), long_mid, ulps<T>(16)));
}

// Slide 50: "don't do (0.5·q)·p, use lerp or slerp with the identity quaternion". Scaling q by
// ½ does not halve the rotation: with the closed-form rotate() (which assumes |q| = 1) it is not
// even a rotation; the interpolation from the identity is.
TYPED_TEST(InterpolateTest, HalfRotationIsSlerpFromIdentityNotHalfTheQuaternion) {
  using T = TypeParam;
  const Vec3<T> axis = generic_axis<T>();
  const Quat<T> q = quat_from_axis_angle(axis, deg<T>(100));
  const Quat<T> half = quat_from_axis_angle(axis, deg<T>(50));
  const Vec3<T> v{T(1), T(0), T(0)};
  const Vec3<T> want = rotate(half, v);
  // 16ε: the slerp budget, then a rotation of a unit vector (a few ε more, |v| = 1).
  EXPECT_TRUE(near(rotate(slerp(Quat<T>::identity(), q, T(0.5), Path::shortest), v), want, ulps<T>(16)));
  EXPECT_TRUE(near(rotate(nlerp(Quat<T>::identity(), q, T(0.5), Path::shortest), v), want, ulps<T>(16)));
  // 0.5·q in the closed form: v + 2w'(v'×v) + 2v'×(v'×v) with (w', v') = ½(w, v) is
  // v + ¼·(R·v − v), R the 100° rotation: a quarter of the way along the chord, neither the
  // half rotation nor length-preserving. Here |scaled − want| = 0.49 and |scaled| = 0.78
  // (the in-plane part 0.943·|¾ + ¼e^{i·100°}| and the axial part 1/3), far above rounding.
  const Vec3<T> scaled = rotate(T(0.5) * q, v);
  EXPECT_GT(norm(scaled - want), T(0.1));
  EXPECT_GT(math::abs(T(norm(scaled) - T(1))), T(0.1));
  // The sandwich form cancels the scale: 0.5·q rotates exactly like q, by the full 100°.
  EXPECT_TRUE(near(rotate_sandwich(T(0.5) * q, v), rotate(q, v), ulps<T>(16)));
}

// ---- matrices: the seed's slides 13–15 ------------------------------------------------------

TYPED_TEST(InterpolateTest, MatrixLerpIsNotARotationButAxisAngleInterpolationIs) {
  using T = TypeParam;
  const Quat<T> q0 = starts<T>()[0];
  const T theta = deg<T>(120);
  const Quat<T> q1 = rotated(q0, generic_axis<T>(), theta);
  const Mat3<T> m0 = matrix_from_quat(q0), m1 = matrix_from_quat(q1);
  // Slide 13: the elementwise halfway matrix is M0·(I + R)/2 with R = M0ᵀM1 the relative
  // rotation; (I + R)/2 has eigenvalues 1 and (1 + e^{±iθ})/2, so its determinant is
  // |(1 + e^{iθ})/2|² = cos²(θ/2) = ¼ for θ = 120°: the basis vectors shrank (slide 14).
  const Mat3<T> mid = lerp_matrices(m0, m1, T(0.5));
  EXPECT_FALSE(is_rotation(mid));
  // 16ε: the matrices carry a few ε per entry, the determinant is a triple product of them.
  EXPECT_TRUE(near(determinant(mid), T(0.25), ulps<T>(16)));
  EXPECT_EQ(rotation_checked(mid).error(), Error::not_orthogonal);
  // Gram–Schmidt repairs it into a rotation (not necessarily the slerp one).
  EXPECT_TRUE(is_rotation(orthonormalized(mid)));
  // Slide 15: by way of axis–angle the result is a rotation, the matrix of the quaternion slerp.
  for (const T& t : {T(0), T(0.25), T(0.5), T(0.75), T(1)}) {
    const Mat3<T> m = interpolate_matrices(m0, m1, t);
    EXPECT_TRUE(is_rotation(m));
    // 32ε: one side is a chain matrix product → Shepperd quaternion (≈ 3ε) → axis–angle by
    // atan2 (≈ 2ε) → Rodrigues matrix (≈ 4ε per entry) → product with M0 (3-term dot products
    // of entries carrying those errors, ≈ 3ε more), the other slerp (≈ 6ε) → matrix (≈ 4ε):
    // about 22ε in all.
    EXPECT_TRUE(near(m, matrix_from_quat(slerp(q0, q1, t, Path::shortest)), ulps<T>(32))) << "t " << hex(t);
  }
  EXPECT_TRUE(near(interpolate_matrices(m0, m1, T(0)), m0, ulps<T>(32)));
  EXPECT_TRUE(near(interpolate_matrices(m0, m1, T(1)), m1, ulps<T>(32)));
  // The quaternion sign does not matter to the matrix path: it is always the short one.
  EXPECT_TRUE(near(interpolate_matrices(m0, matrix_from_quat(-q1), T(0.5)),
                   matrix_from_quat(slerp(q0, -q1, T(0.5), Path::shortest)), ulps<T>(32)));
}

// ---- keyframes: slide 49's preprocessing ------------------------------------------------------

TYPED_TEST(InterpolateTest, KeyframeSignAlignment) {
  using T = TypeParam;
  const Vec3<T> axis = generic_axis<T>();
  std::vector<Quat<T>> keys;
  // A rotation about a fixed axis in 50° steps, with every other key negated (and one more),
  // as keyframe data often arrives (e.g. from canonical(), which forces w ≥ 0).
  for (int i = 0; i < 9; ++i) {
    const Quat<T> k = quat_from_axis_angle(axis, T(deg<T>(50) * T(i)));
    keys.push_back((i % 2 == 1 || i == 6) ? -k : k);
  }
  const std::vector<Quat<T>> original = keys;
  int negative_pairs = 0;
  for (std::size_t i = 1; i < keys.size(); ++i) negative_pairs += dot(keys[i - 1], keys[i]) < T(0) ? 1 : 0;
  EXPECT_GT(negative_pairs, 0);
  const std::size_t flipped = align_keyframe_signs(std::span(keys));
  EXPECT_GT(flipped, 0u);
  EXPECT_EQ(keys[0], original[0]);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_TRUE(keys[i] == original[i] || keys[i] == -original[i]);  // the same rotation, exactly
    changed += keys[i] == original[i] ? 0 : 1;
    if (i > 0) {
      EXPECT_GE(dot(keys[i - 1], keys[i]), T(0));
      // Now the cheap as_given slerp between consecutive keys is the short one. Same code path
      // on the same inputs: bit-identical.
      EXPECT_EQ(slerp(keys[i - 1], keys[i], T(0.5), Path::as_given),
                slerp(keys[i - 1], original[i], T(0.5), Path::shortest));
    }
  }
  EXPECT_EQ(changed, flipped);
  // Idempotent.
  EXPECT_EQ(align_keyframe_signs(std::span(keys)), 0u);
  std::vector<Quat<T>> empty;
  EXPECT_EQ(align_keyframe_signs(std::span(empty)), 0u);
}

// ---- bad input --------------------------------------------------------------------------------

TYPED_TEST(InterpolateTest, BadInput) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  const Quat<T> p = starts<T>()[0];
  const Quat<T> q = rotated(p, generic_axis<T>(), T(1));
  const Quat<T> bad{nan, T(0), T(0), T(0)};
  const Quat<T> zero{T(0), T(0), T(0), T(0)};
  // NaN propagates through the unchecked forms.
  EXPECT_TRUE(math::isnan(slerp(bad, q, T(0.5), Path::shortest).w));
  EXPECT_TRUE(math::isnan(slerp(p, bad, T(0.5), Path::as_given).w));
  EXPECT_TRUE(math::isnan(slerp(p, q, nan, Path::shortest).w));
  EXPECT_TRUE(math::isnan(slerp_textbook(p, bad, T(0.5), Path::shortest).w));
  EXPECT_TRUE(math::isnan(nlerp(p, bad, T(0.5), Path::shortest).w));
  // The checked form says what was wrong.
  EXPECT_EQ(slerp_checked(bad, q, T(0.5), Path::shortest).error(), Error::non_finite);
  EXPECT_EQ(slerp_checked(p, Quat<T>{inf, T(0), T(0), T(0)}, T(0.5), Path::shortest).error(), Error::non_finite);
  EXPECT_EQ(slerp_checked(p, q, nan, Path::shortest).error(), Error::non_finite);
  EXPECT_EQ(slerp_checked(p, q, inf, Path::shortest).error(), Error::non_finite);
  EXPECT_EQ(slerp_checked(zero, q, T(0.5), Path::shortest).error(), Error::not_unit);
  EXPECT_EQ(slerp_checked(p, T(2) * q, T(0.5), Path::shortest).error(), Error::not_unit);
  EXPECT_EQ(slerp_checked(p, T(T(1) + ulps<T>(1024)) * q, T(0.5), Path::shortest).error(), Error::not_unit);
  ASSERT_TRUE(slerp_checked(p, q, T(0.5), Path::shortest).has_value());
  EXPECT_EQ(*slerp_checked(p, q, T(0.5), Path::shortest), slerp(p, q, T(0.5), Path::shortest));
  // Unchecked non-unit input: the formula's value, documented as not a rotation; with a zero
  // endpoint the result is a multiple of q (not unit).
  EXPECT_FALSE(is_unit(slerp(zero, q, T(0.5), Path::shortest)));
}

// Exact antipodes, p = −q with Path::as_given: every great circle through p reaches −p; the
// documented choice is (cos tπ, sin tπ, 0, 0)·p (p, then a turn of 2πt about x). Unit and at
// 4D angle tπ from p for every t. Budget: the basis form cos·p + sin·(i·p) with orthogonal
// unit p and i·p, a few ε per component (8ε); 16ε for the angle (as in the velocity test).
TYPED_TEST(InterpolateTest, AntipodalAsGivenIsDefinedAndUnit) {
  using T = TypeParam;
  for (const Quat<T>& p : starts<T>()) {
    const Quat<T> q = -p;
    EXPECT_EQ(slerp(p, q, T(0), Path::as_given), p);
    EXPECT_EQ(slerp(p, q, T(1), Path::as_given), q);
    for (const T& t : {T(0.1), T(0.25), T(0.5), T(0.75), T(0.9)}) {
      const Quat<T> s = slerp(p, q, t, Path::as_given);
      EXPECT_TRUE(near(norm2(s), T(1), ulps<T>(8)));
      EXPECT_TRUE(near(angle4(p, s), T(t * pi<T>()), ulps<T>(16)));
      const T a = T(t * pi<T>());
      EXPECT_TRUE(near(s, Quat<T>{math::cos(a), math::sin(a), T(0), T(0)} * p, ulps<T>(8)));
      // With the shortest path, −p is p itself: the constant path.
      EXPECT_TRUE(near(slerp(p, q, t, Path::shortest), p, ulps<T>(4)));
    }
    // Antipodal up to rounding (q = −p perturbed by 2ε in one component, renormalized): still
    // a unit path, because the rounding-noise direction is detected (budget 8ε as above).
    const Quat<T> qn = normalized(Quat<T>{T(-p.w), T(-p.x), T(T(-p.y) * T(T(1) + ulps<T>(2))), T(-p.z)});
    for (const T& t : {T(0.25), T(0.5), T(0.75)}) {
      EXPECT_TRUE(near(norm2(slerp(p, qn, t, Path::as_given)), T(1), ulps<T>(8)));
    }
    // nlerp's documented result for the zero lerp at t = ½: the identity.
    EXPECT_EQ(nlerp(p, q, T(0.5), Path::as_given), Quat<T>::identity());
  }
}

}  // namespace
}  // namespace orient::test
