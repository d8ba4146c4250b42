// orientcheck/capabilities.hpp — the one list of a backend's capabilities.
//
// Every optional member of a backend (backend.hpp documents each one's meaning) is declared
// once, in ORIENTCHECK_CAPABILITIES below, with its parameter types. From that list follow:
//   * the concepts HasMultiply<B>, HasToMatrix<B>, ... that detect a static adapter's members;
//   * the Capability enumeration and each capability's name (the names the conformance report,
//     library_functions() and ApiFunction::wrapped_by use);
//   * the type-erased table BackendTable<T> (erased_backend.hpp): one std::function per
//     capability, empty when the backend lacks it, through which the catalogue — compiled once
//     per scalar type — calls every backend;
//   * the check that Traced<B> (traced.hpp) records every capability B has.
// Adding a capability is one line here, its law(s) in catalogue/, and its traced member.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/transform.hpp>

namespace orientcheck {

template <class T>
struct EulerConvention;
template <class T>
struct Interpolator;

// X(name, Concept, result, parameter types...): the member `name` of a backend of scalar T,
// detected by the concept Has<Concept>.
// clang-format off
#define ORIENTCHECK_CAPABILITIES(X) \
  X(multiply, Multiply, Quat<T>, const Quat<T>&, const Quat<T>&) \
  X(conjugate, Conjugate, Quat<T>, const Quat<T>&) \
  X(inverse, Inverse, Quat<T>, const Quat<T>&) \
  X(normalize, Normalize, Quat<T>, const Quat<T>&) \
  X(rotate, Rotate, Vec3<T>, const Quat<T>&, const Vec3<T>&) \
  X(rotate_sandwich, RotateSandwich, Vec3<T>, const Quat<T>&, const Vec3<T>&) \
  X(to_matrix, ToMatrix, Mat3<T>, const Quat<T>&) \
  X(from_matrix, FromMatrix, Quat<T>, const Mat3<T>&) \
  X(matrix_multiply, MatrixMultiply, Mat3<T>, const Mat3<T>&, const Mat3<T>&) \
  X(matrix_apply, MatrixApply, Vec3<T>, const Mat3<T>&, const Vec3<T>&) \
  X(from_axis_angle, FromAxisAngle, Quat<T>, const Vec3<T>&, const T&) \
  X(to_axis_angle, ToAxisAngle, AxisAngle<T>, const Quat<T>&) \
  X(from_rotation_vector, FromRotationVector, Quat<T>, const Vec3<T>&) \
  X(to_rotation_vector, ToRotationVector, Vec3<T>, const Quat<T>&) \
  X(rotation_between, RotationBetween, Quat<T>, const Vec3<T>&, const Vec3<T>&) \
  X(nearest_rotation, NearestRotation, Mat3<T>, const Mat3<T>&) \
  X(orthonormalize, Orthonormalize, Mat3<T>, const Mat3<T>&) \
  X(transform_apply, TransformApply, Vec3<T>, const Transform<T>&, const Vec3<T>&) \
  X(transform_compose, TransformCompose, Transform<T>, const Transform<T>&, const Transform<T>&) \
  X(transform_inverse, TransformInverse, Transform<T>, const Transform<T>&) \
  X(interpolate_matrices, MatrixInterpolation, Mat3<T>, const Mat3<T>&, const Mat3<T>&, const T&) \
  X(lerp_matrices, MatrixLerp, Mat3<T>, const Mat3<T>&, const Mat3<T>&, const T&) \
  X(align_keyframe_signs, KeyframeAlignment, std::size_t, std::vector<Quat<T>>&) \
  X(euler_conventions, Euler, std::vector<EulerConvention<T>>) \
  X(interpolators, Interpolators, std::vector<Interpolator<T>>)
// clang-format on

using orient::AxisAngle;
using orient::Mat3;
using orient::Quat;
using orient::Transform;
using orient::Vec3;

/// The capabilities, in the order of the list, then checks_bad_input: not a member function but
/// the flag that a backend implements orient's documented bad-input contract (backend.hpp).
enum class Capability : unsigned {
#define ORIENTCHECK_CAPABILITY_ENUM(name, ...) name,
  ORIENTCHECK_CAPABILITIES(ORIENTCHECK_CAPABILITY_ENUM)
#undef ORIENTCHECK_CAPABILITY_ENUM
  checks_bad_input,
};

inline constexpr std::size_t capability_count = static_cast<std::size_t>(Capability::checks_bad_input) + 1;

/// The capability names, as backend.hpp spells them ("multiply", "to_matrix", ...).
inline constexpr std::array<std::string_view, capability_count> capability_names{
#define ORIENTCHECK_CAPABILITY_NAME(name, ...) #name,
    ORIENTCHECK_CAPABILITIES(ORIENTCHECK_CAPABILITY_NAME)
#undef ORIENTCHECK_CAPABILITY_NAME
    "checks_bad_input",
};

constexpr std::string_view capability_name(Capability c) { return capability_names[static_cast<std::size_t>(c)]; }

/// The parameter types of each capability for scalar T, as type lists.
template <class... P>
struct parameter_types {};
template <class T>
struct capability_signatures {
#define ORIENTCHECK_CAPABILITY_SIGNATURE(name, Concept, R, ...) using name = parameter_types<__VA_ARGS__>;
  ORIENTCHECK_CAPABILITIES(ORIENTCHECK_CAPABILITY_SIGNATURE)
#undef ORIENTCHECK_CAPABILITY_SIGNATURE
};

// ---- capability detection: Has<Concept><B> ------------------------------------------------------
namespace capability_detail {
#define ORIENTCHECK_CAPABILITY_DETECT(name, Concept, R, ...)                  \
  template <class B, class... P>                                              \
  constexpr bool has_##name(parameter_types<P...>) {                          \
    return requires(const B& b, P... p) { b.name(p...); };                    \
  }
ORIENTCHECK_CAPABILITIES(ORIENTCHECK_CAPABILITY_DETECT)
#undef ORIENTCHECK_CAPABILITY_DETECT
}  // namespace capability_detail

#define ORIENTCHECK_CAPABILITY_CONCEPT(name, Concept, R, ...)                                                 \
  template <class B>                                                                                         \
  concept Has##Concept = requires { typename B::scalar; } &&                                                 \
      capability_detail::has_##name<B>(typename capability_signatures<typename B::scalar>::name{});
ORIENTCHECK_CAPABILITIES(ORIENTCHECK_CAPABILITY_CONCEPT)
#undef ORIENTCHECK_CAPABILITY_CONCEPT

/// The three transform members together (the transform laws need all three).
template <class B>
concept HasTransforms = HasTransformApply<B> && HasTransformCompose<B> && HasTransformInverse<B>;

}  // namespace orientcheck
