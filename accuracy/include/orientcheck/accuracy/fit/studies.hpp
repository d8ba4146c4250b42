// orientcheck/accuracy/fit/studies.hpp — published constants against their refits; the polyslerp fits.
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include "verify.hpp"

namespace orientcheck::accuracy::fit {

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

}  // namespace orientcheck::accuracy::fit
