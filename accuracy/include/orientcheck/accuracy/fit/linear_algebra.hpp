// orientcheck/accuracy/fit/linear_algebra.hpp — dense linear algebra for the exchange algorithm (long double, tiny systems).
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include "common.hpp"

namespace orientcheck::accuracy::fit {

namespace detail {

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

}  // namespace orientcheck::accuracy::fit
