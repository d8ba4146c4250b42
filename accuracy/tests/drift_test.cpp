// Tests of the drift study (orientcheck/accuracy/drift.hpp).
//
// Tolerances are stated in units of the scalar's ε = numeric_limits<T>::epsilon() (u = ε/2 is
// the unit roundoff) or, for quantities that must be exact up to the 134-bit reference, in
// absolute radians far below any T rounding. Each one is justified where it is used.
#include <orientcheck/accuracy/drift.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using orientcheck::accuracy::DriftConfig;
using orientcheck::accuracy::DriftPoint;
using orientcheck::accuracy::DriftReference;
using orientcheck::accuracy::DriftResult;
using orientcheck::accuracy::MatrixRepair;
using orientcheck::accuracy::ReferenceMethod;
using orientcheck::accuracy::Representation;
using orientcheck::accuracy::run_drift;
using orientcheck::accuracy::run_drift_study;

template <class T>
double eps() {
  return static_cast<double>(std::numeric_limits<T>::epsilon());
}

// The largest error the 134-bit reference itself can contribute for N ≤ 10^6 steps: the power
// formula's argument Nθ (≤ 10^6·π) carries a relative error of ~2^-133 ≈ 9e-41, i.e. ≤ 3e-34
// absolute; the O(N) product adds ≤ ~8 roundings of 2^-133 per step, ≤ 8e-34 for 10^6 steps.
// 1e-30 is 1000× above that and still 10^14 below double's ε, so an "exact" result that picked
// up even one rounding of T (≥ ~1e-17 relative) fails it.
constexpr double kReferenceResolution = 1e-30;

template <class T>
class DriftTyped : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(DriftTyped, Scalars);

DriftConfig config(int n, Representation rep, int k) {
  DriftConfig c;
  c.max_steps = n;
  c.rep = rep;
  c.renormalize_every = k;
  return c;
}

// ---- configuration ----------------------------------------------------------------------------

TEST(Drift, LogSpacedCheckpoints) {
  using orientcheck::accuracy::drift_checkpoints;
  EXPECT_EQ(drift_checkpoints(1000), (std::vector<int>{1, 2, 5, 10, 20, 50, 100, 200, 500, 1000}));
  EXPECT_EQ(drift_checkpoints(1500), (std::vector<int>{1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 1500}));
  EXPECT_EQ(drift_checkpoints(3), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(drift_checkpoints(1), (std::vector<int>{1}));
  EXPECT_TRUE(drift_checkpoints(0).empty());
  EXPECT_EQ(drift_checkpoints(1000000).size(), 19u);  // 1, 2, 5 per decade for 10^0..10^5, then 10^6
  EXPECT_EQ(drift_checkpoints(1000000).back(), 1000000);
}

TEST(Drift, EmptyCheckpointsMeanLogSpaced) {
  DriftConfig c = config(100, Representation::quaternion, 0);
  const DriftResult r = run_drift_study<float>(c);
  EXPECT_EQ(r.config.checkpoints, (std::vector<int>{1, 2, 5, 10, 20, 50, 100}));
  ASSERT_EQ(r.points.size(), 7u);
  for (std::size_t i = 0; i < r.points.size(); ++i) EXPECT_EQ(r.points[i].steps, r.config.checkpoints[i]);
}

TEST(Drift, BadConfigThrows) {
  const auto throws = [](DriftConfig c) {
    EXPECT_THROW(run_drift<float>(c), std::invalid_argument) << orientcheck::accuracy::describe(c);
  };
  DriftConfig c = config(10, Representation::quaternion, 0);
  { DriftConfig d = c; d.max_steps = 0; throws(d); }
  { DriftConfig d = c; d.checkpoints = {5, 11}; throws(d); }         // beyond max_steps
  { DriftConfig d = c; d.checkpoints = {5, 5}; throws(d); }          // not increasing
  { DriftConfig d = c; d.checkpoints = {0, 5}; throws(d); }          // step 0 is not a checkpoint
  { DriftConfig d = c; d.renormalize_every = -1; throws(d); }
  { DriftConfig d = c; d.step_angle = std::nan(""); throws(d); }
  { DriftConfig d = c; d.axis = {0, 0, 0}; throws(d); }
  { DriftConfig d = c; d.same_step = false; d.reference = ReferenceMethod::power; throws(d); }
  { DriftConfig d = c; d.same_step = false; d.step_quaternion = {{1, 0, 0, 0}}; throws(d); }
  { DriftConfig d = c; d.step_quaternion = {{0, 0, 0, 0}}; throws(d); }
  { DriftConfig d = c; d.step_quaternion = {{1e300, 0, 0, 0}}; throws(d); }  // overflows float
  EXPECT_NO_THROW(run_drift<double>([&] { DriftConfig d = c; d.step_quaternion = {{1e300, 0, 0, 0}}; return d; }()));
}

TEST(Drift, Describe) {
  DriftConfig c = config(1000000, Representation::matrix, 10);
  EXPECT_EQ(orientcheck::accuracy::describe(c),
            "matrix, Gram-Schmidt every 10 steps, same step 0.01 rad about (1, 2, 3), 1000000 steps");
  c.rep = Representation::quaternion;
  c.renormalize_every = 1;
  c.same_step = false;
  c.seed = 7;
  c.max_steps = 100;
  EXPECT_EQ(orientcheck::accuracy::describe(c),
            "quaternion, normalized every step, random steps of 0.01 rad (seed 7), 100 steps");
}

// ---- hand-checkable cases -----------------------------------------------------------------------

// Step angle 0: the step is exactly (1, 0, 0, 0) (cos 0 = 1, sin 0 = 0 in every libm), every
// product and the matrix are exactly the identity, so every error is exactly 0 — including the
// reference (θ = atan2(0, 1) = 0 exactly) and the angle (4·atan2(0, 2) = 0).
TYPED_TEST(DriftTyped, IdentityStepHasNoDrift) {
  using T = TypeParam;
  for (const Representation rep : {Representation::quaternion, Representation::matrix}) {
    for (const int k : {0, 1}) {
      DriftConfig c = config(100000, rep, k);
      c.step_angle = 0.0;
      const DriftResult r = run_drift_study<T>(c);
      ASSERT_EQ(r.points.size(), 16u);
      for (const DriftPoint& p : r.points) {
        EXPECT_EQ(p.norm_or_orthogonality_error, 0.0) << orientcheck::accuracy::describe(c) << " at " << p.steps;
        EXPECT_EQ(p.angle_error_rad, 0.0) << orientcheck::accuracy::describe(c) << " at " << p.steps;
        if (rep == Representation::matrix) {
          EXPECT_EQ(p.determinant_error, 0.0);
        } else {
          EXPECT_TRUE(std::isnan(p.determinant_error));  // documented: not applicable
        }
      }
    }
  }
}

// The step (½, ½, ½, ½) is the rotation by 120° about (1, 1, 1), exactly representable and exactly
// unit. Every power is again a quaternion with components in {0, ±½, ±1} (q³ = −1), every
// partial sum in the Hamilton product is a multiple of ¼ below 2: all exact in T. Its matrix is
// the exact permutation [[0,0,1],[1,0,0],[0,1,0]], whose powers are exact too. So the T state is
// exact: norm, orthogonality and determinant errors are exactly 0 and the angle error is only
// the reference's own rounding (kReferenceResolution).
TYPED_TEST(DriftTyped, ExactThirdTurnIsExact) {
  using T = TypeParam;
  for (const Representation rep : {Representation::quaternion, Representation::matrix}) {
    DriftConfig c = config(100000, rep, 0);
    c.step_quaternion = {{0.5, 0.5, 0.5, 0.5}};
    const DriftResult r = run_drift_study<T>(c);
    EXPECT_EQ(r.step_norm_error, 0.0);
    // 120° rotation, θ = π/3: 2θ computed in MPFR then rounded to double.
    EXPECT_NEAR(r.step_rotation_angle_rad, 2.0943951023931955, 4.5e-16);  // 2π/3 to 1 ulp of double
    for (const DriftPoint& p : r.points) {
      EXPECT_EQ(p.norm_or_orthogonality_error, 0.0) << p.steps;
      EXPECT_LE(p.angle_error_rad, kReferenceResolution) << p.steps;
      if (rep == Representation::matrix) {
        EXPECT_EQ(p.determinant_error, 0.0) << p.steps;
      }
    }
    // 10^5 = 6·16666 + 4 and q⁶ = 1, so the quaternion state is q⁴ = q³·q = −q; for the matrix
    // M³ = I and 10^5 = 3·33333 + 1, so the state is M itself.
    if (rep == Representation::quaternion) {
      EXPECT_EQ(r.final_state, (std::vector<double>{-0.5, -0.5, -0.5, -0.5}));
    } else {
      EXPECT_EQ(r.final_state, (std::vector<double>{0, 0, 1, 1, 0, 0, 0, 1, 0}));
      // The permutation matrix is exactly the rotation; what is left is the MPFR Jacobi
      // eigen-solve's own rounding (measured 1.7e-40).
      EXPECT_LE(r.step_matrix_angle_error_rad, kReferenceResolution);
    }
  }
}

// The quarter turn about z given as the explicit step (c, 0, 0, c), c = fl(1/√2) in T. By hand
// (no FMA on x86-64 without -march, so each product is rounded separately; the engine composes
// q·acc), with d = fl(c·c), e = fl(c·d), f = fl(c·e):
//   q² = q·q  = (c·c − c·c, 0, 0, c·c + c·c)   = (0, 0, 0, 2d)
//   q³ = q·q² = (−fl(c·2d), 0, 0, fl(c·2d))     = (−2e, 0, 0, 2e)      (scaling by 2 is exact)
//   q⁴ = q·q³ = (−fl(c·2e) − fl(c·2e), 0, 0, fl(c·2e) − fl(c·2e)) = (−4f, 0, 0, 0)
// Each is a positive multiple of an exact rotation about z (by 180°, 270°, 360°: (0,0,0,1),
// (−1,0,0,1)/√2, (−1,0,0,0)), which is what the reference gives (θ = atan2(c, c) = π/4), so
// the angle error is the reference's rounding only, while the norm errors are hand-computed:
// N = 2: |2d − 1|, N = 3: |2√2·e − 1| (not exact in double; not checked), N = 4: |4f − 1|
// (differences of doubles in [½, 2], exact by Sterbenz).
TYPED_TEST(DriftTyped, QuarterTurnByHand) {
  using T = TypeParam;
  DriftConfig c = config(4, Representation::quaternion, 0);
  c.checkpoints = {1, 2, 3, 4};
  c.step_quaternion = {{0.70710678118654752, 0, 0, 0.70710678118654752}};
  const DriftResult r = run_drift_study<T>(c);
  const T ct = static_cast<T>(0.70710678118654752);
  const T d = ct * ct;
  const T e = ct * d;
  const T f = ct * e;
  ASSERT_EQ(r.points.size(), 4u);
  for (const DriftPoint& p : r.points) EXPECT_LE(p.angle_error_rad, kReferenceResolution) << p.steps;
  EXPECT_EQ(r.points[1].norm_or_orthogonality_error, std::abs(2.0 * static_cast<double>(d) - 1.0));
  EXPECT_EQ(r.points[3].norm_or_orthogonality_error, std::abs(4.0 * static_cast<double>(f) - 1.0));
  EXPECT_EQ(r.final_state, (std::vector<double>{-4.0 * static_cast<double>(f), 0, 0, 0}));
}

// The quarter turn from quat_from_axis_angle(z, π/2) in T: the brief's "product exactly ±1" holds
// only when T's cos and sin of fl(π/2)/2 round to the same value (true for float on glibc, not
// for double, where they differ by 1 ulp). Either way the 4-fold product is within a few
// roundings of the reference: q² has components c² − s², 2cs with absolute errors ≤ u each
// (the exact values are ≤ 1), q⁴ = q²·q² doubles those and adds ≤ 2u, so each component is off
// by ≤ 4u = 2ε and the 4D distance by ≤ 2ε·√2; the rotation angle is twice the 4D angle:
// ≤ 4√2·ε ≈ 5.7ε. Bound 8ε.
TYPED_TEST(DriftTyped, QuarterTurnFromAxisAngle) {
  using T = TypeParam;
  DriftConfig c = config(4, Representation::quaternion, 0);
  c.checkpoints = {4};
  c.axis = {0, 0, 1};
  c.step_angle = 1.5707963267948966;
  const DriftResult r = run_drift_study<T>(c);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_LE(r.points[0].angle_error_rad, 8 * eps<T>());
  EXPECT_NEAR(r.final_state[0], -1.0, 8 * eps<T>());  // by the same budget
}

// After one step the quaternion state is the step itself (step·1 is exact), so the checkpoint at
// N = 1 repeats the step's own numbers; the matrix state is matrix_from_quat(step) (M·I exact),
// so its angle error IS the per-step matrix bias reported in the result.
TYPED_TEST(DriftTyped, FirstStepIsTheStep) {
  using T = TypeParam;
  const DriftResult q = run_drift_study<T>(config(1, Representation::quaternion, 0));
  ASSERT_EQ(q.points.size(), 1u);
  EXPECT_EQ(q.points[0].norm_or_orthogonality_error, q.step_norm_error);
  EXPECT_LE(q.points[0].angle_error_rad, kReferenceResolution);
  EXPECT_EQ(q.final_state, (std::vector<double>{q.step_quaternion[0], q.step_quaternion[1], q.step_quaternion[2],
                                                q.step_quaternion[3]}));
  // The step is quat_from_axis_angle(normalized (1, 2, 3), 0.01) in T; its angle 2·atan2(|v|, |w|)
  // is 0.01 up to the rounding of δ to T (u relative), of sin and cos (≤ u each) and the norm of
  // the normalized axis (≤ 2ε): ≤ 3.5ε relative to first order; bound 4ε. Measured: 0.17ε (float).
  EXPECT_NEAR(q.step_rotation_angle_rad, 0.01, 0.01 * 4 * eps<T>());
  const DriftResult m = run_drift_study<T>(config(1, Representation::matrix, 0));
  EXPECT_EQ(m.points[0].angle_error_rad, m.step_matrix_angle_error_rad);
  // matrix_from_quat rounds each entry (a few roundings of size ≤ u), so its rotation is off by
  // a few ε; 8ε bounds it. It must not be 0 for this generic step (that would mean the bias is
  // not measured at all); measured: 6.0e-10 rad (5.0ε) in float, 3.3e-19 (0.0015ε) in double.
  EXPECT_LE(m.step_matrix_angle_error_rad, 8 * eps<T>());
  EXPECT_GT(m.step_matrix_angle_error_rad, 0.0);
}

// The step −1 = (−1, 0, 0, 0) (the identity rotation, other sign): v = 0, θ = atan2(0, −1) = π,
// so the reference (cos Nπ, 0, 0, 0) alternates sign like the exact T products (±1): the v = 0
// branch of exact_power, with errors 0 except the reference's rounding of cos Nπ.
TYPED_TEST(DriftTyped, MinusOneStep) {
  using T = TypeParam;
  DriftConfig c = config(1001, Representation::quaternion, 0);
  c.checkpoints = {1, 2, 1001};
  c.step_quaternion = {{-1, 0, 0, 0}};
  const DriftResult r = run_drift_study<T>(c);
  for (const DriftPoint& p : r.points) {
    EXPECT_EQ(p.norm_or_orthogonality_error, 0.0);
    EXPECT_LE(p.angle_error_rad, kReferenceResolution);
  }
  EXPECT_EQ(r.final_state, (std::vector<double>{-1, 0, 0, 0}));
  // exact_power keeps the sign: (−1)^1001 = −1, (−1)^2 = +1 (to the reference's rounding)
  using R = DriftReference;
  const orient::Quat<R> m{R(-1), R(0), R(0), R(0)};
  EXPECT_NEAR(static_cast<double>(orientcheck::accuracy::exact_power(m, 1001).w), -1.0, kReferenceResolution);
  EXPECT_NEAR(static_cast<double>(orientcheck::accuracy::exact_power(m, 2).w), 1.0, kReferenceResolution);
}

// ---- the reference --------------------------------------------------------------------------------

// The O(1) power formula against 1000 explicit MPFR products of the same lifted T step. Both are
// normalized rotations with the same sign (the product of s with itself N times is ‖s‖^N times
// the power), so their components must agree to the reference's rounding: 1000 products of
// ≤ 8 roundings of 2^-133 ≈ 9e-41 each, ≤ 1e-36, plus the power's ≈ 1000·θ·9e-41. The tolerance
// 1e-33 leaves 1000× margin; a wrong factor (e.g. the full angle 2θ for θ) would be off by O(1).
TYPED_TEST(DriftTyped, PowerFormulaMatchesProduct) {
  using T = TypeParam;
  using R = DriftReference;
  for (const double angle : {0.01, 1.0, 3.5}) {  // small, large, and θ = 1.75 > π/2 (w < 0)
    const orient::Quat<T> s =
        orient::quat_from_axis_angle(orient::Vec3<T>{T(1), T(2), T(3)}, static_cast<T>(angle));
    const orient::Quat<R> sr{R(s.w), R(s.x), R(s.y), R(s.z)};
    orient::Quat<R> p = orient::Quat<R>::identity();
    for (int i = 0; i < 1000; ++i) p = sr * p;
    p = p / orient::norm(p);
    const orient::Quat<R> e = orientcheck::accuracy::exact_power(sr, 1000);
    for (const R& diff : {R(p.w - e.w), R(p.x - e.x), R(p.y - e.y), R(p.z - e.z)})
      EXPECT_LE(static_cast<double>(abs(diff)), 1e-33) << angle;
    const orient::Quat<R> one = orientcheck::accuracy::exact_power(sr, 1);
    EXPECT_LE(static_cast<double>(orient::angle_between(one, orient::Quat<R>(sr / orient::norm(sr)))), 1e-38);
  }
}

// The same through the engine: identical T runs measured against the power and the product
// reference must report the same errors up to the two references' difference (≤ 1e-35 for
// 10^4 steps by the budget above; kReferenceResolution).
TYPED_TEST(DriftTyped, EngineReferencesAgree) {
  using T = TypeParam;
  for (const Representation rep : {Representation::quaternion, Representation::matrix}) {
    DriftConfig c = config(10000, rep, rep == Representation::quaternion ? 1 : 0);
    c.reference = ReferenceMethod::power;
    const DriftResult a = run_drift_study<T>(c);
    c.reference = ReferenceMethod::product;
    const DriftResult b = run_drift_study<T>(c);
    EXPECT_EQ(a.reference_method, ReferenceMethod::power);
    EXPECT_EQ(b.reference_method, ReferenceMethod::product);
    EXPECT_EQ(a.reference_bits, 134);
    ASSERT_EQ(a.points.size(), b.points.size());
    EXPECT_EQ(a.final_state, b.final_state);  // the T computation does not depend on the reference
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      EXPECT_NEAR(a.points[i].angle_error_rad, b.points[i].angle_error_rad, kReferenceResolution) << a.points[i].steps;
      EXPECT_EQ(a.points[i].norm_or_orthogonality_error, b.points[i].norm_or_orthogonality_error);
    }
  }
}

// An independent re-implementation in the test: the T accumulation written out again (its final
// state must match the engine's bit for bit: same product order, same renormalization), and the
// angle error measured in long double with the power formula instead of MPFR. long double's
// error budget: θ to ~ε_ld relative, Nθ ≤ 50 rad here so ≤ 50·1.1e-19 ≈ 5e-18 absolute, plus
// angle_between's and nearest_rotation's few ε_ld ≈ 5e-19: below 1e-17 in all. Tolerance 1e-16;
// the measured errors are ≥ 1e-15 (double) and ≥ 1e-7 (float) at N = 10^4, so the check is
// meaningful in both.
template <class T>
double long_double_angle_error(const orient::Quat<T>& step, int n, const orient::Quat<long double>& state) {
  using L = long double;
  const orient::Quat<L> s{L(step.w), L(step.x), L(step.y), L(step.z)};
  const orient::Quat<L> ref = orientcheck::accuracy::exact_power(s, n);
  return static_cast<double>(orient::angle_between(orient::normalized(state), ref));
}

TYPED_TEST(DriftTyped, IndependentReimplementation) {
  using T = TypeParam;
  using L = long double;
  const int n = 10000;
  const orient::Quat<T> step = orient::quat_from_axis_angle(orient::Vec3<T>{T(1), T(2), T(3)}, T(0.01));
  {  // quaternion, normalized every step
    orient::Quat<T> q = orient::Quat<T>::identity();
    for (int i = 0; i < n; ++i) q = orient::normalized(step * q);
    DriftConfig c = config(n, Representation::quaternion, 1);
    c.checkpoints = {n};
    const DriftResult r = run_drift_study<T>(c);
    ASSERT_EQ(r.final_state, (std::vector<double>{static_cast<double>(q.w), static_cast<double>(q.x),
                                                  static_cast<double>(q.y), static_cast<double>(q.z)}));
    const double e = long_double_angle_error(step, n, orient::Quat<L>{L(q.w), L(q.x), L(q.y), L(q.z)});
    EXPECT_NEAR(r.points[0].angle_error_rad, e, 1e-16);
    EXPECT_GT(e, 1e-16);  // the error under test is visible above the tolerance
  }
  {  // matrix, never renormalized; its rotation is the nearest one, here in long double
    const orient::Mat3<T> ms = orient::matrix_from_quat(step);
    orient::Mat3<T> m = orient::Mat3<T>::identity();
    for (int i = 0; i < n; ++i) m = ms * m;
    DriftConfig c = config(n, Representation::matrix, 0);
    c.checkpoints = {n};
    const DriftResult r = run_drift_study<T>(c);
    orient::Mat3<L> ml;
    std::vector<double> state;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        ml(i, j) = L(m(i, j));
        state.push_back(static_cast<double>(m(i, j)));
      }
    ASSERT_EQ(r.final_state, state);
    const double e = long_double_angle_error(step, n, orient::nearest_rotation_quat(ml));
    EXPECT_NEAR(r.points[0].angle_error_rad, e, 1e-16);
    EXPECT_GT(e, 1e-16);
    // Orthogonality and determinant in long double: the entries of MᵀM are 3-term sums of
    // products of T numbers, exact in long double's 64 bits only for float; for double each
    // carries ≤ 3 roundings of 2^-64 ≈ 5e-20. Tolerance 1e-18.
    const orient::Mat3<L> e2 = orient::transpose(ml) * ml - orient::Mat3<L>::identity();
    L worst = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(e2(i, j)));
    EXPECT_NEAR(r.points[0].norm_or_orthogonality_error, static_cast<double>(worst), 1e-18);
    EXPECT_NEAR(r.points[0].determinant_error, static_cast<double>(std::abs(orient::determinant(ml) - 1)), 1e-18);
  }
}

// ---- the study's claims ---------------------------------------------------------------------------

// normalized() in T: the computed norm has relative error ≤ about 4u (norm² of four terms ≤ 4u,
// halved by the square root, plus the square root's own u: 3u), and dividing the four components
// by it rounds each by ≤ u, which changes the norm by ≤ u: |‖q‖ − 1| ≤ 4u = 2ε to first order.
TYPED_TEST(DriftTyped, RenormalizedQuaternionStaysUnit) {
  using T = TypeParam;
  for (const bool same : {true, false}) {
    DriftConfig c = config(same ? 100000 : 10000, Representation::quaternion, 1);
    c.same_step = same;
    const DriftResult r = run_drift_study<T>(c);
    for (const DriftPoint& p : r.points)
      EXPECT_LE(p.norm_or_orthogonality_error, 2 * eps<T>()) << (same ? "same" : "random") << " at " << p.steps;
  }
}

// Without renormalization each Hamilton product rounds the norm by up to ~4u, and for the same
// step the roundings are correlated (the state cycles through the same orbit every 2π/δ ≈ 628
// steps), so the norm error grows linearly. Measured at N = 10^5: 1.72e-3 = 14500ε (float),
// 2.46e-13 = 1110ε (double); from N = 10^3 to 10^5: ×108 (float), ×85 (double). Asserted:
// (1) ≥ 500ε, 250 times the renormalized bound 2ε of the test above, and (2) growth by ≥ 10×
// over 100× more steps, the minimum of an unbiased random walk (√100); a bounded error fails both.
TYPED_TEST(DriftTyped, UnnormalizedQuaternionNormGrows) {
  using T = TypeParam;
  DriftConfig c = config(100000, Representation::quaternion, 0);
  c.checkpoints = {1000, 100000};
  const DriftResult r = run_drift_study<T>(c);
  EXPECT_GE(r.points[1].norm_or_orthogonality_error, 500 * eps<T>());
  EXPECT_GE(r.points[1].norm_or_orthogonality_error, 10 * r.points[0].norm_or_orthogonality_error);
}

// The same for the matrix: measured at 10^5: orthogonality 1.83e-3 = 15300ε, determinant
// 1.77e-3 (float); 6.35e-12 = 28600ε, 8.26e-12 (double); ×105 (float) and ×94 (double) from
// 10^3. Same assertions, same reasons.
TYPED_TEST(DriftTyped, UnrepairedMatrixDrifts) {
  using T = TypeParam;
  DriftConfig c = config(100000, Representation::matrix, 0);
  c.checkpoints = {1000, 100000};
  const DriftResult r = run_drift_study<T>(c);
  EXPECT_GE(r.points[1].norm_or_orthogonality_error, 500 * eps<T>());
  EXPECT_GE(r.points[1].determinant_error, 500 * eps<T>());
  EXPECT_GE(r.points[1].norm_or_orthogonality_error, 10 * r.points[0].norm_or_orthogonality_error);
}

// Repaired every step, the matrix stays orthonormal to rounding. First-order worst-case budgets:
// Gram–Schmidt: c0, c1 are normalized in T (|‖c‖ − 1| ≤ 2ε as in the quaternion test below, so
// |‖c‖² − 1| ≤ 4ε) and c0·c1 ≤ ~3ε after the second projection; c2 = fl(c0 × c1): the exact cross
// product has norm within 4ε of 1, and each computed component (two rounded products and a rounded
// difference) is off by ≤ 3u·(|a_i b_j| + |a_j b_i|), ≤ 2.1ε in norm, so |‖c2‖² − 1| ≤ 2·(4 + 2.1)ε
// ≈ 12.2ε, |c2·c0|, |c2·c1| ≤ 2.1ε + 3ε and |det − 1| ≤ 8ε + 2.1ε. nearest_rotation returns
// matrix_from_quat(q): each entry 1 − (s·y·y + s·z·z) or s·x·y ± s·w·z carries ≤ 4 roundings of
// terms ≤ 2, ≤ 4ε absolute, so an entry of MᵀM (three products with entries ≤ 1) is off by
// ≤ 2·3·(4ε)/√3 ≈ 14ε at the very worst. Bound 16ε for both; the unrepaired matrix reaches 15000ε
// (test above). Measured worst over the checkpoints: 2.6ε.
TYPED_TEST(DriftTyped, RepairedMatrixStaysOrthonormal) {
  using T = TypeParam;
  for (const MatrixRepair repair : {MatrixRepair::gram_schmidt, MatrixRepair::nearest_rotation}) {
    for (const bool same : {true, false}) {
      DriftConfig c = config(same ? 100000 : 10000, Representation::matrix, 1);
      c.matrix_repair = repair;
      c.same_step = same;
      const DriftResult r = run_drift_study<T>(c);
      for (const DriftPoint& p : r.points) {
        EXPECT_LE(p.norm_or_orthogonality_error, 16 * eps<T>()) << orientcheck::accuracy::describe(c) << " at " << p.steps;
        EXPECT_LE(p.determinant_error, 16 * eps<T>()) << orientcheck::accuracy::describe(c) << " at " << p.steps;
      }
    }
  }
}

// Renormalizing every k-th step: between repairs the error grows from the repaired level, so at
// a checkpoint that is a multiple of k the state was just repaired and obeys the k = 1 bound.
TYPED_TEST(DriftTyped, RenormalizeEveryK) {
  using T = TypeParam;
  DriftConfig c = config(1000, Representation::quaternion, 100);
  c.checkpoints = {50, 100, 150, 1000};
  const DriftResult r = run_drift_study<T>(c);
  EXPECT_LE(r.points[1].norm_or_orthogonality_error, 2 * eps<T>());  // just normalized
  EXPECT_LE(r.points[3].norm_or_orthogonality_error, 2 * eps<T>());
  // Not normalized since step 100 / ever: identical to the never-renormalized run at step 50.
  DriftConfig never = c;
  never.renormalize_every = 0;
  const DriftResult n = run_drift_study<T>(never);
  EXPECT_EQ(r.points[0].norm_or_orthogonality_error, n.points[0].norm_or_orthogonality_error);
  EXPECT_EQ(r.points[0].angle_error_rad, n.points[0].angle_error_rad);
  EXPECT_NE(r.final_state, n.final_state);
}

// ---- the random sequence ---------------------------------------------------------------------------

TYPED_TEST(DriftTyped, RandomSequenceIsDeterministic) {
  using T = TypeParam;
  DriftConfig c = config(2000, Representation::quaternion, 0);
  c.same_step = false;
  c.seed = 42;
  const DriftResult a = run_drift_study<T>(c);
  const DriftResult b = run_drift_study<T>(c);
  EXPECT_EQ(a.reference_method, ReferenceMethod::product);  // automatic → product for random steps
  EXPECT_EQ(a.final_state, b.final_state);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].angle_error_rad, b.points[i].angle_error_rad);
    EXPECT_EQ(a.points[i].norm_or_orthogonality_error, b.points[i].norm_or_orthogonality_error);
  }
  c.seed = 43;
  EXPECT_NE(run_drift_study<T>(c).final_state, a.final_state);
  // The steps are different rotations: after 2000 random steps of 0.01 rad the state is far from
  // the same-step state (which has turned 20 rad about one axis).
  DriftConfig same = c;
  same.same_step = true;
  EXPECT_GT(std::abs(run_drift_study<T>(same).final_state[0] - a.final_state[0]), 0.1);
}

// The axis sequence is generated in double with exact operations only and then rounded to T, so
// the float and double runs compose the same rotations to within float's rounding of the step:
// the first step quaternion's components agree to a few roundings of float (the axis rounded
// to float and normalized: ≤ 2u; sin and cos in float: ≤ 1u each), bound 4ε_float.
TEST(Drift, RandomSequenceIndependentOfScalar) {
  DriftConfig c = config(1, Representation::quaternion, 0);
  c.same_step = false;
  c.seed = 3;
  const DriftResult f = run_drift_study<float>(c);
  const DriftResult d = run_drift_study<double>(c);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f.step_quaternion[i], d.step_quaternion[i], 4 * eps<float>()) << i;
  // and the step is a rotation by 0.01 rad (|v| = sin(0.005) ≈ 0.005), not the identity
  const double v = std::sqrt(d.step_quaternion[1] * d.step_quaternion[1] + d.step_quaternion[2] * d.step_quaternion[2] +
                             d.step_quaternion[3] * d.step_quaternion[3]);
  EXPECT_NEAR(v, std::sin(0.005), 1e-15);  // double's sin and the normalization: a few ulp of 0.005
}

// ---- the headline: 10^6 same steps ------------------------------------------------------------------

// The study's endpoints (printed for the report) and the claims that must hold at 10^6:
// renormalized states obey the bounds above; never-renormalized ones have drifted by ≥ 500ε.
template <class T>
void headline() {
  const int n = 1000000;
  struct Row {
    Representation rep;
    int k;
    MatrixRepair repair;
  };
  const Row rows[] = {
      {Representation::quaternion, 0, MatrixRepair::gram_schmidt}, {Representation::quaternion, 1, MatrixRepair::gram_schmidt},
      {Representation::quaternion, 10, MatrixRepair::gram_schmidt}, {Representation::quaternion, 100, MatrixRepair::gram_schmidt},
      {Representation::matrix, 0, MatrixRepair::gram_schmidt},      {Representation::matrix, 1, MatrixRepair::gram_schmidt},
      {Representation::matrix, 10, MatrixRepair::gram_schmidt},     {Representation::matrix, 100, MatrixRepair::gram_schmidt},
      {Representation::matrix, 1, MatrixRepair::nearest_rotation},  {Representation::matrix, 100, MatrixRepair::nearest_rotation},
  };
  for (const Row& row : rows) {
    DriftConfig c = config(n, row.rep, row.k);
    c.matrix_repair = row.repair;
    c.checkpoints = {n};
    const DriftResult r = run_drift_study<T>(c);
    const DriftPoint& p = r.points.back();
    std::printf("[headline] %-6s %-75s unit/orth %.3e (%.3g eps)  det %.3e  angle %.3e rad (%.3g eps)\n",
                r.scalar.c_str(), orientcheck::accuracy::describe(c).c_str(), p.norm_or_orthogonality_error,
                p.norm_or_orthogonality_error / eps<T>(), p.determinant_error, p.angle_error_rad,
                p.angle_error_rad / eps<T>());
    if (row.k == 0) {
      EXPECT_GE(p.norm_or_orthogonality_error, 500 * eps<T>()) << orientcheck::accuracy::describe(c);
    } else if (n % row.k == 0) {  // just renormalized at the checkpoint
      EXPECT_LE(p.norm_or_orthogonality_error, (row.rep == Representation::quaternion ? 2 : 16) * eps<T>())
          << orientcheck::accuracy::describe(c);
    }
    // an angle error is an angle: in [0, π], and never exactly 0 for this generic step
    EXPECT_GT(p.angle_error_rad, 0.0);
    EXPECT_LE(p.angle_error_rad, 3.141592653589793);
  }
}

TEST(Drift, HeadlineFloat) { headline<float>(); }
TEST(Drift, HeadlineDouble) { headline<double>(); }

}  // namespace
