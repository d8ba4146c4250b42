// properties/backends/opencv.hpp — OpenCV 4.6.0 (Debian libopencv-dev, /usr/include/opencv4) as a
// backend of the catalogue: cv::Quat<T> (opencv2/core/quaternion.hpp, header-only, its bodies in
// opencv2/core/quaternion.inl.hpp) and the cv::Matx products of opencv2/core/matx.hpp.
//
// The adapter only converts between OpenCV's types and orient's and calls the function named at
// each member. Paths below are relative to /usr/include; line numbers are those of the Debian
// 4.6.0 headers. Scalar types: float and double — quaternion.hpp:212 `static_assert(
// std::is_floating_point<_Tp>::value, "Quaternion only make sense with type of float or double")`;
// createFromRotMat needs cv::traits::Type<T> (quaternion.inl.hpp:70), defined for float and double.
//
// OpenCV's conventions, and how they are mapped onto orient's (lib/README.md):
//  * storage and argument order: `Quat(_Tp w, _Tp x, _Tp y, _Tp z)` (quaternion.hpp:228) and the
//    members `_Tp w, x, y, z;` (quaternion.hpp:1618): real part first, as orient. The adapter
//    uses only that constructor and the named members.
//  * product: Quat::operator* (quaternion.inl.hpp:202-207) is Vec<T,4> * Vec<T,4>
//    (core/matx.hpp:1510-1516), w = a0b0 − a1b1 − a2b2 − a3b3, x = a0b1 + a1b0 + a2b3 − a3b2, ...:
//    Hamilton, i·j = k ("p * q = [p0 q0 − u·v, p0 v + q0 u + u × v]", quaternion.hpp:1322). So
//    `a * b` applies b first, as orient. Quat::operator*= (quaternion.inl.hpp:223-235) is a
//    second, hand-written copy of the same formula; the adapter's rotate_sandwich uses it.
//  * matrix: toRotMat3x3 (quaternion.inl.hpp:706-723) returns Matx<T,3,3> R with R(0,1) =
//    2(xy − wz), R(1,0) = 2(xy + wz): the active matrix of column vectors ("The points matrix A
//    can be rotated by toRotMat3x3() * A", quaternion.hpp:937). Matx stores row-major (val[r*n+c],
//    operator()(r, c)), as orient's m(r, c): converted element by element through (r, c).
//    With the default QUAT_ASSUME_NOT_UNIT it normalizes first (quaternion.hpp:927-928).
//  * vector rotation: cv::Quat has no quaternion·vector function; the documented way is
//    toRotMat3x3() * v (quaternion.hpp:937), which rotate() wraps (Matx33 * Vec3, matx.hpp).
//  * axis–angle: createFromAngleAxis(angle, axis) (quaternion.hpp:236, ANGLE FIRST) normalizes
//    the axis ("Axis will be normalized in this function", quaternion.hpp:231) and gives
//    (cos θ/2, sin θ/2 · axis/|axis|); getAngle() = 2 acos(w/|q|) (quaternion.inl.hpp:669),
//    documented in [0, 2π] (quaternion.hpp:1022) — declared, orient's is [0, π]; getAxis() =
//    v / (|q| sin(θ/2)) (quaternion.inl.hpp:681), not flipped for w < 0.
//  * rotation vectors: createFromRvec (quaternion.hpp:261; identity for |r| < CV_QUAT_EPS = 1e-6,
//    quaternion.inl.hpp:125-127) and toRotVec() = getAngle()·getAxis() (quaternion.inl.hpp:
//    726-731), of length up to 2π (declared, see declared_conventions()).
//  * angles are radians (cos/sin of half the argument, quaternion.inl.hpp:57-59).
//  * Euler angles: createFromEulerAngles / toEulerAngles with the 24 QuatEnum::EulerAnglesType
//    values, see euler_conventions().
//  * interpolation: lerp, nlerp, slerp (two paths), squad and spline, see interpolators().
//  * errors: normalize() (|q| < 1e-6), inv() (|q|² < 1e-6), log() (|q| < 1e-6), getAngle()
//    (|q| < 1e-6) and createFromAngleAxis (|axis| < 1e-6) throw cv::Exception (CV_Error,
//    quaternion.inl.hpp:55, 374, 458, 480, 667). The adapter does not catch them: a throw is the
//    library's behaviour and the catalogue reports it.
// Capabilities OpenCV lacks: rotation_between (no two-vector rotation), nearest_rotation /
// orthonormalize (no such function on Quat or Matx), transforms (cv::DualQuat and cv::Affine3 have
// no uniform scale decomposition, see api_functions()), matrix interpolation and keyframe sign
// alignment. They are not defined, so their properties are n/a.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/core/quaternion.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/core/version.hpp>

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <orient/interpolate.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace opencv_detail {
/// OpenCV logs a warning for every Euler conversion at gimbal lock ("Gimbal Lock occurs. Euler
/// angles are non-unique, ...", core/quaternion.inl.hpp:1024), and the catalogue converts at and
/// near lock thousands of times by design: 92k lines of stderr per run. The warning changes no
/// result (the angles returned are what the laws judge), so the adapter lowers OpenCV's log level
/// to errors, once, for the process that links it.
inline const bool quiet_log = [] {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
  return true;
}();
}  // namespace opencv_detail

namespace opencv_detail {

template <class T>
cv::Quat<T> to_cv(const Quat<T>& q) {
  return cv::Quat<T>(q.w, q.x, q.y, q.z);  // quaternion.hpp:228 Quat(w, x, y, z)
}
template <class T>
Quat<T> from_cv(const cv::Quat<T>& q) {
  return {q.w, q.x, q.y, q.z};  // quaternion.hpp:1618 `_Tp w, x, y, z;`
}
template <class T>
cv::Vec<T, 3> to_cv(const Vec3<T>& v) {
  return cv::Vec<T, 3>(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_cv(const cv::Vec<T, 3>& v) {
  return {v[0], v[1], v[2]};
}
/// orient's m(r, c) ↔ Matx (r, c): both row-major, no transposition.
template <class T>
cv::Matx<T, 3, 3> to_cv(const Mat3<T>& m) {
  cv::Matx<T, 3, 3> c;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) c(r, k) = m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)];
  return c;
}
template <class T>
Mat3<T> from_cv(const cv::Matx<T, 3, 3>& c) {
  Mat3<T> m;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)] = c(r, k);
  return m;
}

/// One QuatEnum::EulerAnglesType (quaternion.hpp:100-124) and the orient sequence it is.
struct EulerType {
  cv::QuatEnum::EulerAnglesType type;
  const char* cv_name;
  EulerSequence sequence;
};

/// The 24 types. INT_ABC: "R = X(θ1) Y(θ2) Z(θ3)" for INT_XYZ (quaternion.hpp:77), i.e.
/// createFromEulerAngles returns q1*q2*q3 (quaternion.inl.hpp:945) — orient's intrinsic a-b-c with
/// the angles in sequence order. EXT_ABC: "R = Z(θ3) Y(θ2) X(θ1)" for EXT_XYZ (quaternion.hpp:78),
/// q3*q2*q1 (quaternion.inl.hpp:949) — orient's extrinsic a-b-c, angles in sequence order.
/// Established numerically too (opencv_adapter_test: each type matches exactly one of orient's 24
/// sequences with the angles unpermuted).
inline const std::array<EulerType, 24>& euler_types() {
  using E = cv::QuatEnum;
  using orient::Axis;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  static const std::array<EulerType, 24> t{{
      {E::INT_XYZ, "INT_XYZ", EulerSequence::intrinsic(X, Y, Z)},
      {E::INT_XZY, "INT_XZY", EulerSequence::intrinsic(X, Z, Y)},
      {E::INT_YXZ, "INT_YXZ", EulerSequence::intrinsic(Y, X, Z)},
      {E::INT_YZX, "INT_YZX", EulerSequence::intrinsic(Y, Z, X)},
      {E::INT_ZXY, "INT_ZXY", EulerSequence::intrinsic(Z, X, Y)},
      {E::INT_ZYX, "INT_ZYX", EulerSequence::intrinsic(Z, Y, X)},
      {E::INT_XYX, "INT_XYX", EulerSequence::intrinsic(X, Y, X)},
      {E::INT_XZX, "INT_XZX", EulerSequence::intrinsic(X, Z, X)},
      {E::INT_YXY, "INT_YXY", EulerSequence::intrinsic(Y, X, Y)},
      {E::INT_YZY, "INT_YZY", EulerSequence::intrinsic(Y, Z, Y)},
      {E::INT_ZXZ, "INT_ZXZ", EulerSequence::intrinsic(Z, X, Z)},
      {E::INT_ZYZ, "INT_ZYZ", EulerSequence::intrinsic(Z, Y, Z)},
      {E::EXT_XYZ, "EXT_XYZ", EulerSequence::extrinsic(X, Y, Z)},
      {E::EXT_XZY, "EXT_XZY", EulerSequence::extrinsic(X, Z, Y)},
      {E::EXT_YXZ, "EXT_YXZ", EulerSequence::extrinsic(Y, X, Z)},
      {E::EXT_YZX, "EXT_YZX", EulerSequence::extrinsic(Y, Z, X)},
      {E::EXT_ZXY, "EXT_ZXY", EulerSequence::extrinsic(Z, X, Y)},
      {E::EXT_ZYX, "EXT_ZYX", EulerSequence::extrinsic(Z, Y, X)},
      {E::EXT_XYX, "EXT_XYX", EulerSequence::extrinsic(X, Y, X)},
      {E::EXT_XZX, "EXT_XZX", EulerSequence::extrinsic(X, Z, X)},
      {E::EXT_YXY, "EXT_YXY", EulerSequence::extrinsic(Y, X, Y)},
      {E::EXT_YZY, "EXT_YZY", EulerSequence::extrinsic(Y, Z, Y)},
      {E::EXT_ZXZ, "EXT_ZXZ", EulerSequence::extrinsic(Z, X, Z)},
      {E::EXT_ZYZ, "EXT_ZYZ", EulerSequence::extrinsic(Z, Y, Z)},
  }};
  return t;
}

// ---- exact-arithmetic twins of OpenCV's interpolators (for InterpolatorTraits' `exact`) ----
// OpenCV's slerp is not exact slerp: for q0·q1 > 0.995 it returns nlerp (quaternion.inl.hpp:
// 756-760, documented at quaternion.hpp:1115-1116). These are the same case analyses and formulas
// evaluated in reference precision R on unit inputs, built from orient's exact operations; each
// cites the OpenCV lines it transcribes.

/// Quat::slerp(v0, v1, t, ·, directChange) (quaternion.inl.hpp:746-770), unit inputs.
template <class R>
Quat<R> slerp_model(Quat<R> v0, const Quat<R>& v1, const R& t, bool direct_change) {
  R cos_theta = orient::dot(v0, v1);
  if (cos_theta > R(0.995)) {  // inl:756-760: nlerp(v0, v1, t, QUAT_ASSUME_UNIT), which flips for a negative dot
    return orient::nlerp(v0, v1, t, orient::Path::shortest);
  }
  if (direct_change && cos_theta < R(0)) v0 = -v0;  // inl:762-766
  // inl:767-769: sin((1 − t)θ)/sin θ · v0 + sin(tθ)/sin θ · v1, normalized: slerp along v0 → v1.
  return orient::slerp(v0, v1, t, orient::Path::as_given);
}

/// OpenCV's log of a unit quaternion, QUAT_ASSUME_UNIT (quaternion.inl.hpp:366-370):
/// (0, v · acos(w)/|v|), and (0, v) for |v| < CV_QUAT_EPS. Its angle acos(w) is in [0, π] (no
/// flip for w < 0), unlike a canonical rotation vector.
template <class R>
Quat<R> log_model(const Quat<R>& q) {
  const R vn = orient::math::sqrt(R(q.x * q.x + q.y * q.y + q.z * q.z));
  const R k = vn < R(1e-6) ? R(1) : R(orient::math::acos(q.w) / vn);
  return {R(0), R(q.x * k), R(q.y * k), R(q.z * k)};
}
/// OpenCV's exp (quaternion.inl.hpp:347-353), e^w (cos|v|, v sin|v|/|v|) with k = 1 for
/// |v| < 1e-6, for a PURE quaternion (w = 0, so e^w = 1): interPoint applies it to a sum of
/// QUAT_ASSUME_UNIT logs, whose real parts are 0 (inl:369).
template <class R>
Quat<R> exp_pure_model(const Quat<R>& q) {
  const R vn = orient::math::sqrt(R(q.x * q.x + q.y * q.y + q.z * q.z));
  const R k = vn < R(1e-6) ? R(1) : R(orient::math::sin(vn) / vn);
  return {orient::math::cos(vn), R(q.x * k), R(q.y * k), R(q.z * k)};
}
/// Quat::interPoint(q0, q1, q2, QUAT_ASSUME_UNIT) (quaternion.inl.hpp:830-841):
/// q1 · exp(−(log(q1* q0) + log(q1* q2)) / 4).
template <class R>
Quat<R> inter_point_model(const Quat<R>& q0, const Quat<R>& q1, const Quat<R>& q2) {
  const Quat<R> s = log_model(orient::conjugate(q1) * q0) + log_model(orient::conjugate(q1) * q2);
  return q1 * exp_pure_model(R(R(-1) / R(4)) * s);
}
/// Quat::squad(v0, s0, s1, v1, t, QUAT_ASSUME_NOT_UNIT, directChange) (quaternion.inl.hpp:810-827).
template <class R>
Quat<R> squad_model(const Quat<R>& v0, const Quat<R>& s0, const Quat<R>& s1, const Quat<R>& v1, const R& t,
                    bool direct_change) {
  const Quat<R> c0 = slerp_model(orient::normalized(v0), orient::normalized(v1), t, direct_change);
  const Quat<R> c1 = slerp_model(orient::normalized(s0), orient::normalized(s1), t, direct_change);
  return slerp_model(orient::normalized(c0), orient::normalized(c1), R(R(2) * t * (R(1) - t)), direct_change);
}
/// Quat::spline(p, p, q, q, t) (quaternion.inl.hpp:844-867): sign alignment of each key to its
/// predecessor, the two inner controls by interPoint, then squad with directChange = false (the
/// call at inl:866 passes QUAT_ASSUME_NOT_UNIT, i.e. 0, as directChange).
template <class R>
Quat<R> spline_two_keys_model(const Quat<R>& p, const Quat<R>& q_in, const R& t) {
  const Quat<R> q = orient::dot(p, q_in) < R(0) ? Quat<R>(-q_in) : q_in;
  const Quat<R> s1 = inter_point_model(p, p, q);
  const Quat<R> s2 = inter_point_model(p, q, q);
  return squad_model(p, s1, s2, q, t, false);
}

}  // namespace opencv_detail

template <class T>
struct OpenCVBackend {
  using scalar = T;
  using cquat = cv::Quat<T>;
  using cvec3 = cv::Vec<T, 3>;
  using cmat3 = cv::Matx<T, 3, 3>;
  static constexpr std::string_view name = "opencv";
  static std::string version() {
    return std::to_string(CV_VERSION_MAJOR) + "." + std::to_string(CV_VERSION_MINOR) + "." +
           std::to_string(CV_VERSION_REVISION) + std::string(CV_VERSION_STATUS);
  }

  // quaternion.inl.hpp:202-207: Vec4 * Vec4 (matx.hpp:1510), Hamilton.
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return opencv_detail::from_cv<T>(opencv_detail::to_cv(a) * opencv_detail::to_cv(b));
  }
  // quaternion.inl.hpp:329-332: (w, −x, −y, −z).
  static Quat<T> conjugate(const Quat<T>& q) { return opencv_detail::from_cv<T>(opencv_detail::to_cv(q).conjugate()); }
  // quaternion.inl.hpp:471-483 inv(QUAT_ASSUME_NOT_UNIT), the default: conjugate() / dot(q, q);
  // throws for |q|² < CV_QUAT_EPS = 1e-6. (inv(QUAT_ASSUME_UNIT) is conjugate(): api_functions().)
  static Quat<T> inverse(const Quat<T>& q) { return opencv_detail::from_cv<T>(opencv_detail::to_cv(q).inv()); }
  // quaternion.inl.hpp:453-461: q / norm(); throws for norm() < 1e-6.
  static Quat<T> normalize(const Quat<T>& q) { return opencv_detail::from_cv<T>(opencv_detail::to_cv(q).normalize()); }
  // The documented rotation of points, toRotMat3x3() * A (quaternion.hpp:937), for one point.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    const cvec3 r = opencv_detail::to_cv(q).toRotMat3x3() * opencv_detail::to_cv(p);
    return opencv_detail::from_cv<T>(r);
  }
  // q·(0, p)·q⁻¹ with OpenCV's operator*= (quaternion.inl.hpp:223-235, the hand-written product)
  // and inv() (the true inverse): independent of toRotMat3x3.
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const cquat c = opencv_detail::to_cv(q);
    cquat r = c;
    r *= cquat(T(0), p.x, p.y, p.z);
    r *= c.inv();
    return {r.x, r.y, r.z};
  }
  // quaternion.inl.hpp:706-723 toRotMat3x3(QUAT_ASSUME_NOT_UNIT): normalizes, then the active matrix.
  static Mat3<T> to_matrix(const Quat<T>& q) { return opencv_detail::from_cv<T>(opencv_detail::to_cv(q).toRotMat3x3()); }
  // quaternion.inl.hpp:68-114 createFromRotMat(InputArray): four branches on trace and diagonal.
  static Quat<T> from_matrix(const Mat3<T>& m) {
    return opencv_detail::from_cv<T>(cquat::createFromRotMat(opencv_detail::to_cv(m)));
  }
  // matx.hpp Matx * Matx and Matx * Vec (row-major (r, c) products).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    const cmat3 r = opencv_detail::to_cv(a) * opencv_detail::to_cv(b);
    return opencv_detail::from_cv<T>(r);
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    const cvec3 r = opencv_detail::to_cv(a) * opencv_detail::to_cv(v);
    return opencv_detail::from_cv<T>(r);
  }
  // quaternion.inl.hpp:49-65 createFromAngleAxis(angle, axis): angle FIRST; normalizes the axis;
  // throws for |axis| < 1e-6.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return opencv_detail::from_cv<T>(cquat::createFromAngleAxis(angle, opencv_detail::to_cv(axis)));
  }
  // quaternion.inl.hpp:659-682 getAxis(), getAngle() (QUAT_ASSUME_NOT_UNIT): angle in [0, 2π].
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const cquat c = opencv_detail::to_cv(q);
    return {opencv_detail::from_cv<T>(c.getAxis()), c.getAngle()};
  }
  // quaternion.inl.hpp:117-130 createFromRvec(InputArray): identity for |r| < 1e-6.
  static Quat<T> from_rotation_vector(const Vec3<T>& r) {
    return opencv_detail::from_cv<T>(cquat::createFromRvec(opencv_detail::to_cv(r)));
  }
  // quaternion.inl.hpp:726-731 toRotVec() = getAngle() * getAxis().
  static Vec3<T> to_rotation_vector(const Quat<T>& q) {
    return opencv_detail::from_cv<T>(opencv_detail::to_cv(q).toRotVec());
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();

  /// The OpenCV function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "cv::Quat::operator*(Quat)"},
            {"conjugate", "cv::Quat::conjugate()"},
            {"inverse", "cv::Quat::inv() (QUAT_ASSUME_NOT_UNIT)"},
            {"normalize", "cv::Quat::normalize()"},
            {"rotate", "cv::Quat::toRotMat3x3() * Vec3 (the documented point rotation)"},
            {"rotate_sandwich", "cv::Quat::operator*=(Quat), cv::Quat::inv()"},
            {"to_matrix", "cv::Quat::toRotMat3x3() (QUAT_ASSUME_NOT_UNIT)"},
            {"from_matrix", "cv::Quat::createFromRotMat(Matx33)"},
            {"matrix_multiply", "cv::Matx33 operator*(Matx33)"},
            {"matrix_apply", "cv::Matx33 operator*(Vec3)"},
            {"from_axis_angle", "cv::Quat::createFromAngleAxis(angle, axis)"},
            {"to_axis_angle", "cv::Quat::getAxis(), cv::Quat::getAngle()"},
            {"from_rotation_vector", "cv::Quat::createFromRvec(Vec3)"},
            {"to_rotation_vector", "cv::Quat::toRotVec()"}};
  }

  /// The conventions OpenCV documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include).
  /// Considered and not declared, because they agree with orient's: the Euler ranges
  /// ("For θ1 and θ3, the valid range is (−π, π]", quaternion.hpp:89-93: θ2 in [−π/2, π/2]
  /// Tait–Bryan, [0, π] proper) and the lock split ("For intrinsic rotations, we set the third
  /// angle to 0, and for external rotation, we set the first angle to 0", quaternion.hpp:1562: the
  /// extrinsic first angle is the intrinsic third of the reversed sequence, orient's choice);
  /// inv() ("return q^{-1} ... which satisfies q * q^{-1} = 1", quaternion.hpp:564-565: a true
  /// inverse by default; only QUAT_ASSUME_UNIT makes it the conjugate, which the adapter does not use).
  /// Not documented, so not declared (left to the report): getAxis() of the identity (0/0),
  /// the 1e-6 thresholds of createFromRvec and of toEulerAngles' lock test, and the exceptions.
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"axis_angle.angle_range",
             "getAngle() = 2 acos(w/|q|) is in [0, 2pi] (no flip of the axis for w < 0)",
             "opencv4/opencv2/core/quaternion.hpp:1022: @note It always return the value between \\f$[0, 2\\pi]\\f$."},
            {"rotation_vector.range",
             "toRotVec() is getAngle() * getAxis() (quaternion.inl.hpp:726-731) with the angle of getAngle(), "
             "documented in [0, 2pi]: rotation vectors up to 2pi long (the other branch for w < 0)",
             "opencv4/opencv2/core/quaternion.hpp:993-995: Rotation vector rVec is defined as: "
             "\\f[ rVec = [\\theta v_x, \\theta v_y, \\theta v_z]\\f] where \\f$\\theta\\f$ represents rotation "
             "angle, and \\f$\\boldsymbol{v}\\f$ represents the normalized rotation axis."}};
  }

  /// What OpenCV documents for bad input (backend.hpp, DeclaredBadInput): nothing with an outcome
  /// of the contract. Its preconditions are enforced by cv::Exception (CV_Error in
  /// quaternion.inl.hpp), which the headers' doc comments do not mention and which is no
  /// BadInputOutcome; "If this flag is specified without unit quaternion, the program correctness of
  /// the result will not be guaranteed" (quaternion.hpp:49-50) names no outcome either.
  static std::vector<DeclaredBadInput> declared_bad_input() { return {}; }

  static std::vector<ApiFunction> api_functions();
};

// Euler conventions: the 24 QuatEnum::EulerAnglesType values (opencv_detail::euler_types()).
//  * to_quat: Quat::createFromEulerAngles(Vec3(θ1, θ2, θ3), type) (quaternion.inl.hpp:912-951).
//  * from_quat: Quat::toEulerAngles(type) (quaternion.inl.hpp:954-1058; a non-const member, so
//    called on a copy). It works on toRotMat3x3() converted to Matx33d (double, also for float),
//    atan2 for θ1, θ3 and asin (Tait–Bryan) / acos (proper) for θ2: orient's ranges, as
//    documented (quaternion.hpp:89-93), so canonical_ranges = true. At lock (|m − 1| <
//    CV_QUAT_CONVERT_THRESHOLD = 1e-6 on the entry that is ±1 at lock) it sets the third angle
//    (intrinsic) / the first (extrinsic) to 0, as orient; it logs a warning (CV_LOG_WARNING) but
//    returns no flag, so reports_gimbal_lock = false.
template <class T>
std::vector<EulerConvention<T>> OpenCVBackend<T>::euler_conventions() {
  std::vector<EulerConvention<T>> out;
  for (const opencv_detail::EulerType& e : opencv_detail::euler_types()) {
    EulerConvention<T> c;
    c.sequence = e.sequence;
    c.functions = std::string("cv::Quat::createFromEulerAngles(angles, QuatEnum::") + e.cv_name +
                  "), cv::Quat::toEulerAngles(QuatEnum::" + e.cv_name + ")";
    const cv::QuatEnum::EulerAnglesType type = e.type;
    c.to_quat = [type](const EulerAngles<T>& a) {
      return opencv_detail::from_cv<T>(cquat::createFromEulerAngles(cvec3(a[0], a[1], a[2]), type));
    };
    c.from_quat = [type](const Quat<T>& q) {
      cquat c_q = opencv_detail::to_cv(q);
      const cvec3 v = c_q.toEulerAngles(type);
      return EulerAngles<T>{{v[0], v[1], v[2]}};
    };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// Interpolators (quaternion.hpp:1074-1188, bodies quaternion.inl.hpp:740-867). All are called with
// their default QuatAssumeType, QUAT_ASSUME_NOT_UNIT (inputs normalized first).
//  * lerp (inl:740-743): (1 − t) q0 + t q1, no sign flip, not normalized ("it returns a
//    non-unit quaternion", hpp:1084). Exact twin: orient::lerp(as_given).
//  * nlerp (inl:774-788): flips q0 when q1·q0 < 0 ("will always choose the shortest path",
//    hpp:1092), normalized blend. Exact twin: orient::nlerp(shortest).
//  * slerp (inl:746-770), directChange = true (the default; hpp:1114 "the interpolation will
//    choose the nearest path"): flips q0 for a negative dot, the sine formula, normalized; but
//    for q0·q1 > 0.995 it returns nlerp (documented, hpp:1115-1116), so it does not claim exact
//    slerp: exact twin opencv_detail::slerp_model. slerp_as_given: directChange = false.
//  * squad_keys_as_controls: squad(p, p, q, q, t) (inl:810-827). With the keys as their own
//    controls both inner slerps are slerp(p, q, t), and the outer slerp of two equal quaternions
//    (dot 1 > 0.995: nlerp) returns it: this squad reduces to OpenCV's slerp of (p, q, t), the same
//    twin. (squad with other controls is not a function of (p, q, t): api_functions().)
//  * spline_two_keys: spline(p, p, q, q, t) (inl:844-867), the documented use at the ends of a key
//    sequence ("Quatd::spline(v0, v0, v1, v2, t0)", hpp:1178). Its controls come from interPoint,
//    so it is a function of (p, q, t): on the great circle of p and q (every control p·exp(λL) is),
//    symmetric, monotone, but not constant-velocity (in exact arithmetic it is slerp at
//    t/2 + 3t²/2 − t³ where no nlerp branch is taken). Exact twin:
//    opencv_detail::spline_two_keys_model (its sign alignment makes it shortest-path).
// In float only lerp and nlerp exist: Quat<float>::slerp does not compile — its body declares
// `Quatd v0(q0); Quatd v1(q1);` (quaternion.inl.hpp:748-749) and there is no Quat<double>
// constructor from Quat<float> — and squad and spline (`Quatd v0(q0)...`, inl:846) call or repeat it.
// A finding of the library, not an adapter choice; api_functions() lists them for float.
template <class T>
std::vector<Interpolator<T>> OpenCVBackend<T>::interpolators() {
  namespace od = opencv_detail;
  using R = ReferenceFor<T>;
  std::vector<Interpolator<T>> v;
  {
    Interpolator<T> m;
    m.name = "lerp";
    m.functions = "cv::Quat::lerp(q0, q1, t)";
    m.traits.normalizes = false;
    m.traits.shortest_path = false;
    m.traits.linear_blend = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return od::from_cv<T>(cquat::lerp(od::to_cv(p), od::to_cv(q), t));
    };
    m.exact = [](const Quat<R>& p, const Quat<R>& q, const R& t) { return orient::lerp(p, q, t, orient::Path::as_given); };
    v.push_back(std::move(m));
  }
  {
    Interpolator<T> m;
    m.name = "nlerp";
    m.functions = "cv::Quat::nlerp(q0, q1, t)";
    m.traits.linear_blend = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return od::from_cv<T>(cquat::nlerp(od::to_cv(p), od::to_cv(q), t));
    };
    m.exact = [](const Quat<R>& p, const Quat<R>& q, const R& t) { return orient::nlerp(p, q, t, orient::Path::shortest); };
    v.push_back(std::move(m));
  }
  if constexpr (std::is_same_v<T, double>) {
    for (const bool direct : {true, false}) {
      Interpolator<T> m;
      m.name = direct ? "slerp" : "slerp_as_given";
      m.functions = direct ? "cv::Quat::slerp(q0, q1, t) (directChange = true, the default)"
                           : "cv::Quat::slerp(q0, q1, t, QUAT_ASSUME_NOT_UNIT, directChange = false)";
      m.traits.shortest_path = direct;
      m.traits.exact_slerp = false;  // nlerp for q0·q1 > 0.995 (quaternion.hpp:1115-1116)
      m.fn = [direct](const Quat<T>& p, const Quat<T>& q, const T& t) {
        return od::from_cv<T>(cquat::slerp(od::to_cv(p), od::to_cv(q), t, cv::QUAT_ASSUME_NOT_UNIT, direct));
      };
      m.exact = [direct](const Quat<R>& p, const Quat<R>& q, const R& t) {
        return od::slerp_model(orient::normalized(p), orient::normalized(q), t, direct);
      };
      v.push_back(std::move(m));
    }
    {
      Interpolator<T> m;
      m.name = "squad_keys_as_controls";
      m.functions = "cv::Quat::squad(p, p, q, q, t)";
      m.traits.exact_slerp = false;
      m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
        const cquat a = od::to_cv(p), b = od::to_cv(q);
        return od::from_cv<T>(cquat::squad(a, a, b, b, t));
      };
      m.exact = [](const Quat<R>& p, const Quat<R>& q, const R& t) {
        return od::squad_model(p, p, q, q, t, true);
      };
      v.push_back(std::move(m));
    }
    {
      Interpolator<T> m;
      m.name = "spline_two_keys";
      m.functions = "cv::Quat::spline(p, p, q, q, t) (interPoint, squad)";
      m.traits.exact_slerp = false;
      m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
        const cquat a = od::to_cv(p), b = od::to_cv(q);
        return od::from_cv<T>(cquat::spline(a, a, b, b, t));
      };
      m.exact = [](const Quat<R>& p, const Quat<R>& q, const R& t) {
        return od::spline_two_keys_model(orient::normalized(p), orient::normalized(q), t);
      };
      v.push_back(std::move(m));
    }
  }
  return v;
}

/// Every public function of OpenCV 4.6 that takes or returns a rotation (read from
/// opencv2/core/quaternion.hpp, dualquaternion.hpp, affine.hpp, matx.hpp and calib3d.hpp), each
/// wrapped by a capability or listed with the reason it is not.
template <class T>
std::vector<ApiFunction> OpenCVBackend<T>::api_functions() {
  const std::string q = "opencv4/opencv2/core/quaternion.hpp:";
  const std::string dq = "opencv4/opencv2/core/dualquaternion.hpp:";
  const std::string af = "opencv4/opencv2/core/affine.hpp:";
  const std::string c3 = "opencv4/opencv2/calib3d.hpp:";
  constexpr bool dbl = std::is_same_v<T, double>;
  const std::string no_float =
      "does not compile for float: its body declares `Quatd v0(q0)` (quaternion.inl.hpp:748 / 846) and "
      "Quat<double> has no constructor from Quat<float> (a library defect)";
  const std::string rvec_matrix =
      "matrix <-> rotation vector: backend.hpp has no matrix-to/from-rotation-vector capability, and "
      "composing it with createFromRotMat/toRotMat3x3 would be two library paths in one capability; "
      "pinned against orient and cv::Quat in opencv_adapter_test instead";
  const std::string no_scale =
      "rigid transform without orient's uniform scale (the transform laws generate scaled transforms), as KDL::Frame";
  std::vector<ApiFunction> v{
      {"cv::Quat::Quat(w, x, y, z)", q + "228", "",
       "constructor from the four components (w first); used by every conversion of the adapter, pinned in the unit test"},
      {"cv::Quat::Quat(const Vec<T, 4>&)", q + "223", "", "constructor from (w, x, y, z) as a Vec4: same storage as Quat(w, x, y, z)"},
      {"cv::Quat::toVec()", q + "987", "", "the four components as a Vec4 (w first): a copy, no arithmetic"},
      {"cv::Quat::at(index), operator[] (2 overloads)", q + "312", "", "component access (0 = w): no arithmetic"},
      {"cv::Quat::operator*(Quat)", q + "1336", "multiply", ""},
      {"cv::Quat::operator*=(Quat)", q + "1287", "rotate_sandwich", ""},
      {"cv::operator*(Vec<T, 4>, Vec<T, 4>), operator*=(Vec4&, Vec4)", "opencv4/opencv2/core/matx.hpp:1510", "multiply", ""},
      {"cv::operator*(Matx<T, m, l>, Matx<T, l, n>) (Matx33 * Matx33)", "opencv4/opencv2/core/matx.hpp:1336",
       "matrix_multiply", ""},
      {"cv::operator*(Matx<T, m, n>, Vec<T, n>) (Matx33 * Vec3)", "opencv4/opencv2/core/matx.hpp:1342", "matrix_apply", ""},
      {"cv::Quat::operator/(Quat), operator/=(Quat)", q + "1383", "",
       "p * q.inv() (quaternion.inl.hpp:276-279): the composition of multiply and inverse, no code of its own"},
      {"cv::Quat::conjugate()", q + "318", "conjugate", ""},
      {"cv::Quat::inv(QUAT_ASSUME_NOT_UNIT)", q + "578", "inverse", ""},
      {"cv::Quat::inv(QUAT_ASSUME_UNIT), cv::inv(q, QUAT_ASSUME_UNIT)", q + "578", "",
       "returns conjugate() (quaternion.inl.hpp:473-476): the same code as conjugate, which is wrapped"},
      {"cv::inv(const Quat&, QuatAssumeType)", q + "561", "",
       "free-function form of Quat::inv (quaternion.inl.hpp:464-467 calls q.inv(assumeUnit)): same code"},
      {"cv::Quat::normalize()", q + "542", "normalize", ""},
      {"cv::Quat::norm(), dot(Quat)", q + "535", "",
       "scalar functions of quaternions (no rotation out); used inside normalize/inv/slerp, which are wrapped"},
      {"cv::Quat::isNormal(eps), assertNormal(eps)", q + "915", "",
       "unit-norm test / throw; no capability (a predicate on |q| within eps = 1e-6)"},
      {"cv::Quat::toRotMat3x3(QUAT_ASSUME_NOT_UNIT)", q + "956", "to_matrix", ""},
      {"cv::Quat::toRotMat3x3() * Vec3 (documented point rotation)", q + "937", "rotate", ""},
      {"cv::Quat::toRotMat3x3(QUAT_ASSUME_UNIT)", q + "956", "",
       "the same formula without the normalize() call (quaternion.inl.hpp:709-716); the catalogue's to_matrix slot "
       "holds the default flag and its inputs are unit"},
      {"cv::Quat::toRotMat4x4(assumeUnit)", q + "976", "",
       "a 4x4 homogeneous copy of toRotMat3x3 (quaternion.inl.hpp:685-703, same formula): no 4x4 capability"},
      {"cv::Quat::createFromRotMat(InputArray)", q + "241", "from_matrix", ""},
      {"cv::Quat::createFromAngleAxis(angle, axis)", q + "236", "from_axis_angle", ""},
      {"cv::Quat::getAngle(QUAT_ASSUME_NOT_UNIT)", q + "1024", "to_axis_angle", ""},
      {"cv::Quat::getAxis(QUAT_ASSUME_NOT_UNIT)", q + "1051", "to_axis_angle", ""},
      {"cv::Quat::getAngle(QUAT_ASSUME_UNIT), getAxis(QUAT_ASSUME_UNIT)", q + "1024", "",
       "the same formulas with |q| taken as 1 (quaternion.inl.hpp:661-664, 677-680); one to_axis_angle slot, default flag"},
      {"cv::Quat::createFromRvec(InputArray)", q + "261", "from_rotation_vector", ""},
      {"cv::Quat::toRotVec(assumeUnit)", q + "1006", "to_rotation_vector", ""},
      {"cv::Quat::createFromXRot(theta), createFromYRot(theta), createFromZRot(theta)", q + "284-296", "",
       "single-axis rotations; no capability of their own, but createFromEulerAngles is built from them "
       "(quaternion.inl.hpp:940-942), so every euler.to_quat law exercises them; pinned in the unit test"},
      {"cv::Quat::exp(), cv::exp(Quat)", q + "347", "",
       "a second rotation-vector path (exp(0, r/2)); the one from_rotation_vector slot holds createFromRvec. "
       "Used by interPoint, so spline_two_keys exercises it"},
      {"cv::Quat::log(assumeUnit), cv::log(Quat, assumeUnit)", q + "381", "",
       "a second rotation-vector path (2 log(q)); the one to_rotation_vector slot holds toRotVec. "
       "Used by interPoint, so spline_two_keys exercises it (QUAT_ASSUME_UNIT)"},
      {"cv::Quat::power(x, assumeUnit), cv::power(q, x, assumeUnit), sqrt (2 overloads)", q + "424", "",
       "q^x = createFromAngleAxis(x * getAngle(), getAxis()) times |q|^x (quaternion.inl.hpp:387-403): no power "
       "capability; p * (p^-1 q)^t would be slerp composed of three library calls, not a library interpolator"},
      {"cv::Quat::power(Quat, assumeUnit), cv::power(p, q, assumeUnit)", q + "498", "",
       "exp(q * log(p)) (quaternion.inl.hpp:427-430): a quaternion-exponent power, no rotation meaning"},
      {"cv::Quat::crossProduct(Quat), cv::crossProduct(p, q)", q + "529", "",
       "vector-part cross product (a pure quaternion), no rotation meaning"},
      {"cv::Quat sin, cos, tan, sinh, cosh, tanh, asin, acos, atan, asinh, acosh, atanh (member and free, 24)", q + "593-906",
       "", "quaternion analytic functions, no rotation meaning"},
      {"cv::Quat::operator+, -, unary -, +=, -=, *(scalar), /(scalar), *=, /=, operator==, scalar +, - and * (free)",
       q + "1200-1545", "", "linear-space arithmetic on the four components (operator== with tolerance 1e-6); "
                            "used by lerp/nlerp/slerp, which are wrapped"},
      {"cv::Quat::lerp(q0, q1, t)", q + "1086", "interpolate[lerp]", ""},
      {"cv::Quat::nlerp(q0, q1, t, QUAT_ASSUME_NOT_UNIT)", q + "1100", "interpolate[nlerp]", ""},
      {"cv::Quat::nlerp(q0, q1, t, QUAT_ASSUME_UNIT)", q + "1100", "",
       "nlerp without normalizing the inputs first (quaternion.inl.hpp:781-784); the catalogue's keys are unit, "
       "so it is the same blend as the wrapped nlerp"},
      {"cv::Quat::slerp(q0, q1, t, QUAT_ASSUME_UNIT, directChange)", q + "1118", "",
       "slerp without normalizing the inputs first (quaternion.inl.hpp:750-754); same code for unit keys"},
      {"cv::Quat::squad(q0, s0, s1, q1, t) with arbitrary controls", q + "1140", "",
       "a function of four quaternions: not an interpolator of (p, q, t) unless the controls are fixed "
       "(squad_keys_as_controls, spline_two_keys)"},
      {"cv::Quat::interPoint(q0, q1, q2)", q + "1156", "",
       "the squad control point of three keys: no capability; spline_two_keys calls it (s_i of (p, p, q) and (p, q, q))"},
      {"cv::Quat::spline(q0, q1, q2, q3, t) with four distinct keys", q + "1186", "",
       "a C1 curve through a key sequence (needs the neighbours q0, q3): not a (p, q, t) interpolator; "
       "its end-segment form spline(p, p, q, q, t) is"},
      {"cv::Rodrigues(src, dst, jacobian)", c3 + "600", "", rvec_matrix},
      {"cv::Affine3::Affine3(rvec, t), rotation(rvec), rotation(Mat), rvec()", af + "164-252", "", rvec_matrix},
      {"cv::Affine3::Affine3(R, t), rotation(R), rotation(), rotate(R), rotate(rvec), translate, concatenate, "
       "inv, operator*(Affine3), operator*(Affine3, Vec3)",
       af + "153-294", "",
       "a general affine 4x4 (no decomposition into orient's scale, rotation, translation): transform_compose / "
       "transform_inverse would need the adapter to extract scale and rotation itself"},
      {"cv::DualQuat (createFromQuat, createFromAngleAxisTrans, createFromMat, createFromAffine3, createFromPitch, "
       "getRotation, getTranslation, toMat, toAffine3, conjugate, inv, normalize, operator*, power, exp, log)",
       dq + "184-829", "", no_scale},
      {"cv::DualQuat::sclerp, dqblend, gdqblend (2 overloads)", dq + "552-609", "",
       "rigid-motion blending of dual quaternions (screw interpolation / skinning): not a (p, q, t) quaternion "
       "interpolator, and no transform interpolation capability"},
      {"cv::RQDecomp3x3(src, mtxR, mtxQ, Qx, Qy, Qz)", c3 + "766", "",
       "RQ decomposition of a 3x3 matrix, returning rotations and Euler angles in DEGREES: no capability "
       "(a decomposition of a general matrix, not of a rotation)"},
      {"cv::decomposeProjectionMatrix(projMatrix, ..., rotMatrix, ..., eulerAngles)", c3 + "793", "",
       "camera projection-matrix decomposition (needs a 3x4 camera matrix): no capability"},
      {"cv::composeRT(rvec1, tvec1, rvec2, tvec2, rvec3, tvec3, ...)", c3 + "844", "",
       "composition of rigid motions given as rotation vectors (Rodrigues inside): no rotation-vector "
       "composition capability"},
      {"cv::solvePnP, solvePnPRansac, solvePnPGeneric, calibrateCamera, stereoCalibrate, recoverPose (4), "
       "decomposeEssentialMat, decomposeHomographyMat, calibrateHandEye, calibrateRobotWorldHandEye, estimateAffine3D",
       c3 + "963-3245", "",
       "camera geometry estimation that returns rotations (rvecs / matrices) from point data: needs a camera model"},
  };
  for (const opencv_detail::EulerType& e : opencv_detail::euler_types()) {
    const std::string n(orient::name(e.sequence));
    v.push_back({std::string("cv::Quat::createFromEulerAngles(angles, QuatEnum::") + e.cv_name + ")", q + "278",
                 "euler.to_quat[" + n + "]", ""});
    v.push_back({std::string("cv::Quat::toEulerAngles(QuatEnum::") + e.cv_name + ")", q + "1616",
                 "euler.from_quat[" + n + "]", ""});
  }
  if constexpr (dbl) {
    v.push_back({"cv::Quat::slerp(q0, q1, t) (directChange = true)", q + "1118", "interpolate[slerp]", ""});
    v.push_back({"cv::Quat::slerp(q0, q1, t, QUAT_ASSUME_NOT_UNIT, directChange = false)", q + "1118",
                 "interpolate[slerp_as_given]", ""});
    v.push_back({"cv::Quat::squad(p, p, q, q, t)", q + "1140", "interpolate[squad_keys_as_controls]", ""});
    v.push_back({"cv::Quat::spline(p, p, q, q, t)", q + "1186", "interpolate[spline_two_keys]", ""});
  } else {
    v.push_back({"cv::Quat<float>::slerp(q0, q1, t, assumeUnit, directChange)", q + "1118", "", no_float});
    v.push_back({"cv::Quat<float>::squad(q0, s0, s1, q1, t)", q + "1140", "", no_float + " (squad calls slerp)"});
    v.push_back({"cv::Quat<float>::spline(q0, q1, q2, q3, t)", q + "1186", "", no_float});
  }
  return v;
}

}  // namespace orientcheck::backends
