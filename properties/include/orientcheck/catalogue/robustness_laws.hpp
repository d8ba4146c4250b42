// orientcheck/catalogue/robustness_laws.hpp — robustness to inputs that are rotations only up to
// accumulated rounding: quaternions of norm 1 + δ and matrices a little off orthonormal, with
// deviations from a few ε up to 1e-6, as real code passes them after many compositions or
// after reading data written with fewer digits.
//
// Every law feeds such an input to one function of the backend and compares its result with the
// result for the rotation the input stands for: the normalized quaternion, or the nearest
// rotation of the matrix (orient::nearest_rotation), computed in reference precision
// (ReferenceFor<T>) from the exact input. The deviation is measured there too, exactly:
//   quaternions  δ   = |q| − 1                     (generated |δ| log-uniform in [ε, 2^-20 ≈ 9.5e-7],
//                                                    both signs; q = (1 + δ)·u for a rotation u)
//   matrices     δ_M = max_ij |M − N|_ij,  N = nearest_rotation(M)   (M = R + η·E, |E_ij| ≤ 1,
//                                                    η log-uniform in [ε, 2^-20])
// and the tolerance is k·ε + c·|δ|: k·ε is the rounding budget of the same function on a true
// rotation (the ledgers of quaternion_laws.hpp, matrix_laws.hpp, axis_angle_laws.hpp,
// euler_laws.hpp and interpolation_laws.hpp), and c bounds, to first order in δ, what a correct
// implementation that does NOT renormalize its input may legitimately do with it. Being within
// c·|δ| is what "a tolerance scaled by the deviation" means: a library is not required to
// renormalize, but its error must stay proportional to the input's deviation with a constant
// that does not depend on the rotation. A result off by much more than δ (an acos or asin of a
// cosine pushed past 1 and clamped, which costs √δ; a division by a quantity that the deviation
// makes small, 1 − w² near the identity), or a NaN, fails.
//
// Tolerance ledger for the δ terms (s = 1 + δ, so |q|² = s² = 1 + 2δ + δ²; u, R the rotation):
// - rotate: the closed form p + 2w(v × p) + 2v × (v × p) is quadratic in q, so for q = s·u it
//   returns p + s²(R p − p) = R p + (s² − 1)(R p − p); |R p − p| ≤ 2|p| gives an error of
//   (4|δ| + 2δ²)|p| ≤ 5|δ||p|. A sandwich q p q* without the inverse gives s² R p, 2|δ||p|. c = 5.
// - to_matrix: the unit formula 1 − 2(y² + z²), 2(xy − wz), ... is I + s²(R − I), entries off by
//   (s² − 1)|R − I|_ij ≤ 4|δ| + 2δ²; the form w² + x² − y² − z² on the diagonal is s² R, off by
//   2|δ|. c = 5 per entry.
// - to_axis_angle, to_rotation_vector: 2·atan2(|v|, w) and v/|v| are invariant under scaling;
//   the classic pair "2 asin|v| when |w| > cos(1/2), else 2 acos w" (accurate for unit q at both
//   ends) is off by 2|δ| tan(θ/2) ≤ 1.1|δ| on its asin branch and 2|δ| cot(θ/2) ≤ 2 cot(1/2)|δ|
//   = 3.66|δ| on its acos branch (observed 3.66|δ|). c = 5 for the rotation; an axis v/sin(θ/2)
//   has norm s, i.e. 1 + |δ|, and the axis norm is held to the same c = 5 (v/√(1 − w²), norm
//   ≈ 1 + δ/sin²(θ/2), is within it only for sin²(θ/2) ≥ 1/5).
// - Euler from_quat: a decomposition of the unit-formula matrix I + s²(R − I) (entries within
//   4|δ| of R's) that reproduces the rotation of a rotation matrix: each of the three angles is an
//   atan2 of a pair of entries (or is compensated from them), each pair perturbed by ≤ √2·4|δ|,
//   so the reproduced rotation moves by ≤ 3·√2·4|δ| ≈ 17|δ| to first order (observed 5.7|δ| for
//   orient's decomposition of that matrix, 0 for the s²R form, whose atan2 pairs scale
//   together). c = 20. An asin of the entry at lock, clamped to ±1, is off by up to 2√|δ|: fails.
// - multiply: the Hamilton product is bilinear, so (s0 u0)(s1 u1) = s0 s1 (u0 u1): as a rotation
//   it is exact (c = 0), and its norm is (1 + δ0)(1 + δ1), off 1 by ≤ |δ0| + |δ1| + |δ0 δ1| (a
//   multiply that renormalizes is also within that).
// - interpolation f(p', q', t), p' = (1 + δp)p, q' = (1 + δq)q, against f(p, q, t): a blend
//   a·p' + b·q' of the scaled inputs is the blend of p and q with the weight ratio b/a scaled by
//   (1 + δq)/(1 + δp); the 4D angle along the arc moves by ≤ (sin α/2)·|δq − δp|, i.e. the
//   rotation by ≤ |δp| + |δq| (observed 1.0 for nlerp, slerp, slerp_textbook, Blow, Kapoulkine,
//   Eberly); weights computed from d' = (1 + δp)(1 + δq)·d instead of d move by ≤ 0.36 sin α ·
//   |Δd|/sin α (interpolate.hpp), ≤ 0.57 (|δp| + |δq|) of 4D arc, 1.13 of rotation. c = 4 on
//   |δp| + |δq| (twice 2.13, for approximations whose weights vary faster with d), times the long
//   arc's condition number 2/sin α where interpolation_laws.hpp applies it.
// - from_matrix on M = N + E, |E_ij| ≤ δ_M: Shepperd's method without the final normalization
//   takes the square root of a radicand ≥ 1 − 3δ_M (three perturbed entries), so the largest
//   component q_k ≥ 1/2 moves by ≤ 3δ_M/4 and the others, (m_ij ± m_ji)/(4 q_k), by ≤ δ_M +
//   1.5 δ_M |q_j|; |Δq| ≤ 3.13 δ_M, the rotation by ≤ 2|Δq_⊥| ≤ 6.3 δ_M (observed 3.2). c = 8.
//   The result's norm is within 3.2 δ_M of 1 (observed 1.5): c = 4.
// - orthonormalize (Gram–Schmidt) of M = N + E: columns e_j of size ≤ √3 δ_M; column 0 moves by
//   ≤ √3 δ_M, column 1 (its projection away from column 0, normalized) by ≤ 3√3 δ_M, column 2 (a
//   cross product, or two projections) by ≤ 12.1 δ_M (observed 1.6 for the entries). c = 16.
// Second-order terms are ≤ δ² ≤ 1e-6·|δ|, covered by the rounding up of each c.
// nearest_rotation itself is not repeated here: matrix.nearest_rotation_removes_symmetric_
// perturbation already holds it to 64 ε for perturbations up to 1/8.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../reference.hpp"
#include "../scalars.hpp"
#include "../tolerance.hpp"
#include "euler_laws.hpp"
#include "interpolation_laws.hpp"
#include "law.hpp"

namespace orientcheck {
namespace robust_detail {

template <class T>
using Ref = ReferenceFor<T>;
using reference::lift;

/// The largest generated deviation: 2^-20 ≈ 9.54e-7 (just below 1e-6).
inline constexpr int kTopExponent = -20;

/// A signed deviation δ with |δ| log-uniform from ε (2^(1 − digits)) up to 2^-20, either sign,
/// named `name` (two deviations of one law must be told apart: "d0", "d1").
template <class T>
T draw_deviation(const std::string& name) {
  const int emin = 1 - std::numeric_limits<T>::digits;
  const T magnitude = gen::draw(gen::log_uniform<T>(emin, kTopExponent), "|" + name + "|");
  return *rc::gen::arbitrary<bool>().as(name + " < 0") ? T(-magnitude) : magnitude;
}

/// Tag the size and sign of a measured deviation (of a quaternion's norm, or of a matrix).
template <class T>
void tag_deviation(const char* what, const Ref<T>& d) {
  const Ref<T> a = orient::math::abs(d);
  const std::string size = a < Ref<T>(ulps<T>(64)) ? "|d| < 64 eps"
                           : (a < Ref<T>(1e-8) ? "64 eps <= |d| < 1e-8" : "1e-8 <= |d| <= 1e-6");
  RC_TAG(std::string(what) + ": " + size + (d < Ref<T>(0) ? ", d < 0" : ", d >= 0"));
}

/// A quaternion that stands for a rotation but is off unit by δ, with δ = |q| − 1 measured
/// exactly (the scaling (1 + δ)·u rounds, and u itself is unit only to rounding).
template <class T>
struct NearUnit {
  Quat<T> q;
  Ref<T> delta;
};

/// `name` names the deviation: "d" for q = (1 + d)·u.
template <class T>
NearUnit<T> near_unit(const Quat<T>& u, const std::string& name) {
  const T d = draw_deviation<T>(name);
  const Quat<T> q = T(T(1) + d) * u;
  return {q, Ref<T>(orient::norm(lift(q)) - Ref<T>(1))};
}

/// The tolerance k·ε + c·|δ|, in reference precision.
template <class T>
Ref<T> allowance(double k, double c, const Ref<T>& delta) {
  return Ref<T>(Ref<T>(ulps<T>(k)) + Ref<T>(c) * orient::math::abs(delta));
}

/// A rotation matrix perturbed entry-wise by up to η (log-uniform in [ε, 2^-20]), each entry by
/// its own multiple of η in [−1, 1]: not orthogonal, as after accumulated rounding. M = R + η·E,
/// the draws named "eta" and "E(i, j)".
template <class T>
Mat3<T> draw_near_orthonormal(const Quat<T>& q) {
  const T eta = gen::draw(gen::log_uniform<T>(1 - std::numeric_limits<T>::digits, kTopExponent), "eta (M = R + eta E)");
  Mat3<T> m = orient::matrix_from_quat(q);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m(i, j) = T(m(i, j) + eta * gen::draw(gen::real_in<T>(T(-1), T(1)),
                                            "E(" + std::to_string(i) + ", " + std::to_string(j) + ")"));
  return m;
}

/// max_ij |a − b|_ij.
template <class R>
R max_entry_distance(const Mat3<R>& a, const Mat3<R>& b) {
  R e(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e = orient::math::max(e, R(orient::math::abs(R(a(i, j) - b(i, j)))));
  return e;
}

template <class T>
bool finite(const Quat<T>& q) {
  return orient::isfinite(q);
}

/// Fail unless got (a backend's result lifted exactly to reference precision, or a rotation
/// built from it there) is finite and within tol radians of want as a rotation.
template <class R>
void require_rotation(const Quat<R>& got, const Quat<R>& want, const R& tol, const std::string& what) {
  if (!finite(got)) RC_FAIL(what + ": non-finite result " + exact(got));
  const Verdict v = rotations_close(got, want, tol);
  if (!v.ok) RC_FAIL(what + ": " + v.why);
}

/// Fail unless | |got| − want_norm | ≤ tol.
template <class T>
void require_norm(const Ref<T>& got_norm, const Ref<T>& want_norm, const Ref<T>& tol, const std::string& what) {
  const Ref<T> err = orient::math::abs(Ref<T>(got_norm - want_norm));
  if (!(err <= tol))
    RC_FAIL(what + ": norm " + exact(got_norm) + " vs " + exact(want_norm) + ", |err| " + exact(err) + " > " + exact(tol));
}

}  // namespace robust_detail

template <class B>
void add_robustness_laws(Registry& r) {
  using T = typename B::scalar;
  namespace rd = robust_detail;
  using reference::lift;
  using R = rd::Ref<T>;

  // ---- near-unit quaternions ----------------------------------------------------------------
  law<B>(
      r, {Capability::rotate}, "robust.rotate",
      "rotate(q, p) for a quaternion of norm 1 + d (|d| from eps to 1e-6, either sign) is the rotation of p "
      "by normalized(q), to first order in d",
      "8 eps + 5 |d| relative to |p|: the closed form's rounding (8 eps, quaternion_laws.hpp) against the "
      "exact sandwich of the normalized q; the closed form assumes a unit q and, being quadratic in q, returns "
      "R p + (|q|^2 - 1)(R p - p), off by (4|d| + 2d^2)|p| <= 5|d||p| (a conjugate sandwich: 2|d||p|)",
      "rotate", "rotate", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const Quat<T> u = *gen::rotation<T>().as("u (q = (1 + d) u)");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_rotation(u);
        const auto [q, delta] = rd::near_unit(u, "d");
        rd::tag_deviation<T>("deviation", delta);
        const Vec3<T> got = bk.rotate(q, p);
        const Vec3<R> want = orient::rotate_sandwich(lift(q), lift(p));
        const R tol = rd::allowance<T>(8, 5, delta);
        OC_ASSERT(vectors_close(lift(got), want, tol, orient::norm(lift(p))));
      });
  law<B>(
      r, {Capability::to_matrix}, "robust.to_matrix",
      "to_matrix(q) for a quaternion of norm 1 + d is the matrix of normalized(q), to first order in d",
      "4 eps + 5 |d| per entry: the entries' rounding (4 eps, matrix_laws.hpp); the unit formula "
      "1 - 2(y^2 + z^2), 2(xy - wz), ... is I + |q|^2 (R - I), off by (|q|^2 - 1)|R - I|_ij <= 4|d| + 2d^2 "
      "(the form w^2 + x^2 - y^2 - z^2 is |q|^2 R, off by 2|d|)",
      "to_matrix", "to_matrix", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const Quat<T> u = *gen::rotation<T>().as("u (q = (1 + d) u)");
        tag_rotation(u);
        const auto [q, delta] = rd::near_unit(u, "d");
        rd::tag_deviation<T>("deviation", delta);
        const Mat3<R> want = orient::matrix_from_quat(orient::normalized(lift(q)));
        OC_ASSERT(matrices_close(lift(bk.to_matrix(q)), want, rd::allowance<T>(4, 5, delta)));
      });
  law<B>(
      r, {Capability::to_axis_angle}, "robust.to_axis_angle",
      "to_axis_angle(q) for a quaternion of norm 1 + d is the axis-angle of normalized(q), to first order in "
      "d: (axis, angle) is that rotation and the axis is unit (not checked when the angle is 0)",
      "24 eps + 5 |d| (radians) for the rotation: to_axis_angle's rounding (angle 4 eps relative, up to "
      "4 pi eps near pi; axis 3 eps; axis_angle_laws.hpp); 2 atan2(|v|, w) and v/|v| do not see the scale, "
      "while 2 asin|v| (for |w| > cos(1/2)) and 2 acos(w) (otherwise), accurate for unit q, are off by "
      "2|d| tan(angle/2) <= 1.1|d| and 2|d| cot(angle/2) <= 3.66|d|. 4 eps + 5 |d| for the axis norm: "
      "v/sin(angle/2) has norm |q| = 1 + d. A clamped acos(w) near the identity (w > 1 for d > 0) loses the "
      "whole angle, up to 2 sqrt(2|d|): fails",
      "to_axis_angle", "to_axis_angle", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const Quat<T> u = *gen::rotation<T>().as("u (q = (1 + d) u)");
        tag_rotation(u);
        const auto [q, delta] = rd::near_unit(u, "d");
        rd::tag_deviation<T>("deviation", delta);
        const AxisAngle<T> got = bk.to_axis_angle(q);
        if (!(orient::math::isfinite(got.angle) && orient::isfinite(got.axis)))
          RC_FAIL("non-finite axis-angle: axis " + exact(got.axis) + ", angle " + exact(got.angle));
        const Vec3<R> axis = lift(got.axis);
        const R axis_norm = orient::norm(axis);
        const Quat<R> as_rotation =
            orient::quat_from_axis_angle(axis_norm > R(0) ? Vec3<R>(axis / axis_norm) : axis, lift(got.angle));
        rd::require_rotation(orient::normalized(as_rotation), orient::normalized(lift(q)), rd::allowance<T>(24, 5, delta),
                             "axis " + exact(got.axis) + ", angle " + exact(got.angle));
        if (got.angle != T(0)) rd::require_norm<T>(axis_norm, R(1), rd::allowance<T>(4, 5, delta), "axis");
      });
  law<B>(
      r, {Capability::to_rotation_vector}, "robust.to_rotation_vector",
      "to_rotation_vector(q) for a quaternion of norm 1 + d is a rotation vector of normalized(q), to first "
      "order in d (compared as the rotation it stands for: its length is the angle)",
      "32 eps + 5 |d| (radians): the vector's rounding (8 eps relative of a length <= pi, axis_angle_laws.hpp); "
      "the angle's |d| term as for robust.to_axis_angle (<= 3.66 |d| for the asin/acos pair; the direction "
      "v/|v| is exact)",
      "to_rotation_vector", "to_rotation_vector", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const Quat<T> u = *gen::rotation<T>().as("u (q = (1 + d) u)");
        tag_rotation(u);
        const auto [q, delta] = rd::near_unit(u, "d");
        rd::tag_deviation<T>("deviation", delta);
        const Vec3<T> got = bk.to_rotation_vector(q);
        if (!orient::isfinite(got)) RC_FAIL("non-finite rotation vector " + exact(got));
        rd::require_rotation(orient::quat_from_rotation_vector(lift(got)), orient::normalized(lift(q)),
                             rd::allowance<T>(32, 5, delta), "rotation vector " + exact(got));
      });
  law<B>(
      r, {Capability::multiply}, "robust.multiply",
      "q1 * q0 for quaternions of norms 1 + d1 and 1 + d0 is the rotation of normalized(q1) normalized(q0), and "
      "its norm is |q1| |q0| (or 1, for a multiply that renormalizes): deviations add, they are not amplified",
      "16 eps (radians) for the rotation and no |d| term: the product is bilinear, so the scales factor out "
      "exactly (4 eps per component, doubled by the angle); for the norm 16 eps + |d0| + |d1| + |d0 d1|: "
      "(1 + d0)(1 + d1) - 1 exactly, plus the product's rounding",
      "multiply", "multiply", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const auto [u0, u1] = *gen::rotation_pair<T>().as("rotations (u0, u1); q_i = (1 + d_i) u_i");
        tag_pair(u0, u1);
        const auto [q0, d0] = rd::near_unit(u0, "d0");
        const auto [q1, d1] = rd::near_unit(u1, "d1");
        rd::tag_deviation<T>("deviation of q0", d0);
        const Quat<T> got = bk.multiply(q1, q0);
        const Quat<R> want = orient::normalized(lift(q1)) * orient::normalized(lift(q0));
        rd::require_rotation(lift(got), want, R(ulps<T>(16)), "q1 * q0");
        const R tol = R(R(ulps<T>(16)) + orient::math::abs(d0) + orient::math::abs(d1) + orient::math::abs(R(d0 * d1)));
        rd::require_norm<T>(orient::norm(lift(got)), R(1), tol, "q1 * q0");
      });

  // ---- Euler angles, one property per convention ----------------------------------------------
  if (!has<B>(r, Capability::euler_conventions)) {
    r.not_applicable("robust.euler_from_quat", "Euler from_quat of a near-unit quaternion, per convention", "-",
                     "backend has no euler_conventions");
  } else {
    const std::vector<EulerConvention<T>> conventions = backend_at<B>(r).euler_conventions();
    const auto tbl = table_ptr<B>(r);
    std::map<std::string, int> seen;
    bool any = false;
    for (std::size_t ci = 0; ci < conventions.size(); ++ci) {
      const EulerConvention<T>& c = conventions[ci];
      if (!c.from_quat) continue;
      any = true;
      const std::string name(orient::name(c.sequence));
      const int k = ++seen[name];
      const std::string label = name + (k > 1 ? " #" + std::to_string(k) : "");
      const EulerSequence s = c.sequence;
      const std::string functions = c.functions;
      r.add("robust.euler_from_quat[" + label + "]",
            "from_quat(q) for a quaternion of norm 1 + d gives angles of the rotation normalized(q) (orient's "
            "meaning of the convention), to first order in d, also at and near gimbal lock",
            "40 eps + 20 |d| (radians) between the angles' rotation and normalized(q): the decomposition's "
            "rounding (40 eps, euler.rotation_roundtrip); a decomposition of the unit-formula matrix "
            "I + |q|^2 (R - I), whose entries are within 4|d| of R's, moves each of its three atan2 pairs by "
            "<= sqrt(2) 4|d|, so the reproduced rotation by <= 17|d| (observed 5.7|d|). An asin of a lock entry "
            "pushed past 1 and clamped is off by up to 2 sqrt(|d|): fails",
            functions, [ci, s, label, tbl](Trace* rec) {
              // The convention of the backend the runner gives (recording), by index.
              const auto from_quat = B(tbl.get(), rec).euler_conventions()[ci].from_quat;
              const Quat<T> u = euler_detail::draw_rotation_for<T>(s, "u");
              const auto [q, delta] = rd::near_unit(u, "d");
              rd::tag_deviation<T>("deviation", delta);
              const EulerAngles<T> got = from_quat(q);
              if (!(orient::math::isfinite(got[0]) && orient::math::isfinite(got[1]) && orient::math::isfinite(got[2])))
                RC_FAIL(label + ": non-finite angles " + euler_detail::exact_angles(got));
              rd::require_rotation(orient::quat_from_euler(s, lift(got)), orient::normalized(lift(q)),
                                   rd::allowance<T>(40, 20, delta),
                                   label + ": angles " + euler_detail::exact_angles(got));
            });
    }
    if (!any)
      r.not_applicable("robust.euler_from_quat", "Euler from_quat of a near-unit quaternion, per convention", "-",
                       "backend lists no convention with from_quat");
  }

  // ---- interpolation, one property per method -------------------------------------------------
  if (!has<B>(r, Capability::interpolators)) {
    r.not_applicable("robust.interpolate", "interpolation of near-unit quaternions, per method", "-",
                     "backend has no interpolators");
  } else {
    const std::vector<Interpolator<T>> methods = backend_at<B>(r).interpolators();
    const auto tbl = table_ptr<B>(r);
    for (std::size_t mi = 0; mi < methods.size(); ++mi) {
      const Interpolator<T>& m = methods[mi];
      const InterpolatorTraits tr = m.traits;
      r.add("robust.interpolate[" + m.name + "]",
            "f(p', q', t) for p', q' of norms 1 + dp, 1 + dq is f(p, q, t) of the normalized p, q as a rotation, to "
            "first order in the deviations",
            "2 k eps + 8 eps + 4 (|dp| + |dq|) (radians), k = 32 for a method claiming exact slerp, 64 otherwise "
            "(interp.accuracy: each evaluation, the method against itself), 8 eps for rounding the normalized "
            "inputs; a blend of the scaled inputs has its weight ratio scaled by (1 + dq)/(1 + dp), which moves the "
            "rotation along the arc by <= |dp| + |dq| (observed 1.0 for every method of orient), and weights "
            "computed from the scaled dot move it by <= 1.13 (|dp| + |dq|) more (slerp's weights, interpolate.hpp); "
            "4 = twice that sum. On the long arc (no shortest path, p . q < 0) times 2/sin(alpha), as interp.in_plane; "
            "exact antipodes are not asserted. Where p . q is within 8 eps of 0 either arc is shortest: f toward q and "
            "toward -q are both accepted (through q moved by 16 eps along +p and -p, 64 eps more)",
            m.functions, [mi, tr, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
              const auto [pu, qu] = *gen::rotation_pair<T>().as("keys (p, q); p' = (1 + dp) p, q' = (1 + dq) q");
              const T t = gen::draw(gen::unit_real<T>(), "t");
              tag_pair(pu, qu);
              const auto [p1, dp] = rd::near_unit(pu, "dp");
              const auto [q1, dq] = rd::near_unit(qu, "dq");
              rd::tag_deviation<T>("deviation of p", dp);
              // The rotations the inputs stand for, normalized exactly and rounded once.
              const Quat<T> p = reference::round<T>(orient::normalized(lift(p1)));
              const Quat<T> q = reference::round<T>(orient::normalized(lift(q1)));
              const T d = orient::dot(p, q);
              R kappa(1);
              if (!tr.shortest_path && d < T(0)) {
                const T sa = orient::math::sin(interp_detail::angle4(p, q));
                if (!(sa > ulps<T>(1))) {
                  RC_TAG("antipodal as given: not asserted");
                  return;
                }
                kappa = R(R(2) / R(sa));
              }
              const double k = tr.exact_slerp ? 32 : 64;
              const R tol = R(kappa * R(R(ulps<T>(2 * k + 8)) + R(4) * R(orient::math::abs(dp) + orient::math::abs(dq))));
              const Quat<T> got = fn(p1, q1, t);
              if (!rd::finite(got)) RC_FAIL("non-finite result " + exact(got) + " at t = " + exact(t));
              const Quat<T> want = fn(p, q, t);
              const Verdict v = rotations_close(lift(got), lift(want), tol);
              if (v.ok) return;
              if (tr.shortest_path && orient::math::abs(d) <= ulps<T>(8)) {
                // The sign of p . q is within rounding of 0, and the method may see it either way
                // (its own dot rounds differently from ours): q moved by 16 eps along +p and -p
                // has p . q >= 8 eps and <= -8 eps, so the method takes the arc toward q and
                // toward -q for certain. Either is right.
                RC_TAG("p . q within 8 eps of 0: either arc");
                for (const T& c : {ulps<T>(16), T(-ulps<T>(16))}) {
                  const Quat<T> moved = q + c * p;
                  if (rotations_close(lift(got), lift(fn(p, moved, t)), R(tol + R(ulps<T>(64)))).ok) return;
                }
              }
              RC_FAIL("at t = " + exact(t) + ": " + v.why);
            });
    }
  }

  // ---- near-orthonormal matrices --------------------------------------------------------------
  law<B>(
      r, {Capability::from_matrix}, "robust.from_matrix",
      "from_matrix(M) for a rotation matrix perturbed entry-wise by up to 1e-6 (not orthogonal) is the "
      "quaternion of its nearest rotation N (orient::nearest_rotation), to first order in d = max|M - N|, and "
      "unit to first order in d",
      "40 eps + 8 d (radians) and 16 eps + 4 d for the norm: Shepperd's rounding (40 eps, "
      "matrix.quat_roundtrip; 16 eps, matrix.from_matrix_is_unit); without renormalizing, Shepperd's "
      "radicand (>= 1 - 3d) and the pairs (m_ij +- m_ji)/(4 q_k) move the quaternion by <= 3.13 d, the rotation "
      "by <= 6.3 d (observed 3.2 d) and the norm by <= 3.2 d (observed 1.5 d)",
      "from_matrix", "from_matrix", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const Quat<T> u = *gen::rotation<T>().as("u (R = matrix_from_quat(u))");
        tag_rotation(u);
        const Mat3<T> m = rd::draw_near_orthonormal(u);
        const Quat<R> nq = orient::nearest_rotation_quat(lift(m));
        const R dm = rd::max_entry_distance(lift(m), orient::matrix_from_quat(nq));
        rd::tag_deviation<T>("matrix deviation", dm);
        const Quat<T> got = bk.from_matrix(m);
        rd::require_rotation(lift(got), nq, rd::allowance<T>(40, 8, dm), "from_matrix");
        rd::require_norm<T>(orient::norm(lift(got)), R(1), rd::allowance<T>(16, 4, dm), "from_matrix");
      });
  law<B>(
      r, {Capability::orthonormalize}, "robust.orthonormalize",
      "orthonormalize(M) for a rotation matrix perturbed entry-wise by up to 1e-6 is its nearest rotation N to "
      "first order in d = max|M - N| (any repair, Gram-Schmidt included, differs from N only by O(d))",
      "24 eps + 16 d per entry: Gram-Schmidt's rounding on a rotation (24 eps, "
      "matrix.gram_schmidt_fixes_rotations); with columns of M off N's by <= sqrt(3) d, Gram-Schmidt moves "
      "column 0 by <= sqrt(3) d, column 1 by <= 3 sqrt(3) d and column 2 (cross product or projections) by "
      "<= 12.1 d (observed 1.6 d)",
      "orthonormalize", "orthonormalize", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T and R are the enclosing function's
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const Quat<T> u = *gen::rotation<T>().as("u (R = matrix_from_quat(u))");
        tag_rotation(u);
        const Mat3<T> m = rd::draw_near_orthonormal(u);
        const Mat3<R> n = orient::nearest_rotation(lift(m));
        const R dm = rd::max_entry_distance(lift(m), n);
        rd::tag_deviation<T>("matrix deviation", dm);
        OC_ASSERT(matrices_close(lift(bk.orthonormalize(m)), n, rd::allowance<T>(24, 16, dm)));
      });
}

}  // namespace orientcheck
