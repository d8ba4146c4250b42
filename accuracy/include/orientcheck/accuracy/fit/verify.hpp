// orientcheck/accuracy/fit/verify.hpp — the MPFR verification of a fit's maximum.
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include "minimax.hpp"

namespace orientcheck::accuracy::fit {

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

}  // namespace orientcheck::accuracy::fit
