// orient/axis_angle.hpp — axis–angle and rotation-vector forms, to and from quaternions and
// matrices.
//
// Conventions (lib/README.md): radians; a positive angle turns counter-clockwise about the axis
// when the axis points at the viewer (right-hand rule), acting on column vectors.
// The unit quaternion of (r̂, θ) is (cos(θ/2), sin(θ/2)·r̂) (the seed's slide 31); a rotation
// vector is r̂·θ.
#pragma once

#include <orient/checked.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

namespace orient {

/// A rotation by `angle` radians about the unit vector `axis`.
/// Canonical form as returned by the conversions: angle ∈ [0, π], axis unit; for the identity
/// the axis is (1, 0, 0) and the angle 0; for angle π the axis is the one with canonical sign
/// (first nonzero component positive), so q and −q convert to the same AxisAngle.
template <class T>
struct AxisAngle {
  Vec3<T> axis{T(1), T(0), T(0)};
  T angle{0};
};

/// The unit quaternion (cos(θ/2), sin(θ/2)·axis/|axis|). The axis need not be unit: it is
/// normalized (robustly, for any finite nonzero length). Defined result for bad input: a zero
/// axis gives the identity (there is no axis to turn about; only θ = 0 would be meaningful);
/// a non-finite axis or angle gives NaN. quat_from_axis_angle_checked reports both.
template <class T>
inline Quat<T> quat_from_axis_angle(const Vec3<T>& axis, const T& angle) {
  const Vec3<T> u = normalized(axis);
  if (u == Vec3<T>{}) return Quat<T>::identity();
  const T h = T(angle / T(2));
  return Quat<T>::from_parts(math::cos(h), math::sin(h) * u);
}

template <class T>
inline Quat<T> quat_from_axis_angle(const AxisAngle<T>& aa) {
  return quat_from_axis_angle(aa.axis, aa.angle);
}

/// quat_from_axis_angle, or an error for a non-finite input or a zero axis.
template <class T>
inline Checked<Quat<T>> quat_from_axis_angle_checked(const Vec3<T>& axis, const T& angle) {
  if (!isfinite(axis) || !math::isfinite(angle)) return Error::non_finite;
  if (normalized(axis) == Vec3<T>{}) return Error::zero_norm;
  return quat_from_axis_angle(axis, angle);
}

/// The canonical axis–angle of the rotation q (any nonzero q; the scale cancels):
///   θ = 2·atan2(|v|, w) after choosing the sign with w ≥ 0,   axis = v/|v|.
/// atan2 of the two parts keeps full relative accuracy at θ → 0 (where acos(w) would lose half
/// the digits) and at θ → π (where asin(|v|) would). The axis is normalized(v), which divides
/// the scaled v/max|vᵢ| by its own norm: dividing v by the norm |v| itself would leave the axis
/// off unit length by up to the relative precision of |v|, which is far worse than ε when |v| is
/// subnormal (found by the property axis_angle.angle_in_range_and_sign_blind). q and −q give the
/// same result. Identity (|v| = 0) gives axis (1, 0, 0), angle 0. Defined result for bad input:
/// q = 0 gives the identity's axis–angle; non-finite q gives NaN.
template <class T>
inline AxisAngle<T> axis_angle_from_quat(const Quat<T>& q_in) {
  const Quat<T> q = canonical(q_in);
  const Vec3<T> v = q.vec();
  const T s = norm(v);
  if (!math::isfinite(s) || !math::isfinite(q.w)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {{nan, nan, nan}, nan};
  }
  if (s == T(0)) return {};
  return {normalized(v), T(T(2) * math::atan2(s, q.w))};
}

/// The rotation vector axis·angle of q, with angle ∈ [0, π] (the principal logarithm, ×2).
template <class T>
inline Vec3<T> rotation_vector_from_quat(const Quat<T>& q) {
  const AxisAngle<T> aa = axis_angle_from_quat(q);
  return aa.angle * aa.axis;
}

/// The unit quaternion of the rotation vector r (angle |r| about r/|r|):
///   q = (cos(|r|/2), ½·sinc(|r|/2)·r).
/// The sinc form has no division by |r|, so it is exact to rounding at |r| → 0 (including
/// subnormal r and r = 0, which gives the identity). Any |r| is accepted (angles beyond π wrap
/// naturally). Non-finite r gives NaN.
template <class T>
inline Quat<T> quat_from_rotation_vector(const Vec3<T>& r) {
  const T half = T(norm(r) / T(2));
  return Quat<T>::from_parts(math::cos(half), T(math::sinc(half) / T(2)) * r);
}

/// The rotation matrix of (axis, θ), Rodrigues' formula R = I + sinθ·K + (1 − cosθ)·K², with K
/// the cross-product matrix of the unit axis; (1 − cosθ) is evaluated as 2·sin²(θ/2), which has
/// no cancellation at small θ. Same defined results for bad input as quat_from_axis_angle.
template <class T>
inline Mat3<T> matrix_from_axis_angle(const Vec3<T>& axis, const T& angle) {
  const Vec3<T> u = normalized(axis);
  if (u == Vec3<T>{}) return Mat3<T>::identity();
  const T s = math::sin(angle);
  const T sh = math::sin(T(angle / T(2)));
  const T c1 = T(T(2) * sh * sh);  // 1 − cos θ
  const T x = u.x, y = u.y, z = u.z;
  return Mat3<T>::from_rows({T(T(1) - c1 * (y * y + z * z)), T(c1 * x * y - s * z), T(c1 * x * z + s * y)},
                            {T(c1 * x * y + s * z), T(T(1) - c1 * (x * x + z * z)), T(c1 * y * z - s * x)},
                            {T(c1 * x * z - s * y), T(c1 * y * z + s * x), T(T(1) - c1 * (x * x + y * y))});
}

template <class T>
inline Mat3<T> matrix_from_axis_angle(const AxisAngle<T>& aa) {
  return matrix_from_axis_angle(aa.axis, aa.angle);
}

/// The canonical axis–angle of a rotation matrix, by way of Shepperd's quaternion
/// (quat_from_matrix), which is accurate near 0 and near π where the textbook
/// θ = acos((trace − 1)/2) loses half its digits. Same defined results for non-rotations as
/// quat_from_matrix; axis_angle_from_matrix_checked rejects them.
template <class T>
inline AxisAngle<T> axis_angle_from_matrix(const Mat3<T>& a) {
  return axis_angle_from_quat(quat_from_matrix(a));
}

template <class T>
inline Checked<AxisAngle<T>> axis_angle_from_matrix_checked(const Mat3<T>& a) {
  const Checked<Mat3<T>> r = rotation_checked(a);
  if (!r) return r.error();
  return axis_angle_from_matrix(a);
}

/// The rotation matrix of the rotation vector r.
template <class T>
inline Mat3<T> matrix_from_rotation_vector(const Vec3<T>& r) {
  return matrix_from_quat(quat_from_rotation_vector(r));
}

/// The rotation vector (angle ∈ [0, π]) of a rotation matrix.
template <class T>
inline Vec3<T> rotation_vector_from_matrix(const Mat3<T>& a) {
  return rotation_vector_from_quat(quat_from_matrix(a));
}

}  // namespace orient
