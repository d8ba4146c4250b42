// orientcheck/classify.hpp — tags that show which edge-case classes a property was run on.
//
// Classification is computed from the generated value itself, not from which generator branch
// produced it, so the tag distribution printed for each property (RC_TAG) proves that the
// adversarial classes were actually exercised.
#pragma once

#include <rapidcheck.h>

#include <orient/quat.hpp>
#include <orient/vec3.hpp>

namespace orientcheck {

/// "rotation: identity (θ = 0)", "near identity (θ < √ε)", "small (θ < 1e-3)", "near π
/// (π − θ < 1e-3)", "exact axis", or "generic".
template <class T>
const char* rotation_class(const orient::Quat<T>& q) {
  using orient::math::abs;
  const T theta = orient::rotation_angle(q);
  const T sqrt_eps = orient::math::sqrt(std::numeric_limits<T>::epsilon());
  if (theta == T(0)) return "rotation: identity";
  if (theta < sqrt_eps) return "rotation: near identity (angle < sqrt(eps))";
  if (theta < T(1e-3)) return "rotation: small (angle < 1e-3)";
  if (T(orient::pi<T>() - theta) < T(1e-3)) return "rotation: near pi";
  const int zeros = (q.x == T(0)) + (q.y == T(0)) + (q.z == T(0));
  if (zeros == 2) return "rotation: about an exact axis";
  return "rotation: generic";
}

template <class T>
void tag_rotation(const orient::Quat<T>& q) {
  RC_TAG(rotation_class(q));
}

/// The relation of two unit quaternions: equal, opposite, dot within 8 ulp of ±1, obtuse, or
/// generic.
template <class T>
void tag_pair(const orient::Quat<T>& p, const orient::Quat<T>& q) {
  const T d = orient::dot(p, q);
  const T close = T(T(8) * std::numeric_limits<T>::epsilon());
  if (p == q) {
    RC_TAG("pair: q = p");
  } else if (p == -q) {
    RC_TAG("pair: q = -p");
  } else if (T(T(1) - d) <= close) {
    RC_TAG("pair: dot within 8 ulp of +1");
  } else if (T(T(1) + d) <= close) {
    RC_TAG("pair: dot within 8 ulp of -1");
  } else if (d < T(0)) {
    RC_TAG("pair: obtuse (dot < 0)");
  } else {
    RC_TAG("pair: generic");
  }
}

/// Vector pairs: parallel, antiparallel (within 1e-3 rad, or exactly), or generic.
template <class T>
void tag_vector_pair(const orient::Vec3<T>& a, const orient::Vec3<T>& b) {
  const orient::Vec3<T> u = orient::normalized(a), v = orient::normalized(b);
  const T s = orient::norm(orient::cross(u, v));
  const T c = orient::dot(u, v);
  if (s == T(0)) {
    RC_TAG(c > T(0) ? "vectors: exactly parallel" : "vectors: exactly antiparallel");
  } else if (s < T(1e-3)) {
    RC_TAG(c > T(0) ? "vectors: nearly parallel" : "vectors: nearly antiparallel");
  } else {
    RC_TAG("vectors: generic");
  }
}

}  // namespace orientcheck
