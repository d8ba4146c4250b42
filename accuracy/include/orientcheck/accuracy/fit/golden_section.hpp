// orientcheck/accuracy/fit/golden_section.hpp — golden-section refinement of a maximum (any T).
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include "model.hpp"

namespace orientcheck::accuracy::fit {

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

}  // namespace detail

}  // namespace orientcheck::accuracy::fit
