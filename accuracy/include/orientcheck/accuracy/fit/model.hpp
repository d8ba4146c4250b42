// orientcheck/accuracy/fit/model.hpp — the domain, the methods' forms, the warp and the closed-form angle error (any scalar T).
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include "common.hpp"

namespace orientcheck::accuracy::fit {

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

}  // namespace orientcheck::accuracy::fit
