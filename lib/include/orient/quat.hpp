// orient/quat.hpp — quaternions and the rotation of vectors by them.
//
// Conventions (stated once in lib/README.md, repeated here where they bite):
// - Storage and argument order is (w, x, y, z): the real part first.
// - Hamilton product: i² = j² = k² = ijk = −1, so ij = k (not the JPL convention, where ij = −k).
// - Active rotation of column vectors in a right-handed frame: the unit quaternion
//   (cos(θ/2), sin(θ/2)·r) rotates a vector counter-clockwise by θ about the unit axis r.
// - Composition: q1 * q0 applies q0 first, then q1 (the seed's slide 40:
//   q1·(q0·p·q0⁻¹)·q1⁻¹ = (q1·q0)·p·(q1·q0)⁻¹).
// - q and −q are the same rotation (the double cover); orient never treats them as different
//   rotations, but interpolation does see the sign (see interpolate.hpp).
#pragma once

#include <orient/checked.hpp>
#include <orient/scalar.hpp>
#include <orient/vec3.hpp>

namespace orient {

/// A quaternion w + x·i + y·j + z·k, stored (w, x, y, z). A rotation quaternion is a unit one.
template <class T>
struct Quat {
  T w{1}, x{}, y{}, z{};

  /// The identity rotation (1, 0, 0, 0).
  static Quat identity() { return {T(1), T(0), T(0), T(0)}; }

  /// The vector (imaginary) part (x, y, z).
  Vec3<T> vec() const { return {x, y, z}; }

  /// The quaternion (w, v).
  static Quat from_parts(const T& w, const Vec3<T>& v) { return {w, v.x, v.y, v.z}; }

  friend bool operator==(const Quat& a, const Quat& b) { return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(const Quat& a, const Quat& b) { return !(a == b); }

  friend Quat operator+(const Quat& a, const Quat& b) { return {T(a.w + b.w), T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)}; }
  friend Quat operator-(const Quat& a, const Quat& b) { return {T(a.w - b.w), T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)}; }
  /// −q: the same rotation as q (axis −r, angle 2π − θ), the other point of the double cover.
  friend Quat operator-(const Quat& a) { return {T(-a.w), T(-a.x), T(-a.y), T(-a.z)}; }
  friend Quat operator*(const T& s, const Quat& a) { return {T(s * a.w), T(s * a.x), T(s * a.y), T(s * a.z)}; }
  friend Quat operator*(const Quat& a, const T& s) { return s * a; }
  friend Quat operator/(const Quat& a, const T& s) { return {T(a.w / s), T(a.x / s), T(a.y / s), T(a.z / s)}; }

  /// Hamilton product a·b = (wa·wb − va·vb, wa·vb + wb·va + va × vb). As a rotation: b first,
  /// then a. Not commutative.
  friend Quat operator*(const Quat& a, const Quat& b) {
    return {T(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z),  //
            T(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y),  //
            T(a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x),  //
            T(a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w)};
  }
};

/// Four-dimensional dot product p·q = cos α where α is half the rotation angle between unit
/// p and q (the 3D rotation from p to q is 2α when p·q ≥ 0).
template <class T>
inline T dot(const Quat<T>& a, const Quat<T>& b) {
  return T(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
}

/// |q|² = q·q. May overflow or underflow for extreme components; norm() does not.
template <class T>
inline T norm2(const Quat<T>& q) {
  return dot(q, q);
}

namespace detail {
template <class T>
inline T max_abs(const Quat<T>& q) {
  return math::max_abs(math::max_abs(q.w, q.x), math::max_abs(q.y, q.z));  // NaN if any is NaN
}
}  // namespace detail

/// |q|, scaled by the largest component so that it is accurate for every finite q, from
/// subnormal to near-overflow components.
template <class T>
inline T norm(const Quat<T>& q) {
  const T m = detail::max_abs(q);
  if (m == T(0) || !math::isfinite(m)) return m;
  return T(m * math::sqrt(norm2(q / m)));
}

/// All four components finite.
template <class T>
inline bool isfinite(const Quat<T>& q) {
  return math::isfinite(q.w) && math::isfinite(q.x) && math::isfinite(q.y) && math::isfinite(q.z);
}

/// Conjugate q* = (w, −v). For a unit q this is the inverse rotation.
template <class T>
inline Quat<T> conjugate(const Quat<T>& q) {
  return {q.w, T(-q.x), T(-q.y), T(-q.z)};
}

/// q / |q|, robust for every finite nonzero q (scaled first, so |q| may span the whole range of
/// T). Defined result for bad input: the zero quaternion gives the identity; a non-finite input
/// gives a non-finite output (NaN in, NaN out). normalized_checked reports both as errors.
template <class T>
inline Quat<T> normalized(const Quat<T>& q) {
  const T m = detail::max_abs(q);
  if (m == T(0)) return Quat<T>::identity();
  const Quat<T> s = q / m;
  return s / math::sqrt(norm2(s));
}

/// The inverse q⁻¹ = q* / |q|², for any nonzero q (not only unit ones). Computed as
/// (q*/m) / (|q/m|²·m) with m the largest component, so it neither overflows nor underflows
/// where the true inverse is representable. Defined result for q = 0: the zero quaternion has
/// no inverse; returns all-NaN (use inverse_checked for an error instead).
template <class T>
inline Quat<T> inverse(const Quat<T>& q) {
  const T m = detail::max_abs(q);
  if (m == T(0)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  const Quat<T> s = conjugate(q) / m;  // |s| in [1, 2]
  return s / T(norm2(s) * m);
}

/// Largest |‖q‖² − 1| accepted as "unit" by the checked functions: 128·ε. A quaternion
/// normalized in T has |‖q‖² − 1| ≤ about 4ε, and each product of unit quaternions adds at most
/// about 8ε, so this admits the result of a dozen or so compositions and of data written with
/// a few decimal digits less than T holds, while anything visibly not a rotation is rejected.
template <class T>
inline T unit_tolerance() {
  return T(128) * eps<T>();
}

/// True if q is finite and |‖q‖² − 1| ≤ unit_tolerance<T>().
template <class T>
inline bool is_unit(const Quat<T>& q) {
  return isfinite(q) && math::abs(T(norm2(q) - T(1))) <= unit_tolerance<T>();
}

/// normalized(q), or an error for a zero or non-finite q.
template <class T>
inline Checked<Quat<T>> normalized_checked(const Quat<T>& q) {
  if (!isfinite(q)) return Error::non_finite;
  if (detail::max_abs(q) == T(0)) return Error::zero_norm;
  return normalized(q);
}

/// inverse(q), or an error for a zero or non-finite q.
template <class T>
inline Checked<Quat<T>> inverse_checked(const Quat<T>& q) {
  if (!isfinite(q)) return Error::non_finite;
  if (detail::max_abs(q) == T(0)) return Error::zero_norm;
  return inverse(q);
}

/// Rotate p by q with the sandwich product q·(0, p)·q⁻¹ (the seed's slide 38).
/// Valid for any finite nonzero q: the result is the rotation of p by normalized(q), because the
/// scale of q cancels between q and q⁻¹. q is first divided by its largest component (the
/// division's rounding cancels too), so neither q·(0, p) nor q⁻¹ can overflow or lose bits to
/// underflow for extreme |q|. For q = 0 the result is NaN (q⁻¹ is undefined).
template <class T>
inline Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
  const Quat<T> s = q / detail::max_abs(q);
  const Quat<T> r = s * Quat<T>{T(0), p.x, p.y, p.z} * inverse(s);
  return r.vec();
}

/// Rotate p by the unit quaternion q with the optimized closed form
///   p' = p + 2w·(v × p) + 2·v × (v × p),    q = (w, v)
/// (algebraically q·p·q* for |q| = 1; 15 multiplications instead of the 32 of two products).
/// Precondition, as the seed's slide 50 warns: q is unit. For a non-unit q this is not a
/// rotation (it is not even length-preserving); use rotate_sandwich or rotate_checked.
template <class T>
inline Vec3<T> rotate(const Quat<T>& unit_q, const Vec3<T>& p) {
  const Vec3<T> v = unit_q.vec();
  const Vec3<T> t = T(2) * cross(v, p);
  return p + unit_q.w * t + cross(v, t);
}

/// rotate(q, p), or an error if q is not unit (beyond unit_tolerance) or an input is not finite.
template <class T>
inline Checked<Vec3<T>> rotate_checked(const Quat<T>& unit_q, const Vec3<T>& p) {
  if (!isfinite(unit_q) || !isfinite(p)) return Error::non_finite;
  if (!is_unit(unit_q)) return Error::not_unit;
  return rotate(unit_q, p);
}

/// The rotation angle of q, in [0, π]: 2·atan2(|v|, |w|). Accurate at 0 and at π (no acos);
/// q and −q give the same angle. Any nonzero q (the scale cancels).
template <class T>
inline T rotation_angle(const Quat<T>& q) {
  return T(T(2) * math::atan2(norm(q.vec()), math::abs(q.w)));
}

/// The angle of the rotation that takes unit a to unit b (the angle of a⁻¹·b), in [0, π]:
///   4·atan2(|a − b'|, |a + b'|),   b' = b or −b, whichever is nearer to a.
/// (|a ∓ b'| = 2·sin(α/2), 2·cos(α/2) with α the 4D angle between a and b', which is half the
/// rotation angle.)
/// This is the distance between a and b as rotations (so angle_between(q, −q) = 0), accurate
/// for nearly equal a and b, where 2·acos(|a·b|) would lose half the digits.
template <class T>
inline T angle_between(const Quat<T>& a, const Quat<T>& b) {
  const Quat<T> bb = dot(a, b) < T(0) ? -b : b;
  return T(T(4) * math::atan2(norm(a - bb), norm(a + bb)));
}

/// q with its sign chosen so that w ≥ 0 (when w = 0, the first nonzero of x, y, z positive):
/// a canonical representative of the rotation, used where a unique quaternion is wanted.
template <class T>
inline Quat<T> canonical(const Quat<T>& q) {
  const T* c[4] = {&q.w, &q.x, &q.y, &q.z};
  for (const T* v : c) {
    if (*v > T(0)) return q;
    if (*v < T(0)) return -q;
  }
  return q;
}

}  // namespace orient
