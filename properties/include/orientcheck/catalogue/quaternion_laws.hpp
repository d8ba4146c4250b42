// orientcheck/catalogue/quaternion_laws.hpp — double cover, inverse, concatenation order,
// rotation invariants and the seed's warning on scale.
//
// Tolerance reasoning used below (ε = machine epsilon of the backend's scalar):
// - a Hamilton product of unit quaternions: each component is a sum of 4 products of numbers
//   ≤ 1, so its absolute error is ≤ 4ε (3 additions and 4 multiplications, each ≤ ε/2 relative);
// - the closed-form rotation p + 2w(v×p) + 2v×(v×p): ~6 rounded steps on values ≤ |p|, ≤ 8ε·|p|;
//   a unit-by-rounding q (|q|² = 1 ± 2ε) scales the result by up to another 2ε;
// - comparisons of two independently rounded results add the two budgets.
#pragma once

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {

template <class B>
void add_quaternion_laws(Registry& r) {
  // ---- double cover (the seed's slide 41) ----
  law<B>(
      r, {Capability::rotate}, "double_cover.rotate", "rotate(q, p) = rotate(-q, p): q and -q rotate every vector to the same place",
      "16 eps relative to |p|: two closed-form rotations, 8 eps each", "rotate", "rotate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_rotation(q);
        OC_ASSERT(vectors_close(bk.rotate(-q, p), bk.rotate(q, p), ulps<T>(16), orient::norm(p)));
      });
  law<B>(
      r, {Capability::to_matrix}, "double_cover.matrix", "to_matrix(q) = to_matrix(-q): q and -q have the same rotation matrix",
      "8 eps per entry: each entry is 1 - 2(a^2 + b^2) or 2(ab +- cd) of unit components, <= 4 eps each side",
      "to_matrix", "to_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(matrices_close(bk.to_matrix(-q), bk.to_matrix(q), ulps<T>(8)));
      });

  // ---- inverse (slides 36-37) ----
  law<B>(
      r, {Capability::multiply, Capability::inverse}, "inverse.unit_right", "q * inverse(q) = identity for unit q",
      "16 eps (4-vector distance): the inverse of a unit q is within 4 eps of conj(q), the product adds 4 eps "
      "per component",
      "multiply, inverse", "multiply, inverse", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(quats_close(bk.multiply(q, bk.inverse(q)), Quat<T>::identity(), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::multiply, Capability::inverse}, "inverse.unit_left", "inverse(q) * q = identity for unit q", "16 eps, as inverse.unit_right",
      "multiply, inverse", "multiply, inverse", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(quats_close(bk.multiply(bk.inverse(q), q), Quat<T>::identity(), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::multiply, Capability::inverse}, "inverse.non_unit_right",
      "q * inverse(q) = identity for non-unit q, with norms spanning the scalar's exponent range",
      "16 eps: inverse(q) = conj(q)/|q|^2 is a scaling of conj(q) computed to a few eps when |q|^2 is "
      "evaluated without overflow; the product of q and its inverse then behaves as for unit q",
      "multiply, inverse", "multiply, inverse", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::non_unit_quaternion<T>().as("q");
        RC_TAG(orient::norm(q) > T(1e10) ? "norm: huge" : (orient::norm(q) < T(1e-10) ? "norm: tiny" : "norm: moderate"));
        OC_ASSERT(quats_close(bk.multiply(q, bk.inverse(q)), Quat<T>::identity(), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::multiply, Capability::inverse}, "inverse.non_unit_left", "inverse(q) * q = identity for non-unit q", "16 eps, as inverse.non_unit_right",
      "multiply, inverse", "multiply, inverse", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::non_unit_quaternion<T>().as("q");
        RC_TAG(orient::norm(q) > T(1e10) ? "norm: huge" : (orient::norm(q) < T(1e-10) ? "norm: tiny" : "norm: moderate"));
        OC_ASSERT(quats_close(bk.multiply(bk.inverse(q), q), Quat<T>::identity(), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::inverse, Capability::conjugate}, "inverse.is_conjugate_for_unit", "inverse(q) = conjugate(q) for unit q",
      "8 eps: |q|^2 = 1 within 2 eps for a normalized q, and dividing by it adds 1 eps per component",
      "inverse, conjugate", "inverse, conjugate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(quats_close(bk.inverse(q), bk.conjugate(q), ulps<T>(8)));
      });
  law<B>(
      r, {Capability::multiply, Capability::inverse}, "inverse.of_product", "inverse(q1 * q0) = inverse(q0) * inverse(q1)",
      "24 eps: one product and one inverse on each side (4 eps + 4 eps), plus |q1 q0| = 1 only within 4 eps",
      "multiply, inverse", "multiply, inverse", [](auto tag) {
        OC_BACKEND(tag);
        const auto [q0, q1] = *gen::rotation_pair<T>().as("rotations (q0, q1)");
        tag_pair(q0, q1);
        OC_ASSERT(quats_close(bk.inverse(bk.multiply(q1, q0)), bk.multiply(bk.inverse(q0), bk.inverse(q1)),
                              ulps<T>(24)));
      });
  law<B>(
      r, {Capability::rotate, Capability::inverse}, "inverse.rotate_back", "rotate(inverse(q), rotate(q, p)) = p",
      "24 eps relative to |p|: two rotations (8 eps each) and the inverse's 4 eps", "rotate, inverse",
      "rotate, inverse", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_rotation(q);
        OC_ASSERT(vectors_close(bk.rotate(bk.inverse(q), bk.rotate(q, p)), p, ulps<T>(24), orient::norm(p)));
      });

  // ---- concatenation order (slide 40) ----
  law<B>(
      r, {Capability::multiply, Capability::rotate}, "concat.rotate_composition",
      "rotate(q1 * q0, p) = rotate(q1, rotate(q0, p)): the product applies its right factor first",
      "32 eps relative to |p|: three rotations' rounding (8 eps each) plus the product's 4 eps, which the "
      "closed form doubles because |q1 q0| is unit only to 4 eps",
      "multiply, rotate", "multiply, rotate", [](auto tag) {
        OC_BACKEND(tag);
        const auto [q0, q1] = *gen::rotation_pair<T>().as("rotations (q0, q1)");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_pair(q0, q1);
        OC_ASSERT(vectors_close(bk.rotate(bk.multiply(q1, q0), p), bk.rotate(q1, bk.rotate(q0, p)), ulps<T>(32),
                                orient::norm(p)));
      });
  law<B>(
      r, {Capability::multiply}, "concat.associative", "(a * b) * c = a * (b * c)",
      "16 eps: two products on each side, 4 eps each, on unit operands", "multiply", "multiply", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> a = *gen::rotation<T>().as("a"), b = *gen::rotation<T>().as("b"), c = *gen::rotation<T>().as("c");
        tag_rotation(a);
        OC_ASSERT(quats_close(bk.multiply(bk.multiply(a, b), c), bk.multiply(a, bk.multiply(b, c)), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::multiply}, "concat.identity", "identity * q = q * identity = q",
      "2 eps: every product has a factor 0 or 1, so any reasonable evaluation order is exact or within 1 "
      "rounding per component",
      "multiply", "multiply", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(quats_close(bk.multiply(Quat<T>::identity(), q), q, ulps<T>(2)));
        OC_ASSERT(quats_close(bk.multiply(q, Quat<T>::identity()), q, ulps<T>(2)));
      });
  law<B>(
      r, {Capability::multiply}, "concat.commutator",
      "q1 * q0 - q0 * q1 = (0, 2 v1 x v0): the product does not commute unless the vector parts are parallel "
      "(the seed's slide 35), and it is the Hamilton product, not JPL's (whose commutator has the opposite sign)",
      "16 eps: two products (4 eps each per component) and a cross product of unit-bounded vectors (4 eps)",
      "multiply", "multiply", [](auto tag) {
        OC_BACKEND(tag);
        const auto [q0, q1] = *gen::rotation_pair<T>().as("rotations (q0, q1)");
        const Vec3<T> c = T(2) * orient::cross(q1.vec(), q0.vec());
        RC_CLASSIFY(orient::norm(c) > T(1e-3), "non-commuting pair (|v1 x v0| > 5e-4)");
        OC_ASSERT(quats_close(bk.multiply(q1, q0) - bk.multiply(q0, q1), Quat<T>::from_parts(T(0), c), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::multiply, Capability::to_matrix}, "concat.matrix_homomorphism", "to_matrix(q1 * q0) = to_matrix(q1) * to_matrix(q0)",
      "24 eps per entry: the matrix entries carry 4 eps each, the 3-term matrix product triples that, plus the "
      "quaternion product's 4 eps doubled by the quadratic map",
      "multiply, to_matrix", "multiply, to_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const auto [q0, q1] = *gen::rotation_pair<T>().as("rotations (q0, q1)");
        tag_pair(q0, q1);
        OC_ASSERT(matrices_close(bk.to_matrix(bk.multiply(q1, q0)), bk.to_matrix(q1) * bk.to_matrix(q0), ulps<T>(24)));
      });

  // ---- what a rotation preserves (slides 38-39) ----
  law<B>(
      r, {Capability::rotate}, "rotate.preserves_length", "|rotate(q, p)| = |p|",
      "16 eps relative: the rotation's 8 eps plus up to 4 eps of scaling from |q|^2 = 1 +- 2 eps, and the "
      "norm's own rounding",
      "rotate", "rotate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_rotation(q);
        OC_ASSERT(scalars_close(orient::norm(bk.rotate(q, p)), orient::norm(p), ulps<T>(16), orient::norm(p)));
      });
  law<B>(
      r, {Capability::rotate}, "rotate.preserves_dot", "rotate(q, a) . rotate(q, b) = a . b",
      "40 eps relative to |a||b|: two rotations (8 eps each of their vector), scaling 4 eps each, and the dot "
      "product's 3 roundings",
      "rotate", "rotate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const auto [a, b] = *gen::vector_pair<T>().as("vectors (a, b)");
        tag_vector_pair(a, b);
        OC_ASSERT(scalars_close(orient::dot(bk.rotate(q, a), bk.rotate(q, b)), orient::dot(a, b), ulps<T>(40),
                                T(orient::norm(a) * orient::norm(b))));
      });
  law<B>(
      r, {Capability::rotate}, "rotate.preserves_handedness", "rotate(q, a x b) = rotate(q, a) x rotate(q, b): a rotation is not a reflection",
      "48 eps relative to |a||b|: three rotations and two cross products", "rotate", "rotate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const auto [a, b] = *gen::vector_pair<T>().as("vectors (a, b)");
        tag_vector_pair(a, b);
        OC_ASSERT(vectors_close(bk.rotate(q, orient::cross(a, b)), orient::cross(bk.rotate(q, a), bk.rotate(q, b)),
                                ulps<T>(48), T(orient::norm(a) * orient::norm(b))));
      });
  law<B>(
      r, {Capability::rotate, Capability::multiply, Capability::conjugate}, "rotate.sandwich_equals_closed_form",
      "rotate(q, p) = q * (0, p) * conjugate(q) for unit q: the library's vector rotation agrees with the "
      "sandwich product built from its own multiply",
      "48 eps relative to |p|: two quaternion products on values of size |p| (4 eps each, twice) against the "
      "closed form's 8 eps, plus 4 eps for conj(q) standing in for the inverse of a unit-by-rounding q",
      "rotate, multiply, conjugate", "rotate, multiply, conjugate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_rotation(q);
        const Quat<T> s = bk.multiply(bk.multiply(q, Quat<T>::from_parts(T(0), p)), bk.conjugate(q));
        OC_ASSERT(vectors_close(bk.rotate(q, p), s.vec(), ulps<T>(48), orient::norm(p)));
      });
  law<B>(
      r, {Capability::to_matrix}, "matrix.of_quat_is_orthonormal", "to_matrix(q) is orthonormal: M^T M = I",
      "16 eps per entry of M^T M - I: entries of M carry 4 eps, each entry of M^T M sums three products",
      "to_matrix", "to_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        const T err = orient::orthogonality_error(bk.to_matrix(q));
        RC_ASSERT(err <= ulps<T>(16));
      });
  law<B>(
      r, {Capability::to_matrix}, "matrix.of_quat_has_determinant_one", "det(to_matrix(q)) = +1: a rotation, not a reflection",
      "24 eps: the triple product of columns with 4 eps entry errors", "to_matrix", "to_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(scalars_close(orient::determinant(bk.to_matrix(q)), T(1), ulps<T>(24), T(1)));
      });
  law<B>(
      r, {Capability::to_matrix, Capability::rotate}, "matrix.apply_equals_rotate", "to_matrix(q) * p = rotate(q, p)",
      "24 eps relative to |p|: a 3-term row product of 4 eps entries against the closed form's 8 eps",
      "to_matrix, rotate", "to_matrix, rotate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        const Vec3<T> p = *gen::vector<T>().as("p");
        tag_rotation(q);
        OC_ASSERT(vectors_close(bk.to_matrix(q) * p, bk.rotate(q, p), ulps<T>(24), orient::norm(p)));
      });

  // ---- the seed's warning on scale (slide 50) ----
  law<B>(
      r, {Capability::rotate}, "scale.half_quaternion_is_not_half_rotation",
      "rotate(0.5 q, p) is not the rotation of p by half of q's angle: the closed form assumes a unit "
      "quaternion, and scaling q does not scale its angle",
      "a separation, not a closeness: for angle(q) >= 0.1 the two results differ by at least "
      "sin(angle/2)(1 - cos(angle/2)/2)|p_perp| >= 0.025|p_perp| in exact arithmetic (derived in "
      "properties/README.md); asserted > 0.01|p_perp|, far above rounding",
      "rotate", "rotate", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = orient::canonical(*gen::uniform_rotation<T>().as("q (before canonical)"));
        const Vec3<T> p = *gen::vector<T>().as("p");
        const orient::AxisAngle<T> aa = orient::axis_angle_from_quat(q);
        const Vec3<T> perp = p - orient::dot(p, aa.axis) * aa.axis;
        RC_PRE(aa.angle >= T(0.1) && orient::norm(perp) >= T(0.5) * orient::norm(p));
        const Vec3<T> half = bk.rotate(orient::quat_from_axis_angle(aa.axis, T(aa.angle / T(2))), p);
        const Vec3<T> scaled = bk.rotate(T(0.5) * q, p);
        RC_ASSERT(orient::norm(scaled - half) > T(0.01) * orient::norm(perp));
      });
}

}  // namespace orientcheck
