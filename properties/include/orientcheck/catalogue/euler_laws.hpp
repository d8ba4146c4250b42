// orientcheck/catalogue/euler_laws.hpp — Euler angles, in the conventions the backend itself
// lists (bk.euler_conventions()): round trips, the meaning of each convention, gimbal lock,
// canonical ranges, and the seed's observation that interpolating Euler angles does not
// interpolate rotations (slide 18).
//
// Every law is registered once per convention the backend lists (per_convention below: id
// "euler.<law>[<convention>]"), each with its own cases and counterexample, so a defective
// convention cannot mask another. Nothing assumes that all 24 conventions exist: a law that needs
// a property of the convention (a from_quat, canonical ranges, a lock flag, the reversed sequence
// in the list) is registered only for the conventions that have it, and a backend that lists none
// gets the law as n/a with "backend lists no ..." (visible in the report, never a vacuous pass).
//
// Notation (lib/README.md, euler.hpp): angles (θ0, θ1, θ2) in sequence order; the middle angle θ1
// decides gimbal lock; the lock distance is D = |cos θ1| for Tait–Bryan and D = |sin θ1| for
// proper Euler sequences (D = 0 at lock: θ1 = ±π/2, resp. θ1 = 0 or π). The outer angles' condition
// number is 1/D: an absolute error δ of the rotation moves θ0 and θ2 by up to about δ/D, while the
// middle angle (an atan2 of a well-scaled pair) and the REPRODUCED rotation stay accurate to δ.
//
// Tolerance ledger (ε = machine epsilon of the backend's scalar; rotation errors in radians):
// - to_quat: three axis quaternions (cos, sin of an exactly halved angle, ≤ 1 rounding each) and
//   two Hamilton products of unit quaternions (≤ 4ε per component each, quaternion_laws.hpp, but
//   about 1ε in practice): budgeted at 8ε of rotation when it is one side of a comparison, 4ε
//   where the law's tightness is the point (observed ≤ 3ε in every type).
// - from_quat: a rotation matrix from the quaternion (entries ≤ 4ε) and atan2s of entry pairs:
//   the middle angle to a few ε, the outer angles to (absolute entry error)/D, and the angles
//   reproduce the rotation to 8ε wherever the third angle is compensated from the first (orient's
//   method, euler.hpp).
// - at gimbal lock (flag set; orient: computed D ≤ 8ε): dropping the third angle moves the
//   rotation by ≤ 2·D_true ≤ 2·(8ε + 4ε) = 24ε (euler.hpp, gimbal_lock_tolerance, with the entry
//   errors of the matrix added to its 8ε).
// Each law states the sum it uses and the largest error observed over 20000 cases per type
// (several seeds) in float, double, long double and MPFR-100; the factors leave 2 to 5 times that
// (more where orient computes both sides of a comparison identically, e.g. the defining product).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../scalars.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {
namespace euler_detail {

using orient::EulerSequence;

template <class T>
using Conventions = std::vector<EulerConvention<T>>;

/// Exact text of an angle triple.
template <class T>
std::string exact_angles(const EulerAngles<T>& e) {
  return "(" + orientcheck::exact(e[0]) + ", " + orientcheck::exact(e[1]) + ", " + orientcheck::exact(e[2]) + ")";
}

/// The middle angle at lock: +π/2 or −π/2 (Tait–Bryan), π or 0 (proper Euler), each the nearest T.
template <class T>
T lock_middle(const EulerSequence& s, bool upper) {
  if (orient::is_tait_bryan(s)) return upper ? T(orient::pi<T>() / T(2)) : T(-orient::pi<T>() / T(2));
  return upper ? orient::pi<T>() : T(0);
}

/// The lock distance D of a middle angle: |cos θ1| (Tait–Bryan) or |sin θ1| (proper Euler).
template <class T>
T lock_distance(const EulerSequence& s, const T& middle) {
  return orient::math::abs(orient::is_tait_bryan(s) ? orient::math::cos(middle) : orient::math::sin(middle));
}

/// The distance of two angles on the circle, |wrap(a − b)| ∈ [0, π].
template <class T>
T angle_gap(const T& a, const T& b) {
  return orient::math::abs(orient::wrap_angle(T(a - b)));
}

/// The other angle triple of the same rotation away from lock: (θ0 + π, π − θ1, θ2 + π) for
/// Tait–Bryan, (θ0 + π, −θ1, θ2 + π) for proper Euler (R_a(π) conjugation flips the middle axis).
/// Canonical ranges exclude it; a convention without them may return either.
template <class T>
EulerAngles<T> twin(const EulerSequence& s, const EulerAngles<T>& e) {
  const T p = orient::pi<T>();
  return {{T(e[0] + p), orient::is_tait_bryan(s) ? T(p - e[1]) : T(-e[1]), T(e[2] + p)}};
}

/// got equals want modulo 2π: outer angles within tol_outer, the middle one within tol_middle.
template <class T>
bool angles_within(const EulerAngles<T>& got, const EulerAngles<T>& want, const T& tol_outer, const T& tol_middle) {
  return angle_gap(got[0], want[0]) <= tol_outer && angle_gap(got[1], want[1]) <= tol_middle &&
         angle_gap(got[2], want[2]) <= tol_outer;
}

/// The indices of the conventions that satisfy pred.
template <class T, class Pred>
std::vector<std::size_t> eligible(const Conventions<T>& cs, Pred pred) {
  std::vector<std::size_t> v;
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (pred(cs[i])) v.push_back(i);
  return v;
}

/// The convention's name and library functions, for failure messages.
template <class T>
std::string label(const EulerConvention<T>& c) {
  return std::string(orient::name(c.sequence)) + " [" + c.functions + "]";
}

/// Fail with the convention named when the verdict is negative.
inline void require(const Verdict& v, const std::string& context) {
  if (!v.ok) RC_FAIL(context + ": " + v.why);
}

/// Canonical-range angles away from gimbal lock: outer angles uniform in [−π, π] (the endpoints
/// included), middle angle uniform over the part of its canonical range where D ≥ 1e-2. The
/// draws are named `name`[0], `name`[1], `name`[2] after the triple's name in the law.
template <class T>
EulerAngles<T> draw_away_from_lock(const EulerSequence& s, const std::string& name) {
  const T p = orient::pi<T>();
  const T a0 = gen::draw(gen::real_in<T>(T(-p), p), name + "[0]");
  T middle;
  if (orient::is_tait_bryan(s)) {
    const T beta = orient::math::acos(T(0.01));  // |cos θ1| ≥ 1e-2  ⇔  |θ1| ≤ acos(1e-2)
    middle = gen::draw(gen::real_in<T>(T(-beta), beta), name + "[1]");
  } else {
    const T alpha = orient::math::asin(T(0.01));  // sin θ1 ≥ 1e-2  ⇔  θ1 ∈ [asin(1e-2), π − asin(1e-2)]
    middle = gen::draw(gen::real_in<T>(alpha, T(p - alpha)), name + "[1]");
  }
  const T a2 = gen::draw(gen::real_in<T>(T(-p), p), name + "[2]");
  return {{a0, middle, a2}};
}

/// Angles at and near gimbal lock for the sequence s: outer angles uniform in [−π, π]; the middle
/// angle is one of the two lock values (the nearest T), then: kept exactly (kind 0); moved by
/// −4..4 ulps (kind 1, "within a few ulps"); moved by j·ε, j ∈ [−128, 128] (kind 2, a sweep across
/// the flag threshold and the grey zone: D ≈ |j|·ε); or moved by a log-uniform offset from ε/32
/// to 2^-10 ≈ 1e-3 either way (kind 3). Named after `name` as draw_away_from_lock.
template <class T>
EulerAngles<T> draw_near_lock(const EulerSequence& s, const std::string& name) {
  const T p = orient::pi<T>();
  const std::string mid = name + "[1]";
  const bool upper = *gen::uniform_int<int>(0, 1).as(mid + " lock value (0 -pi/2 or 0, 1 +pi/2 or pi)") == 1;
  const T lock = lock_middle<T>(s, upper);
  T middle = lock;
  switch (*gen::uniform_int<int>(0, 3).as(mid + " offset kind (0 at lock, 1 ulps, 2 multiple of eps, 3 up to 1e-3)")) {
    case 0: break;
    case 1: middle = gen::advance_ulps(lock, *gen::uniform_int<int>(-4, 4).as(mid + " offset (ulps)")); break;
    case 2:
      middle = T(lock + T(*gen::uniform_int<int>(-128, 128).as(mid + " offset (multiple of eps)")) * orient::eps<T>());
      break;
    default: {
      const T offset = gen::draw(gen::log_uniform<T>(-std::numeric_limits<T>::digits - 4, -10), "|" + mid + " offset|");
      middle = *gen::uniform_int<int>(0, 1).as("sign of " + mid + " offset (0 -, 1 +)") == 1 ? T(lock + offset)
                                                                                          : T(lock - offset);
    }
  }
  const T a0 = gen::draw(gen::real_in<T>(T(-p), p), name + "[0]");
  const T a2 = gen::draw(gen::real_in<T>(T(-p), p), name + "[2]");
  return {{a0, middle, a2}};
}

/// Tag the lock distance class of a middle angle.
template <class T>
void tag_lock_distance(const EulerSequence& s, const T& middle) {
  const T d = lock_distance(s, middle);
  const T e = orient::eps<T>();
  if (d <= T(T(2) * e)) {
    RC_TAG("lock: at lock (D <= 2 eps)");
  } else if (d < T(T(16) * e)) {
    RC_TAG("lock: grey zone (2 eps < D < 16 eps)");
  } else if (d < T(1e-3)) {
    RC_TAG("lock: near (16 eps <= D < 1e-3)");
  } else {
    RC_TAG("lock: away (D >= 1e-3)");
  }
}

/// A rotation to decompose in convention s: any rotation (gen::rotation, weight 2), or the
/// rotation of angles at or near lock (weight 1), built with orient's quat_from_euler (the input,
/// not the operation under test). Tagged with its class. Named `name` (the angles `name`.angles).
template <class T>
Quat<T> draw_rotation_for(const EulerSequence& s, const std::string& name) {
  if (*gen::uniform_int<int>(0, 2).as(name + " kind (0, 1 any rotation, 2 from angles near lock)") < 2) {
    const Quat<T> q = *gen::rotation<T>().as(name);
    tag_rotation(q);
    return q;
  }
  const EulerAngles<T> e = draw_near_lock<T>(s, name + ".angles");
  tag_lock_distance(s, e[1]);
  return orient::quat_from_euler(s, e);
}

/// The documented lock decomposition of orient's core for angles e at (or within rounding of)
/// lock: in intrinsic order (b0, b1, b2) the third angle is 0 and the first is b0 + k·b2, with
///   Tait–Bryan: k = sign(b1)·parity (R_x(b0)·R_y(±π/2)·R_z(σ·b2) = R_x(b0 ± σ·b2)·R_y(±π/2), σ the
///               parity of the sequence: +1 for a cyclic (x, y, z) order);
///   proper:     k = +1 at θ1 ≈ 0, −1 at θ1 ≈ π;
/// an extrinsic sequence is the reversed intrinsic one (euler.hpp). A middle angle beyond the lock
/// value (outside the canonical range) is reflected into it, as the decomposition returns the twin
/// triple there (the surviving angle is unchanged modulo 2π: both outer angles gain π, k is the same).
template <class T>
EulerAngles<T> documented_lock_angles(const EulerSequence& s, const EulerAngles<T>& e) {
  const bool intrinsic = s.frame == orient::Frame::intrinsic;
  const EulerSequence is = intrinsic ? s : orient::reversed(s);
  const EulerAngles<T> ie = intrinsic ? e : orient::reversed(e);
  const int parity = (orient::axis_index(is.second) - orient::axis_index(is.first) + 3) % 3 == 1 ? 1 : -1;
  const int k = orient::is_tait_bryan(is) ? (ie[1] > T(0) ? parity : -parity) : (ie[1] < T(1) ? 1 : -1);
  const T p = orient::pi<T>(), h = T(orient::pi<T>() / T(2));
  T middle = ie[1];
  if (orient::is_tait_bryan(is)) {
    if (middle > h) middle = T(p - middle);
    if (middle < T(-h)) middle = T(T(-p) - middle);
  } else {
    if (middle < T(0)) middle = T(-middle);
    if (middle > p) middle = T(T(2) * p - middle);
  }
  const EulerAngles<T> r{{orient::wrap_angle(T(ie[0] + T(k) * ie[2])), middle, T(0)}};
  return intrinsic ? r : orient::reversed(r);
}

/// The separation of the Euler-lerp midpoint from the slerp midpoint for the orient rotations of
/// the convention s, evaluated in scalar type R (used in Reference precision).
template <class R>
R lerp_slerp_separation(const EulerSequence& s, const EulerAngles<R>& e0, const EulerAngles<R>& e1) {
  const Quat<R> q0 = orient::quat_from_euler(s, e0);
  Quat<R> q1 = orient::quat_from_euler(s, e1);
  if (orient::dot(q0, q1) < R(0)) q1 = -q1;
  const EulerAngles<R> mid{{R((e0[0] + e1[0]) / R(2)), R((e0[1] + e1[1]) / R(2)), R((e0[2] + e1[2]) / R(2))}};
  return orient::angle_between(orient::normalized(orient::quat_from_euler(s, mid)), orient::normalized(q0 + q1));
}

/// Angles anywhere in [-pi, pi]^3 (weight 2) or at/near gimbal lock for s (weight 1), named after
/// `name` as draw_away_from_lock.
template <class T>
EulerAngles<T> draw_anywhere_or_near_lock(const EulerSequence& s, const std::string& name) {
  const T p = orient::pi<T>();
  if (*gen::uniform_int<int>(0, 2).as(name + " kind (0, 1 anywhere, 2 near gimbal lock)") < 2) {
    const T a0 = gen::draw(gen::real_in<T>(T(-p), p), name + "[0]");
    const T a1 = gen::draw(gen::real_in<T>(T(-p), p), name + "[1]");
    const T a2 = gen::draw(gen::real_in<T>(T(-p), p), name + "[2]");
    return EulerAngles<T>{{a0, a1, a2}};
  }
  return draw_near_lock<T>(s, name);
}

}  // namespace euler_detail

/// Add the Euler law `id` once per convention of B that `eligible(conventions, convention)`
/// accepts, as "id[<convention name>]", each a property of its own with its own counterexample,
/// so that a defect in one convention cannot hide another (the body gets the convention's
/// index). A backend without Euler conventions (or without the capabilities `needs`) gets the law as n/a, and
/// one whose conventions are all ineligible gets it n/a with "backend lists no <what>": never a
/// vacuous pass.
template <class B, class Eligible, class Body>
void per_convention(Registry& r, Needs needs, const std::string& id, const std::string& text, const std::string& tolerance,
                    const std::string& functions, const std::string& needs_text, const std::string& what, Eligible eligible,
                    Body body) {
  const auto table = table_ptr<B>(r);
  if (!table->has_all(needs)) {
    r.not_applicable(id, text, tolerance, "backend has no " + needs_text);
    return;
  }
  const auto cs = backend_at<B>(r).euler_conventions();
  bool any = false;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if (!eligible(cs, cs[i])) continue;
    any = true;
    // A library may list the same sequence twice (Eigen: eulerAngles and EulerAngles): the
    // second one is "<name> #2", and so on, so every id stays unique.
    std::string name(orient::name(cs[i].sequence));
    int same = 1;
    for (std::size_t j = 0; j < i; ++j)
      if (cs[j].sequence == cs[i].sequence) ++same;
    if (same > 1) name += " #" + std::to_string(same);
    r.add(id + "[" + name + "]", text, tolerance, functions + " [" + name + ": " + cs[i].functions + "]",
          std::function<void(Trace*)>([body, i, table](Trace* rec) { body(BackendTag<B>{rec, table.get()}, i); }));
  }
  if (!any) r.not_applicable(id, text, tolerance, "backend lists no " + what);
}

template <class B>
void add_euler_laws(Registry& r) {
  // ---- round trips -------------------------------------------------------------------------
  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.angles_roundtrip",
      "from_quat(to_quat(a)) = a for angles a in orient's canonical ranges with lock distance D >= 1e-2 "
      "(|cos b| for Tait-Bryan, |sin b| for proper Euler), in every convention the backend lists with a "
      "from_quat; angles compared modulo 2 pi. A convention without canonical ranges may instead return the "
      "twin triple (a0 + pi, pi - b or -b, a2 + pi), the only other angles of the same rotation away from lock",
      "outer angles 16 eps / D + 4 eps, middle angle 12 eps: to_quat's rotation error (<= 4 eps, observed 3) "
      "and the matrix entries' 4 eps make an absolute perturbation of <= 8 eps, which the outer angles' "
      "condition number 1/D amplifies (the middle angle, an atan2 of a unit-scale pair, does not); atan2, sin "
      "and cos of the compensation round a few more eps; 2x margin (observed: outer <= 4 eps / D, middle <= 3 "
      "eps). D >= 1e-2 keeps the outer tolerance below 2e-4 rad in float",
      "euler_conventions: to_quat, from_quat", "euler_conventions", "convention with from_quat",
      [](const auto&, const auto& x) { return static_cast<bool>(x.from_quat); },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const EulerAngles<T> e = ed::draw_away_from_lock<T>(s, "a");
        const T d = ed::lock_distance(s, e[1]);
        RC_CLASSIFY(d < T(0.1), "lock distance in [1e-2, 1e-1)");
        const EulerAngles<T> got = c->from_quat(c->to_quat(e));
        const T tol_outer = T(ulps<T>(16) / d + ulps<T>(4));
        const T tol_middle = ulps<T>(12);
        if (ed::angles_within(got, e, tol_outer, tol_middle)) return;
        if (!c->canonical_ranges && ed::angles_within(got, ed::twin(s, e), tol_outer, tol_middle)) {
          RC_TAG("returned the twin triple");
          return;
        }
        RC_FAIL(ed::label(*c) + ": from_quat(to_quat(" + ed::exact_angles(e) + ")) = " + ed::exact_angles(got) +
                ", D = " + exact(d) + ", tolerance outer " + exact(tol_outer) + ", middle " + exact(tol_middle));
      });

  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.rotation_roundtrip",
      "to_quat(from_quat(q)) = q as rotations for ANY rotation q (uniform, near identity, near pi, exact "
      "axes, negated) and for rotations built from angles at gimbal lock, within a few ulps of it, across "
      "the flag threshold and up to 1e-3 from it: the angles may differ there, the rotation may not",
      "40 eps (radians): the decomposition reproduces the rotation to 8 eps where the third angle "
      "compensates the first, to_quat adds 8 eps, and at a flagged lock dropping the third angle costs up to "
      "2 D <= 24 eps (D <= 8 eps as computed, <= 12 eps in truth); observed <= 17.3 eps, at flagged locks",
      "euler_conventions: from_quat, to_quat", "euler_conventions", "convention with from_quat",
      [](const auto&, const auto& x) { return static_cast<bool>(x.from_quat); },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const Quat<T> q = ed::draw_rotation_for<T>(c->sequence, "q");
        const EulerAngles<T> e = c->from_quat(q);
        ed::require(unit_rotations_close(c->to_quat(e), q, ulps<T>(40)),
                    ed::label(*c) + ": to_quat(from_quat(q)) with from_quat(q) = " + ed::exact_angles(e));
      });

  // ---- the meaning of a convention -------------------------------------------------------------
  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.to_quat_is_defining_product",
      "to_quat(seq, a) is the product that defines the convention (euler.hpp): intrinsic (a0, a1, a2) is "
      "q_a0(t0) q_a1(t1) q_a2(t2), extrinsic is q_a2(t2) q_a1(t1) q_a0(t0), with q_e(t) = (cos t/2, sin t/2 e) "
      "about the coordinate axis e (the reference built with orient's quat_from_axis_angle and product); "
      "angles anywhere in [-pi, pi] and at/near lock. This is what makes a backend's convention mean what its "
      "orient name says",
      "16 eps (radians): both sides are three rounded axis quaternions and two products, 8 eps each",
      "euler_conventions: to_quat", "euler_conventions", "convention",
      [](const auto&, const auto&) { return true; },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const EulerAngles<T> e = ed::draw_anywhere_or_near_lock<T>(s, "a");
        const auto axis_q = [](orient::Axis a, const T& angle) {
          Vec3<T> u{T(0), T(0), T(0)};
          u[orient::axis_index(a)] = T(1);
          return orient::quat_from_axis_angle(u, angle);
        };
        const Quat<T> q0 = axis_q(s.first, e[0]), q1 = axis_q(s.second, e[1]), q2 = axis_q(s.third, e[2]);
        const Quat<T> want = s.frame == orient::Frame::intrinsic ? q0 * q1 * q2 : q2 * q1 * q0;
        ed::require(unit_rotations_close(c->to_quat(e), want, ulps<T>(16)),
                    ed::label(*c) + ": to_quat(" + ed::exact_angles(e) + ")");
      });

  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.intrinsic_is_reversed_extrinsic",
      "to_quat(seq, (t0, t1, t2)) = to_quat(reversed(seq), (t2, t1, t0)) as rotations, for every convention "
      "whose reversed sequence (axes in reverse order, the other frame) the backend also lists: intrinsic "
      "x-y-z Euler angles are extrinsic z-y-x fixed angles (the seed's slide 17)",
      "16 eps (radians): two independent to_quat evaluations, 8 eps each (orient: exact, by construction)",
      "euler_conventions: to_quat", "euler_conventions", "convention whose reversed sequence is also listed",
      [](const auto& cs, const auto& x) {
        for (const auto& y : cs)
          if (y.sequence == orient::reversed(x.sequence)) return true;
        return false;
      },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto partner = [&cs](const EulerConvention<T>& x) -> const EulerConvention<T>* {
          for (const EulerConvention<T>& y : cs)
            if (y.sequence == orient::reversed(x.sequence)) return &y;
          return nullptr;
        };
        const auto* c = &cs[index];
        const EulerConvention<T>* rev = partner(*c);
        const EulerAngles<T> e = ed::draw_anywhere_or_near_lock<T>(c->sequence, "t");
        ed::require(rotations_close(c->to_quat(e), rev->to_quat(orient::reversed(e)), ulps<T>(16)),
                    ed::label(*c) + " vs " + ed::label(*rev) + " at " + ed::exact_angles(e));
      });

  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.canonical_ranges",
      "from_quat of any rotation (including rotations at and near gimbal lock) gives angles in orient's "
      "canonical ranges, for every convention that claims them (canonical_ranges): outer angles in (-pi, pi], "
      "middle angle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler), pi being the nearest T",
      "exact: the ranges are closed/half-open intervals with representable ends (atan2 returns at most the "
      "nearest T to pi, and -pi is mapped to +pi)",
      "euler_conventions: from_quat", "euler_conventions", "convention with from_quat and canonical ranges",
      [](const auto&, const auto& x) { return static_cast<bool>(x.from_quat) && x.canonical_ranges; },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const Quat<T> q = ed::draw_rotation_for<T>(s, "q");
        const EulerAngles<T> e = c->from_quat(q);
        const T p = orient::pi<T>(), h = T(orient::pi<T>() / T(2));
        const bool outer = e[0] > T(-p) && e[0] <= p && e[2] > T(-p) && e[2] <= p;
        const bool middle = orient::is_tait_bryan(s) ? (e[1] >= T(-h) && e[1] <= h) : (e[1] >= T(0) && e[1] <= p);
        RC_CLASSIFY(e[0] == p || e[2] == p, "an outer angle is exactly pi");
        if (!(outer && middle))
          RC_FAIL(ed::label(*c) + ": from_quat(" + exact(q) + ") = " + ed::exact_angles(e) +
                  " is outside the canonical ranges");
      });

  // ---- gimbal lock -------------------------------------------------------------------------------
  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.gimbal_flag",
      "for conventions that report gimbal lock, on rotations built from angles at and near lock: the flag is "
      "SET when the middle angle is within rounding of a lock value (lock distance D <= 2 eps: the nearest T "
      "to +-pi/2, 0 or pi, or up to 2 ulps from +-pi/2, 1 ulp from pi, any few ulps from 0), and CLEAR when "
      "D >= 16 eps. Between (2 eps < D < 16 eps) the flag is not asserted: it is a documented grey zone where "
      "the computed distance straddles the 8 eps tolerance by rounding (euler.rotation_roundtrip still holds "
      "there)",
      "2 eps and 16 eps around orient's gimbal_lock_tolerance of 8 eps: the distance the flag tests is a "
      "hypot of two matrix entries that carry up to 4 eps of absolute error (observed <= 3.1 eps), so D <= "
      "2 eps reads as <= 6 eps < 8 eps (set) and D >= 16 eps reads as >= 12 eps > 8 eps (clear)",
      "euler_conventions: gimbal_lock (inputs built with orient::quat_from_euler)", "euler_conventions", "convention reporting gimbal lock",
      [](const auto&, const auto& x) { return x.reports_gimbal_lock && static_cast<bool>(x.gimbal_lock); },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const EulerAngles<T> e = ed::draw_near_lock<T>(s, "a");
        ed::tag_lock_distance(s, e[1]);
        const T d = ed::lock_distance(s, e[1]);
        const bool flag = c->gimbal_lock(orient::quat_from_euler(s, e));
        RC_CLASSIFY(flag, "flag set");
        if (d <= ulps<T>(2) && !flag)
          RC_FAIL(ed::label(*c) + ": not flagged at lock, angles " + ed::exact_angles(e) + ", D = " + exact(d));
        if (d >= ulps<T>(16) && flag)
          RC_FAIL(ed::label(*c) + ": flagged away from lock, angles " + ed::exact_angles(e) + ", D = " + exact(d));
      });

  per_convention<B>(
      r, {Capability::euler_conventions, Capability::checks_bad_input}, "euler.at_lock_choice",
      "orient's documented choice when the lock flag is set: the third intrinsic angle (the first extrinsic "
      "one) is exactly 0, and the first intrinsic angle carries the whole rotation about the aligned axes: "
      "wrap(b0 + k b2) of the generating intrinsic-order angles (k = sign(b1) times the sequence's parity "
      "for Tait-Bryan, +1 at b1 = 0 and -1 at b1 = pi for proper Euler); the middle angle is the generating "
      "one, reflected into its canonical range when it lies beyond the lock value (pi - b1 past +-pi/2, -b1 "
      "below 0, 2 pi - b1 past pi: the twin triple, whose surviving angle is the same modulo 2 pi)",
      "exact 0 for the dropped angle; 16 eps for the surviving and the middle angles: the reference sum and "
      "its wrap round twice (<= 2 eps each, values below 2 pi), the input rotation is within 4 eps of the "
      "angles', the atan2 of two entries with 4 eps errors adds about 4 eps, and a flagged D <= 12 eps changes "
      "the lock-limit formula only at O(D^2); observed <= 6 eps",
      "euler_conventions: from_quat, gimbal_lock", "euler_conventions with orient's lock choice (checks_bad_input)",
      "convention reporting gimbal lock",
      [](const auto&, const auto& x) {
        return static_cast<bool>(x.from_quat) && x.reports_gimbal_lock && static_cast<bool>(x.gimbal_lock);
      },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const EulerAngles<T> e = ed::draw_near_lock<T>(s, "a");
        ed::tag_lock_distance(s, e[1]);
        const Quat<T> q = orient::quat_from_euler(s, e);
        if (!c->gimbal_lock(q)) {
          RC_TAG("not flagged: no choice to check");
          return;
        }
        const EulerAngles<T> got = c->from_quat(q);
        const std::size_t dropped = s.frame == orient::Frame::intrinsic ? 2 : 0;
        if (!(got[dropped] == T(0)))
          RC_FAIL(ed::label(*c) + ": flagged, but the dropped angle is not 0: from_quat = " + ed::exact_angles(got) +
                  " for angles " + ed::exact_angles(e));
        const EulerAngles<T> want = ed::documented_lock_angles(s, e);
        if (!ed::angles_within(got, want, ulps<T>(16), ulps<T>(16)))
          RC_FAIL(ed::label(*c) + ": at lock from_quat = " + ed::exact_angles(got) + ", documented " +
                  ed::exact_angles(want) + " for angles " + ed::exact_angles(e));
      });

  // ---- interpolation of Euler angles (the seed's slide 18) --------------------------------------
  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.lerp_is_not_rotation_interpolation",
      "Tait-Bryan conventions: the Euler lerp midpoint to_quat((a0 + a1)/2) is NOT the slerp midpoint "
      "normalized(q0 + q1') (q1' = +-to_quat(a1), sign-aligned with q0 = to_quat(a0)). Two classes. (A, proved) "
      "a0, a1 differ by d0, d2 in the outer angles (0.2 <= |di| <= pi/2) and not in the middle one, with "
      "|cos b| >= 0.1: by left/right invariance the separation is exactly 2 atan2(|Q cos b|, P -+ Q sin b), "
      "P = cos(d0/4)cos(d2/4), Q = sin(d0/4)sin(d2/4), so it is at least L = 2 atan2(|Q| |cos b|, P + |Q|) >= "
      "5.0e-4; asserted >= L - 64 eps. (B, measured) every angle differs by at least 0.2 (outer ones up to pi), "
      "both middle angles in [-1.47, 1.47]: no lower bound is proved; a grid and local search over the class "
      "(the separation depends only on b0 and the differences) found an infimum of about 1.4e-3, at the class "
      "boundary; asserted > 2e-4, and the case's separation is recomputed in 134-bit MPFR and required > 1e-3, "
      "so that a failure says whether the backend or the measured class bound is at fault",
      "a separation, not a closeness: L - 64 eps (class A: the two midpoints carry 8 + 8 + 16 eps of rotation "
      "error plus the midpoint sum's rounding, doubled) and 2e-4 (class B: seven times below the measured "
      "infimum, > 1000 times above float rounding)",
      "euler_conventions: to_quat", "euler_conventions", "Tait-Bryan convention",
      [](const auto&, const auto& x) { return orient::is_tait_bryan(x.sequence); },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        namespace m = orient::math;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const T p = orient::pi<T>(), bmax(1.47);
        const auto signed_in = [](const T& lo, const T& hi, const std::string& name) {
          const T v = gen::draw(gen::real_in<T>(lo, hi), "|" + name + "|");
          return *gen::uniform_int<int>(0, 1).as("sign of " + name + " (0 +, 1 -)") == 1 ? T(-v) : v;
        };
        const bool proved =
            *gen::uniform_int<int>(0, 1).as("class (0 A: outer angles differ, 1 B: all three differ)") == 0;
        const T a00 = gen::draw(gen::real_in<T>(T(-p), p), "a0[0]");
        const T a01 = gen::draw(gen::real_in<T>(T(-bmax), bmax), "a0[1]");
        const T a02 = gen::draw(gen::real_in<T>(T(-p), p), "a0[2]");
        const EulerAngles<T> a0{{a00, a01, a02}};
        EulerAngles<T> a1 = a0;
        if (proved) {
          RC_TAG("class A: outer angles differ (proved bound)");
          a1[0] = T(a0[0] + signed_in(T(0.2), T(p / T(2)), "a1[0] - a0[0]"));
          a1[2] = T(a0[2] + signed_in(T(0.2), T(p / T(2)), "a1[2] - a0[2]"));
        } else {
          RC_TAG("class B: all three differ (measured bound)");
          a1[0] = T(a0[0] + signed_in(T(0.2), p, "a1[0] - a0[0]"));
          a1[2] = T(a0[2] + signed_in(T(0.2), p, "a1[2] - a0[2]"));
          // The middle angle moves by at least 0.2 towards the side with room (>= 1.47 on one side).
          const bool up =
              *gen::uniform_int<int>(0, 1).as("a1[1] moves (0 down, 1 up; the other way without room)") == 1;
          const T room_up = T(bmax - a0[1]), room_down = T(a0[1] + bmax);
          const bool go_up = up ? room_up >= T(0.2) : room_down < T(0.2);
          const T room = go_up ? room_up : room_down;
          const T step = gen::draw(gen::real_in<T>(T(0.2), room), "|a1[1] - a0[1]|");
          a1[1] = go_up ? T(a0[1] + step) : T(a0[1] - step);
          RC_PRE(m::abs(T(a1[1] - a0[1])) >= T(0.2) && m::abs(a1[1]) <= bmax);
        }
        const Quat<T> q0 = c->to_quat(a0);
        Quat<T> q1 = c->to_quat(a1);
        if (orient::dot(q0, q1) < T(0)) q1 = -q1;
        const Quat<T> slerp_mid = orient::normalized(q0 + q1);
        const EulerAngles<T> mid{{T((a0[0] + a1[0]) / T(2)), T((a0[1] + a1[1]) / T(2)), T((a0[2] + a1[2]) / T(2))}};
        const T separation = orient::angle_between(orient::normalized(c->to_quat(mid)), slerp_mid);
        const std::string where = ed::label(*c) + ": a0 = " + ed::exact_angles(a0) + ", a1 = " + ed::exact_angles(a1) +
                                  ", separation " + exact(separation);
        if (proved) {
          // The class's exact lower bound at this case, in T (rounding far below the bound's 5e-4).
          const T pp = T(m::cos(T((a1[0] - a0[0]) / T(4))) * m::cos(T((a1[2] - a0[2]) / T(4))));
          const T qq = m::abs(T(m::sin(T((a1[0] - a0[0]) / T(4))) * m::sin(T((a1[2] - a0[2]) / T(4)))));
          const T bound = T(T(2) * m::atan2(T(qq * m::abs(m::cos(a0[1]))), T(pp + qq)));
          if (!(separation >= T(bound - ulps<T>(64))))
            RC_FAIL(where + " below the proved bound " + exact(bound));
        } else {
          using R = Reference;
          const auto ref = [](const EulerAngles<T>& a) {
            return EulerAngles<R>{{R(a[0]), R(a[1]), R(a[2])}};
          };
          const R ref_separation = ed::lerp_slerp_separation<R>(s, ref(a0), ref(a1));
          if (!(ref_separation > R(1e-3)))
            RC_FAIL(where + ": the CLASS BOUND is refuted (not a backend bug): in MPFR the separation is " +
                    exact(ref_separation));
          if (!(separation > T(2e-4))) RC_FAIL(where + " <= 2e-4 (MPFR: " + exact(ref_separation) + ")");
        }
      });

  per_convention<B>(
      r, {Capability::euler_conventions}, "euler.single_axis_lerp_is_slerp",
      "when two angle triples differ in ONE angle only (any of the three, by |d| <= 3 < pi), the Euler lerp "
      "midpoint IS the slerp midpoint: q(t) = L q_e(t_i + t d) R is a one-parameter subgroup times fixed "
      "rotations, i.e. a geodesic traversed at constant speed, in every convention (the positive case of "
      "slide 18: Euler lerp is right exactly when only one angle moves)",
      "24 eps (radians): to_quat of the midpoint (8 eps) and the slerp midpoint from two to_quat results (8 eps "
      "each, and normalized(q0 + q1) does not amplify them since |q0 + q1| = 2 cos(d/4) >= 1.46), and the "
      "midpoint angle's rounding (2 eps); observed <= 4.5 eps. |d| <= 3 keeps q0.q1 = cos(d/2) >= 0.07, so "
      "the sign alignment is never decided by rounding",
      "euler_conventions: to_quat", "euler_conventions", "convention",
      [](const auto&, const auto&) { return true; },
      [](auto tag, std::size_t index) {
        OC_BACKEND(tag);
        namespace ed = euler_detail;
        const ed::Conventions<T> cs = bk.euler_conventions();
        const auto* c = &cs[index];
        const EulerSequence s = c->sequence;
        const EulerAngles<T> a0 = ed::draw_anywhere_or_near_lock<T>(s, "a0");
        const std::size_t i = *gen::uniform_int<std::size_t>(0, 2).as("moving angle (0 first, 1 middle, 2 third)");
        RC_TAG(i == 0 ? "first angle moves" : (i == 1 ? "middle angle moves" : "third angle moves"));
        EulerAngles<T> a1 = a0;
        a1[i] = T(a0[i] + gen::draw(gen::real_in<T>(T(-3), T(3)), "a1[i] - a0[i]"));
        const Quat<T> q0 = c->to_quat(a0);
        Quat<T> q1 = c->to_quat(a1);
        if (orient::dot(q0, q1) < T(0)) q1 = -q1;
        EulerAngles<T> mid = a0;
        mid[i] = T((a0[i] + a1[i]) / T(2));
        ed::require(rotations_close(c->to_quat(mid), orient::normalized(q0 + q1), ulps<T>(24)),
                    ed::label(*c) + ": a0 = " + ed::exact_angles(a0) + ", a1 = " + ed::exact_angles(a1));
      });
}

}  // namespace orientcheck
