// orientcheck/accuracy/reference.hpp — the exact slerp of float/double inputs, in three
// precisions: a CHEAP long double evaluation with a proven componentwise error bound (for the
// bulk of the samples), a cheaper double evaluation for float inputs with its own proven bound
// (slerp_reference_d, below), and an MPFR evaluation at a configurable precision (for
// certification and for the final value of every maximum).
//
// WHAT IS COMPUTED
//   Inputs p, q (orient::Quat<F>, F = float or double, taken as exact numbers; any finite
//   nonzero quaternions, unit or not) and t (float, double or long double, exact). With
//   p̂ = p/|p|, q̂ = q/|q| and q' = −q if path == Path::shortest and p·q < 0, else q' = q
//   (the sign of p·q is decided EXACTLY, see exact_dot_sign), the reference is
//       s(t) = slerp(p̂, q̂', t) = cos(tΩ)·p̂ + sin(tΩ)·û,
//   Ω ∈ [0, π] the 4D angle between p̂ and q̂' (Ω ≤ π/2 on the short arc), û the unit vector
//   of the great circle's plane orthogonal to p̂ toward q̂'. This is algebraically the same as
//   sin((1−t)Ω)/sin Ω·p̂ + sin(tΩ)/sin Ω·q̂' (the textbook form), but never divides by sin Ω.
//   Along with s(t): Ω itself; rotation_speed() = 2Ω, the 3D rotation angle swept per unit t
//   (constant: dAngle/dt of the reference); traveled_angle(t) = 2tΩ, the 3D angle swept from p̂
//   at t; rotation_angle_from_p(t) = 2·min(tΩ, π − tΩ), the 3D angle of p̂⁻¹·s(t) in [0, π]
//   (equal to traveled_angle for tΩ ≤ π/2). "3D angle" is the rotation angle, twice the 4D one.
//   Defined results: p̂ ∥ q̂' with the same direction gives s(t) = p̂, Ω = 0. The exact
//   antipode q̂' = −p̂ (as-given only) has no unique great circle; like orient::slerp the
//   reference then uses û = i·p̂ = (−p̂x, p̂w, −p̂z, p̂y) and Ω = π (flag `antipodal`).
//   A zero or non-finite p or q, or a non-finite t: every field NaN (flag `valid` false).
//
// HOW (why it is well conditioned everywhere)
//   Everything is derived from the six 2×2 minors m_ij = p_i·q'_j − p_j·q'_i (the components of
//   the bivector p∧q'), which are computed to full RELATIVE accuracy even when p ≈ ±q:
//     S = |p∧q'| = (Σ m_ij²)^½ = |p||q| sin Ω,      C = p·q' = |p||q| cos Ω,
//     Ω = atan2(S, C)                     (full relative accuracy for tiny Ω and near π),
//     v_j = Σ_i p_i·m_ij = |p|²·q'_j − (p·q')·p_j   (the part of q' orthogonal to p, times |p|²),
//     |v| = |p|·S,   û = v / (|p|·S),   p̂ = p / |p|.
//   No step subtracts nearly equal rounded quantities: the only cancellations happen inside
//   the minors (done exactly, below) and in C (harmless: C only enters atan2 multiplied by
//   sin Ω). The basis form has no 0/0 at Ω → 0 and no division by sin Ω → 0 at Ω → π, so
//   one formula serves the short arc, Ω ≈ π/2 and the as-given arc up to the antipode.
//
// CHEAP REFERENCE: slerp_reference(p, q, t, path) -> SlerpReference<long double>
//   Precision: x87 long double, 64-bit significand, unit roundoff u = 2^-64 ≈ 5.42e-20.
//   PROVEN BOUND, for every finite nonzero p, q and every finite t:
//     |s̃_i − s_i| ≤ cheap_reference_bound(t) = (24 + 23·|t|)·u   for each component i,
//     i.e. ≤ 47u = 2.55e-18 for t ∈ [0, 1] (that is 0.011 ulp of double, 2.1e-11 ulp of float);
//     |Ω̃ − Ω| ≤ 16u·Ω (relative, also for Ω = 1e-30), so rotation_speed has relative error
//     ≤ 16u (doubling is exact) and traveled_angle ≤ 17u (one more rounding);
//     rotation_angle_from_p: relative 17u where tΩ ≤ π/2, otherwise absolute 2(18π + 2)u <
//     120u (π − tΩ adds π's rounding 2u and one subtraction). The antipodal case: Ω is π
//     rounded, error ≤ 2u. (The derivation holds for any finite t, with A1 then needed on
//     [0, |t|π]; the tests cover t ∈ [0, 1], where the engine samples.)
//     Measured (reference_test, 12000 random + adversarial cases per input type): at most
//     3.8u (double inputs) and 4.0u (float) componentwise, 3.3u relative in Ω.
//   Assumptions (the only ones):
//     A1. glibc's sinl, cosl and atan2l (ldbl-96; sinl/cosl are glibc's own software
//         kernels with full argument reduction, atan2l is the x87 FPATAN instruction) are
//         within 2 ulp, i.e. relative error ≤ 4u (ulp(x) ≤ 2u|x|). This is an assumption
//         about a library without a published proof, NOT proven here: reference_test measures
//         it against MPFR on 6000 arguments of each kind the reference uses and observes at
//         most 0.99 ulp (sinl), 0.97 (cosl), 0.53 (atan2l), so the 2 ulp assumed leave a
//         factor 2.
//     A2. sqrtl and the four basic operations are correctly rounded (IEEE 754; the x87 does
//         this in its default extended-precision mode), and std::fma(double) is correctly
//         rounded (C/C++ standard; glibc uses the FMA instruction or an exact emulation);
//         the minors test of reference_test exercises the fma-based step against MPFR.
//     A3. double arithmetic is IEEE binary64 without extended evaluation (FLT_EVAL_METHOD 0)
//         and long double has a 64-bit significand (compile-time checks below).
//   Derivation (first order in u; the neglected terms are below 10³u² < 10⁻¹⁶u, absorbed by
//   the +2u of slack in the constant 24). N = |p||q|; γ_n = nu/(1 − nu).
//    1. Minors, relative error e_m ≤ 2u. float inputs: products exact in long double (24+24 ≤
//       64 bits), one rounding (≤ u). double inputs: X = p_i q_j, Y = p_j q_i as exact
//       double pairs (h, l) by std::fma (h = fl53(X), l = X − h exactly, |l| ≤ 2^-53|h|),
//       then m̃ = fl64(fl64(h1 − h2) + fl64(l1 − l2)). If X/Y ∈ [½, 2] (the cancelling case),
//       h1 − h2 is exact (Sterbenz) and l1 − l2 is exact (both are multiples of
//       U = min(ulp(p_i)ulp(q_j), ulp(p_j)ulp(q_i)), those units are within a factor 2³, and
//       |l1 − l2| < 2^56·U fits in 64 bits), so m̃ = fl64(m): error ≤ u. Otherwise
//       |X| + |Y| ≤ 3|m|, so |l1 − l2| ≤ 3·2^-52|m| and |h1 − h2| ≤ |m|(1 + 3·2^-52): error
//       ≤ u|m| + u|h1 − h2| + u|l1 − l2| ≤ 2u|m|(1 + 2^-49). (This needs the products to be
//       normal doubles: inputs whose nonzero components lie outside [2^-480, 2^480] take an
//       exact binary128 path instead, error ≤ u + 2^-113.)
//    2. S̃ = sqrtl(Σ m̃²): relative (4u from the minors + 6u from 6 squarings/5 additions of
//       positive terms)/2 + u (sqrt) = e_S ≤ 6u.   |p̃| = sqrtl(Σ p_i²): e_N ≤ 4u/2 + u = 3u.
//       C̃ = Σ fl(p_i q'_i): |C̃ − C| ≤ γ_4 Σ|p_i q'_i| ≤ 4u·N (Cauchy–Schwarz).
//    3. Ω̃ = atan2l(S̃, C̃): ∂Ω/∂S = C/N², ∂Ω/∂C = −S/N², so the input errors move Ω by
//       ≤ (|C|·6uS + S·4uN)/N² = sin Ω·(6u|cos Ω| + 4u), which is ≤ 10u·Ω (relative; sin Ω ≤ Ω)
//       and ≤ 3u + 4u = 7u (absolute); A1 adds 4u·Ω. Relative: 14u (stated: 16u).
//       θ̃ = fl(t·Ω̃): |θ̃ − θ| ≤ |t|(7u + 4uΩ + uΩ) ≤ |t|(7 + 5π)u ≤ 22.71|t|·u.
//    4. p̂_i = p_i/|p̃|: error ≤ 4u|p̂_i|.  ṽ_j = Σ_{i≠j} p_i m̃_ij (3 products, 2 additions):
//       |ṽ_j − v_j| ≤ (2u + γ_3)Σ_i |p_i||m_ij| ≤ 5u·|p|·S = 5u|v| (Cauchy–Schwarz), and
//       D̃ = fl(|p̃|·S̃) has relative error ≤ 3u + 6u + u = 10u, so ũ_j = ṽ_j/D̃ has error
//       ≤ 5u + 11u|û_j|.
//    5. s̃_i = fl(fl(c̃·p̃_i) + fl(s̃n·ũ_i)) with c̃ = cosl(θ̃), s̃n = sinl(θ̃). Write
//       g(x) = cos x·p̂_i + sin x·û_i; |g'(x)| ≤ (p̂_i² + û_i²)^½ ≤ 1 because p̂ ⊥ û are unit
//       (Bessel), and likewise |cos x|·|p̂_i| + |sin x|·|û_i| ≤ 1. Hence the error is at most
//         |θ̃ − θ|                        (argument, through g)          ≤ 22.71|t|u
//       + |cos|·4u|p̂_i| + |sin|·(5u + 11u|û_i|)   (step 4)           ≤ 16u
//       + 4u·(|cos||p̂_i| + |sin||û_i|)              (A1, sinl/cosl)    ≤ 4u
//       + 2u·(|cos||p̂_i| + |sin||û_i|)              (2 products, 1 sum) ≤ 2u
//       = (22 + 22.71|t|)u  ≤  (24 + 23|t|)u = cheap_reference_bound(t).
//   The exactly known cases are exact to the same bound (S = 0: s = p̂ rounded, error ≤ 4u).
//   Cost: 0.35–0.55 µs per call on this machine (measured with a throwaway timer; for
//   comparison orient::slerp in long double on normalized inputs: 0.7–1.0 µs); thread-safe
//   (no state). The sign decision falls back to an exact MPFR sum when |p·q| < 2^-60·Σ|p_i q_i|
//   (|cos Ω| below about 1e-18: rare; about 0.7 µs more).
//
// MPFR REFERENCE: slerp_reference_mpfr<Digits10 = 40>(p, q, t, path) -> SlerpReference<Mpfr<D>>
//   The same formula in Boost.Multiprecision's MPFR number with Digits10 decimal digits
//   (40 → 134 bits, the project's usual reference type; at least 106 bits are required so
//   that the products of double components are exact). MPFR rounds every operation,
//   including sin, cos, atan2 and sqrt, correctly, so the derivation above holds
//   UNCONDITIONALLY with u = 2^-P (P = precision in bits; minors e_m = u):
//     |s_i − s_i(exact)| ≤ mpfr_reference_bound<D>(t) = (24 + 23|t|)·2^-P, Ω relative 16·2^-P.
//   For 134 bits and t ∈ [0, 1]: 47·2^-134 ≈ 2.2e-39 (measured against 336 bits: 3.7·2^-134).
//   Cost: 20–29 µs per call at 134 bits, 18–25 µs at 114 bits, 36–40 µs at 336 bits.
//   For a certified enclosure instead of a point value, see certify.hpp.
//
// DOUBLE REFERENCE FOR FLOAT INPUTS: slerp_reference_d(p, q, t, path) -> SlerpReference<double>
//   The same definition and the same orthonormal-basis formula as slerp_reference, for float
//   inputs (orient::Quat<float>, t float) evaluated in double (u = 2^-53 ≈ 1.11e-16): 3 to 5×
//   cheaper than the long double one (SSE2 arithmetic and glibc's double sin/cos/atan2 instead
//   of x87 transcendentals; see "Cost" below). Fields as SlerpReference<long double>.
//   PROVEN BOUND, for every finite nonzero float p, q and every finite float t:
//     |s̃_i − s_i| ≤ cheap_reference_d_bound(t) = (19 + 16·|t|)·2^-53   for each component i,
//     i.e. ≤ 35·2^-53 = 3.9e-15 for t ∈ [0, 1] (6.5e-8 ulp of float: 2^-24 = 6e-8 is float's
//     ulp at 1); |Ω̃ − Ω| ≤ cheap_omega_d_relative_bound·Ω = 12u·Ω (relative, for every Ω);
//     traveled_angle relative 13u; rotation_angle_from_p relative 13u where tΩ ≤ π/2,
//     otherwise absolute 2(14π + 2)u < 92u.
//   Measured (reference_test, 24000 float cases against slerp_reference_mpfr<40>: the engine's
//   five strata, the 12 adversarial kinds and random pairs, t ∈ {0, 1, random, next to the
//   ends}): at most 3.85u componentwise (0.13 of the bound at the worst ratio), 3.2u relative
//   in Ω.
//   Assumptions (the only ones):
//     A1d. glibc's double sin, cos and atan2 on x86_64 are within 1 ulp, i.e. relative error
//          ≤ 2u: the known maximum errors that the glibc manual lists for them (section
//          "Errors in Math Functions", x86_64 column: 1 ulp for double sin and cos, none above
//          1 for atan2; glibc 2.36 here. Cited from the published manual: Debian's glibc-doc
//          ships only the man pages, so the table could not be re-read on this machine).
//          The table holds glibc's test-suite maxima, not a proof: this is an assumption about
//          a library, like A1. reference_test measures the three against MPFR on 20000
//          arguments of each kind used here (CheapReferenceAssumptions.DoubleLibmWithinOneUlp):
//          at most 0.504 ulp (sin), 0.561 (cos), 0.504 (atan2), a factor ~2 inside the 1 ulp.
//     A2d. sqrt and the four basic operations in double are correctly rounded (IEEE 754; SSE2
//          sqrtsd), FLT_EVAL_METHOD 0 (compile-time check below).
//   Derivation: the proof of the long double bound, step by step, with u = 2^-53, the libm
//   error 2u of A1d instead of 4u, and two simplifications that float inputs allow. No
//   intermediate underflows or overflows: a product of two floats has at most 48 significant
//   bits and lies in [2^-298, 2^256], so every quantity below is exact or a normal double
//   (minors ≥ 2^-298, Ω ≥ 2^-556, ũ_j ≥ 2^-834 when nonzero); only the final products may
//   underflow, by at most 2^-1074 absolute, absorbed in the slack. N = |p||q|.
//    0. Sign of p·q, exactly: the four products a_i b_i are exact in double (48 ≤ 53 bits);
//       their recursive sum c̃ has |c̃ − c| ≤ γ_3·Σ|a_i b_i| ≈ 0.375·2^-50·Σ|a_i b_i|, and the
//       sum mag̃ of |a_i b_i| is within γ_3 of Σ|a_i b_i|, so |c̃| > 2^-50·mag̃ proves
//       sign(c̃) = sign(c). Otherwise (|cos Ω| ≲ 1e-15: rare) the long double decision of
//       slerp_reference decides (itself exact, falling back to an MPFR sum).
//    1. Minors: both products exact, one rounding: e_m ≤ u (the double-input case of the
//       long double proof needed 2u).
//    2. S̃ = sqrt(Σ m̃²): (2u + 6u)/2 + u = e_S ≤ 5u.  |p̃| = sqrt(Σ p_i²): the squares are
//       exact, 3 additions: 3u/2 + u = e_N ≤ 2.5u.  C̃ = Σ p_i q'_i: products exact,
//       |C̃ − C| ≤ γ_3·Σ|p_i q'_i| ≤ 3u·N.
//    3. Ω̃ = atan2(S̃, C̃): the input errors move Ω by ≤ sin Ω·(5u|cos Ω| + 3u), which is
//       ≤ 8u·Ω (relative) and ≤ 2.5u + 3u = 5.5u (absolute); A1d adds 2u·Ω. Relative: 10u
//       (stated: 12u). θ̃ = fl(t·Ω̃): |θ̃ − θ| ≤ |t|(5.5u + 2uΩ + uΩ) ≤ |t|(5.5 + 3π)u
//       ≤ 14.93|t|·u.
//    4. p̂_i = p_i/|p̃|: error ≤ 3.5u|p̂_i|.  ṽ_j = Σ_{i≠j} p_i m̃_ij: |ṽ_j − v_j| ≤ (u + γ_3)·
//       Σ_i |p_i||m_ij| ≤ 4u·|p|·S = 4u|v|; D̃ = fl(|p̃|·S̃): relative 2.5u + 5u + u = 8.5u;
//       ũ_j = ṽ_j/D̃: error ≤ 4u + 9.5u|û_j|.
//    5. s̃_i = fl(fl(c̃·p̂_i) + fl(s̃n·ũ_i)), with |g'| ≤ 1 and |cos||p̂_i| + |sin||û_i| ≤ 1 as
//       before: the error is at most
//         |θ̃ − θ|                                   (argument)          ≤ 14.93|t|u
//       + |cos|·3.5u|p̂_i| + |sin|·(4u + 9.5u|û_i|)    (step 4)            ≤ 13.5u
//       + 2u·(|cos||p̂_i| + |sin||û_i|)               (A1d, sin/cos)      ≤ 2u
//       + 2u·(|cos||p̂_i| + |sin||û_i|)               (2 products, 1 sum) ≤ 2u
//       = (17.5 + 14.93|t|)u  ≤  (19 + 16|t|)u = cheap_reference_d_bound(t); the slack
//       (1.5u + 1.07|t|u) covers the second-order terms (< 10³u² ≈ 10^-13 u).
//   The exactly known cases: S = 0 gives p̂ rounded (3.5u); the exact antipode uses π rounded
//   to double (error 1.1u < 2u) and û = i·p̂ (3.5u): within the same bound.
//   Cost: ~85 ns per call against ~350 ns for slerp_reference on the same float inputs (4.1×;
//   FastAngleTiming.DISABLED_OldVersusNewNanosecondsPerCall in fast_angle_test.cpp, run with
//   --gtest_also_run_disabled_tests, this 2-core machine under load); the short-arc decision
//   falls back to the long double (and rarely MPFR) code only for |cos Ω| ≲ 1e-15.
//
// USAGE
//   #include <orientcheck/accuracy/reference.hpp>
//   using namespace orientcheck::accuracy;
//   const orient::Quat<double> p{1, 0, 0, 0}, q{0.7071067811865476, 0, 0, 0.7071067811865476};
//   const SlerpReference<long double> s = slerp_reference(p, q, 0.5, orient::Path::shortest);
//   // s.value ≈ (cos π/8, 0, 0, sin π/8), each component within cheap_reference_bound(0.5L);
//   // s.omega = π/4 (4D), s.rotation_speed() = π/2 rad per unit t (3D).
//   const auto hp = slerp_reference_mpfr<40>(p, q, 0.5, orient::Path::shortest);  // 134 bits
//   // float inputs, double evaluation (bound cheap_reference_d_bound(t), ≤ 3.9e-15):
//   const SlerpReference<double> d = slerp_reference_d(orient::Quat<float>{1, 0, 0, 0},
//       orient::Quat<float>{0.70710677f, 0, 0, 0.70710677f}, 0.5f, orient::Path::shortest);
#pragma once

#include <boost/multiprecision/mpfr.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <type_traits>

#include <orient/interpolate.hpp>
#include <orient/quat.hpp>

namespace orientcheck::accuracy {

static_assert(std::numeric_limits<long double>::digits == 64,
              "the cheap reference's bound is derived for the x87 80-bit long double (64-bit significand)");
static_assert(std::numeric_limits<double>::digits == 53 && std::numeric_limits<float>::digits == 24,
              "IEEE binary32/binary64 inputs assumed");
#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#error "reference.hpp: the exact products of doubles need double arithmetic without extended evaluation"
#endif

/// MPFR number with Digits10 decimal digits, expression templates off (docs/references/pitfalls.md).
/// Mpfr<40> (134 bits) is the same type as orientcheck::Reference and accuracy::Mp.
template <unsigned Digits10 = 40>
using Mpfr = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<Digits10>,
                                           boost::multiprecision::et_off>;

/// Unit roundoff of long double, u = 2^-64 (half its machine epsilon 2^-63).
inline constexpr long double ld_unit_roundoff = 0x1p-64L;

/// Proven componentwise bound of slerp_reference at this t (see the header comment):
/// (24 + 23·|t|)·2^-64, i.e. ≤ 47·2^-64 ≈ 2.55e-18 for t ∈ [0, 1].
inline long double cheap_reference_bound(long double t) { return (24.0L + 23.0L * std::fabs(t)) * ld_unit_roundoff; }

/// Proven relative bound of SlerpReference<long double>::omega (and of rotation_speed): 16u.
inline constexpr long double cheap_omega_relative_bound = 16.0L * ld_unit_roundoff;

/// Unit roundoff of double, u = 2^-53 (half its machine epsilon 2^-52).
inline constexpr double d_unit_roundoff = 0x1p-53;

/// Proven componentwise bound of slerp_reference_d (float inputs, double evaluation) at this t
/// (see the header comment): (19 + 16·|t|)·2^-53, i.e. ≤ 35·2^-53 ≈ 3.9e-15 for t ∈ [0, 1].
inline double cheap_reference_d_bound(double t) { return (19.0 + 16.0 * std::fabs(t)) * d_unit_roundoff; }

/// Proven relative bound of SlerpReference<double>::omega from slerp_reference_d (and of
/// rotation_speed): 12·2^-53.
inline constexpr double cheap_omega_d_relative_bound = 12.0 * d_unit_roundoff;

/// Precision in bits of Mpfr<Digits10> (Boost rounds decimal digits up: 40 → 134, 34 → 114).
template <unsigned Digits10>
inline int mpfr_bits() {
  return std::numeric_limits<Mpfr<Digits10>>::digits;
}

/// Proven componentwise bound of slerp_reference_mpfr<Digits10> at this t: (24 + 23|t|)·2^-P.
template <unsigned Digits10 = 40>
inline Mpfr<Digits10> mpfr_reference_bound(const Mpfr<Digits10>& t) {
  return Mpfr<Digits10>(ldexp(Mpfr<Digits10>(24) + Mpfr<Digits10>(23) * abs(t), -mpfr_bits<Digits10>()));
}

/// The reference slerp and the derived quantities an accuracy metric needs, in scalar R
/// (long double or Mpfr<D>; double from slerp_reference_d). See the header comment for
/// definitions and error bounds.
template <class R>
struct SlerpReference {
  orient::Quat<R> value;  ///< s(t) = slerp(p̂, q̂', t), unit to within the bound
  R omega;                ///< Ω ∈ [0, π], the 4D angle between p̂ and q̂' (half the 3D angle)
  bool flipped = false;   ///< q' = −q (Path::shortest and p·q < 0, decided exactly)
  bool antipodal = false; ///< q̂' = −p̂ exactly: the defined great circle through i·p̂ was used
  bool valid = true;      ///< false for zero or non-finite input (then everything is NaN)

  /// 3D rotation angle swept per unit t, 2Ω (constant along the reference; radians).
  R rotation_speed() const { return R(R(2) * omega); }
  /// 3D angle swept from p̂ at parameter t: 2tΩ (not wrapped; > π on long as-given arcs).
  R traveled_angle(const R& t) const { return R(R(R(2) * t) * omega); }
  /// 3D rotation angle between p̂ and s(t), in [0, π]: 2·min(tΩ, π − tΩ) for tΩ ∈ [0, π]
  /// (the rotation angle of p̂⁻¹·s(t); equals traveled_angle(t) while tΩ ≤ π/2).
  R rotation_angle_from_p(const R& t) const {
    using std::abs;
    const R a = R(abs(R(t * omega)));
    const R b = R(pi_of() - a);
    return R(R(2) * (a < b ? a : b));
  }

 private:
  static R pi_of() {
    if constexpr (std::is_same_v<R, long double>) return 3.141592653589793238462643383279502884L;
    else if constexpr (std::is_same_v<R, double>) return 3.141592653589793;
    else {
      R x;
      mpfr_const_pi(x.backend().data(), MPFR_RNDN);
      return x;
    }
  }
};

namespace detail {

/// Owns an mpfr_t of the given precision (for the few raw-MPFR steps: exact sums).
struct MpfrVar {
  mpfr_t v;
  explicit MpfrVar(mpfr_prec_t bits) { mpfr_init2(v, bits); }
  ~MpfrVar() { mpfr_clear(v); }
  MpfrVar(const MpfrVar&) = delete;
  MpfrVar& operator=(const MpfrVar&) = delete;
};

template <class F>
inline void check_input_type() {
  static_assert(std::is_same_v<F, float> || std::is_same_v<F, double>,
                "the references take float or double inputs (exact in long double and in MPFR)");
}

template <class F>
inline void components(const orient::Quat<F>& q, double (&out)[4]) {
  out[0] = static_cast<double>(q.w);
  out[1] = static_cast<double>(q.x);
  out[2] = static_cast<double>(q.y);
  out[3] = static_cast<double>(q.z);
}

inline bool usable(const double (&a)[4]) {
  bool nonzero = false;
  for (double x : a) {
    if (!std::isfinite(x)) return false;
    if (x != 0) nonzero = true;
  }
  return nonzero;
}

/// The exact sign (−1, 0, +1) of Σ a_i·b_i for double a, b: each product is exact at 128
/// bits (53 + 53 ≤ 128), and mpfr_sum rounds the exact sum correctly, which preserves its
/// sign (MPFR's exponent range cannot underflow here).
inline int exact_dot_sign(const double (&a)[4], const double (&b)[4]) {
  MpfrVar p0(128), p1(128), p2(128), p3(128), sum(128);
  mpfr_ptr prods[4] = {p0.v, p1.v, p2.v, p3.v};
  for (int i = 0; i < 4; ++i) {
    mpfr_set_d(prods[i], a[i], MPFR_RNDN);
    mpfr_mul_d(prods[i], prods[i], b[i], MPFR_RNDN);  // exact
  }
  mpfr_sum(sum.v, prods, 4, MPFR_RNDN);
  return mpfr_sgn(sum.v);
}

/// Index pairs (i, j), i < j, of the six 2×2 minors m_ij = a_i b_j − a_j b_i.
inline constexpr int minor_pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/// The minor of index pair k as a signed function of (i, j) with i != j: +m for i < j.
template <class R>
inline R minor_at(const R (&m)[6], int i, int j) {
  // Index of the pair {min, max} in minor_pairs.
  const int a = i < j ? i : j, b = i < j ? j : i;
  const int k = a == 0 ? b - 1 : (a == 1 ? b + 1 : 5);
  return i < j ? m[k] : R(-m[k]);
}

__extension__ typedef __float128 binary128;

/// a·d − b·c for doubles, to relative error ≤ 2u(1 + 2^-49) in long double (derivation, step 1).
/// Fast path: exact double-double products by FMA. Components outside [2^-480, 2^480] (whose
/// products could leave the normal double range) take the exact binary128 path.
inline long double minor_ld(double a, double d, double b, double c) {
  const auto normal_range = [](double x) { return x == 0 || (std::fabs(x) >= 0x1p-480 && std::fabs(x) <= 0x1p480); };
  if (!(normal_range(a) && normal_range(b) && normal_range(c) && normal_range(d))) {
    // binary128: both products exact (106 ≤ 113 bits, exponent range ample), one rounding
    // to binary128 (2^-113) and one to long double (u).
    const binary128 x = static_cast<binary128>(a) * static_cast<binary128>(d);
    const binary128 y = static_cast<binary128>(b) * static_cast<binary128>(c);
    return static_cast<long double>(x - y);
  }
  const double h1 = a * d, l1 = std::fma(a, d, -h1);  // a·d = h1 + l1 exactly
  const double h2 = b * c, l2 = std::fma(b, c, -h2);  // b·c = h2 + l2 exactly
  const long double hd = static_cast<long double>(h1) - static_cast<long double>(h2);
  const long double ld = static_cast<long double>(l1) - static_cast<long double>(l2);
  return hd + ld;
}

/// Long double minors of (a, b): float inputs exactly multiplied, one rounding; doubles as
/// minor_ld.
template <class F>
inline void minors_ld(const double (&a)[4], const double (&b)[4], long double (&m)[6]) {
  for (int k = 0; k < 6; ++k) {
    const int i = minor_pairs[k][0], j = minor_pairs[k][1];
    if constexpr (std::is_same_v<F, float>) {
      m[k] = static_cast<long double>(a[i]) * static_cast<long double>(b[j]) -
             static_cast<long double>(a[j]) * static_cast<long double>(b[i]);
    } else {
      m[k] = minor_ld(a[i], b[j], a[j], b[i]);
    }
  }
}

/// Decides q' for the path, exactly; returns true if q' = −q.
inline bool decide_flip_ld(const double (&a)[4], const double (&b)[4], orient::Path path) {
  if (path != orient::Path::shortest) return false;
  long double c = 0, mag = 0;
  for (int i = 0; i < 4; ++i) {
    const long double pr = static_cast<long double>(a[i]) * static_cast<long double>(b[i]);
    c += pr;
    mag += std::fabs(pr);
  }
  // |c − exact| ≤ γ_4·Σ|a_i b_i| ≈ 2^-62·Σ|a_i b_i|, and the computed mag is within γ_4 of
  // Σ|a_i b_i|: beyond 2^-60·mag the computed sign is the exact one. Otherwise ask MPFR.
  if (std::fabs(c) > 0x1p-60L * mag) return c < 0;
  return exact_dot_sign(a, b) < 0;
}

}  // namespace detail

/// The cheap (long double) reference: see the header comment for the definition, the proven
/// bound cheap_reference_bound(t) and its assumptions. F = float or double; t any of float,
/// double, long double (converted exactly).
template <class F, class Tt>
SlerpReference<long double> slerp_reference(const orient::Quat<F>& p, const orient::Quat<F>& q, const Tt& t,
                                            orient::Path path) {
  detail::check_input_type<F>();
  static_assert(std::is_floating_point_v<Tt>, "t is float, double or long double");
  using LD = long double;
  SlerpReference<LD> out;
  double a[4], b[4];
  detail::components(p, a);
  detail::components(q, b);
  const LD tl = static_cast<LD>(t);
  if (!detail::usable(a) || !detail::usable(b) || !std::isfinite(tl)) {
    const LD nan = std::numeric_limits<LD>::quiet_NaN();
    out.value = {nan, nan, nan, nan};
    out.omega = nan;
    out.valid = false;
    return out;
  }
  out.flipped = detail::decide_flip_ld(a, b, path);
  if (out.flipped)
    for (double& x : b) x = -x;

  LD m[6];
  detail::minors_ld<F>(a, b, m);
  LD s2 = 0, c = 0, n2 = 0;
  for (int k = 0; k < 6; ++k) s2 += m[k] * m[k];
  for (int i = 0; i < 4; ++i) {
    c += static_cast<LD>(a[i]) * static_cast<LD>(b[i]);
    n2 += static_cast<LD>(a[i]) * static_cast<LD>(a[i]);
  }
  const LD np = std::sqrt(n2);
  LD ph[4], uh[4];
  for (int i = 0; i < 4; ++i) ph[i] = static_cast<LD>(a[i]) / np;
  if (s2 == 0) {  // exactly parallel (the minors are exact-zero iff the true ones are)
    if (c > 0) {
      out.omega = 0;
      out.value = {ph[0], ph[1], ph[2], ph[3]};
      return out;
    }
    out.antipodal = true;
    out.omega = 3.141592653589793238462643383279502884L;
    uh[0] = -ph[1], uh[1] = ph[0], uh[2] = -ph[3], uh[3] = ph[2];  // i·p̂
  } else {
    const LD s = std::sqrt(s2);
    out.omega = std::atan2(s, c);
    const LD dn = np * s;
    for (int j = 0; j < 4; ++j) {
      LD v = 0;
      for (int i = 0; i < 4; ++i)
        if (i != j) v += static_cast<LD>(a[i]) * detail::minor_at(m, i, j);
      uh[j] = v / dn;
    }
  }
  const LD theta = tl * out.omega;
  const LD co = std::cos(theta), si = std::sin(theta);
  out.value = {co * ph[0] + si * uh[0], co * ph[1] + si * uh[1], co * ph[2] + si * uh[2], co * ph[3] + si * uh[3]};
  return out;
}

/// The double reference for FLOAT inputs (see "DOUBLE REFERENCE FOR FLOAT INPUTS" in the
/// header comment): the definition and formula of slerp_reference evaluated in double, proven
/// componentwise bound cheap_reference_d_bound(t) = (19 + 16|t|)·2^-53 under A1d/A2d; Ω to
/// relative cheap_omega_d_relative_bound; the short-arc sign decided exactly. t must be a
/// float (another type would be rounded silently: the overload below rejects it).
inline SlerpReference<double> slerp_reference_d(const orient::Quat<float>& p, const orient::Quat<float>& q, float t,
                                                orient::Path path) {
  SlerpReference<double> out;
  double a[4], b[4];
  detail::components(p, a);
  detail::components(q, b);
  const double td = static_cast<double>(t);
  if (!detail::usable(a) || !detail::usable(b) || !std::isfinite(td)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.value = {nan, nan, nan, nan};
    out.omega = nan;
    out.valid = false;
    return out;
  }
  // Step 0: C = p·q from exact products (float × float fits in 48 bits), and its exact sign.
  double c = 0, mag = 0;
  for (int i = 0; i < 4; ++i) {
    const double pr = a[i] * b[i];  // exact
    c += pr;
    mag += std::fabs(pr);
  }
  if (path == orient::Path::shortest) {
    // |c − exact| ≤ γ_3·Σ|a_i b_i| < 2^-51·Σ|a_i b_i|: beyond 2^-50·mag the sign is exact.
    out.flipped = std::fabs(c) > 0x1p-50 * mag ? c < 0 : detail::decide_flip_ld(a, b, path);
  }
  if (out.flipped) {
    for (double& x : b) x = -x;
    c = -c;
  }
  // Step 1: minors, both products exact, one rounding each.
  double m[6];
  for (int k = 0; k < 6; ++k) {
    const int i = detail::minor_pairs[k][0], j = detail::minor_pairs[k][1];
    m[k] = a[i] * b[j] - a[j] * b[i];
  }
  double s2 = 0, n2 = 0;
  for (int k = 0; k < 6; ++k) s2 += m[k] * m[k];
  for (int i = 0; i < 4; ++i) n2 += a[i] * a[i];  // squares exact
  const double np = std::sqrt(n2);
  double ph[4], uh[4];
  for (int i = 0; i < 4; ++i) ph[i] = a[i] / np;
  if (s2 == 0) {  // exactly parallel (the minors are exact-zero iff the true ones are)
    if (c > 0) {
      out.omega = 0;
      out.value = {ph[0], ph[1], ph[2], ph[3]};
      return out;
    }
    out.antipodal = true;
    out.omega = 3.141592653589793;
    uh[0] = -ph[1], uh[1] = ph[0], uh[2] = -ph[3], uh[3] = ph[2];  // i·p̂
  } else {
    const double s = std::sqrt(s2);
    out.omega = std::atan2(s, c);
    const double dn = np * s;
    for (int j = 0; j < 4; ++j) {
      double v = 0;
      for (int i = 0; i < 4; ++i)
        if (i != j) v += a[i] * detail::minor_at(m, i, j);
      uh[j] = v / dn;
    }
  }
  const double theta = td * out.omega;
  const double co = std::cos(theta), si = std::sin(theta);
  out.value = {co * ph[0] + si * uh[0], co * ph[1] + si * uh[1], co * ph[2] + si * uh[2], co * ph[3] + si * uh[3]};
  return out;
}

/// Rejects a t that is not a float (double or long double would be rounded to float silently).
template <class Tt>
SlerpReference<double> slerp_reference_d(const orient::Quat<float>& p, const orient::Quat<float>& q, Tt t,
                                         orient::Path path) = delete;

/// The MPFR reference at Digits10 decimal digits (≥ 106 bits): the same formula with every
/// operation correctly rounded; bound mpfr_reference_bound<Digits10>(t), unconditional.
template <unsigned Digits10 = 40, class F, class Tt>
SlerpReference<Mpfr<Digits10>> slerp_reference_mpfr(const orient::Quat<F>& p, const orient::Quat<F>& q, const Tt& t,
                                                    orient::Path path) {
  detail::check_input_type<F>();
  static_assert(std::is_floating_point_v<Tt>, "t is float, double or long double");
  using R = Mpfr<Digits10>;
  static_assert(std::numeric_limits<R>::digits >= 106, "products of doubles must be exact: at least 106 bits");
  SlerpReference<R> out;
  double a[4], b[4];
  detail::components(p, a);
  detail::components(q, b);
  if (!detail::usable(a) || !detail::usable(b) || !std::isfinite(static_cast<long double>(t))) {
    const R nan = std::numeric_limits<R>::quiet_NaN();
    out.value = {nan, nan, nan, nan};
    out.omega = nan;
    out.valid = false;
    return out;
  }
  out.flipped = path == orient::Path::shortest && detail::exact_dot_sign(a, b) < 0;
  if (out.flipped)
    for (double& x : b) x = -x;
  R A[4], B[4];
  for (int i = 0; i < 4; ++i) A[i] = R(a[i]), B[i] = R(b[i]);
  R m[6];
  for (int k = 0; k < 6; ++k) {
    const int i = detail::minor_pairs[k][0], j = detail::minor_pairs[k][1];
    m[k] = R(A[i] * B[j]) - R(A[j] * B[i]);  // products exact (≥ 106 bits), one rounding
  }
  R s2(0), c(0), n2(0);
  for (int k = 0; k < 6; ++k) s2 += m[k] * m[k];
  for (int i = 0; i < 4; ++i) c += A[i] * B[i], n2 += A[i] * A[i];
  const R np = sqrt(n2);
  R ph[4], uh[4];
  for (int i = 0; i < 4; ++i) ph[i] = A[i] / np;
  if (s2 == 0) {
    if (c > 0) {
      out.omega = 0;
      out.value = {ph[0], ph[1], ph[2], ph[3]};
      return out;
    }
    out.antipodal = true;
    mpfr_const_pi(out.omega.backend().data(), MPFR_RNDN);
    uh[0] = -ph[1], uh[1] = ph[0], uh[2] = -ph[3], uh[3] = ph[2];
  } else {
    const R s = sqrt(s2);
    out.omega = atan2(s, c);
    const R dn = np * s;
    for (int j = 0; j < 4; ++j) {
      R v(0);
      for (int i = 0; i < 4; ++i)
        if (i != j) v += A[i] * detail::minor_at(m, i, j);
      uh[j] = v / dn;
    }
  }
  R tr;
  mpfr_set_ld(tr.backend().data(), static_cast<long double>(t), MPFR_RNDN);  // exact (≥ 64 bits)
  const R theta = tr * out.omega;
  const R co = cos(theta), si = sin(theta);
  out.value = {R(co * ph[0] + si * uh[0]), R(co * ph[1] + si * uh[1]), R(co * ph[2] + si * uh[2]),
               R(co * ph[3] + si * uh[3])};
  return out;
}

}  // namespace orientcheck::accuracy
