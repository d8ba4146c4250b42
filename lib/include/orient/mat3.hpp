// orient/mat3.hpp — 3×3 matrices, and the repair of matrices that should be rotations.
//
// Conventions (lib/README.md): row-major storage m(r, c); matrices act on column vectors,
// v' = M·v, so the columns of a rotation matrix are the images of the x, y and z axes, and
// M1·M0 applies M0 first (the same order as quaternions: matrix(q1·q0) = matrix(q1)·matrix(q0)).
#pragma once

#include <array>

#include <orient/checked.hpp>
#include <orient/scalar.hpp>
#include <orient/vec3.hpp>

namespace orient {

/// A 3×3 matrix, row-major: m(r, c) is row r, column c.
template <class T>
struct Mat3 {
  std::array<std::array<T, 3>, 3> m{{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}}};

  static Mat3 identity() { return Mat3{}; }
  static Mat3 zero() { return from_rows({T(0), T(0), T(0)}, {T(0), T(0), T(0)}, {T(0), T(0), T(0)}); }
  static Mat3 from_rows(const Vec3<T>& r0, const Vec3<T>& r1, const Vec3<T>& r2) {
    Mat3 a;
    a.m = {{{r0.x, r0.y, r0.z}, {r1.x, r1.y, r1.z}, {r2.x, r2.y, r2.z}}};
    return a;
  }
  static Mat3 from_columns(const Vec3<T>& c0, const Vec3<T>& c1, const Vec3<T>& c2) {
    Mat3 a;
    a.m = {{{c0.x, c1.x, c2.x}, {c0.y, c1.y, c2.y}, {c0.z, c1.z, c2.z}}};
    return a;
  }

  const T& operator()(int r, int c) const { return m[r][c]; }
  T& operator()(int r, int c) { return m[r][c]; }
  Vec3<T> row(int r) const { return {m[r][0], m[r][1], m[r][2]}; }
  Vec3<T> column(int c) const { return {m[0][c], m[1][c], m[2][c]}; }

  friend bool operator==(const Mat3& a, const Mat3& b) { return a.m == b.m; }
  friend bool operator!=(const Mat3& a, const Mat3& b) { return !(a == b); }

  friend Mat3 operator+(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = T(a.m[i][j] + b.m[i][j]);
    return r;
  }
  friend Mat3 operator-(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = T(a.m[i][j] - b.m[i][j]);
    return r;
  }
  friend Mat3 operator*(const T& s, const Mat3& a) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = T(s * a.m[i][j]);
    return r;
  }
  /// Matrix product a·b: as transforms, b first, then a.
  friend Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = T(a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j]);
    return r;
  }
  /// M·v (v a column vector).
  friend Vec3<T> operator*(const Mat3& a, const Vec3<T>& v) { return {dot(a.row(0), v), dot(a.row(1), v), dot(a.row(2), v)}; }
};

/// M·v, the same as the operator; named for symmetry with rotate(q, v).
template <class T>
inline Vec3<T> apply(const Mat3<T>& a, const Vec3<T>& v) {
  return a * v;
}

/// Mᵀ. For a rotation matrix this is the inverse rotation.
template <class T>
inline Mat3<T> transpose(const Mat3<T>& a) {
  return Mat3<T>::from_columns(a.row(0), a.row(1), a.row(2));
}

/// det M (the triple product of the columns: +1 for a rotation, −1 for a reflection).
template <class T>
inline T determinant(const Mat3<T>& a) {
  return dot(a.column(0), cross(a.column(1), a.column(2)));
}

/// All nine entries finite.
template <class T>
inline bool isfinite(const Mat3<T>& a) {
  for (const auto& r : a.m)
    for (const T& v : r)
      if (!math::isfinite(v)) return false;
  return true;
}

/// max |(MᵀM − I)ᵢⱼ|: 0 for an orthonormal matrix.
template <class T>
inline T orthogonality_error(const Mat3<T>& a) {
  const Mat3<T> e = transpose(a) * a - Mat3<T>::identity();
  T worst(0);
  for (const auto& r : e.m)
    for (const T& v : r) worst = math::max(worst, math::abs(v));
  return worst;
}

/// Largest orthogonality_error (and |det − 1|) accepted as "a rotation" by the checked
/// functions: 128·ε. A matrix built from a unit quaternion in T has entry errors of a few ε, so
/// MᵀM − I is within about 10ε; the margin admits a dozen products of such matrices and data
/// written with a few digits less than T holds. The same reasoning as unit_tolerance.
template <class T>
inline T orthogonality_tolerance() {
  return T(128) * eps<T>();
}

/// True if M is finite, orthonormal within orthogonality_tolerance and has det ≈ +1.
template <class T>
inline bool is_rotation(const Mat3<T>& a) {
  return isfinite(a) && orthogonality_error(a) <= orthogonality_tolerance<T>() &&
         math::abs(T(determinant(a) - T(1))) <= orthogonality_tolerance<T>();
}

/// Why M is not a rotation, or nothing if it is one (non_finite, not_orthogonal, reflection).
template <class T>
inline Checked<Mat3<T>> rotation_checked(const Mat3<T>& a) {
  if (!isfinite(a)) return Error::non_finite;
  if (orthogonality_error(a) > orthogonality_tolerance<T>()) return Error::not_orthogonal;
  if (determinant(a) < T(0)) return Error::reflection;
  if (math::abs(T(determinant(a) - T(1))) > orthogonality_tolerance<T>()) return Error::not_orthogonal;
  return a;
}

/// Gram–Schmidt orthonormalization, the seed's repair for interpolated matrices (slide 13):
///   c0 = normalize(col0),  c1 = normalize(col1 − (c0·col1)·c0),  c2 = c0 × c1.
/// Column 2 is the cross product, so the result is always a rotation (det +1), also for a
/// reflecting input; the result depends on the column order (column 0 keeps its direction).
/// nearest_rotation (nearest_rotation.hpp) is the order-independent alternative.
/// Defined result for degenerate input: a zero column 0 is replaced by the x axis, a column 1
/// parallel to column 0 (to within 8ε, or zero) by a fixed orthogonal direction (any_orthogonal). A non-finite
/// input gives a non-finite output; orthonormalized_checked reports it, and the degeneracies.
namespace detail {
/// Column 1 of `a` minus its projection on the unit c0, or zero when what is left is rounding
/// noise: at most 8ε of |col1| (the projection of a parallel column leaves a residual of a few ε
/// of its length, whose direction is meaningless).
template <class T>
inline Vec3<T> gram_schmidt_residual(const Mat3<T>& a, const Vec3<T>& c0) {
  const Vec3<T> col1 = a.column(1);
  const Vec3<T> r = col1 - dot(c0, col1) * c0;
  if (norm(r) <= T(8) * eps<T>() * norm(col1)) return Vec3<T>{};
  return r;
}
}  // namespace detail

template <class T>
inline Mat3<T> orthonormalized(const Mat3<T>& a) {
  // Column 2 is never read (it is replaced by c0 × c1), so a NaN or Inf there would otherwise
  // vanish into a finite rotation: propagate it as documented.
  if (!isfinite(a)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return Mat3<T>::from_rows({nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan});
  }
  Vec3<T> c0 = normalized(a.column(0));
  if (c0 == Vec3<T>{}) c0 = {T(1), T(0), T(0)};
  Vec3<T> c1 = normalized(detail::gram_schmidt_residual(a, c0));
  if (c1 == Vec3<T>{}) c1 = any_orthogonal(c0);
  // One re-orthogonalization pass: when col1 is nearly parallel to c0 the first projection
  // leaves a residual component along c0 of relative size ε/sin∠(col0, col1); a second
  // projection removes it ("twice is enough", Kahan/Parlett).
  c1 = normalized(c1 - dot(c0, c1) * c0);
  return Mat3<T>::from_columns(c0, c1, cross(c0, c1));
}

/// orthonormalized(a), or an error: non_finite, or singular when column 0 is zero or column 1
/// has no component orthogonal to it.
template <class T>
inline Checked<Mat3<T>> orthonormalized_checked(const Mat3<T>& a) {
  if (!isfinite(a)) return Error::non_finite;
  const Vec3<T> c0 = normalized(a.column(0));
  if (c0 == Vec3<T>{}) return Error::singular;
  if (detail::gram_schmidt_residual(a, c0) == Vec3<T>{}) return Error::singular;
  return orthonormalized(a);
}

}  // namespace orient
