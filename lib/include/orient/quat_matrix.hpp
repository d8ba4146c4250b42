// orient/quat_matrix.hpp — conversion between rotation quaternions and rotation matrices.
//
// Conventions (lib/README.md): (w, x, y, z), Hamilton, active rotation of column vectors, so
// matrix_from_quat(q)·v = rotate(q, v), and matrix_from_quat(q1·q0) = matrix(q1)·matrix(q0).
#pragma once

#include <orient/checked.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>

namespace orient {

/// The rotation matrix of q (the seed's slide 51), for unit q:
///   [1−2(y²+z²)  2(xy−wz)    2(xz+wy)  ]
///   [2(xy+wz)    1−2(x²+z²)  2(yz−wx)  ]
///   [2(xz−wy)    2(yz+wx)    1−2(x²+y²)]
/// Written with s = 2/|q|² in place of 2, so any nonzero q gives the rotation of normalized(q)
/// (the homogeneous form costs one division and removes the unit-norm precondition). A q
/// whose norm² is outside [1/2, 2] is normalized first so s·x² can neither overflow nor
/// underflow. Defined result for bad input: q = 0 or non-finite q gives a matrix of NaN.
template <class T>
inline Mat3<T> matrix_from_quat(const Quat<T>& q_in) {
  Quat<T> q = q_in;
  T n2 = norm2(q);
  if (!(n2 >= T(0.5) && n2 <= T(2))) {
    if (!isfinite(q) || detail::max_abs(q) == T(0)) {
      const T nan = std::numeric_limits<T>::quiet_NaN();
      return Mat3<T>::from_rows({nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan});
    }
    q = normalized(q);
    n2 = norm2(q);
  }
  const T s = T(2) / n2;
  const T xx = T(s * q.x * q.x), yy = T(s * q.y * q.y), zz = T(s * q.z * q.z);
  const T xy = T(s * q.x * q.y), xz = T(s * q.x * q.z), yz = T(s * q.y * q.z);
  const T wx = T(s * q.w * q.x), wy = T(s * q.w * q.y), wz = T(s * q.w * q.z);
  return Mat3<T>::from_rows({T(T(1) - (yy + zz)), T(xy - wz), T(xz + wy)},  //
                            {T(xy + wz), T(T(1) - (xx + zz)), T(yz - wx)},  //
                            {T(xz - wy), T(yz + wx), T(T(1) - (xx + yy))});
}

/// The unit quaternion of a rotation matrix, by Shepperd's method: branch on the largest of
/// trace, m00, m11, m22, so the square root is always taken of a number ≥ 1 (for a rotation,
/// 1 + max(trace, 2mᵢᵢ − trace) ≥ 1) and the division never amplifies error. The naive
/// trace-only formula loses all precision near 180° rotations, where 1 + trace → 0.
/// The sign of the result is not canonical (use canonical() for w ≥ 0).
/// Defined result for input that is not a rotation: the formula's quaternion, normalized (for a
/// slightly non-orthogonal matrix, a rotation close to it, but not the nearest one: use
/// nearest_rotation for that). Non-finite input gives NaN. quat_from_matrix_checked rejects
/// non-finite, non-orthogonal and reflecting matrices instead.
template <class T>
inline Quat<T> quat_from_matrix(const Mat3<T>& a) {
  const T m00 = a(0, 0), m11 = a(1, 1), m22 = a(2, 2);
  const T trace = T(m00 + m11 + m22);
  Quat<T> q;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const T r = math::sqrt(T(T(1) + trace));
    const T s = T(T(0.5) / r);
    q = {T(T(0.5) * r), T((a(2, 1) - a(1, 2)) * s), T((a(0, 2) - a(2, 0)) * s), T((a(1, 0) - a(0, 1)) * s)};
  } else if (m00 >= m11 && m00 >= m22) {
    const T r = math::sqrt(T(T(1) + m00 - m11 - m22));
    const T s = T(T(0.5) / r);
    q = {T((a(2, 1) - a(1, 2)) * s), T(T(0.5) * r), T((a(0, 1) + a(1, 0)) * s), T((a(0, 2) + a(2, 0)) * s)};
  } else if (m11 >= m22) {
    const T r = math::sqrt(T(T(1) - m00 + m11 - m22));
    const T s = T(T(0.5) / r);
    q = {T((a(0, 2) - a(2, 0)) * s), T((a(0, 1) + a(1, 0)) * s), T(T(0.5) * r), T((a(1, 2) + a(2, 1)) * s)};
  } else {
    const T r = math::sqrt(T(T(1) - m00 - m11 + m22));
    const T s = T(T(0.5) / r);
    q = {T((a(1, 0) - a(0, 1)) * s), T((a(0, 2) + a(2, 0)) * s), T((a(1, 2) + a(2, 1)) * s), T(T(0.5) * r)};
  }
  // For an exact rotation |q| = 1 already; normalizing costs little and makes the result unit
  // for rounded or slightly non-orthogonal input. A matrix whose largest-term radicand is ≤ 0
  // (far from any rotation) gives NaN here, which propagates.
  return normalized(q);
}

/// quat_from_matrix(a), or an error for a non-finite, non-orthonormal or reflecting matrix.
template <class T>
inline Checked<Quat<T>> quat_from_matrix_checked(const Mat3<T>& a) {
  const Checked<Mat3<T>> r = rotation_checked(a);
  if (!r) return r.error();
  return quat_from_matrix(a);
}

}  // namespace orient
