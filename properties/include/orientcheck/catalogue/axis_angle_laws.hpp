// orientcheck/catalogue/axis_angle_laws.hpp — axis–angle and rotation-vector forms: their
// definition, round trips in both directions, accuracy where the textbook formulas fail (angles
// down to the subnormal range, where acos(w) loses half the digits, and angles near π, where
// dividing by sin θ loses the axis), the matrix path and composition about one axis.
//
// Conventions (lib/README.md): the unit quaternion of (unit axis a, angle θ) is
// (cos θ/2, sin θ/2 · a); the canonical axis–angle of a rotation has θ ∈ [0, π] and a unit axis;
// a rotation vector is θ·a with |r| ≤ π in canonical form.
//
// Tolerance ledger (ε = machine epsilon of the backend's scalar):
// - from_axis_angle: θ/2 is exact (unless θ is subnormal), cos and sin round once each, and each
//   component of v = sin(θ/2)·a is one product: v carries RELATIVE errors of about 2ε per
//   component, w one rounding; as a rotation, within 4ε of the exact one (observed ≤ 1.5ε).
// - to_axis_angle (atan2 form): |v| (2ε relative), θ = 2·atan2(|v|, |w|) (the relative errors of
//   both arguments pass to θ without amplification at every θ, plus atan2's own rounding), axis =
//   v/|v| (1ε per component): θ to about 4ε relative, the axis to about 3ε.
// - conditioning of the axis: v/|v| moves by |δv|/|v| = |δv|/sin(θ/2). For relative errors in v
//   (the products above) that is just their size; only absolute errors are amplified by
//   1/sin(θ/2): below the normal range every product rounds to the subnormal spacing s_min (the
//   smallest subnormal, or the smallest normal for a type without subnormals), an absolute error.
// Each law states the largest error observed over 20000 cases per type (several seeds) in float,
// double, long double and MPFR-100; the factors leave 2 to 5 times that.
#pragma once

#include <cstddef>
#include <limits>
#include <string>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../reference.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {
namespace axis_angle_detail {

/// The absolute spacing of T's smallest numbers: the smallest subnormal, or the smallest normal
/// for a type without subnormals (MPFR). Products that land there carry absolute, not relative,
/// rounding errors of half this.
template <class T>
T subnormal_step() {
  if constexpr (std::numeric_limits<T>::has_denorm == std::denorm_present) {
    return std::numeric_limits<T>::denorm_min();
  } else {
    return (std::numeric_limits<T>::min)();
  }
}

/// The largest T below the true π: the nearest T to π if it is below π (double), else the one
/// before it (float, whose nearest T to π is above π). cos(x/2) > 0 decides it (x/2 is exact
/// and cos is accurate near π/2).
template <class T>
T pi_below() {
  const T p = orient::pi<T>();
  return orient::math::cos(T(p / T(2))) > T(0) ? p : gen::advance_ulps(p, -1);
}

/// An angle θ ∈ (0, π) for the round trips: generic in [1e-3, π − 1e-3] (weight 2), tiny down to
/// the subnormal range (1), or π − tiny, at most the largest T below π (1). Every draw is named
/// after `name`, the angle's name in the law, so a counterexample says which kind it drew.
template <class T>
T draw_open_angle(const std::string& name) {
  const T p = orient::pi<T>();
  switch (*gen::uniform_int<int>(0, 3).as(name + " kind (0, 1 generic, 2 tiny, 3 pi - tiny)")) {
    case 0:
    case 1: return gen::draw(gen::real_in<T>(T(1e-3), T(p - T(1e-3))), name);
    case 2: return gen::draw(gen::tiny_angle<T>(), name);
    default: return orient::math::min(T(p - gen::draw(gen::tiny_angle<T>(), "pi - " + name)), pi_below<T>());
  }
}

/// Any angle for the forward laws: generic in [−π, π] (weight 3), ±tiny (1), ±(π − tiny) or ±π
/// (1), a multiple k·π/2 with k ∈ [−8, 8] (1), or generic in [−4π, 4π] (1). Named after `name`.
template <class T>
T draw_any_angle(const std::string& name) {
  const T p = orient::pi<T>();
  const bool negative = *gen::uniform_int<int>(0, 1).as("sign of " + name + " (0 +, 1 -; kinds 3 and 4 only)") == 1;
  T a(0);
  switch (*gen::uniform_int<int>(0, 6).as(name + " kind (0-2 in [-pi, pi], 3 +-tiny, 4 +-(pi - tiny), 5 k pi/2, "
                                           "6 in [-4 pi, 4 pi])")) {
    case 0:
    case 1:
    case 2: return gen::draw(gen::real_in<T>(T(-p), p), name);
    case 3: a = gen::draw(gen::tiny_angle<T>(), "|" + name + "|"); break;
    case 4: a = T(p - gen::draw(gen::tiny_angle<T>(), "pi - |" + name + "|")); break;
    case 5: return T(T(*gen::uniform_int<int>(-8, 8).as("k (" + name + " = k pi/2)")) * p / T(2));
    default: return gen::draw(gen::real_in<T>(T(T(-4) * p), T(T(4) * p)), name);
  }
  return negative ? T(-a) : a;
}

/// Tag the class of an angle.
template <class T>
void tag_angle(const T& theta) {
  const T a = orient::math::abs(theta);
  const T p = orient::pi<T>();
  if (a == T(0)) {
    RC_TAG("angle: zero");
  } else if (a < (std::numeric_limits<T>::min)()) {
    RC_TAG("angle: subnormal");
  } else if (a < orient::math::sqrt(orient::eps<T>())) {
    RC_TAG("angle: tiny (< sqrt(eps))");
  } else if (a < T(1e-3)) {
    RC_TAG("angle: small (< 1e-3)");
  } else if (orient::math::abs(T(a - p)) < T(1e-3)) {
    RC_TAG("angle: near pi");
  } else if (a > p) {
    RC_TAG("angle: beyond pi");
  } else {
    RC_TAG("angle: generic");
  }
}

/// Tag the class of an axis: an exact coordinate axis, one tilted from it by less than 1e-3, or
/// generic.
template <class T>
void tag_axis(const Vec3<T>& a) {
  const int zeros = (a.x == T(0)) + (a.y == T(0)) + (a.z == T(0));
  const T big = orient::math::max(orient::math::abs(a.x), orient::math::max(orient::math::abs(a.y), orient::math::abs(a.z)));
  if (zeros == 2) {
    RC_TAG("axis: exact coordinate axis");
  } else if (T(T(1) - big) < T(1e-6)) {
    RC_TAG("axis: nearly a coordinate axis");
  } else {
    RC_TAG("axis: generic");
  }
}

/// Rodrigues' rotation of p by θ about the unit axis a, computed in T with orient's vector
/// operations: p cos θ + (a × p) sin θ + a (a·p)(1 − cos θ), with 1 − cos θ = 2 sin²(θ/2).
template <class T>
Vec3<T> rodrigues(const Vec3<T>& a, const T& theta, const Vec3<T>& p) {
  const T c = orient::math::cos(theta), s = orient::math::sin(theta);
  const T sh = orient::math::sin(T(theta / T(2)));
  const T one_minus_c = T(T(2) * sh * sh);
  return c * p + s * orient::cross(a, p) + T(orient::dot(a, p) * one_minus_c) * a;
}

inline void require(const Verdict& v, const std::string& context) {
  if (!v.ok) RC_FAIL(context + ": " + v.why);
}

/// A rotation-vector length: in (0, pi) (weight 1), tiny down to subnormal (1), pi minus a tiny
/// amount (1), beyond pi up to 3 pi (1), or exactly 0 (1). Drawn exactly (hex in counterexamples),
/// named after `name`.
template <class T>
T draw_rotation_vector_length(const std::string& name) {
  const T p = orient::pi<T>();
  switch (*gen::uniform_int<int>(0, 4).as(name + " kind (0 in (0, pi), 1 tiny, 2 pi - tiny, 3 in [pi, 3 pi], 4 0)")) {
    case 0: return gen::draw(gen::real_in<T>(T(0), p), name);
    case 1: return gen::draw(gen::tiny_angle<T>(), name);
    case 2: return T(p - gen::draw(gen::tiny_angle<T>(), "pi - " + name));
    case 3: return gen::draw(gen::real_in<T>(p, T(T(3) * p)), name);
    default: return T(0);
  }
}

}  // namespace axis_angle_detail

template <class B>
void add_axis_angle_laws(Registry& r) {
  // ---- the definition ------------------------------------------------------------------------
  law<B>(
      r, {Capability::from_axis_angle}, "axis_angle.from_axis_angle_definition",
      "from_axis_angle(a, t) = (cos t/2, sin t/2 a) as a rotation, for unit axes (generic, exact and nearly "
      "coordinate axes) and angles of every size and sign (tiny, near +-pi, multiples of pi/2, beyond 2 pi): "
      "the half angle, the sign of the angle (right-hand rule) and the order (w, x, y, z) are orient's",
      "8 eps (radians): both sides are one rounded cos, sin and three products, 4 eps each as rotations",
      "from_axis_angle", "from_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> a = *gen::axis<T>().as("axis a");
        const T theta = ad::draw_any_angle<T>("angle t");
        ad::tag_angle(theta);
        ad::tag_axis(a);
        const T h = T(theta / T(2));
        const Quat<T> want = Quat<T>::from_parts(orient::math::cos(h), orient::math::sin(h) * a);
        ad::require(rotations_close(bk.from_axis_angle(a, theta), want, ulps<T>(8)),
                    "from_axis_angle(" + exact(a) + ", " + exact(theta) + ")");
      });

  // ---- round trips ---------------------------------------------------------------------------
  law<B>(
      r, {Capability::from_axis_angle, Capability::to_axis_angle}, "axis_angle.quat_roundtrip",
      "from_axis_angle(to_axis_angle(q)) = q as rotations, for every class of rotation: uniform, near "
      "identity down to subnormal angles, near pi and exactly pi, about exact axes, and negated (w < 0)",
      "16 eps (radians): to_axis_angle's angle (4 eps relative: up to 4 pi eps ~ 12 eps of rotation near pi, "
      "far less below) and axis (3 eps, moving the rotation by 2 sin(t/2) times that) and from_axis_angle's 4 "
      "eps do not all peak together; observed <= 3.7 eps",
      "to_axis_angle, from_axis_angle", "to_axis_angle, from_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        const AxisAngle<T> aa = bk.to_axis_angle(q);
        ad::require(rotations_close(bk.from_axis_angle(aa.axis, aa.angle), q, ulps<T>(16)),
                    "to_axis_angle gave axis " + exact(aa.axis) + ", angle " + exact(aa.angle));
      });

  law<B>(
      r, {Capability::to_axis_angle}, "axis_angle.angle_in_range_and_sign_blind",
      "to_axis_angle(q) and to_axis_angle(-q) describe q the same way: the angle lies in [0, pi] and is the "
      "same for q and -q, the axis is unit and the same for q and -q (up to sign only for a half turn, "
      "|w| <= 2 eps, where (a, pi) and (-a, pi) are the same rotation)",
      "range: [0, pi] with pi allowed one ulp of rounding; the two angles within 4 pi eps (a library may "
      "reduce 2 pi - t' for w < 0: one rounding of a value <= 2 pi, plus an independently rounded atan2 or "
      "acos); |axis| = 1 within 4 eps (a division by a 2 eps norm); the two axes within 8 eps",
      "to_axis_angle", "to_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        const AxisAngle<T> a = bk.to_axis_angle(q), b = bk.to_axis_angle(-q);
        const std::string where = "q = " + exact(q) + ": (" + exact(a.axis) + ", " + exact(a.angle) + "), -q: (" +
                                  exact(b.axis) + ", " + exact(b.angle) + ")";
        const T top = gen::advance_ulps(orient::pi<T>(), 1);
        if (!(a.angle >= T(0) && a.angle <= top && b.angle >= T(0) && b.angle <= top))
          RC_FAIL(where + ": angle outside [0, pi]");
        ad::require(scalars_close(b.angle, a.angle, ulps<T>(4), orient::pi<T>()), where + ": angles differ");
        ad::require(scalars_close(orient::norm(a.axis), T(1), ulps<T>(4), T(1)), where + ": axis not unit");
        const bool half_turn = orient::math::abs(q.w) <= T(ulps<T>(2) * orient::norm(q));
        RC_CLASSIFY(half_turn, "half turn within rounding (|w| <= 2 eps)");
        const Verdict same = vectors_close(b.axis, a.axis, ulps<T>(8), T(1));
        if (!same.ok && !(half_turn && vectors_close(b.axis, -a.axis, ulps<T>(8), T(1)).ok))
          RC_FAIL(where + ": axes differ: " + same.why);
      });

  law<B>(
      r, {Capability::from_axis_angle, Capability::to_axis_angle}, "axis_angle.axis_angle_roundtrip",
      "to_axis_angle(from_axis_angle(a, t)) = (a, t) for unit axes a and angles t in (0, pi): generic, tiny "
      "down to subnormal, and pi - tiny up to the largest T below pi",
      "angle 8 eps relative (plus 8 s_min where t/2 or the products are subnormal: t/2, the three products, "
      "|v| and atan2 each round to the subnormal spacing, about 4 s_min in all): the relative errors of "
      "cos, sin and |v| pass through atan2 unamplified, at every t (no acos/asin); axis 8 eps + 2 s_min / "
      "sin(t/2): v = sin(t/2) a carries relative errors (8 eps covers them at every angle), and absolute ones "
      "only where its components are subnormal (s_min/2 each, at most sqrt(3) s_min for the vector), which "
      "the axis's conditioning 1/sin(t/2) amplifies; near pi the conditioning is 1",
      "from_axis_angle, to_axis_angle", "from_axis_angle, to_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> a = *gen::axis<T>().as("axis a");
        const T theta = ad::draw_open_angle<T>("angle t");
        ad::tag_angle(theta);
        ad::tag_axis(a);
        const AxisAngle<T> back = bk.to_axis_angle(bk.from_axis_angle(a, theta));
        const std::string where = "(" + exact(a) + ", " + exact(theta) + ") came back as (" + exact(back.axis) +
                                  ", " + exact(back.angle) + ")";
        const T s_min = ad::subnormal_step<T>();
        if (!(orient::math::abs(T(back.angle - theta)) <= T(ulps<T>(8) * theta + T(8) * s_min)))
          RC_FAIL(where + ": angle");
        const T sin_half = orient::math::sin(T(theta / T(2)));
        const T tol_axis = T(ulps<T>(8) + T(2) * s_min / sin_half);
        if (!(orient::norm(back.axis - a) <= tol_axis)) RC_FAIL(where + ": axis beyond " + exact(tol_axis));
      });

  law<B>(
      r, {Capability::from_axis_angle, Capability::to_axis_angle}, "axis_angle.small_angle_relative_accuracy",
      "for tiny angles t (log-uniform from 0.5 down to the smallest subnormal), to_axis_angle recovers t "
      "from from_axis_angle(a, t) and from its negation with RELATIVE error: |t' - t| <= 8 eps t. This is "
      "what 2 acos(w) fails (w = cos(t/2) rounds to 1 for t < sqrt(eps): the angle comes back 0, or with "
      "half its digits), and what 2 atan2(|v|, w) without choosing w >= 0 fails for -q (2 pi - t' cancels)",
      "8 eps relative (plus 8 s_min absolute for subnormal t: t/2, the products, |v| and atan2 then round to "
      "the subnormal spacing s_min, about 4 s_min in all, observed 3): sin(t/2) = t/2 to 1 eps, the products 1 "
      "eps, |v| 2 eps, atan2(|v|, 1) 1 eps; observed <= 2 eps relative",
      "from_axis_angle, to_axis_angle", "from_axis_angle, to_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> a = *gen::axis<T>().as("axis a");
        const T theta = gen::draw(gen::tiny_angle<T>(), "angle t");
        ad::tag_angle(theta);
        const Quat<T> q = bk.from_axis_angle(a, theta);
        const T tol = T(ulps<T>(8) * theta + T(8) * ad::subnormal_step<T>());
        const T t_plus = bk.to_axis_angle(q).angle, t_minus = bk.to_axis_angle(-q).angle;
        if (!(orient::math::abs(T(t_plus - theta)) <= tol))
          RC_FAIL("angle of from_axis_angle(" + exact(a) + ", " + exact(theta) + ") = " + exact(q) + " came back as " +
                  exact(t_plus) + ", tolerance " + exact(tol));
        if (!(orient::math::abs(T(t_minus - theta)) <= tol))
          RC_FAIL("angle of -from_axis_angle(" + exact(a) + ", " + exact(theta) + ") = " + exact(-q) +
                  " came back as " + exact(t_minus) + ", tolerance " + exact(tol));
      });

  law<B>(
      r, {Capability::from_axis_angle, Capability::to_axis_angle}, "axis_angle.near_pi_axis",
      "for t = pi - d (d log-uniform from 0.5 down to the smallest subnormal, and d = 0: t the nearest T to "
      "pi), to_axis_angle(from_axis_angle(a, t)) recovers the axis accurately, where the trace/antisymmetric-"
      "part method divides by sin t -> 0; past the true pi (float's nearest T to pi is above it) the "
      "canonical form is (-a, 2 pi - t), the same rotation",
      "8 eps for the axis (v = sin(t/2) a with sin(t/2) ~ 1: relative errors only, conditioning 1) and 8 eps "
      "for the angle (atan2(|v|, w) with |v| ~ 1 and a tiny w: absolute error of a few eps)",
      "from_axis_angle, to_axis_angle", "from_axis_angle, to_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> a = *gen::axis<T>().as("axis a");
        const T p = orient::pi<T>();
        const T theta = *gen::uniform_int<int>(0, 7).as("angle t kind (0 nearest T to pi, 1-7 pi - d)") == 0
                            ? p
                            : T(p - gen::draw(gen::tiny_angle<T>(), "d (angle t = pi - d)"));
        const bool past_pi = !(orient::math::cos(T(theta / T(2))) > T(0));
        RC_CLASSIFY(theta == p, "t = nearest T to pi");
        RC_CLASSIFY(past_pi, "t beyond the true pi");
        RC_CLASSIFY(T(p - theta) < orient::math::sqrt(orient::eps<T>()) && theta != p, "pi - t < sqrt(eps)");
        ad::tag_axis(a);
        const AxisAngle<T> back = bk.to_axis_angle(bk.from_axis_angle(a, theta));
        const Vec3<T> want_axis = past_pi ? -a : a;
        const T want_angle = past_pi ? T(T(2) * p - theta) : theta;
        const std::string where = "(" + exact(a) + ", " + exact(theta) + ") came back as (" + exact(back.axis) +
                                  ", " + exact(back.angle) + ")";
        // Within the angle tolerance of pi both (a, t) and (-a, 2 pi - t) are canonical to
        // rounding — their angles are both within 8 eps of pi and in [0, pi_T] — and they are the
        // same rotation to 1 ulp: either answer is right there (orient's is the first in exact
        // terms, a library that compares t with pi_T may give the other).
        const T other_angle = past_pi ? theta : T(T(2) * p - theta);
        const bool at_pi = orient::math::abs(T(theta - p)) <= T(ulps<T>(8) * p);
        if (at_pi && back.angle <= p && vectors_close(back.axis, -want_axis, ulps<T>(8), T(1)) &&
            scalars_close(back.angle, other_angle, ulps<T>(8), T(1)))
          return;
        ad::require(vectors_close(back.axis, want_axis, ulps<T>(8), T(1)), where + ": axis");
        ad::require(scalars_close(back.angle, want_angle, ulps<T>(8), T(1)), where + ": angle");
      });

  // ---- rotation vectors ----------------------------------------------------------------------
  law<B>(
      r, {Capability::from_rotation_vector}, "axis_angle.rotation_vector_definition",
      "from_rotation_vector(r) is the rotation by |r| about r/|r| (the reference built with orient's "
      "quat_from_axis_angle in MPFR from the exact r, rounded once), for lengths from subnormal to 3 pi; the zero vector is the identity",
      "(4 + 2 |r|) eps (radians): the backend rounds |r| (the norm, 2 eps relative: an absolute error of "
      "2 |r| eps in the angle, up to 19 eps at 3 pi, that no formula can avoid), then |r|/2, cos, sin and three "
      "products (about 3 eps as a rotation); the reference is correctly rounded (1 eps). Observed <= 8.7 eps at "
      "|r| = 8.6 (mpfr100)",
      "from_rotation_vector", "from_rotation_vector", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> d = *gen::axis<T>().as("direction of r");
        const T len = ad::draw_rotation_vector_length<T>("|r|");
        const Vec3<T> rv = len * d;
        ad::tag_angle(orient::norm(rv));
        // The reference in ReferenceFor<T> from the exact rv, rounded once: the library is held to
        // the truth, not to orient's own float rounding (which would eat half the budget).
        const Quat<T> want = len == T(0) ? Quat<T>::identity()
                                         : reference::in_reference<T>(
                                               [](const auto& v) { return orient::quat_from_axis_angle(v, orient::norm(v)); }, rv);
        ad::require(rotations_close(bk.from_rotation_vector(rv), want, T(ulps<T>(4) + ulps<T>(2) * orient::norm(rv))),
                    "from_rotation_vector(" + exact(rv) + ")");
      });

  law<B>(
      r, {Capability::from_rotation_vector, Capability::to_rotation_vector}, "axis_angle.rotation_vector_roundtrip",
      "to_rotation_vector(from_rotation_vector(r)) = r for |r| <= pi - 32 eps (lengths from subnormal to "
      "pi, and 0), and for every r (also |r| up to 3 pi, which maps to the canonical vector) the result has "
      "length <= pi (to 4 eps relative: the rounding of the angle and of the norm that measures it) and is "
      "the same rotation",
      "vector 8 eps relative (floor 8 s_min for subnormal lengths): |r|/2, the sinc scaling, cos, then "
      "|v|, atan2 and the axis each round once or twice, without cancellation (observed <= 2.1 eps); the "
      "32 eps margin below pi "
      "keeps w = cos(|r|/2) positive through the rounding of |r| (<= 2 pi eps), where the canonical vector "
      "flips to the opposite side; rotation 16 eps radians (two conversions of 4 to 8 eps)",
      "from_rotation_vector, to_rotation_vector", "from_rotation_vector, to_rotation_vector", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> d = *gen::uniform_direction<T>().as("direction of r");
        const T p = orient::pi<T>();
        const T len = ad::draw_rotation_vector_length<T>("|r|");
        const Vec3<T> rv = len * d;
        const T n = orient::norm(rv);
        ad::tag_angle(n);
        const Quat<T> q = bk.from_rotation_vector(rv);
        const Vec3<T> back = bk.to_rotation_vector(q);
        const std::string where = "r = " + exact(rv) + " came back as " + exact(back);
        if (!(orient::norm(back) <= T(p + ulps<T>(4) * p))) RC_FAIL(where + ": longer than pi");
        ad::require(rotations_close(bk.from_rotation_vector(back), q, ulps<T>(16)), where + ": as rotations");
        if (n <= T(p - ulps<T>(32))) {
          const T floor = T(T(8) * ad::subnormal_step<T>() / ulps<T>(8));
          ad::require(vectors_close(back, rv, ulps<T>(8), floor), where);
        }
      });

  law<B>(
      r, {Capability::to_rotation_vector, Capability::to_axis_angle}, "axis_angle.rotation_vector_is_angle_times_axis",
      "to_rotation_vector(q) = t a with (a, t) = to_axis_angle(q), for every class of rotation (the two "
      "canonical forms agree; for a half turn within rounding, |w| <= 2 eps, up to the sign of the axis)",
      "4 eps relative (floor 4 s_min): the product t a rounds once per component; the rest is the same "
      "computation",
      "to_rotation_vector, to_axis_angle", "to_rotation_vector, to_axis_angle", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        const AxisAngle<T> aa = bk.to_axis_angle(q);
        const Vec3<T> rv = bk.to_rotation_vector(q);
        const Vec3<T> want = aa.angle * aa.axis;
        const T floor = T(T(4) * ad::subnormal_step<T>() / ulps<T>(4));
        const Verdict v = vectors_close(rv, want, ulps<T>(4), floor);
        const bool half_turn = orient::math::abs(q.w) <= T(ulps<T>(2) * orient::norm(q));
        if (!v.ok && !(half_turn && vectors_close(rv, -want, ulps<T>(4), floor).ok))
          RC_FAIL("q = " + exact(q) + ": " + v.why);
      });

  // ---- matrices and composition ----------------------------------------------------------------
  law<B>(
      r, {Capability::from_axis_angle, Capability::to_matrix}, "axis_angle.matrix_path",
      "to_matrix(from_axis_angle(a, t)) rotates every vector p by t about a: it equals Rodrigues' matrix "
      "(orient::matrix_from_axis_angle) entry-wise, and applied to p it gives p cos t + (a x p) sin t + "
      "a (a.p)(1 - cos t), computed in T with 1 - cos t = 2 sin^2(t/2)",
      "16 eps per entry: from_axis_angle's 4 eps of rotation is at most 8 eps in the entries, to_matrix adds "
      "4 eps, Rodrigues' entries 4 eps (observed <= 7 eps); 16 eps relative to |p| for the vector: the "
      "matrix's rotation error (<= 4 eps) and the rounding of the 3-term row products (3 eps) against "
      "Rodrigues' vector formula's 6 eps (observed <= 5.3 eps)",
      "from_axis_angle, to_matrix", "from_axis_angle, to_matrix", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> a = *gen::axis<T>().as("axis a");
        const T theta = ad::draw_any_angle<T>("angle t");
        const Vec3<T> pv = *gen::vector<T>().as("p");
        ad::tag_angle(theta);
        ad::tag_axis(a);
        const Mat3<T> m = bk.to_matrix(bk.from_axis_angle(a, theta));
        const std::string where = "axis " + exact(a) + ", angle " + exact(theta);
        ad::require(matrices_close(m, orient::matrix_from_axis_angle(a, theta), ulps<T>(16)), where);
        ad::require(vectors_close(m * pv, ad::rodrigues(a, theta, pv), ulps<T>(16), orient::norm(pv)),
                    where + ", p = " + exact(pv));
      });

  law<B>(
      r, {Capability::from_axis_angle, Capability::multiply}, "axis_angle.composition_same_axis",
      "from_axis_angle(a, t1) * from_axis_angle(a, t2) = from_axis_angle(a, t1 + t2) as rotations: rotations "
      "about one axis commute and add their angles",
      "24 eps (radians): three conversions (4 eps each), one product of unit quaternions (4 eps per "
      "component, <= 8 eps of rotation), and the rounding of t1 + t2 (|t1 + t2| < 8: half an ulp, <= 2 eps); "
      "observed <= 5.7 eps",
      "from_axis_angle, multiply", "from_axis_angle, multiply", [](auto tag) {
        OC_BACKEND(tag);
        namespace ad = axis_angle_detail;
        const Vec3<T> a = *gen::axis<T>().as("axis a");
        const T p = orient::pi<T>();
        const auto draw_angle = [&p](const std::string& name) {
          return *gen::uniform_int<int>(0, 3).as(name + " kind (0 tiny, 1-3 in [-pi, pi])") == 0
                     ? gen::draw(gen::tiny_angle<T>(), name)
                     : gen::draw(gen::real_in<T>(T(-p), p), name);
        };
        const T t1 = draw_angle("t1");
        const T t2 = draw_angle("t2");
        ad::tag_angle(t1);
        const Quat<T> prod = bk.multiply(bk.from_axis_angle(a, t1), bk.from_axis_angle(a, t2));
        ad::require(rotations_close(prod, bk.from_axis_angle(a, T(t1 + t2)), ulps<T>(24)),
                    "axis " + exact(a) + ", angles " + exact(t1) + " and " + exact(t2));
      });
}

}  // namespace orientcheck
