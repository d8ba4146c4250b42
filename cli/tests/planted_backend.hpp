// cli/tests/planted_backend.hpp — a small backend with one planted defect of each kind the
// conformance report must sort apart (conformance_planted_test.cpp checks where each lands).
// Everything not listed below is orient's own, correct code.
//
// 1. A documented convention: to_axis_angle returns the angle in [0, 2π) — it never flips the
//    axis for w < 0 — and declares so (DOCUMENTED-RANGE below is the "library's" documentation).
// 2. Two Euler conventions, each defective in its own way, so that one cannot mask the other:
//    intrinsic xyz's from_quat is 0.01 rad off in its first angle for every input; intrinsic
//    zyx's from_quat drops the third angle without compensating the first within 1e-2 of lock.
// 3. A zero quaternion where the identity is expected: rotation_between(a, b) returns (0,0,0,0)
//    for parallel a, b (a comparison that normalized it would see the identity and pass).
// 4. A defect whose shrunk input understates it: from_axis_angle turns by angle·(1 + 1e-3·angle),
//    an error that is tiny for the small angles shrinking prefers and 0.01 rad near π.
// 5. A defect of extreme magnitudes only: inverse(q) is conj(q) / |q|², computed naively, which
//    is NaN or Inf when |q|² under- or overflows and correct to rounding otherwise.
// 6. A documented bad-input result the library breaks: normalize documents the identity for
//    the zero quaternion (DOCUMENTED-BAD-INPUT below) and returns the zero quaternion.
// 7. An undocumented, silent bad-input behaviour (a note, not a finding): to_matrix of a
//    quaternion with a NaN or Inf component returns the identity matrix.
// 8. A crash on bad input: conjugate raises SIGSEGV for a NaN or Inf component; the survey runs
//    each probe in a child process, so it is reported and the run goes on.
#pragma once

#include <csignal>
#include <map>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/two_vectors.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::planted {

template <class T>
struct PlantedBackend {
  using scalar = T;
  static constexpr std::string_view name = "planted";
  static std::string version() { return "1.0"; }

  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) { return a * b; }
  // (8) a crash for non-finite input.
  static Quat<T> conjugate(const Quat<T>& q) {
    if (!orient::isfinite(q)) std::raise(SIGSEGV);
    return orient::conjugate(q);
  }
  // (6) DOCUMENTED-BAD-INPUT: normalize of the zero quaternion is the identity.
  static Quat<T> normalize(const Quat<T>& q) {
    if (q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0)) return q;  // planted: not the identity
    return orient::normalized(q);
  }
  // (5) naive inverse.
  static Quat<T> inverse(const Quat<T>& q) {
    const T n2 = T(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return {T(q.w / n2), T(-q.x / n2), T(-q.y / n2), T(-q.z / n2)};
  }
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) { return orient::rotate(q, p); }
  // (7) the identity matrix for a non-finite quaternion, undocumented.
  static Mat3<T> to_matrix(const Quat<T>& q) {
    if (!orient::isfinite(q)) return Mat3<T>::identity();
    return orient::matrix_from_quat(q);
  }
  static Quat<T> from_matrix(const Mat3<T>& m) { return orient::quat_from_matrix(m); }
  // (4) the angle's error grows with the angle.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return orient::quat_from_axis_angle(axis, T(angle * (T(1) + T(1e-3) * orient::math::abs(angle))));
  }
  // (1) DOCUMENTED-RANGE: to_axis_angle returns the angle in [0, 2*pi): the axis is never flipped.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const AxisAngle<T> a = orient::axis_angle_from_quat(q);
    if (q.w >= T(0) || !(a.angle > T(0))) return a;
    return {Vec3<T>(-a.axis), T(T(2) * orient::pi<T>() - a.angle)};
  }
  // (3) the zero quaternion for parallel vectors.
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    const Vec3<T> c = orient::cross(a, b);
    if (c.x == T(0) && c.y == T(0) && c.z == T(0) && orient::dot(a, b) > T(0)) return {T(0), T(0), T(0), T(0)};
    return orient::rotation_between(a, b);
  }

  static std::vector<EulerConvention<T>> euler_conventions() {
    const EulerSequence xyz = orient::all_euler_sequences[0];  // intrinsic xyz
    const EulerSequence zyx = orient::all_euler_sequences[5];  // intrinsic zyx
    std::vector<EulerConvention<T>> out;
    // (2a) the first angle 0.01 rad off, everywhere.
    out.push_back({xyz, "planted::euler_xyz",
                   [xyz](const EulerAngles<T>& a) { return orient::quat_from_euler(xyz, a); },
                   [xyz](const Quat<T>& q) {
                     EulerAngles<T> e = orient::euler_from_quat(xyz, q).angles;
                     e[0] = orient::wrap_angle(T(e[0] + T(0.01)));
                     return e;
                   },
                   true, false, {}});
    // (2b) within 1e-2 of lock the third angle is dropped, the first not compensated.
    out.push_back({zyx, "planted::euler_zyx",
                   [zyx](const EulerAngles<T>& a) { return orient::quat_from_euler(zyx, a); },
                   [zyx](const Quat<T>& q) {
                     EulerAngles<T> e = orient::euler_from_quat(zyx, q).angles;
                     if (orient::math::abs(orient::math::cos(e[1])) < T(1e-2)) e[2] = T(0);
                     return e;
                   },
                   true, false, {}});
    return out;
  }

  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "planted::multiply"},         {"conjugate", "planted::conjugate"},
            {"inverse", "planted::inverse"},           {"normalize", "planted::normalize"},           {"rotate", "planted::rotate"},
            {"to_matrix", "planted::to_matrix"},       {"from_matrix", "planted::from_matrix"},
            {"from_axis_angle", "planted::from_axis_angle"}, {"to_axis_angle", "planted::to_axis_angle"},
            {"rotation_between", "planted::rotation_between"}};
  }
  static std::vector<DeclaredBadInput> declared_bad_input() {
    return {{"normalize", BadInput::zero_quaternion, BadInputOutcome::identity,
             "cli/tests/planted_backend.hpp:50: DOCUMENTED-BAD-INPUT: normalize of the zero quaternion is the identity"}};
  }
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"axis_angle.angle_range", "to_axis_angle returns the angle in [0, 2 pi)",
             "cli/tests/planted_backend.hpp:71: DOCUMENTED-RANGE: to_axis_angle returns the angle in [0, 2*pi)"}};
  }
};

}  // namespace orientcheck::planted
