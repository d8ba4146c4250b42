// orient/interpolate.hpp — interpolation between rotations: lerp, nlerp, slerp (the textbook
// acos form and a robust form), interpolation of rotation matrices, and keyframe sign alignment.
//
// Conventions (lib/README.md): Hamilton quaternions (w, x, y, z), active rotation, q1*q0 applies
// q0 first; Mat3 row-major acting on column vectors.
//
// Notation used throughout: p, q unit quaternions, t ∈ [0, 1] (t = 0 gives p, t = 1 gives q;
// other t extrapolate along the same curve), d = p·q the 4D dot product, α ∈ [0, π] the 4D angle
// between p and q (cos α = d). The 3D rotation taking p to q has angle 2α when d ≥ 0 and
// 2π − 2α (the same rotation the other way round, or equivalently 2(π − α) about −axis)
// when d < 0.
//
// The double cover (the seed's slide 49): q and −q are the same rotation, but interpolating
// from p toward q or toward −q gives different paths; the one with d < 0 takes "the long way
// round" (more than 180° of 3D rotation). Which one is wanted is the caller's decision, so every
// quaternion interpolation here takes an explicit Path argument, with no default:
//   Path::shortest  replaces q by shortest_path(p, q) (= q or −q with p·q' ≥ 0) first;
//   Path::as_given  interpolates toward q exactly as passed.
// For long keyframe sequences, align_keyframe_signs does the sign choice once, up front (the
// seed's slide 49: "preprocess to save time"), after which Path::as_given is the cheap choice.
#pragma once

#include <cstddef>
#include <span>

#include <orient/axis_angle.hpp>
#include <orient/checked.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/scalar.hpp>

namespace orient {

/// Which of q and −q an interpolation travels toward (see the header comment).
enum class Path {
  as_given,  ///< toward q exactly as passed (the long way round when p·q < 0)
  shortest,  ///< toward q or −q, whichever has a non-negative dot product with p
};

/// q or −q, whichever has dot(p, result) ≥ 0 (q itself when p·q = 0, or when p·q is NaN).
/// Both are the same rotation; the result is the one nearer to p on the 4D unit sphere.
template <class T>
inline Quat<T> shortest_path(const Quat<T>& p, const Quat<T>& q) {
  return dot(p, q) < T(0) ? -q : q;
}

namespace detail {
template <class T>
inline Quat<T> apply_path(const Quat<T>& p, const Quat<T>& q, Path path) {
  return path == Path::shortest ? shortest_path(p, q) : q;
}

/// x/|x| by one square root and one reciprocal, x·(1/√|x|²): the cheap normalization used by
/// nlerp and the fast slerp approximations (fast_slerp.hpp).
/// The fast path is taken when |x|² ∈ [½, 2]. Lower bound: a lerp of unit p, q with p·q ≥ 0
/// and weight t' ∈ [0, 1] has |x|² = 1 − 2t'(1−t')(1 − p·q) ≥ 1 − 2·¼·1 = ½, so every
/// shortest-path use stays on the fast path. Both bounds together guarantee that no component
/// exceeds √2, so |x|² neither overflows nor loses accuracy to underflow, and the result has a
/// relative error of a few ε. Outside the range (as_given near antipodes, non-unit input, a
/// weight far outside [0, 1]) it falls back to orient::normalized, which is scaled and
/// therefore accurate for any finite x; its defined results apply: x = 0 gives the identity,
/// a non-finite x gives a non-finite result.
template <class T>
inline Quat<T> fast_normalized(const Quat<T>& x) {
  const T n2 = norm2(x);
  if (!(n2 >= T(0.5) && n2 <= T(2))) return normalized(x);
  return x * T(T(1) / math::sqrt(n2));
}
}  // namespace detail

/// Linear interpolation (1 − t)·p + t·q' with q' = q or shortest_path(p, q).
/// Not a unit quaternion for 0 < t < 1 (the seed's slide 43: it "cuts across the sphere",
/// |lerp| = √(1 − 2t(1−t)(1 − d)) < 1) and, normalized, it "moves faster in the middle":
/// the angle covered per unit t is largest at t = ½. Kept raw: normalize (nlerp) or use slerp.
/// Exact at the endpoints: t = 0 gives p, t = 1 gives q' bit for bit.
template <class T>
inline Quat<T> lerp(const Quat<T>& p, const Quat<T>& q, const T& t, Path path) {
  const Quat<T> q2 = detail::apply_path(p, q, path);
  return T(T(1) - t) * p + t * q2;
}

/// Normalized lerp: lerp(p, q, t, path) / |lerp(p, q, t, path)|, a unit quaternion on the same
/// great circle as slerp but with non-constant angular velocity (faster in the middle).
/// Precondition: unit p and q. With Path::shortest and t ∈ [0, 1], |lerp| ≥ √2/2, so the cheap
/// normalization x·(1/√|x|²) is accurate to a few ε (see detail::fast_normalized).
/// With Path::as_given and p·q < 0, |lerp| can be arbitrarily small; the robust scaled
/// normalization is used there. Defined result for the one degenerate case, lerp = 0 (exactly
/// antipodal p = −q at t = ½, where every direction is equally far): the identity quaternion
/// (orient::normalized's defined result for zero). slerp instead defines a continuous path
/// through the antipode; use it when that matters.
/// Accuracy as an approximation of slerp (same great circle, wrong speed): the 3D rotation
/// angle is off by at most 0.142 rad, for 180° rotations at t ≈ 0.24 and 0.76 (measured,
/// fast_slerp_test.cpp); the error shrinks like the cube of the angle.
template <class T>
inline Quat<T> nlerp(const Quat<T>& p, const Quat<T>& q, const T& t, Path path) {
  return detail::fast_normalized(lerp(p, q, t, path));
}

/// Spherical linear interpolation, the textbook formula (the seed's slide 44):
///   α = acos(d),   slerp = [sin((1 − t)α)·p + sin(tα)·q'] / sin α,   d = p·q'.
/// d is clamped to [−1, 1] before acos (a rounded dot of unit quaternions can exceed 1 by an
/// ulp or two, and acos would return NaN).
/// Small-angle fallback: when 1 − d ≤ ε it returns the lerp weights (1 − t, t). Justification:
/// sin((1−t)α)/sin α = (1−t)·[1 + t(2−t)α²/6] + O(α⁴), so the slerp weights differ from the lerp
/// weights by at most max_t (1−t)t(2−t)·α²/6 = 0.385·α²/6 ≈ 0.064·α² (and symmetrically for the
/// other weight). With 1 − d = 1 − cos α ≈ α²/2, i.e. α² ≈ 2(1 − d), the difference is at most
/// 0.13·(1 − d) ≤ 0.13ε: below the rounding of the weights themselves when 1 − d ≤ ε,
/// i.e. α ≲ √(2ε). (The lerp of such close p, q has |lerp| ≥ 1 − (1 − d)/4 ≥ 1 − ε/4, unit to
/// rounding, so no normalization is needed either.)
/// Accuracy: above the threshold acos(d) itself is poor for small α (an error of ε in d moves α
/// by ε/sin α, i.e. by up to √(ε/2) just above the threshold), but the weights depend on α only
/// weakly there (|∂w/∂α| ≤ 0.36·sin α for α ∈ (0, π/2], both weights, all t ∈ [0, 1]), so the
/// error in α changes them by at most 0.36·sin α·(ε/sin α) < ε: on the short range (α ≤ π/2)
/// the result is as accurate as slerp's. Known weakness, kept on purpose (this is the form most
/// libraries use, and the property suite measures it): with Path::as_given near antipodes
/// (d → −1) the division by sin α ≈ π − α amplifies rounding without bound (the weight error
/// grows like ε/(π − α)²). Use slerp there.
/// Exact at the endpoints (t = 0 gives p, t = 1 gives q' bit for bit, sin α / sin α = 1).
template <class T>
inline Quat<T> slerp_textbook(const Quat<T>& p, const Quat<T>& q, const T& t, Path path) {
  const Quat<T> q2 = detail::apply_path(p, q, path);
  const T d = math::min(math::max(dot(p, q2), T(-1)), T(1));
  if (T(T(1) - d) <= eps<T>()) return T(T(1) - t) * p + t * q2;
  const T alpha = math::acos(d);
  const T s = math::sin(alpha);
  const T wp = T(math::sin(T(T(T(1) - t) * alpha)) / s);
  const T wq = T(math::sin(T(t * alpha)) / s);
  return wp * p + wq * q2;
}

namespace detail {
/// The quaternion i·p = (−x, w, −z, y): orthogonal to p (p·(i·p) = −wx + xw − yz + zy = 0; in
/// floating point the equal products cancel in pairs, exactly unless the compiler contracts
/// them into FMAs, and then to within ε²) and of the same norm as p, so unit for unit p.
template <class T>
inline Quat<T> fixed_orthogonal(const Quat<T>& p) {
  return {T(-p.x), p.w, T(-p.z), p.y};
}

/// slerp for α > π/2 (only reachable with Path::as_given and p·q' < 0), in the orthonormal
/// basis of the great circle: slerp(t) = cos(tα)·p + sin(tα)·u, u = unit (q' − d·p).
/// For t > ½ the same circle is evaluated from the q' end, cos((1−t)α)·q' + sin((1−t)α)·v with
/// v = sin α·p − cos α·u (the unit tangent at q' toward p), so that t = 1 gives q' exactly and
/// both halves lie on the one circle spanned by (p, u).
template <class T>
inline Quat<T> slerp_obtuse(const Quat<T>& p, const Quat<T>& q2, const T& alpha, const T& t) {
  const T d = dot(p, q2);
  const Quat<T> r = q2 - d * p;  // exact value has norm sin α, orthogonal to p
  Quat<T> u = fixed_orthogonal(p);
  if (detail::max_abs(r) != T(0)) {
    const Quat<T> u1 = normalized(r);
    // Second Gram–Schmidt pass ("twice is enough"): near the antipode r is a small difference
    // whose rounding error (a few ε absolute, mostly along p when q' = −p to rounding) is a large
    // relative error; projecting p out again restores orthogonality to a few ε.
    const Quat<T> u2 = u1 - dot(p, u1) * p;
    const T n = norm(u2);
    // If less than half of the unit u1 is orthogonal to p, r was rounding noise (its true
    // orthogonal part, of norm sin α, is below the few-ε rounding error of q' − d·p): the
    // plane of interpolation is not determined by the data, and the exact-antipode rule
    // below applies. Otherwise u2/n is the direction, accurate to about ε/sin α (the inherent
    // conditioning of the great circle through nearly antipodal points).
    if (n >= T(0.5)) u = u2 / n;
  }
  if (t <= T(0.5)) {
    const T a = T(t * alpha);
    return math::cos(a) * p + math::sin(a) * u;
  }
  const T a = T(T(T(1) - t) * alpha);
  const Quat<T> v = math::sin(alpha) * p - math::cos(alpha) * u;
  return math::cos(a) * q2 + math::sin(a) * v;
}
}  // namespace detail

/// Spherical linear interpolation, robust form: unit p, q give a unit quaternion on the great
/// circle from p to q' (q' = q or shortest_path(p, q)) at constant angular velocity:
/// the 4D angle from p to slerp(t) is t·α, so the 3D rotation angle from p is t times the
/// rotation angle from p to q'.
///   α = 2·atan2(|p − q'|, |p + q'|)   (|p ∓ q'| = 2 sin(α/2), 2 cos(α/2) for unit p, q')
/// This angle keeps full relative accuracy as α → 0 and as α → π, where acos(p·q') loses half
/// the digits (see slerp_textbook).
/// For α ≤ π/2 (always the case with Path::shortest):
///   slerp = w_p·p + w_q·q',  w_p = (1−t)·sinc((1−t)α)/sinc α,  w_q = t·sinc(tα)/sinc α,
/// which is sin((1−t)α)/sin α and sin(tα)/sin α with the factor α cancelled analytically.
/// sinc α ≥ sinc(π/2) = 2/π on this range, so there is no division by zero and no small-angle
/// branch: at α → 0 math::sinc switches to its series 1 − x²/6 (exact to rounding below ε^¼)
/// and the weights tend smoothly to the lerp weights (1 − t, t), reaching them exactly at α = 0.
/// That series *is* the small-angle fallback, with no threshold to tune and no accuracy gap.
/// For α > π/2 (only with Path::as_given, p·q < 0): the orthogonal-basis form
///   slerp = cos(tα)·p + sin(tα)·u,   u = normalized(q' − d·p),
/// whose sine and cosine never divide by sin α (which → 0 at the antipode).
/// Exact antipodes, q' = −p (to rounding; then u is undetermined): the result is defined as the
/// great circle from p toward the fixed orthogonal quaternion i·p = (−x, w, −z, y):
///   slerp = cos(tπ)·p + sin(tπ)·(i·p) = (cos tπ, sin tπ, 0, 0)·p,
/// i.e. p followed by a rotation of 2πt about the fixed x axis: unit for every t, continuous in
/// t, reaching −p = q at t = 1. (Any choice is arbitrary; this one is deterministic.)
/// Precondition: unit p and q (up to rounding). For non-unit input the result is the formula's
/// value, neither unit nor meaningful; slerp_checked rejects such input. NaN input or t gives a
/// NaN result.
/// Endpoints: t = 0 gives p and t = 1 gives q' bit for bit.
template <class T>
inline Quat<T> slerp(const Quat<T>& p, const Quat<T>& q, const T& t, Path path) {
  const Quat<T> q2 = detail::apply_path(p, q, path);
  const T alpha = T(T(2) * math::atan2(norm(p - q2), norm(p + q2)));
  if (alpha <= T(pi<T>() / T(2))) {
    const T s = T(T(1) - t);
    const T sa = math::sinc(alpha);
    const T wp = T(s * math::sinc(T(s * alpha)) / sa);
    const T wq = T(t * math::sinc(T(t * alpha)) / sa);
    return wp * p + wq * q2;
  }
  return detail::slerp_obtuse(p, q2, alpha, t);
}

/// slerp(p, q, t, path), or an error: non_finite if a component of p or q, or t, is NaN or
/// ±Inf; not_unit if p or q is not unit within unit_tolerance (this includes the zero
/// quaternion).
template <class T>
inline Checked<Quat<T>> slerp_checked(const Quat<T>& p, const Quat<T>& q, const T& t, Path path) {
  if (!isfinite(p) || !isfinite(q) || !math::isfinite(t)) return Error::non_finite;
  if (!is_unit(p) || !is_unit(q)) return Error::not_unit;
  return slerp(p, q, t, path);
}

/// Interpolation of rotation matrices by way of axis–angle (the seed's slide 15: "extract
/// axis–angle, interpolate, convert back"):
///   R(t) = R0·exp(t·log(R0ᵀ·R1)),  log(R0ᵀR1) = (axis, θ) = axis_angle_from_matrix(R0ᵀ·R1),
///   exp(t·(axis, θ)) = matrix_from_axis_angle(axis, t·θ).
/// R0ᵀR1 is the rotation from R0 to R1 expressed in R0's frame (R0·(R0ᵀR1) = R1), so R(0) = R0
/// and R(1) = R1 (to rounding). θ ∈ [0, π] (the principal logarithm), so this is the shortest
/// path: R(t) = matrix_from_quat(slerp(q0, q1, t, Path::shortest)) for the quaternions of R0
/// and R1. At θ = π exactly both directions are equally short and the canonical axis sign of
/// axis_angle_from_matrix picks one.
/// Precondition: R0 and R1 rotations (see is_rotation); otherwise the result follows the
/// defined results of axis_angle_from_matrix and is not meaningful.
template <class T>
inline Mat3<T> interpolate_matrices(const Mat3<T>& m0, const Mat3<T>& m1, const T& t) {
  const AxisAngle<T> rel = axis_angle_from_matrix(transpose(m0) * m1);
  return m0 * matrix_from_axis_angle(rel.axis, T(t * rel.angle));
}

/// Elementwise linear interpolation (1 − t)·M0 + t·M1 (the seed's slide 13). For two different
/// rotations this is NOT a rotation for 0 < t < 1: the basis vectors get shorter in the middle
/// (slide 14) and stop being orthogonal. Kept to demonstrate the failure; orthonormalized()
/// (mat3.hpp) repairs it into some rotation, interpolate_matrices gives the slerp one.
template <class T>
inline Mat3<T> lerp_matrices(const Mat3<T>& m0, const Mat3<T>& m1, const T& t) {
  return T(T(1) - t) * m0 + t * m1;
}

/// Keyframe preprocessing (the seed's slide 49): flips the sign of keys[i], for i = 1, 2, …
/// in order, whenever dot(keys[i−1], keys[i]) < 0 (keys[i−1] being the already-aligned
/// previous key), so that every pair of consecutive keys has a non-negative dot product.
/// Each key still represents the same rotation (q ≡ −q), and interpolating consecutive keys
/// with Path::as_given then takes the short way. keys[0] is never changed. Returns the number
/// of keys flipped. Call as align_keyframe_signs(std::span(vector_of_keys)).
template <class T>
inline std::size_t align_keyframe_signs(std::span<Quat<T>> keys) {
  std::size_t flipped = 0;
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (dot(keys[i - 1], keys[i]) < T(0)) {
      keys[i] = -keys[i];
      ++flipped;
    }
  }
  return flipped;
}

}  // namespace orient
