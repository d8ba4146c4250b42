// The rounding and approximation studies (study.hpp).
#include "orientcheck/accuracy/study.hpp"

#include "orientcheck/accuracy/certify.hpp"
#include "orientcheck/accuracy/fast_angle.hpp"
#include "orientcheck/accuracy/reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <optional>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <orient/axis_angle.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>

namespace orientcheck::accuracy {
namespace {

using LD = long double;
/// The smallest rotation angle whose angular velocity is measured (see run_rounding).
constexpr LD velocity_min_alpha = 1e-3L;
template <class T>
using Q = orient::Quat<T>;

// ---- deterministic randomness: every sample from (seed, index) alone ----
std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
template <class T>
Q<T> round_to(const Q<LD>& q) {
  return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}
template <class T>
Q<LD> lift(const Q<T>& q) {
  return {static_cast<LD>(q.w), static_cast<LD>(q.x), static_cast<LD>(q.y), static_cast<LD>(q.z)};
}
template <class T>
bool finite(const Q<T>& q) {
  return std::isfinite(static_cast<LD>(q.w)) && std::isfinite(static_cast<LD>(q.x)) && std::isfinite(static_cast<LD>(q.y)) &&
         std::isfinite(static_cast<LD>(q.z));
}

template <class T>
std::string hex(const T& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", static_cast<double>(v));
  return buf;
}
template <class T>
std::string hex(const Q<T>& q) {
  return "(" + hex(q.w) + ", " + hex(q.x) + ", " + hex(q.y) + ", " + hex(q.z) + ")";
}

/// The 3D rotation angle from a to the normalized b.
LD angle_to(const Q<LD>& a, const Q<LD>& b) { return orient::angle_between(orient::normalized(a), orient::normalized(b)); }

/// The scalar of the rounding study's reference for inputs in T: double for float inputs
/// (slerp_reference_d: componentwise <= (19 + 16t) 2^-53 proven, 6.5e-8 of a float ulp), long
/// double for double inputs (slerp_reference: <= (24 + 23t) 2^-64, 0.012 of a double ulp).
template <class T>
using RefScalar = std::conditional_t<std::is_same_v<T, float>, double, LD>;

template <class T>
SlerpReference<RefScalar<T>> reference_of(const Q<T>& p, const Q<T>& q, const T& t, orient::Path path) {
  if constexpr (std::is_same_v<T, float>) return slerp_reference_d(p, q, t, path);
  else return slerp_reference(p, q, t, path);
}

template <class R, class T>
Q<R> lift_to(const Q<T>& q) {
  return {static_cast<R>(q.w), static_cast<R>(q.x), static_cast<R>(q.y), static_cast<R>(q.z)};  // exact
}

/// The 3D rotation angle between a unit reference and a method's result r, normalized in R
/// (fast_angle.hpp: relative error <= 10 2^-53 in double, 12 2^-64 in long double).
template <class R, class T>
R angle_to_unit(const Q<R>& unit_ref, const Q<T>& r) {
  return rotation_angle_between_units<R>(unit_ref, orient::normalized(lift_to<R>(r)));
}

}  // namespace

// The samples are generated in double: the inputs a method gets are the rounded values
// themselves (the reference starts from them exactly), so the generator only has to get the
// distribution right, not the digits — and double's libm is 5x cheaper than long double's, which
// matters when the reference is as cheap as it is here (see --benchmark); for the same reason the
// uniform rotations and axes use no trigonometry (Marsaglia's rejection method).
namespace {
double uniform_d(std::uint64_t& s) { return std::ldexp(static_cast<double>(splitmix(s) >> 11), -53); }
/// A point of the unit disk, uniform (rejection from the square: 4/pi tries on average).
std::pair<double, double> in_disk(std::uint64_t& s, double& r2) {
  double x, y;
  do {
    x = 2 * uniform_d(s) - 1;
    y = 2 * uniform_d(s) - 1;
    r2 = x * x + y * y;
  } while (!(r2 < 1 && r2 > 0));
  return {x, y};
}
/// Uniform on S^3 (so uniform on SO(3)) without trigonometry: Marsaglia (1972), "Choosing a
/// point from the surface of a sphere", Ann. Math. Stat. 43(2): (x1, x2, x3 f, x4 f) with
/// (x1, x2), (x3, x4) uniform in the disk and f = sqrt((1 - s1) / s2).
Q<double> uniform_rotation_d(std::uint64_t& s) {
  double s1, s2;
  const auto [x1, x2] = in_disk(s, s1);
  const auto [x3, x4] = in_disk(s, s2);
  const double f = std::sqrt((1 - s1) / s2);
  return {x1, x2, x3 * f, x4 * f};
}
/// Uniform on S^2, the same paper: (2 x sqrt(1 - r2), 2 y sqrt(1 - r2), 1 - 2 r2).
std::array<double, 3> uniform_axis_d(std::uint64_t& s) {
  double r2;
  const auto [x, y] = in_disk(s, r2);
  const double g = 2 * std::sqrt(1 - r2);
  return {x * g, y * g, 1 - 2 * r2};
}
/// Log-uniform in [1e-9, 0.1].
double log_uniform_small_angle(std::uint64_t& s) {
  static const double lo = std::log(1e-9), hi = std::log(0.1);
  return std::exp(lo + (hi - lo) * uniform_d(s));
}
}  // namespace

template <class T>
Sample<T> make_sample(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t s = seed ^ (0x632be59bd9b4e019ULL * (index + 1));
  splitmix(s);
  Sample<T> out;
  out.stratum = static_cast<int>(index % strata);
  const Q<double> p = uniform_rotation_d(s);
  Q<double> q;
  const double pi = 3.141592653589793;
  double alpha = 0;
  switch (out.stratum) {
    case 0: q = uniform_rotation_d(s); break;
    case 1: alpha = log_uniform_small_angle(s); break;
    case 2: alpha = pi - log_uniform_small_angle(s); break;
    case 3: alpha = log_uniform_small_angle(s); break;
    default: alpha = pi * (1 - uniform_d(s)); break;
  }
  if (out.stratum != 0) {
    const std::array<double, 3> axis = uniform_axis_d(s);
    const double c = std::cos(alpha / 2), sn = std::sin(alpha / 2);
    const Q<double> r{c, sn * axis[0], sn * axis[1], sn * axis[2]};
    q = p * r;
    if (out.stratum == 3) q = -q;  // the same rotation, on the far side of the 4D sphere
  }
  out.p = Q<T>{static_cast<T>(p.w), static_cast<T>(p.x), static_cast<T>(p.y), static_cast<T>(p.z)};
  out.q = Q<T>{static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
  out.t = static_cast<T>(uniform_d(s));
  return out;
}

/// The reference of the rounding study for the result r of a method at (p, q, t): exact slerp
/// of the normalized inputs along the short arc, from the T inputs directly (reference.hpp: long
/// double, componentwise error <= (24 + 23 t) 2^-64, i.e. <= 2.6e-18, measured <= 4 2^-64; the
/// short-arc sign decided exactly). Within the tie zone |p.q| <= tie_zone_eps eps_T (study.hpp,
/// with its derivation) the short arc is not determined by the inputs, so a method may take
/// either arc there: the reference is then the one of the two arcs nearer to r.
/// |p.q| <= 4 eps_T is |cos Omega| <= 4 eps_T, i.e. |Omega - pi/2| <= 4 eps_T to first order (the
/// difference, ~(4 eps)^3, is far below the reference's own error). The result's `alpha` is the
/// 3D angle between p and q, 2 min(Omega, pi - Omega): the same for either arc.
template <class T>
struct NearerReference {
  Q<RefScalar<T>> value;
  RefScalar<T> alpha;
};
template <class T>
NearerReference<T> nearer_reference(const Q<T>& p, const Q<T>& q, const T& t, const Q<T>& r) {
  using R = RefScalar<T>;
  const SlerpReference<R> ref = reference_of<T>(p, q, t, orient::Path::shortest);
  const R pi = static_cast<R>(3.141592653589793238462643383279502884L);
  const R alpha = R(2) * std::min(ref.omega, R(pi - ref.omega));
  if (!finite(r) || !(orient::norm(lift(r)) > 0)) return {ref.value, alpha};
  if (!(std::fabs(ref.omega - pi / 2) <= tie_zone_eps * static_cast<R>(std::numeric_limits<T>::epsilon()))) return {ref.value, alpha};
  const Q<T> far_end = ref.flipped ? q : Q<T>(-q);  // the arc the short-path rule did not take (exact sign)
  const SlerpReference<R> other = reference_of<T>(p, far_end, t, orient::Path::as_given);
  return {angle_to_unit<R>(other.value, r) < angle_to_unit<R>(ref.value, r) ? other.value : ref.value, alpha};
}

/// Re-evaluate the angle error of f at (p, q, t) in MPFI (certify.hpp, precision.hpp) and store
/// the enclosure in r: the reported maximum is then certified, not only computed (with the
/// same tie zone as nearer_reference).
template <class T>
void certify_at(const Interp<T>& f, const Q<T>& p, const Q<T>& q, const T& t, StudyResult& r) {
  const Q<T> res = f(p, q, t);
  Certificate<reference_digits> c = certify<reference_digits>(p, q, t, res, orient::Path::shortest);
  if (!c.valid) return;
  Bounds b = bounds(c.angle);
  // In the tie zone the nearer of the two arcs is the reference (see run_rounding).
  const LD d = orient::dot(orient::normalized(lift(p)), orient::normalized(lift(q)));
  if (in_tie_zone<T>(d)) {
    const Q<T> far_end = d < 0 ? q : Q<T>(-q);
    Certificate<reference_digits> o = certify<reference_digits>(p, far_end, t, res, orient::Path::as_given);
    if (o.valid) {
      const Bounds bo = bounds(o.angle);
      if (bo.upper < b.lower) b = bo;
    }
  }
  r.certified = true;
  r.certified_lower = b.lower;
  r.certified_upper = b.upper;
  r.certified_width = b.width;
  // The reported maximum is the certified value (study.hpp, StudyResult::engine_angle_max).
  r.engine_angle_max = r.metrics.angle.max;
  r.metrics.angle.max = b.lower + (b.upper - b.lower) / 2;
}

/// certify_at for the worst sample of a rounding run.
template <class T>
void certify_maximum(const Interp<T>& f, std::uint64_t seed, StudyResult& r) {
  const Statistic& a = r.metrics.angle;
  if (a.worst_index == std::numeric_limits<std::uint64_t>::max() || !std::isfinite(a.max)) return;
  const Sample<T> s = make_sample<T>(seed, a.worst_index);
  certify_at<T>(f, s.p, s.q, s.t, r);
}

template <class T>
std::vector<StudyResult> run_rounding(const Method& m, const RoundingConfig& c) {
  const Interp<T>& f = measured<T>(m, c);
  const Interp<LD>& twin = m.in_long_double;
  const int threads = std::max(1, c.threads);
  std::vector<std::array<Metrics, 2>> per_thread(static_cast<std::size_t>(threads));
  const auto work = [&](int k) {
    std::array<Metrics, 2>& acc = per_thread[static_cast<std::size_t>(k)];
    for (std::uint64_t i = static_cast<std::uint64_t>(c.shard) + static_cast<std::uint64_t>(k) * static_cast<std::uint64_t>(c.shards);
         i < c.samples; i += static_cast<std::uint64_t>(threads) * static_cast<std::uint64_t>(c.shards)) {
      const Sample<T> s = make_sample<T>(c.seed, i);
      const Q<LD> lp = lift(s.p), lq = lift(s.q);
      const LD lt = static_cast<LD>(s.t);
      using R = RefScalar<T>;
      const Q<T> r = f(s.p, s.q, s.t);
      const NearerReference<T> nearer = nearer_reference(s.p, s.q, s.t, r);
      const Q<LD> ref = lift_to<LD>(nearer.value);
      const auto describe = [&] { return "p = " + hex(s.p) + ", q = " + hex(s.q) + ", t = " + hex(s.t); };
      const LD alpha = nearer.alpha;
      const bool le90 = alpha <= 1.570796326794896619231321691639751442L;
      // Every metric of this sample, computed once, then added to each range it belongs to.
      const double nan = std::numeric_limits<double>::quiet_NaN();
      double v_angle = nan, v_norm = nan, v_ulp = nan, v_end = nan, v_vel = -1;
      {
        const bool ok = finite(r);
        const Q<LD> lr = lift(r);
        const LD n = orient::norm(lr);
        if (ok && n > 0) v_angle = static_cast<double>(angle_to_unit<R>(nearer.value, r));
        if (ok) v_norm = static_cast<double>(std::fabs(n - 1));
        // Components in ulps of T: max_i |r_i - ref_i| in units of the ulp of T at the
        // reference's largest component (in [0.5, 1] for a unit quaternion, so the unit is
        // eps/2 or eps). Normwise, because a component much smaller than the others carries the
        // absolute rounding errors of the unit-size terms it is computed from: relative to itself
        // it is ill-conditioned for every method. On the same sign of the 4D sphere as the
        // result; a non-normalizing method is compared after normalization (in long double).
        if (ok && n > 0) {
          const Q<LD> rn = m.normalizes ? lr : Q<LD>(lr / n);
          const Q<LD> want = orient::dot(ref, rn) < 0 ? Q<LD>(-ref) : ref;
          const LD big = std::max({std::fabs(want.w), std::fabs(want.x), std::fabs(want.y), std::fabs(want.z)});
          const LD unit = std::ldexp(LD(1), std::ilogb(big) - (std::numeric_limits<T>::digits - 1));
          const LD err = std::max({std::fabs(rn.w - want.w), std::fabs(rn.x - want.x), std::fabs(rn.y - want.y),
                                   std::fabs(rn.z - want.z)});
          v_ulp = static_cast<double>(err / unit);
        }
        // Endpoints in T.
        const Q<T> r0 = f(s.p, s.q, T(0)), r1 = f(s.p, s.q, T(1));
        const double e0 = finite(r0) ? static_cast<double>(angle_to_unit<R>(orient::normalized(lift_to<R>(s.p)), r0)) : nan;
        const double e1 = finite(r1) ? static_cast<double>(angle_to_unit<R>(orient::normalized(lift_to<R>(s.q)), r1)) : nan;
        if (std::isfinite(e0) && std::isfinite(e1)) v_end = std::max(e0, e1);
        // Angular velocity of the method's own formula (long double twin) at this (p, q, t), by
        // a central difference with h = 2^-20: truncation h^2/6 phi''' ~ 1e-13 and rounding
        // eps_ld/h ~ 5e-14 absolute, i.e. 5e-14/alpha relative: measured only for alpha >= 1e-3
        // rad, where that noise is below 5e-11 (documented in accuracy/README.md).
        if (alpha >= velocity_min_alpha && twin) {
          const LD h = std::ldexp(LD(1), -20);
          const LD t0 = std::max(LD(0), lt - h), t1 = std::min(LD(1), lt + h);
          const Q<LD> np = orient::normalized(lp);
          const LD v = (angle_to_unit<LD>(np, twin(lp, lq, t1)) - angle_to_unit<LD>(np, twin(lp, lq, t0))) / (t1 - t0);
          v_vel = std::isfinite(static_cast<double>(v)) ? static_cast<double>(std::fabs(v / alpha - 1)) : nan;
        }
      }
      const auto add_all = [&](Metrics& mt) {
        mt.angle.add(v_angle, i, describe);
        mt.norm.add(v_norm, i, describe);
        mt.ulp.add(v_ulp, i, describe);
        mt.endpoint.add(v_end, i, describe);
        if (!(v_vel < 0)) mt.velocity.add(v_vel, i, describe);
      };
      add_all(acc[0]);
      if (le90) add_all(acc[1]);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work, k);
  work(0);
  for (auto& th : pool) th.join();

  std::vector<StudyResult> out;
  for (int range = 0; range < 2; ++range) {
    StudyResult r;
    r.method = m.name;
    r.precision = precision_label<T>(c);
    r.study = "rounding";
    r.range = range_names[range];
    r.bound = "sampled (lower bound)";
    r.how = "random pairs, 5 strata (" + std::string(stratum_names[0]) + "; " + stratum_names[1] + "; " + stratum_names[2] +
            "; " + stratum_names[3] + "; " + stratum_names[4] +
            "), t uniform; reference: exact slerp of the normalized inputs, " +
            std::string(std::is_same_v<T, float> ? "in double (componentwise error <= (19 + 16t) 2^-53 proven)"
                                                 : "in long double (componentwise error <= (24 + 23t) 2^-64 proven)");
    for (const auto& acc : per_thread) r.metrics.merge(acc[static_cast<std::size_t>(range)]);
    r.samples = r.metrics.angle.count + r.metrics.angle.nan_count;
    certify_maximum<T>(f, c.seed, r);
    out.push_back(std::move(r));
  }
  return out;
}

template <class T>
double angle_error_at(const Interp<T>& f, const Q<T>& p, const Q<T>& q, const T& t) {
  const Q<T> r = f(p, q, t);
  if (!finite(r)) return std::numeric_limits<double>::infinity();
  const Q<LD> lr = lift(r);
  if (!(orient::norm(lr) > 0)) return std::numeric_limits<double>::infinity();
  return static_cast<double>(angle_to_unit<RefScalar<T>>(nearer_reference(p, q, t, r).value, r));
}

template <class T>
T step_ulps(T v, int k) {
  const T dir = k > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
  for (int i = 0; i < (k > 0 ? k : -k); ++i) v = std::nextafter(v, dir);
  return v;
}

template <class T>
StudyResult run_search(const Method& m, const RoundingConfig& c, const SearchConfig& sc) {
  const Interp<T>& f = measured<T>(m, c);
  // The worst starting samples: rank the rounding study's samples by angle error.
  std::vector<std::pair<double, std::uint64_t>> ranked;
  for (std::uint64_t i = static_cast<std::uint64_t>(c.shard); i < c.samples; i += static_cast<std::uint64_t>(c.shards)) {
    const Sample<T> s = make_sample<T>(c.seed, i);
    ranked.push_back({angle_error_at<T>(f, s.p, s.q, s.t), i});
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  if (ranked.size() > static_cast<std::size_t>(sc.starts)) ranked.resize(static_cast<std::size_t>(sc.starts));
  StudyResult out;
  out.method = m.name;
  out.precision = precision_label<T>(c);
  out.study = "search";
  out.range = "full";
  out.bound = "targeted search (lower bound)";
  const double start_max = ranked.empty() ? 0 : ranked.front().first;
  std::uint64_t evaluations = 0;
  std::array<T, 9> overall_best{};
  double overall = -1;
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    const Sample<T> s0 = make_sample<T>(c.seed, ranked[k].second);
    std::array<T, 9> x{s0.p.w, s0.p.x, s0.p.y, s0.p.z, s0.q.w, s0.q.x, s0.q.y, s0.q.z, s0.t};
    // Neighbouring floats of a rounded unit quaternion stay rounded unit quaternions only if
    // their norm stays within rounding of 1: steps that take |p| or |q| more than 2 eps from 1
    // (a correctly rounded unit quaternion is within eps of it) are not taken.
    const auto unit_enough = [](const std::array<T, 9>& v, std::size_t o) {
      const LD n = std::sqrt(static_cast<LD>(v[o]) * v[o] + static_cast<LD>(v[o + 1]) * v[o + 1] +
                             static_cast<LD>(v[o + 2]) * v[o + 2] + static_cast<LD>(v[o + 3]) * v[o + 3]);
      return std::fabs(n - 1) <= 2 * static_cast<LD>(std::numeric_limits<T>::epsilon());
    };
    const auto eval = [&](const std::array<T, 9>& v) {
      ++evaluations;
      if (!(v[8] >= T(0) && v[8] <= T(1)) || !unit_enough(v, 0) || !unit_enough(v, 4)) return -1.0;
      return angle_error_at<T>(f, Q<T>{v[0], v[1], v[2], v[3]}, Q<T>{v[4], v[5], v[6], v[7]}, v[8]);
    };
    double best = eval(x);
    int used = 1;
    bool improved = true;
    while (improved && used < sc.evaluations) {
      improved = false;
      for (int coord = 0; coord < 9 && used < sc.evaluations; ++coord) {
        for (int step : {1, -1, 4, -4, 16, -16, 64, -64, 256, -256}) {
          std::array<T, 9> y = x;
          y[static_cast<std::size_t>(coord)] = step_ulps(y[static_cast<std::size_t>(coord)], step);
          const double e = eval(y);
          ++used;
          if (e > best) {
            best = e;
            x = y;
            improved = true;
            break;
          }
        }
      }
    }
    const auto describe = [&] {
      return "p = " + hex(Q<T>{x[0], x[1], x[2], x[3]}) + ", q = " + hex(Q<T>{x[4], x[5], x[6], x[7]}) + ", t = " + hex(x[8]);
    };
    out.metrics.angle.add(best, k, describe);
    if (best > overall) {
      overall = best;
      overall_best = x;
    }
  }
  if (overall >= 0 && std::isfinite(overall)) {
    const auto& x = overall_best;
    certify_at<T>(f, Q<T>{x[0], x[1], x[2], x[3]}, Q<T>{x[4], x[5], x[6], x[7]}, x[8], out);
  }
  out.samples = out.metrics.angle.count + out.metrics.angle.nan_count;  // the starts (evaluations are in `how`)
  // The growth compares like with like: the search's and the rounding study's maxima by the same
  // (engine) reference, before certification.
  const double found = out.engine_angle_max >= 0 ? out.engine_angle_max : out.metrics.angle.max;
  out.how = std::to_string(evaluations) + " evaluations: hill-climb in ulp steps (1..256) of the 9 inputs from the " + std::to_string(ranked.size()) +
            " worst of " + std::to_string(c.samples) + " rounding samples, " + std::to_string(sc.evaluations) +
            " evaluations each, inputs kept unit to 2 eps; the rounding study's maximum was " + hex(start_max) +
            (start_max > 0 && found > 0 ? ", grown by a factor " + std::to_string(found / start_max) : "");
  return out;
}

template double angle_error_at<float>(const Interp<float>&, const Q<float>&, const Q<float>&, const float&);
template double angle_error_at<double>(const Interp<double>&, const Q<double>&, const Q<double>&, const double&);
template StudyResult run_search<float>(const Method&, const RoundingConfig&, const SearchConfig&);
template StudyResult run_search<double>(const Method&, const RoundingConfig&, const SearchConfig&);
template std::vector<StudyResult> run_rounding<float>(const Method&, const RoundingConfig&);
template std::vector<StudyResult> run_rounding<double>(const Method&, const RoundingConfig&);
template Sample<float> make_sample<float>(std::uint64_t, std::uint64_t);
template Sample<double> make_sample<double>(std::uint64_t, std::uint64_t);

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

/// Runs f() -> {lower, upper, width} in a child process and returns its result, or nothing if
/// the child failed. Why a child: Boost 1.74 throws from a noexcept function when an interval
/// comparison is ambiguous (mpfi.hpp:284-293, mpfi_float_imp::compare), which terminates the
/// process; a method's formula evaluated in MPFI can branch on such a comparison. Called only
/// when no other thread runs (after the grid's pool has joined).
template <class F>
std::optional<Bounds> in_child_process(F f) {
  int fd[2];
  if (pipe(fd) != 0) return std::nullopt;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    close(fd[0]);
    const int devnull = open("/dev/null", O_WRONLY);  // the abort message is expected noise
    if (devnull >= 0) dup2(devnull, 2);
    const Bounds b = f();
    const bool ok = write(fd[1], &b, sizeof b) == static_cast<ssize_t>(sizeof b);
    _exit(ok ? 0 : 1);
  }
  close(fd[1]);
  Bounds b;
  std::size_t got = 0;
  while (got < sizeof b) {
    const ssize_t n = read(fd[0], reinterpret_cast<char*>(&b) + got, sizeof b - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != sizeof b || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return b;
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
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work, k);
  work(0);
  for (auto& th : pool) th.join();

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
