// Shared helpers of the adapter unit tests (properties/tests/<lib>_adapter_test.cpp): known
// rotations built with orient's core, and comparisons at a fixed 16 ε — an adapter test checks
// conventions on well-conditioned inputs (90° turns, distinct components), where any library
// computes to a few ε and a convention mistake is an O(1) error.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::adapter_test {

using orient::Axis;

/// 16 ε: a few rounded operations on unit-size values; a convention error is O(1).
template <class T>
T tol() {
  return T(16) * std::numeric_limits<T>::epsilon();
}
template <class T>
T pi() {
  return T(3.14159265358979323846L);
}
template <class T>
Vec3<T> unit_axis(Axis a) {
  return Vec3<T>{a == Axis::x ? T(1) : T(0), a == Axis::y ? T(1) : T(0), a == Axis::z ? T(1) : T(0)};
}
/// orient's (cos θ/2, sin θ/2 · axis) about a coordinate axis.
template <class T>
Quat<T> about(Axis a, T angle) {
  return orient::quat_from_axis_angle(unit_axis<T>(a), angle);
}
/// An asymmetric rotation with four distinct nonzero components: a permutation or a
/// transposition of it is a different rotation.
template <class T>
Quat<T> asymmetric() {
  return orient::normalized(Quat<T>{T(0.9), T(0.1), T(-0.3), T(0.2)});
}
template <class T>
void expect_quat(const Quat<T>& got, const Quat<T>& want) {
  EXPECT_NEAR(got.w, want.w, tol<T>());
  EXPECT_NEAR(got.x, want.x, tol<T>());
  EXPECT_NEAR(got.y, want.y, tol<T>());
  EXPECT_NEAR(got.z, want.z, tol<T>());
}
template <class T>
void expect_vec(const Vec3<T>& got, const Vec3<T>& want) {
  EXPECT_NEAR(got.x, want.x, tol<T>());
  EXPECT_NEAR(got.y, want.y, tol<T>());
  EXPECT_NEAR(got.z, want.z, tol<T>());
}
template <class T>
void expect_matrix(const Mat3<T>& got, const Mat3<T>& want) {
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(got.m[r][c], want.m[r][c], tol<T>()) << "entry " << r << "," << c;
}
/// Same rotation (q and −q equal), by orient's angle between them.
template <class T>
void expect_same_rotation(const Quat<T>& got, const Quat<T>& want) {
  EXPECT_LE(orient::angle_between(got, want), tol<T>())
      << "got (" << got.w << ", " << got.x << ", " << got.y << ", " << got.z << "), want (" << want.w << ", " << want.x
      << ", " << want.y << ", " << want.z << ")";
}

}  // namespace orientcheck::adapter_test
