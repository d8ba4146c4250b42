// orientcheck/accuracy/fast_angle.hpp — the 3D rotation angle between two unit quaternions,
// fast and with a proven relative error bound, in double and in long double: the angle
// measurement of the accuracy engine's rounding study (a = the reference, b = a method's
// result, normalized).
//
// WHAT IS COMPUTED
//   rotation_angle_between_units(unit_a, unit_b) approximates, for the given a and b (taken as
//   exact numbers of type R = double or long double),
//       θ(a, b) = 4·atan2(|a − b'|, |a + b'|),   b' = b or −b, whichever is nearer to a,
//   which is orient::angle_between's definition: for unit a, b the angle of the rotation a⁻¹·b
//   in [0, π] (|a ∓ b'| = 2 sin(φ), 2 cos(φ) with φ ≤ π/4 the 4D half-angle; θ = 4φ). With
//   D = min(|a − b|, |a + b|) and E = max(...) (so the nearer sign needs no dot product and no
//   rounding can pick the farther one), θ = 4·atan2(D, E) = 4·asin(x), x = D/√(D² + E²).
//   For exactly unit a, b this is 4·asin(|a − b'|/2); dividing by √(D² + E²) = √(2|a|² + 2|b|²)
//   instead of 2 makes the formula equal θ(a, b) for inputs that are unit only to their
//   rounding too, so the bound below needs no unit-norm tolerance.
//
// HOW
//   x ≤ 1/16 (θ ≤ 0.2502 rad, every float method's rounding error and most approximation
//   errors): the Taylor series asin x = Σ_k c_k x^(2k+1), c_k = (2k)!/(4^k (k!)² (2k+1)), to
//   k = K − 1 (K = 7 terms in double, 8 in long double), as x + (x·y)·(c_1 + y(c_2 + …)),
//   y = x². Truncation: the c_k decrease, so the remainder is ≤ c_K x^(2K+1)/(1 − x²), i.e.
//   relative ≤ c_K x^(2K)/(1 − x²): double c_7·2^-56·(256/255) = 0.0018u, long double
//   c_8·2^-64·(256/255) = 0.012u.  Otherwise: 4·atan2(D, E) with the libm atan2.
//
// PROVEN BOUND (first order; u the unit roundoff of R; the neglected terms are below 10²u²)
//   |θ̃ − θ(a, b)| ≤ rotation_angle_relative_bound<R>·θ(a, b), with the bound
//     double:      10·2^-53 ≈ 1.1e-15      long double: 12·2^-64 ≈ 6.5e-19,
//   for all finite a, b, not both zero, near unit (|a|, |b| ≤ 2^100, no overflow) and with no
//   underflow in Σ(a_i ∓ b_i)²: that holds for θ ≥ 2^-470 in double (below, the absolute error
//   is ≤ 2^-530) and for every θ of practical size in long double. a = ±b gives θ = 0 exactly.
//   Assumptions: the four operations and sqrt correctly rounded (IEEE 754, x87 in its default
//   extended mode); atan2 (double: glibc ≤ 1 ulp, the maximum of the glibc manual's "Errors
//   in Math Functions" table for x86_64, as A1d of reference.hpp; long double: atan2l ≤ 2 ulp,
//   A1 of reference.hpp; both measured against MPFR in reference_test). Derivation:
//    1. d_i = fl(a_i − b_i), e_i = fl(a_i + b_i): one rounding of exact inputs, relative u
//       (no cancellation problem: the inputs are exact). D̃² = Σ d̃_i², Ẽ² likewise: relative
//       2u + u + γ_3 = 6u (positive terms); the min and the max keep that.
//    2. Series path: x̃ = sqrt(fl(D̃²/fl(D̃² + Ẽ²))): relative (6u + 7u + u)/2 + u = 8u; asin's
//       condition number x/(√(1 − x²) asin x) ≤ 1 + x²/3 ≤ 1.0014 carries it as 8.02u. The
//       series: the correction (x·y)·h is ≤ 0.0007x and carries ≤ 6u of its own (y, x·y, h,
//       the coefficients' rounding), so 0.005u, plus 1u for the final addition and the
//       truncation (≤ 0.012u). Total ≤ 9.04u; the factor 4 is exact.
//    3. atan2 path: D̃ = sqrt(D̃²), Ẽ: relative 3u + u = 4u each; φ = atan2(D, E) moves by
//       ≤ (E·4uD + D·4uE)/(D² + E²) = 8u·sin φ cos φ ≤ 8u·φ; libm adds 2u·φ (double) or 4u·φ
//       (long double). Total 10u (double), 12u (long double).
//   As a measure of the angle between the EXACT rotations s and r̂ that a and b approximate,
//   add the inputs' own errors: θ is 2√2-Lipschitz in each argument (|∂θ/∂a| ≤
//   4(D + E)/(D² + E²) ≤ 4√2/√(D² + E²) ≈ 2√2), so
//     |θ̃ − θ(s, r̂)| ≤ rotation_angle_relative_bound<R>·θ + 2√2·(|a − s|₂ + |b − r̂|₂).
//   E.g. the float study: a = slerp_reference_d (|a − s|₂ ≤ 2·35·2^-53 = 7.8e-15), b = the
//   float result normalized in double by orient::normalized (componentwise relative 6u, so
//   |b − r̂|₂ ≤ 6·2^-53): ≤ 1.1e-15·θ + 2.4e-14 rad.
//
// MEASURED (fast_angle_test, 30000 pairs per type against 4·atan2 in MPFR at 134 bits, angles
//   from 2e-20 to π, half of them on the series path): at most 3.6u (double) and 3.8u (long
//   double) relative, against the proven 10u and 12u.
// COST (FastAngleTiming.DISABLED_OldVersusNewNanosecondsPerCall, 2-core machine under load):
//   double ~25 ns on the series path and ~50 ns on the atan2 path, long double ~70 ns, each
//   with the normalization of b included; the study's former angle_to (orient::angle_between
//   in long double on both normalized) ~200 ns.
//
// USAGE
//   #include <orientcheck/accuracy/fast_angle.hpp>
//   const orient::Quat<double> ref = slerp_reference_d(p, q, t, orient::Path::shortest).value;
//   const orient::Quat<double> r = orient::normalized(lifted_result);  // in double
//   const double err = orientcheck::accuracy::rotation_angle_between_units(ref, r);
#pragma once

#include <cfloat>
#include <cmath>
#include <limits>
#include <type_traits>

#include <orient/quat.hpp>

namespace orientcheck::accuracy {

#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#error "fast_angle.hpp: the bound assumes double arithmetic without extended evaluation"
#endif

namespace detail {

/// Per type: number of series terms K (k = 0..K-1), the series' range of x, the proven bound.
template <class R>
struct FastAngle;

template <>
struct FastAngle<double> {
  static constexpr int terms = 7;                            // to x^13: truncation 0.0018u
  static constexpr double series_max = 0.0625;               // x ≤ 1/16: θ ≤ 0.2502 rad
  static constexpr double relative_bound = 10.0 * 0x1p-53;  // the atan2 path (series: 9.04u)
};

template <>
struct FastAngle<long double> {
  static_assert(std::numeric_limits<long double>::digits == 64, "bound derived for the x87 64-bit significand");
  static constexpr int terms = 8;                               // to x^15: truncation 0.012u
  static constexpr long double series_max = 0.0625L;            // x ≤ 1/16
  static constexpr long double relative_bound = 12.0L * 0x1p-64L;  // the atan2 path (series: 9.04u)
};

/// c_k = (2k)!/(4^k (k!)² (2k+1)), the Taylor coefficients of asin, k = 1..8 (c_0 = 1),
/// each rounded to R (exact rationals, rounded at compile time).
template <class R>
inline constexpr R asin_coefficients[9] = {R(1),           R(1) / R(6),         R(3) / R(40),
                                           R(5) / R(112),  R(35) / R(1152),     R(63) / R(2816),
                                           R(231) / R(13312), R(143) / R(10240), R(6435) / R(557056)};

}  // namespace detail

/// Proven relative error bound of rotation_angle_between_units<R> (see the header comment):
/// 10·2^-53 for double, 12·2^-64 for long double.
template <class R>
inline constexpr R rotation_angle_relative_bound = detail::FastAngle<R>::relative_bound;

/// The 3D rotation angle between unit a and unit b (the angle of a⁻¹·b, in [0, π]):
///   θ = 4·atan2(|a − b'|, |a + b'|),  b' = ±b the nearer sign  (= orient::angle_between),
/// as 4·asin(x), x = D/√(D² + E²), by a Taylor series for x ≤ 1/16 and libm's atan2 above;
/// relative error ≤ rotation_angle_relative_bound<R> (header comment). R = double or long
/// double. A non-finite component, or a = b = 0, gives NaN.
template <class R>
inline R rotation_angle_between_units(const orient::Quat<R>& unit_a, const orient::Quat<R>& unit_b) {
  static_assert(std::is_same_v<R, double> || std::is_same_v<R, long double>, "double or long double");
  using Tr = detail::FastAngle<R>;
  const R d0 = unit_a.w - unit_b.w, d1 = unit_a.x - unit_b.x, d2 = unit_a.y - unit_b.y, d3 = unit_a.z - unit_b.z;
  const R e0 = unit_a.w + unit_b.w, e1 = unit_a.x + unit_b.x, e2 = unit_a.y + unit_b.y, e3 = unit_a.z + unit_b.z;
  const R dd = d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
  const R ee = e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3;
  // The nearer sign: the smaller of the two distances (NaN compares false: NaN out).
  const R lo = dd < ee ? dd : ee, hi = dd < ee ? ee : dd;
  const R x = std::sqrt(lo / (lo + hi));  // sin φ, φ ∈ [0, π/4] the 4D half-angle
  if (x <= Tr::series_max) {
    const R y = x * x;
    R h = detail::asin_coefficients<R>[Tr::terms - 1];
    for (int k = Tr::terms - 2; k >= 1; --k) h = detail::asin_coefficients<R>[k] + y * h;
    return R(4) * (x + (x * y) * h);
  }
  if (std::isnan(x)) return x;  // a NaN or infinite component, or a = b = 0
  return R(4) * std::atan2(std::sqrt(lo), std::sqrt(hi));
}

}  // namespace orientcheck::accuracy
