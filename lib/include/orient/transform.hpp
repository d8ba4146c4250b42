// orient/transform.hpp — rigid transforms with uniform scale: translation, rotation, scale.
//
// The seed's slides 52–53: store a transform as a translation vector t, a rotation quaternion r
// and a uniform scale s; a point p maps to  p' = s·(r p r⁻¹) + t  (scale and rotate, then
// translate). Conventions (lib/README.md): compose(a, b) applies b first, like a·b for
// quaternions and matrices.
#pragma once

#include <array>

#include <orient/checked.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

namespace orient {

/// p ↦ scale·rotate(rotation, p) + translation. Invariant: rotation is a unit quaternion.
template <class T>
struct Transform {
  Vec3<T> translation{T(0), T(0), T(0)};
  Quat<T> rotation = Quat<T>::identity();
  T scale{1};

  static Transform identity() { return Transform{}; }
};

/// The transformed point s·(r p r⁻¹) + t. A point, not a direction: the translation applies.
template <class T>
inline Vec3<T> apply(const Transform<T>& a, const Vec3<T>& p) {
  return a.scale * rotate(a.rotation, p) + a.translation;
}

/// a ∘ b: first b, then a. The tricky part the seed warns of (slide 53): a's rotation and scale
/// act on b's translation:
///   s = sa·sb,   r = ra·rb,   t = sa·(ra tb ra⁻¹) + ta.
/// The rotation is renormalized, so a long chain of compositions keeps a unit quaternion
/// (the seed's slide 29: normalizing "avoids f.p. drift").
template <class T>
inline Transform<T> compose(const Transform<T>& a, const Transform<T>& b) {
  return {apply(a, b.translation), normalized(a.rotation * b.rotation), T(a.scale * b.scale)};
}

/// The inverse transform: s' = 1/s, r' = r⁻¹ (= r* for unit r), t' = −s'·(r' t r'⁻¹), so that
/// compose(inverse(a), a) = compose(a, inverse(a)) = identity. Defined result for bad input:
/// scale 0 has no inverse and gives Inf/NaN components; inverse_checked reports it.
template <class T>
inline Transform<T> inverse(const Transform<T>& a) {
  const Quat<T> r = conjugate(a.rotation);
  const T s = T(T(1) / a.scale);
  return {T(-s) * rotate(r, a.translation), r, s};
}

/// inverse(a), or an error: non_finite, zero_norm for scale 0, not_unit for a non-unit rotation.
template <class T>
inline Checked<Transform<T>> inverse_checked(const Transform<T>& a) {
  if (!isfinite(a.translation) || !isfinite(a.rotation) || !math::isfinite(a.scale)) return Error::non_finite;
  if (a.scale == T(0)) return Error::zero_norm;
  if (!is_unit(a.rotation)) return Error::not_unit;
  return inverse(a);
}

/// The 4×4 homogeneous matrix [s·R  t; 0 0 0 1], row-major, acting on column vectors (x, y, z, 1).
template <class T>
inline std::array<std::array<T, 4>, 4> to_matrix4(const Transform<T>& a) {
  const Vec3<T> c0 = a.scale * rotate(a.rotation, Vec3<T>{T(1), T(0), T(0)});
  const Vec3<T> c1 = a.scale * rotate(a.rotation, Vec3<T>{T(0), T(1), T(0)});
  const Vec3<T> c2 = a.scale * rotate(a.rotation, Vec3<T>{T(0), T(0), T(1)});
  return {{{c0.x, c1.x, c2.x, a.translation.x},
           {c0.y, c1.y, c2.y, a.translation.y},
           {c0.z, c1.z, c2.z, a.translation.z},
           {T(0), T(0), T(0), T(1)}}};
}

}  // namespace orient
