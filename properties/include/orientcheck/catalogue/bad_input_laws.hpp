// orientcheck/catalogue/bad_input_laws.hpp — orient's documented bad-input behaviour holds for
// generated bad inputs: NaN, Inf, zero and subnormal components, non-unit quaternions,
// non-orthogonal and reflecting matrices, zero vectors and axes.
//
// Two kinds of law:
//  - bad_input.<law>: orient's whole documented contract (lib/README.md, "Bad input"), with its
//    *_checked variants, for backends that declare checks_bad_input (orient's own). None of them
//    may crash, hang, or return a finite-looking value for a non-finite input ("silent garbage").
//  - bad_input.documented.<input>[<function>]: one law per result a library documents for one class of
//    bad input (backend.hpp, DeclaredBadInput; every backend, orient's core included), which
//    holds the library to its documentation over every variant of that input class
//    (bad_input_probes.hpp). What a library does not document is surveyed by the conformance
//    report and listed as a note, never judged against orient's choices.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/transform.hpp>
#include <orient/two_vectors.hpp>

#include "../backend.hpp"
#include "../bad_input_probes.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../tolerance.hpp"
#include "../traced.hpp"
#include "law.hpp"

namespace orientcheck {

namespace bad_detail {

/// A quaternion with one or more components NaN or ±Inf (the others from a rotation).
template <class T>
Quat<T> non_finite_quaternion() {
  Quat<T> q = *gen::rotation<T>().as("q before its bad components");
  const int which = *gen::uniform_int<int>(1, 15).as(
      "bad components (bit 0 w, 1 x, 2 y, 3 z)");  // a nonempty subset of the 4 components
  T* c[4] = {&q.w, &q.x, &q.y, &q.z};
  for (int i = 0; i < 4; ++i)
    if (which & (1 << i)) *c[i] = gen::draw(gen::non_finite<T>(), std::string("q.") + "wxyz"[i]);
  RC_TAG(orient::math::isnan(q.w) || orient::math::isnan(q.x) || orient::math::isnan(q.y) || orient::math::isnan(q.z)
             ? "non-finite: has NaN"
             : "non-finite: Inf only");
  return q;
}

template <class T>
bool all_nan_or_inf_somewhere(const Quat<T>& q) {
  return !orient::isfinite(q);
}

}  // namespace bad_detail

/// One law per DeclaredBadInput of B: the documented outcome for every variant of the input
/// class, at finite rests drawn from the generators.
template <class B>
void add_documented_bad_input_laws(Registry& r) {
  const auto table = table_ptr<B>(r);
  if (table->has_declared_bad_input) {
    using T = typename B::scalar;
    const std::vector<BadInputProbe<T>> probes = table->bad_input_probes();
    const std::map<std::string, std::string>& library = table->library_functions;
    for (const DeclaredBadInput& d : table->declared_bad_input) {
      const std::string id = std::string("bad_input.documented.") + to_string(d.input) + "[" + d.function + "]";
      const std::string text = d.function + " of a " + describe(d.input) + " returns " + to_string(d.outcome) +
                               ", as the library documents (" + d.evidence + ")";
      const std::string tolerance = "exact: the documented outcome, for every variant of the input class";
      const auto probe = std::find_if(probes.begin(), probes.end(),
                                      [&](const BadInputProbe<T>& p) { return p.function == d.function && p.input == d.input; });
      if (probe == probes.end()) {
        r.not_applicable(id, text, tolerance, "declared, but the backend has no " + d.function + " to probe with a " +
                                                  describe(d.input));
        continue;
      }
      const std::string base = d.function.substr(0, d.function.find('['));
      const auto lf = library.find(base);
      const std::string fns = lf != library.end() ? lf->second : "";
      r.add(id, text, tolerance, d.function,
            [p = *probe, want = d.outcome, fns](Trace* rec) {
              const int v = *gen::uniform_int<int>(0, p.variants - 1).as("bad-input variant");
              const Quat<T> q = *gen::rotation<T>().as("finite rest: q");
              const Quat<T> q2 = *gen::rotation<T>().as("finite rest: q2");
              const Vec3<T> x = *gen::vector<T>().as("finite rest: p");
              const BadInputObservation o = p.observe(v, q, q2, x);
              RC_TAG(to_string(o.outcome));
              if (o.outcome != want) {
                record_documented_bad_input(rec, p.function, fns, o.input, o.result + " (" + to_string(o.outcome) + ")",
                                            std::string("documented: ") + to_string(want), describe(p.input),
                                            o.outcome == BadInputOutcome::non_finite);
                RC_FAIL(p.function + "(" + o.input + ") = " + o.result + ": " + to_string(o.outcome) +
                        ", where the library documents " + to_string(want));
              }
            });
    }
  }
}

template <class B>
void add_bad_input_laws(Registry& r) {
  add_documented_bad_input_laws<B>(r);
    const std::string needs = "orient's documented bad-input contract (checks_bad_input)";

  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.zero_quaternion",
      "normalize(0) = identity, inverse(0) is NaN, to_matrix(0) is NaN; the checked variants report zero_norm",
      "exact (documented results)", "normalize, inverse, to_matrix", needs, [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> zero{T(0), T(0), T(0), T(0)};
        const Quat<T> signed_zero{T(-0.0), T(0), T(-0.0), T(0)};
        const Quat<T> z = *rc::gen::element(zero, signed_zero).as("zero quaternion");
        RC_ASSERT(bk.normalize(z) == Quat<T>::identity());
        RC_ASSERT(!orient::isfinite(bk.inverse(z)));
        RC_ASSERT(!orient::isfinite(bk.to_matrix(z)));
        RC_ASSERT(orient::normalized_checked(z).error() == orient::Error::zero_norm);
        RC_ASSERT(orient::inverse_checked(z).error() == orient::Error::zero_norm);
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.non_finite_quaternion_propagates",
      "a NaN or Inf component never yields a finite-looking result: normalize, inverse, rotate, to_matrix and "
      "multiply return non-finite values, and every checked variant reports non_finite",
      "exact (non-finiteness)", "normalize, inverse, rotate, to_matrix, multiply", needs, [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = bad_detail::non_finite_quaternion<T>();
        const Vec3<T> p = *gen::vector<T>().as("p");
        RC_ASSERT(!orient::isfinite(bk.normalize(q)));
        RC_ASSERT(!orient::isfinite(bk.inverse(q)));
        RC_ASSERT(!orient::isfinite(bk.to_matrix(q)));
        RC_ASSERT(!orient::isfinite(bk.rotate_sandwich(q, p)));
        RC_ASSERT(orient::normalized_checked(q).error() == orient::Error::non_finite);
        RC_ASSERT(orient::inverse_checked(q).error() == orient::Error::non_finite);
        RC_ASSERT(orient::rotate_checked(q, p).error() == orient::Error::non_finite);
        RC_ASSERT(orient::slerp_checked(q, Quat<T>::identity(), T(0.5), orient::Path::shortest).error() ==
                  orient::Error::non_finite);
        RC_ASSERT(orient::euler_from_quat_checked(orient::all_euler_sequences[0], q).error() == orient::Error::non_finite);
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.non_unit_where_unit_expected",
      "rotate_checked and slerp_checked reject a quaternion whose |q|^2 is off 1 by more than unit_tolerance "
      "(128 eps) with not_unit; the sandwich rotation of any nonzero q rotates by normalize(q); to_matrix of "
      "any nonzero q is the rotation of normalize(q)",
      "rejection is exact at the documented threshold; the rotations agree to 64 eps relative to |p| (the "
      "sandwich's two products and scaled inverse against the closed form of the normalized q)",
      "rotate_sandwich, to_matrix, rotate", needs, [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::non_unit_quaternion<T>().as("q");
        const Vec3<T> p = *gen::vector<T>().as("p");
        RC_PRE(orient::isfinite(q) && orient::norm(q) > T(0));
        RC_CLASSIFY(!orient::is_unit(q), "non-unit beyond unit_tolerance");
        if (!orient::is_unit(q)) {
          RC_ASSERT(orient::rotate_checked(q, p).error() == orient::Error::not_unit);
          RC_ASSERT(orient::slerp_checked(q, Quat<T>::identity(), T(0.5), orient::Path::shortest).error() ==
                    orient::Error::not_unit);
        }
        const Quat<T> u = orient::normalized(q);
        OC_ASSERT(vectors_close(bk.rotate_sandwich(q, p), bk.rotate(u, p), ulps<T>(64), orient::norm(p)));
        OC_ASSERT(matrices_close(bk.to_matrix(q), bk.to_matrix(u), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.subnormal_components_are_ordinary",
      "a quaternion or vector whose components are subnormal (or the smallest normals, for MPFR) is ordinary "
      "finite input: it normalizes to a unit result",
      "4 eps: scaling by the largest component is exact, then one normalization", "normalize", needs, [](auto tag) {
        OC_BACKEND(tag);
        const T tiny = std::numeric_limits<T>::denorm_min() > T(0) ? std::numeric_limits<T>::denorm_min()
                                                                   : std::numeric_limits<T>::min();
        const int k0 = *gen::uniform_int<int>(0, 64).as("k0 (w = (k0 + 1) tiny)"),
                  k1 = *gen::uniform_int<int>(0, 64).as("k1 (x = z = k1 tiny)");
        const Quat<T> q{T(T(k0 + 1) * tiny), T(T(k1) * tiny), T(0), T(T(k1) * tiny)};
        const Quat<T> n = bk.normalize(q);
        RC_ASSERT(orient::isfinite(n));
        OC_ASSERT(scalars_close(orient::norm(n), T(1), ulps<T>(4), T(1)));
        const Vec3<T> v = orient::normalized(Vec3<T>{T(T(k0 + 1) * tiny), T(0), T(T(k1) * tiny)});
        OC_ASSERT(scalars_close(orient::norm(v), T(1), ulps<T>(4), T(1)));
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.matrix_checks",
      "from_matrix_checked rejects non-finite (non_finite), non-orthonormal (not_orthogonal) and reflecting "
      "(reflection) matrices; the plain from_matrix of a slightly non-orthogonal matrix is still a unit "
      "quaternion",
      "classification is exact at orthogonality_tolerance (128 eps); unit to 8 eps", "from_matrix", needs,
      [](auto tag) {
        OC_BACKEND(tag);
        const Mat3<T> m = *gen::near_rotation_matrix<T>().as("m");
        const T err = orient::orthogonality_error(m);
        RC_CLASSIFY(err > orient::orthogonality_tolerance<T>(), "not orthogonal");
        if (err > orient::orthogonality_tolerance<T>())
          RC_ASSERT(orient::quat_from_matrix_checked(m).error() == orient::Error::not_orthogonal);
        OC_ASSERT(scalars_close(orient::norm(bk.from_matrix(m)), T(1), ulps<T>(8), T(1)));
        const Mat3<T> reflect = T(-1) * orient::matrix_from_quat(*gen::rotation<T>().as("q of the reflected rotation"));
        RC_ASSERT(orient::quat_from_matrix_checked(reflect).error() == orient::Error::reflection);
        Mat3<T> bad = m;
        const int row = *gen::uniform_int<int>(0, 2).as("bad entry's row"), col = *gen::uniform_int<int>(0, 2).as("bad entry's column");
        bad(row, col) = gen::draw(gen::non_finite<T>(), "bad entry");
        RC_ASSERT(orient::quat_from_matrix_checked(bad).error() == orient::Error::non_finite);
        RC_ASSERT(!orient::isfinite(bk.from_matrix(bad)));
        RC_ASSERT(orient::nearest_rotation_checked(bad).error() == orient::Error::non_finite);
        RC_ASSERT(!orient::isfinite(orient::nearest_rotation(bad)));
        RC_ASSERT(orient::euler_from_matrix_checked(orient::all_euler_sequences[5], bad).error() ==
                  orient::Error::non_finite);
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.zero_or_non_finite_axis",
      "from_axis_angle with a zero axis is the identity, with a non-finite axis or angle it is NaN; the checked "
      "variant reports zero_norm or non_finite",
      "exact (documented results)", "from_axis_angle", needs, [](auto tag) {
        OC_BACKEND(tag);
        const Vec3<T> axis = *gen::zero_or_non_finite_vector<T>().as("axis");
        const T angle = gen::draw(gen::real_in<T>(T(-4), T(4)), "angle");
        if (orient::isfinite(axis)) {
          RC_TAG("zero axis");
          RC_ASSERT(bk.from_axis_angle(axis, angle) == Quat<T>::identity());
          RC_ASSERT(orient::quat_from_axis_angle_checked(axis, angle).error() == orient::Error::zero_norm);
        } else {
          RC_TAG("non-finite axis");
          RC_ASSERT(!orient::isfinite(bk.from_axis_angle(axis, angle)));
          RC_ASSERT(orient::quat_from_axis_angle_checked(axis, angle).error() == orient::Error::non_finite);
        }
        const Vec3<T> x{T(1), T(0), T(0)};
        const T bad_angle = gen::draw(gen::non_finite<T>(), "bad angle");
        RC_ASSERT(!orient::isfinite(bk.from_axis_angle(x, bad_angle)));
        RC_ASSERT(orient::quat_from_axis_angle_checked(x, bad_angle).error() == orient::Error::non_finite);
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.two_vectors_zero_or_non_finite",
      "rotation_between with a zero vector is the identity, with a non-finite one NaN; the checked variant "
      "reports zero_norm or non_finite",
      "exact (documented results)", "rotation_between", needs, [](auto tag) {
        OC_BACKEND(tag);
        const Vec3<T> bad = *gen::zero_or_non_finite_vector<T>().as("bad vector");
        const Vec3<T> good = *gen::vector<T>().as("good vector");
        const bool first = *rc::gen::arbitrary<bool>().as("bad vector first");
        const Vec3<T> a = first ? bad : good, b = first ? good : bad;
        const Quat<T> q = bk.rotation_between(a, b);
        if (orient::isfinite(bad)) {
          RC_TAG("zero vector");
          RC_ASSERT(q == Quat<T>::identity());
          RC_ASSERT(orient::rotation_between_checked(a, b).error() == orient::Error::zero_norm);
        } else {
          RC_TAG("non-finite vector");
          RC_ASSERT(!orient::isfinite(q));
          RC_ASSERT(orient::rotation_between_checked(a, b).error() == orient::Error::non_finite);
        }
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.non_finite_interpolation_parameter",
      "slerp with t = NaN or Inf returns a non-finite result and slerp_checked reports non_finite",
      "exact (non-finiteness)", "slerp", needs, [](auto tag) {
        OC_BACKEND(tag);
        const auto [p, q] = *gen::rotation_pair<T>().as("keys (p, q)");
        const T t = gen::draw(gen::non_finite<T>(), "t");
        RC_ASSERT(orient::slerp_checked(p, q, t, orient::Path::shortest).error() == orient::Error::non_finite);
        RC_ASSERT(!orient::isfinite(orient::slerp(p, q, t, orient::Path::shortest)));
        RC_ASSERT(!orient::isfinite(orient::nlerp(p, q, t, orient::Path::shortest)));
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.non_finite_euler_angles",
      "non-finite Euler angles give a NaN rotation, and the checked conversions report non_finite",
      "exact (non-finiteness)", "quat_from_euler, matrix_from_euler", needs, [](auto tag) {
        OC_BACKEND(tag);
        const std::size_t s =
            *gen::uniform_int<std::size_t>(0, orient::all_euler_sequences.size() - 1).as("convention (index in all_euler_sequences)");
        const orient::EulerSequence seq = orient::all_euler_sequences[s];
        orient::EulerAngles<T> a{{T(0.1), T(0.2), T(0.3)}};
        a[*gen::uniform_int<std::size_t>(0, 2).as("bad angle's index")] = gen::draw(gen::non_finite<T>(), "bad angle");
        RC_ASSERT(!orient::isfinite(orient::quat_from_euler(seq, a)));
        RC_ASSERT(!orient::isfinite(orient::matrix_from_euler(seq, a)));
        RC_ASSERT(orient::quat_from_euler_checked(seq, a).error() == orient::Error::non_finite);
        RC_ASSERT(orient::matrix_from_euler_checked(seq, a).error() == orient::Error::non_finite);
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.degenerate_matrices",
      "orthonormalize and nearest_rotation of a zero or rank-deficient matrix still return a rotation (the "
      "documented fallback), and their checked variants report singular",
      "rotation to 16 eps (orthogonality and determinant)", "orthonormalize, nearest_rotation", needs, [](auto tag) {
        OC_BACKEND(tag);
        const Vec3<T> c0 = *gen::vector<T>().as("column 0");
        const T k = gen::draw(gen::real_in<T>(T(-4), T(4)), "k (column 1 = k column 0)");
        const bool zero = *rc::gen::arbitrary<bool>().as("zero matrix (else rank one)");
        const Mat3<T> m = zero ? Mat3<T>::zero() : Mat3<T>::from_columns(c0, k * c0, T(2) * c0);
        RC_TAG(zero ? "zero matrix" : "rank one");
        for (const Mat3<T>& fixed : {bk.orthonormalize(m), bk.nearest_rotation(m)}) {
          RC_ASSERT(orient::orthogonality_error(fixed) <= ulps<T>(16));
          OC_ASSERT(scalars_close(orient::determinant(fixed), T(1), ulps<T>(16), T(1)));
        }
        RC_ASSERT(orient::orthonormalized_checked(m).error() == orient::Error::singular);
        RC_ASSERT(orient::nearest_rotation_checked(m).error() == orient::Error::singular);
      });
  law<B>(
      r, {Capability::checks_bad_input}, "bad_input.transform_without_inverse",
      "a transform with scale 0 has no inverse: inverse_checked reports zero_norm and the plain inverse is "
      "non-finite; a non-unit rotation is reported as not_unit",
      "exact (documented results)", "transform_inverse", needs, [](auto tag) {
        OC_BACKEND(tag);
        Transform<T> a{*gen::vector<T>().as("translation"), *gen::rotation<T>().as("rotation"), T(0)};
        RC_ASSERT(orient::inverse_checked(a).error() == orient::Error::zero_norm);
        RC_ASSERT(!orient::math::isfinite(bk.transform_inverse(a).scale));
        a.scale = T(1);
        a.rotation = T(2) * a.rotation;
        RC_ASSERT(orient::inverse_checked(a).error() == orient::Error::not_unit);
      });
}

}  // namespace orientcheck
