// orientcheck/accuracy/fit/minimax.hpp — the two-stage minimax fit (grid, Stiefel exchange, refinement).
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include "golden_section.hpp"
#include "linear_algebra.hpp"
#include "published.hpp"

namespace orientcheck::accuracy::fit {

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

}  // namespace orientcheck::accuracy::fit
