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

// The parts, one concept each (fit/): the scalar types, the forms and their closed-form error,
// the published constants, golden-section refinement, the linear algebra, the fit, its MPFR
// verification, the studies, the generated header.
#include "fit/common.hpp"
#include "fit/model.hpp"
#include "fit/published.hpp"
#include "fit/golden_section.hpp"
#include "fit/linear_algebra.hpp"
#include "fit/minimax.hpp"
#include "fit/verify.hpp"
#include "fit/studies.hpp"
#include "fit/header_generator.hpp"
