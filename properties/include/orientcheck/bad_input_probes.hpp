// orientcheck/bad_input_probes.hpp — what a library function does with bad input.
//
// A probe feeds one function of a backend one class of bad input (backend.hpp, BadInput: a zero
// or non-finite quaternion, vector, angle or matrix) in every variant of that class (each
// component NaN, +Inf or −Inf in turn, signed zeros), the rest of the input finite, and
// classifies each result (BadInputOutcome: NaN/Inf, zero, identity, other finite).
//
// Two uses:
//  - the survey (survey_bad_input): every probe of a backend over all its variants at a fixed
//    finite rest. The conformance report lists, per library, what each function does; where
//    the library documents a result (DeclaredBadInput) the row says whether it holds, elsewhere
//    the behaviour is a note, not a finding (the library promised nothing). A finite result for
//    a non-finite input is flagged in the note: it is what a caller cannot detect.
//  - the laws (bad_input_laws.hpp, add_documented_bad_input_laws): one property per declared
//    result, which draws the variant and the finite rest and requires the documented outcome.
//
// Probes call the library through the backend B untraced (Traced<B>::untraced): orient's
// MPFR answer for a NaN input is no yardstick; the yardstick is what the library documents.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "backend.hpp"
#include "show.hpp"

namespace orientcheck {

inline const char* to_string(BadInput b) {
  switch (b) {
    case BadInput::zero_quaternion: return "zero_quaternion";
    case BadInput::non_finite_quaternion: return "non_finite_quaternion";
    case BadInput::zero_vector: return "zero_vector";
    case BadInput::non_finite_vector: return "non_finite_vector";
    case BadInput::non_finite_scalar: return "non_finite_scalar";
    case BadInput::zero_matrix: return "zero_matrix";
    case BadInput::non_finite_matrix: return "non_finite_matrix";
  }
  return "?";
}

/// In words, for the report ("a zero quaternion").
inline const char* describe(BadInput b) {
  switch (b) {
    case BadInput::zero_quaternion: return "zero quaternion";
    case BadInput::non_finite_quaternion: return "NaN/Inf quaternion component";
    case BadInput::zero_vector: return "zero vector";
    case BadInput::non_finite_vector: return "NaN/Inf vector component";
    case BadInput::non_finite_scalar: return "NaN/Inf angle or parameter";
    case BadInput::zero_matrix: return "zero matrix";
    case BadInput::non_finite_matrix: return "NaN/Inf matrix entry";
  }
  return "?";
}

inline bool is_non_finite_input(BadInput b) {
  return b == BadInput::non_finite_quaternion || b == BadInput::non_finite_vector ||
         b == BadInput::non_finite_scalar || b == BadInput::non_finite_matrix;
}

inline const char* to_string(BadInputOutcome o) {
  switch (o) {
    case BadInputOutcome::non_finite: return "NaN/Inf";
    case BadInputOutcome::zero: return "zero";
    case BadInputOutcome::identity: return "identity";
    case BadInputOutcome::finite: return "other finite value";
  }
  return "?";
}

/// One evaluation of a probe.
struct BadInputObservation {
  std::string input;   // the call's inputs, exactly
  BadInputOutcome outcome = BadInputOutcome::finite;
  std::string result;  // the library's result, exactly
};

/// A probe's observations over every variant of its input class (the survey).
struct BadInputSurveyRow {
  std::string function;  // "normalize", "interpolate[slerp]", "euler.to_quat[intrinsic zyx]"
  BadInput input = BadInput::zero_quaternion;
  std::vector<BadInputObservation> observations;
  std::string failure;  // set when the probe did not return: "crashed (signal 11)", "hung (> 10 s)"
};

namespace probe_detail {

template <class T>
bool fin(const T& v) {
  return orient::math::isfinite(v);
}
template <class T>
bool zero(const T& v) {
  return v == T(0);
}

template <class T>
BadInputOutcome outcome_of(const Quat<T>& q) {
  if (!(fin(q.w) && fin(q.x) && fin(q.y) && fin(q.z))) return BadInputOutcome::non_finite;
  if (zero(q.w) && zero(q.x) && zero(q.y) && zero(q.z)) return BadInputOutcome::zero;
  if (orient::math::abs(q.w) == T(1) && zero(q.x) && zero(q.y) && zero(q.z)) return BadInputOutcome::identity;
  return BadInputOutcome::finite;
}
template <class T>
BadInputOutcome outcome_of(const Vec3<T>& v) {
  if (!(fin(v.x) && fin(v.y) && fin(v.z))) return BadInputOutcome::non_finite;
  if (zero(v.x) && zero(v.y) && zero(v.z)) return BadInputOutcome::zero;
  return BadInputOutcome::finite;
}
template <class T>
BadInputOutcome outcome_of(const Mat3<T>& m) {
  bool all_zero = true, is_identity = true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (!fin(m(i, j))) return BadInputOutcome::non_finite;
      all_zero = all_zero && zero(m(i, j));
      is_identity = is_identity && m(i, j) == T(i == j ? 1 : 0);
    }
  if (all_zero) return BadInputOutcome::zero;
  return is_identity ? BadInputOutcome::identity : BadInputOutcome::finite;
}
template <class T>
BadInputOutcome outcome_of(const AxisAngle<T>& a) {
  const BadInputOutcome axis = outcome_of(a.axis);
  if (axis == BadInputOutcome::non_finite || !fin(a.angle)) return BadInputOutcome::non_finite;
  if (zero(a.angle)) return axis == BadInputOutcome::zero ? BadInputOutcome::zero : BadInputOutcome::identity;
  return BadInputOutcome::finite;
}
template <class T>
BadInputOutcome outcome_of(const EulerAngles<T>& e) {
  if (!(fin(e[0]) && fin(e[1]) && fin(e[2]))) return BadInputOutcome::non_finite;
  if (zero(e[0]) && zero(e[1]) && zero(e[2])) return BadInputOutcome::zero;
  return BadInputOutcome::finite;
}

template <class T>
std::string text(const AxisAngle<T>& a) {
  return "axis " + exact(a.axis) + ", angle " + exact(a.angle);
}
template <class T>
std::string text(const EulerAngles<T>& e) {
  return "(" + exact(e[0]) + ", " + exact(e[1]) + ", " + exact(e[2]) + ")";
}
template <class V>
std::string text(const V& v) {
  return exact(v);
}

template <class T>
T bad_value(int k) {
  switch (k % 3) {
    case 0: return std::numeric_limits<T>::quiet_NaN();
    case 1: return std::numeric_limits<T>::infinity();
    default: return T(-std::numeric_limits<T>::infinity());
  }
}

/// The number of variants of a class for one argument.
inline int variants_of(BadInput b) {
  switch (b) {
    case BadInput::zero_quaternion: return 3;
    case BadInput::non_finite_quaternion: return 13;  // 4 components × {NaN, +Inf, −Inf}, and all NaN
    case BadInput::zero_vector: return 2;
    case BadInput::non_finite_vector: return 9;
    case BadInput::non_finite_scalar: return 3;
    case BadInput::zero_matrix: return 2;
    case BadInput::non_finite_matrix: return 27;
  }
  return 1;
}

template <class T>
Quat<T> bad_quaternion(BadInput b, int v, Quat<T> q) {
  if (b == BadInput::zero_quaternion) {
    const T z(0), m(-0.0);
    if (v == 0) return {z, z, z, z};
    if (v == 1) return {m, z, m, z};
    return {z, m, m, m};
  }
  if (v == 12) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  T* c[4] = {&q.w, &q.x, &q.y, &q.z};
  *c[v / 3] = bad_value<T>(v);
  return q;
}
template <class T>
Vec3<T> bad_vector(BadInput b, int v, Vec3<T> p) {
  if (b == BadInput::zero_vector) return v == 0 ? Vec3<T>{T(0), T(0), T(0)} : Vec3<T>{T(-0.0), T(0), T(-0.0)};
  T* c[3] = {&p.x, &p.y, &p.z};
  *c[v / 3] = bad_value<T>(v);
  return p;
}
template <class T>
Mat3<T> bad_matrix(BadInput b, int v, const Quat<T>& q) {
  if (b == BadInput::zero_matrix) return v == 0 ? Mat3<T>::zero() : T(-1) * Mat3<T>::zero();
  Mat3<T> m = orient::matrix_from_quat(q);
  m((v / 3) / 3, (v / 3) % 3) = bad_value<T>(v);
  return m;
}

template <class T, class... A>
std::string inputs_text(const A&... a) {
  std::string s;
  ((s += (s.empty() ? "" : "; ") + text(a)), ...);
  return s;
}

template <class T, class R, class... A>
BadInputObservation observe(const R& result, const A&... in) {
  return {inputs_text<T>(in...), outcome_of(result), text(result)};
}

}  // namespace probe_detail

/// One function fed one class of bad input.
template <class T>
struct BadInputProbe {
  std::string function;
  BadInput input = BadInput::zero_quaternion;
  int variants = 1;
  /// Evaluate variant v (0 ≤ v < variants) with the finite rest of the inputs from q, q2 and p
  /// (unit quaternions and a vector).
  std::function<BadInputObservation(int v, const Quat<T>& q, const Quat<T>& q2, const Vec3<T>& p)> observe;
};

/// Every probe B supports (B untraced: the library itself).
template <class B>
std::vector<BadInputProbe<typename B::scalar>> bad_input_probes() {
  using T = typename B::scalar;
  namespace d = probe_detail;
  using BI = BadInput;
  std::vector<BadInputProbe<T>> out;
  const auto quat1 = [&out](std::string fn, BI in, auto f) {
    out.push_back({std::move(fn), in, d::variants_of(in), [in, f](int v, const Quat<T>& q, const Quat<T>&, const Vec3<T>&) {
                     const Quat<T> x = d::bad_quaternion(in, v, q);
                     return d::observe<T>(f(x), x);
                   }});
  };
  if constexpr (HasNormalize<B>) {
    quat1("normalize", BI::zero_quaternion, [](const Quat<T>& x) { return B::normalize(x); });
    quat1("normalize", BI::non_finite_quaternion, [](const Quat<T>& x) { return B::normalize(x); });
  }
  if constexpr (HasInverse<B>) {
    quat1("inverse", BI::zero_quaternion, [](const Quat<T>& x) { return B::inverse(x); });
    quat1("inverse", BI::non_finite_quaternion, [](const Quat<T>& x) { return B::inverse(x); });
  }
  if constexpr (HasConjugate<B>)
    quat1("conjugate", BI::non_finite_quaternion, [](const Quat<T>& x) { return B::conjugate(x); });
  if constexpr (HasToMatrix<B>) {
    quat1("to_matrix", BI::zero_quaternion, [](const Quat<T>& x) { return B::to_matrix(x); });
    quat1("to_matrix", BI::non_finite_quaternion, [](const Quat<T>& x) { return B::to_matrix(x); });
  }
  if constexpr (HasToAxisAngle<B>) {
    quat1("to_axis_angle", BI::zero_quaternion, [](const Quat<T>& x) { return B::to_axis_angle(x); });
    quat1("to_axis_angle", BI::non_finite_quaternion, [](const Quat<T>& x) { return B::to_axis_angle(x); });
  }
  if constexpr (HasToRotationVector<B>) {
    quat1("to_rotation_vector", BI::zero_quaternion, [](const Quat<T>& x) { return B::to_rotation_vector(x); });
    quat1("to_rotation_vector", BI::non_finite_quaternion, [](const Quat<T>& x) { return B::to_rotation_vector(x); });
  }
  if constexpr (HasMultiply<B>) {
    // The bad factor on the left for the first half of the variants, on the right for the rest.
    const int n = d::variants_of(BI::non_finite_quaternion);
    out.push_back({"multiply", BI::non_finite_quaternion, 2 * n,
                   [n](int v, const Quat<T>& q, const Quat<T>& q2, const Vec3<T>&) {
                     const Quat<T> bad = d::bad_quaternion(BI::non_finite_quaternion, v % n, q);
                     const Quat<T> a = v < n ? bad : q2, b = v < n ? q2 : bad;
                     return d::observe<T>(B::multiply(a, b), a, b);
                   }});
  }
  if constexpr (HasRotate<B>) {
    out.push_back({"rotate", BI::non_finite_quaternion, d::variants_of(BI::non_finite_quaternion),
                   [](int v, const Quat<T>& q, const Quat<T>&, const Vec3<T>& p) {
                     const Quat<T> x = d::bad_quaternion(BI::non_finite_quaternion, v, q);
                     return d::observe<T>(B::rotate(x, p), x, p);
                   }});
    out.push_back({"rotate", BI::non_finite_vector, d::variants_of(BI::non_finite_vector),
                   [](int v, const Quat<T>& q, const Quat<T>&, const Vec3<T>& p) {
                     const Vec3<T> x = d::bad_vector(BI::non_finite_vector, v, p);
                     return d::observe<T>(B::rotate(q, x), q, x);
                   }});
  }
  const auto matrix1 = [&out](std::string fn, BI in, auto f) {
    out.push_back({std::move(fn), in, d::variants_of(in), [in, f](int v, const Quat<T>& q, const Quat<T>&, const Vec3<T>&) {
                     const Mat3<T> m = d::bad_matrix(in, v, q);
                     return d::observe<T>(f(m), m);
                   }});
  };
  if constexpr (HasFromMatrix<B>) {
    matrix1("from_matrix", BI::zero_matrix, [](const Mat3<T>& m) { return B::from_matrix(m); });
    matrix1("from_matrix", BI::non_finite_matrix, [](const Mat3<T>& m) { return B::from_matrix(m); });
  }
  if constexpr (HasNearestRotation<B>) {
    matrix1("nearest_rotation", BI::zero_matrix, [](const Mat3<T>& m) { return B::nearest_rotation(m); });
    matrix1("nearest_rotation", BI::non_finite_matrix, [](const Mat3<T>& m) { return B::nearest_rotation(m); });
  }
  if constexpr (HasOrthonormalize<B>) {
    matrix1("orthonormalize", BI::zero_matrix, [](const Mat3<T>& m) { return B::orthonormalize(m); });
    matrix1("orthonormalize", BI::non_finite_matrix, [](const Mat3<T>& m) { return B::orthonormalize(m); });
  }
  if constexpr (HasFromAxisAngle<B>) {
    for (const BI in : {BI::zero_vector, BI::non_finite_vector})
      out.push_back({"from_axis_angle", in, d::variants_of(in), [in](int v, const Quat<T>&, const Quat<T>&, const Vec3<T>& p) {
                       const Vec3<T> axis = d::bad_vector(in, v, orient::normalized(p));
                       const T angle(0.75);
                       return d::observe<T>(B::from_axis_angle(axis, angle), axis, angle);
                     }});
    out.push_back({"from_axis_angle", BI::non_finite_scalar, d::variants_of(BI::non_finite_scalar),
                   [](int v, const Quat<T>&, const Quat<T>&, const Vec3<T>& p) {
                     const Vec3<T> axis = orient::normalized(p);
                     const T angle = d::bad_value<T>(v);
                     return d::observe<T>(B::from_axis_angle(axis, angle), axis, angle);
                   }});
  }
  if constexpr (HasFromRotationVector<B>)
    out.push_back({"from_rotation_vector", BI::non_finite_vector, d::variants_of(BI::non_finite_vector),
                   [](int v, const Quat<T>&, const Quat<T>&, const Vec3<T>& p) {
                     const Vec3<T> x = d::bad_vector(BI::non_finite_vector, v, p);
                     return d::observe<T>(B::from_rotation_vector(x), x);
                   }});
  if constexpr (HasRotationBetween<B>) {
    for (const BI in : {BI::zero_vector, BI::non_finite_vector}) {
      const int n = d::variants_of(in);
      out.push_back({"rotation_between", in, 2 * n, [in, n](int v, const Quat<T>& q, const Quat<T>&, const Vec3<T>& p) {
                       const Vec3<T> bad = d::bad_vector(in, v % n, p);
                       const Vec3<T> good = orient::rotate(q, p);
                       const Vec3<T> a = v < n ? bad : good, b = v < n ? good : bad;
                       return d::observe<T>(B::rotation_between(a, b), a, b);
                     }});
    }
  }
  if constexpr (HasInterpolators<B>) {
    for (const Interpolator<T>& m : B::interpolators()) {
      const auto fn = m.fn;
      out.push_back({"interpolate[" + m.name + "]", BI::non_finite_scalar, d::variants_of(BI::non_finite_scalar),
                     [fn](int v, const Quat<T>& q, const Quat<T>& q2, const Vec3<T>&) {
                       const T t = d::bad_value<T>(v);
                       return d::observe<T>(fn(q, q2, t), q, q2, t);
                     }});
      const int n = d::variants_of(BI::non_finite_quaternion);
      out.push_back({"interpolate[" + m.name + "]", BI::non_finite_quaternion, 2 * n,
                     [fn, n](int v, const Quat<T>& q, const Quat<T>& q2, const Vec3<T>&) {
                       const Quat<T> bad = d::bad_quaternion(BI::non_finite_quaternion, v % n, q);
                       const Quat<T> a = v < n ? bad : q2, b = v < n ? q2 : bad;
                       const T t(0.25);
                       return d::observe<T>(fn(a, b, t), a, b, t);
                     }});
    }
  }
  if constexpr (HasEuler<B>) {
    std::map<std::string, int> seen;
    for (const EulerConvention<T>& c : B::euler_conventions()) {
      std::string conv(orient::name(c.sequence));
      if (++seen[conv] > 1) conv += " #" + std::to_string(seen[conv]);
      if (c.to_quat) {
        const auto f = c.to_quat;
        out.push_back({"euler.to_quat[" + conv + "]", BI::non_finite_scalar, 9,
                       [f](int v, const Quat<T>&, const Quat<T>&, const Vec3<T>&) {
                         EulerAngles<T> a{{T(0.5), T(-0.25), T(1.25)}};
                         a[static_cast<std::size_t>(v / 3)] = d::bad_value<T>(v);
                         return d::observe<T>(f(a), a);
                       }});
      }
      if (c.from_quat) {
        const auto f = c.from_quat;
        for (const BI in : {BI::zero_quaternion, BI::non_finite_quaternion})
          out.push_back({"euler.from_quat[" + conv + "]", in, d::variants_of(in),
                         [f, in](int v, const Quat<T>& q, const Quat<T>&, const Vec3<T>&) {
                           const Quat<T> x = d::bad_quaternion(in, v, q);
                           return d::observe<T>(f(x), x);
                         }});
      }
    }
  }
  return out;
}

/// The survey's row for probe i of bad_input_probes<B>() (every variant, at survey_rest).
template <class B>
BadInputSurveyRow survey_probe(std::size_t i);

/// Probe i's function and input class, without calling the library on bad input (so that a
/// probe that crashes can still be named).
template <class B>
BadInputSurveyRow survey_probe_header(std::size_t i) {
  const auto probes = bad_input_probes<B>();
  BadInputSurveyRow row;
  if (i < probes.size()) {
    row.function = probes[i].function;
    row.input = probes[i].input;
  }
  return row;
}

/// The finite rest of the survey's inputs: two ordinary rotations and a vector, fixed so the
/// survey is the same in every run.
template <class T>
void survey_rest(Quat<T>& q, Quat<T>& q2, Vec3<T>& p) {
  q = orient::normalized(Quat<T>{T(0.75), T(0.25), T(-0.5), T(0.375)});
  q2 = orient::normalized(Quat<T>{T(0.5), T(-0.625), T(0.25), T(0.5)});
  p = Vec3<T>{T(0.5), T(-1.5), T(2)};
}

template <class B>
BadInputSurveyRow survey_probe(std::size_t i) {
  using T = typename B::scalar;
  const std::vector<BadInputProbe<T>> probes = bad_input_probes<B>();
  BadInputSurveyRow row;
  if (i >= probes.size()) return row;
  row.function = probes[i].function;
  row.input = probes[i].input;
  Quat<T> q, q2;
  Vec3<T> p;
  survey_rest(q, q2, p);
  for (int v = 0; v < probes[i].variants; ++v) row.observations.push_back(probes[i].observe(v, q, q2, p));
  return row;
}

}  // namespace orientcheck
