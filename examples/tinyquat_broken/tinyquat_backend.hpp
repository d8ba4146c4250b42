// tinyquat_backend.hpp (for the BROKEN tinyquat) — examples/tinyquat/tinyquat_backend.hpp, line for
// line: an adapter does not change when its library regresses. It includes the broken
// tinyquat.hpp beside it, and claims what the good library promises (slerp on the shortest path,
// to_matrix the rotation matrix of q), so the gate holds the broken code to those promises.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <orient/interpolate.hpp>
#include <orientcheck/backend.hpp>

#include "tinyquat.hpp"

namespace examples {

struct TinyquatBackend {
  using T = float;
  using Quat = orientcheck::Quat<T>;
  using Vec3 = orientcheck::Vec3<T>;
  using Mat3 = orientcheck::Mat3<T>;

  // ---- required --------------------------------------------------------------------------
  using scalar = T;                                   // tinyquat computes in float only
  static constexpr std::string_view name = "tinyquat";  // the library in reports and budgets
  static std::string version() { return "1.0"; }

  // ---- conversions (orient ↔ tinyquat) ---------------------------------------------------
  static tinyquat::quat to_tq(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
  static Quat from_tq(const tinyquat::quat& q) { return {q.w, q.x, q.y, q.z}; }
  static tinyquat::vec3 to_tq(const Vec3& v) { return {v.x, v.y, v.z}; }
  static Vec3 from_tq(const tinyquat::vec3& v) { return {v.x, v.y, v.z}; }
  static tinyquat::mat3 to_tq(const Mat3& a) {
    tinyquat::mat3 r{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j];
    return r;
  }
  static Mat3 from_tq(const tinyquat::mat3& a) {
    Mat3 r;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j];
    return r;
  }

  // ---- capabilities (backend.hpp lists them all) -----------------------------------------
  static Quat multiply(const Quat& a, const Quat& b) { return from_tq(to_tq(a) * to_tq(b)); }
  static Quat conjugate(const Quat& q) { return from_tq(tinyquat::conjugate(to_tq(q))); }
  static Quat normalize(const Quat& q) { return from_tq(tinyquat::normalize(to_tq(q))); }
  static Vec3 rotate(const Quat& q, const Vec3& p) { return from_tq(tinyquat::rotate(to_tq(q), to_tq(p))); }
  static Mat3 to_matrix(const Quat& q) { return from_tq(tinyquat::to_matrix(to_tq(q))); }
  static Quat from_matrix(const Mat3& m) { return from_tq(tinyquat::from_matrix(to_tq(m))); }
  static Quat from_axis_angle(const Vec3& axis, const T& angle) {
    return from_tq(tinyquat::from_axis_angle(to_tq(axis), angle));
  }
  static orientcheck::AxisAngle<T> to_axis_angle(const Quat& q) {
    tinyquat::vec3 axis{};
    float angle = 0;
    tinyquat::to_axis_angle(to_tq(q), axis, angle);
    return {from_tq(axis), angle};
  }

  /// The interpolation methods: the catalogue holds each to the laws its traits promise, and the
  /// gate's accuracy sweep measures them as "tinyquat.<name>" against exact slerp.
  static std::vector<orientcheck::Interpolator<T>> interpolators() {
    using R = orientcheck::ReferenceFor<T>;
    orientcheck::Interpolator<T> slerp;
    slerp.name = "slerp";
    slerp.functions = "tinyquat::slerp";
    slerp.traits = orientcheck::InterpolatorTraits{};  // unit, shortest path, symmetric, monotone
    slerp.traits.exact_slerp = true;                    // claims slerp: held to rounding only
    slerp.fn = [](const Quat& p, const Quat& q, const T& t) { return from_tq(tinyquat::slerp(to_tq(p), to_tq(q), t)); };

    orientcheck::Interpolator<T> nlerp;
    nlerp.name = "nlerp";
    nlerp.functions = "tinyquat::nlerp";
    nlerp.traits = orientcheck::InterpolatorTraits{};
    nlerp.traits.linear_blend = true;  // a normalized linear blend: not slerp, faster in the middle
    nlerp.fn = [](const Quat& p, const Quat& q, const T& t) { return from_tq(tinyquat::nlerp(to_tq(p), to_tq(q), t)); };
    // The same method in exact arithmetic: its distance from slerp is allowed on top of rounding.
    nlerp.exact = [](const orientcheck::Quat<R>& p, const orientcheck::Quat<R>& q, const R& t) {
      return orient::nlerp(p, q, t, orient::Path::shortest);
    };
    return {slerp, nlerp};
  }

  /// The library function behind each capability, named beside every failure in the report.
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "tinyquat::operator*(quat, quat)"},
            {"conjugate", "tinyquat::conjugate"},
            {"normalize", "tinyquat::normalize"},
            {"rotate", "tinyquat::rotate"},
            {"to_matrix", "tinyquat::to_matrix"},
            {"from_matrix", "tinyquat::from_matrix"},
            {"from_axis_angle", "tinyquat::from_axis_angle"},
            {"to_axis_angle", "tinyquat::to_axis_angle"}};
  }
};

}  // namespace examples
