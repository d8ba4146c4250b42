// orientcheck/tolerance.hpp — the tolerance model of the property catalogue.
//
// One trait per scalar type: every tolerance is a multiple of the type's machine epsilon ε, and
// the factor is chosen and justified beside each property from the operation's conditioning
// and the number of rounded steps it takes (properties/README.md lists them all). Nothing here
// is tuned per library: a backend is held to the tolerance of its own scalar type.
//
// Comparisons:
// - rotations by the angle between them (orient::angle_between, accurate for nearly equal
//   rotations and blind to the sign, so q and −q are equal as rotations), in radians;
// - vectors by relative error with an absolute floor: |got − want| ≤ k·ε·max(|want|, floor),
//   the floor being the size of the inputs the result was computed from (a result that should
//   be 0 is held to k·ε times its inputs' size, not to k·ε·0);
// - scalars the same way.
#pragma once

#include <limits>
#include <sstream>
#include <string>

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include "show.hpp"

namespace orientcheck {

/// The tolerance trait of scalar type T.
template <class T>
struct Tolerance {
  /// Machine epsilon of T.
  static T eps() { return std::numeric_limits<T>::epsilon(); }
  /// k·ε.
  static T ulps(double k) { return T(T(k) * eps()); }
};

/// k·ε of T.
template <class T>
T ulps(double k) {
  return Tolerance<T>::ulps(k);
}

/// The result of a comparison: ok, or a description of the miss with exact values.
struct Verdict {
  bool ok = true;
  std::string why;
  explicit operator bool() const { return ok; }
};

/// got and want stand for the same rotation: the angle between them (both normalized) is at most
/// tol_radians. A zero or non-finite `got` is rejected before anything is normalized: normalizing
/// would turn a zero quaternion into the identity (orient::normalized's defined result) and let
/// a library that returns 0 pass wherever the identity is expected.
template <class T>
Verdict rotations_close(const orient::Quat<T>& got, const orient::Quat<T>& want, const T& tol_radians) {
  if (!orient::isfinite(got)) return {false, "rotation " + exact(got) + " is not finite (expected " + exact(want) + ")"};
  if (got.w == T(0) && got.x == T(0) && got.y == T(0) && got.z == T(0))
    return {false, "rotation " + exact(got) + " is the zero quaternion, which is no rotation (expected " + exact(want) + ")"};
  const T err = orient::angle_between(orient::normalized(got), orient::normalized(want));
  if (err <= tol_radians) return {};
  return {false, "rotation " + exact(got) + " vs " + exact(want) + ": angle " + exact(err) + " rad > " +
                     exact(tol_radians)};
}

/// As rotations_close, for a function that promises a unit quaternion: also | |got| - 1 | <= tol
/// (the same budget: a unit result computed with the rounding that the angle budget allows is
/// unit to that many eps as well, since each rounded step moves the norm and the direction alike).
template <class T>
Verdict unit_rotations_close(const orient::Quat<T>& got, const orient::Quat<T>& want, const T& tol_radians) {
  Verdict v = rotations_close(got, want, tol_radians);
  if (!v.ok) return v;
  const T off = orient::math::abs(T(orient::norm(got) - T(1)));
  if (off <= tol_radians) return {};
  return {false, "rotation " + exact(got) + " promises a unit quaternion, but | |q| - 1 | = " + exact(off) + " > " +
                     exact(tol_radians)};
}

template <class T>
Verdict vectors_close(const orient::Vec3<T>& got, const orient::Vec3<T>& want, const T& tol_relative,
                      const T& floor) {
  const T err = orient::norm(got - want);
  const T bound = T(tol_relative * orient::math::max(orient::norm(want), floor));
  if (err <= bound) return {};
  return {false, "vector " + exact(got) + " vs " + exact(want) + ": |err| " + exact(err) + " > " + exact(bound)};
}

template <class T>
Verdict scalars_close(const T& got, const T& want, const T& tol_relative, const T& floor) {
  const T err = orient::math::abs(T(got - want));
  const T bound = T(tol_relative * orient::math::max(orient::math::abs(want), floor));
  if (err <= bound) return {};
  return {false, "value " + exact(got) + " vs " + exact(want) + ": |err| " + exact(err) + " > " + exact(bound)};
}

/// Quaternions equal as 4-vectors (the sign matters), |got − want| ≤ tol.
template <class T>
Verdict quats_close(const orient::Quat<T>& got, const orient::Quat<T>& want, const T& tol) {
  const T err = orient::norm(got - want);
  if (err <= tol) return {};
  return {false, "quaternion " + exact(got) + " vs " + exact(want) + ": |err| " + exact(err) + " > " + exact(tol)};
}

/// Matrices equal entry-wise, max |got − want| ≤ tol.
template <class T>
Verdict matrices_close(const orient::Mat3<T>& got, const orient::Mat3<T>& want, const T& tol) {
  T err(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) err = orient::math::max(err, orient::math::abs(T(got(i, j) - want(i, j))));
  if (err <= tol) return {};
  return {false, "matrix " + exact(got) + " vs " + exact(want) + ": max|err| " + exact(err) + " > " + exact(tol)};
}

}  // namespace orientcheck

/// Assert a Verdict inside a property; on failure the message carries the exact values.
#define OC_ASSERT(verdict)                                     \
  do {                                                         \
    const ::orientcheck::Verdict oc_verdict_ = (verdict);      \
    if (!oc_verdict_.ok) RC_FAIL(oc_verdict_.why);             \
  } while (false)
