// orientcheck/trace_inputs.hpp — what kind of input a traced library call was given (its input
// class), and how to move that input a little (the perturbations of the worst-case search).
//
// Input classes (the conformance report ranks findings by them):
//   ordinary           finite, no subnormal component, magnitudes in [1e-3, 1e3], and none of
//                      the configurations below;
//   near-singular      a legitimate input near a configuration where rotation formulas lose
//                      conditioning: within 1e-3 rad of the identity or of a half turn, two keys
//                      or vectors within 1e-3 rad of each other or of opposite directions, near
//                      gimbal lock (the Euler wrappers add that, they know the sequence), a matrix
//                      far from orthogonal, a zero vector or quaternion, or a magnitude outside
//                      [1e-3, 1e3] whose square is still a normal number;
//   extreme magnitude  a subnormal component, a non-finite component, or a squared norm that
//                      under- or overflows in the scalar type (|q|² for a quaternion, |v|² for a
//                      vector) — inputs no maintainer is likely to fix, reported apart.
// The 1e-3 thresholds: at 1e-3 rad from a singular configuration the textbook formulas'
// condition number reaches 1e3 (1e6 for the ones that square it), which turns float rounding
// into errors of 1e-4 .. 1e-1 — the region where real defects and legitimate precision loss
// meet; 1e-3 is also traced.hpp's line between "lost precision" and a wrong result.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <tuple>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/transform.hpp>
#include <orient/vec3.hpp>

#include "show.hpp"

namespace orientcheck {

enum class InputClass { ordinary = 0, near_singular = 1, extreme = 2 };

inline const char* to_string(InputClass c) {
  switch (c) {
    case InputClass::ordinary: return "ordinary";
    case InputClass::near_singular: return "near-singular";
    case InputClass::extreme: return "extreme magnitude";
  }
  return "?";
}

/// The class of one call's inputs (the worst of its parts) and the reasons, in words.
struct InputClassNote {
  InputClass cls = InputClass::ordinary;
  std::vector<std::string> reasons;
  void add(InputClass c, const std::string& why) {
    if (c > cls) cls = c;
    for (const std::string& r : reasons)
      if (r == why) return;
    reasons.push_back(why);
  }
  std::string reason() const {
    std::string s;
    for (const std::string& r : reasons) s += (s.empty() ? "" : "; ") + r;
    return s.empty() ? "ordinary" : s;
  }
};

namespace input_detail {

inline constexpr double near = 1e-3;  // rad, and the magnitude range [1e-3, 1e3] (header comment)

template <class T>
double d(const T& v) {
  return static_cast<double>(v);
}

inline std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

template <class T>
bool subnormal(const T& v) {
  return v != T(0) && orient::math::abs(v) < std::numeric_limits<T>::min();
}

/// A squared norm that is not a normal number of T although the value is nonzero and finite.
template <class T>
bool square_out_of_range(const T& n2) {
  return !orient::math::isfinite(n2) || (n2 < std::numeric_limits<T>::min());
}

template <class T>
void scalar(InputClassNote& n, const T& v, const char* what) {
  if (!orient::math::isfinite(v)) n.add(InputClass::extreme, std::string("non-finite ") + what);
  else if (subnormal(v)) n.add(InputClass::extreme, std::string("subnormal ") + what);
}

template <class T>
void magnitude(InputClassNote& n, const T& n2, bool nonzero, const char* what) {
  if (!nonzero) {
    n.add(InputClass::near_singular, std::string("zero ") + what);
    return;
  }
  if (square_out_of_range(n2)) {
    n.add(InputClass::extreme, std::string("|") + what + "|^2 " + (orient::math::isfinite(n2) ? "underflows" : "overflows"));
    return;
  }
  const double m = std::sqrt(d(n2));
  if (m < near || m > 1 / near) n.add(InputClass::near_singular, std::string(what) + " of length " + sci(m) + " (outside [1e-3, 1e3])");
}

template <class T>
void part(InputClassNote& n, const T& v) {
  scalar(n, v, "scalar");
}

template <class T>
void part(InputClassNote& n, const orient::Quat<T>& q) {
  for (const T& c : {q.w, q.x, q.y, q.z}) scalar(n, c, "quaternion component");
  if (n.cls == InputClass::extreme) return;
  const T n2 = T(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  const bool nonzero = !(q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0));
  magnitude(n, n2, nonzero, "quaternion");
  if (!nonzero || square_out_of_range(n2)) return;
  const double m = std::sqrt(d(n2));
  if (std::fabs(m - 1) > near) return;  // a non-unit quaternion: its angle is not what it is about
  const double v = std::sqrt(d(q.x) * d(q.x) + d(q.y) * d(q.y) + d(q.z) * d(q.z));
  const double angle = 2 * std::atan2(v, std::fabs(d(q.w)));
  if (angle < near) n.add(InputClass::near_singular, "rotation within 1e-3 rad of the identity (angle " + sci(angle) + ")");
  else if (M_PI - angle < near) n.add(InputClass::near_singular, "rotation within 1e-3 rad of a half turn");
}

template <class T>
void part(InputClassNote& n, const orient::Vec3<T>& v) {
  for (const T& c : {v.x, v.y, v.z}) scalar(n, c, "vector component");
  if (n.cls == InputClass::extreme) return;
  magnitude(n, T(v.x * v.x + v.y * v.y + v.z * v.z), !(v.x == T(0) && v.y == T(0) && v.z == T(0)), "vector");
}

template <class T>
void part(InputClassNote& n, const orient::Mat3<T>& m) {
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) scalar(n, m.m[r][c], "matrix entry");
  if (n.cls == InputClass::extreme) return;
  double dev = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      double s = 0;
      for (std::size_t k = 0; k < 3; ++k) s += d(m.m[k][i]) * d(m.m[k][j]);
      dev = std::fmax(dev, std::fabs(s - (i == j ? 1.0 : 0.0)));
    }
  if (dev > near) {
    n.add(InputClass::near_singular, "matrix far from orthogonal (|M^T M - I| = " + sci(dev) + ")");
    return;
  }
  const double c = (d(m.m[0][0]) + d(m.m[1][1]) + d(m.m[2][2]) - 1) / 2;
  // 1 - cos(theta) ~ theta^2 / 2: within 1e-3 rad of the identity or of a half turn.
  if (1 - c < near * near / 2) n.add(InputClass::near_singular, "rotation matrix within 1e-3 rad of the identity");
  else if (1 + c < near * near / 2) n.add(InputClass::near_singular, "rotation matrix within 1e-3 rad of a half turn");
}

template <class T>
void part(InputClassNote& n, const orient::EulerAngles<T>& e) {
  for (const T& a : e.a) scalar(n, a, "angle");
}

template <class T>
void part(InputClassNote& n, const orient::Transform<T>& t) {
  part(n, t.rotation);
  part(n, t.translation);
  scalar(n, t.scale, "scale");
}

/// Two quaternions (interpolation keys, product factors): how far apart as rotations.
template <class T>
void pair(InputClassNote& n, const orient::Quat<T>& a, const orient::Quat<T>& b) {
  const double na = std::sqrt(d(a.w) * d(a.w) + d(a.x) * d(a.x) + d(a.y) * d(a.y) + d(a.z) * d(a.z));
  const double nb = std::sqrt(d(b.w) * d(b.w) + d(b.x) * d(b.x) + d(b.y) * d(b.y) + d(b.z) * d(b.z));
  if (!(na > 0) || !(nb > 0) || !std::isfinite(na * nb)) return;
  const double dot = (d(a.w) * d(b.w) + d(a.x) * d(b.x) + d(a.y) * d(b.y) + d(a.z) * d(b.z)) / (na * nb);
  // The rotation angle between them, 2 acos |dot|, from the well-conditioned half-chord.
  const double dw = std::fabs(dot);
  const double apart = 4 * std::asin(std::fmin(1.0, std::sqrt(std::fmax(0.0, (1 - dw) / 2))));
  if (apart < near)
    n.add(InputClass::near_singular, std::string(dot < 0 ? "nearly antipodal quaternions (the same rotation, opposite signs)"
                                                         : "keys within 1e-3 rad of each other") +
                                         " (" + sci(apart) + " rad apart)");
  else if (M_PI - apart < near)
    n.add(InputClass::near_singular, "keys within 1e-3 rad of a half turn apart");
}

template <class T>
void pair(InputClassNote& n, const orient::Vec3<T>& a, const orient::Vec3<T>& b) {
  const double c = d(a.y) * d(b.z) - d(a.z) * d(b.y), e = d(a.z) * d(b.x) - d(a.x) * d(b.z),
               f = d(a.x) * d(b.y) - d(a.y) * d(b.x);
  const double angle = std::atan2(std::sqrt(c * c + e * e + f * f), d(a.x) * d(b.x) + d(a.y) * d(b.y) + d(a.z) * d(b.z));
  if (!std::isfinite(angle)) return;
  if (angle < near) n.add(InputClass::near_singular, "vectors within 1e-3 rad of parallel");
  else if (M_PI - angle < near) n.add(InputClass::near_singular, "vectors within 1e-3 rad of antiparallel");
}

template <class X, class Y>
void pair(InputClassNote&, const X&, const Y&) {}

template <class A0, class... A>
void first_pair(InputClassNote& n, const A0& a0, const A&... rest) {
  if constexpr (sizeof...(A) > 0) {
    const auto& a1 = std::get<0>(std::tie(rest...));
    pair(n, a0, a1);
  }
}

// ---- perturbations ---------------------------------------------------------------------------

template <class T>
T nudge(std::mt19937_64& g, double scale, const T& v, double zero_scale) {
  std::uniform_real_distribution<double> u(-1, 1);
  if (v == T(0)) {
    // Exact zeros are often the point of an input (an exact axis): kept three times in four.
    if (zero_scale == 0 || std::uniform_int_distribution<int>(0, 3)(g) != 0) return v;
    return T(scale * zero_scale * u(g));
  }
  return T(d(v) * (1 + scale * u(g)));
}

template <class T>
T perturb(std::mt19937_64& g, double scale, const T& v) {
  return nudge(g, scale, v, 0.0);
}

/// Rescale v to length m (computed in double: the inputs' magnitudes are kept as they were).
template <class V, class T>
V with_length(const V& v, double now, double m) {
  if (!(now > 0) || !(m > 0) || !std::isfinite(m / now)) return v;
  return v * T(m / now);
}

// Perturbations move an input's direction, never its magnitude: a quaternion keeps its norm (a
// unit one stays unit to rounding, a near-unit one of a robustness law keeps its 1 + d, a tiny
// one of an inverse law stays tiny) and a vector its length, and a matrix is turned by a small
// rotation, which keeps M^T M (its distance from orthogonal). So the climb searches the inputs a
// law gives the function, instead of wandering into inputs the function does not promise to take.
template <class T>
orient::Quat<T> perturb(std::mt19937_64& g, double scale, const orient::Quat<T>& q) {
  const double m = std::sqrt(d(q.w) * d(q.w) + d(q.x) * d(q.x) + d(q.y) * d(q.y) + d(q.z) * d(q.z));
  orient::Quat<T> p{nudge(g, scale, q.w, m), nudge(g, scale, q.x, m), nudge(g, scale, q.y, m), nudge(g, scale, q.z, m)};
  if (std::fabs(m - 1) <= 64 * d(std::numeric_limits<T>::epsilon())) return orient::normalized(p);
  const double n = std::sqrt(d(p.w) * d(p.w) + d(p.x) * d(p.x) + d(p.y) * d(p.y) + d(p.z) * d(p.z));
  return with_length<orient::Quat<T>, T>(p, n, m);
}

template <class T>
orient::Vec3<T> perturb(std::mt19937_64& g, double scale, const orient::Vec3<T>& v) {
  const double m = std::sqrt(d(v.x) * d(v.x) + d(v.y) * d(v.y) + d(v.z) * d(v.z));
  orient::Vec3<T> p{nudge(g, scale, v.x, m), nudge(g, scale, v.y, m), nudge(g, scale, v.z, m)};
  if (std::fabs(m - 1) <= 64 * d(std::numeric_limits<T>::epsilon())) return orient::normalized(p);  // a unit axis stays unit
  const double n = std::sqrt(d(p.x) * d(p.x) + d(p.y) * d(p.y) + d(p.z) * d(p.z));
  return with_length<orient::Vec3<T>, T>(p, n, m);
}

template <class T>
orient::Mat3<T> perturb(std::mt19937_64& g, double scale, const orient::Mat3<T>& m) {
  std::uniform_real_distribution<double> u(-1, 1);
  const orient::Quat<T> small = orient::normalized(orient::Quat<T>{T(1), T(scale * u(g)), T(scale * u(g)), T(scale * u(g))});
  return orient::matrix_from_quat(small) * m;
}

template <class T>
orient::EulerAngles<T> perturb(std::mt19937_64& g, double scale, const orient::EulerAngles<T>& e) {
  std::uniform_real_distribution<double> u(-1, 1);
  orient::EulerAngles<T> p = e;
  for (T& a : p.a)
    if (a != T(0) || std::uniform_int_distribution<int>(0, 1)(g) == 0) a = T(d(a) + scale * u(g));  // angles are O(1): absolute
  return p;
}

template <class T>
orient::Transform<T> perturb(std::mt19937_64& g, double scale, const orient::Transform<T>& t) {
  orient::Transform<T> p = t;
  p.rotation = perturb(g, scale, t.rotation);
  p.translation = perturb(g, scale, t.translation);
  p.scale = perturb(g, scale, t.scale);
  return p;
}

}  // namespace input_detail

/// The class of a call's inputs: every part, and the first two as a pair.
template <class... A>
InputClassNote classify_inputs(const A&... in) {
  InputClassNote n;
  (input_detail::part(n, in), ...);
  if (n.cls != InputClass::extreme) input_detail::first_pair(n, in...);
  return n;
}

}  // namespace orientcheck
