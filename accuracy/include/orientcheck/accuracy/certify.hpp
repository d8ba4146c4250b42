// orientcheck/accuracy/certify.hpp — CERTIFIED enclosures (MPFI interval arithmetic) of the
// exact slerp and of the true errors of a given computed result.
//
// WHAT IS COMPUTED
//   slerp_enclosure<D>(p, q, t, path): intervals guaranteed to contain the exact slerp
//     s(t) = slerp(p̂, q̂', t) of reference.hpp (same definition: p̂, q̂ the normalized exact
//     float/double inputs, q' = −q on the short arc when p·q < 0, sign decided exactly; same
//     defined results at Ω = 0 and at the exact antipode), and its 4D angle Ω.
//   certify<D>(p, q, t, r, path): for a method's result r (exact float, double or long double
//     4-vector), intervals guaranteed to contain
//       angle           the TRUE 3D rotation angle between r/|r| and s(t), in radians:
//                       4·atan2(|â − b|, |â + b|) with â = r/|r| and b = ±s(t), whichever sign
//                       is nearer (the rotation angle of â⁻¹·s, as orient::angle_between; the
//                       factor is 4, not 2: |â ∓ b| = 2 sin, 2 cos of a QUARTER of the 3D angle);
//                       enclosed as 4·atan(min(X, Y)/max(X, Y)), X = |â − s|, Y = |â + s|, so
//                       the sign needs no decision (min/max of intervals enclose min/max);
//       component[i]    |r_i − s_i|, r as returned (NOT normalized) against s(t) on the path
//                       asked for (the sign matters here: a result near −s has error ≈ 2);
//       max_component   max_i |r_i − s_i|;   max_component_normalized: max_i |â_i − s_i|;
//       norm_defect     | |r| − 1 |.
//   Each interval comes with bounds(x) = {lower, upper, width}: the endpoints rounded OUTWARD to
//   double (so [lower, upper] still encloses the true value) and the interval's own width
//   rounded up (the enclosure's tightness; upper − lower can exceed it by the double rounding).
//
// PRECISION AND GUARANTEES
//   Mpi<D> = Boost.Multiprecision's MPFI number with D decimal digits (40 → 134 bits; at least
//   106 bits are required so that products of double components are exact point intervals).
//   Every MPFI operation returns an interval containing the exact result of the operation on
//   every point of its operands (MPFI's inclusion property), so each computed interval contains
//   the exact value, with no assumption on any library's accuracy. The only decisions taken
//   are exact (the sign of p·q by an exact MPFR sum; "all minors zero" on point intervals) or
//   pick between formulas that are all valid on the whole interval (atan branches), so no
//   rounding can pick a wrong formula.
//   Width (measured, certify_test.cpp, D = 40, 840 certificates of 7 methods in float and
//   double): at most 9.2e-40 for a componentwise error, 2.4e-39 rad for the angle error
//   (relative width at most 2.5e-20), so the enclosure decides every digit a float or double
//   result can show. Cost: slerp_enclosure 43–45 µs, certify 68–73 µs per call (throwaway
//   timer on this machine): use it for the maxima and for spot checks, not for every sample.
//   Preconditions: p, q finite and nonzero, r finite and nonzero, t finite; otherwise `valid`
//   is false and every interval is NaN.
//
// USAGE
//   #include <orientcheck/accuracy/certify.hpp>
//   using namespace orientcheck::accuracy;
//   const orient::Quat<double> p{1, 0, 0, 0}, q{0.7071067811865476, 0, 0, 0.7071067811865476};
//   const orient::Quat<double> r = orient::nlerp(p, q, 0.25, orient::Path::shortest);
//   const Certificate<40> c = certify<40>(p, q, 0.25, r, orient::Path::shortest);
//   const Bounds e = bounds(c.angle);   // e.lower ≤ true 3D angle error ≤ e.upper (≈ 0.015744)
#pragma once

#include <boost/multiprecision/mpfi.hpp>

#include <array>
#include <limits>
#include <type_traits>

#include <orientcheck/accuracy/reference.hpp>

namespace orientcheck::accuracy {

/// MPFI interval with Digits10 decimal digits (the same binary precision as Mpfr<Digits10>).
template <unsigned Digits10 = 40>
using Mpi = boost::multiprecision::number<boost::multiprecision::mpfi_float_backend<Digits10>,
                                          boost::multiprecision::et_off>;

/// An interval rounded outward to double: lower ≤ x ≤ upper for the enclosed x; width is the
/// MPFI interval's own width, rounded up.
struct Bounds {
  double lower = 0, upper = 0, width = 0;
  bool contains(double x) const { return lower <= x && x <= upper; }
};

/// Outward-rounded double bounds and the width of an interval.
template <unsigned D>
Bounds bounds(const Mpi<D>& x) {
  detail::MpfrVar e(mpfi_get_prec(x.backend().data()));
  Bounds b;
  mpfi_get_left(e.v, x.backend().data());
  b.lower = mpfr_get_d(e.v, MPFR_RNDD);
  mpfi_get_right(e.v, x.backend().data());
  b.upper = mpfr_get_d(e.v, MPFR_RNDU);
  mpfi_diam_abs(e.v, x.backend().data());
  b.width = mpfr_get_d(e.v, MPFR_RNDU);
  return b;
}

/// True if the point value x (any precision) lies in the interval.
template <unsigned D, unsigned E>
bool encloses(const Mpi<D>& iv, const Mpfr<E>& x) {
  return mpfi_is_inside_fr(x.backend().data(), iv.backend().data()) > 0;
}
template <unsigned D>
bool encloses(const Mpi<D>& iv, long double x) {
  detail::MpfrVar v(64);
  mpfr_set_ld(v.v, x, MPFR_RNDN);  // exact
  return mpfi_is_inside_fr(v.v, iv.backend().data()) > 0;
}

/// Enclosure of the exact slerp (see the header comment).
template <unsigned D>
struct SlerpEnclosure {
  orient::Quat<Mpi<D>> value;  ///< contains s(t) componentwise
  Mpi<D> omega;                ///< contains Ω, the 4D angle between p̂ and q̂'
  bool flipped = false, antipodal = false, valid = true;
};

/// Certified errors of a computed result r against the exact slerp (see the header comment).
template <unsigned D>
struct Certificate {
  SlerpEnclosure<D> reference;
  Mpi<D> angle;                      ///< 3D rotation angle between r/|r| and s(t), radians
  std::array<Mpi<D>, 4> component;   ///< |r_i − s_i| (w, x, y, z), r as returned
  Mpi<D> max_component;              ///< max_i |r_i − s_i|
  Mpi<D> max_component_normalized;   ///< max_i |(r/|r|)_i − s_i|
  Mpi<D> norm_defect;                ///< | |r| − 1 |
  bool valid = true;
};

namespace detail {

template <unsigned D>
Mpi<D> ipoint(long double x) {
  Mpfr<D> v;
  mpfr_set_ld(v.backend().data(), x, MPFR_RNDN);  // exact: ≥ 106 bits
  Mpi<D> r;
  mpfi_set_fr(r.backend().data(), v.backend().data());
  return r;
}

template <unsigned D>
Mpi<D> isqr(const Mpi<D>& x) {  // x², with a non-negative lower end also when 0 ∈ x
  Mpi<D> r;
  mpfi_sqr(r.backend().data(), x.backend().data());
  return r;
}

template <unsigned D>
Mpi<D> ipi() {
  Mpi<D> r;
  mpfi_const_pi(r.backend().data());
  return r;
}

/// Interval hull of {min(x, y) : x ∈ X, y ∈ Y} (use_max = false) or of max.
template <unsigned D>
Mpi<D> iminmax(const Mpi<D>& x, const Mpi<D>& y, bool use_max) {
  Mpfr<D> lx, ux, ly, uy;
  mpfi_get_left(lx.backend().data(), x.backend().data());
  mpfi_get_right(ux.backend().data(), x.backend().data());
  mpfi_get_left(ly.backend().data(), y.backend().data());
  mpfi_get_right(uy.backend().data(), y.backend().data());
  Mpfr<D> lo, hi;
  if (use_max) {
    mpfr_max(lo.backend().data(), lx.backend().data(), ly.backend().data(), MPFR_RNDN);  // exact
    mpfr_max(hi.backend().data(), ux.backend().data(), uy.backend().data(), MPFR_RNDN);
  } else {
    mpfr_min(lo.backend().data(), lx.backend().data(), ly.backend().data(), MPFR_RNDN);
    mpfr_min(hi.backend().data(), ux.backend().data(), uy.backend().data(), MPFR_RNDN);
  }
  Mpi<D> r;
  mpfi_interv_fr(r.backend().data(), lo.backend().data(), hi.backend().data());
  return r;
}

template <unsigned D>
int lower_sign(const Mpi<D>& x) {  // sign of the lower end
  Mpfr<D> l;
  mpfi_get_left(l.backend().data(), x.backend().data());
  return mpfr_sgn(l.backend().data());
}
template <unsigned D>
int upper_sign(const Mpi<D>& x) {
  Mpfr<D> u;
  mpfi_get_right(u.backend().data(), x.backend().data());
  return mpfr_sgn(u.backend().data());
}
/// True if every point of a is ≥ every point of b.
template <unsigned D>
bool certainly_ge(const Mpi<D>& a, const Mpi<D>& b) {
  Mpfr<D> la, ub;
  mpfi_get_left(la.backend().data(), a.backend().data());
  mpfi_get_right(ub.backend().data(), b.backend().data());
  return la >= ub;
}

/// Enclosure of atan2(S, C) for S > 0 everywhere on the interval S. Each branch's formula is
/// valid on the whole of its interval condition; the choice only affects the width:
/// atan(S/C) where C > 0 dominates (Ω < π/4, keeps relative accuracy for tiny Ω),
/// π − atan(S/|C|) where −C dominates (Ω near π), π/2 − atan(C/S) otherwise.
template <unsigned D>
Mpi<D> iatan2_positive(const Mpi<D>& s, const Mpi<D>& c) {
  if (lower_sign(c) > 0 && certainly_ge(c, s)) return atan(Mpi<D>(s / c));
  const Mpi<D> mc = -c;
  if (lower_sign(mc) > 0 && certainly_ge(mc, s)) return Mpi<D>(ipi<D>() - atan(Mpi<D>(s / mc)));
  return Mpi<D>(ipi<D>() / Mpi<D>(2) - atan(Mpi<D>(c / s)));
}

template <unsigned D>
void make_nan(orient::Quat<Mpi<D>>& q) {
  const Mpi<D> nan = std::numeric_limits<Mpi<D>>::quiet_NaN();
  q = {nan, nan, nan, nan};
}

}  // namespace detail

/// Certified enclosure of slerp(p̂, q̂', t) and Ω. F = float or double; t float, double or
/// long double (exact).
template <unsigned D = 40, class F, class Tt>
SlerpEnclosure<D> slerp_enclosure(const orient::Quat<F>& p, const orient::Quat<F>& q, const Tt& t,
                                  orient::Path path) {
  detail::check_input_type<F>();
  static_assert(std::is_floating_point_v<Tt>, "t is float, double or long double");
  using I = Mpi<D>;
  static_assert(std::numeric_limits<Mpfr<D>>::digits >= 106, "products of doubles must be exact: at least 106 bits");
  SlerpEnclosure<D> out;
  double a[4], b[4];
  detail::components(p, a);
  detail::components(q, b);
  if (!detail::usable(a) || !detail::usable(b) || !std::isfinite(static_cast<long double>(t))) {
    detail::make_nan<D>(out.value);
    out.omega = std::numeric_limits<I>::quiet_NaN();
    out.valid = false;
    return out;
  }
  out.flipped = path == orient::Path::shortest && detail::exact_dot_sign(a, b) < 0;
  if (out.flipped)
    for (double& x : b) x = -x;
  I A[4], B[4];
  for (int i = 0; i < 4; ++i) A[i] = I(a[i]), B[i] = I(b[i]);  // point intervals
  I m[6];
  bool all_zero = true;
  for (int k = 0; k < 6; ++k) {
    const int i = detail::minor_pairs[k][0], j = detail::minor_pairs[k][1];
    m[k] = I(A[i] * B[j]) - I(A[j] * B[i]);  // exact products; [0, 0] iff the minor is 0
    if (!mpfi_is_zero(m[k].backend().data())) all_zero = false;
  }
  I s2(0), c(0), n2(0);
  for (int k = 0; k < 6; ++k) s2 += detail::isqr(m[k]);
  for (int i = 0; i < 4; ++i) c += A[i] * B[i], n2 += detail::isqr(A[i]);
  const I np = sqrt(n2);
  I ph[4], uh[4];
  for (int i = 0; i < 4; ++i) ph[i] = A[i] / np;
  if (all_zero) {
    // q' = λp exactly; c has the sign of λ on the whole interval (all its terms do).
    if (detail::lower_sign(c) > 0) {
      out.omega = I(0);
      out.value = {ph[0], ph[1], ph[2], ph[3]};
      return out;
    }
    out.antipodal = true;
    out.omega = detail::ipi<D>();
    uh[0] = -ph[1], uh[1] = ph[0], uh[2] = -ph[3], uh[3] = ph[2];
  } else {
    const I s = sqrt(s2);  // some minor's interval excludes 0, so s > 0 on the whole interval
    out.omega = detail::iatan2_positive(s, c);
    const I dn = np * s;
    for (int j = 0; j < 4; ++j) {
      I v(0);
      for (int i = 0; i < 4; ++i)
        if (i != j) v += A[i] * detail::minor_at(m, i, j);
      uh[j] = v / dn;
    }
  }
  const I theta = detail::ipoint<D>(static_cast<long double>(t)) * out.omega;
  const I co = cos(theta), si = sin(theta);
  out.value = {I(co * ph[0] + si * uh[0]), I(co * ph[1] + si * uh[1]), I(co * ph[2] + si * uh[2]),
               I(co * ph[3] + si * uh[3])};
  return out;
}

/// Certified errors of the computed result r of a method for (p, q, t) on the given path,
/// against the exact slerp (see the header comment). G = float, double or long double.
template <unsigned D = 40, class F, class G, class Tt>
Certificate<D> certify(const orient::Quat<F>& p, const orient::Quat<F>& q, const Tt& t, const orient::Quat<G>& r,
                       orient::Path path) {
  static_assert(std::is_floating_point_v<G>, "r is a float, double or long double quaternion");
  using I = Mpi<D>;
  Certificate<D> out;
  out.reference = slerp_enclosure<D>(p, q, t, path);
  const long double rc[4] = {static_cast<long double>(r.w), static_cast<long double>(r.x),
                             static_cast<long double>(r.y), static_cast<long double>(r.z)};
  bool r_ok = false;
  for (long double x : rc) {
    if (!std::isfinite(x)) {
      r_ok = false;
      break;
    }
    if (x != 0) r_ok = true;
  }
  if (!out.reference.valid || !r_ok) {
    const I nan = std::numeric_limits<I>::quiet_NaN();
    out.angle = out.max_component = out.max_component_normalized = out.norm_defect = nan;
    out.component = {nan, nan, nan, nan};
    out.valid = false;
    return out;
  }
  const orient::Quat<I>& s = out.reference.value;
  const I sv[4] = {s.w, s.x, s.y, s.z};
  I R[4];
  for (int i = 0; i < 4; ++i) R[i] = detail::ipoint<D>(rc[i]);
  I n2(0);
  for (int i = 0; i < 4; ++i) n2 += detail::isqr(R[i]);
  const I nr = sqrt(n2);
  out.norm_defect = abs(I(nr - I(1)));
  I dminus(0), dplus(0);
  for (int i = 0; i < 4; ++i) {
    out.component[static_cast<std::size_t>(i)] = abs(I(R[i] - sv[i]));
    const I an = R[i] / nr;
    const I e = abs(I(an - sv[i]));
    out.max_component_normalized = i == 0 ? e : detail::iminmax(out.max_component_normalized, e, true);
    dminus += detail::isqr(e);
    dplus += detail::isqr(I(an + sv[i]));
  }
  out.max_component = out.component[0];
  for (std::size_t i = 1; i < 4; ++i) out.max_component = detail::iminmax(out.max_component, out.component[i], true);
  const I x = sqrt(dminus), y = sqrt(dplus);  // x² + y² = 4: max(x, y) ≥ √2, never 0
  out.angle = I(I(4) * atan(I(detail::iminmax(x, y, false) / detail::iminmax(x, y, true))));
  return out;
}

}  // namespace orientcheck::accuracy
