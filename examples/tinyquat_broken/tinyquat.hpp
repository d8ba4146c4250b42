// tinyquat.hpp (BROKEN) — examples/tinyquat/tinyquat.hpp with two deliberate bugs, the kind a
// refactoring introduces, to show what the gate prints when a library regresses
// (examples/README.md). Each is marked "BUG (deliberate)":
//   (a) to_matrix: the sign of the w·z term of m[0][1] is wrong, 2(xy + wz) for 2(xy - wz);
//   (b) slerp: the shortest-path flip is missing, so for a·b < 0 it takes the long way round.
// Everything else is the same as the good library, line for line.
//
// Conventions: Hamilton product (i·j = k), (w, x, y, z) with w first, active rotation of column
// vectors, a * b applies b first, row-major matrices m[row][col], radians.
#pragma once

#include <cmath>

namespace tinyquat {

struct vec3 {
  float x, y, z;
};
struct mat3 {
  float m[3][3];  // row-major: m[r][c]; the columns are the images of the x, y, z axes
};
struct quat {
  float w, x, y, z;
  static quat identity() { return {1, 0, 0, 0}; }
};

inline quat operator*(quat a, quat b) {  // Hamilton product: b first, then a
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline quat operator*(float s, quat q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
inline quat operator+(quat a, quat b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline quat operator-(quat a, quat b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
inline quat operator-(quat q) { return {-q.w, -q.x, -q.y, -q.z}; }
inline float dot(quat a, quat b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline quat conjugate(quat q) { return {q.w, -q.x, -q.y, -q.z}; }

/// |q|, scaled by the largest component first so that it neither underflows nor overflows.
inline float norm(quat q) {
  const float s = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)), std::fmax(std::fabs(q.y), std::fabs(q.z)));
  if (!(s > 0)) return s;  // 0 (or NaN)
  const quat u{q.w / s, q.x / s, q.y / s, q.z / s};
  return s * std::sqrt(dot(u, u));
}
/// q / |q|; the zero quaternion normalizes to the identity.
inline quat normalize(quat q) {
  const float n = norm(q);
  if (n == 0) return quat::identity();
  return quat{q.w / n, q.x / n, q.y / n, q.z / n};
}

/// Rotate v by the unit quaternion q: v + w·t + u×t with t = 2 u×v (the closed form of q v q*).
inline vec3 cross(vec3 a, vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline vec3 rotate(quat q, vec3 v) {
  const vec3 u{q.x, q.y, q.z};
  const vec3 c = cross(u, v);
  const vec3 t{2 * c.x, 2 * c.y, 2 * c.z};
  const vec3 ut = cross(u, t);
  return {v.x + q.w * t.x + ut.x, v.y + q.w * t.y + ut.y, v.z + q.w * t.z + ut.z};
}

/// The rotation matrix of the unit quaternion q (R·v = rotate(q, v)).
inline mat3 to_matrix(quat q) {
  const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  // BUG (deliberate): 2 * (xy + wz) in row 0, column 1; the right term is 2 * (xy - wz).
  return mat3{{{1 - 2 * (yy + zz), 2 * (xy + wz), 2 * (xz + wy)},
               {2 * (xy + wz), 1 - 2 * (xx + zz), 2 * (yz - wx)},
               {2 * (xz - wy), 2 * (yz + wx), 1 - 2 * (xx + yy)}}};
}
/// The unit quaternion of a rotation matrix, by Shepperd's method: the square root is taken of
/// the largest of 1 + trace and 1 + 2 m_ii - trace, so it never divides by a small number
/// (the trace-only formula loses every digit near a half turn).
inline quat from_matrix(const mat3& a) {
  const auto& m = a.m;
  const float tr = m[0][0] + m[1][1] + m[2][2];
  quat q;
  if (tr >= m[0][0] && tr >= m[1][1] && tr >= m[2][2]) {
    const float r = std::sqrt(1 + tr), s = 0.5f / r;
    q = {0.5f * r, (m[2][1] - m[1][2]) * s, (m[0][2] - m[2][0]) * s, (m[1][0] - m[0][1]) * s};
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    const float r = std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]), s = 0.5f / r;
    q = {(m[2][1] - m[1][2]) * s, 0.5f * r, (m[0][1] + m[1][0]) * s, (m[0][2] + m[2][0]) * s};
  } else if (m[1][1] >= m[2][2]) {
    const float r = std::sqrt(1 - m[0][0] + m[1][1] - m[2][2]), s = 0.5f / r;
    q = {(m[0][2] - m[2][0]) * s, (m[0][1] + m[1][0]) * s, 0.5f * r, (m[1][2] + m[2][1]) * s};
  } else {
    const float r = std::sqrt(1 - m[0][0] - m[1][1] + m[2][2]), s = 0.5f / r;
    q = {(m[1][0] - m[0][1]) * s, (m[0][2] + m[2][0]) * s, (m[1][2] + m[2][1]) * s, 0.5f * r};
  }
  return normalize(q);
}

/// The rotation by `angle` radians about the unit vector `axis` (right-hand rule).
inline quat from_axis_angle(vec3 axis, float angle) {
  const float s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * axis.x, s * axis.y, s * axis.z};
}
/// The axis (unit) and angle in [0, π] of the unit quaternion q; the identity gives axis x, angle 0.
/// angle = 2 atan2(|v|, |w|) keeps full relative accuracy for tiny angles (2 acos(w) does not).
inline void to_axis_angle(quat q, vec3& axis, float& angle) {
  const float s = std::fmax(std::fabs(q.x), std::fmax(std::fabs(q.y), std::fabs(q.z)));
  if (!(s > 0)) {
    axis = {1, 0, 0};
    angle = 0;
    return;
  }
  const vec3 u{q.x / s, q.y / s, q.z / s};  // exact scaling keeps subnormal vector parts accurate
  const float nu = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  const float sign = q.w < 0 ? -1.0f : 1.0f;  // q and -q: the same rotation, angle in [0, π]
  axis = {sign * u.x / nu, sign * u.y / nu, sign * u.z / nu};
  angle = 2 * std::atan2(s * nu, std::fabs(q.w));
}

/// Normalized linear interpolation along the shorter arc: t = 0 gives a, t = 1 gives ±b.
inline quat nlerp(quat a, quat b, float t) {
  if (dot(a, b) < 0) b = -b;
  return normalize((1 - t) * a + t * b);
}
/// Spherical linear interpolation along the shorter arc (constant angular velocity). The 4D angle
/// between a and b is 2 atan2(|a - b|, |a + b|), accurate at every angle. Below 2^-10 the
/// normalized lerp is used: it is within θ³/30 (3e-11) rad of slerp there, far below float's ε.
inline quat slerp(quat a, quat b, float t) {
  // BUG (deliberate): no `if (dot(a, b) < 0) b = -b;` here, so the path is the long one for a·b < 0.
  const float theta = 2 * std::atan2(norm(a - b), norm(a + b));
  if (theta < 0x1p-10f) return normalize((1 - t) * a + t * b);
  const float s = std::sin(theta);
  return normalize((std::sin((1 - t) * theta) / s) * a + (std::sin(t * theta) / s) * b);
}

}  // namespace tinyquat
