// orient/fast_slerp.hpp — published fast approximations of slerp, transcribed exactly.
//
// Source of every formula and coefficient: docs/references/fast-slerp.md, which collects
// them from the original authors' public sources (cited per function below).
//
// Notation (as in docs/references/fast-slerp.md): p, q unit quaternions, ca = p·q, d = |ca|, α = acos(d) the
// 4D half-angle (the 3D rotation between p and q is 2α), t ∈ [0, 1]. Every method applies the
// shortest path itself (the caller passes q or −q, either works): the weight on q is negated
// when ca < 0, which is the same as interpolating toward q' = −q. Every method is
// "weights on p and q'", result = w_p·p + w_q·q'; all except Eberly's then normalize
// (detail::fast_normalized, the one reciprocal square root of nlerp).
//
// Precision: every published constant is written with ORIENT_CONSTANT(T, literal), so it is the
// nearest T to the published decimal (a float literal for float, a long double literal for long
// double, the decimal string parsed at full precision for MPFR): no constant goes through
// double at run time, and float code stays in float (the build uses -Wdouble-promotion). The
// structural constants (2, 3, ½, 1) are exact in every T. The methods' *approximation* error
// is therefore the same in every type (that of the published coefficients); only the rounding
// differs.
//
// Preconditions: unit p and q (the approximations are fitted to unit inputs); t ∈ [0, 1] (the
// polynomial time warps are fitted there). The results for other input are the formulas'
// values. NaN input propagates.
//
// "Measured accuracy" below: the largest 3D rotation angle (radians) between the normalized
// result and exact slerp over all pairs the shortest path produces (3D rotations 0°..180°) and
// t ∈ [0, 1], evaluated in 100-digit MPFR on a 401 × 401 grid (lib/tests/fast_slerp_test.cpp,
// which checks these bounds in every scalar type). docs/references/fast-slerp.md records no published accuracy
// figures, so these are orientcheck's own measurements. For comparison, nlerp: 0.142 rad.
#pragma once

#include <array>

#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/scalar.hpp>

namespace orient {

namespace detail {
/// normalize(w_p·p + w_q·q'), q' = sign(ca)·q folded into the weight: the common tail of the
/// normalizing methods. For unit p, q and w_p + w_q = 1 with both in [0, 1] (all the time
/// warps below keep t' ∈ [0, 1] for t ∈ [0, 1]), |x|² ≥ ½ and the fast normalization applies.
template <class T>
inline Quat<T> weighted_nlerp(const Quat<T>& p, const Quat<T>& q, const T& ca, const T& tp) {
  return fast_normalized(T(T(1) - tp) * p + (ca < T(0) ? T(-tp) : tp) * q);
}

/// Blow's time correction t' = 2k·t³ − 3k·t² + (1+k)·t, evaluated as t·(k·t·(2t − 3) + 1 + k)
/// with k = K·(1 − A·d)².
template <class T>
inline T blow_warp(const T& t, const T& d, const T& a, const T& k_max) {
  T factor = T(T(1) - a * d);
  factor = T(factor * factor);
  const T k = T(k_max * factor);
  return T(t * (k * t * (T(2) * t - T(3)) + T(1) + k));
}
}  // namespace detail

/// Jonathan Blow, "Hacking Quaternions", Game Developer, March 2002 (docs/references/fast-slerp.md §2), with the
/// constants printed in the article, A = 0.7878088, K = 0.5069269:
///   k = K·(1 − A·d)²,   t' = 2k·t³ − 3k·t² + (1+k)·t,   result = nlerp(p, q', t').
/// t' is evaluated directly for all t (the article gives no symmetric evaluation), so
/// t = 0 gives p exactly and t = 1 gives q' to within rounding (t'(1) = (1 − k) + k).
/// Measured accuracy: 0.0184 rad, at 180° rotations. For small angles it is WORSE than plain
/// nlerp: k(d = 1) = K·(1 − A)² = 0.023 ≠ 0, so the warp does not vanish as α → 0 and leaves an
/// O(α) error (3.7e-4 rad at a 10° rotation, where nlerp's O(α³) error is 2.1e-5).
template <class T>
inline Quat<T> slerp_blow_article(const Quat<T>& p, const Quat<T>& q, const T& t) {
  const T ca = dot(p, q);
  const T d = math::abs(ca);
  const T tp = detail::blow_warp(t, d, ORIENT_CONSTANT(T, 0.7878088), ORIENT_CONSTANT(T, 0.5069269));
  return detail::weighted_nlerp(p, q, ca, tp);
}

/// Jonathan Blow's published sample code for "Hacking Quaternions" (docs/references/fast-slerp.md §2), with its
/// constants ATTENUATION A = 0.82279687 and WORST_CASE_SLOPE K = 0.58549219 and its symmetric
/// evaluation:
///   counter_warp(t) = t·(k·t·(2t − 3) + 1 + k),  k = K·(1 − A·d)²,  d = p·q' = |ca|,
///   t' = counter_warp(t) for t ≤ ½,  t' = 1 − counter_warp(1 − t) otherwise,
///   result = nlerp(p, q', t').
/// The symmetric evaluation makes t = 1 exact (1 − counter_warp(0) = 1) and the warp exactly
/// antisymmetric about ½ in floating point.
/// Measured accuracy: 0.0427 rad at 180° rotations, worse there than the article's constants
/// (better at most rotation angles below about 115°); like them, k(1) = 0.018 ≠ 0 gives an
/// O(α) error at small angles (3.0e-4 rad at 10°).
template <class T>
inline Quat<T> slerp_blow_code(const Quat<T>& p, const Quat<T>& q, const T& t) {
  const T ca = dot(p, q);
  const T d = math::abs(ca);
  const T a = ORIENT_CONSTANT(T, 0.82279687);
  const T k = ORIENT_CONSTANT(T, 0.58549219);
  const T tp = t <= T(0.5) ? detail::blow_warp(t, d, a, k) : T(T(1) - detail::blow_warp(T(T(1) - t), d, a, k));
  return detail::weighted_nlerp(p, q, ca, tp);
}

/// Which published coefficients the Kapoulkine methods use (docs/references/fast-slerp.md §3).
enum class KapoulkineCoefficients {
  post,      ///< the short coefficients printed in the blog posts (6 significant digits)
  notebook,  ///< the full-precision fit from the author's notebook (≈ 16 digits)
};

namespace detail {
/// Kapoulkine's time correction t' = t + K·t·(t − ½)·(t − 1) and the normalized weighted sum.
template <class T>
inline Quat<T> kapoulkine_finish(const Quat<T>& p, const Quat<T>& q, const T& ca, const T& t, const T& k) {
  const T tp = T(t + k * t * (t - T(0.5)) * (t - T(1)));
  return weighted_nlerp(p, q, ca, tp);
}

/// K0(d) = c0 − c1·d + c2·d², Horner form.
template <class T, KapoulkineCoefficients C>
inline T kapoulkine_k0(const T& d) {
  if constexpr (C == KapoulkineCoefficients::post) {
    return T(ORIENT_CONSTANT(T, 0.931872) + d * (ORIENT_CONSTANT(T, 0.331442) * d - ORIENT_CONSTANT(T, 1.25654)));
  } else {
    return T(ORIENT_CONSTANT(T, 0.9318715216714115) +
             d * (ORIENT_CONSTANT(T, 0.3314415124580582) * d - ORIENT_CONSTANT(T, 1.2565373635681034)));
  }
}

/// K = A(d)·(t − ½)² + B(d) with A cubic and B quadratic in d (signs as in docs/references/fast-slerp.md:
/// the odd powers are subtracted), Horner form: A = a0 − d·(a1 − d·(a2 − d·a3)),
/// B = b0 − d·(b1 − d·b2).
template <class T>
inline T kapoulkine_k12(const T& d, const T& t, const T& a0, const T& a1, const T& a2, const T& a3, const T& b0,
                        const T& b1, const T& b2) {
  const T a = T(a0 - d * (a1 - d * (a2 - d * a3)));
  const T b = T(b0 - d * (b1 - d * b2));
  const T h = T(t - T(0.5));
  return T(a * h * h + b);
}
}  // namespace detail

/// Arseny Kapoulkine, "Approximating slerp" (2015), method K0 ("fnlerp"), docs/references/fast-slerp.md §3:
///   K = 0.931872 − 1.25654·d + 0.331442·d²   (C = post; C = notebook: 0.9318715216714115,
///                                             1.2565373635681034, 0.3314415124580582)
///   t' = t + K·t·(t − ½)·(t − 1),
///   result = normalize((1 − t')·p + (ca > 0 ? t' : −t')·q).
/// Endpoints: t' = t at t = 0 and t = 1 bit for bit (the result is then p or q' renormalized).
/// Measured accuracy: 8.41e-3 rad (180° rotations, t ≈ 0.09), post and notebook coefficients
/// alike.
template <KapoulkineCoefficients C = KapoulkineCoefficients::post, class T>
inline Quat<T> slerp_kapoulkine_k0(const Quat<T>& p, const Quat<T>& q, const T& t) {
  const T ca = dot(p, q);
  const T d = math::abs(ca);
  return detail::kapoulkine_finish(p, q, ca, t, detail::kapoulkine_k0<T, C>(d));
}

/// Arseny Kapoulkine, "Approximating slerp" (2015) / "Optimizing slerp" (2016), method K1
/// (docs/references/fast-slerp.md §3): as K0 with K = A1·(t − ½)² + B1,
///   A1 = 1.0615 − 2.97792·d + 2.89199·d² − 0.983735·d³
///        (notebook: 1.0614955141127433, 2.977916060065289, 2.8919879808130133, 0.9837346974152782)
///   B1 = 0.853322 − 1.07504·d + 0.225676·d²
///        (notebook: 0.8533221268232563, 1.075044136945437, 0.22567551596208954).
/// Measured accuracy: 1.10e-3 rad (near 172° rotations), both coefficient sets.
template <KapoulkineCoefficients C = KapoulkineCoefficients::post, class T>
inline Quat<T> slerp_kapoulkine_k1(const Quat<T>& p, const Quat<T>& q, const T& t) {
  const T ca = dot(p, q);
  const T d = math::abs(ca);
  T k;
  if constexpr (C == KapoulkineCoefficients::post) {
    k = detail::kapoulkine_k12(d, t, ORIENT_CONSTANT(T, 1.0615), ORIENT_CONSTANT(T, 2.97792),
                               ORIENT_CONSTANT(T, 2.89199), ORIENT_CONSTANT(T, 0.983735), ORIENT_CONSTANT(T, 0.853322),
                               ORIENT_CONSTANT(T, 1.07504), ORIENT_CONSTANT(T, 0.225676));
  } else {
    k = detail::kapoulkine_k12(d, t, ORIENT_CONSTANT(T, 1.0614955141127433), ORIENT_CONSTANT(T, 2.977916060065289),
                               ORIENT_CONSTANT(T, 2.8919879808130133), ORIENT_CONSTANT(T, 0.9837346974152782),
                               ORIENT_CONSTANT(T, 0.8533221268232563), ORIENT_CONSTANT(T, 1.075044136945437),
                               ORIENT_CONSTANT(T, 0.22567551596208954));
  }
  return detail::kapoulkine_finish(p, q, ca, t, k);
}

/// Arseny Kapoulkine, "Optimizing slerp" (2016), method K2 ("onlerp"), docs/references/fast-slerp.md §3: as K0
/// with K = A2·(t − ½)² + B2,
///   A2 = 1.0904 − 3.2452·d + 3.55645·d² − 1.43519·d³
///        (notebook: 1.090396913602512, 3.2451999891023524, 3.556454779847742, 1.4351868917790611)
///   B2 = 0.848013 − 1.06021·d + 0.215638·d²
///        (notebook: 0.8480127106348381, 1.060207692424315, 0.21563837097828362).
/// Measured accuracy: 7.76e-4 rad (180° rotations), both coefficient sets.
template <KapoulkineCoefficients C = KapoulkineCoefficients::post, class T>
inline Quat<T> slerp_kapoulkine_k2(const Quat<T>& p, const Quat<T>& q, const T& t) {
  const T ca = dot(p, q);
  const T d = math::abs(ca);
  T k;
  if constexpr (C == KapoulkineCoefficients::post) {
    k = detail::kapoulkine_k12(d, t, ORIENT_CONSTANT(T, 1.0904), ORIENT_CONSTANT(T, 3.2452),
                               ORIENT_CONSTANT(T, 3.55645), ORIENT_CONSTANT(T, 1.43519), ORIENT_CONSTANT(T, 0.848013),
                               ORIENT_CONSTANT(T, 1.06021), ORIENT_CONSTANT(T, 0.215638));
  } else {
    k = detail::kapoulkine_k12(d, t, ORIENT_CONSTANT(T, 1.090396913602512), ORIENT_CONSTANT(T, 3.2451999891023524),
                               ORIENT_CONSTANT(T, 3.556454779847742), ORIENT_CONSTANT(T, 1.4351868917790611),
                               ORIENT_CONSTANT(T, 0.8480127106348381), ORIENT_CONSTANT(T, 1.060207692424315),
                               ORIENT_CONSTANT(T, 0.21563837097828362));
  }
  return detail::kapoulkine_finish(p, q, ca, t, k);
}

/// Which table of Eberly's λ_n (the factor on the last series term) to use (docs/references/fast-slerp.md §4).
enum class EberlyLambda {
  paper2011,    ///< the JGT 2011 paper and code ("onePlusMu")
  revised2023,  ///< the revised Geometric Tools table (2023), fitted for α ∈ [0, π/2]
};

namespace detail {
template <class T>
inline const std::array<T, 16>& eberly_lambda_2011() {
  static const std::array<T, 16> table = {
      ORIENT_CONSTANT(T, 1.62943436108234530), ORIENT_CONSTANT(T, 1.73965850021313961),
      ORIENT_CONSTANT(T, 1.79701067629566813), ORIENT_CONSTANT(T, 1.83291820510335812),
      ORIENT_CONSTANT(T, 1.85772477879039977), ORIENT_CONSTANT(T, 1.87596835698904785),
      ORIENT_CONSTANT(T, 1.88998444919711206), ORIENT_CONSTANT(T, 1.90110745351730037),
      ORIENT_CONSTANT(T, 1.91015881189952352), ORIENT_CONSTANT(T, 1.91767344933047190),
      ORIENT_CONSTANT(T, 1.92401541194159076), ORIENT_CONSTANT(T, 1.92944142668012797),
      ORIENT_CONSTANT(T, 1.93413793373091059), ORIENT_CONSTANT(T, 1.93824371262559758),
      ORIENT_CONSTANT(T, 1.94186426368404708), ORIENT_CONSTANT(T, 1.94508125972497303)};
  return table;
}

template <class T>
inline const std::array<T, 16>& eberly_lambda_2023() {
  static const std::array<T, 16> table = {
      ORIENT_CONSTANT(T, 1.5149656562200644050), ORIENT_CONSTANT(T, 1.6410179946672027729),
      ORIENT_CONSTANT(T, 1.7124880779005808851), ORIENT_CONSTANT(T, 1.7593545031636841358),
      ORIENT_CONSTANT(T, 1.7927054757060019163), ORIENT_CONSTANT(T, 1.8177479632959470113),
      ORIENT_CONSTANT(T, 1.8372872973294931409), ORIENT_CONSTANT(T, 1.8529805143706497006),
      ORIENT_CONSTANT(T, 1.8658739107798316681), ORIENT_CONSTANT(T, 1.8766626700393858052),
      ORIENT_CONSTANT(T, 1.8858276947289707159), ORIENT_CONSTANT(T, 1.8937127486228939599),
      ORIENT_CONSTANT(T, 1.9005703533887863266), ORIENT_CONSTANT(T, 1.9065903281211855624),
      ORIENT_CONSTANT(T, 1.9119182032942771965), ORIENT_CONSTANT(T, 1.9166674811124804201)};
  return table;
}

template <class T>
inline const std::array<T, 12>& eberly_lambda_restricted() {
  static const std::array<T, 12> table = {
      ORIENT_CONSTANT(T, 1.1021472152138613865), ORIENT_CONSTANT(T, 1.1239349540626744073),
      ORIENT_CONSTANT(T, 1.1351870374370363059), ORIENT_CONSTANT(T, 1.1421060160698368602),
      ORIENT_CONSTANT(T, 1.1468020192623136211), ORIENT_CONSTANT(T, 1.1502017494201659531),
      ORIENT_CONSTANT(T, 1.1527782928466798751), ORIENT_CONSTANT(T, 1.1547990001678465344),
      ORIENT_CONSTANT(T, 1.1564265502929687024), ORIENT_CONSTANT(T, 1.1577657226562501069),
      ORIENT_CONSTANT(T, 1.1588859375000000185), ORIENT_CONSTANT(T, 1.1598375000000000767)};
  return table;
}

/// The nested-form constants of Eberly's degree-N estimate, index 1..N (index 0 unused):
///   u_i = 1/(i(2i+1)),  v_i = i/(2i+1)  for i < N,
///   u_N = λ_N/(N(2N+1)),  v_N = λ_N·N/(2N+1).
/// Each is computed in T from exact integers (one correctly rounded division, one more rounding
/// for λ_N·N), never through double: for MPFR they are accurate to its 100 digits.
/// u_i·1 − v_i = 0 exactly for every i (u_1 and v_1 are the same division, also when scaled by
/// λ_1), so the estimate is exactly 1 at s = 1 and the endpoints are exact.
template <class T, int N>
struct EberlyCoefficients {
  std::array<T, N + 1> u{}, v{};
};

template <class T, int N>
inline EberlyCoefficients<T, N> make_eberly_coefficients(const T& lambda) {
  EberlyCoefficients<T, N> c;
  for (int i = 1; i <= N; ++i) {
    c.u[i] = T(T(1) / T(i * (2 * i + 1)));
    c.v[i] = T(T(i) / T(2 * i + 1));
  }
  c.u[N] = T(lambda / T(N * (2 * N + 1)));
  c.v[N] = T(T(lambda * T(N)) / T(2 * N + 1));
  return c;
}

/// The coefficients for (T, N, table), computed once (a function-local static: thread-safe
/// initialization, then one guard check per call).
template <class T, int N, EberlyLambda L>
inline const EberlyCoefficients<T, N>& eberly_coefficients() {
  static const EberlyCoefficients<T, N> c = make_eberly_coefficients<T, N>(
      L == EberlyLambda::paper2011 ? eberly_lambda_2011<T>()[N - 1] : eberly_lambda_2023<T>()[N - 1]);
  return c;
}

template <class T, int N>
inline const EberlyCoefficients<T, N>& eberly_coefficients_restricted() {
  static const EberlyCoefficients<T, N> c = make_eberly_coefficients<T, N>(eberly_lambda_restricted<T>()[N - 1]);
  return c;
}

/// g_N(s) ≈ sin(sα)/sin α in the nested form of the 2011 code:
///   g = s·(1 + b_1·(1 + b_2·(… (1 + b_N)))),  b_i = (u_i·s² − v_i)·(x − 1).
/// Evaluated from the inside out; N multiply-adds pairs, no division.
template <class T, int N>
inline T eberly_weight(const EberlyCoefficients<T, N>& c, const T& s, const T& xm1) {
  const T s2 = T(s * s);
  T r = T(1);
  for (int i = N; i >= 1; --i) r = T(T(1) + T(T(c.u[i] * s2 - c.v[i]) * xm1) * r);
  return T(s * r);
}

/// w_p·a + sign·w_q·b with Eberly's weights for cos α = x.
template <class T, int N>
inline Quat<T> eberly_combine(const EberlyCoefficients<T, N>& c, const Quat<T>& a, const Quat<T>& b, const T& x,
                              const T& s, bool negate_b) {
  const T xm1 = T(x - T(1));
  const T wb = eberly_weight(c, s, xm1);
  const T wa = eberly_weight(c, T(T(1) - s), xm1);
  return wa * a + (negate_b ? T(-wb) : wb) * b;
}
}  // namespace detail

/// David Eberly, "A Fast and Accurate Algorithm for Computing SLERP", Journal of Graphics, GPU,
/// and Game Tools 15(3), 2011 (docs/references/fast-slerp.md §4): no trigonometry, no division and NO
/// normalization (the result is used as is; its norm is 1 only to within the approximation
/// error). With x = d = |ca| = cos α and y = 1 − x, sin(tα)/sin α is estimated by the first
/// N terms of its series in y, the last one scaled by λ_N:
///   c_0(t) = t,  c_i(t) = c_{i−1}(t)·(i² − t²)/(i·(2i+1)),
///   g_N(t) = Σ_{i=0}^{N−1} c_i(t)·yⁱ + λ_N·c_N(t)·y^N,
///   result = g_N(1 − t)·p + sign(ca)·g_N(t)·q   (sign(0) = +1, as in the 2011 code),
/// evaluated in the nested form of the 2011 code (detail::eberly_weight). N = 1..16, the table
/// of λ_N chosen by L: EberlyLambda::paper2011 (the 2011 paper/code) or ::revised2023 (Geometric
/// Tools 2023, fitted for α ∈ [0, π/2], which is the range the shortest path gives).
/// Endpoints exact: g_N(0) = 0 and g_N(1) = 1 bit for bit (see EberlyCoefficients).
/// Measured accuracy over the full short range (the error is largest near 180° rotations, where
/// y = 1 and the series converges like 2⁻ᴺ), 3D angle after normalization / 4D |r − slerp|:
///   N = 8:  2011 table 1.76e-5 / 3.86e-5,  2023 table 1.66e-5 / 2.86e-5;
///   N = 16: 2011 table 2.99e-8 / 6.02e-8,  2023 table 2.55e-8 / 4.51e-8.
/// So N = 8 is a float-accuracy method only for small angles, not for α up to π/2; for double
/// accuracy use slerp_eberly_restricted. (For N ≤ 6 the 2011 table has the smaller angle error
/// and the 2023 table the smaller 4D error; from N = 7 on the 2023 table is better in both.)
template <int N, EberlyLambda L, class T>
inline Quat<T> slerp_eberly(const Quat<T>& p, const Quat<T>& q, const T& t) {
  static_assert(N >= 1 && N <= 16, "Eberly's tables cover degrees 1..16");
  const T ca = dot(p, q);
  return detail::eberly_combine(detail::eberly_coefficients<T, N, L>(), p, q, math::abs(ca), t, ca < T(0));
}

/// Eberly's estimate on the restricted range α ∈ [0, π/4] with midpoint reduction (Geometric
/// Tools' "R" variant, docs/references/fast-slerp.md §4), N = 1..12 with the "R" λ table. The halfway point of
/// the arc is computed exactly (to rounding) first,
///   cos(α/2) = √((1 + x)/2),   h = (p + q')/(2·cos(α/2))   (|p + q'| = 2 cos(α/2)),
/// and the estimate is applied on the half arc that contains t, whose angle α/2 ≤ π/4:
///   2t ≤ 1:  between p and h at parameter 2t;   otherwise between h and q' at 2t − 1.
/// One square root and one division more than slerp_eberly; still no trigonometry and no
/// normalization of the result.
/// Endpoints exact (g_N(0) = 0, g_N(1) = 1): t = 0 gives p, t = 1 gives q', t = ½ gives h.
/// Measured accuracy (3D angle / 4D |r − slerp|): N = 8: 7.03e-11 / 2.29e-10;
/// N = 12: 1.81e-14 / 6.05e-14 (about 80 ε of double).
template <int N, class T>
inline Quat<T> slerp_eberly_restricted(const Quat<T>& p, const Quat<T>& q, const T& t) {
  static_assert(N >= 1 && N <= 12, "Eberly's restricted-range table covers degrees 1..12");
  const T ca = dot(p, q);
  const Quat<T> q2 = ca < T(0) ? -q : q;
  const T x = math::abs(ca);
  const T ch = math::sqrt(T(T(T(1) + x) / T(2)));
  const Quat<T> h = (p + q2) / T(T(2) * ch);
  const detail::EberlyCoefficients<T, N>& c = detail::eberly_coefficients_restricted<T, N>();
  const T s = T(T(2) * t);
  if (s <= T(1)) return detail::eberly_combine(c, p, h, ch, s, false);
  return detail::eberly_combine(c, h, q2, ch, T(s - T(1)), false);
}

/// The seed's slide 46, transcribed literally — KNOWN-DEFECTIVE, kept so that the property
/// suite can flag it (docs/references/fast-slerp.md §2):
///   f = 1 − 0.7878088·cosAlpha;  k = 0.5069269;  f *= f;  k *= f;
///   b = 2k;  c = −3k;  d = 1 + k;  t' = t·(b·t + c) + d;   result = nlerp(p, q, t', shortest).
/// The last line omits Blow's final multiplication by t: it computes 2k·t² − 3k·t + 1 + k
/// instead of t·(2k·t² − 3k·t + 1 + k), so t'(0) = 1 + k ≠ 0 and t'(1) = 1: the result at t = 0
/// is not p (it fails the endpoint law), and the curve is not the time-corrected nlerp at all.
/// cosAlpha is taken as the SIGNED dot p·q (the slide does not say; Essential Math's
/// ApproxSlerp, the same authors' widely copied code with the same defect, uses the signed dot
/// in k): for p·q < 0 this is a second defect, k grows to K·(1 + A)² ≈ 1.62 instead of staying
/// ≤ K. The interpolation itself takes the shortest path and is normalized, as the slide's
/// context says ("also need to normalize", slide 48), so the result is unit.
template <class T>
inline Quat<T> slerp_slide46_literal(const Quat<T>& p, const Quat<T>& q, const T& t) {
  const T cos_alpha = dot(p, q);
  T f = T(T(1) - ORIENT_CONSTANT(T, 0.7878088) * cos_alpha);
  T k = ORIENT_CONSTANT(T, 0.5069269);
  f = T(f * f);
  k = T(k * f);
  const T b = T(T(2) * k);
  const T c = T(T(-3) * k);
  const T d = T(T(1) + k);
  const T tp = T(t * (b * t + c) + d);
  return nlerp(p, q, tp, Path::shortest);
}

}  // namespace orient
