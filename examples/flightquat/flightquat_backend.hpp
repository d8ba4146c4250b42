// flightquat_backend.hpp — the orientcheck adapter of flightquat (flightquat.hpp), the example of
// a library whose conventions are NOT orient's. The contract is <orientcheck/backend.hpp>; the
// catalogue calls only these static members and compares them with orient's functions in
// orient's conventions (Hamilton (w, x, y, z) quaternions, active rotation of column vectors,
// q1*q0 applies q0 first, row-major Mat3, radians).
//
// An adapter does two different things with a library's conventions
// (docs/using-orientcheck.md, "The adapter": map the notation, declare the behaviour):
//
// MAPPED here — notation, which only says how the same rotation is written down. The catalogue
// must see orient's conventions, so each is converted once, below:
//   storage and argument order   flightquat stores and constructs (x, y, z, w) (C1, C2) → to_fq / from_fq
//   product order                flightquat's a * b applies a first (C5, C6): orient's a·b is
//                                flightquat's b * a → multiply, and matrix_multiply likewise (C8)
//   matrix layout                column-major m[3c + r] (C7) → to_fq / from_fq copy m(r, c) ↔ at(r, c)
//   Euler argument order         from_euler(roll, pitch, yaw), yaw turning first about z (C9, C10):
//                                orient's intrinsic z-y-x with angles (yaw, pitch, roll)
//   interpolation arguments      slerp(t, from, to) (C15) → fn(p, q, t) calls slerp(t, p, q)
//
// DECLARED, not mapped — behaviour, what the library answers. An adapter that "fixed" it (folded
// the angle into [0, π], divided the inverse by |q|², wrapped the heading) would hide from the
// report exactly what a flightquat user gets. declared_conventions() states each with the line of
// flightquat.hpp that documents it; the laws they break are listed in budgets.toml's
// expected_failures as declared conventions, not defects:
//   axis_angle.angle_range   to_axis_angle's angle is in [0, 2π) (C13)
//   inverse.unit_only        inverse() is the conjugate (C14)
//   euler.ranges             to_euler's yaw (heading) is in [0, 2π) (C11)
//   euler.lock               no lock flag; yaw and roll share the turn at lock (C12; breaks no law:
//                            the lock-choice law applies only to orient's core)
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <orient/interpolate.hpp>
#include <orientcheck/backend.hpp>

#include "flightquat.hpp"

namespace examples {

struct FlightquatBackend {
  using T = float;
  using Quat = orientcheck::Quat<T>;
  using Vec3 = orientcheck::Vec3<T>;
  using Mat3 = orientcheck::Mat3<T>;

  // ---- required --------------------------------------------------------------------------
  using scalar = T;
  static constexpr std::string_view name = "flightquat";
  static std::string version() { return "0.3"; }

  // ---- conversions (orient ↔ flightquat): storage order and matrix layout -----------------
  static flightquat::quat to_fq(const Quat& q) { return {q.x, q.y, q.z, q.w}; }  // C1, C2: (x, y, z, w)
  static Quat from_fq(const flightquat::quat& q) { return {q.w, q.x, q.y, q.z}; }
  static flightquat::vec3 to_fq(const Vec3& v) { return {v.x, v.y, v.z}; }
  static Vec3 from_fq(const flightquat::vec3& v) { return {v.x, v.y, v.z}; }
  static flightquat::mat3 to_fq(const Mat3& a) {  // C7: the same matrix, stored by columns
    flightquat::mat3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.at(i, j) = a(i, j);
    return r;
  }
  static Mat3 from_fq(const flightquat::mat3& a) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = a.at(i, j);
    return r;
  }

  // ---- capabilities ----------------------------------------------------------------------
  /// orient's a·b applies b first; flightquat's x * y applies x first (C5): so b * a.
  static Quat multiply(const Quat& a, const Quat& b) { return from_fq(to_fq(b) * to_fq(a)); }
  static Quat conjugate(const Quat& q) { return from_fq(flightquat::conjugate(to_fq(q))); }
  /// Declared (inverse.unit_only): the library's inverse is the conjugate, and stays so here.
  static Quat inverse(const Quat& q) { return from_fq(flightquat::inverse(to_fq(q))); }
  static Quat normalize(const Quat& q) { return from_fq(flightquat::normalize(to_fq(q))); }
  static Vec3 rotate(const Quat& q, const Vec3& p) { return from_fq(flightquat::rotate(to_fq(q), to_fq(p))); }
  static Mat3 to_matrix(const Quat& q) { return from_fq(flightquat::to_matrix(to_fq(q))); }
  static Quat from_matrix(const Mat3& m) { return from_fq(flightquat::from_matrix(to_fq(m))); }
  /// Matrices compose like quaternions in flightquat (C8): orient's a·b is flightquat's b * a.
  static Mat3 matrix_multiply(const Mat3& a, const Mat3& b) { return from_fq(to_fq(b) * to_fq(a)); }
  static Vec3 matrix_apply(const Mat3& a, const Vec3& v) { return from_fq(flightquat::apply(to_fq(a), to_fq(v))); }
  static Quat from_axis_angle(const Vec3& axis, const T& angle) {
    return from_fq(flightquat::from_axis_angle(to_fq(axis), angle));
  }
  /// Declared (axis_angle.angle_range): the angle comes back in [0, 2π), as the library gives it.
  static orientcheck::AxisAngle<T> to_axis_angle(const Quat& q) {
    flightquat::vec3 axis{};
    float angle = 0;
    flightquat::to_axis_angle(to_fq(q), axis, angle);
    return {from_fq(axis), angle};
  }

  /// The one Euler convention (C9, C10): yaw about z, then pitch about y', then roll about x'' is
  /// orient's intrinsic z-y-x, whose angles in sequence order are (yaw, pitch, roll) — the
  /// reverse of flightquat's argument order.
  static std::vector<orientcheck::EulerConvention<T>> euler_conventions() {
    using orient::Axis;
    orientcheck::EulerConvention<T> c;
    c.sequence = orientcheck::EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x);
    c.functions = "flightquat::from_euler(roll, pitch, yaw), flightquat::to_euler";
    c.to_quat = [](const orientcheck::EulerAngles<T>& e) { return from_fq(flightquat::from_euler(e[2], e[1], e[0])); };
    c.from_quat = [](const Quat& q) {
      const flightquat::euler e = flightquat::to_euler(to_fq(q));
      return orientcheck::EulerAngles<T>{{e.yaw, e.pitch, e.roll}};
    };
    // Claimed on purpose, although flightquat's yaw is in [0, 2π) (C11): the catalogue then holds
    // the convention to orient's ranges, and euler.canonical_ranges shows the library's own range,
    // which declared_conventions() explains (euler.ranges). With false that law would be n/a for
    // the convention and the report would not show the range at all; wrapping the heading here
    // would be a fix that hides what the library returns.
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;  // C12: no lock flag
    return {c};
  }

  /// slerp and nlerp take t first (C15): the adapter only reorders the arguments.
  static std::vector<orientcheck::Interpolator<T>> interpolators() {
    using R = orientcheck::ReferenceFor<T>;
    orientcheck::Interpolator<T> slerp;
    slerp.name = "slerp";
    slerp.functions = "flightquat::slerp(t, from, to)";
    slerp.traits = orientcheck::InterpolatorTraits{};  // unit, shortest path, symmetric, monotone
    slerp.traits.exact_slerp = true;
    slerp.fn = [](const Quat& p, const Quat& q, const T& t) {
      return from_fq(flightquat::slerp(t, to_fq(p), to_fq(q)));
    };

    orientcheck::Interpolator<T> nlerp;
    nlerp.name = "nlerp";
    nlerp.functions = "flightquat::nlerp(t, from, to)";
    nlerp.traits = orientcheck::InterpolatorTraits{};
    nlerp.traits.linear_blend = true;
    nlerp.fn = [](const Quat& p, const Quat& q, const T& t) {
      return from_fq(flightquat::nlerp(t, to_fq(p), to_fq(q)));
    };
    nlerp.exact = [](const orientcheck::Quat<R>& p, const orientcheck::Quat<R>& q, const R& t) {
      return orient::nlerp(p, q, t, orient::Path::shortest);
    };
    return {slerp, nlerp};
  }

  /// What flightquat documents and the adapter leaves as it is: each with the header line that
  /// says so (flightquat_adapter_test checks that the quoted line is in the header, verbatim).
  static std::vector<orientcheck::DeclaredConvention> declared_conventions() {
    return {{"axis_angle.angle_range", "to_axis_angle returns the angle in [0, 2pi) (q and -q give t and 2pi - t)",
             "examples/flightquat/flightquat.hpp:19: C13 to_axis_angle returns the angle in [0, 2pi): 2 atan2(|v|, w), "
             "so q and -q give t and 2pi - t."},
            {"inverse.unit_only", "inverse(q) is the conjugate: q^-1 only for unit q",
             "examples/flightquat/flightquat.hpp:20: C14 inverse(q) is the conjugate: correct for unit quaternions "
             "only (no division by |q|^2)."},
            {"euler.ranges", "to_euler's yaw (heading, the first angle of intrinsic z-y-x) is in [0, 2pi)",
             "examples/flightquat/flightquat.hpp:17: C11 to_euler ranges: yaw (heading) in [0, 2pi), pitch in "
             "[-pi/2, pi/2], roll in (-pi, pi]."},
            {"euler.lock", "no gimbal-lock flag; at lock yaw and roll share the turn about the aligned axes",
             "examples/flightquat/flightquat.hpp:18: C12 at gimbal lock (pitch = +-pi/2) there is no lock flag; yaw "
             "and roll share the turn, the rotation is exact."}};
  }

  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "flightquat::operator*(quat, quat) (operands swapped: a * b applies a first)"},
            {"conjugate", "flightquat::conjugate"},
            {"inverse", "flightquat::inverse (the conjugate)"},
            {"normalize", "flightquat::normalize"},
            {"rotate", "flightquat::rotate"},
            {"to_matrix", "flightquat::to_matrix"},
            {"from_matrix", "flightquat::from_matrix"},
            {"matrix_multiply", "flightquat::operator*(mat3, mat3) (operands swapped)"},
            {"matrix_apply", "flightquat::apply(mat3, vec3)"},
            {"from_axis_angle", "flightquat::from_axis_angle"},
            {"to_axis_angle", "flightquat::to_axis_angle"}};
  }
};

}  // namespace examples
