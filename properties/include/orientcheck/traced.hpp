// orientcheck/traced.hpp — Traced<B>: a backend wrapper that, when tracing is switched on,
// records every library call a law makes together with orient's answer for the same exact
// inputs computed in Reference precision (MPFR, ReferenceFor<T>), and the error between them.
//
// This is what turns a failed law into a finding that is proven to be the library's: the
// conformance command replays a failure's shrunk case once with tracing on, and every call of
// the library in that case is listed with
//   inputs    — exactly as passed (hex floats);
//   observed  — the library's result (through the adapter);
//   expected  — orient's result for the same inputs, evaluated in ReferenceFor<T> and rounded
//               once to T for display (the error is measured before that rounding);
//   error     — in the measure that fits the result (rotation angle, relative error, ...),
//               in radians / units and in multiples of T's ε, and a kind.
// Switched off (the default, and during the whole randomized run), Traced<B> costs one branch
// per call: it calls B and returns B's result unchanged.
//
// Traced<B> has exactly B's capabilities: each member is constrained on B having it, so the
// catalogue's capability concepts (backend.hpp) see the same backend.
// The grading vocabulary is in grading.hpp, the recorder (TraceEntry, Trace, replay) in trace.hpp;
// this header has the graders (trace_detail) and the decorator.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/transform.hpp>
#include <orient/two_vectors.hpp>

#include "backend.hpp"
#include "reference.hpp"
#include "registry.hpp"
#include "grading.hpp"
#include "trace.hpp"
#include "scalars.hpp"
#include "show.hpp"
#include "trace_inputs.hpp"

namespace orientcheck {

namespace trace_detail {

template <class T>
using R = ReferenceFor<T>;

using reference::lift;
using reference::round;

template <class T>
bool finite(const T& v) {
  return orient::math::isfinite(v);
}
template <class T>
bool finite(const Vec3<T>& v) {
  return finite(v.x) && finite(v.y) && finite(v.z);
}
template <class T>
bool finite(const Quat<T>& q) {
  return finite(q.w) && finite(q.x) && finite(q.y) && finite(q.z);
}
template <class T>
bool finite(const Mat3<T>& a) {
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c)
      if (!finite(a.m[r][c])) return false;
  return true;
}

template <class T>
std::string exact_of(const EulerAngles<T>& e) {
  return "(" + exact(e[0]) + ", " + exact(e[1]) + ", " + exact(e[2]) + ")";
}
template <class T>
std::string exact_of(const AxisAngle<T>& a) {
  return "axis " + exact(a.axis) + ", angle " + exact(a.angle);
}
template <class T>
std::string exact_of(const Transform<T>& a) {
  return "{rotation " + exact(a.rotation) + ", translation " + exact(a.translation) + ", scale " + exact(a.scale) + "}";
}
template <class V>
std::string exact_of(const V& v) {
  return exact(v);
}

template <class T>
double to_double(const R<T>& v) {
  return static_cast<double>(v);
}

/// Fill error, error_eps and kind from an error value in a measure where 1e-3 is "wrong".
template <class T>
void grade(TraceEntry& e, double err, ErrorKind wrong_kind) {
  const double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  e.error = err;
  e.error_eps = err / eps;
  if (!(err == err)) e.kind = ErrorKind::not_finite;
  else if (err > wrong_threshold) e.kind = wrong_kind;
  else if (e.error_eps > agrees_ulps) e.kind = ErrorKind::lost_precision;
  else e.kind = ErrorKind::agrees;
}

/// A second defect of the same result (a non-unit norm, an angle outside its range): raise the
/// kind to at least `kind` and, when it is now the worst thing about the result, report it as
/// the entry's error (the first measure is kept in the note).
template <class T>
void escalate(TraceEntry& e, ErrorKind kind, const std::string& measure, double value, const std::string& what) {
  e.note += (e.note.empty() ? "" : "; ") + what;
  if (kind <= e.kind) return;
  if (e.kind == ErrorKind::agrees || e.kind == ErrorKind::lost_precision) {
    e.note += "; " + e.measure + " = " + std::to_string(e.error);
    e.measure = measure;
    e.error = value;
    e.error_eps = value / static_cast<double>(std::numeric_limits<T>::epsilon());
  }
  e.kind = kind;
}

/// The kind of a size-like defect (|q| − 1, a relative error): agrees up to 4 ε, lost precision
/// up to 1e-3, then `wrong`.
template <class T>
ErrorKind kind_of(double value, ErrorKind wrong) {
  if (!(value == value)) return ErrorKind::not_finite;
  if (value > wrong_threshold) return wrong;
  if (value / static_cast<double>(std::numeric_limits<T>::epsilon()) > agrees_ulps) return ErrorKind::lost_precision;
  return ErrorKind::agrees;
}

/// A rotation-valued result (the quaternion stands for a rotation): the angle between the two
/// rotations; a unit-promising function is also graded on |‖q‖ − 1|.
template <class T>
void grade_rotation(TraceEntry& e, const Quat<T>& observed, const Quat<R<T>>& expected, bool promises_unit) {
  e.measure = "rotation angle (rad)";
  if (!finite(observed)) {
    grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::wrong_rotation);
    return;
  }
  const Quat<R<T>> o = lift(observed);
  const R<T> n = orient::norm(o);
  if (n == 0) {
    e.note = "zero quaternion";
    grade<T>(e, 1, ErrorKind::garbage);
    e.kind = ErrorKind::garbage;
    return;
  }
  grade<T>(e, to_double<T>(orient::angle_between(orient::normalized(o), orient::normalized(expected))),
           ErrorKind::wrong_rotation);
  if (promises_unit) {
    const double off = std::fabs(to_double<T>(R<T>(n - 1)));
    const ErrorKind k = kind_of<T>(off, ErrorKind::garbage);
    if (k != ErrorKind::agrees) escalate<T>(e, k, "| |q| - 1 |", off, "|q| - 1 = " + exact(static_cast<T>(n - 1)));
  }
}

/// An algebraic quaternion (a product, an inverse): relative 4-vector error.
template <class T>
void grade_quaternion(TraceEntry& e, const Quat<T>& observed, const Quat<R<T>>& expected) {
  e.measure = "relative error |q - q_ref| / |q_ref|";
  if (!finite(observed)) {
    grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::garbage);
    return;
  }
  const R<T> scale = orient::norm(expected);
  const R<T> err = orient::norm(lift(observed) - expected);
  grade<T>(e, to_double<T>(scale > 0 ? R<T>(err / scale) : err), ErrorKind::garbage);
}

/// A vector: |v − v_ref| relative to max(|v_ref|, floor) (floor: the size of the inputs).
template <class T>
void grade_vector(TraceEntry& e, const Vec3<T>& observed, const Vec3<R<T>>& expected, const R<T>& floor) {
  e.measure = "relative error |v - v_ref| / max(|v_ref|, |input|)";
  if (!finite(observed)) {
    grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::wrong_rotation);
    return;
  }
  const R<T> scale = orient::math::max(orient::norm(expected), floor);
  const R<T> err = orient::norm(lift(observed) - expected);
  grade<T>(e, to_double<T>(scale > 0 ? R<T>(err / scale) : err), ErrorKind::wrong_rotation);
}

/// A matrix: the largest entry error (rotation matrices have unit-size entries).
template <class T>
void grade_matrix(TraceEntry& e, const Mat3<T>& observed, const Mat3<R<T>>& expected) {
  e.measure = "max entry error";
  if (!finite(observed)) {
    grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::wrong_rotation);
    return;
  }
  const Mat3<R<T>> o = lift(observed);
  R<T> err(0);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) err = orient::math::max(err, R<T>(orient::math::abs(R<T>(o.m[r][c] - expected.m[r][c]))));
  grade<T>(e, to_double<T>(err), ErrorKind::wrong_rotation);
}

/// An error no result of T can avoid below the normal range: at most 4 spacings of the subnormal
/// grid (denorm_min). A tiny angle returned one subnormal step off is as close as T allows; its
/// "relative error" would otherwise read as large.
template <class T>
bool within_subnormal_spacing(const R<T>& err) {
  return orient::math::abs(err) <= R<T>(R<T>(4) * R<T>(std::numeric_limits<T>::denorm_min()));
}


template <class T, class... A>
std::string inputs_of(const A&... a) {
  std::string s;
  ((s += (s.empty() ? "" : "; ") + exact_of(a)), ...);
  return s;
}

}  // namespace trace_detail

/// B with every call recorded into the Trace it was made with, while that Trace is enabled.
///
/// Each traced call is recorded by emit(eval, inputs...): `eval` calls B again on the inputs and
/// grades the result against orient's Reference-precision answer, returning the TraceEntry. The
/// entry keeps eval and the inputs (TraceEntry::retry), so the conformance command's worst-case
/// search can re-evaluate the same call at perturbed inputs (trace_inputs.hpp).
// Each member's evaluation lambda takes the member's own parameters under the same names (it is
// the same call, re-evaluable at other inputs): the shadowing is deliberate.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
template <class B>
struct Traced {
  using scalar = typename B::scalar;
  using T = scalar;
  using RT = ReferenceFor<T>;
  static constexpr std::string_view name = B::name;
  static std::string version() { return B::version(); }
  static std::map<std::string, std::string> library_functions()
    requires HasLibraryFunctions<B>
  {
    return B::library_functions();
  }
  static std::vector<DeclaredConvention> declared_conventions()
    requires HasDeclaredConventions<B>
  {
    return B::declared_conventions();
  }
  static std::vector<DeclaredBadInput> declared_bad_input()
    requires HasDeclaredBadInput<B>
  {
    return B::declared_bad_input();
  }
  static constexpr bool checks_bad_input = ChecksBadInput<B>;
  /// The library itself, for what has no MPFR yardstick (the bad-input probes).
  using untraced = B;

  /// Traced<B>{recorder}: B, its calls recorded into `recorder` while recorder->enabled.
  Traced() = default;
  explicit Traced(Trace* recorder) : rec_(recorder) {}

  Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) const
    requires HasMultiply<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& a, const Quat<T>& b) {
        return quaternion("multiply", B::multiply(a, b), trace_detail::lift(a) * trace_detail::lift(b), a, b);
      }, a, b);
    return B::multiply(a, b);
  }
  Quat<T> conjugate(const Quat<T>& q) const
    requires HasConjugate<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q) {
        return quaternion("conjugate", B::conjugate(q), orient::conjugate(trace_detail::lift(q)), q);
      }, q);
    return B::conjugate(q);
  }
  Quat<T> inverse(const Quat<T>& q) const
    requires HasInverse<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q) {
        const Quat<T> r = B::inverse(q);
        TraceEntry e = quaternion("inverse", r, orient::inverse(trace_detail::lift(q)), q);
        // inverse() returning the conjugate is right for unit q only: a convention (backend.hpp).
        if (e.kind != ErrorKind::agrees && trace_detail::finite(r)) {
          const Quat<RT> conj = orient::conjugate(trace_detail::lift(q));
          const RT n = orient::norm(conj);
          if (n > 0 && orient::norm(Quat<RT>(trace_detail::lift(r) - conj)) <= RT(RT(8) * RT(std::numeric_limits<T>::epsilon()) * n)) {
            e.convention = "inverse.unit_only";
            e.note += std::string(e.note.empty() ? "" : "; ") + "the result is the conjugate (the inverse of a unit quaternion only)";
          }
        }
        return e;
      }, q);
    return B::inverse(q);
  }
  Quat<T> normalize(const Quat<T>& q) const
    requires HasNormalize<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q) {
        return quaternion("normalize", B::normalize(q), orient::normalized(trace_detail::lift(q)), q);
      }, q);
    return B::normalize(q);
  }
  // The reference of a vector rotation is the seed's q p q⁻¹ (exact for any nonzero q).
  Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) const
    requires HasRotate<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q, const Vec3<T>& p) {
        return vector("rotate", B::rotate(q, p), orient::rotate_sandwich(trace_detail::lift(q), trace_detail::lift(p)),
                      orient::norm(trace_detail::lift(p)), q, p);
      }, q, p);
    return B::rotate(q, p);
  }
  Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) const
    requires HasRotateSandwich<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q, const Vec3<T>& p) {
        return vector("rotate_sandwich", B::rotate_sandwich(q, p),
                      orient::rotate_sandwich(trace_detail::lift(q), trace_detail::lift(p)), orient::norm(trace_detail::lift(p)),
                      q, p);
      }, q, p);
    return B::rotate_sandwich(q, p);
  }
  // The matrix of the rotation q stands for (q normalized in Reference precision).
  Mat3<T> to_matrix(const Quat<T>& q) const
    requires HasToMatrix<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q) {
        return matrix("to_matrix", B::to_matrix(q), orient::matrix_from_quat(orient::normalized(trace_detail::lift(q))), q);
      }, q);
    return B::to_matrix(q);
  }
  // The quaternion of the rotation nearest to m (m is a rounded rotation matrix, not exactly
  // orthogonal; for an exactly orthogonal m this is m's own quaternion).
  Quat<T> from_matrix(const Mat3<T>& m) const
    requires HasFromMatrix<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& m) {
        return rotation("from_matrix", B::from_matrix(m), orient::nearest_rotation_quat(trace_detail::lift(m)), true, m);
      }, m);
    return B::from_matrix(m);
  }
  Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) const
    requires HasMatrixMultiply<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& a, const Mat3<T>& b) {
        return matrix("matrix_multiply", B::matrix_multiply(a, b), trace_detail::lift(a) * trace_detail::lift(b), a, b);
      }, a, b);
    return B::matrix_multiply(a, b);
  }
  Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) const
    requires HasMatrixApply<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& a, const Vec3<T>& v) {
        return vector("matrix_apply", B::matrix_apply(a, v), trace_detail::lift(a) * trace_detail::lift(v),
                      orient::norm(trace_detail::lift(v)), a, v);
      }, a, v);
    return B::matrix_apply(a, v);
  }
  Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) const
    requires HasFromAxisAngle<B>
  {
    if (on(rec_))
      emit(rec_, [](const Vec3<T>& axis, const T& angle) {
        TraceEntry e = rotation("from_axis_angle", B::from_axis_angle(axis, angle),
                                orient::quat_from_axis_angle(orient::normalized(trace_detail::lift(axis)), trace_detail::lift(angle)),
                                true, axis, angle);
        relative_to_angle(e, orient::math::abs(trace_detail::lift(angle)));
        return e;
      }, axis, angle);
    return B::from_axis_angle(axis, angle);
  }
  AxisAngle<T> to_axis_angle(const Quat<T>& q) const
    requires HasToAxisAngle<B>
  {
    if (on(rec_)) emit(rec_, [](const Quat<T>& q) { return axis_angle_entry(q); }, q);
    return B::to_axis_angle(q);
  }
  Quat<T> from_rotation_vector(const Vec3<T>& v) const
    requires HasFromRotationVector<B>
  {
    if (on(rec_))
      emit(rec_, [](const Vec3<T>& v) {
        TraceEntry e = rotation("from_rotation_vector", B::from_rotation_vector(v),
                                orient::quat_from_rotation_vector(trace_detail::lift(v)), true, v);
        relative_to_angle(e, orient::norm(trace_detail::lift(v)));
        return e;
      }, v);
    return B::from_rotation_vector(v);
  }
  // The rotation vector of the rotation q stands for: compared as vectors, relative to |r| (its
  // length is the angle, and a tiny rotation's vector is as well conditioned as a big one's;
  // for the identity, absolute). A vector that differs but is the same rotation (length > π, or
  // the other end of a half turn) is a representation difference.
  Vec3<T> to_rotation_vector(const Quat<T>& q) const
    requires HasToRotationVector<B>
  {
    if (on(rec_))
      emit(rec_, [](const Quat<T>& q) {
        const Vec3<T> r = B::to_rotation_vector(q);
        const Quat<RT> lq = orient::normalized(trace_detail::lift(q));
        TraceEntry e = vector("to_rotation_vector", r, orient::rotation_vector_from_quat(lq), RT(0), q);
        if (e.kind > ErrorKind::lost_precision && e.kind != ErrorKind::not_finite && trace_detail::finite(r)) {
          const RT same = orient::angle_between(orient::quat_from_rotation_vector(trace_detail::lift(r)), lq);
          if (trace_detail::to_double<T>(same) <= wrong_threshold) {
            e.note += std::string(e.note.empty() ? "" : "; ") + "the same rotation (" + std::to_string(trace_detail::to_double<T>(same)) +
                      " rad apart) as another rotation vector (length " + std::to_string(trace_detail::to_double<T>(orient::norm(trace_detail::lift(r)))) + ")";
            e.convention = "rotation_vector.range";
            e.representation = true;
            e.kind = ErrorKind::wrong_branch;
          }
        }
        return e;
      }, q);
    return B::to_rotation_vector(q);
  }
  Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) const
    requires HasRotationBetween<B>
  {
    if (on(rec_)) emit(rec_, [](const Vec3<T>& a, const Vec3<T>& b) { return rotation_between_entry(a, b); }, a, b);
    return B::rotation_between(a, b);
  }
  Mat3<T> nearest_rotation(const Mat3<T>& m) const
    requires HasNearestRotation<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& m) {
        return matrix("nearest_rotation", B::nearest_rotation(m), orient::nearest_rotation(trace_detail::lift(m)), m);
      }, m);
    return B::nearest_rotation(m);
  }
  Mat3<T> orthonormalize(const Mat3<T>& m) const
    requires HasOrthonormalize<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& m) {
        return matrix("orthonormalize", B::orthonormalize(m), orient::orthonormalized(trace_detail::lift(m)), m);
      }, m);
    return B::orthonormalize(m);
  }
  Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) const
    requires HasTransforms<B>
  {
    if (on(rec_))
      emit(rec_, [](const Transform<T>& a, const Vec3<T>& p) {
        const Transform<RT> la = trace_detail::lift(a);
        return vector("transform_apply", B::transform_apply(a, p), orient::apply(la, trace_detail::lift(p)),
                      RT(orient::math::abs(la.scale) * orient::norm(trace_detail::lift(p)) + orient::norm(la.translation)), a, p);
      }, a, p);
    return B::transform_apply(a, p);
  }
  Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) const
    requires HasTransforms<B>
  {
    if (on(rec_))
      emit(rec_, [](const Transform<T>& a, const Transform<T>& b) {
        return transform("transform_compose", B::transform_compose(a, b),
                         orient::compose(trace_detail::lift(a), trace_detail::lift(b)), a, b);
      }, a, b);
    return B::transform_compose(a, b);
  }
  Transform<T> transform_inverse(const Transform<T>& a) const
    requires HasTransforms<B>
  {
    if (on(rec_))
      emit(rec_, [](const Transform<T>& a) {
        return transform("transform_inverse", B::transform_inverse(a), orient::inverse(trace_detail::lift(a)), a);
      }, a);
    return B::transform_inverse(a);
  }

  // Matrix interpolation: the reference is orient's interpolate_matrices (axis–angle) of the
  // rotations nearest to a and b, and orient's elementwise lerp.
  Mat3<T> interpolate_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) const
    requires HasMatrixInterpolation<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& a, const Mat3<T>& b, const T& t) {
        if (!(t >= T(0) && t <= T(1))) return outside_domain("interpolate_matrices");
        return matrix("interpolate_matrices", B::interpolate_matrices(a, b, t),
                      orient::interpolate_matrices(orient::nearest_rotation(trace_detail::lift(a)),
                                                   orient::nearest_rotation(trace_detail::lift(b)), trace_detail::lift(t)),
                      a, b, t);
      }, a, b, t);
    return B::interpolate_matrices(a, b, t);
  }
  Mat3<T> lerp_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) const
    requires HasMatrixLerp<B>
  {
    if (on(rec_))
      emit(rec_, [](const Mat3<T>& a, const Mat3<T>& b, const T& t) {
        if (!(t >= T(0) && t <= T(1))) return outside_domain("lerp_matrices");
        return matrix("lerp_matrices", B::lerp_matrices(a, b, t),
                      orient::lerp_matrices(trace_detail::lift(a), trace_detail::lift(b), trace_detail::lift(t)), a, b, t);
      }, a, b, t);
    return B::lerp_matrices(a, b, t);
  }
  // Keyframe alignment changes signs only: forwarded untraced (its laws compare signs exactly).
  std::size_t align_keyframe_signs(std::vector<Quat<T>>& keys) const
    requires HasKeyframeAlignment<B>
  {
    return B::align_keyframe_signs(keys);
  }

  std::vector<EulerConvention<T>> euler_conventions() const
    requires HasEuler<B>
  {
    std::vector<EulerConvention<T>> cs = B::euler_conventions();
    for (EulerConvention<T>& c : cs) {
      const EulerSequence s = c.sequence;
      const std::string label = "[" + std::string(orient::name(s)) + "]";
      const std::string fns = c.functions;
      if (c.to_quat) {
        auto f = c.to_quat;
        c.to_quat = [rec = rec_, f, s, label, fns](const EulerAngles<T>& a) {
          if (on(rec))
            emit(rec, [f, s, label, fns](const EulerAngles<T>& a) {
              TraceEntry e = rotation("euler.to_quat" + label, f(a), orient::quat_from_euler(s, trace_detail::lift(a)), true, a);
              e.functions = fns;
              const T dl = orient::math::abs(orient::is_tait_bryan(s) ? orient::math::cos(a[1]) : orient::math::sin(a[1]));
              lock_reason(e, trace_detail::to_double<T>(trace_detail::lift(dl)));
              return e;
            }, a);
          return f(a);
        };
      }
      if (c.gimbal_lock) {
        // The flag against the exact distance from lock D of the input (the middle angle of
        // orient's Reference-precision decomposition): orient sets it when D <= 2 eps of T and
        // clears it when D >= 16 eps (the grey zone of euler.gimbal_flag between). Another
        // library's threshold is its own convention ("euler.lock"), unless the flag is set a
        // visible distance (1e-3) from lock, or clear at D = 0 exactly, which no threshold explains.
        auto f = c.gimbal_lock;
        c.gimbal_lock = [rec = rec_, f, s, label, fns](const Quat<T>& q) {
          if (on(rec))
            emit(rec, [f, s, label, fns](const Quat<T>& q) {
              const bool flag = f(q);
              const auto want = orient::euler_from_quat(s, orient::normalized(trace_detail::lift(q)));
              const RT dd = orient::math::abs(orient::is_tait_bryan(s) ? orient::math::cos(want.angles[1])
                                                                       : orient::math::sin(want.angles[1]));
              const double dv = trace_detail::to_double<T>(dd);
              const double d_eps = dv / static_cast<double>(std::numeric_limits<T>::epsilon());
              TraceEntry e = entry("euler.gimbal_lock" + label, trace_detail::inputs_of<T>(q), flag ? "locked" : "not locked",
                                   d_eps <= 2 ? "locked" : (d_eps >= 16 ? "not locked" : "either (grey zone)"));
              e.functions = fns;
              e.measure = "distance from lock D of the input, in eps";
              e.error = dv;
              e.error_eps = d_eps;
              const bool off = (d_eps <= 2 && !flag) || (d_eps >= 16 && flag);
              e.kind = off ? ErrorKind::wrong_branch : ErrorKind::agrees;
              if (off && !((flag && dv >= wrong_threshold) || (!flag && dv == 0))) {
                e.convention = "euler.lock";
                e.representation = true;
                e.note = "the library's lock threshold differs from orient's (2 eps / 16 eps)";
              }
              lock_reason(e, dv);
              return e;
            }, q);
          return f(q);
        };
      }
      if (c.from_quat) {
        auto f = c.from_quat;
        const bool canonical = c.canonical_ranges;
        c.from_quat = [rec = rec_, f, s, label, canonical, fns](const Quat<T>& q) {
          if (on(rec))
            emit(rec, [f, s, label, canonical, fns](const Quat<T>& q) {
              TraceEntry e = euler_angles("euler.from_quat" + label, f(q), s, q, canonical);
              e.functions = fns;
              return e;
            }, q);
          return f(q);
        };
      }
    }
    return cs;
  }

  std::vector<Interpolator<T>> interpolators() const
    requires HasInterpolators<B>
  {
    std::vector<Interpolator<T>> ms = B::interpolators();
    for (Interpolator<T>& m : ms) m = traced_interpolator(std::move(m), rec_);
    return ms;
  }

  /// Interpolation method i alone, traced: what a law's body calls per case (wrapping every
  /// method of a backend for each case would cost as much as the law itself).
  Interpolator<T> interpolator(std::size_t i) const
    requires HasInterpolators<B>
  {
    return traced_interpolator(Interpolator<T>(B::interpolators().at(i)), rec_);
  }

 private:
  static Interpolator<T> traced_interpolator(Interpolator<T> m, Trace* rec) {
    auto f = m.fn;
    auto exact_fn = m.exact;
    const InterpolatorTraits tr = m.traits;
    const std::string label = "interpolate[" + m.name + "]";
    const std::string fns = m.functions;
    m.fn = [rec, f, exact_fn, tr, label, fns](const Quat<T>& p, const Quat<T>& q, const T& t) {
      if (on(rec))
        emit(rec, [f, exact_fn, tr, label, fns](const Quat<T>& p, const Quat<T>& q, const T& t) {
          if (!(t >= T(0) && t <= T(1))) return outside_domain(label);
          const Quat<T> r = f(p, q, t);
          const Quat<RT> lp = trace_detail::lift(p), lq = trace_detail::lift(q);
          const RT lt = trace_detail::lift(t);
          TraceEntry e;
          if (tr.exact_slerp) {
            // Exact slerp of the rotations p and q stand for, along the path the method promises.
            const Quat<RT> want = orient::slerp(orient::normalized(lp), orient::normalized(lq), lt,
                                                tr.shortest_path ? orient::Path::shortest : orient::Path::as_given);
            e = rotation(label, r, want, tr.normalizes, p, q, t);
          } else if (exact_fn) {
            // The method's own formula in Reference precision: its rounding error alone.
            e = rotation(label, r, exact_fn(lp, lq, lt), false, p, q, t);
          } else {
            e = entry(label, trace_detail::inputs_of<T>(p, q, t), exact(r), "");
            e.measure = "none (orient has no twin of this method)";
            e.note = "not checked against a reference";
          }
          e.functions = fns;
          return e;
        }, p, q, t);
      return f(p, q, t);
    };
    return m;
  }

  Trace* rec_ = nullptr;

  static bool on(const Trace* recorder) { return recorder != nullptr && recorder->enabled; }

  /// Record eval(in...) with the inputs' class and a retry closure that re-evaluates it at
  /// perturbed inputs (itself with the same retry, so the search can keep climbing).
  template <class Eval, class... A>
  static TraceEntry make_entry(const Eval& eval, const A&... in) {
    TraceEntry e = eval(in...);
    const InputClassNote cls = classify_inputs(in...);
    if (cls.cls > e.input_class) e.input_class = cls.cls;
    for (const std::string& r : cls.reasons)
      if (e.input_reason.find(r) == std::string::npos) e.input_reason += (e.input_reason.empty() ? "" : "; ") + r;
    e.retry = [eval, in...](std::mt19937_64& g, double scale) {
      return make_entry(eval, input_detail::perturb(g, scale, in)...);
    };
    return e;
  }
  template <class Eval, class... A>
  static void emit(Trace* recorder, const Eval& eval, const A&... in) {
    trace_detail::record(*recorder, make_entry(eval, in...));
  }

  /// A perturbed input outside the function's domain (an interpolation parameter outside
  /// [0, 1]): never better than what the search had.
  static TraceEntry outside_domain(const std::string& cap) {
    TraceEntry e;
    e.capability = cap;
    e.measure = "outside the domain";
    e.kind = ErrorKind::agrees;
    return e;
  }

  /// Near gimbal lock: the lock distance D of the call's angles or rotation, as an input class.
  static void lock_reason(TraceEntry& e, double d) {
    if (!(d < input_detail::near)) return;
    if (e.input_class < InputClass::near_singular) e.input_class = InputClass::near_singular;
    e.input_reason += (e.input_reason.empty() ? "" : "; ") + std::string("within 1e-3 of gimbal lock (D = ") +
                      input_detail::sci(d) + ")";
  }

  /// A rotation by a small angle is as well conditioned, relative to its angle, as a big one:
  /// grade the entry also by its error relative to the angle (a tiny rotation returned as the
  /// identity is 100 % wrong in that measure, and nearly 0 rad wrong in absolute terms).
  static void relative_to_angle(TraceEntry& e, const RT& angle) {
    if (!(angle > 0) || !(angle < 1)) return;
    if (!(e.error == e.error) || e.measure != "rotation angle (rad)") return;
    if (trace_detail::within_subnormal_spacing<T>(RT(e.error))) return;
    const double rel = e.error / trace_detail::to_double<T>(angle);
    const ErrorKind k = trace_detail::kind_of<T>(rel, ErrorKind::lost_precision);
    if (k != ErrorKind::agrees)
      trace_detail::escalate<T>(e, k, "rotation error relative to the angle", rel,
                                "relative to the rotation's angle " + exact(trace_detail::round<T>(angle)));
  }

  static TraceEntry entry(std::string capability, std::string inputs, std::string observed, std::string expected) {
    TraceEntry e;
    e.capability = std::move(capability);
    e.inputs = std::move(inputs);
    e.observed = std::move(observed);
    e.expected = std::move(expected);
    return e;
  }
  template <class... A>
  static TraceEntry quaternion(const std::string& cap, const Quat<T>& r, const Quat<RT>& want, const A&... in) {
    TraceEntry e = entry(cap, trace_detail::inputs_of<T>(in...), exact(r), exact(trace_detail::round<T>(want)));
    trace_detail::grade_quaternion<T>(e, r, want);
    return e;
  }
  template <class... A>
  static TraceEntry rotation(const std::string& cap, const Quat<T>& r, const Quat<RT>& want, bool promises_unit,
                             const A&... in) {
    TraceEntry e = entry(cap, trace_detail::inputs_of<T>(in...), exact(r), exact(trace_detail::round<T>(want)));
    trace_detail::grade_rotation<T>(e, r, want, promises_unit);
    return e;
  }
  template <class... A>
  static TraceEntry vector(const std::string& cap, const Vec3<T>& r, const Vec3<RT>& want, const RT& floor, const A&... in) {
    TraceEntry e = entry(cap, trace_detail::inputs_of<T>(in...), exact(r), exact(trace_detail::round<T>(want)));
    trace_detail::grade_vector<T>(e, r, want, floor);
    return e;
  }
  template <class... A>
  static TraceEntry matrix(const std::string& cap, const Mat3<T>& r, const Mat3<RT>& want, const A&... in) {
    TraceEntry e = entry(cap, trace_detail::inputs_of<T>(in...), exact(r), exact(trace_detail::round<T>(want)));
    trace_detail::grade_matrix<T>(e, r, want);
    return e;
  }
  template <class... A>
  static TraceEntry transform(const std::string& cap, const Transform<T>& r, const Transform<RT>& want, const A&... in) {
    Transform<T> shown;
    shown.rotation = trace_detail::round<T>(want.rotation);
    shown.translation = trace_detail::round<T>(want.translation);
    shown.scale = trace_detail::round<T>(want.scale);
    TraceEntry e = entry(cap, trace_detail::inputs_of<T>(in...), trace_detail::exact_of(r), trace_detail::exact_of(shown));
    // Graded on the rotation (angle) and on the translation and scale (relative to the size of
    // the transform), the worst of the three.
    TraceEntry rot = e, tra = e, sca = e;
    trace_detail::grade_rotation<T>(rot, r.rotation, want.rotation, true);
    trace_detail::grade_vector<T>(tra, r.translation, want.translation,
                                  RT(orient::norm(want.translation) + orient::math::abs(want.scale)));
    const RT ds = orient::math::abs(RT(trace_detail::lift(r.scale) - want.scale));
    trace_detail::grade<T>(sca, trace_detail::finite(r.scale) ? trace_detail::to_double<T>(RT(ds / orient::math::abs(want.scale)))
                                                              : std::numeric_limits<double>::quiet_NaN(),
                           ErrorKind::garbage);
    sca.measure = "relative scale error";
    const TraceEntry* worst = &rot;
    if (tra.kind > worst->kind || (tra.kind == worst->kind && tra.error > worst->error)) worst = &tra;
    if (sca.kind > worst->kind || (sca.kind == worst->kind && sca.error > worst->error)) worst = &sca;
    e.measure = worst->measure;
    e.error = worst->error;
    e.error_eps = worst->error_eps;
    e.kind = worst->kind;
    e.note = worst->note;
    return e;
  }
  // Euler angles are graded on the rotation they stand for (in orient's meaning of the
  // sequence) against q; angles that give the right rotation but differ from orient's
  // canonical decomposition are a different branch, which matters only when the library claims
  // orient's ranges.
  static TraceEntry euler_angles(const std::string& cap, const EulerAngles<T>& r, const EulerSequence& s, const Quat<T>& q,
                           bool canonical) {
    const Quat<RT> lq = orient::normalized(trace_detail::lift(q));
    const orient::EulerDecomposition<RT> want = orient::euler_from_quat(s, lq);
    const EulerAngles<T> shown{{trace_detail::round<T>(want.angles[0]), trace_detail::round<T>(want.angles[1]),
                                trace_detail::round<T>(want.angles[2])}};
    TraceEntry e = entry(cap, trace_detail::inputs_of<T>(q), trace_detail::exact_of(r), trace_detail::exact_of(shown));
    lock_reason(e, trace_detail::to_double<T>(orient::math::abs(orient::is_tait_bryan(s) ? orient::math::cos(want.angles[1])
                                                                                         : orient::math::sin(want.angles[1]))));
    e.measure = "rotation angle of the angles' rotation vs q (rad)";
    if (!(trace_detail::finite(r[0]) && trace_detail::finite(r[1]) && trace_detail::finite(r[2]))) {
      trace_detail::grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::wrong_rotation);
    } else {
      const Quat<RT> got = orient::quat_from_euler(s, trace_detail::lift(r));
      trace_detail::grade<T>(e, trace_detail::to_double<T>(orient::angle_between(got, lq)), ErrorKind::wrong_rotation);
      if (!want.gimbal_lock) {
        double gap = 0;
        for (std::size_t i = 0; i < 3; ++i)
          gap = std::max(gap, std::fabs(trace_detail::to_double<T>(RT(trace_detail::lift(r[i]) - want.angles[i]))));
        if (gap > wrong_threshold)
          e.note += std::string(e.note.empty() ? "" : "; ") + "angles differ from orient's canonical decomposition by up to " +
                    std::to_string(gap) + " rad";
      } else {
        e.note += std::string(e.note.empty() ? "" : "; ") +
                  "orient reports gimbal lock here (the split between the outer angles is arbitrary)";
      }
      // A library that claims orient's ranges: outer angles in (−π, π], the middle one in
      // [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler), π being the nearest T (euler.hpp).
      if (canonical) {
        const T pi = trace_detail::round<T>(orient::pi<RT>());
        const T half_pi = trace_detail::round<T>(RT(orient::pi<RT>() / 2));
        const bool outer_ok = r[0] > -pi && r[0] <= pi && r[2] > -pi && r[2] <= pi;
        const bool middle_ok = orient::is_tait_bryan(s) ? (r[1] >= -half_pi && r[1] <= half_pi) : (r[1] >= T(0) && r[1] <= pi);
        if (!outer_ok || !middle_ok)
          trace_detail::escalate<T>(e, ErrorKind::wrong_branch, "angles outside the claimed ranges", 0,
                                    "angles outside orient's canonical ranges, which the library claims");
        if (e.kind == ErrorKind::wrong_branch) {
          e.representation = true;  // the angles give the right rotation; only their range differs
          e.convention = "euler.ranges[" + std::string(orient::name(s)) + "]";
        }
      }
    }
    return e;
  }
  static TraceEntry axis_angle_entry(const Quat<T>& q) {
    const AxisAngle<T> r = B::to_axis_angle(q);
    const auto want = orient::axis_angle_from_quat(trace_detail::lift(q));
    TraceEntry e = entry("to_axis_angle", trace_detail::inputs_of<T>(q), trace_detail::exact_of(r),
                         "axis " + exact(trace_detail::round<T>(want.axis)) + ", angle " + exact(trace_detail::round<T>(want.angle)));
    const bool ok = trace_detail::finite(r.axis) && trace_detail::finite(r.angle);
    // The rotation (axis, angle) stands for, against q's; a non-unit axis is garbage.
    if (!ok) {
      e.measure = "rotation angle (rad)";
      trace_detail::grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::wrong_rotation);
    } else {
      const Vec3<RT> axis = trace_detail::lift(r.axis);
      const RT axis_norm = orient::norm(axis);
      const Quat<RT> got = orient::quat_from_axis_angle(axis_norm > 0 ? Vec3<RT>(axis / axis_norm) : axis,
                                                        trace_detail::lift(r.angle));
      e.measure = "rotation angle (rad)";
      trace_detail::grade<T>(e, trace_detail::to_double<T>(orient::angle_between(got, orient::normalized(trace_detail::lift(q)))),
                             ErrorKind::wrong_rotation);
      const ErrorKind rotation_kind = e.kind;
      if (axis_norm == 0 && r.angle == T(0) && rotation_kind <= ErrorKind::lost_precision) {
        // The identity as (zero axis, angle 0): the same rotation, with no axis to speak of.
        e.kind = ErrorKind::wrong_branch;
        e.representation = true;
        e.convention = "axis_angle.identity_axis";
        e.measure = "zero axis for the identity";
        e.note = "axis (0, 0, 0) with angle 0: the identity, but not a unit axis";
        return e;
      }
      const double off = std::fabs(trace_detail::to_double<T>(RT(axis_norm - 1)));
      const ErrorKind k = trace_detail::kind_of<T>(off, ErrorKind::garbage);
      if (k != ErrorKind::agrees)
        trace_detail::escalate<T>(e, k, "| |axis| - 1 |", off, "|axis| - 1 = " + exact(static_cast<T>(axis_norm - 1)));
      // The angle itself, relative to orient's (the rotation angle above is absolute, blind to
      // a tiny angle returned as 0) — unless the library's answer is the other branch of the
      // same rotation, (−axis, 2π − angle), which the range check below reports.
      const RT got_angle = trace_detail::lift(r.angle);
      const RT pi = orient::pi<RT>();
      if (want.angle > 0 && got_angle >= 0 && got_angle <= pi && !trace_detail::within_subnormal_spacing<T>(RT(got_angle - want.angle))) {
        const double rel = trace_detail::to_double<T>(RT(orient::math::abs(RT(got_angle - want.angle)) / want.angle));
        const ErrorKind ka = trace_detail::kind_of<T>(rel, ErrorKind::lost_precision);
        if (ka != ErrorKind::agrees)
          trace_detail::escalate<T>(e, ka, "relative angle error", rel,
                                    "angle " + exact(r.angle) + " vs " + exact(trace_detail::round<T>(want.angle)));
      }
      // orient's (and the catalogue's) range for the angle is [0, π] with π the nearest T.
      if (got_angle < 0 || r.angle > trace_detail::round<T>(pi))
        trace_detail::escalate<T>(e, ErrorKind::wrong_branch, "angle outside [0, pi]", 0,
                                  "angle " + exact(r.angle) + " outside [0, pi]");
      if (e.kind == ErrorKind::wrong_branch && rotation_kind <= ErrorKind::lost_precision) {
        e.representation = true;  // the right rotation, with the angle in another range
        e.convention = "axis_angle.angle_range";
      }
    }
    return e;
  }
  static TraceEntry rotation_between_entry(const Vec3<T>& a, const Vec3<T>& b) {
    const Quat<T> r = B::rotation_between(a, b);
    // For antiparallel a, b every half turn about an axis ⊥ a is right: grade by where a goes.
    const Vec3<RT> la = trace_detail::lift(a), lb = trace_detail::lift(b);
    const Quat<RT> want = orient::rotation_between(la, lb);
    TraceEntry e = entry("rotation_between", trace_detail::inputs_of<T>(a, b), exact(r), exact(trace_detail::round<T>(want)));
    if (!trace_detail::finite(r)) {
      e.measure = "angle between rotated a and b (rad)";
      trace_detail::grade<T>(e, std::numeric_limits<double>::quiet_NaN(), ErrorKind::wrong_rotation);
    } else {
      const Quat<RT> got = trace_detail::lift(r);
      const RT n = orient::norm(got);
      e.measure = "angle between rotated a and b (rad)";
      if (n == 0) {
        e.note = "zero quaternion";
        trace_detail::grade<T>(e, 1, ErrorKind::garbage);
        e.kind = ErrorKind::garbage;
      } else {
        const Vec3<RT> moved = orient::rotate_sandwich(got, orient::normalized(la));
        const Vec3<RT> target = orient::normalized(lb);
        // atan2(|u × v|, u · v): the angle between the image of a and b, accurate near 0.
        const RT err = orient::math::atan2(orient::norm(orient::cross(moved, target)), orient::dot(moved, target));
        trace_detail::grade<T>(e, trace_detail::to_double<T>(err), ErrorKind::wrong_rotation);
        const double off = std::fabs(trace_detail::to_double<T>(RT(n - 1)));
        const ErrorKind k = trace_detail::kind_of<T>(off, ErrorKind::garbage);
        if (k != ErrorKind::agrees) trace_detail::escalate<T>(e, k, "| |q| - 1 |", off, "|q| - 1 = " + exact(static_cast<T>(n - 1)));
        // Minimality: the rotation's angle is the angle between a and b (any other rotation
        // taking a to b turns further).
        const RT between = orient::math::atan2(orient::norm(orient::cross(orient::normalized(la), target)),
                                               orient::dot(orient::normalized(la), target));
        const double excess =
            std::fabs(trace_detail::to_double<T>(RT(orient::rotation_angle(orient::normalized(got)) - between)));
        const ErrorKind km = trace_detail::kind_of<T>(excess, ErrorKind::wrong_rotation);
        if (km != ErrorKind::agrees)
          trace_detail::escalate<T>(e, km, "|rotation angle - angle(a, b)| (rad)", excess,
                                    "not the minimal rotation: turns " + std::to_string(excess) + " rad too far");
      }
    }
    return e;
  }
};
#pragma GCC diagnostic pop

/// Whether Traced<B> has every capability B has (capabilities.hpp): a capability added to the
/// list without its traced member would otherwise be silently absent from every conformance run.
template <class B>
constexpr bool traces_every_capability() {
  bool ok = true;
#define ORIENTCHECK_TRACED_HAS(name, Concept, ...) ok = ok && (!Has##Concept<B> || Has##Concept<Traced<B>>);
  ORIENTCHECK_CAPABILITIES(ORIENTCHECK_TRACED_HAS)
#undef ORIENTCHECK_TRACED_HAS
  return ok;
}

}  // namespace orientcheck
