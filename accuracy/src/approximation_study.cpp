// The approximation study (study.hpp, run_approximation): the exact-arithmetic error of a method
// on an (alpha, t) grid in long double, the largest maxima refined in MPFR and certified in MPFI.
#include "certification_child.hpp"

namespace orientcheck::accuracy {

using namespace study_detail;

// ---- approximation error in exact arithmetic ----
namespace {

/// p = identity, q = rotation by alpha about z; the error of f at (alpha, t) as a 3D angle,
/// and the norm error. Generic over the evaluation type E (long double scan, MPFR refinement).
template <class E>
std::pair<E, E> approximation_error(const Interp<E>& f, const E& alpha, const E& t) {
  const Q<E> p = Q<E>::identity();
  const Q<E> q{orient::math::cos(E(alpha / 2)), E(0), E(0), orient::math::sin(E(alpha / 2))};
  const Q<E> r = f(p, q, t);
  // Exact slerp along the short arc of q as evaluated: at alpha = pi, cos(alpha/2) rounds to a
  // tiny number of either sign, and a negative one makes -q the nearer (rotation by alpha - 2 pi).
  const E a = q.w < E(0) ? E(alpha - E(2) * orient::pi<E>()) : alpha;
  const Q<E> exact{orient::math::cos(E(t * a / 2)), E(0), E(0), orient::math::sin(E(t * a / 2))};
  const E n = orient::norm(r);
  if (!(n > 0)) return {E(std::numeric_limits<double>::quiet_NaN()), E(0)};
  return {orient::angle_between(Q<E>(r / n), exact), orient::math::abs(E(n - 1))};
}

/// Golden-section maximization of g on [a, b] (g unimodal near the start point), 60 steps:
/// the bracket shrinks by 0.618^60 = 3e-13 — the maximum's VALUE is then exact to far more than
/// the 4 significant digits reported (it is flat to second order there).
template <class E, class G>
E golden_max(G g, E a, E b) {
  const E r = E(0.6180339887498948482045868343656381L);
  E c = b - r * (b - a), d = a + r * (b - a);
  E gc = g(c), gd = g(d);
  for (int i = 0; i < 60; ++i) {
    if (gc > gd) {
      b = d;
      d = c;
      gd = gc;
      c = b - r * (b - a);
      gc = g(c);
    } else {
      a = c;
      c = d;
      gc = gd;
      d = a + r * (b - a);
      gd = g(d);
    }
  }
  return gc > gd ? c : d;
}


/// The 3D angle between r/|r| and the unit e in MPFI without any interval comparison:
/// 4·atan(min(X, Y)/max(X, Y)), X = |â − e|, Y = |â + e| (certify.hpp's formula and hull min/max).
MpInterval interval_angle(const Q<MpInterval>& r, const Q<MpInterval>& e) {
  using I = MpInterval;
  const I n = sqrt(I(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z));
  const Q<I> a{I(r.w / n), I(r.x / n), I(r.y / n), I(r.z / n)};
  const auto dist = [](const Q<I>& u, const Q<I>& v, int sign) {
    const I dw = u.w + I(sign) * v.w, dx = u.x + I(sign) * v.x, dy = u.y + I(sign) * v.y, dz = u.z + I(sign) * v.z;
    return I(sqrt(I(dw * dw + dx * dx + dy * dy + dz * dz)));
  };
  const I x = dist(a, e, -1), y = dist(a, e, 1);
  return I(I(4) * atan(I(detail::iminmax(x, y, false) / detail::iminmax(x, y, true))));
}

/// The formula's exact-arithmetic error at the refined maximum, enclosed in MPFI: the method
/// evaluated in interval arithmetic (its in_mpi twin) at the exact double point (alpha, t) — p
/// the identity, q = (cos(alpha/2), 0, 0, sin(alpha/2)) as intervals — against the exact slerp
/// (cos(t alpha/2), 0, 0, sin(t alpha/2)) as intervals. MPFI's inclusion property makes every
/// operation an enclosure; the formula's branches are taken only on comparisons Boost can
/// decide for the whole interval (an undecidable one aborts the child: no certificate). As a
/// check, the MPFR value at the same point must lie inside the enclosure.
void certify_refined(const Method& m, StudyResult& r) {
  if (!m.in_mpi || !(r.refined_angle_max >= 0)) return;
  const double alpha = r.refined_alpha, t = r.refined_t;
  const std::optional<Bounds> b = in_child_process([&] {
    using I = MpInterval;
    const I a(alpha), half(I(a / 2)), ti(t);
    const Q<I> p{I(1), I(0), I(0), I(0)};
    const Q<I> q{cos(half), I(0), I(0), sin(half)};
    // alpha <= pi as a double is below pi, so cos(alpha / 2) > 0: the short arc is q itself.
    const I h(I(ti * a / 2));
    const Q<I> exact{cos(h), I(0), I(0), sin(h)};
    return bounds(interval_angle(m.in_mpi(p, q, ti), exact));
  });
  if (!b || !(b->lower <= r.refined_angle_max && r.refined_angle_max <= b->upper)) return;
  r.certified = true;
  r.certified_lower = b->lower;
  r.certified_upper = b->upper;
  r.certified_width = b->width;
}

}  // namespace

double approximation_angle_error(const Method& m, long double alpha, long double t) {
  if (!m.in_long_double) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(approximation_error<LD>(m.in_long_double, alpha, t).first);
}

double velocity_ratio(const Method& m, long double a, long double t) {
  if (!m.in_long_double || a < velocity_min_alpha) return std::numeric_limits<double>::quiet_NaN();
  const LD h = std::ldexp(LD(1), -20);
  const LD t0 = std::max(LD(0), t - h), t1 = std::min(LD(1), t + h);
  const Q<LD> q{std::cos(a / 2), 0, 0, std::sin(a / 2)};
  const Q<LD> id = Q<LD>::identity();
  const LD v = (angle_to(id, m.in_long_double(id, q, t1)) - angle_to(id, m.in_long_double(id, q, t0))) / (t1 - t0);
  return static_cast<double>(v / a);
}

double largest_angle_within(const Method& m, double threshold, int alphas, int ts) {
  if (!m.in_long_double) return std::numeric_limits<double>::quiet_NaN();
  const LD pi = 3.141592653589793238462643383279502884L;
  const auto worst_over_t = [&](LD a) {
    double w = 0;
    for (int j = 0; j < ts; ++j) {
      const double e = approximation_angle_error(m, a, LD(j) / (ts - 1));
      if (!(e <= w)) w = e;  // NaN propagates as the worst
    }
    return w;
  };
  // 1/8 of the grid log-spaced in [1e-6, 0.01], the rest uniform in (0.01, pi].
  std::vector<LD> grid;
  const int nlog = std::max(2, alphas / 8);
  for (int i = 0; i < nlog; ++i) grid.push_back(std::exp(std::log(1e-6L) + (std::log(0.01L) - std::log(1e-6L)) * i / (nlog - 1)));
  for (int i = 1; i <= alphas - nlog; ++i) grid.push_back(0.01L + (pi - 0.01L) * i / (alphas - nlog));
  LD last_ok = 0;
  for (const LD a : grid) {
    if (!(worst_over_t(a) <= threshold)) {
      LD lo = last_ok, hi = a;  // bisect the crossing
      while (hi - lo > 1e-6L * hi) {
        const LD mid = (lo + hi) / 2;
        if (worst_over_t(mid) <= threshold) lo = mid;
        else hi = mid;
      }
      return static_cast<double>(lo);
    }
    last_ok = a;
  }
  return static_cast<double>(pi);
}

std::vector<StudyResult> run_approximation(const Method& m, const GridConfig& c) {
  const LD pi = 3.141592653589793238462643383279502884L;
  std::vector<LD> alphas;
  for (int i = 0; i < 40; ++i) alphas.push_back(std::exp(std::log(1e-6L) + (std::log(0.1L) - std::log(1e-6L)) * i / 39));
  for (int i = 1; i <= c.alphas; ++i) alphas.push_back(pi * i / c.alphas);
  std::sort(alphas.begin(), alphas.end());
  const int na = static_cast<int>(alphas.size()), nt = c.ts + 1;
  // Sizes and indices in std::size_t: na · nt overflows int for large grids (the CLI bounds the
  // grid at 5e7 cells, cli/accuracy.cpp).
  const auto cell = [nt](int i, int j) { return static_cast<std::size_t>(i) * static_cast<std::size_t>(nt) + static_cast<std::size_t>(j); };
  std::vector<double> err(cell(na, 0)), nerr(err.size()), verr(err.size());
  const int threads = std::max(1, c.threads);
  const auto work = [&](int k) {
    for (int i = k; i < na; i += threads) {
      for (int j = 0; j < nt; ++j) {
        const LD t = LD(j) / c.ts;
        const auto [e, ne] = approximation_error<LD>(m.in_long_double, alphas[static_cast<std::size_t>(i)], t);
        err[cell(i, j)] = static_cast<double>(e);
        nerr[cell(i, j)] = static_cast<double>(ne);
        // Velocity: central difference of the angle from p (see run_rounding for h and for the
        // smallest alpha measured).
        const LD h = std::ldexp(LD(1), -20), a = alphas[static_cast<std::size_t>(i)];
        if (a < velocity_min_alpha) {
          verr[cell(i, j)] = -1;
          continue;
        }
        const LD t0 = std::max(LD(0), t - h), t1 = std::min(LD(1), t + h);
        const Q<LD> q{std::cos(a / 2), 0, 0, std::sin(a / 2)};
        const Q<LD> id = Q<LD>::identity();
        const LD v = (angle_to(id, m.in_long_double(id, q, t1)) - angle_to(id, m.in_long_double(id, q, t0))) / (t1 - t0);
        verr[cell(i, j)] = static_cast<double>(std::fabs(v / a - 1));
      }
    }
  };
  run_on_threads(threads, work);

  std::vector<StudyResult> out;
  for (int range = 0; range < 2; ++range) {
    const LD alpha_max = range == 0 ? pi : pi / 2;
    StudyResult r;
    r.method = m.name;
    r.precision = "exact";
    r.study = "approximation";
    r.range = range_names[range];
    r.bound = "grid-refined";
    r.how = std::to_string(na) + " x " + std::to_string(nt) + " (alpha, t) grid in long double (" + std::to_string(c.alphas) +
            " uniform alphas in (0, pi], 40 log-spaced in [1e-6, 0.1]; t = j/" + std::to_string(c.ts) + "); the " +
            std::to_string(c.refine) + " largest local maxima refined by golden-section search in MPFR (" +
            std::to_string(mpfr_bits<reference_digits>()) + " bits); the largest enclosed in MPFI at the reported (alpha, t)";
    // Statistics over the grid (every grid point a sample; the index is the grid position).
    struct Peak {
      double v;
      int i, j;
    };
    std::vector<Peak> peaks;
    for (int i = 0; i < na; ++i) {
      if (alphas[static_cast<std::size_t>(i)] > alpha_max) break;
      for (int j = 0; j < nt; ++j) {
        const std::size_t at = cell(i, j);
        const auto describe = [&] {
          return "alpha = " + hex(static_cast<double>(alphas[static_cast<std::size_t>(i)])) + ", t = " +
                 hex(static_cast<double>(LD(j) / c.ts));
        };
        r.metrics.angle.add(err[at], at, describe);
        r.metrics.norm.add(nerr[at], at, describe);
        if (!(verr[at] < 0)) r.metrics.velocity.add(verr[at], at, describe);
        if (j == 0 || j == nt - 1) r.metrics.endpoint.add(err[at], at, describe);
        // A local maximum of the angle error over its 4 neighbours (within the range).
        const auto v = err[at];
        const auto nb = [&](int ii, int jj) {
          if (ii < 0 || jj < 0 || ii >= na || jj >= nt || alphas[static_cast<std::size_t>(ii)] > alpha_max) return -1.0;
          return err[cell(ii, jj)];
        };
        if (std::isfinite(v) && v > 0 && v >= nb(i - 1, j) && v >= nb(i + 1, j) && v >= nb(i, j - 1) && v >= nb(i, j + 1))
          peaks.push_back({v, i, j});
      }
    }
    r.samples = r.metrics.angle.count + r.metrics.angle.nan_count;
    std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.v > b.v; });
    if (peaks.size() > static_cast<std::size_t>(c.refine)) peaks.resize(static_cast<std::size_t>(c.refine));
    // Refine each peak in MPFR: alternate golden-section searches in t and in alpha, within
    // one grid cell on each side, 3 rounds.
    for (const Peak& pk : peaks) {
      const auto cell_lo = [&](int ii) { return ii > 0 ? alphas[static_cast<std::size_t>(ii - 1)] : alphas[0] / 2; };
      const auto cell_hi = [&](int ii) { return ii + 1 < na ? alphas[static_cast<std::size_t>(ii + 1)] : alphas.back(); };
      Mp alpha = Mp(alphas[static_cast<std::size_t>(pk.i)]), t = Mp(LD(pk.j) / c.ts);
      const Mp a_lo = Mp(cell_lo(pk.i)), a_hi = std::min(Mp(cell_hi(pk.i)), Mp(alpha_max));
      const Mp t_lo = std::max(Mp(0), Mp(LD(pk.j - 1) / c.ts)), t_hi = std::min(Mp(1), Mp(LD(pk.j + 1) / c.ts));
      for (int round = 0; round < 3; ++round) {
        t = golden_max<Mp>([&](const Mp& x) { return approximation_error<Mp>(m.in_mp, alpha, x).first; }, t_lo, t_hi);
        alpha = golden_max<Mp>([&](const Mp& x) { return approximation_error<Mp>(m.in_mp, x, t).first; }, a_lo, a_hi);
      }
      // The point reported is (alpha, t) rounded to double, and the value reported is the one
      // at that point (the error is flat to second order at the maximum: the rounding of the
      // argument changes it by ~1e-32 relative).
      const double ad = static_cast<double>(alpha), td = static_cast<double>(t);
      const double v = static_cast<double>(approximation_error<Mp>(m.in_mp, Mp(ad), Mp(td)).first);
      if (v > r.refined_angle_max) {
        r.refined_angle_max = v;
        r.refined_alpha = ad;
        r.refined_t = td;
      }
    }
    certify_refined(m, r);
    if (peaks.empty()) r.refined_angle_max = r.metrics.angle.max < 0 ? 0 : r.metrics.angle.max;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace orientcheck::accuracy
