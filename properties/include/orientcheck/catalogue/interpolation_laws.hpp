// orientcheck/catalogue/interpolation_laws.hpp — the laws of interpolation, for every method a
// backend offers (its interpolators()), and the seed's observations about lerp and slerp.
//
// Each law is registered once per method, as "interp.<law>[<method>]", and only where the
// method's traits say the law applies (a normalizing method is held to unit norm, a method
// claiming exact slerp to constant angular velocity, an approximation to its own
// exact-arithmetic error plus rounding). A known-defective method (the seed's slide-46
// transcription) is still run through the laws it violates, marked expected_to_fail: the suite
// must catch it.
//
// Shared tolerance reasoning (ε of the backend's scalar):
// - every method here is a blend w_p·p + w_q·q' of unit quaternions with weights computed in a
//   few to ~20 rounded steps (Eberly n = 16: 16 nested multiply-adds, each ≤ 2ε relative to a
//   partial result ≤ 1), then at most a normalization (≤ 3ε); so the result is within 64ε of
//   the method's exact-arithmetic value, component-wise, for unit inputs on the short arc;
// - angles are measured with orient::angle_between (accurate for nearly equal rotations), or
//   the 4D angle 2·atan2(|a − b|, |a + b|), which add ~4ε of their own;
// - on the long arc (p·q < 0 with no shortest path) slerp's great circle is fixed by
//   q − (p·q)p, of size sin α: the problem's own condition number there is 1/sin α, and the
//   allowance is scaled by it.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include <orient/interpolate.hpp>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../scalars.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {


namespace interp_detail {

template <class R, class T>
Quat<R> to_ref(const Quat<T>& q) {
  return {R(q.w), R(q.x), R(q.y), R(q.z)};
}

/// The 4D angle between the directions of a and b, in [0, π]: 2·atan2(|â − b̂|, |â + b̂|).
template <class T>
T angle4(const Quat<T>& a, const Quat<T>& b) {
  const Quat<T> x = orient::normalized(a), y = orient::normalized(b);
  return T(T(2) * orient::math::atan2(orient::norm(x - y), orient::norm(x + y)));
}

/// The component of f outside span(p, q) (absolute), computed in reference precision R
/// (so the check itself adds no error): two Gram–Schmidt passes against p, then against the
/// unit direction of q − (p·q)p when it is nonzero.
template <class R, class T>
R out_of_plane(const Quat<T>& p_in, const Quat<T>& q_in, const Quat<T>& f_in) {
  const Quat<R> p = orient::normalized(to_ref<R>(p_in)), q = to_ref<R>(q_in), f = to_ref<R>(f_in);
  Quat<R> u = q - orient::dot(p, q) * p;
  u = u - orient::dot(p, u) * p;
  Quat<R> res = f - orient::dot(f, p) * p;
  if (orient::norm(u) > R(0)) {
    u = orient::normalized(u);
    res = res - orient::dot(res, u) * u;
  }
  res = res - orient::dot(res, p) * p;
  return orient::norm(res);
}

/// Exact slerp of the (exact) inputs along the method's path, in reference precision.
template <class R, class T>
Quat<R> reference_slerp(const Quat<T>& p, const Quat<T>& q, const T& t, bool shortest) {
  return orient::slerp(to_ref<R>(p), to_ref<R>(q), R(t), shortest ? orient::Path::shortest : orient::Path::as_given);
}

}  // namespace interp_detail

template <class B>
void add_interpolation_laws(Registry& r) {
  using T = typename B::scalar;
  using R = ReferenceFor<T>;
  using namespace interp_detail;
  if (!has<B>(r, Capability::interpolators)) {
    r.not_applicable("interp.*", "every interpolation law", "-", "backend has no interpolators");
  } else {
    // Each body fetches its method from the backend it is given (bk's interpolators, recording
    // into the runner's recorder), by index: the registration's copy records nowhere.
    const std::vector<Interpolator<T>> methods = backend_at<B>(r).interpolators();
    const auto tbl = table_ptr<B>(r);
    for (std::size_t mi = 0; mi < methods.size(); ++mi) {
      const Interpolator<T>& m = methods[mi];
      const std::string tagname = "[" + m.name + "]";
      const InterpolatorTraits tr = m.traits;
      const auto known_fail = [&tr](const char* law_name) {
        return std::find(tr.known_failures.begin(), tr.known_failures.end(), law_name) != tr.known_failures.end();
      };

      // ---- endpoints ----
      r.add("interp.endpoint_start" + tagname, "f(p, q, 0) = p as a rotation",
            "16 eps: the weights at t = 0 are 1 and 0 to within a few roundings, then a normalization",
            m.functions,
            [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
              const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
              tag_pair(p, q);
              OC_ASSERT(rotations_close(fn(p, q, T(0)), p, ulps<T>(16)));
            },
            known_fail("endpoint_start"));
      r.add("interp.endpoint_end" + tagname, "f(p, q, 1) = q as a rotation",
            "16 eps: the weights at t = 1 are 0 and 1 to within a few roundings, then a normalization",
            m.functions,
            [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
              const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
              tag_pair(p, q);
              OC_ASSERT(rotations_close(fn(p, q, T(1)), q, ulps<T>(16)));
            },
            known_fail("endpoint_end"));

      // ---- unit norm ----
      if (tr.normalizes) {
        r.add("interp.unit" + tagname, "|f(p, q, t)| = 1 for a normalizing method",
              "8 eps: a normalization is a sum of 4 squares, a square root and a product (or division)",
              m.functions, [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                const T t = gen::draw(gen::unit_real<T>(), "t");
                tag_pair(p, q);
                OC_ASSERT(scalars_close(orient::norm(fn(p, q, t)), T(1), ulps<T>(8), T(1)));
              });
      }

      // ---- in the plane of p and q ----
      r.add("interp.in_plane" + tagname, "f(p, q, t) lies in the plane spanned by p and q (a great circle, or a chord)",
            "8 eps (absolute; the blend's weights sum to 1 and a normalized result has norm 1), measured in "
            "reference precision: only the method's rounding leaves the plane. On the long arc (no shortest path, "
            "p . q < 0) times 2/sin(alpha): the plane is then fixed by q - (p . q)p of size sin(alpha), and a "
            "normalization divides by |lerp| >= sin(alpha)/2. Exact antipodes (sin(alpha) < eps) have no plane: "
            "not asserted",
            m.functions, [mi, tr, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
              const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
              const T t = gen::draw(gen::unit_real<T>(), "t");
              tag_pair(p, q);
              T kappa(1);
              if (!tr.shortest_path && orient::dot(p, q) < T(0)) {
                const T s = orient::math::sin(angle4(p, q));
                if (!(s > ulps<T>(1))) {
                  RC_TAG("antipodal as given: no plane, not asserted");
                  return;
                }
                kappa = T(T(2) / s);
              }
              const R off = out_of_plane<R>(p, q, fn(p, q, t));
              if (!(off <= R(T(ulps<T>(8) * kappa)))) RC_FAIL("out of plane by " + exact(off) + " at t = " + exact(t));
            });

      // ---- symmetry ----
      if (tr.symmetric || known_fail("symmetric")) {
        r.add("interp.symmetric" + tagname, "f(p, q, t) = f(q, p, 1 - t) as rotations",
              "32 eps: two evaluations (<= 16 eps each on the short arc; t and 1 - t are both exact for the "
              "generated t = k/2^p)",
              m.functions, [mi, tr, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                const T t = gen::draw(gen::unit_real<T>(), "t");
                tag_pair(p, q);
                if (!tr.shortest_path && orient::dot(p, q) < T(0)) {
                  RC_TAG("long arc: tolerance scaled by 1/sin(alpha)");
                }
                const T s = orient::math::sin(angle4(p, q));
                const T kappa = (!tr.shortest_path && orient::dot(p, q) < T(0)) ? T(T(1) / orient::math::max(s, orient::eps<T>())) : T(1);
                const Quat<T> a = fn(p, q, t), b = fn(q, p, T(T(1) - t));
                // A method that does not normalize (lerp) returns exactly 0 for q = -p at t = 1/2,
                // the midpoint of a chord through the origin: no rotation, and the same on both
                // sides. rotations_close rejects a zero result (it is no rotation), so equality of
                // two exact zeros is checked here, and only for such a method.
                const auto zero = [](const Quat<T>& x) { return x.w == T(0) && x.x == T(0) && x.y == T(0) && x.z == T(0); };
                if (!tr.normalizes && zero(a) && zero(b)) {
                  RC_TAG("both sides exactly 0 (a non-normalizing blend of antipodal keys at the midpoint)");
                  return;
                }
                OC_ASSERT(rotations_close(a, b, T(ulps<T>(32) * kappa)));
              },
              known_fail("symmetric"));
      }

      // ---- monotone ----
      if (tr.monotone || known_fail("monotone"))
      r.add("interp.monotone" + tagname,
            "the 4D angle from p to f(p, q, t) does not decrease as t grows (p taken with the sign of the "
            "method's own start f(p, q, 0): a method may run its path from -p, the same rotation)",
            "16 eps of slack between the two angles: each is computed to ~8 eps", m.functions,
            [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
              const auto [p0, q] = *gen::rotation_pair<T>().as("keys (p, q)");
              T t1 = gen::draw(gen::unit_real<T>(), "t1 (swapped with t2 if larger)");
              T t2 = gen::draw(gen::unit_real<T>(), "t2 (swapped with t1 if smaller)");
              if (t2 < t1) std::swap(t1, t2);
              tag_pair(p0, q);
              const Quat<T> p = orient::dot(p0, fn(p0, q, T(0))) < T(0) ? -p0 : p0;
              const T a1 = angle4(p, fn(p0, q, t1)), a2 = angle4(p, fn(p0, q, t2));
              if (!(a1 <= T(a2 + ulps<T>(16)))) {
                RC_FAIL("angle at t1 = " + exact(t1) + " is " + exact(a1) + ", at t2 = " + exact(t2) + " only " +
                        exact(a2));
              }
            },
            known_fail("monotone"));

      // ---- shortest path / long way (the seed's slide 49) ----
      if (tr.shortest_path) {
        r.add("interp.shortest_path" + tagname,
              "f never rotates further from p than q is: angle(p, f(p, q, t)) <= angle(p, q) (the short arc, "
              "also when p . q < 0)",
              "16 eps: two rotation angles measured to ~8 eps each", m.functions, [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                const T t = gen::draw(gen::unit_real<T>(), "t");
                tag_pair(p, q);
                RC_ASSERT(orient::angle_between(p, orient::normalized(fn(p, q, t))) <=
                          T(orient::angle_between(p, q) + ulps<T>(16)));
              },
              known_fail("shortest_path"));
      }
      if (tr.symmetric && tr.endpoints) {
        if (tr.shortest_path) {
          r.add("interp.midpoint_is_halfway" + tagname,
                "f(p, q, 1/2) is the rotation halfway between p and q: angle(p, f) = angle(p, q)/2 (a symmetric "
                "method in the plane of p and q must hit the bisector)",
                "32 eps + 4 eps * angle: the midpoint's direction to 16 eps, and two angle measurements", m.functions,
                [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                  const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                  tag_pair(p, q);
                  const T theta = orient::angle_between(p, q);
                  const T got = orient::angle_between(p, orient::normalized(fn(p, q, T(0.5))));
                  OC_ASSERT(scalars_close(got, T(theta / T(2)), ulps<T>(4), T(T(8) + theta)));
                });
        } else {
          r.add("interp.long_way_without_shortest_path" + tagname,
                "without shortest path, interpolating toward q with p . q < 0 takes the long way (the seed's slide "
                "49): the midpoint is pi - theta/2 from p instead of theta/2",
                "32 eps + 4 eps * angle, times the long arc's condition number 1/sin(alpha)", m.functions, [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                  auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q; q is negated if p . q > 0)");
                  if (orient::dot(p, q) > T(0)) q = -q;  // make the long way the given one
                  tag_pair(p, q);
                  const T s = orient::math::sin(angle4(p, q));
                  RC_PRE(s > T(0));  // p = -q exactly: no unique path (covered by the endpoint laws)
                  const T theta = orient::angle_between(p, q);
                  const T got = orient::angle_between(p, orient::normalized(fn(p, q, T(0.5))));
                  OC_ASSERT(scalars_close(got, T(orient::pi<T>() - theta / T(2)), T(ulps<T>(4) / s),
                                          T(T(8) + orient::pi<T>())));
                });
        }
      }

      // ---- accuracy against exact slerp ----
      {
        const bool exact_claim = tr.exact_slerp;
        const auto ref_fn = m.exact;
        r.add("interp.accuracy" + tagname,
              exact_claim ? "f(p, q, t) = slerp(p, q, t) to rounding (the method claims exact slerp)"
                          : "angle(f(p, q, t), slerp) <= the method's own exact-arithmetic error at this input "
                            "(evaluated in reference precision) + rounding",
              exact_claim ? "32 eps of angle (64 eps times 1/sin(alpha) on the long arc): the reference slerp is exact "
                            "to 1e-40; the method's rounding is at most ~16 eps per component"
                          : "64 eps of angle on top of the exact-arithmetic error: at most ~20 rounded steps of "
                            "magnitude <= 1, see the header",
              m.functions, [mi, ref_fn, tr, exact_claim, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                const T t = gen::draw(gen::unit_real<T>(), "t");
                tag_pair(p, q);
                const bool long_arc = !tr.shortest_path && orient::dot(p, q) < T(0);
                const T s = orient::math::sin(angle4(p, q));
                if (long_arc && !(s > T(ulps<T>(1)))) {
                  RC_TAG("antipodal as given: slerp undefined, not asserted");
                  return;
                }
                R allowed = R(ulps<T>(exact_claim ? 32 : 64));
                if (long_arc) allowed = R(allowed / R(s));
                // The method's approximation error in exact arithmetic at this input (0 for exact slerp).
                if (!exact_claim && ref_fn) {
                  allowed += orient::angle_between(orient::normalized(ref_fn(to_ref<R>(p), to_ref<R>(q), R(t))),
                                                   reference_slerp<R>(p, q, t, tr.shortest_path));
                }
                const Quat<T> got = fn(p, q, t);
                const Quat<R> got_r = orient::normalized(to_ref<R>(got));
                R err = orient::angle_between(got_r, reference_slerp<R>(p, q, t, tr.shortest_path));
                // Toward q or toward -q: the sign of p . q decides, and when that is within rounding of
                // 0 (p and q a 180-degree rotation apart) both arcs are equally short and either is
                // right, with the same approximation error (it depends only on |p . q| and t).
                if (tr.shortest_path && orient::math::abs(orient::dot(p, q)) <= ulps<T>(4)) {
                  RC_TAG("p . q within rounding of 0: either arc is shortest");
                  for (const Quat<T>& qq : {q, Quat<T>(-q)}) {
                    const R e = orient::angle_between(got_r, reference_slerp<R>(p, qq, t, false));
                    if (e < err) err = e;
                  }
                }
                if (!(err <= allowed)) {
                  RC_FAIL("angle to exact slerp " + exact(err) + " > allowed " + exact(allowed) + " at t = " +
                          exact(t) + "; got " + exact(got));
                }
              });
      }

      // ---- exact slerp: constant angular velocity (the seed's slides 8 and 42) ----
      if (tr.exact_slerp && tr.shortest_path) {
        r.add("interp.constant_angular_velocity" + tagname, "angle(p, f(p, q, t)) = t * angle(p, q): equal intervals of angle",
              "32 eps + 8 eps * angle: the result's rounding (16 eps) and two angle measurements", m.functions, [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                const T t = gen::draw(gen::unit_real<T>(), "t");
                tag_pair(p, q);
                const T theta = orient::angle_between(p, q);
                const T got = orient::angle_between(p, orient::normalized(fn(p, q, t)));
                OC_ASSERT(scalars_close(got, T(t * theta), ulps<T>(8), T(T(4) + theta)));
              });
        r.add("interp.slerp_from_identity_halves_the_angle" + tagname,
              "slerp(identity, q, 1/2) rotates by half of q's angle about q's axis (the seed's slide 50: use slerp "
              "with the identity, not 0.5 q)",
              "32 eps: slerp's rounding and the axis-angle construction of the expected half rotation", m.functions,
              [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const Quat<T> q = orient::canonical(*gen::rotation<T>().as("q (before canonical)"));
                tag_rotation(q);
                const orient::AxisAngle<T> aa = orient::axis_angle_from_quat(q);
                const Quat<T> half = orient::quat_from_axis_angle(aa.axis, T(aa.angle / T(2)));
                OC_ASSERT(rotations_close(fn(Quat<T>::identity(), q, T(0.5)), half, ulps<T>(32)));
              });
      }

      // ---- the seed's observations on lerp (slides 9 and 43) ----
      if (tr.linear_blend && !tr.normalizes && tr.shortest_path) {
        r.add("interp.lerp_is_not_unit" + tagname,
              "the halfway lerp of two unit quaternions is shorter than 1: |lerp(p, q, 1/2)| = cos(alpha/2) "
              "(it cuts across the sphere)",
              "8 eps relative: the blend and the norm", m.functions, [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                tag_pair(p, q);
                const T alpha = angle4(p, orient::dot(p, q) < T(0) ? Quat<T>(-q) : q);
                OC_ASSERT(scalars_close(orient::norm(fn(p, q, T(0.5))), orient::math::cos(T(alpha / T(2))), ulps<T>(8),
                                        T(1)));
              });
      }
      if (tr.linear_blend && tr.shortest_path) {
        r.add("interp.faster_in_the_middle" + tagname,
              "a linear blend covers more arc in the middle: for rotations of at least 0.5 rad the angle covered for "
              "t in [0.4, 0.6] exceeds a fifth of the whole (the seed's slides 9 and 43)",
              "a separation: in exact arithmetic the excess over 0.2 * angle is > 6e-4 rad for 4D angles >= 0.25 "
              "(nlerp's rate at t = 1/2 is 2 tan(alpha/2) > alpha); asserted > 0, far above 32 eps of rounding",
              m.functions, [mi, tbl](Trace* rec) {
              const auto fn = method_fn<B>(tbl, rec, mi);
                const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
                tag_pair(p, q);
                const T alpha = angle4(p, orient::dot(p, q) < T(0) ? Quat<T>(-q) : q);
                RC_PRE(alpha >= T(0.25));
                const T covered = T(angle4(p, fn(p, q, T(0.6))) - angle4(p, fn(p, q, T(0.4))));
                if (!(covered > T(T(0.2) * alpha))) {
                  RC_FAIL("covered " + exact(covered) + " <= 0.2 * " + exact(alpha));
                }
              });
      }
    }
  }

  // ---- keyframe preprocessing (the seed's slide 49) ----
  law<B>(
      r, {Capability::align_keyframe_signs}, "keyframes.consecutive_dots_nonnegative",
      "after sign alignment, consecutive keys have p_i . p_(i+1) >= 0, and every key is the same rotation as before",
      "exact: only signs change", "align_keyframe_signs", "align_keyframe_signs", [](auto tag) {
        using BK = typename decltype(tag)::type;  // T is the enclosing function's scalar
        [[maybe_unused]] const BK bk = backend_with<BK>(tag);
        const std::size_t n = *gen::uniform_int<std::size_t>(0, 12).as("number of keys");
        std::vector<Quat<T>> keys, before;
        for (std::size_t i = 0; i < n; ++i) keys.push_back(*gen::rotation<T>().as("key " + std::to_string(i)));
        before = keys;
        bk.align_keyframe_signs(keys);
        for (std::size_t i = 0; i < n; ++i) {
          RC_ASSERT(keys[i] == before[i] || keys[i] == -before[i]);
          if (i > 0) RC_ASSERT(orient::dot(keys[i - 1], keys[i]) >= T(0));
        }
      });
}

}  // namespace orientcheck
