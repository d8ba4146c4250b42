// The rounding study (study.hpp, run_rounding): sampled maxima against the certified reference.
#include "sample_reference.hpp"

namespace orientcheck::accuracy {

using namespace study_detail;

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
  run_on_threads(threads, work);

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

template std::vector<StudyResult> run_rounding<float>(const Method&, const RoundingConfig&);
template std::vector<StudyResult> run_rounding<double>(const Method&, const RoundingConfig&);

}  // namespace orientcheck::accuracy
