// properties/backends/orient_core.hpp — orient's own core as a backend of the catalogue.
//
// The core is the first backend: it must pass every law in every scalar type. No conversion is
// needed (orient's types are the catalogue's), so a failure here is a bug in lib/.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/fast_slerp.hpp>
#include <orient/interpolate.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/transform.hpp>
#include <orient/two_vectors.hpp>

#include <orientcheck/methods/catalogue.hpp>

// Set by properties/CMakeLists.txt (option ORIENTCHECK_ALL_METHODS_IN_PROPERTIES); all 62 by default.
#ifndef ORIENTCHECK_ALL_METHODS_IN_PROPERTIES
#define ORIENTCHECK_ALL_METHODS_IN_PROPERTIES 1
#endif

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

template <class T>
struct OrientCore {
  using scalar = T;
  static constexpr std::string_view name = "orient";
  static std::string version() { return "0.1.0"; }

  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) { return a * b; }
  static Quat<T> conjugate(const Quat<T>& q) { return orient::conjugate(q); }
  static Quat<T> inverse(const Quat<T>& q) { return orient::inverse(q); }
  static Quat<T> normalize(const Quat<T>& q) { return orient::normalized(q); }
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) { return orient::rotate(q, p); }
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) { return orient::rotate_sandwich(q, p); }
  static Mat3<T> to_matrix(const Quat<T>& q) { return orient::matrix_from_quat(q); }
  static Quat<T> from_matrix(const Mat3<T>& m) { return orient::quat_from_matrix(m); }
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) { return a * b; }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) { return a * v; }
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) { return orient::quat_from_axis_angle(axis, angle); }
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) { return orient::axis_angle_from_quat(q); }
  static Quat<T> from_rotation_vector(const Vec3<T>& r) { return orient::quat_from_rotation_vector(r); }
  static Vec3<T> to_rotation_vector(const Quat<T>& q) { return orient::rotation_vector_from_quat(q); }
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) { return orient::rotation_between(a, b); }
  static Mat3<T> nearest_rotation(const Mat3<T>& m) { return orient::nearest_rotation(m); }
  static Mat3<T> orthonormalize(const Mat3<T>& m) { return orient::orthonormalized(m); }
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) { return orient::apply(a, p); }
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) { return orient::compose(a, b); }
  static Transform<T> transform_inverse(const Transform<T>& a) { return orient::inverse(a); }
  static Mat3<T> interpolate_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) {
    return orient::interpolate_matrices(a, b, t);
  }
  static Mat3<T> lerp_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) { return orient::lerp_matrices(a, b, t); }
  static std::size_t align_keyframe_signs(std::vector<Quat<T>>& keys) {
    return orient::align_keyframe_signs(std::span<Quat<T>>(keys));
  }
  static constexpr bool checks_bad_input = true;

  /// The lib/ function behind each capability (the conformance report names them).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "orient::operator*(Quat, Quat)"},
            {"conjugate", "orient::conjugate"},
            {"inverse", "orient::inverse"},
            {"normalize", "orient::normalized"},
            {"rotate", "orient::rotate"},
            {"rotate_sandwich", "orient::rotate_sandwich"},
            {"to_matrix", "orient::matrix_from_quat"},
            {"from_matrix", "orient::quat_from_matrix"},
            {"matrix_multiply", "orient::operator*(Mat3, Mat3)"},
            {"matrix_apply", "orient::operator*(Mat3, Vec3)"},
            {"from_axis_angle", "orient::quat_from_axis_angle"},
            {"to_axis_angle", "orient::axis_angle_from_quat"},
            {"from_rotation_vector", "orient::quat_from_rotation_vector"},
            {"to_rotation_vector", "orient::rotation_vector_from_quat"},
            {"rotation_between", "orient::rotation_between"},
            {"nearest_rotation", "orient::nearest_rotation"},
            {"orthonormalize", "orient::orthonormalized"},
            {"transform_apply", "orient::apply(Transform, Vec3)"},
            {"transform_compose", "orient::compose(Transform, Transform)"},
            {"transform_inverse", "orient::inverse(Transform)"},
            {"interpolate_matrices", "orient::interpolate_matrices"},
            {"lerp_matrices", "orient::lerp_matrices"},
            {"align_keyframe_signs", "orient::align_keyframe_signs"}};
  }

  /// lib/'s documented results for bad input, each from the doc comment of the function (paths
  /// relative to the repository; core_properties_test checks every quote is on its line).
  static std::vector<DeclaredBadInput> declared_bad_input() {
    using BI = BadInput;
    using O = BadInputOutcome;
    std::vector<DeclaredBadInput> d = {
        {"normalize", BI::zero_quaternion, O::identity,
         "lib/include/orient/quat.hpp:97: the zero quaternion gives the identity"},
        {"normalize", BI::non_finite_quaternion, O::non_finite,
         "lib/include/orient/quat.hpp:98: gives a non-finite output (NaN in, NaN out)"},
        {"inverse", BI::zero_quaternion, O::non_finite, "lib/include/orient/quat.hpp:110: no inverse; returns all-NaN"},
        {"to_matrix", BI::zero_quaternion, O::non_finite,
         "lib/include/orient/quat_matrix.hpp:20: q = 0 or non-finite q gives a matrix of NaN"},
        {"to_matrix", BI::non_finite_quaternion, O::non_finite,
         "lib/include/orient/quat_matrix.hpp:20: q = 0 or non-finite q gives a matrix of NaN"},
        {"from_matrix", BI::non_finite_matrix, O::non_finite,
         "lib/include/orient/quat_matrix.hpp:49: Non-finite input gives NaN."},
        {"from_axis_angle", BI::zero_vector, O::identity, "lib/include/orient/axis_angle.hpp:29: axis gives the identity"},
        {"from_axis_angle", BI::non_finite_vector, O::non_finite,
         "lib/include/orient/axis_angle.hpp:30: a non-finite axis or angle gives NaN"},
        {"from_axis_angle", BI::non_finite_scalar, O::non_finite,
         "lib/include/orient/axis_angle.hpp:30: a non-finite axis or angle gives NaN"},
        {"to_axis_angle", BI::zero_quaternion, O::identity,
         "lib/include/orient/axis_angle.hpp:60: q = 0 gives the identity's axis–angle"},
        {"to_axis_angle", BI::non_finite_quaternion, O::non_finite,
         "lib/include/orient/axis_angle.hpp:60: non-finite q gives NaN"},
        {"from_rotation_vector", BI::non_finite_vector, O::non_finite,
         "lib/include/orient/axis_angle.hpp:85: Non-finite r gives NaN."},
        {"rotation_between", BI::zero_vector, O::identity,
         "lib/include/orient/two_vectors.hpp:28: a zero v1 or v2 gives the identity"},
        {"rotation_between", BI::non_finite_vector, O::non_finite,
         "lib/include/orient/two_vectors.hpp:28: non-finite input gives NaN"},
        {"nearest_rotation", BI::non_finite_matrix, O::non_finite,
         "lib/include/orient/nearest_rotation.hpp:109: Non-finite input gives NaN."},
        {"orthonormalize", BI::non_finite_matrix, O::non_finite,
         "lib/include/orient/mat3.hpp:141: input gives a non-finite output"},
        {"interpolate[slerp]", BI::non_finite_scalar, O::non_finite,
         "lib/include/orient/interpolate.hpp:198-199: NaN input or t gives a NaN result."},
        {"interpolate[slerp]", BI::non_finite_quaternion, O::non_finite,
         "lib/include/orient/interpolate.hpp:198-199: NaN input or t gives a NaN result."},
    };
    for (const EulerSequence& s : orient::all_euler_sequences) {
      const std::string n(orient::name(s));
      d.push_back({"euler.to_quat[" + n + "]", BI::non_finite_scalar, O::non_finite,
                   "lib/include/orient/euler.hpp:315: a non-finite angle gives an all-NaN quaternion."});
      for (const BI in : {BI::zero_quaternion, BI::non_finite_quaternion})
        d.push_back({"euler.from_quat[" + n + "]", in, O::non_finite,
                     "lib/include/orient/euler.hpp:383: q = 0 or a non-finite q gives NaN angles"});
    }
    return d;
  }

  static std::vector<EulerConvention<T>> euler_conventions() {
    std::vector<EulerConvention<T>> out;
    for (const EulerSequence& s : orient::all_euler_sequences) {
      out.push_back({s, "orient::quat_from_euler, orient::euler_from_quat",
                     [s](const EulerAngles<T>& a) { return orient::quat_from_euler(s, a); },
                     [s](const Quat<T>& q) { return orient::euler_from_quat(s, q).angles; }, true, true,
                     [s](const Quat<T>& q) { return orient::euler_from_quat(s, q).gimbal_lock; }});
    }
    return out;
  }

  static const std::vector<Interpolator<T>>& interpolators();
  static std::vector<Interpolator<T>> make_interpolators();
};

namespace detail {

/// An Interpolator for one of orient's methods, given as a generic callable so that it is
/// evaluated both in T and in Reference precision (the Reference twin is the method's own
/// exact-arithmetic value, which the deviation law allows; none for an exact slerp).
template <class T, class F>
Interpolator<T> orient_method(std::string name, std::string functions, InterpolatorTraits traits, F f) {
  Interpolator<T> m;
  m.name = std::move(name);
  m.functions = std::move(functions);
  m.traits = std::move(traits);
  m.fn = [f](const Quat<T>& p, const Quat<T>& q, const T& t) { return f(p, q, t); };
  if (!m.traits.exact_slerp)
    m.exact = [f](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return f(p, q, t);
    };
  return m;
}

}  // namespace detail

/// The methods of the method catalogue (methods/include/orientcheck/methods/catalogue.hpp), in its
/// order, and after lerp, nlerp and slerp their Path::as_given variants (no shortest-path flip:
/// the laws then check the long arc too). All 62 in float and double, the 17 representatives in
/// long double and MPFR, and in float and double too when ORIENTCHECK_ALL_METHODS_IN_PROPERTIES is
/// off (properties/CMakeLists.txt says why). Built once (the laws fetch a method per case).
template <class T>
const std::vector<Interpolator<T>>& OrientCore<T>::interpolators() {
  static const std::vector<Interpolator<T>> all = make_interpolators();
  return all;
}

template <class T>
std::vector<Interpolator<T>> OrientCore<T>::make_interpolators() {
  using orient::Path;
  using detail::orient_method;
  constexpr bool studied = std::is_same_v<T, float> || std::is_same_v<T, double>;
  constexpr methods::Selection selection =
      studied && ORIENTCHECK_ALL_METHODS_IN_PROPERTIES ? methods::Selection::all : methods::Selection::representatives;
  std::vector<Interpolator<T>> v;
  methods::for_each_method<selection>([&v](const methods::MethodInfo& info, auto f) {
    const InterpolatorTraits& traits = info.traits;
    v.push_back(orient_method<T>(info.name, info.functions, traits, f));
    InterpolatorTraits as_given = traits;
    as_given.shortest_path = false;
    // clang-format off
    if (info.name == "lerp")
      v.push_back(orient_method<T>("lerp_as_given", "orient::lerp(Path::as_given)", as_given,
          [](const auto& p, const auto& q, const auto& t) { return orient::lerp(p, q, t, Path::as_given); }));
    else if (info.name == "nlerp")
      v.push_back(orient_method<T>("nlerp_as_given", "orient::nlerp(Path::as_given)", as_given,
          [](const auto& p, const auto& q, const auto& t) { return orient::nlerp(p, q, t, Path::as_given); }));
    else if (info.name == "slerp")
      v.push_back(orient_method<T>("slerp_as_given", "orient::slerp(Path::as_given)", as_given,
          [](const auto& p, const auto& q, const auto& t) { return orient::slerp(p, q, t, Path::as_given); }));
    // clang-format on
  });
  return v;
}

}  // namespace orientcheck::backends
