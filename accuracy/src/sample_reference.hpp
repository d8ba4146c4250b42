// accuracy/src/sample_reference.hpp — the reference of a sampled study (rounding, search) at one
// input, with the tie zone, and the MPFI certificate of a sampled maximum (internal).
#pragma once

#include "study_support.hpp"

namespace orientcheck::accuracy::study_detail {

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

}  // namespace orientcheck::accuracy::study_detail
