// orientcheck/catalogue/transform_laws.hpp — rigid transforms with uniform scale (the seed's
// slides 52–53): p ↦ s·rotate(r, p) + t, compose(a, b) applies b first.
//
// Tolerance reasoning (ε = machine epsilon of the backend's scalar). Points are compared
// relative to a FLOOR: the sum of the magnitudes of the terms that make up the point (for
// apply(a, apply(b, p)): |t_a| + s_a·|t_b| + s_a·s_b·|p|). The terms can cancel, so relative
// to the result itself the problem is ill conditioned; relative to the floor every step is well
// conditioned. One application of a transform to a point x (the closed-form rotation, 8ε·|x|,
// doubled by a rotation that is unit only to 2ε, i.e. 10ε, then a scaling and an addition, 1ε)
// costs about 11ε of the floor; a composition computes its translation as one application and
// its rotation as a product (4ε) renormalized (2ε), whose error the rotation of a point doubles.
#pragma once

#include <string>

#include <orient/quat.hpp>
#include <orient/transform.hpp>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {

namespace transform_laws_detail {

/// The transform generator, drawn part by part inside a property (so each part appears in the
/// counterexample, printed exactly and named "<name>.translation" and so on, which tells a from b;
/// there is no showValue for Transform): translation
/// gen::vector (lengths 2^-20 .. 2^20, exact axes), rotation gen::rotation (uniform with the near
/// identity, near π and exact-axis classes), scale log-uniform in [2^-4, 2^4) (four binades each
/// way, so 1/s and products of scales stay tame while rounding of the scale is exercised).
template <class T>
Transform<T> draw_transform(const std::string& name) {
  Transform<T> a;
  a.translation = *gen::vector<T>().as(name + ".translation");
  a.rotation = *gen::rotation<T>().as(name + ".rotation");
  a.scale = gen::draw(gen::log_uniform<T>(-4, 4), name + ".scale");
  return a;
}

template <class T>
void tag_transform(const Transform<T>& a) {
  tag_rotation(a.rotation);
  RC_TAG(a.scale < T(1) ? "scale < 1" : "scale >= 1");
}

}  // namespace transform_laws_detail

template <class B>
void add_transform_laws(Registry& r) {
  namespace d = transform_laws_detail;

  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.compose_then_apply",
      "apply(compose(a, b), p) = apply(a, apply(b, p)): the composite applies b first, then a",
      "48 eps relative to |t_a| + s_a |t_b| + s_a s_b |p|: the right side is two applications (11 eps of the "
      "floor each, the inner one's error scaled by s_a into the floor), the left side one application by a "
      "composite whose translation is an application (11 eps) and whose rotation is a renormalized product "
      "(6 eps, doubled on the point), 2 x 11 + 11 + 12 = 45",
      "transform_compose, transform_apply", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a"), b = d::draw_transform<T>("b");
        const Vec3<T> p = *gen::vector<T>().as("p");
        d::tag_transform(a);
        const T floor = T(orient::norm(a.translation) +
                          a.scale * T(orient::norm(b.translation) + b.scale * orient::norm(p)));
        OC_ASSERT(vectors_close(bk.transform_apply(bk.transform_compose(a, b), p),
                                bk.transform_apply(a, bk.transform_apply(b, p)), ulps<T>(48), floor));
      });
  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.inverse_left", "compose(inverse(a), a) acts as the identity on points",
      "48 eps relative to |p| + |t_a|/s_a: inverse(a) has translation -(1/s_a) rotate(r_a^-1, t_a) (11 eps of "
      "|t_a|/s_a), the composite's translation cancels it against the application of inverse(a) to t_a "
      "(11 eps more), and applying the composite to p adds 11 eps of |p| plus the doubled 6 eps of its "
      "rotation r_a^-1 r_a and the eps of its scale (1/s_a) s_a",
      "transform_inverse, transform_compose, transform_apply", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a");
        const Vec3<T> p = *gen::vector<T>().as("p");
        d::tag_transform(a);
        const T floor = T(orient::norm(p) + orient::norm(a.translation) / a.scale);
        OC_ASSERT(vectors_close(bk.transform_apply(bk.transform_compose(bk.transform_inverse(a), a), p), p,
                                ulps<T>(48), floor));
      });
  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.inverse_right", "compose(a, inverse(a)) acts as the identity on points",
      "48 eps relative to |p| + |t_a|: the composite's translation s_a rotate(r_a, t_inv) + t_a cancels "
      "exactly in exact arithmetic; t_inv carries 11 eps of |t_a|/s_a, which s_a scales to |t_a|, and the "
      "application 11 eps more; applying the composite to p costs as in inverse_left",
      "transform_inverse, transform_compose, transform_apply", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a");
        const Vec3<T> p = *gen::vector<T>().as("p");
        d::tag_transform(a);
        const T floor = T(orient::norm(p) + orient::norm(a.translation));
        OC_ASSERT(vectors_close(bk.transform_apply(bk.transform_compose(a, bk.transform_inverse(a)), p), p,
                                ulps<T>(48), floor));
      });
  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.associative",
      "compose(compose(a, b), c) and compose(a, compose(b, c)) act identically on points",
      "64 eps relative to |t_a| + s_a |t_b| + s_a s_b |t_c| + s_a s_b s_c |p|: each side is two compositions "
      "(translations by one application each, 11 eps of the floor; rotations renormalized products, 6 eps "
      "each) and one application of the result, about 2 x 11 + 2 x 12 + 11 = 57 eps of the floor",
      "transform_compose, transform_apply", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a"), b = d::draw_transform<T>("b"), c = d::draw_transform<T>("c");
        const Vec3<T> p = *gen::vector<T>().as("p");
        d::tag_transform(a);
        const T floor = T(orient::norm(a.translation) +
                          a.scale * T(orient::norm(b.translation) +
                                      b.scale * T(orient::norm(c.translation) + c.scale * orient::norm(p))));
        OC_ASSERT(vectors_close(bk.transform_apply(bk.transform_compose(bk.transform_compose(a, b), c), p),
                                bk.transform_apply(bk.transform_compose(a, bk.transform_compose(b, c)), p),
                                ulps<T>(64), floor));
      });
  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.rotation_and_scale_act_on_translation",
      "compose(a, b).translation = s_a rotate(r_a, t_b) + t_a: a's rotation and scale act on b's translation "
      "(the seed's slide 53; adding the translations, or applying them in the other order, is the classic "
      "mistake)",
      "24 eps relative to |t_a| + s_a |t_b|: two evaluations of one application (11 eps each; orient's rotate "
      "for the reference)",
      "transform_compose", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a"), b = d::draw_transform<T>("b");
        d::tag_transform(a);
        const Vec3<T> want = a.scale * orient::rotate(a.rotation, b.translation) + a.translation;
        const T floor = T(orient::norm(a.translation) + a.scale * orient::norm(b.translation));
        OC_ASSERT(vectors_close(bk.transform_compose(a, b).translation, want, ulps<T>(24), floor));
      });
  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.compose_rotation_and_scale",
      "compose(a, b) has rotation r_a r_b (as a rotation) and scale s_a s_b",
      "16 eps (angle) for the rotation: a Hamilton product of unit quaternions (4 eps per component) on each "
      "side and a renormalization, the angle being twice the 4-vector distance; 2 eps relative for the "
      "scale: one rounded product each side",
      "transform_compose", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a"), b = d::draw_transform<T>("b");
        d::tag_transform(a);
        const Transform<T> c = bk.transform_compose(a, b);
        OC_ASSERT(rotations_close(c.rotation, a.rotation * b.rotation, ulps<T>(16)));
        OC_ASSERT(scalars_close(c.scale, T(a.scale * b.scale), ulps<T>(2), T(0)));
      });
  law<B>(
      r, {Capability::transform_apply, Capability::transform_compose, Capability::transform_inverse}, "transform.identity",
      "apply(identity, p) = p, and compose(identity, a), compose(a, identity) act on points as a does",
      "2 eps relative to |p| for the identity itself (scaling by 1, rotating by the identity and adding 0 are "
      "exact in any reasonable evaluation); 24 eps relative to s_a |p| + |t_a| for the compositions: the "
      "composite's rotation may be renormalized (2 eps, doubled on the point) and the two sides apply a by "
      "possibly different evaluations (11 eps each)",
      "transform_compose, transform_apply", "transforms", [](auto tag) {
        OC_BACKEND(tag);
        const Transform<T> a = d::draw_transform<T>("a");
        const Vec3<T> p = *gen::vector<T>().as("p");
        d::tag_transform(a);
        const Transform<T> id = Transform<T>::identity();
        OC_ASSERT(vectors_close(bk.transform_apply(id, p), p, ulps<T>(2), orient::norm(p)));
        const Vec3<T> want = bk.transform_apply(a, p);
        const T floor = T(a.scale * orient::norm(p) + orient::norm(a.translation));
        OC_ASSERT(vectors_close(bk.transform_apply(bk.transform_compose(id, a), p), want, ulps<T>(24), floor));
        OC_ASSERT(vectors_close(bk.transform_apply(bk.transform_compose(a, id), p), want, ulps<T>(24), floor));
      });
}

}  // namespace orientcheck
