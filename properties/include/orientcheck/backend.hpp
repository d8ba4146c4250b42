// orientcheck/backend.hpp — the contract between the property catalogue and a library.
//
// A backend is a struct that adapts one library at one scalar type to orient's types and
// conventions (Hamilton (w, x, y, z) quaternions, active rotation of column vectors, q1*q0
// applies q0 first, row-major Mat3, radians; see lib/README.md). The catalogue never calls a
// library directly, only these static members, and compares results with orient's own
// functions in the backend's scalar type.
//
// Required:
//   using scalar = T;                          the scalar type the library computes in
//   static constexpr std::string_view name;    "orient", "eigen", ...
//   static std::string version();              the library's version
//
// The members may be static (a plain adapter) or not (Traced<B>, which records into its Trace):
// the catalogue calls them on an object, bk.multiply(a, b).
//
// Optional (capabilities, declared once in capabilities.hpp). A backend that does not define a member lacks that capability, and
// every property that needs it is reported n/a for the backend, never silently skipped:
//   multiply(Quat a, Quat b) -> Quat             Hamilton product a·b (b applied first)
//   conjugate(Quat) -> Quat
//   inverse(Quat) -> Quat                        for any nonzero q
//   normalize(Quat) -> Quat
//   rotate(Quat unit_q, Vec3 p) -> Vec3          the library's vector rotation
//   rotate_sandwich(Quat q, Vec3 p) -> Vec3      an independent q·(0,p)·q⁻¹ evaluation
//   to_matrix(Quat) -> Mat3, from_matrix(Mat3) -> Quat
//   matrix_multiply(Mat3, Mat3) -> Mat3, matrix_apply(Mat3, Vec3) -> Vec3
//   from_axis_angle(Vec3 unit_axis, T angle) -> Quat, to_axis_angle(Quat) -> AxisAngle<T>
//   from_rotation_vector(Vec3) -> Quat, to_rotation_vector(Quat) -> Vec3
//   rotation_between(Vec3 v1, Vec3 v2) -> Quat
//   nearest_rotation(Mat3) -> Mat3, orthonormalize(Mat3) -> Mat3
//   transform_apply / transform_compose / transform_inverse on orient::Transform<T>
//   interpolate_matrices(Mat3 a, Mat3 b, T t) -> Mat3   matrix interpolation by way of axis–angle (slide 15)
//   lerp_matrices(Mat3 a, Mat3 b, T t) -> Mat3          elementwise matrix lerp (slide 13)
//   align_keyframe_signs(std::vector<Quat>&) -> size_t  flip keys to the hemisphere of their predecessor
//   euler_conventions() -> std::vector<EulerConvention<T>>   the sequences the library has
//   interpolators() -> std::vector<Interpolator<T>>          the library's interpolation methods
//   declared_bad_input() -> std::vector<DeclaredBadInput>
//                                               what the library documents for bad input (NaN,
//                                               Inf, zero quaternions, axes and vectors), each
//                                               with its quoted line (below): each becomes a law.
//   checks_bad_input = true                     the backend implements orient's documented
//                                               bad-input behaviour (only orient's core does)
//   library_functions() -> std::map<std::string, std::string>
//                                               for each capability above that the backend
//                                               defines ("multiply", "rotate", ...), the library
//                                               function(s) it calls ("Eigen::Quaternion::operator*").
//                                               The conformance report names these beside every
//                                               failure; every third-party backend has it.
//   api_functions() -> std::vector<ApiFunction>
//                                               every public function of the library that takes
//                                               or returns a rotation (read from its installed
//                                               headers), each either wrapped by a capability or
//                                               listed with the reason it is not (below). The
//                                               conformance report's coverage table counts them.
//   declared_conventions() -> std::vector<DeclaredConvention>
//                                               the conventions the library documents, each with
//                                               the quoted line of its header or documentation
//                                               (below). A failure that such a convention
//                                               explains is reported as a convention note, not as
//                                               a finding.
#pragma once

#include <concepts>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/transform.hpp>
#include <orientcheck/methods/method_info.hpp>

#include "capabilities.hpp"
#include "scalars.hpp"

namespace orientcheck {

using orient::AxisAngle;
using orient::EulerAngles;
using orient::EulerSequence;
using orient::Mat3;
using orient::Quat;
using orient::Transform;
using orient::Vec3;

/// A convention a library documents that differs from orient's, declared by its adapter.
///
/// `key` says what the convention is about; Traced<B> (traced.hpp) tags a library call whose
/// deviation from orient's answer is of that nature with the same key, and the conformance
/// report lists such a failure as a *convention note* (declared here) or a *convention difference*
/// (consistent, same rotation, but not declared), never as a defect. The keys:
///   axis_angle.angle_range    to_axis_angle returns angles outside [0, π] (e.g. [0, 2π))
///   axis_angle.identity_axis  to_axis_angle returns a zero or arbitrary axis for the identity
///   inverse.unit_only         inverse() is the conjugate, i.e. assumes a unit quaternion
///   euler.ranges              Euler angles outside orient's canonical ranges (same rotation);
///                             "euler.ranges[intrinsic xyz]" (orient::name) declares it for one convention only
///   euler.lock                how the angles are split at gimbal lock, or when the lock flag is set
///   rotation_vector.range     rotation vectors (and log) of length > π, or the other branch
///   two_vectors.antiparallel  what rotation_between returns for antiparallel inputs
/// `evidence` is the library's own words: "path/in/the/package:line: quoted text".
struct DeclaredConvention {
  std::string key;
  std::string statement;  // the convention in our words ("angle in [0, 2π)")
  std::string evidence;   // "Eigen/src/Geometry/AngleAxis.h:52: ... the angle is in [0, pi]"
};

/// One public rotation function of a library (a function that takes or returns a quaternion,
/// rotation matrix, Euler or fixed angles, axis–angle, rotation vector, two-vector rotation,
/// interpolation, look-at or transform decomposition), as its adapter inventories it from the
/// installed headers. Either `wrapped_by` names what calls it — a capability of this header
/// ("multiply", "to_matrix", ...), "interpolate[<method>]", "euler.to_quat[<orient convention
/// name>]" or "euler.from_quat[<...>]" — or `reason` says why no law can check it (e.g. "degrees
/// wrapper of X", "needs a scene graph", "a 4×4 affine overload of X, same code path").
struct ApiFunction {
  std::string function;    // "cv::Quat<T>::toRotMat3x3"
  std::string header;      // "opencv4/opencv2/core/quaternion.hpp:512" (path under /usr/include)
  /// capability, "interpolate[<name>]", "euler.to_quat[<sequence>]" / "euler.from_quat[<sequence>]",
  /// or empty; for one function that stands for a family of conventions (the axis order an
  /// argument), a pattern with '*' for the axis letters: "euler.from_quat[intrinsic *]" (" #2"
  /// after it for a second convention of the same sequences); several, separated by "; ", for
  /// one function behind several conventions
  std::string wrapped_by;
  std::string reason;      // why not wrapped (empty when wrapped_by is set)
};

/// A class of bad input (lib/README.md, "Bad input"): what the bad-input probes
/// (bad_input_probes.hpp) feed a library function.
enum class BadInput {
  zero_quaternion,        // (±0, ±0, ±0, ±0)
  non_finite_quaternion,  // one component NaN, +Inf or −Inf (or all NaN), the others a rotation's
  zero_vector,            // (±0, ±0, ±0), as a vector, an axis or a rotation vector
  non_finite_vector,      // one component NaN, +Inf or −Inf
  non_finite_scalar,      // an angle or interpolation parameter that is NaN, +Inf or −Inf
  zero_matrix,            // every entry ±0
  non_finite_matrix,      // one entry NaN, +Inf or −Inf, the others a rotation matrix's
};

/// What a function returned for a bad input, in the terms a library documents.
enum class BadInputOutcome {
  non_finite,  // some component NaN or ±Inf
  zero,        // every component 0 (a zero quaternion, vector or matrix; an axis–angle of zero axis and angle)
  identity,    // the identity rotation (±(1, 0, 0, 0), the identity matrix, angle 0 with a finite axis)
  finite,      // any other finite value
};

/// A library's documented result for one function and one class of bad input, declared by its
/// adapter with the quoted line of the library's header or documentation (as DeclaredConvention).
/// The catalogue turns each declaration into a law, `bad_input.documented.<input>[<function>]`, that holds
/// the library to what it documents; a function's behaviour for bad input that no declaration
/// covers is surveyed and listed in the conformance report as a note, not judged.
/// `function` is a capability of this header ("normalize", "inverse", "from_axis_angle", ...),
/// or "interpolate[<method>]" / "euler.to_quat[<orient convention name>]" /
/// "euler.from_quat[<orient convention name>]".
struct DeclaredBadInput {
  std::string function;
  BadInput input;
  BadInputOutcome outcome;
  std::string evidence;  // "path:line: quoted text", as DeclaredConvention::evidence
};

/// One Euler-angle convention as a library provides it, mapped onto orient's EulerSequence.
template <class T>
struct EulerConvention {
  EulerSequence sequence;                                   // what the library's angles mean in orient's terms
  std::string functions;                                    // the library functions, for the report
  std::function<Quat<T>(const EulerAngles<T>&)> to_quat;    // angles (orient's order) → rotation
  std::function<EulerAngles<T>(const Quat<T>&)> from_quat;  // rotation → angles (orient's order); may be empty
  bool canonical_ranges = true;  // returns angles in orient's canonical ranges (lib/README.md)
  bool reports_gimbal_lock = false;
  std::function<bool(const Quat<T>&)> gimbal_lock;  // the library's own lock flag, if it has one
};

/// What an interpolation method promises, which decides the laws it is held to.
/// What an interpolation method does in exact arithmetic (normalizes, shortest path, exact slerp,
/// symmetric, monotone, endpoints, linear blend, known defects): the method catalogue's Traits
/// (methods/include/orientcheck/methods/method_info.hpp), which documents each field. The laws
/// that apply to a method follow from them.
using InterpolatorTraits = methods::Traits;

/// One interpolation method: result = f(p, q, t) for unit p, q and t ∈ [0, 1].
template <class T>
struct Interpolator {
  std::string name;       // "slerp", "nlerp", "blow_article", ...
  std::string functions;  // the library functions it calls, for the report
  InterpolatorTraits traits;
  std::function<Quat<T>(const Quat<T>&, const Quat<T>&, const T&)> fn;
  /// The same method evaluated in Reference precision (for orient's own methods: the same
  /// template instantiated for Reference). Its distance from exact slerp is the method's
  /// approximation error in exact arithmetic at that very input, which the deviation law allows
  /// on top of a rounding allowance. Empty for a method that claims to be exact slerp (then
  /// the allowance is rounding only).
  std::function<Quat<ReferenceFor<T>>(const Quat<ReferenceFor<T>>&, const Quat<ReferenceFor<T>>&,
                                      const ReferenceFor<T>&)>
      exact;
};

// ---- detection of the backend's declarations (its capabilities: capabilities.hpp) ----
// clang-format off
template <class B> concept HasLibraryFunctions = requires { { B::library_functions() } -> std::convertible_to<std::map<std::string, std::string>>; };
template <class B> concept HasDeclaredConventions = requires { { B::declared_conventions() } -> std::convertible_to<std::vector<DeclaredConvention>>; };
template <class B> concept HasApiFunctions = requires { { B::api_functions() } -> std::convertible_to<std::vector<ApiFunction>>; };
template <class B> concept HasDeclaredBadInput = requires { { B::declared_bad_input() } -> std::convertible_to<std::vector<DeclaredBadInput>>; };
template <class B> concept ChecksBadInput = requires { requires B::checks_bad_input; };
// clang-format on

}  // namespace orientcheck
