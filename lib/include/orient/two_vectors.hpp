// orient/two_vectors.hpp — the rotation that takes one direction onto another.
//
// Conventions (lib/README.md): active rotation, unit quaternions (w, x, y, z).
#pragma once

#include <orient/checked.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

namespace orient {

/// The minimal rotation (axis ⟂ both, angle = the angle between them) taking the direction of
/// v1 onto the direction of v2, by the half-way method of the seed's slide 34 (Melax, Game
/// Programming Gems 1): with a, b the normalized inputs and h the unit half-way direction,
///   q = (a·h, a × h)   [= (cos(θ/2), sin(θ/2)·axis) = Melax's (s/2, (a × b)/s), s = √(2(1 + a·b))]
/// No acos, and stable near parallel (h ≈ a).
///
/// Near antiparallel, the textbook h = normalize(a + b) is not enough: a and b are unit only to
/// rounding, and a length mismatch |a| − |b| ~ ε tilts a + b (itself of size ~ the small angle
/// φ = π − θ) towards a by ε/φ, so q would map a off b by ~ε/φ (seen: 5e-5 in double for
/// φ = 1e-12). The exact bisector of the directions is orthogonal to a − b, so for θ > 90°
/// (|a − b| > |a + b|) the component of a + b along d = a − b is projected out, twice (a second
/// pass removes what the first leaves, "twice is enough"). Then q maps a onto b to a few ε for
/// every pair, and its axis is orthogonal to a to a few ε; the axis direction within the plane
/// ⟂ a is still ill-conditioned (~ε/φ), as it is for the problem itself.
/// Exactly antiparallel (nothing of a + b is left beyond 8ε of its size): the defined result is
/// 180° about any_orthogonal(a), a fixed axis orthogonal to v1.
/// Defined result for bad input: a zero v1 or v2 gives the identity; non-finite input gives NaN.
/// rotation_between_checked reports both.
template <class T>
inline Quat<T> rotation_between(const Vec3<T>& v1, const Vec3<T>& v2) {
  if (!isfinite(v1) || !isfinite(v2)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  const Vec3<T> a = normalized(v1), b = normalized(v2);
  if (a == Vec3<T>{} || b == Vec3<T>{}) return Quat<T>::identity();
  Vec3<T> s = a + b;
  const Vec3<T> d = a - b;
  const T dd = norm2(d);
  if (dd > norm2(s)) {  // θ > 90°: remove the length-mismatch component along a − b
    const T s_size = norm(s);
    s = s - T(dot(s, d) / dd) * d;
    s = s - T(dot(s, d) / dd) * d;
    if (norm(s) <= T(8) * eps<T>() * s_size) return Quat<T>::from_parts(T(0), any_orthogonal(a));
  }
  const Vec3<T> h = normalized(s);
  if (h == Vec3<T>{}) return Quat<T>::from_parts(T(0), any_orthogonal(a));
  return normalized(Quat<T>::from_parts(dot(a, h), cross(a, h)));
}

/// rotation_between(v1, v2), or an error for a non-finite or zero input vector.
template <class T>
inline Checked<Quat<T>> rotation_between_checked(const Vec3<T>& v1, const Vec3<T>& v2) {
  if (!isfinite(v1) || !isfinite(v2)) return Error::non_finite;
  if (normalized(v1) == Vec3<T>{} || normalized(v2) == Vec3<T>{}) return Error::zero_norm;
  return rotation_between(v1, v2);
}

}  // namespace orient
