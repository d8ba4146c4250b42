// orient/vec3.hpp — 3D vectors.
//
// Convention (lib/README.md): right-handed axes; a vector is a column vector, rotated by
// left-multiplication (v' = R·v).
#pragma once

#include <orient/scalar.hpp>

namespace orient {

/// A 3D vector (x, y, z) in a right-handed frame.
template <class T>
struct Vec3 {
  T x{}, y{}, z{};

  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)}; }
  friend Vec3 operator-(const Vec3& a) { return {T(-a.x), T(-a.y), T(-a.z)}; }
  friend Vec3 operator*(const T& s, const Vec3& a) { return {T(s * a.x), T(s * a.y), T(s * a.z)}; }
  friend Vec3 operator*(const Vec3& a, const T& s) { return s * a; }
  friend Vec3 operator/(const Vec3& a, const T& s) { return {T(a.x / s), T(a.y / s), T(a.z / s)}; }
  friend bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend bool operator!=(const Vec3& a, const Vec3& b) { return !(a == b); }

  const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

/// a · b
template <class T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return T(a.x * b.x + a.y * b.y + a.z * b.z);
}

/// a × b (right-handed: x × y = z).
template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {T(a.y * b.z - a.z * b.y), T(a.z * b.x - a.x * b.z), T(a.x * b.y - a.y * b.x)};
}

/// |a|² (may overflow or underflow for extreme components; see norm()).
template <class T>
inline T norm2(const Vec3<T>& a) {
  return dot(a, a);
}

/// |a|, computed with scaling by the largest component so that it neither overflows nor
/// underflows for any finite input (a vector of subnormals has a nonzero norm).
namespace detail {
/// max(|x|, |y|, |z|), NaN if any component is NaN.
template <class T>
inline T max_abs(const Vec3<T>& a) {
  return math::max_abs(math::max_abs(a.x, a.y), a.z);
}
}  // namespace detail

template <class T>
inline T norm(const Vec3<T>& a) {
  const T m = detail::max_abs(a);
  if (m == T(0) || !math::isfinite(m)) return m;  // 0, or Inf/NaN propagated
  const Vec3<T> s = a / m;
  return T(m * math::sqrt(norm2(s)));
}

/// a / |a|. Defined result for the zero vector: the zero vector (there is no direction to
/// keep); a non-finite input gives a non-finite output. Use normalized_checked to get an error.
template <class T>
inline Vec3<T> normalized(const Vec3<T>& a) {
  const T m = detail::max_abs(a);
  if (m == T(0)) return a;
  const Vec3<T> s = a / m;  // exact scaling up to rounding; components now in [−1, 1]
  return s / math::sqrt(norm2(s));
}

/// All three components finite.
template <class T>
inline bool isfinite(const Vec3<T>& a) {
  return math::isfinite(a.x) && math::isfinite(a.y) && math::isfinite(a.z);
}

/// A unit vector orthogonal to the unit vector a: the cross product of a with the coordinate
/// axis least aligned with it. Deterministic, so results that depend on it are reproducible.
template <class T>
inline Vec3<T> any_orthogonal(const Vec3<T>& a) {
  const T ax = math::abs(a.x), ay = math::abs(a.y), az = math::abs(a.z);
  Vec3<T> axis{T(0), T(0), T(0)};
  if (ax <= ay && ax <= az)
    axis.x = T(1);
  else if (ay <= az)
    axis.y = T(1);
  else
    axis.z = T(1);
  return normalized(cross(a, axis));
}

}  // namespace orient
