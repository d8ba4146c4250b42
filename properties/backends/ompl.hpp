// properties/backends/ompl.hpp — the Open Motion Planning Library, OMPL 1.5.2 (Debian libompl-dev,
// headers /usr/include/ompl-1.5, code in libompl.so.16) as a backend of the catalogue.
//
// OMPL is a motion planner, not a rotation library: its only 3D rotation type is the state of
// ompl::base::SO3StateSpace, a unit quaternion, and the only functions that compute with one are
// the state space's metric, interpolation and bound enforcement, StateType::setAxisAngle, and the
// random samplers. There is no quaternion product, no vector rotation, no matrix, no Euler
// conversion and no inverse in OMPL's public API (the quaternion product used by the samplers,
// quaternionProduct in SO3StateSpace.cpp, is file-local and not installed). Scalar type: double
// only (SO3StateSpace.h:99-109 `double x; double y; double z; double w;`, and every member takes
// and returns double), so there is one backend, OmplBackend<double>.
//
// Line numbers below are those of the installed 1.5.2 headers, paths relative to
// /usr/include/ompl-1.5. The function bodies live in libompl.so (SO3StateSpace.cpp is not
// installed); what they do was established numerically against the installed library, as said
// at each member, and the adapter test pins it.
//
// OMPL's conventions, mapped onto orient's (lib/README.md):
//   * storage: ompl/base/spaces/SO3StateSpace.h:99-109 declares the members in the order
//     x ("X component of quaternion vector"), y, z, w ("scalar component of quaternion"), and
//     SO3StateSpace::getValueAddressAtIndex(state, i) (:153) returns x, y, z, w for i = 0..3
//     (pinned in the adapter test): REAL PART LAST in memory. The adapter reads and writes the
//     named members only, so the order never matters here.
//   * axis–angle: StateType::setAxisAngle(ax, ay, az, angle) (:93-94, "Set the quaternion from
//     axis-angle representation.  The angle is given in radians.") gives (cos θ/2, sin θ/2 · r̂)
//     with r̂ the axis divided by its norm (observed: (0, 0, 3) gives the same quaternion as
//     (0, 0, 1)); an axis of norm below 1e-9 gives the identity (observed). This is orient's
//     quat_from_axis_angle. Hamilton vs JPL and active vs passive cannot be told from OMPL: it has
//     no product and no vector rotation, and the metric and slerp are the same formulas in every
//     convention; the (cos θ/2, +sin θ/2 · r̂) of setAxisAngle is orient's active,
//     counter-clockwise reading of (r̂, θ), which is all a law can see.
//   * metric: SO3StateSpace::distance (:141; the class comment, :79-81: "The distance between
//     states is the angle between quaternions and interpolation is done with slerp.") returns
//     acos|p·q|, the angle between the quaternions on S³ with the sign of q ignored, in
//     [0, π/2] (getMaximumExtent() = π/2, :125): HALF of orient::angle_between, which is the
//     rotation angle. backend.hpp has no capability for a rotation distance, so it is not
//     wrapped (api_functions() says so); the adapter test pins distance = angle_between / 2.
//   * interpolation: SO3StateSpace::interpolate(from, to, t, state) (:145) is the slerp of the
//     class comment; it negates the weight of `to` when p·q < 0, so it takes the short arc (the
//     result at t = 1 is −to). Mapped as the interpolator "slerp" (interpolators()).
//   * normalization: SO3StateSpace::enforceBounds(state) (:129; StateSpace.h:296-297: "Bring the
//     state within the bounds of the state space.") brings a quaternion to unit norm (the
//     bounds of SO(3), satisfiesBounds :131, being |norm − 1| < 1e-9, observed). Mapped as
//     normalize.
//   * angles: radians (:93).
// Assertions: libompl.so is built WITHOUT NDEBUG. SO3StateSpace::interpolate asserts that both
// quaternions have |norm − 1| < 1e-9 and aborts the process otherwise (observed:
// "SO3StateSpace.cpp:292: ... Assertion `fabs(norm(static_cast<const StateType *>(to)) - 1.0) <
// MAX_QUATERNION_NORM_ERROR' failed."); distance has a BOOST_ASSERT_MSG of the same condition.
// The adapter does not guard against it: the conformance command isolates such crashes in its
// bad-input survey, but not in a property: the law robust.interpolate[slerp] (near-unit inputs,
// norms 1 + d) aborts the whole conformance run, which therefore has to be given a --properties
// list without it (reported to the integrator).
// Capabilities OMPL lacks (n/a in the report): multiply, conjugate, inverse, rotate,
// rotate_sandwich, to_matrix / from_matrix, matrix_multiply / matrix_apply, to_axis_angle,
// rotation vectors, rotation_between, nearest_rotation / orthonormalize, transforms
// (SE3StateSpace is a compound (R³, SO(3)) state without apply/compose/inverse), matrix
// interpolation, keyframe alignment, and Euler conventions (RNG::eulerRPY only draws random
// angles, it converts nothing).
#pragma once

#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/config.h>

#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace ompl_detail {

using OmplQuat = ompl::base::SO3StateSpace::StateType;

/// orient (w, x, y, z) → an SO3StateSpace state, by the named members (SO3StateSpace.h:99-109).
inline void to_ompl(const Quat<double>& q, OmplQuat& s) {
  s.x = q.x;
  s.y = q.y;
  s.z = q.z;
  s.w = q.w;
}
inline Quat<double> from_ompl(const OmplQuat& s) { return Quat<double>{s.w, s.x, s.y, s.z}; }

/// One SO3StateSpace for all calls. Its members used here (distance, interpolate,
/// enforceBounds) are const and read no mutable member, so one instance serves every thread;
/// constructing one per call would take StateSpace's global name lock each time.
inline const ompl::base::SO3StateSpace& so3() {
  static const ompl::base::SO3StateSpace space;
  return space;
}

}  // namespace ompl_detail

template <class T>
struct OmplBackend {
  static_assert(std::is_same_v<T, double>, "OMPL's SO3StateSpace computes in double only (SO3StateSpace.h:99-109)");
  using scalar = T;
  static constexpr std::string_view name = "ompl";
  // ompl/config.h:43-45 OMPL_MAJOR_VERSION / OMPL_MINOR_VERSION / OMPL_PATCH_VERSION (OMPL_VERSION,
  // :40, is the empty string "" in the Debian build, so the three numbers are used).
  static std::string version() {
    return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
           std::to_string(OMPL_PATCH_VERSION);
  }

  // SO3StateSpace::enforceBounds(State*) (SO3StateSpace.h:129), in place on a copy. Observed: a
  // quaternion of norm below 1e-3 becomes the identity (not q/|q|), NaN stays NaN.
  static Quat<T> normalize(const Quat<T>& q) {
    ompl_detail::OmplQuat s;
    ompl_detail::to_ompl(q, s);
    ompl_detail::so3().enforceBounds(&s);
    return ompl_detail::from_ompl(s);
  }
  // SO3StateSpace::StateType::setAxisAngle(ax, ay, az, angle) (SO3StateSpace.h:94): the axis is
  // passed as given (OMPL divides it by its norm itself).
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    ompl_detail::OmplQuat s;
    s.setAxisAngle(axis.x, axis.y, axis.z, angle);
    return ompl_detail::from_ompl(s);
  }

  static std::vector<Interpolator<T>> interpolators();

  /// The OMPL function behind each capability (the interpolator carries its own).
  static std::map<std::string, std::string> library_functions() {
    return {{"normalize", "ompl::base::SO3StateSpace::enforceBounds(State*)"},
            {"from_axis_angle", "ompl::base::SO3StateSpace::StateType::setAxisAngle(ax, ay, az, angle)"}};
  }

  /// The conventions OMPL documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none that has a key of backend.hpp. Considered: the metric, "The distance between states is
  /// the angle between quaternions" (SO3StateSpace.h:79-80), i.e. half of orient's rotation angle,
  /// with getMaximumExtent() = π/2 — documented and different from orient's angle_between, but no
  /// capability of backend.hpp calls distance, so there is nothing to declare it for (the
  /// adapter test pins it; the report proposes a capability); the storage order x, y, z, w
  /// (SO3StateSpace.h:99-109), which the named members make invisible; setAxisAngle's radians
  /// (SO3StateSpace.h:93), orient's unit. OMPL documents no axis–angle extraction, no inverse, no
  /// Euler angles and no two-vector rotation, so none of the other keys applies.
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }

  // declared_bad_input(): none. OMPL's headers say nothing about a zero, non-unit or non-finite
  // quaternion or axis (StateSpace.h:296-297 "Bring the state within the bounds of the state
  // space." is the whole of enforceBounds' contract); what the library does is surveyed.

  static std::vector<ApiFunction> api_functions();
};

// Interpolator: SO3StateSpace::interpolate(from, to, t, state) (SO3StateSpace.h:145; the class
// comment, :80-81, "interpolation is done with slerp"). Observed: the weights are
// sin((1 − t)θ)/sin θ and ±sin(tθ)/sin θ with θ = acos|p·q| (the distance) and the sign of the
// second negated when p·q < 0 (short arc; the midpoint of (id, −Rz(90°)) is Rz(45°) with w > 0),
// the exact slerp of the class comment: normalizes, shortest_path, exact_slerp, symmetric,
// monotone, endpoints. When θ is 0 — which the library's distance returns for |p·q| > 1 − 1e-9,
// rotations closer than about 8.9e-5 rad — it returns `from` for every t (observed: for
// Rz(8e-5) the result at t = 1 is the identity): a finding the endpoint and deviation laws are
// to show, not a declared trait. Inputs with |norm − 1| >= 1e-9 abort (see the header comment).
// exact is empty: the method claims to be exact slerp (allowance: rounding only).
template <class T>
std::vector<Interpolator<T>> OmplBackend<T>::interpolators() {
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = "ompl::base::SO3StateSpace::interpolate(from, to, t, state)";
  m.traits = InterpolatorTraits{};
  m.traits.exact_slerp = true;
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    ompl_detail::OmplQuat from, to, out;
    ompl_detail::to_ompl(p, from);
    ompl_detail::to_ompl(q, to);
    ompl_detail::so3().interpolate(&from, &to, t, &out);
    return ompl_detail::from_ompl(out);
  };
  return {m};
}

// Every public function of OMPL 1.5.2 that takes or returns a 3D rotation (grep of
// /usr/include/ompl-1.5 for SO3, SE3, quaternion, rotation, euler, rpy), plus the planar SO(2)
// ones, each wrapped or with the reason no law of the catalogue can check it.
template <class T>
std::vector<ApiFunction> OmplBackend<T>::api_functions() {
  const std::string so3 = "ompl-1.5/ompl/base/spaces/SO3StateSpace.h:";
  const std::string se3 = "ompl-1.5/ompl/base/spaces/SE3StateSpace.h:";
  const std::string so2 = "ompl-1.5/ompl/base/spaces/SO2StateSpace.h:";
  const std::string se2 = "ompl-1.5/ompl/base/spaces/SE2StateSpace.h:";
  const std::string ss = "ompl-1.5/ompl/base/StateSpace.h:";
  const std::string ode = "ompl-1.5/ompl/extensions/ode/OpenDEStateSpace.h:";
  const std::string rng = "ompl-1.5/ompl/util/RandomNumbers.h:";
  const std::string planar = "a planar rotation (one angle about z); the catalogue's laws are stated on 3D rotations";
  return {
      // SO3StateSpace: the wrapped ones.
      {"ompl::base::SO3StateSpace::StateType::setAxisAngle(ax, ay, az, angle)", so3 + "94", "from_axis_angle", ""},
      {"ompl::base::SO3StateSpace::enforceBounds(State*)", so3 + "129", "normalize", ""},
      {"ompl::base::SO3StateSpace::interpolate(from, to, t, state)", so3 + "145", "interpolate[slerp]", ""},
      // SO3StateSpace: the metric and predicates.
      {"ompl::base::SO3StateSpace::distance(state1, state2)", so3 + "141", "",
       "the angle metric acos|p·q| (half of orient's angle_between, in [0, pi/2]); backend.hpp has no capability "
       "for a rotation distance (one is proposed); pinned by the adapter test"},
      {"ompl::base::SO3StateSpace::equalStates(state1, state2)", so3 + "143", "",
       "a predicate (the distance below machine epsilon); no capability, same arc length as distance"},
      {"ompl::base::SO3StateSpace::satisfiesBounds(state)", so3 + "131", "",
       "a predicate (|norm - 1| < 1e-9, observed); no capability of backend.hpp tests a unit check"},
      {"ompl::base::SO3StateSpace::norm(const StateType*)", so3 + "121", "",
       "the quaternion norm (returns exactly 1.0 when |norm^2 - 1| <= epsilon); backend.hpp has no norm capability"},
      {"ompl::base::SO3StateSpace::getMaximumExtent()", so3 + "125", "",
       "a constant, pi/2, the bound of distance; pinned by the adapter test"},
      {"ompl::base::SO3StateSpace::getMeasure()", so3 + "127", "", "a constant (pi^2), the measure of the space"},
      {"ompl::base::SO3StateSpace::StateType::setIdentity()", so3 + "97", "",
       "sets the constant (x, y, z, w) = (0, 0, 0, 1); no input for a law; pinned by the adapter test"},
      // SO3StateSpace: storage and bookkeeping.
      {"ompl::base::SO3StateSpace::copyState(destination, source)", so3 + "133", "", "a component copy, no computation"},
      {"ompl::base::SO3StateSpace::serialize / deserialize (2 functions)", so3 + "137", "",
       "a byte copy of (x, y, z, w), no computation"},
      {"ompl::base::SO3StateSpace::getValueAddressAtIndex(state, index)", so3 + "153", "",
       "the storage order x, y, z, w (index 0..3); pinned by the adapter test"},
      {"ompl::base::SO3StateSpace::allocState / freeState (2 functions)", so3 + "149", "",
       "allocation of an SO(3) state, no computation"},
      {"ompl::base::SO3StateSpace::printState(state, out)", so3 + "155", "", "text output of (x, y, z, w)"},
      {"ompl::base::SO3StateSpace::registerProjections()", so3 + "159", "",
       "registers the default projection of a state onto (x, y, z) for the planners' grids; no rotation result"},
      // SO3StateSampler: random.
      {"ompl::base::SO3StateSampler::sampleUniform(state)", so3 + "55", "",
       "random sampling (RNG::quaternion); uniformity is a statistical property no law of the catalogue checks"},
      {"ompl::base::SO3StateSampler::sampleUniformNear(state, near, distance)", so3 + "64", "",
       "random sampling in a ball about a state; a statistical property, no law"},
      {"ompl::base::SO3StateSampler::sampleGaussian(state, mean, stdDev)", so3 + "75", "",
       "random Gaussian sampling about a state; a statistical property, no law"},
      {"ompl::base::SO3StateSpace::allocDefaultStateSampler()", so3 + "147", "",
       "returns an SO3StateSampler (random sampling, above)"},
      {"ompl::RNG::quaternion(double value[4])", rng + "119", "",
       "a uniformly random unit quaternion (x, y, z, w); a statistical property, no law"},
      {"ompl::RNG::eulerRPY(double value[3])", rng + "123", "",
       "random roll-pitch-yaw angles in (-pi, pi]; draws numbers, converts no rotation"},
      // SE3StateSpace: the rotation is an SO3StateSpace component.
      {"ompl::base::SE3StateSpace::StateType::rotation() (2 overloads)", se3 + "77", "",
       "an accessor of the stored SO3 component (*as<SO3StateSpace::StateType>(1)), no computation"},
      {"ompl::base::SE3StateSpace interpolate (CompoundStateSpace::interpolate)", ss + "710", "",
       "calls SO3StateSpace::interpolate on the rotation component (interpolate[slerp]), same code path"},
      {"ompl::base::SE3StateSpace distance (CompoundStateSpace::distance)", ss + "694", "",
       "the weighted sum of the R^3 distance and SO3StateSpace::distance, whose reason is above"},
      {"ompl::base::SE3StateSpace enforceBounds (CompoundStateSpace::enforceBounds)", ss + "682", "",
       "calls SO3StateSpace::enforceBounds on the rotation component (normalize), same code path"},
      // OpenDE extension.
      {"ompl::control::OpenDEStateSpace::StateType::getBodyRotation(body) (2 overloads)", ode + "97", "",
       "an accessor of a body's stored SO3 component, no computation"},
      {"ompl::control::OpenDEStateSpace::readState / writeState (2 functions)", ode + "194", "",
       "copy body orientations from / to an OpenDE world; needs a running physics world"},
      {"ompl::control::OpenDEStateSpace::interpolate(from, to, t, state)", ode + "214", "",
       "the compound interpolation of the bodies' components (SO3StateSpace::interpolate for each orientation), same "
       "code path"},
      // SO(2) and SE(2): planar.
      {"ompl::base::SO2StateSpace::interpolate(from, to, t, state)", so2 + "112", "", planar},
      {"ompl::base::SO2StateSpace::distance(state1, state2)", so2 + "108", "", planar},
      {"ompl::base::SO2StateSpace::enforceBounds(state)", so2 + "95", "", planar},
      {"ompl::base::SO2StateSpace::StateType::setIdentity()", so2 + "71", "", planar},
      {"ompl::base::SE2StateSpace::StateType::getYaw / setYaw (2 functions)", se2 + "73", "", planar},
  };
}

}  // namespace orientcheck::backends
