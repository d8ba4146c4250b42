// orientcheck/catalogue/two_vector_laws.hpp — the rotation taking one direction onto another
// (the seed's slide 34): it maps the direction, is minimal, and behaves at parallel and
// antiparallel input.
//
// The backend's quaternion is evaluated with orient's own functions (rotate, rotation_angle): the
// operation under test is rotation_between alone.
//
// Conditioning (ε = machine epsilon of the backend's scalar; a, b the normalized inputs, θ their
// angle, φ = π − θ):
// - the direction of an input is known only to its normalization, ~2ε, so the angle θ is
//   determined to a few ε ABSOLUTE (not relative: at θ → 0 a relative bound would be
//   ill-posed), and so are the parts of the answer that depend smoothly on (a, b);
// - the rotation angle θ and the property "axis ⟂ a" are well conditioned for every pair; the
//   mapping a ↦ b is too, given a correct construction (two_vectors.hpp: the bisector must be
//   orthogonal to a − b, or near antiparallel the error grows like ε/φ);
// - the axis direction within the plane ⟂ a is NOT well conditioned near antiparallel: an
//   input perturbation of ε turns it by ~ε/φ (the axis is a × b/|a × b|, |a × b| = sin φ).
//   Laws that compare whole rotations therefore carry that factor, and "minimal" is asserted in
//   the well-conditioned form: the vector part (of size sin(θ/2), not normalized) has a tiny
//   component along a and along b, and the rotation angle equals θ.
#pragma once

#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {

namespace two_vector_laws_detail {

/// The angle between the directions of a and b, 2·atan2(|â − b̂|, |â + b̂|): accurate to a few ε
/// absolute at every angle (acos(â·b̂) would lose half the digits near 0 and π).
template <class T>
T direction_angle(const Vec3<T>& a, const Vec3<T>& b) {
  const Vec3<T> u = orient::normalized(a), v = orient::normalized(b);
  return T(T(2) * orient::math::atan2(orient::norm(u - v), orient::norm(u + v)));
}

/// 2^k exactly.
template <class T>
T power_of_two(int k) {
  return orient::math::ldexp(T(1), k);
}

template <class T>
void tag_axis_class(const Vec3<T>& a) {
  const int zeros = (a.x == T(0)) + (a.y == T(0)) + (a.z == T(0));
  RC_TAG(zeros == 2 ? "v1: along an exact axis" : (zeros == 1 ? "v1: in a coordinate plane" : "v1: generic"));
}

}  // namespace two_vector_laws_detail

template <class B>
void add_two_vector_laws(Registry& r) {
  namespace d = two_vector_laws_detail;

  law<B>(
      r, {Capability::rotation_between}, "two_vectors.maps_direction",
      "rotate(rotation_between(a, b), a/|a|) = b/|b|, for independent, nearly parallel, nearly antiparallel, "
      "exactly parallel and exactly antiparallel pairs with lengths over many orders of magnitude",
      "32 eps relative (the result is unit): the inputs' normalizations (2 eps each, in the backend and in "
      "the law), the half-way vector (a sum, a projection, a normalization: 6 eps of direction), the "
      "quaternion's dot and cross (3 eps per component, 2 more to normalize), and the closed-form rotation "
      "of a unit vector (8 eps) by a q unit to 2 eps (which it doubles). Well conditioned for every pair "
      "once the bisector is corrected near antiparallel (two_vectors.hpp)",
      "rotation_between", "rotation_between", [](auto tag) {
        OC_BACKEND(tag);
        const auto [a, b] = *gen::vector_pair<T>().as("vectors (a, b)");
        tag_vector_pair(a, b);
        const Quat<T> q = orient::normalized(bk.rotation_between(a, b));
        OC_ASSERT(vectors_close(orient::rotate(q, orient::normalized(a)), orient::normalized(b), ulps<T>(32), T(1)));
      });
  law<B>(
      r, {Capability::rotation_between}, "two_vectors.minimal",
      "rotation_between(a, b) is the minimal rotation: its vector part is orthogonal to a and to b (absolute "
      "dot products of the vector part, of size sin(angle/2), with the unit inputs), and its rotation angle "
      "is the angle between a and b",
      "16 eps (absolute) for both dot products and 16 eps (absolute, times max(angle, 1)) for the angle: the "
      "vector part a x h of unit a and h has 2 roundings per component on values <= 1, i.e. 3 eps of "
      "absolute error along any direction, and the inputs' normalizations tilt a, b by 2 eps each; the "
      "angles (2 atan2 of quaternion parts and of |a - b|, |a + b|) are accurate to a few eps absolute. "
      "Asserted in this form because the axis direction itself is ill conditioned at both ends (near "
      "parallel |v| -> 0, near antiparallel it turns by eps/(pi - angle) within the plane orthogonal to a)",
      "rotation_between", "rotation_between", [](auto tag) {
        OC_BACKEND(tag);
        const auto [a, b] = *gen::vector_pair<T>().as("vectors (a, b)");
        tag_vector_pair(a, b);
        const Quat<T> q = orient::normalized(bk.rotation_between(a, b));
        const Vec3<T> u = orient::normalized(a), v = orient::normalized(b);
        const T tol = ulps<T>(16);
        const T du = orient::math::abs(orient::dot(q.vec(), u)), dv = orient::math::abs(orient::dot(q.vec(), v));
        if (!(du <= tol)) RC_FAIL("vector part " + exact(q.vec()) + " . a/|a| = " + exact(du) + " > " + exact(tol));
        if (!(dv <= tol)) RC_FAIL("vector part " + exact(q.vec()) + " . b/|b| = " + exact(dv) + " > " + exact(tol));
        OC_ASSERT(scalars_close(orient::rotation_angle(q), d::direction_angle(a, b), tol, T(1)));
      });
  law<B>(
      r, {Capability::rotation_between}, "two_vectors.unit", "rotation_between(a, b) is a unit quaternion",
      "8 eps relative: a final normalization leaves 2 eps and the norm's evaluation 2 more; a formula that "
      "does not normalize (Melax's (s/2, a x b/s)) has components within 3 eps each when it is accurate, "
      "which Melax's is not near antiparallel (s -> 0 divides the rounding of a x b)",
      "rotation_between", "rotation_between", [](auto tag) {
        OC_BACKEND(tag);
        const auto [a, b] = *gen::vector_pair<T>().as("vectors (a, b)");
        tag_vector_pair(a, b);
        OC_ASSERT(scalars_close(orient::norm(bk.rotation_between(a, b)), T(1), ulps<T>(8), T(1)));
      });
  law<B>(
      r, {Capability::rotation_between}, "two_vectors.antiparallel_defined",
      "for exactly antiparallel input (b = -2^k a, exact) rotation_between(a, b) is a 180 degree rotation "
      "about an axis orthogonal to a, so it maps a/|a| to -a/|a| (the answer is not unique: any such axis "
      "will do)",
      "8 eps (absolute) for the angle's distance from pi and for the axis' dot with a/|a|; 16 eps relative "
      "for the mapped direction: the axis is a normalized vector orthogonal to a (a cross product and a "
      "normalization, 3 + 2 eps), w should be 0 (rounding of a dot of orthogonal unit vectors: 2 eps), and "
      "rotating a unit vector by pi about it is the closed form's 8 eps doubled by the 4 eps in q",
      "rotation_between", "rotation_between", [](auto tag) {
        OC_BACKEND(tag);
        const Vec3<T> a = *gen::vector<T>().as("a");
        const int k = *gen::uniform_int<int>(-10, 10).as("k (b = -2^k a)");
        const Vec3<T> b = T(-d::power_of_two<T>(k)) * a;
        d::tag_axis_class(a);
        const Quat<T> q = orient::normalized(bk.rotation_between(a, b));
        const Vec3<T> u = orient::normalized(a);
        const T tol = ulps<T>(8);
        OC_ASSERT(scalars_close(orient::rotation_angle(q), orient::pi<T>(), tol, T(1)));
        const T du = orient::math::abs(orient::dot(q.vec(), u));
        if (!(du <= tol)) RC_FAIL("axis " + exact(q.vec()) + " . a/|a| = " + exact(du) + " > " + exact(tol));
        OC_ASSERT(vectors_close(orient::rotate(q, u), -u, ulps<T>(16), T(1)));
      });
  law<B>(
      r, {Capability::rotation_between}, "two_vectors.parallel_is_identity",
      "rotation_between(a, k a) is the identity for k > 0 (k log-uniform in 2^-20 .. 2^20, so k a is rounded "
      "unless k is a power of two)",
      "16 eps (angle): the rounded k a is parallel to a within eps/2, so the exact answer is within eps/2 of "
      "the identity; the inputs' normalizations tilt them by 2 eps each, and the vector part a x h (h the "
      "half-way vector, ~a) carries 3 eps of absolute rounding, which the angle 2|v| doubles",
      "rotation_between", "rotation_between", [](auto tag) {
        OC_BACKEND(tag);
        const Vec3<T> a = *gen::vector<T>().as("a");
        const T k = gen::draw(gen::log_uniform<T>(-20, 20), "k (b = k a)");
        d::tag_axis_class(a);
        const Vec3<T> b = k * a;
        RC_CLASSIFY(orient::norm(orient::cross(orient::normalized(a), orient::normalized(b))) == T(0),
                    "directions exactly equal after rounding");
        OC_ASSERT(rotations_close(bk.rotation_between(a, b), Quat<T>::identity(), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::rotation_between}, "two_vectors.scale_invariant",
      "rotation_between(2^j a, 2^k b) = rotation_between(a, b) for integers j, k in [-6, 6]: scaling by a power "
      "of two is exact, so both calls see exactly the same directions, and the result must not depend on the "
      "lengths (an absolute threshold, say for 'parallel', breaks this)",
      "8 eps (absolute) for the rotation angles, and 8 eps (1 + 2/phi) for the rotations, phi = pi - angle(a, "
      "b): an evaluation that is homogeneous in each input (normalizing first, or Melax's |a||b| + a.b form) "
      "commutes with power-of-two scaling and is bit-identical (lengths stay within 2^+-36, products of "
      "squared lengths within float range; only a subnormal component, as in the generator's tiniest tilts, "
      "is rounded by the scaling, by far less than eps of the vector); one that rounds differently at different scales can differ by a "
      "few eps, which near antiparallel turns the axis by eps/phi and the rotation by twice that (the "
      "conditioning of the problem, header). At phi = 0 only the angle is compared (any axis orthogonal to a "
      "is a right answer)",
      "rotation_between", "rotation_between", [](auto tag) {
        OC_BACKEND(tag);
        const auto [a, b] = *gen::vector_pair<T>().as("vectors (a, b)");
        const int j = *gen::uniform_int<int>(-6, 6).as("j (a scaled by 2^j)");
        const int k = *gen::uniform_int<int>(-6, 6).as("k (b scaled by 2^k)");
        tag_vector_pair(a, b);
        const Quat<T> q = bk.rotation_between(a, b);
        const Quat<T> qs = bk.rotation_between(d::power_of_two<T>(j) * a, d::power_of_two<T>(k) * b);
        RC_CLASSIFY(q == qs, "bit-identical");
        const T tol = ulps<T>(8);
        OC_ASSERT(scalars_close(orient::rotation_angle(orient::normalized(qs)), orient::rotation_angle(orient::normalized(q)),
                                tol, T(1)));
        const T phi = d::direction_angle(a, T(-1) * b);
        if (phi > T(0)) OC_ASSERT(rotations_close(qs, q, T(tol * T(T(1) + T(2) / phi))));
      });
}

}  // namespace orientcheck
