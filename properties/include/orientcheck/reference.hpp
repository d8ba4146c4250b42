// orientcheck/reference.hpp — values lifted exactly into the reference precision
// (ReferenceFor<T>, MPFR) and rounded back once: how a law or the conformance trace gets
// orient's answer for the exact inputs instead of orient's answer computed in T (which carries
// its own rounding error).
#pragma once

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/transform.hpp>

#include "scalars.hpp"

namespace orientcheck::reference {

using orient::EulerAngles;
using orient::Mat3;
using orient::Quat;
using orient::Transform;
using orient::Vec3;

template <class T>
using R = ReferenceFor<T>;

// ---- exact lifting to the reference type ----
template <class T>
R<T> lift(const T& v) {
  return R<T>(v);
}
template <class T>
Vec3<R<T>> lift(const Vec3<T>& v) {
  return {lift(v.x), lift(v.y), lift(v.z)};
}
template <class T>
Quat<R<T>> lift(const Quat<T>& q) {
  return {lift(q.w), lift(q.x), lift(q.y), lift(q.z)};
}
template <class T>
Mat3<R<T>> lift(const Mat3<T>& a) {
  Mat3<R<T>> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = lift(a.m[r][c]);
  return m;
}
template <class T>
EulerAngles<R<T>> lift(const EulerAngles<T>& e) {
  return EulerAngles<R<T>>{{lift(e[0]), lift(e[1]), lift(e[2])}};
}
template <class T>
Transform<R<T>> lift(const Transform<T>& a) {
  Transform<R<T>> b;
  b.translation = lift(a.translation);
  b.rotation = lift(a.rotation);
  b.scale = lift(a.scale);
  return b;
}

// ---- rounding back to T (once, to nearest) ----
template <class T>
T round(const R<T>& v) {
  return static_cast<T>(v);
}
template <class T>
Vec3<T> round(const Vec3<R<T>>& v) {
  return {round<T>(v.x), round<T>(v.y), round<T>(v.z)};
}
template <class T>
Quat<T> round(const Quat<R<T>>& q) {
  return {round<T>(q.w), round<T>(q.x), round<T>(q.y), round<T>(q.z)};
}
template <class T>
Mat3<T> round(const Mat3<R<T>>& a) {
  Mat3<T> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = round<T>(a.m[r][c]);
  return m;
}

/// f evaluated on the exact inputs in ReferenceFor<T>, rounded once to T: orient's answer for
/// these very inputs, correctly rounded up to the reference's own (far smaller) error.
/// T is the scalar of the inputs (deduced from the first argument's type by the caller).
template <class T, class F, class... A>
auto in_reference(F f, const A&... a) {
  return round<T>(f(lift(a)...));
}

}  // namespace orientcheck::reference
