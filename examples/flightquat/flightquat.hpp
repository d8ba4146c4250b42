// flightquat.hpp — a small float quaternion library in the style of flight and spacecraft code,
// written as the second example of checking YOUR library with orientcheck (examples/README.md).
// It is not part of orientcheck. Unlike tinyquat, its conventions are NOT orient's: its adapter
// (flightquat_backend.hpp) maps them, and declares the ones that are behaviour, not notation.
//
// CONVENTIONS (each one numbered; the adapter quotes these lines)
// C1 storage: a quat is stored (x, y, z, w): the vector part first, the scalar part w last.
// C2 the constructor takes (x, y, z, w), in the storage order; quat::identity() is (0, 0, 0, 1).
// C3 rotations are active and right-handed, in radians: rotate(q, v) turns the vector v, the frame stays.
// C4 the rotation by angle a about the unit axis n is the quat (sin(a/2) n, cos(a/2)).
// C5 product order: a * b applies a FIRST, then b (read left to right, one move after another).
// C6 that is the JPL product (i*j = -k): (a*b).v = a.w b.v + b.w a.v - a.v x b.v, (a*b).w = a.w b.w - a.v.b.v.
// C7 mat3 is column-major: m[3*c + r] holds row r, column c; a matrix acts on column vectors, v' = M v.
// C8 mat3 * mat3 also applies the LEFT operand first, so to_matrix(p * q) == to_matrix(p) * to_matrix(q).
// C9 Euler angles are yaw-pitch-roll about z, then the new y', then the newer x'' (aerospace, intrinsic).
// C10 argument order: from_euler(roll, pitch, yaw) and euler{roll, pitch, yaw}, although yaw turns first.
// C11 to_euler ranges: yaw (heading) in [0, 2pi), pitch in [-pi/2, pi/2], roll in (-pi, pi].
// C12 at gimbal lock (pitch = +-pi/2) there is no lock flag; yaw and roll share the turn, the rotation is exact.
// C13 to_axis_angle returns the angle in [0, 2pi): 2 atan2(|v|, w), so q and -q give t and 2pi - t.
// C14 inverse(q) is the conjugate: correct for unit quaternions only (no division by |q|^2).
// C15 slerp(t, from, to) takes t FIRST and interpolates along the shorter arc.
#pragma once

#include <cmath>

namespace flightquat {

inline constexpr float pi = 3.14159265358979f;
inline constexpr float two_pi = 6.28318530717959f;

struct vec3 {
  float x, y, z;
};
inline vec3 cross(vec3 a, vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct quat {
  float x, y, z, w;  // C1: vector part first
  static quat identity() { return {0, 0, 0, 1}; }
};

/// C5, C6: a first, then b. The JPL product of (a, b) is the Hamilton product of (b, a).
inline quat operator*(quat a, quat b) {
  return {a.w * b.x + b.w * a.x - (a.y * b.z - a.z * b.y), a.w * b.y + b.w * a.y - (a.z * b.x - a.x * b.z),
          a.w * b.z + b.w * a.z - (a.x * b.y - a.y * b.x), a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
inline quat operator*(float s, quat q) { return {s * q.x, s * q.y, s * q.z, s * q.w}; }
inline quat operator+(quat a, quat b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
inline quat operator-(quat a, quat b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
inline quat operator-(quat q) { return {-q.x, -q.y, -q.z, -q.w}; }
inline float dot(quat a, quat b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline quat conjugate(quat q) { return {-q.x, -q.y, -q.z, q.w}; }
/// C14: the conjugate. Meant for unit quaternions (rotations); for |q| != 1 it is NOT q^-1.
inline quat inverse(quat q) { return conjugate(q); }

/// |q|, scaled by the largest component first so that it neither underflows nor overflows.
inline float norm(quat q) {
  const float s = std::fmax(std::fmax(std::fabs(q.x), std::fabs(q.y)), std::fmax(std::fabs(q.z), std::fabs(q.w)));
  if (!(s > 0)) return s;  // 0 (or NaN)
  const quat u{q.x / s, q.y / s, q.z / s, q.w / s};
  return s * std::sqrt(dot(u, u));
}
/// q / |q|; the zero quaternion normalizes to the identity.
inline quat normalize(quat q) {
  const float n = norm(q);
  if (n == 0) return quat::identity();
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

/// C3: rotate v by the unit quaternion q: v + w t + u x t with t = 2 u x v.
inline vec3 rotate(quat q, vec3 v) {
  const vec3 u{q.x, q.y, q.z};
  const vec3 c = cross(u, v);
  const vec3 t{2 * c.x, 2 * c.y, 2 * c.z};
  const vec3 ut = cross(u, t);
  return {v.x + q.w * t.x + ut.x, v.y + q.w * t.y + ut.y, v.z + q.w * t.z + ut.z};
}

/// C7: column-major 3x3 matrix, acting on column vectors.
struct mat3 {
  float m[9];
  float& at(int r, int c) { return m[3 * c + r]; }
  float at(int r, int c) const { return m[3 * c + r]; }
};
/// v' = M v.
inline vec3 apply(const mat3& a, vec3 v) {
  return {a.at(0, 0) * v.x + a.at(0, 1) * v.y + a.at(0, 2) * v.z,
          a.at(1, 0) * v.x + a.at(1, 1) * v.y + a.at(1, 2) * v.z,
          a.at(2, 0) * v.x + a.at(2, 1) * v.y + a.at(2, 2) * v.z};
}
/// C8: a first, then b: the matrix b.a of linear algebra.
inline mat3 operator*(const mat3& a, const mat3& b) {
  mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.at(i, j) = b.at(i, 0) * a.at(0, j) + b.at(i, 1) * a.at(1, j) + b.at(i, 2) * a.at(2, j);
  return r;
}

/// The rotation matrix of the unit quaternion q: apply(to_matrix(q), v) = rotate(q, v).
inline mat3 to_matrix(quat q) {
  const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  mat3 r{};
  r.at(0, 0) = 1 - 2 * (yy + zz), r.at(0, 1) = 2 * (xy - wz), r.at(0, 2) = 2 * (xz + wy);
  r.at(1, 0) = 2 * (xy + wz), r.at(1, 1) = 1 - 2 * (xx + zz), r.at(1, 2) = 2 * (yz - wx);
  r.at(2, 0) = 2 * (xz - wy), r.at(2, 1) = 2 * (yz + wx), r.at(2, 2) = 1 - 2 * (xx + yy);
  return r;
}
/// The unit quaternion of a rotation matrix, by Shepperd's method (the square root of the largest
/// of 1 + trace and 1 + 2 m_ii - trace: never a division by a small number).
inline quat from_matrix(const mat3& a) {
  const float m00 = a.at(0, 0), m11 = a.at(1, 1), m22 = a.at(2, 2), tr = m00 + m11 + m22;
  quat q;
  if (tr >= m00 && tr >= m11 && tr >= m22) {
    const float r = std::sqrt(1 + tr), s = 0.5f / r;
    q = {(a.at(2, 1) - a.at(1, 2)) * s, (a.at(0, 2) - a.at(2, 0)) * s, (a.at(1, 0) - a.at(0, 1)) * s, 0.5f * r};
  } else if (m00 >= m11 && m00 >= m22) {
    const float r = std::sqrt(1 + m00 - m11 - m22), s = 0.5f / r;
    q = {0.5f * r, (a.at(0, 1) + a.at(1, 0)) * s, (a.at(0, 2) + a.at(2, 0)) * s, (a.at(2, 1) - a.at(1, 2)) * s};
  } else if (m11 >= m22) {
    const float r = std::sqrt(1 - m00 + m11 - m22), s = 0.5f / r;
    q = {(a.at(0, 1) + a.at(1, 0)) * s, 0.5f * r, (a.at(1, 2) + a.at(2, 1)) * s, (a.at(0, 2) - a.at(2, 0)) * s};
  } else {
    const float r = std::sqrt(1 - m00 - m11 + m22), s = 0.5f / r;
    q = {(a.at(0, 2) + a.at(2, 0)) * s, (a.at(1, 2) + a.at(2, 1)) * s, 0.5f * r, (a.at(1, 0) - a.at(0, 1)) * s};
  }
  return normalize(q);
}

/// C4: the rotation by `angle` radians about the unit vector `axis` (right-hand rule).
inline quat from_axis_angle(vec3 axis, float angle) {
  const float s = std::sin(angle / 2);
  return {s * axis.x, s * axis.y, s * axis.z, std::cos(angle / 2)};
}
/// C13: the axis (unit) and the angle in [0, 2pi) of the unit quaternion q, angle = 2 atan2(|v|, w)
/// (w is NOT made non-negative: -q gives 2pi - angle about the opposite axis, the same rotation).
/// A zero vector part gives axis x, angle 0.
inline void to_axis_angle(quat q, vec3& axis, float& angle) {
  const float s = std::fmax(std::fabs(q.x), std::fmax(std::fabs(q.y), std::fabs(q.z)));
  if (!(s > 0)) {
    axis = {1, 0, 0};
    angle = 0;
    return;
  }
  const vec3 u{q.x / s, q.y / s, q.z / s};  // exact scaling keeps subnormal vector parts accurate
  const float nu = std::sqrt(dot(u, u));
  axis = {u.x / nu, u.y / nu, u.z / nu};
  angle = 2 * std::atan2(s * nu, q.w);
}

/// C9, C10: yaw about z first, then pitch about the new y', then roll about the newer x''.
struct euler {
  float roll, pitch, yaw;
};
inline quat from_euler(float roll, float pitch, float yaw) {
  const float cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const float cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr,
          cy * cp * cr + sy * sp * sr};
}
/// C11, C12: the angles of the unit quaternion q. Pitch is atan2(-m20, |(m00, m10)|), accurate at
/// every angle; yaw is atan2(m10, m00); roll is then computed from yaw (the rotation left after
/// undoing yaw), so the three angles reproduce q also at and near gimbal lock.
inline euler to_euler(quat q) {
  const mat3 m = to_matrix(q);
  const float pitch = std::atan2(-m.at(2, 0), std::hypot(m.at(0, 0), m.at(1, 0)));
  float yaw = std::atan2(m.at(1, 0), m.at(0, 0));
  const float cy = std::cos(yaw), sy = std::sin(yaw);
  float roll = std::atan2(sy * m.at(0, 2) - cy * m.at(1, 2), cy * m.at(1, 1) - sy * m.at(0, 1));
  if (roll <= -pi) roll = pi;  // (-pi, pi]
  if (yaw < 0) yaw += two_pi;  // a heading: [0, 2pi)
  if (yaw >= two_pi) yaw = 0;  // -tiny + 2pi rounds to 2pi
  return {roll, pitch, yaw};
}

/// Normalized linear interpolation along the shorter arc.
inline quat nlerp(float t, quat from, quat to) {
  if (dot(from, to) < 0) to = -to;
  return normalize((1 - t) * from + t * to);
}
/// C15: spherical linear interpolation along the shorter arc, t first. The 4D angle between the
/// keys is 2 atan2(|a - b|, |a + b|), accurate at every angle; below 2^-10 the normalized lerp is
/// used (within theta^3/30 of slerp there, far below float's epsilon).
inline quat slerp(float t, quat from, quat to) {
  if (dot(from, to) < 0) to = -to;
  const float theta = 2 * std::atan2(norm(from - to), norm(from + to));
  if (theta < 0x1p-10f) return normalize((1 - t) * from + t * to);
  const float s = std::sin(theta);
  return normalize((std::sin((1 - t) * theta) / s) * from + (std::sin(t * theta) / s) * to);
}

}  // namespace flightquat
