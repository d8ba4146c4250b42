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

  static std::vector<Interpolator<T>> interpolators();
};

namespace detail {

/// An Interpolator for one of orient's methods, given as a generic callable so that it is
/// evaluated both in T and in Reference precision.
template <class T, class F>
Interpolator<T> orient_method(std::string name, std::string functions, InterpolatorTraits traits, F f,
                              bool exact_slerp_claim = false) {
  Interpolator<T> m;
  m.name = std::move(name);
  m.functions = std::move(functions);
  m.traits = traits;
  m.traits.exact_slerp = exact_slerp_claim;
  m.fn = [f](const Quat<T>& p, const Quat<T>& q, const T& t) { return f(p, q, t); };
  if (!exact_slerp_claim)
    m.exact = [f](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return f(p, q, t);
    };
  return m;
}

}  // namespace detail

template <class T>
std::vector<Interpolator<T>> OrientCore<T>::interpolators() {
  using orient::Path;
  using detail::orient_method;
  InterpolatorTraits unit;             // normalizing, shortest path, symmetric, monotone
  InterpolatorTraits lerp_traits;      // not unit
  lerp_traits.normalizes = false;
  lerp_traits.linear_blend = true;
  InterpolatorTraits nlerp_traits = unit;
  nlerp_traits.linear_blend = true;
  InterpolatorTraits no_norm = unit;   // Eberly: weights without normalization
  no_norm.normalizes = false;
  InterpolatorTraits defective = unit;  // slide 46: t'(0) = 1 + k, t' not antisymmetric about 1/2
  defective.known_defective = true;
  defective.symmetric = false;
  defective.monotone = false;
  defective.known_failures = {"endpoint_start", "symmetric", "monotone", "shortest_path"};
  const auto as_given = [](InterpolatorTraits tr) {
    tr.shortest_path = false;
    return tr;
  };

  std::vector<Interpolator<T>> v;
  // clang-format off
  v.push_back(orient_method<T>("lerp", "orient::lerp(Path::shortest)", lerp_traits,
      [](const auto& p, const auto& q, const auto& t) { return orient::lerp(p, q, t, Path::shortest); }));
  v.push_back(orient_method<T>("lerp_as_given", "orient::lerp(Path::as_given)", as_given(lerp_traits),
      [](const auto& p, const auto& q, const auto& t) { return orient::lerp(p, q, t, Path::as_given); }));
  v.push_back(orient_method<T>("nlerp", "orient::nlerp(Path::shortest)", nlerp_traits,
      [](const auto& p, const auto& q, const auto& t) { return orient::nlerp(p, q, t, Path::shortest); }));
  v.push_back(orient_method<T>("nlerp_as_given", "orient::nlerp(Path::as_given)", as_given(nlerp_traits),
      [](const auto& p, const auto& q, const auto& t) { return orient::nlerp(p, q, t, Path::as_given); }));
  v.push_back(orient_method<T>("slerp", "orient::slerp(Path::shortest)", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp(p, q, t, Path::shortest); }, true));
  v.push_back(orient_method<T>("slerp_as_given", "orient::slerp(Path::as_given)", as_given(unit),
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp(p, q, t, Path::as_given); }, true));
  v.push_back(orient_method<T>("slerp_textbook", "orient::slerp_textbook(Path::shortest)", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_textbook(p, q, t, Path::shortest); }, true));
  v.push_back(orient_method<T>("blow_article", "orient::slerp_blow_article", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_article(p, q, t); }));
  v.push_back(orient_method<T>("blow_code", "orient::slerp_blow_code", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_code(p, q, t); }));
  v.push_back(orient_method<T>("kapoulkine_k0", "orient::slerp_kapoulkine_k0", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0(p, q, t); }));
  v.push_back(orient_method<T>("kapoulkine_k1", "orient::slerp_kapoulkine_k1", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1(p, q, t); }));
  v.push_back(orient_method<T>("kapoulkine_k2", "orient::slerp_kapoulkine_k2", unit,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2(p, q, t); }));
  v.push_back(orient_method<T>("eberly_1", "orient::slerp_eberly<1, paper2011>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<1, orient::EberlyLambda::paper2011>(p, q, t); }));
  v.push_back(orient_method<T>("eberly_4", "orient::slerp_eberly<4, paper2011>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<4, orient::EberlyLambda::paper2011>(p, q, t); }));
  v.push_back(orient_method<T>("eberly_8", "orient::slerp_eberly<8, paper2011>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<8, orient::EberlyLambda::paper2011>(p, q, t); }));
  v.push_back(orient_method<T>("eberly_16", "orient::slerp_eberly<16, paper2011>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<16, orient::EberlyLambda::paper2011>(p, q, t); }));
  v.push_back(orient_method<T>("eberly_revised_8", "orient::slerp_eberly<8, revised2023>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<8, orient::EberlyLambda::revised2023>(p, q, t); }));
  v.push_back(orient_method<T>("eberly_restricted_4", "orient::slerp_eberly_restricted<4>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly_restricted<4>(p, q, t); }));
  v.push_back(orient_method<T>("eberly_restricted_8", "orient::slerp_eberly_restricted<8>", no_norm,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly_restricted<8>(p, q, t); }));
  v.push_back(orient_method<T>("slide46_literal", "orient::slerp_slide46_literal", defective,
      [](const auto& p, const auto& q, const auto& t) { return orient::slerp_slide46_literal(p, q, t); }));
  // clang-format on
  return v;
}

}  // namespace orientcheck::backends
