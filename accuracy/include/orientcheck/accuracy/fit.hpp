// orientcheck/accuracy/fit.hpp — minimax fits of the time-warped nlerp methods (Blow, Kapoulkine
// K0/K1/K2, orientcheck's polyslerp) and MPFR-verified maxima of their approximation error.
//
// WHAT. Every method here is "nlerp with a corrected parameter": result = normalize((1 − t')·p
// + t'·q'), q' the shortest-path q, t' = warp(t, d) with d = p·q' = cos α (α ∈ [0, π/2] the 4D
// half-angle between p and q'; the 3D rotation from p to q' is 2α). Its error against exact slerp
// in EXACT arithmetic depends only on (α, t), because the method and slerp are both equivariant:
//   φ(t') = atan2(t'·sin α, (1 − t') + t'·cos α)     (4D angle of the nlerp result from p)
//   e(α, t) = 2·(φ(t') − t·α)                          (signed 3D rotation-angle error, rad)
// (the result and slerp lie on the same great circle, so the 3D angle between them is twice the
// difference of their 4D angles from p). This closed form is what is fitted and verified; the
// tests check it against orient's real methods evaluated in 100-digit MPFR. Rounding in float or
// double is NOT part of these numbers (that is the engine's rounding study).
// Every warp here is antisymmetric about ½ (t'(1 − t) = 1 − t'(t) in exact arithmetic), so
// e(α, 1 − t) = −e(α, t) and only t ∈ (0, ½) is scanned.
//
// RANGES. Range::full: α ∈ [0, π/2] (d ∈ [0, 1], rotations up to 180°). Range::le90: α ∈ [0, π/4]
// (d ≥ cos 45°, rotations up to 90°). Each range is fitted separately.
//
// FORMS (coefficient vectors in the order listed; the published conventions of docs/references/fast-slerp.md, so
// published constants are entered exactly as printed):
//   Form::blow            {A, K}:  k = K(1 − A·d)², t' = t + 2k·g(t)   (= Blow's 2k t³ − 3k t² + (1+k) t)
//   Form::kapoulkine_k0   {c0, c1, c2}:  K = c0 − c1·d + c2·d², t' = t + K·g(t)
//   Form::kapoulkine_k12  {a0, a1, a2, a3, b0, b1, b2}:  K = (a0 − a1 d + a2 d² − a3 d³)·h²
//                                           + (b0 − b1 d + b2 d²),  t' = t + K·g(t)   (K1 and K2)
//   Form::polyslerp       {c_ik}:  t' = t + g(t)·y·(2/3 + y·R(u, y)),  R = Σ c_ik·uⁱ·yᵏ
// with h = t − ½, g(t) = t·(t − ½)·(t − 1), u = (2t − 1)² ∈ [0, 1], y = 1 − d ∈ [0, 1].
// Why this polyslerp form (docs/references/fast-slerp.md §5: Busser's coefficients are not public, so this is
// orientcheck's own polynomial of the same kind, labelled as such):
//   g(0) = g(1) = 0: the endpoints are exact; g(1 − t) = −g(t) and u(1 − t) = u(t): the symmetry
//   t'(1 − t) = 1 − t'(t) holds exactly in exact arithmetic, so the method is reversible;
//   the exact warp (the t* with nlerp(t*) = slerp(t), t* = sin tα / (sin tα + sin(1−t)α)) is
//   t* = t + g(t)·(α²/3 + O(α⁴)), and α²/3 = (2/3)·y + O(y²): the fixed 2/3 matches it to second
//   order, so the error vanishes like α⁵ as α → 0 (nlerp's like α³; Blow's only like α, since
//   k(1) = K(1 − A)² ≠ 0), whatever the fitted R;
//   R's terms: polyslerp_terms(degree) (the measurements behind the choice are there).
//
// HOW THE FIT WORKS (fit_minimax). Minimize max |e| over a dense (α, t) grid, α = α_max·i/Nα
// (i = 1..Nα), t = ½·j/Nt (j = 1..Nt − 1), in long double (ε = 5.4e-20; the errors fitted are
// ≥ 1e-11, so the closed form keeps ≥ 8 significant digits):
//   outer loop (Gauss–Newton): linearize e in the coefficients, e + J·δ (J = 2φ'(t')·∂t'/∂c,
//     φ'(t') = sin α / |(1 − t')p + t'q'|²); solve the discrete linear minimax problem for δ
//     exactly; step (halved while it does not lower the grid maximum); repeat until the step no
//     longer changes the grid maximum (relative 1e-12);
//   inner solver: Stiefel's exchange algorithm (the dual simplex method of the linear Chebyshev
//     problem, a discrete multivariate Remez exchange): a reference of n + 1 grid points with
//     levelled error h; the grid point of largest error enters, the ratio test picks the one to
//     leave; h rises monotonically to the exact discrete minimax;
//   continuous refinement: the local maxima of |e| on the grid are refined in (α, t) by
//     golden-section search and added to the grid as new points, and the fit is repeated
//     (settings.refine_rounds times), so the fit sees the true peaks, not just the nodes.
// TWO STAGES. The absolute minimax over a range is NOT unique: the error grows with the angle, so
// the maximum is set by the largest angle alone (α = α_max) and leaves the coefficients' other
// combinations free; the exchange then returns a vertex of the optimal set, which lets the error
// rise to the maximum at every smaller angle too (measured: a stage-1 refit of K12 had 4.4e-4 at
// 90° where the published constants have 7.2e-5). So:
//   stage 1: the absolute minimax E₁ (FitResult::minimax; FitResult::minimax_lower is the
//     exchange's levelled error, the exact minimax of the final linearized problem on the final
//     grid: a first-order LOWER bound on what ANY coefficients of the form can reach);
//   stage 2 (settings.tie_break): among coefficients with |e| ≤ cap = (1 + τ)·E₁ everywhere
//     (τ = settings.slack = 1e-3), the ones with the smallest ρ such that |e(α, t)| ≤
//     ρ·nlerp_line_max(α) wherever that is below the cap: the error as small a fraction of
//     nlerp's error at the same rotation angle as the cap allows (bisection on ρ, each step a
//     weighted minimax solve; FitResult::relative).
//   For Blow's form stage 2 cannot do much: its relative error is unbounded as α → 0 (O(α)
//   against nlerp's O(α³), since k(1) = K(1 − A)² = 0 needs A = 1), so ρ is set by the grid's
//   smallest angle and its refit trades mid angles for small ones (full range: 4.5e-3 at 90°,
//   where the article constants have 1.05e-3; 1.8e-4 at 10°, where they have 3.7e-4). The
//   Kapoulkine forms can make K(1) = 0, and their refits nearly do (full range: K0's K(1) =
//   9.5e-6, published 6.8e-3; so their refits are also more accurate at small angles).
//
// HOW THE VERIFICATION WORKS (verify_max_error). In MPFR (Mp, 40 digits = 134 bits), from the
// decimal coefficients exactly as written (the strings are parsed in MPFR, as ORIENT_CONSTANT
// does): a dense grid (default 256 α × 127 t in (0, ½)), then every grid local maximum within
// refine_fraction (0.9) of the grid maximum is refined by coordinate-wise golden-section search
// (alternating t and α, box of ± one grid step, clamped to the range) in MPFR. The reported
// maximum is the largest refined value: a value the method really attains at the reported
// (α, t), hence a certified LOWER bound of the supremum, and the supremum itself unless a peak
// narrower than a grid cell was missed, or a grid local maximum more than 10 % below the top
// rises above it on refinement (Verification::largest_gain reports the largest rise seen, ≤ 1 %
// in every case measured, so a 10 % margin is ample).
//
// Usage:
//   #include <orientcheck/accuracy/fit.hpp>
//   namespace fit = orientcheck::accuracy::fit;
//   fit::Verification v = fit::verify_max_error(fit::Model::blow(), fit::published("blow_article"),
//                                               fit::Range::full);          // v.max_error = 0.01842…
//   fit::FitResult r = fit::fit_minimax(fit::Model::blow(), fit::Range::full,
//                                       fit::published("blow_article"));     // r.coefficients
//   fit::Verification w = fit::verify_max_error(r.model, r.coefficients, fit::Range::full);
//   std::vector<fit::Comparison> table = fit::compare_published(fit::Range::le90);
//   fit::PolyslerpResult p = fit::fit_polyslerp(3);  // full-range fit, verified on both ranges
//   Mp e = fit::angle_error(model, fit::parse<fit::Mp>(coefficients), Mp(alpha), Mp(t));
//   orient::Quat<double> r = fit::interpolate(model, fit::parse<double>(coefficients), p, q, t);
// Cost (2-core machine, one thread): a fit 0.3–7 s, a verification 0.2–0.6 s.
#pragma once

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <orient/quat.hpp>
#include <orient/scalar.hpp>
#include <orientcheck/methods/catalogue.hpp>

namespace orientcheck::accuracy::fit {

/// The MPFR type of every verification: 40 decimal digits = 134 bits, expression templates off
/// (docs/references/pitfalls.md: `auto` and expression templates dangle). The errors verified are ≥ 1e-12 rad,
/// so 134 bits leave ≥ 28 significant digits.
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<40>,
                                         boost::multiprecision::et_off>;

using L = long double;

// ---- domain ------------------------------------------------------------------------------------

enum class Range {
  full,  ///< α ∈ [0, π/2]: d ∈ [0, 1], every rotation the shortest path gives (up to 180°)
  le90,  ///< α ∈ [0, π/4]: d ≥ cos 45°, rotations up to 90°
};

inline const char* range_name(Range r) { return r == Range::full ? "full" : "le90"; }

/// The largest 4D half-angle of the range: π/2 (full) or π/4 (le90).
template <class T>
inline T alpha_max(Range r) {
  return r == Range::full ? T(orient::pi<T>() / T(2)) : T(orient::pi<T>() / T(4));
}

// ---- the methods' forms ---------------------------------------------------------------------------

enum class Form { blow, kapoulkine_k0, kapoulkine_k12, polyslerp };

/// One term uⁱ·yᵏ of polyslerp's R.
struct Term {
  int u = 0, y = 0;
};

/// The terms of R in polyslerp of a degree, in coefficient order (by power of u, then of y):
/// degree N uses u-powers i = 0..N−1 and, for each, y-powers k = 0..N + 1 − i (a triangle in the
/// (i, k) plane). Sizes: N = 1: 3, 2: 7, 3: 12, 4: 18, 5: 25. Why (measured with this engine,
/// full range, stage-1 minimax): the achievable error is set by the t-shape, the u-degree N − 1
/// (about ×15 per power: 7.85e-3, 5.09e-4, 3.47e-5, 2.41e-6, 1.7e-7 rad); for a given u-degree
/// the y-degree saturates (one more y-power gains < 0.5 %) and the high u-powers need fewer
/// y-powers than the low ones, which the triangle gives with fewer coefficients than the tensor
/// product (degree 4: 18 instead of 20 terms for the same 2.41e-6). orientcheck-fit --explore-terms
/// prints the measurements.
inline std::vector<Term> polyslerp_terms(int degree) {
  std::vector<Term> out;
  for (int i = 0; i <= degree - 1; ++i)
    for (int k = 0; k <= degree + 1 - i; ++k) out.push_back({i, k});
  return out;
}

struct Model {
  Form form = Form::blow;
  int degree = 0;           ///< polyslerp only: the degree named by polyslerp_terms (0: custom terms)
  std::vector<Term> terms;  ///< polyslerp only: the terms of R, in coefficient order

  static Model blow() { return {Form::blow, 0, {}}; }
  static Model kapoulkine_k0() { return {Form::kapoulkine_k0, 0, {}}; }
  static Model kapoulkine_k12() { return {Form::kapoulkine_k12, 0, {}}; }
  static Model polyslerp(int degree) { return {Form::polyslerp, degree, polyslerp_terms(degree)}; }
  static Model polyslerp_custom(std::vector<Term> terms) { return {Form::polyslerp, 0, std::move(terms)}; }

  /// Number of coefficients.
  std::size_t size() const {
    switch (form) {
      case Form::blow: return 2;
      case Form::kapoulkine_k0: return 3;
      case Form::kapoulkine_k12: return 7;
      case Form::polyslerp: return terms.size();
    }
    return 0;
  }
  std::string name() const {
    switch (form) {
      case Form::blow: return "blow";
      case Form::kapoulkine_k0: return "kapoulkine_k0";
      case Form::kapoulkine_k12: return "kapoulkine_k12";
      case Form::polyslerp: {
        if (degree > 0) return "polyslerp" + std::to_string(degree);
        std::string s = "polyslerp{";
        for (std::size_t k = 0; k < terms.size(); ++k)
          s += (k ? "," : "") + std::to_string(terms[k].u) + std::to_string(terms[k].y);
        return s + "}";
      }
    }
    return "?";
  }
};

/// Coefficients as decimal literals, exactly as they are (or would be) written in C++ source
/// and parsed by ORIENT_CONSTANT: these strings are the authority; every precision parses them.
using Coefficients = std::vector<std::string>;

/// The coefficients parsed in T (strtold for long double, MPFR's correctly rounding parser for
/// Mp; double via strtod).
template <class T>
inline std::vector<T> parse(const Coefficients& c) {
  std::vector<T> out;
  out.reserve(c.size());
  for (const std::string& s : c) {
    if constexpr (std::is_same_v<T, long double>) {
      out.push_back(std::strtold(s.c_str(), nullptr));
    } else if constexpr (std::is_same_v<T, double>) {
      out.push_back(std::strtod(s.c_str(), nullptr));
    } else if constexpr (std::is_same_v<T, float>) {
      out.push_back(std::strtof(s.c_str(), nullptr));
    } else {
      out.push_back(T(s));
    }
  }
  return out;
}

/// A long double as a decimal literal that parses back to exactly the same long double
/// (21 significant digits = max_digits10 of the 64-bit significand).
inline std::string decimal(L v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.21Lg", v);
  return buf;
}

/// A positive error bound for text: `digits` significant digits, rounded UP (so the printed
/// value is ≥ v).
inline std::string round_up(L v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*Le", digits - 1, v);
  L r = std::strtold(buf, nullptr);
  if (r < v) {
    // bump the last printed digit
    const L step = std::pow(10.0L, std::floor(std::log10(v)) - L(digits - 1));
    std::snprintf(buf, sizeof buf, "%.*Le", digits - 1, r + step);
  }
  return buf;
}

// ---- the warp and the closed-form error (any scalar T) -------------------------------------------

/// t' = warp(t, d) in exact arithmetic of T (see FORMS in the header comment).
template <class T>
inline T warp(const Model& m, const std::vector<T>& c, const T& t, const T& d) {
  const T h = T(t - T(0.5));
  const T g = T(t * h * T(t - T(1)));
  switch (m.form) {
    case Form::blow: {
      const T f = T(T(1) - c[0] * d);
      const T k = T(c[1] * f * f);
      return T(t + T(2) * k * g);
    }
    case Form::kapoulkine_k0: {
      const T k = T(c[0] - d * (c[1] - d * c[2]));
      return T(t + k * g);
    }
    case Form::kapoulkine_k12: {
      const T a = T(c[0] - d * (c[1] - d * (c[2] - d * c[3])));
      const T b = T(c[4] - d * (c[5] - d * c[6]));
      return T(t + T(a * h * h + b) * g);
    }
    case Form::polyslerp: {
      const T y = T(T(1) - d);
      const T u = T(T(4) * h * h);
      T r(0);
      for (std::size_t k = 0; k < m.terms.size(); ++k) {
        T mono = c[k];
        for (int i = 0; i < m.terms[k].u; ++i) mono = T(mono * u);
        for (int j = 0; j < m.terms[k].y; ++j) mono = T(mono * y);
        r = T(r + mono);
      }
      return T(t + g * y * T(T(T(2) / T(3)) + y * r));
    }
  }
  return t;
}

/// ∂t'/∂c (long double), for the fit's Jacobian.
inline void warp_gradient(const Model& m, const std::vector<L>& c, L t, L d, std::vector<L>& out) {
  const L h = t - 0.5L;
  const L g = t * h * (t - 1);
  out.assign(m.size(), 0);
  switch (m.form) {
    case Form::blow: {
      const L f = 1 - c[0] * d;
      out[0] = 2 * c[1] * 2 * f * (-d) * g;
      out[1] = 2 * f * f * g;
      return;
    }
    case Form::kapoulkine_k0:
      out[0] = g, out[1] = -d * g, out[2] = d * d * g;
      return;
    case Form::kapoulkine_k12: {
      const L h2g = h * h * g;
      out[0] = h2g, out[1] = -d * h2g, out[2] = d * d * h2g, out[3] = -d * d * d * h2g;
      out[4] = g, out[5] = -d * g, out[6] = d * d * g;
      return;
    }
    case Form::polyslerp: {
      const L y = 1 - d;
      const L u = 4 * h * h;
      for (std::size_t k = 0; k < m.terms.size(); ++k) {
        L mono = g * y * y;
        for (int i = 0; i < m.terms[k].u; ++i) mono *= u;
        for (int j = 0; j < m.terms[k].y; ++j) mono *= y;
        out[k] = mono;
      }
      return;
    }
  }
}

/// The 4D angle from p of normalize((1 − t')·p + t'·q') for unit p, q' at 4D angle α, given
/// sin α and cos α: atan2(t'·sin α, (1 − t') + t'·cos α).
template <class T>
inline T nlerp_angle(const T& tp, const T& sin_a, const T& cos_a) {
  return orient::math::atan2(T(tp * sin_a), T(T(T(1) - tp) + tp * cos_a));
}

/// Signed 3D rotation-angle error (rad) of the method against exact slerp, 2·(φ(t') − t·α), with
/// sin α and cos α (= d) precomputed.
template <class T>
inline T angle_error(const Model& m, const std::vector<T>& c, const T& alpha, const T& sin_a, const T& cos_a,
                     const T& t) {
  const T tp = warp(m, c, t, cos_a);
  return T(T(2) * T(nlerp_angle(tp, sin_a, cos_a) - t * alpha));
}

/// Signed 3D rotation-angle error (rad) at (α, t), α the 4D half-angle (rotation 2α).
template <class T>
inline T angle_error(const Model& m, const std::vector<T>& c, const T& alpha, const T& t) {
  return angle_error(m, c, alpha, orient::math::sin(alpha), orient::math::cos(alpha), t);
}

/// The method itself on quaternions, for any T (the way fast_slerp.hpp's methods are built):
/// normalize((1 − t')·p + (ca < 0 ? −t' : t')·q), t' = warp(t, |p·q|). For tests and for the
/// engine to measure refitted coefficients.
template <class T>
inline orient::Quat<T> interpolate(const Model& m, const std::vector<T>& c, const orient::Quat<T>& p,
                                   const orient::Quat<T>& q, const T& t) {
  const T ca = dot(p, q);
  const T d = orient::math::abs(ca);
  const T tp = warp(m, c, t, d);
  return normalized(T(T(1) - tp) * p + (ca < T(0) ? T(-tp) : tp) * q);
}

// ---- published constants: the method catalogue's (methods/, exactly as printed) ------------------------------

/// The published constants of a catalogue method ("blow_article", "kapoulkine_k2_notebook", …), in
/// the order of its form above; empty for a method without published constants.
inline Coefficients published(std::string_view method) {
  const methods::MethodInfo* m = methods::find(method);
  return m ? m->constants : Coefficients{};
}

/// A published method: its name (as in the engine's registry where it exists), form and constants.
struct Published {
  std::string method;
  Model model;
  Coefficients coefficients;
};

/// Every method of the catalogue's Blow and Kapoulkine families with the form its constants fit
/// (Blow: blow; Kapoulkine K0: kapoulkine_k0; K1 and K2: kapoulkine_k12), in catalogue order.
inline std::vector<Published> published_methods() {
  std::vector<Published> out;
  for (const methods::MethodInfo& m : methods::catalogue()) {
    if (m.family == methods::Family::blow) out.push_back({m.name, Model::blow(), m.constants});
    else if (m.family == methods::Family::kapoulkine)
      out.push_back({m.name, m.degree == 0 ? Model::kapoulkine_k0() : Model::kapoulkine_k12(), m.constants});
  }
  return out;
}

// ---- golden-section refinement of a maximum (any T) ----------------------------------------------------

namespace detail {

/// Maximize f on [lo, hi] by golden-section search to a bracket of width ≤ tol; the endpoints and
/// the start x0 are candidates too (a maximum on the boundary of the box is found exactly).
/// Returns the best x, and its value in fx.
template <class T, class F>
inline T golden_max(F&& f, T lo, T hi, const T& x0, const T& tol, T& fx) {
  const T r = T((orient::math::sqrt(T(5)) - T(1)) / T(2));  // 0.618…
  T best = x0, fbest = f(x0);
  const auto consider = [&](const T& x, const T& v) {
    if (v > fbest) best = x, fbest = v;
  };
  consider(lo, f(lo));
  consider(hi, f(hi));
  T a = T(hi - r * (hi - lo)), b = T(lo + r * (hi - lo));
  T fa = f(a), fb = f(b);
  while (T(hi - lo) > tol) {
    if (fa < fb) {
      lo = a, a = b, fa = fb;
      b = T(lo + r * (hi - lo));
      fb = f(b);
    } else {
      hi = b, b = a, fb = fa;
      a = T(hi - r * (hi - lo));
      fa = f(a);
    }
  }
  consider(a, fa);
  consider(b, fb);
  fx = fbest;
  return best;
}

/// A local maximum of |e| in the box [a_lo, a_hi] × [t_lo, t_hi] from (a0, t0): alternate
/// golden-section searches in t (α fixed) and α (t fixed) until neither moves the value by more
/// than rel_tol, at most `rounds` times. Returns the value; (a0, t0) are updated to the argmax.
template <class T>
inline T refine_max(const Model& m, const std::vector<T>& c, T& a0, T& t0, const T& a_lo, const T& a_hi,
                    const T& t_lo, const T& t_hi, int rounds, const T& tol) {
  using orient::math::abs;
  T sa = orient::math::sin(a0), ca = orient::math::cos(a0);
  T value = abs(angle_error(m, c, a0, sa, ca, t0));
  for (int r = 0; r < rounds; ++r) {
    const T before = value;
    T ft;
    const T alpha = a0;
    t0 = golden_max([&](const T& t) { return abs(angle_error(m, c, alpha, sa, ca, t)); }, t_lo, t_hi, t0,
                    T(tol * T(t_hi - t_lo)), ft);
    const T tt = t0;
    T fa;
    a0 = golden_max(
        [&](const T& a) { return abs(angle_error(m, c, a, orient::math::sin(a), orient::math::cos(a), tt)); }, a_lo,
        a_hi, a0, T(tol * T(a_hi - a_lo)), fa);
    sa = orient::math::sin(a0), ca = orient::math::cos(a0);
    value = fa;
    if (T(value - before) <= T(T(1e-15) * value)) break;
  }
  return value;
}

/// Indices (i, j) of the local maxima of a row-major na × nt table v (each ≥ its up to 8
/// neighbours), with value ≥ threshold.
inline std::vector<std::pair<int, int>> local_maxima(const std::vector<L>& v, int na, int nt, L threshold) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nt; ++j) {
      const L x = v[static_cast<std::size_t>(i * nt + j)];
      if (!(x >= threshold)) continue;
      bool is_max = true;
      for (int di = -1; di <= 1 && is_max; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          const int ii = i + di, jj = j + dj;
          if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii >= na || jj >= nt) continue;
          if (v[static_cast<std::size_t>(ii * nt + jj)] > x) {
            is_max = false;
            break;
          }
        }
      if (is_max) out.push_back({i, j});
    }
  return out;
}

// ---- dense linear algebra (long double, tiny systems) ---------------------------------------------------

/// Solve M x = b (M n×n row-major) by Gaussian elimination with partial pivoting. False if
/// singular (a pivot below 1e-30 of the largest entry).
inline bool solve(std::vector<L> m, std::vector<L> b, std::size_t n, std::vector<L>& x) {
  L scale = 0;
  for (const L v : m) scale = std::max(scale, std::fabs(v));
  if (scale == 0) return false;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t piv = k;
    for (std::size_t i = k + 1; i < n; ++i)
      if (std::fabs(m[i * n + k]) > std::fabs(m[piv * n + k])) piv = i;
    if (std::fabs(m[piv * n + k]) <= 1e-30L * scale) return false;
    if (piv != k) {
      for (std::size_t j = 0; j < n; ++j) std::swap(m[k * n + j], m[piv * n + j]);
      std::swap(b[k], b[piv]);
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      const L f = m[i * n + k] / m[k * n + k];
      if (f == 0) continue;
      for (std::size_t j = k; j < n; ++j) m[i * n + j] -= f * m[k * n + j];
      b[i] -= f * b[k];
    }
  }
  x.assign(n, 0);
  for (std::size_t k = n; k-- > 0;) {
    L s = b[k];
    for (std::size_t j = k + 1; j < n; ++j) s -= m[k * n + j] * x[j];
    x[k] = s / m[k * n + k];
  }
  return true;
}

/// The discrete linear Chebyshev problem min_δ max_i |r_i + a_i·δ| (a_i rows of the N×n A).
struct LinearMinimax {
  std::size_t n = 0;
  std::vector<L> a;  // N × n, row-major
  std::vector<L> r;  // N
  std::size_t rows() const { return r.size(); }
  L residual(std::size_t i, const std::vector<L>& delta) const {
    L s = r[i];
    for (std::size_t k = 0; k < n; ++k) s += a[i * n + k] * delta[k];
    return s;
  }
};

/// A starting reference: n + 1 rows chosen greedily to be as independent as possible (the row of
/// largest norm, then repeatedly the row with the largest component orthogonal to the chosen
/// ones; Gram–Schmidt on rows), the last one the row of largest |r| not yet chosen.
inline std::vector<std::size_t> initial_reference(const LinearMinimax& p) {
  const std::size_t n = p.n, rows = p.rows();
  std::vector<std::size_t> ref;
  std::vector<std::vector<L>> basis;
  std::vector<char> used(rows, 0);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t best = rows;
    L best_norm = -1;
    std::vector<L> best_v;
    for (std::size_t i = 0; i < rows; i += 1 + rows / 4000) {  // a strided scan is enough to find independent rows
      if (used[i]) continue;
      std::vector<L> v(p.a.begin() + static_cast<std::ptrdiff_t>(i * n),
                       p.a.begin() + static_cast<std::ptrdiff_t>((i + 1) * n));
      for (const std::vector<L>& b : basis) {
        L s = 0;
        for (std::size_t j = 0; j < n; ++j) s += v[j] * b[j];
        for (std::size_t j = 0; j < n; ++j) v[j] -= s * b[j];
      }
      L nv = 0;
      for (const L x : v) nv += x * x;
      if (nv > best_norm) best_norm = nv, best = i, best_v = v;
    }
    if (best == rows || best_norm <= 0) break;
    const L s = std::sqrt(best_norm);
    for (L& x : best_v) x /= s;
    basis.push_back(best_v);
    ref.push_back(best);
    used[best] = 1;
  }
  std::size_t last = rows;
  for (std::size_t i = 0; i < rows; ++i)
    if (!used[i] && (last == rows || std::fabs(p.r[i]) > std::fabs(p.r[last]))) last = i;
  ref.push_back(last);
  return ref;
}

struct ExchangeResult {
  bool ok = false;
  std::vector<L> delta;
  L levelled = 0;  // h: the exact discrete minimax at convergence
  L max_residual = 0;
  int iterations = 0;
};

/// Stiefel's exchange (the dual simplex method of the linear Chebyshev problem). The reference
/// R = {i_0..i_n} with signs s_k carries the dual weights λ ≥ 0 (Σλ = 1, Σ λ_k s_k a_{i_k} = 0) and
/// the levelled solution r_i + a_i·δ = s_k·h on R. The row j of largest |residual| enters with its
/// sign; the ratio test (min λ_k/z_k over z_k > 0, z = B⁻¹·(s_j a_j, 1)) picks the row to leave,
/// which keeps λ ≥ 0 and makes h non-decreasing. Stops when every |residual_i| ≤ h·(1 + rel_tol) +
/// noise_i (noise: the evaluation error of each residual, below which the exchange only cycles;
/// empty: 0); the entering row is the one that most exceeds its noise:
/// then h is the exact minimax (weak duality: for any δ, max|r + Aδ| ≥ Σ λ_k s_k (r + Aδ)_{i_k} = h).
/// `reference` is used as the start if it has n + 1 valid rows, and holds the final one.
inline ExchangeResult exchange(const LinearMinimax& p, std::vector<std::size_t>& reference, int max_iterations,
                               L rel_tol, const std::vector<L>& noise = {}) {
  const std::size_t n = p.n, m = n + 1, rows = p.rows();
  ExchangeResult out;
  bool valid = reference.size() == m;
  for (const std::size_t i : reference) valid = valid && i < rows;
  if (!valid) reference = initial_reference(p);
  if (reference.size() != m) return out;
  // Signs from the null vector μ of the n × (n+1) matrix [a_i] on the reference (μ_last = 1):
  // λ = |μ|/Σ|μ| is then dual feasible for s = sign(μ).
  std::vector<L> sign(m, 1);
  {
    std::vector<L> mat(n * n), rhs(n), mu;
    for (std::size_t row = 0; row < n; ++row) {
      for (std::size_t k = 0; k < n; ++k) mat[row * n + k] = p.a[reference[k] * n + row];
      rhs[row] = -p.a[reference[n] * n + row];
    }
    if (!solve(mat, rhs, n, mu)) {
      reference = initial_reference(p);
      for (std::size_t row = 0; row < n; ++row) {
        for (std::size_t k = 0; k < n; ++k) mat[row * n + k] = p.a[reference[k] * n + row];
        rhs[row] = -p.a[reference[n] * n + row];
      }
      if (!solve(mat, rhs, n, mu)) return out;
    }
    for (std::size_t k = 0; k < n; ++k) sign[k] = mu[k] < 0 ? -1 : 1;
    sign[n] = 1;
  }
  std::vector<L> delta(n, 0);
  for (int it = 0; it < max_iterations; ++it) {
    out.iterations = it + 1;
    // Levelled system: a_i·δ − s_k·h = −r_i on the reference.
    std::vector<L> mat(m * m), rhs(m), sol;
    for (std::size_t k = 0; k < m; ++k) {
      for (std::size_t j = 0; j < n; ++j) mat[k * m + j] = p.a[reference[k] * n + j];
      mat[k * m + n] = -sign[k];
      rhs[k] = -p.r[reference[k]];
    }
    if (!solve(mat, rhs, m, sol)) return out;
    delta.assign(sol.begin(), sol.begin() + static_cast<std::ptrdiff_t>(n));
    const L h = sol[n];
    // Dual weights: B λ = (0, …, 0, 1), B's column k = (s_k a_{i_k}, 1).
    std::vector<L> b(m * m), e(m, 0), lambda;
    for (std::size_t k = 0; k < m; ++k) {
      for (std::size_t j = 0; j < n; ++j) b[j * m + k] = sign[k] * p.a[reference[k] * n + j];
      b[n * m + k] = 1;
    }
    e[n] = 1;
    if (!solve(b, e, m, lambda)) return out;
    // The entering row.
    std::size_t enter = rows;
    L worst = -1, excess = -std::numeric_limits<L>::infinity(), worst_signed = 0;
    for (std::size_t i = 0; i < rows; ++i) {
      const L v = p.residual(i, delta);
      worst = std::max(worst, std::fabs(v));
      const L x = std::fabs(v) - (noise.empty() ? L(0) : noise[i]);
      if (x > excess) excess = x, worst_signed = v, enter = i;
    }
    out.delta = delta;
    out.levelled = h;
    out.max_residual = worst;
    if (excess <= h * (1 + rel_tol)) {
      out.ok = true;
      return out;
    }
    const L s = worst_signed < 0 ? -1 : 1;
    std::vector<L> col(m), z;
    for (std::size_t j = 0; j < n; ++j) col[j] = s * p.a[enter * n + j];
    col[n] = 1;
    if (!solve(b, col, m, z)) return out;
    // Harris's two-pass ratio test: pivots below 1e-11 of the largest |z| are treated as zero
    // (B's entries are ≤ 1 after the column scaling, so z is O(1) for a well-conditioned
    // reference, and a tiny z would make the next B nearly singular: rows at the same α are
    // parallel for the forms whose t-dependence is fixed, so rank-deficient references are near);
    // among the rows whose ratio is within a 1e-15 relaxation of the smallest, the one with the
    // largest pivot leaves.
    L zmax = 0;
    for (const L v : z) zmax = std::max(zmax, std::fabs(v));
    const L ztol = 1e-11L * std::max(zmax, L(1));
    L theta = std::numeric_limits<L>::infinity();
    for (std::size_t k = 0; k < m; ++k)
      if (z[k] > ztol) theta = std::min(theta, (std::max(lambda[k], L(0)) + 1e-15L) / z[k]);
    std::size_t leave = m;
    L best_pivot = 0;
    for (std::size_t k = 0; k < m; ++k)
      if (z[k] > ztol && std::max(lambda[k], L(0)) / z[k] <= theta && z[k] > best_pivot) best_pivot = z[k], leave = k;
    if (leave == m) return out;  // cannot happen for a bounded problem; numerical breakdown
    reference[leave] = enter;
    sign[leave] = s;
  }
  return out;  // not converged within max_iterations: out.ok is false, the last iterate is kept
}

}  // namespace detail

// ---- the fit -----------------------------------------------------------------------------------------

struct FitSettings {
  int alphas = 96;           ///< grid nodes in α (α_max·i/Nα, i = 1..Nα)
  int ts = 48;               ///< t = ½·j/Nt, j = 1..Nt−1
  int refine_rounds = 3;     ///< rounds of "refine the peaks, add them to the grid, refit"
  int max_outer = 40;        ///< Gauss–Newton steps per solve
  int max_exchange = 20000;  ///< exchange iterations per linear problem
  /// Stage 2 (tie-break, see TWO STAGES): on; the slack τ allowed above the stage-1 maximum.
  /// τ = 1e-3: the refit's maximum stays within 0.1 % of the minimax, which moves an improvement
  /// factor by at most 0.1 % (it is reported to 3 decimals), while the freedom it leaves is what
  /// fits the smaller angles (τ = 0 would pin the coefficients to the degenerate optimal set).
  bool tie_break = true;
  double slack = 1e-3;
  int bisections = 24;  ///< bisection steps on ρ, log scale over a 1e6 bracket: resolution ln(1e6)/2²⁴ ≈ 1e-6 relative
};

struct FitResult {
  Model model;
  Range range = Range::full;
  Coefficients coefficients;  ///< the fitted coefficients, 21 significant digits
  L minimax_lower = 0;        ///< stage 1: levelled error of the final linearized problem on the final grid (first-order lower bound of any coefficients' max)
  L minimax = 0;              ///< stage 1: the refined maximum its coefficients reach (long double)
  L cap = 0;                  ///< stage 2: the absolute cap (1 + τ)·minimax (0 without stage 2)
  L relative = 0;             ///< max over the grid of |e| / (nlerp's max error at the same α): ≤ ρ after stage 2
  L grid_max = 0;             ///< max |e| of the final coefficients on the final grid (long double)
  L refined_max = 0;          ///< the largest refined peak of the final coefficients (long double golden section)
  int outer_iterations = 0;   ///< Gauss–Newton steps, both stages
  int exchanges = 0;          ///< exchange iterations, both stages
  std::size_t grid_points = 0;
  bool converged = false;     ///< every stage-1 solve converged (exchange optimal, Gauss–Newton settled)
  double seconds = 0;
};

/// nlerp's largest 3D angle error over t at the 4D half-angle α (long double): a scan of 64
/// t-values in (0, ½) and a golden-section refinement of the best (nlerp's error in t has one
/// peak on (0, ½), near t = 0.24). The yardstick of FitResult::relative.
inline L nlerp_line_max(L alpha) {
  const Model m = Model::kapoulkine_k0();
  const std::vector<L> zero = {0, 0, 0};  // K = 0: plain nlerp
  const L sa = std::sin(alpha), ca = std::cos(alpha);
  const auto f = [&](const L& t) { return std::fabs(angle_error(m, zero, alpha, sa, ca, t)); };
  L best_t = 0, best = -1;
  for (int j = 1; j < 64; ++j) {
    const L t = 0.5L * L(j) / 64;
    const L v = f(t);
    if (v > best) best = v, best_t = t;
  }
  L fx;
  (void)detail::golden_max(f, std::max(best_t - 0.5L / 64, 1e-6L), std::min(best_t + 0.5L / 64, 0.5L), best_t, 1e-12L,
                           fx);
  return fx;
}

namespace detail {
struct FitPoint {
  L alpha, t, sa, ca, nlerp;  // nlerp: nlerp_line_max(alpha)
};

inline FitPoint fit_point(L alpha, L t) {
  return {alpha, t, std::sin(alpha), std::cos(alpha), nlerp_line_max(alpha)};
}

inline std::vector<FitPoint> fit_grid(Range range, const FitSettings& s) {
  std::vector<FitPoint> pts;
  const L amax = alpha_max<L>(range);
  for (int i = 1; i <= s.alphas; ++i) {
    const FitPoint row = fit_point(amax * L(i) / L(s.alphas), 0);
    for (int j = 1; j < s.ts; ++j) {
      FitPoint q = row;
      q.t = 0.5L * L(j) / L(s.ts);
      pts.push_back(q);
    }
  }
  return pts;
}

/// max_i |e_i| / w_i (w empty: unweighted).
inline L grid_max_error(const Model& m, const std::vector<L>& c, const std::vector<FitPoint>& pts,
                        const std::vector<L>& w = {}) {
  L worst = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const FitPoint& q = pts[i];
    const L e = std::fabs(angle_error(m, c, q.alpha, q.sa, q.ca, q.t));
    worst = std::max(worst, w.empty() ? e : e / w[i]);
  }
  return worst;
}

/// The linearization of e/w at c on the points, with the columns scaled to max |entry| = 1
/// (scale holds the factors: the unscaled step is δ_k / scale_k).
inline LinearMinimax linearize(const Model& m, const std::vector<L>& c, const std::vector<FitPoint>& pts,
                               const std::vector<L>& w, std::vector<L>& scale) {
  LinearMinimax p;
  p.n = m.size();
  p.a.resize(pts.size() * p.n);
  p.r.resize(pts.size());
  std::vector<L> grad;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const FitPoint& q = pts[i];
    const L wi = w.empty() ? 1 : w[i];
    const L tp = warp(m, c, q.t, q.ca);
    p.r[i] = 2 * (nlerp_angle(tp, q.sa, q.ca) - q.t * q.alpha) / wi;
    const L n2 = (1 - tp) * (1 - tp) + 2 * tp * (1 - tp) * q.ca + tp * tp;
    const L dphi = 2 * q.sa / n2;  // ∂e/∂t' = 2φ'(t'), φ' = sin α / |lerp|²
    warp_gradient(m, c, q.t, q.ca, grad);
    for (std::size_t k = 0; k < p.n; ++k) p.a[i * p.n + k] = dphi * grad[k] / wi;
  }
  scale.assign(p.n, 0);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t k = 0; k < p.n; ++k) scale[k] = std::max(scale[k], std::fabs(p.a[i * p.n + k]));
  for (L& s : scale)
    if (s == 0) s = 1;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t k = 0; k < p.n; ++k) p.a[i * p.n + k] /= scale[k];
  return p;
}

/// The local maxima of |e| on the regular grid of the settings, refined by golden section in
/// long double within ± one grid step; returns the refined points, and the largest value in best.
inline std::vector<FitPoint> refined_peaks(const Model& m, const std::vector<L>& c, Range range,
                                           const FitSettings& s, L& best) {
  const int na = s.alphas, nt = s.ts - 1;
  const L amax = alpha_max<L>(range), da = amax / L(s.alphas), dt = 0.5L / L(s.ts);
  std::vector<L> v(static_cast<std::size_t>(na * nt));
  L top = 0;
  for (int i = 0; i < na; ++i) {
    const L a = amax * L(i + 1) / L(s.alphas);
    const L sa = std::sin(a), ca = std::cos(a);
    for (int j = 0; j < nt; ++j) {
      const L e = std::fabs(angle_error(m, c, a, sa, ca, 0.5L * L(j + 1) / L(s.ts)));
      v[static_cast<std::size_t>(i * nt + j)] = e;
      top = std::max(top, e);
    }
  }
  // Every peak within half of the top is refined and added: the fit must hold all of them down
  // (a peak far below the top is not active in the minimax and adding it changes nothing).
  std::vector<FitPoint> out;
  best = top;
  for (const auto& [i, j] : local_maxima(v, na, nt, 0.5L * top)) {
    L a = amax * L(i + 1) / L(s.alphas), t = 0.5L * L(j + 1) / L(s.ts);
    const L a_lo = std::max(a - da, da * 1e-3L), a_hi = std::min(a + da, amax);
    const L t_lo = std::max(t - dt, dt * 1e-3L), t_hi = std::min(t + dt, 0.5L);
    // tol 1e-9 of the box: the value is quadratic in the location error near an interior peak,
    // so this is far below the 1e-12 relative resolution the fit needs.
    const L value = refine_max(m, c, a, t, a_lo, a_hi, t_lo, t_hi, 6, 1e-9L);
    best = std::max(best, value);
    out.push_back(fit_point(a, t));
  }
  return out;
}

struct SolveStats {
  L value = 0;     // max_i |e_i|/w_i at the returned c
  L levelled = 0;  // the exchange's levelled error at the last linearization
  bool ok = true;  // every exchange optimal and the Gauss–Newton loop settled
  int outer = 0, exchanges = 0;
};

/// Minimize max_i |e_i(c)| / w_i over the points: Gauss–Newton steps, each solving the
/// linearized discrete problem exactly by exchange (see HOW THE FIT WORKS). c is the start and
/// the result; the step is halved while it does not lower the maximum.
inline SolveStats minimize_weighted(const Model& model, std::vector<L>& c, const std::vector<FitPoint>& pts,
                                    const std::vector<L>& w, const FitSettings& s,
                                    std::vector<std::size_t>& reference) {
  SolveStats st;
  L current = grid_max_error(model, c, pts, w);
  bool settled = false;
  for (int outer = 0; outer < s.max_outer; ++outer) {
    ++st.outer;
    std::vector<L> scale;
    const LinearMinimax lin = linearize(model, c, pts, w, scale);
    // Stop when within rel 1e-13 of the levelled error, or within the noise of each residual:
    // the closed form is accurate to a few ε·α absolute in long double (sin, cos, atan2 of
    // correctly rounded operands, minus t·α: ≲ 8ε for α ≤ π/2), 16ε with the margin, divided by
    // the row's weight (the rows are e_i/w_i); differences below that are noise and chasing them
    // only cycles.
    std::vector<L> noise(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
      noise[i] = 16 * std::numeric_limits<L>::epsilon() / (w.empty() ? L(1) : w[i]);
    const ExchangeResult ex = exchange(lin, reference, s.max_exchange, 1e-13L, noise);
    st.exchanges += ex.iterations;
    st.ok = st.ok && ex.ok;
    if (ex.delta.size() != model.size()) break;
    st.levelled = ex.levelled;
    L step = 1;
    std::vector<L> trial(c.size());
    L value = current;
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, step /= 2) {
      for (std::size_t k = 0; k < c.size(); ++k) trial[k] = c[k] + step * ex.delta[k] / scale[k];
      value = grid_max_error(model, trial, pts, w);
      if (value < current) {
        improved = true;
        break;
      }
    }
    if (!improved) {
      settled = true;  // no step along the exchange's direction lowers the maximum
      break;
    }
    c = trial;
    const L change = current - value;
    current = value;
    // 1e-12 relative: 7 orders below the 4–5 digits reported, 6 above long double's resolution.
    if (change <= 1e-12L * current) {
      settled = true;
      break;
    }
  }
  st.ok = st.ok && settled;
  st.value = current;
  return st;
}
}  // namespace detail

/// Minimax fit of the form's coefficients over the range (see HOW THE FIT WORKS and TWO STAGES),
/// starting from `start` (published constants; empty: all zeros).
inline FitResult fit_minimax(const Model& model, Range range, const Coefficients& start,
                             const FitSettings& settings = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  FitResult res;
  res.model = model;
  res.range = range;
  std::vector<L> c = start.empty() ? std::vector<L>(model.size(), 0) : parse<L>(start);
  if (c.size() != model.size()) throw std::invalid_argument("fit_minimax: wrong number of start coefficients");
  std::vector<detail::FitPoint> pts = detail::fit_grid(range, settings);
  std::vector<std::size_t> reference;
  bool ok = true;
  const auto account = [&](const detail::SolveStats& st) {
    res.outer_iterations += st.outer;
    res.exchanges += st.exchanges;
  };
  // Stage 1: the absolute minimax, with rounds of peak refinement.
  for (int round = 0;; ++round) {
    const detail::SolveStats st = detail::minimize_weighted(model, c, pts, {}, settings, reference);
    account(st);
    ok = ok && st.ok;
    res.minimax_lower = st.levelled;
    if (round == settings.refine_rounds) break;
    L refined = 0;
    const std::vector<detail::FitPoint> peaks = detail::refined_peaks(model, c, range, settings, refined);
    pts.insert(pts.end(), peaks.begin(), peaks.end());
  }
  {
    L refined = 0;
    (void)detail::refined_peaks(model, c, range, settings, refined);
    res.minimax = std::max(refined, detail::grid_max_error(model, c, pts));
  }
  res.converged = ok;
  // Stage 2: within the cap (1 + τ)·minimax, the smallest error relative to nlerp's.
  if (settings.tie_break) {
    res.cap = L(1 + settings.slack) * res.minimax;
    L min_nlerp = std::numeric_limits<L>::infinity();
    for (const detail::FitPoint& q : pts) min_nlerp = std::min(min_nlerp, q.nlerp);
    const auto weights = [&](L rho) {
      std::vector<L> w(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i) w[i] = std::min(res.cap, rho * pts[i].nlerp);
      return w;
    };
    // ρ_hi: every weight is the cap, and the stage-1 coefficients are feasible (max ≤ cap/(1+τ)).
    L rho_hi = res.cap / min_nlerp, rho_lo = rho_hi * 1e-6L;
    std::vector<L> feasible = c;
    for (int b = 0; b < settings.bisections; ++b) {
      const L rho = std::sqrt(rho_lo * rho_hi);
      std::vector<L> trial = feasible;
      std::vector<std::size_t> ref = reference;
      const detail::SolveStats st = detail::minimize_weighted(model, trial, pts, weights(rho), settings, ref);
      account(st);
      // Feasible: every |e_i| ≤ w_i to within 1e-9 (relative; the solve's own resolution is 1e-12).
      if (st.value <= 1 + 1e-9L) {
        rho_hi = rho, feasible = trial, reference = ref;
      } else {
        rho_lo = rho;
      }
    }
    // Rounds with the continuous peaks of the chosen coefficients added to the grid, at the
    // chosen level, until the refined maximum is within the cap (or refine_rounds rounds).
    for (int round = 0; round < settings.refine_rounds; ++round) {
      L refined = 0;
      const std::vector<detail::FitPoint> peaks = detail::refined_peaks(model, feasible, range, settings, refined);
      if (refined <= res.cap) break;
      pts.insert(pts.end(), peaks.begin(), peaks.end());
      std::vector<L> polished = feasible;
      const std::vector<L> w = weights(rho_hi);
      const detail::SolveStats st = detail::minimize_weighted(model, polished, pts, w, settings, reference);
      account(st);
      if (st.value <= detail::grid_max_error(model, feasible, pts, w)) feasible = polished;
    }
    c = feasible;
  }
  for (const L v : c) res.coefficients.push_back(decimal(v));
  // The reported numbers are those of the coefficients as written (21 digits parse back to the
  // same long double, so they are the same numbers).
  const std::vector<L> written = parse<L>(res.coefficients);
  res.grid_max = detail::grid_max_error(model, written, pts);
  {
    L refined = 0;
    (void)detail::refined_peaks(model, written, range, settings, refined);
    res.refined_max = std::max(refined, res.grid_max);
  }
  for (const detail::FitPoint& q : pts)
    res.relative =
        std::max(res.relative, std::fabs(angle_error(model, written, q.alpha, q.sa, q.ca, q.t)) / q.nlerp);
  res.grid_points = pts.size();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

// ---- MPFR verification ---------------------------------------------------------------------------------

struct VerifySettings {
  int alphas = 256;              ///< α = α_max·i/Nα, i = 1..Nα (α = 0 has error 0 for every method)
  int ts = 128;                  ///< t = ½·j/Nt, j = 1..Nt − 1 (t = 0 and ½ have error 0: exact endpoints, symmetry)
  double refine_fraction = 0.9;  ///< refine every grid local maximum ≥ this fraction of the grid maximum
  int rounds = 8;                ///< alternations t/α of the golden-section refinement
};

struct Verification {
  L max_error = 0;  ///< the largest refined |e| (rad), computed in MPFR (134 bits) and rounded to long double
  L alpha = 0;      ///< where: the 4D half-angle (the rotation angle is 2α) …
  L t = 0;          ///< … and t ∈ (0, ½] (the error at 1 − t is the same, of opposite sign)
  L grid_max = 0;   ///< the largest |e| on the grid nodes (MPFR)
  L largest_gain = 0;  ///< max over refined peaks of (refined − node)/node
  /// max over the grid rows of (row's max |e|) / nlerp_line_max(α): the error as a fraction of
  /// nlerp's at the same rotation angle (grid nodes only, long double yardstick). For a method
  /// whose correction does not vanish at d = 1 (Blow, Kapoulkine K0/K1/K2: their error is O(α),
  /// nlerp's O(α³)) this ratio grows without bound as α → 0 and is set by the grid's smallest
  /// angle, so it is only a grid-dependent "worse than nlerp at small angles" flag there.
  L relative = 0;
  std::size_t grid_points = 0, refined = 0;
  double seconds = 0;
  std::string how() const {
    std::ostringstream s;
    s << "closed form in MPFR (134 bits) on a " << grid_points << "-node grid over (alpha, t in (0, 1/2)), " << refined
      << " local maxima refined by golden-section search (largest rise over its node " << static_cast<double>(largest_gain)
      << ")";
    return s.str();
  }
};

/// The maximum of |e| over the range for the coefficients as written, in MPFR (see HOW THE
/// VERIFICATION WORKS).
inline Verification verify_max_error(const Model& model, const Coefficients& coefficients, Range range,
                                     const VerifySettings& s = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Mp> c = parse<Mp>(coefficients);
  if (c.size() != model.size()) throw std::invalid_argument("verify_max_error: wrong number of coefficients");
  const int na = s.alphas, nt = s.ts - 1;
  const Mp amax = alpha_max<Mp>(range);
  std::vector<L> v(static_cast<std::size_t>(na * nt));
  Verification out;
  for (int i = 0; i < na; ++i) {
    const Mp a = Mp(amax * Mp(i + 1) / Mp(s.alphas));
    const Mp sa = orient::math::sin(a), ca = orient::math::cos(a);
    L row = 0;
    for (int j = 0; j < nt; ++j) {
      const Mp t = Mp(Mp(j + 1) / Mp(2 * s.ts));
      const L e = static_cast<L>(orient::math::abs(angle_error(model, c, a, sa, ca, t)));
      v[static_cast<std::size_t>(i * nt + j)] = e;
      row = std::max(row, e);
    }
    out.grid_max = std::max(out.grid_max, row);
    out.relative = std::max(out.relative, row / nlerp_line_max(static_cast<L>(a)));
  }
  out.grid_points = v.size();
  const Mp da = Mp(amax / Mp(s.alphas)), dt = Mp(Mp(1) / Mp(2 * s.ts));
  out.max_error = -1;
  for (const auto& [i, j] : detail::local_maxima(v, na, nt, static_cast<L>(s.refine_fraction) * out.grid_max)) {
    Mp a = Mp(amax * Mp(i + 1) / Mp(s.alphas)), t = Mp(Mp(j + 1) / Mp(2 * s.ts));
    const Mp a_lo = orient::math::max(Mp(a - da), Mp(da / Mp(1000))), a_hi = orient::math::min(Mp(a + da), amax);
    const Mp t_lo = orient::math::max(Mp(t - dt), Mp(dt / Mp(1000))), t_hi = orient::math::min(Mp(t + dt), Mp(0.5));
    // tol 1e-12 of the box: at an interior peak the value's error is quadratic in the location's,
    // (1e-12·box)²-small; at a peak on the box boundary (α = α_max) golden_max tests the
    // endpoint itself.
    const Mp value = detail::refine_max(model, c, a, t, a_lo, a_hi, t_lo, t_hi, s.rounds, Mp("1e-12"));
    const L node = v[static_cast<std::size_t>(i * nt + j)];
    const L val = static_cast<L>(value);
    ++out.refined;
    out.largest_gain = std::max(out.largest_gain, (val - node) / node);
    if (val > out.max_error) out.max_error = val, out.alpha = static_cast<L>(a), out.t = static_cast<L>(t);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

// ---- the studies ----------------------------------------------------------------------------------------

/// One published method against the refit of its form on one range.
struct Comparison {
  std::string method;         ///< "blow_article", "kapoulkine_k2_notebook", …
  Range range = Range::full;
  Model model;
  Coefficients published;
  Verification published_error;  ///< MPFR-verified max error of the published constants on the range
  FitResult refit;               ///< the minimax refit of the same form on the same range
  Verification refit_error;      ///< MPFR-verified max error of the refit
  /// published max error / refit max error (> 1: the refit is better).
  L improvement() const { return published_error.max_error / refit_error.max_error; }
};

/// Every published method (published_methods()) with the minimax refit of its form on `range`.
/// Each form is refitted once (started from the first published set of that form) and shared by
/// the methods of that form (blow_article and blow_code; K1 and K2 have the same form).
inline std::vector<Comparison> compare_published(Range range, const FitSettings& fs = {},
                                                 const VerifySettings& vs = {}) {
  std::vector<Comparison> out;
  std::vector<std::pair<Form, std::pair<FitResult, Verification>>> refits;
  for (const Published& p : published_methods()) {
    Comparison c;
    c.method = p.method;
    c.range = range;
    c.model = p.model;
    c.published = p.coefficients;
    c.published_error = verify_max_error(p.model, p.coefficients, range, vs);
    auto it = std::find_if(refits.begin(), refits.end(), [&](const auto& r) { return r.first == p.model.form; });
    if (it == refits.end()) {
      FitResult f = fit_minimax(p.model, range, p.coefficients, fs);
      Verification v = verify_max_error(f.model, f.coefficients, range, vs);
      refits.push_back({p.model.form, {std::move(f), v}});
      it = refits.end() - 1;
    }
    c.refit = it->second.first;
    c.refit_error = it->second.second;
    out.push_back(std::move(c));
  }
  return out;
}

/// A polyslerp degree fitted on one range, verified on both.
struct PolyslerpResult {
  int degree = 0;
  FitResult fit;
  Verification full, le90;  ///< MPFR-verified max error of these coefficients on each range
};

/// Fit polyslerp of the given degree on `range` (from zero coefficients) and verify it on both
/// ranges.
inline PolyslerpResult fit_polyslerp(int degree, Range range = Range::full, const FitSettings& fs = {},
                                     const VerifySettings& vs = {}) {
  PolyslerpResult r;
  r.degree = degree;
  r.fit = fit_minimax(Model::polyslerp(degree), range, {}, fs);
  r.full = verify_max_error(r.fit.model, r.fit.coefficients, Range::full, vs);
  r.le90 = verify_max_error(r.fit.model, r.fit.coefficients, Range::le90, vs);
  return r;
}

// ---- the generated header of orient::slerp_polyslerp ----------------------------------------------------

/// Fit and verification settings as one line of text (for provenance comments and reports).
inline std::string describe(const FitSettings& f, const VerifySettings& v) {
  std::ostringstream s;
  s << "fit: long double closed form, grid " << f.alphas << " alpha x " << (f.ts - 1) << " t in (0, 1/2), "
    << f.refine_rounds << " rounds of peak refinement, Gauss-Newton + exchange; stage 2 "
    << (f.tie_break ? "on" : "off") << " (slack " << f.slack << ", " << f.bisections << " bisections); "
    << "verification: MPFR 134 bits, grid " << v.alphas << " x " << (v.ts - 1) << ", golden-section refinement of every "
    << "local maximum >= " << v.refine_fraction << " of the grid maximum";
  return s.str();
}

namespace detail {
inline std::string fixed(L v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*Lf", digits, v);
  return buf;
}
inline std::string sci(L v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*Le", digits - 1, v);
  return buf;
}
}  // namespace detail

/// The text of lib/include/orient/polyslerp_coefficients.hpp for these results (degrees 1..N in
/// order, each fitted on the full range and verified on both ranges), with the command that made
/// it and the settings, as provenance.
inline std::string polyslerp_header(const std::vector<PolyslerpResult>& results, const std::string& command,
                                    const FitSettings& fs, const VerifySettings& vs) {
  std::ostringstream o;
  o << "// orient/polyslerp_coefficients.hpp — GENERATED by orientcheck-fit (accuracy/src/fit_tool.cpp); do not\n"
       "// edit by hand. The command that wrote this file:\n"
       "//   " << command << "\n"
       "//\n"
       "// The coefficients of orient::slerp_polyslerp<Degree> (polyslerp.hpp, which explains the form):\n"
       "//   h = t − ½,  g = t·h·(t − 1),  u = (2t − 1)²,  y = 1 − d,  d = |p·q|,\n"
       "//   t' = t + g·y·(2/3 + y·R(u, y)),   R = Σ_{i=0}^{Degree−1} uⁱ · Σ_{k=0}^{Degree+1−i} c_ik·yᵏ,\n"
       "//   result = normalize((1 − t')·p + t'·q'),  q' the shortest-path q.\n"
       "// c_ik in the order (i, k) lexicographic; 21 significant digits (they parse back to the fitted\n"
       "// long double exactly). orientcheck's own fit of a Busser-style polynomial slerp (Busser's\n"
       "// coefficients are not public, docs/references/fast-slerp.md §5).\n"
       "//\n"
       "// How (accuracy/include/orientcheck/accuracy/fit.hpp): minimax of the 3D rotation-angle error against\n"
       "// exact slerp over the FULL range (rotations 0..180°, t ∈ [0, 1]), in exact arithmetic (the closed\n"
       "// form of the error), with a stage-2 tie-break toward small errors relative to nlerp's at every\n"
       "// angle; then verified in MPFR. Settings:\n";
  {
    // wrap the settings line at ~100 columns
    std::istringstream words(describe(fs, vs));
    std::string w, line = "//  ";
    while (words >> w) {
      if (line.size() + w.size() + 1 > 100) o << line << "\n", line = "//  ";
      line += " " + w;
    }
    o << line << "\n";
  }
  o << "//\n"
       "// Results: max 3D angle error (rad) in exact arithmetic, MPFR-verified (rounded up), where it is\n"
       "// (rotation angle 2α, and t; also at 1 − t), on the full range and on rotations ≤ 90° (le90, same\n"
       "// coefficients); the stage-1 lower bound (no coefficients of this form reach below it, to first\n"
       "// order, on the fit grid); rel: max over the grid of the error / nlerp's at the same angle.\n"
       "//   degree terms  full max       at (rot°, t)        le90 max       lower bound    rel\n";
  for (const PolyslerpResult& r : results) {
    char line[256];
    std::snprintf(line, sizeof line, "//   %-6d %-5zu  %-13s  %7s°, %-9s  %-13s  %-13s  %s\n", r.degree, r.fit.model.size(),
                  round_up(r.full.max_error, 8).c_str(), detail::fixed(r.full.alpha * 360 / orient::pi<L>(), 2).c_str(),
                  detail::fixed(r.full.t, 6).c_str(), round_up(r.le90.max_error, 8).c_str(),
                  detail::sci(r.fit.minimax_lower, 5).c_str(), detail::sci(r.full.relative, 3).c_str());
    o << line;
  }
  o << "#pragma once\n\n#include <array>\n\n#include <orient/scalar.hpp>\n\nnamespace orient::detail {\n\n"
       "/// The highest degree generated.\n"
       "inline constexpr int polyslerp_max_degree = " << (results.empty() ? 0 : results.back().degree) << ";\n\n"
       "/// The coefficients of degree Degree, with the verified accuracy claims that lib/tests/polyslerp_test.cpp\n"
       "/// checks (max errors rounded up; argmax: 4D half-angle α, the rotation is 2α, and t).\n"
       "template <int Degree>\nstruct PolyslerpCoefficients;\n";
  for (const PolyslerpResult& r : results) {
    const Model& m = r.fit.model;
    const int du = r.degree - 1;
    o << "\ntemplate <>\nstruct PolyslerpCoefficients<" << r.degree << "> {\n";
    o << "  static constexpr int size = " << m.size() << ";\n";
    o << "  /// Number of coefficients c_ik (k = 0..) for each power i of u.\n";
    o << "  static constexpr std::array<int, " << (du + 1) << "> y_terms = {";
    for (int i = 0; i <= du; ++i) {
      int n = 0;
      for (const Term& tm : m.terms) n += tm.u == i;
      o << (i ? ", " : "") << n;
    }
    o << "};\n";
    o << "  static constexpr long double max_error_full = " << round_up(r.full.max_error, 8) << "L;\n";
    o << "  static constexpr long double argmax_alpha_full = " << decimal(r.full.alpha) << "L;\n";
    o << "  static constexpr long double argmax_t_full = " << decimal(r.full.t) << "L;\n";
    o << "  static constexpr long double max_error_le90 = " << round_up(r.le90.max_error, 8) << "L;\n";
    o << "  static constexpr long double argmax_alpha_le90 = " << decimal(r.le90.alpha) << "L;\n";
    o << "  static constexpr long double argmax_t_le90 = " << decimal(r.le90.t) << "L;\n";
    o << "  static constexpr std::array<const char*, " << m.size() << "> decimal = {\n";
    for (std::size_t k = 0; k < m.size(); ++k) o << "      \"" << r.fit.coefficients[k] << "\",\n";
    o << "  };\n";
    o << "  template <class T>\n  static std::array<T, " << m.size() << "> values() {\n    return {\n";
    for (std::size_t k = 0; k < m.size(); ++k) {
      const std::string& c = r.fit.coefficients[k];
      if (!c.empty() && c[0] == '-')
        o << "        T(-ORIENT_CONSTANT(T, " << c.substr(1) << ")),\n";
      else
        o << "        ORIENT_CONSTANT(T, " << c << "),\n";
    }
    o << "    };\n  }\n};\n";
  }
  o << "\n}  // namespace orient::detail\n";
  return o.str();
}

}  // namespace orientcheck::accuracy::fit
