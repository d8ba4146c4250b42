// properties/backends/tf2.hpp — ROS tf2 0.7.6 LinearMath (libtf2-dev, /usr/include/tf2) as a backend.
//
// tf2/LinearMath is ROS's fork of Bullet's LinearMath (2.x era), in namespace tf2, in double only:
// Scalar.h:159 `typedef double tf2Scalar;` (no precision switch). Every function the adapter calls
// is inline in the headers (checked: the adapter test and the catalogue objects have no undefined
// tf2:: symbol), so libtf2.so is not linked. Evidence for every convention is the header cited
// (paths relative to /usr/include/tf2/LinearMath, Debian 0.7.6-1+b2) and, for the Euler functions,
// the numerical identification described at euler_conventions().
//
// Conventions of tf2, and how they are mapped:
//  * Quaternion argument order: Quaternion.h:38 `Quaternion(const tf2Scalar& x, const tf2Scalar& y,
//    const tf2Scalar& z, const tf2Scalar& w)`, real part LAST; storage m_floats = x, y, z, w
//    (QuadWord.h:79 `w() const { return m_floats[3]; }`). The adapter uses only that constructor and
//    the accessors x(), y(), z(), w().
//  * Product: Quaternion.h:364-370 operator*(q1, q2): x = q1.w q2.x + q1.x q2.w + q1.y q2.z − q1.z
//    q2.y, ..., w = q1.w q2.w − q1·q2: Hamilton (ij = k), `a * b` applies b first, as orient.
//  * Inverse: Quaternion.h:259-262 inverse() = (−x, −y, −z, w), the CONJUGATE, documented "Return
//    the inverse of this quaternion" — the inverse of a unit quaternion only. Mapped as `inverse`
//    (so the laws for non-unit q show it); tf2 has no function named conjugate, which is not mapped.
//  * Vector rotation: quatRotate(rotation, v) (Quaternion.h:437-443) = (rotation * v) *
//    rotation.inverse(): a sandwich with tf2's own products, tf2's only quaternion rotation of a
//    vector. Mapped as `rotate`; no independent second path, so `rotate_sandwich` is not mapped.
//  * Matrices: Matrix3x3 stores rows (Matrix3x3.h:35 "each vector is a row of the matrix"), the
//    nine-scalar constructor is "row major formatting" (Matrix3x3.h:53). setRotation(q)
//    (Matrix3x3.h:148-160): row 0 = (1 − 2(y² + z²), 2(xy − wz), 2(xz + wy)), the active rotation of
//    column vectors, divided by |q|². operator*(m, v) (Matrix3x3.h:602) dots the rows with v. So
//    orient's m(r, c) = tf2 m_el[r][c].
//  * Axis-angle: Quaternion(axis, angle) → setRotation (Quaternion.h:63-70) = (cos(θ/2),
//    sin(θ/2)·axis/|axis|); getAngle() = 2 acos(w) ∈ [0, 2π] (Quaternion.h:230); getAxis() = v /
//    sqrt(1 − w²), (1, 0, 0) when 1 − w² < 10 ε (Quaternion.h:249-256). getAngle + getAxis are the
//    consistent pair (getAngleShortestPath would need the axis flipped for w < 0).
//  * Angles are radians (Quaternion.h:43 "(Radians)").
// Not mapped: rotation vectors (no exp/log), nearest rotation and orthonormalization (tf2's
// Matrix3x3 has neither; diagonalize is for symmetric matrices), transforms (tf2::Transform has no
// scale), angle/angleShortestPath (no capability of the contract), the ROS_DEPRECATED aliases
// (Quaternion(yaw, pitch, roll) = setEuler, Quaternion::setEulerZYX = setRPY with the arguments
// reversed, Matrix3x3::setEulerZYX = setEulerYPR, Matrix3x3::getEulerZYX = getEulerYPR: the same
// code as mapped conventions), and tf2::getEulerYPR(q, ...) / tf2::getYaw of <tf2/utils.h>, which
// cannot be compiled as C++20: its include chain (tf2_geometry_msgs, geometry_msgs, std_msgs) uses
// std::allocator<void>::rebind, removed in C++20.
#pragma once

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/LinearMath/Vector3.h>

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "orientcheck/backend.hpp"

#ifndef ORIENTCHECK_TF2_VERSION
#error "ORIENTCHECK_TF2_VERSION is defined by backends/tf2.cmake from tf2's package.xml (tf2 has no version macro)"
#endif

namespace orientcheck::backends {

namespace tf2_detail {

/// orient (w, x, y, z) → tf2::Quaternion(x, y, z, w) (Quaternion.h:38).
inline tf2::Quaternion to_tf2(const Quat<double>& q) { return tf2::Quaternion(q.x, q.y, q.z, q.w); }
/// tf2 → orient, through the accessors (QuadWord.h:73-79).
inline Quat<double> from_tf2(const tf2::Quaternion& q) { return Quat<double>{q.w(), q.x(), q.y(), q.z()}; }
inline tf2::Vector3 to_tf2(const Vec3<double>& v) { return tf2::Vector3(v.x, v.y, v.z); }
inline Vec3<double> from_tf2(const tf2::Vector3& v) { return Vec3<double>{v.x(), v.y(), v.z()}; }
/// orient's row-major m(r, c) → Matrix3x3's "row major formatting" constructor (Matrix3x3.h:53-61).
inline tf2::Matrix3x3 to_tf2(const Mat3<double>& a) {
  const auto& m = a.m;
  return tf2::Matrix3x3(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
}
/// getRow(r) is row r (Matrix3x3.h:91).
inline Mat3<double> from_tf2(const tf2::Matrix3x3& b) {
  Mat3<double> a;
  for (int r = 0; r < 3; ++r) {
    const tf2::Vector3& row = b.getRow(r);
    const auto i = static_cast<std::size_t>(r);
    a.m[i][0] = row.x();
    a.m[i][1] = row.y();
    a.m[i][2] = row.z();
  }
  return a;
}
/// A rotation matrix's quaternion by Matrix3x3::getRotation (Matrix3x3.h:245-277).
inline Quat<double> quat_of(const tf2::Matrix3x3& m) {
  tf2::Quaternion q;
  m.getRotation(q);
  return from_tf2(q);
}

inline EulerConvention<double> convention(EulerSequence s, std::string functions,
                                          std::function<Quat<double>(const EulerAngles<double>&)> to_quat,
                                          std::function<EulerAngles<double>(const Quat<double>&)> from_quat,
                                          bool canonical_ranges) {
  EulerConvention<double> c;
  c.sequence = s;
  c.functions = std::move(functions);
  c.to_quat = std::move(to_quat);
  c.from_quat = std::move(from_quat);
  c.canonical_ranges = canonical_ranges;
  c.reports_gimbal_lock = false;  // no tf2 Euler getter reports lock
  return c;
}

}  // namespace tf2_detail

template <class T>
struct Tf2Backend {
  static_assert(std::is_same_v<T, tf2Scalar>, "tf2 computes in tf2Scalar = double only (Scalar.h:159)");
  using scalar = T;
  static constexpr std::string_view name = "tf2";
  /// tf2 has no version macro or function: the version of the installed package's package.xml
  /// (/usr/share/tf2/package.xml), passed in by backends/tf2.cmake.
  static std::string version() { return ORIENTCHECK_TF2_VERSION; }

  // Quaternion.h:364 operator*(q1, q2): Hamilton (see the header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return tf2_detail::from_tf2(tf2_detail::to_tf2(a) * tf2_detail::to_tf2(b));
  }
  // Quaternion.h:259 inverse(): (−x, −y, −z, w), the conjugate (the inverse of unit q only).
  static Quat<T> inverse(const Quat<T>& q) { return tf2_detail::from_tf2(tf2_detail::to_tf2(q).inverse()); }
  // Quaternion.h:206 normalized(): *this / length() (tf2Assert is compiled out: no zero guard).
  static Quat<T> normalize(const Quat<T>& q) { return tf2_detail::from_tf2(tf2_detail::to_tf2(q).normalized()); }
  // Quaternion.h:437 quatRotate(rotation, v) = (rotation * v) * rotation.inverse().
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return tf2_detail::from_tf2(tf2::quatRotate(tf2_detail::to_tf2(q), tf2_detail::to_tf2(p)));
  }
  // Matrix3x3.h:45 Matrix3x3(q) → setRotation (Matrix3x3.h:148); Matrix3x3.h:245 getRotation.
  static Mat3<T> to_matrix(const Quat<T>& q) { return tf2_detail::from_tf2(tf2::Matrix3x3(tf2_detail::to_tf2(q))); }
  static Quat<T> from_matrix(const Mat3<T>& m) { return tf2_detail::quat_of(tf2_detail::to_tf2(m)); }
  // Matrix3x3.h:615 operator*(m1, m2), Matrix3x3.h:602 operator*(m, v).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return tf2_detail::from_tf2(tf2_detail::to_tf2(a) * tf2_detail::to_tf2(b));
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return tf2_detail::from_tf2(tf2_detail::to_tf2(a) * tf2_detail::to_tf2(v));
  }
  // Quaternion.h:44 Quaternion(axis, angle) → setRotation (Quaternion.h:63).
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return tf2_detail::from_tf2(tf2::Quaternion(tf2_detail::to_tf2(axis), angle));
  }
  // Quaternion.h:230 getAngle() = 2 acos(w) ∈ [0, 2π], Quaternion.h:249 getAxis().
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const tf2::Quaternion t = tf2_detail::to_tf2(q);
    return AxisAngle<T>{tf2_detail::from_tf2(t.getAxis()), t.getAngle()};
  }
  // Quaternion.h:445 shortestArcQuat(v0, v1) requires normalized inputs ("make sure v0,v1 are
  // normalized"); tf2's own shortestArcQuatNormalize2(v0&, v1&) (Quaternion.h:464) normalizes its
  // (copied) arguments with Vector3::normalize() first, so the adapter calls that one.
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    tf2::Vector3 v0 = tf2_detail::to_tf2(a), v1 = tf2_detail::to_tf2(b);
    return tf2_detail::from_tf2(tf2::shortestArcQuatNormalize2(v0, v1));
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The tf2 function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "tf2::operator*(const Quaternion&, const Quaternion&)"},
            {"inverse", "tf2::Quaternion::inverse() (returns the conjugate)"},
            {"normalize", "tf2::Quaternion::normalized()"},
            {"rotate", "tf2::quatRotate(Quaternion, Vector3)"},
            {"to_matrix", "tf2::Matrix3x3(const Quaternion&) (setRotation)"},
            {"from_matrix", "tf2::Matrix3x3::getRotation(Quaternion&)"},
            {"matrix_multiply", "tf2::operator*(const Matrix3x3&, const Matrix3x3&)"},
            {"matrix_apply", "tf2::operator*(const Matrix3x3&, const Vector3&)"},
            {"from_axis_angle", "tf2::Quaternion(const Vector3& axis, const tf2Scalar& angle)"},
            {"to_axis_angle", "tf2::Quaternion::getAngle(), tf2::Quaternion::getAxis()"},
            {"rotation_between",
             "tf2::shortestArcQuatNormalize2(Vector3&, Vector3&) (normalizes, then shortestArcQuat)"}};
  }

  /// The conventions tf2 documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include). Considered and not declared, because
  /// tf2 does not document them or they do not differ from orient's: inverse() being the
  /// conjugate (documented only as "Return the inverse of this quaternion", Quaternion.h:258);
  /// getAxis()'s (1, 0, 0) near the identity ("// Arbitrary", Quaternion.h:253: orient's axis at
  /// the identity too); shortestArcQuat's "just pick any vector that is orthogonal to v0"
  /// (Quaternion.h:455: any half turn about an axis ⟂ v0 is what orient's contract accepts); the
  /// Euler getters (no range or lock handling documented, Matrix3x3.h:290-293, 361-365).
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"axis_angle.angle_range",
             "getAngle() = 2 acos(w) returns the angle in [0, 2pi]: q and -q give t and 2pi - t",
             "tf2/LinearMath/Quaternion.h:229: Return the angle [0, 2Pi] of rotation represented by this quaternion"}};
  }
};

// Euler conventions. Each mapping was established numerically (throwaway program, 50 random angle
// triples in (−1.4, 1.4)³ against all 24 orient sequences × 6 angle permutations, rotation agreement
// to 1e-12; the only matches are the one listed and its equivalent in the other frame with the
// angles reversed), and each getter was checked to invert its setter (20000 uniform rotations:
// to_quat(from_quat(q)) = q to 2.2e-14 rad, from_quat(to_quat(a)) = a to 2.2e-15 away from lock):
//  * Quaternion::setEuler(yaw, pitch, roll) (Quaternion.h:75-90, "yaw around Y, pitch around X, roll
//    around Z"): R = Ry(yaw)·Rx(pitch)·Rz(roll), orient's INTRINSIC y-x-z with (yaw, pitch, roll).
//    tf2 has no getter for it (from_quat empty).
//  * Quaternion::setRPY(roll, pitch, yaw) (Quaternion.h:95, "fixed axis RPY") with
//    Matrix3x3(q).getRPY(roll, pitch, yaw) (Matrix3x3.h:366, = getEulerYPR(yaw, pitch, roll)):
//    R = Rz(yaw)·Ry(pitch)·Rx(roll), orient's EXTRINSIC x-y-z with (roll, pitch, yaw) — the ROS idiom
//    (tf2::Quaternion itself has no getter).
//  * Matrix3x3::setEulerYPR(yaw, pitch, roll) (Matrix3x3.h:182, "applied in ZYX order") and
//    getEulerYPR(yaw, pitch, roll) (Matrix3x3.h:294-359; its comment says "around YXZ", the code is
//    ZYX): INTRINSIC z-y-x with (yaw, pitch, roll). pitch = −asin(m20) ∈ [−π/2, π/2], atan2 outer
//    angles (canonical). At |m20| >= 1 (exactly) the getter sets yaw = 0 and roll = atan2(m21, m22)
//    — two entries that are 0 at lock — instead of the sum angle (Matrix3x3.h:309-330): the laws
//    show the cost; the adapter passes the result on unchanged.
//  * Matrix3x3::setRPY(roll, pitch, yaw) (Matrix3x3.h:205) with getRPY(roll, pitch, yaw,
//    solution_number = 2): the same extrinsic x-y-z, the second solution (pitch π − pitch₁ ∈ [π/2,
//    3π/2], outer angles shifted by π): canonical_ranges = false.
template <class T>
std::vector<EulerConvention<T>> Tf2Backend<T>::euler_conventions() {
  namespace td = tf2_detail;
  using orient::Axis;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  std::vector<EulerConvention<T>> out;
  out.push_back(td::convention(
      EulerSequence::intrinsic(Y, X, Z), "tf2::Quaternion::setEuler(yaw, pitch, roll)",
      [](const EulerAngles<T>& a) {
        tf2::Quaternion q;
        q.setEuler(a[0], a[1], a[2]);
        return td::from_tf2(q);
      },
      {}, true));
  out.push_back(td::convention(
      EulerSequence::extrinsic(X, Y, Z),
      "tf2::Quaternion::setRPY(roll, pitch, yaw), tf2::Matrix3x3(q).getRPY(roll, pitch, yaw)",
      [](const EulerAngles<T>& a) {
        tf2::Quaternion q;
        q.setRPY(a[0], a[1], a[2]);
        return td::from_tf2(q);
      },
      [](const Quat<T>& q) {
        T roll(0), pitch(0), yaw(0);
        tf2::Matrix3x3(td::to_tf2(q)).getRPY(roll, pitch, yaw);
        return EulerAngles<T>{{roll, pitch, yaw}};
      },
      true));
  out.push_back(td::convention(
      EulerSequence::intrinsic(Z, Y, X),
      "tf2::Matrix3x3::setEulerYPR(yaw, pitch, roll) + getRotation, tf2::Matrix3x3(q).getEulerYPR(yaw, pitch, roll)",
      [](const EulerAngles<T>& a) {
        tf2::Matrix3x3 m;
        m.setEulerYPR(a[0], a[1], a[2]);
        return td::quat_of(m);
      },
      [](const Quat<T>& q) {
        T yaw(0), pitch(0), roll(0);
        tf2::Matrix3x3(td::to_tf2(q)).getEulerYPR(yaw, pitch, roll);
        return EulerAngles<T>{{yaw, pitch, roll}};
      },
      true));
  out.push_back(td::convention(
      EulerSequence::extrinsic(X, Y, Z),
      "tf2::Matrix3x3::setRPY(roll, pitch, yaw) + getRotation, tf2::Matrix3x3(q).getRPY(roll, pitch, yaw, "
      "solution_number = 2)",
      [](const EulerAngles<T>& a) {
        tf2::Matrix3x3 m;
        m.setRPY(a[0], a[1], a[2]);
        return td::quat_of(m);
      },
      [](const Quat<T>& q) {
        T roll(0), pitch(0), yaw(0);
        tf2::Matrix3x3(td::to_tf2(q)).getRPY(roll, pitch, yaw, 2);
        return EulerAngles<T>{{roll, pitch, yaw}};
      },
      false));
  return out;
}

// Interpolator: Quaternion::slerp(q, t) (Quaternion.h:316-340; the free tf2::slerp(q1, q2, t),
// Quaternion.h:431, calls it), documented "If t = 0 the result is this, if t=1 the result is q ...
// constant velocity". θ = angleShortestPath(q)/2 = acos(|p·q| / (|p||q|)) (Quaternion.h:220-228);
// for p·q < 0 it blends with −q (shortest_path = true); weights sin((1 − t)θ)/sin θ and
// sin(tθ)/sin θ: exact slerp for unit inputs. When θ == 0 exactly (p·q rounds to ±1) it returns p
// for every t (Quaternion.h:336-339): the laws are left to show what that costs at t = 1.
template <class T>
std::vector<Interpolator<T>> Tf2Backend<T>::interpolators() {
  namespace td = tf2_detail;
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = "tf2::Quaternion::slerp(q, t) (= tf2::slerp(q1, q2, t))";
  m.traits = InterpolatorTraits{};
  m.traits.exact_slerp = true;  // claims slerp; no Reference-precision twin (allowance: rounding only)
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    return td::from_tf2(td::to_tf2(p).slerp(td::to_tf2(q), t));
  };
  return {m};
}

// Every public rotation function of tf2 0.7.6 (LinearMath Quaternion, Matrix3x3, Transform, Vector3;
// utils.h and buffer_core.h as one entry each), read from the installed headers (paths under
// /usr/include): wrapped by a capability, or listed with the reason no law can check it
// (backend.hpp, ApiFunction).
template <class T>
std::vector<ApiFunction> Tf2Backend<T>::api_functions() {
  return {
      {"tf2::Quaternion(x, y, z, w)",
       "tf2/LinearMath/Quaternion.h:38", "",
       "the (x, y, z, w) constructor: the adapter's conversion into tf2, exercised by every capability"},
      {"tf2::Quaternion(const Vector3& axis, const tf2Scalar& angle)",
       "tf2/LinearMath/Quaternion.h:44", "from_axis_angle",
       ""},
      {"tf2::Quaternion::setRotation(axis, angle)",
       "tf2/LinearMath/Quaternion.h:63", "",
       "what Quaternion(axis, angle) calls (Quaternion.h:44-47): the same code as from_axis_angle"},
      {"tf2::Quaternion(yaw, pitch, roll) (ROS_DEPRECATED)",
       "tf2/LinearMath/Quaternion.h:52", "",
       "calls setEuler(yaw, pitch, roll) (Quaternion.h:52-56): the same code as euler.to_quat[intrinsic yxz]"},
      {"tf2::Quaternion::setEuler(yaw, pitch, roll)",
       "tf2/LinearMath/Quaternion.h:75", "euler.to_quat[intrinsic yxz]",
       ""},
      {"tf2::Quaternion::setRPY(roll, pitch, yaw)",
       "tf2/LinearMath/Quaternion.h:95", "euler.to_quat[extrinsic xyz]",
       ""},
      {"tf2::Quaternion::setEulerZYX(yaw, pitch, roll) (ROS_DEPRECATED)",
       "tf2/LinearMath/Quaternion.h:115", "",
       "setRPY(roll, pitch, yaw) (Quaternion.h:115-118): the same code as euler.to_quat[extrinsic xyz]"},
      {"tf2::Quaternion::operator+= / operator-= / operator*=(tf2Scalar) / operator/ / operator/= / operator- (6 operators)",
       "tf2/LinearMath/Quaternion.h:121", "",
       "4-vector arithmetic (sums, scaling, negation), no rotation"},
      {"tf2::Quaternion::operator*=(const Quaternion&)",
       "tf2/LinearMath/Quaternion.h:146", "",
       "the in-place Hamilton product: free operator*(q1, q2) (Quaternion.h:365) is the same formula written out; multiply wraps operator*"},
      {"tf2::Quaternion::dot / tf2::dot(q1, q2) (2 functions)",
       "tf2/LinearMath/Quaternion.h:156", "",
       "the 4-vector dot product; no capability of the contract"},
      {"tf2::Quaternion::length2 / length / tf2::length(q) (3 functions)",
       "tf2/LinearMath/Quaternion.h:162", "",
       "the 4-vector norm; no capability of the contract (normalize covers its use)"},
      {"tf2::Quaternion::normalize",
       "tf2/LinearMath/Quaternion.h:175", "",
       "in-place twin of normalized(), which calls it (Quaternion.h:206-209): the same code as normalize"},
      {"tf2::Quaternion::normalized",
       "tf2/LinearMath/Quaternion.h:206", "normalize",
       ""},
      {"tf2::Quaternion::angle(q) / tf2::angle(q1, q2) (2 functions)",
       "tf2/LinearMath/Quaternion.h:212", "",
       "HALF the 4D angle between two quaternions, acos(p.q / |p||q|) (Quaternion.h:212-218): no capability of the contract (an angle between rotations)"},
      {"tf2::Quaternion::angleShortestPath(q) / tf2::angleShortestPath(q1, q2) (2 functions)",
       "tf2/LinearMath/Quaternion.h:220", "interpolate[slerp]",
       ""},
      {"tf2::Quaternion::getAngle",
       "tf2/LinearMath/Quaternion.h:230", "to_axis_angle",
       ""},
      {"tf2::Quaternion::getAngleShortestPath",
       "tf2/LinearMath/Quaternion.h:237", "",
       "the angle in [0, pi] (2 acos(|w|)) that pairs with the axis flipped for w < 0; getAxis() never flips it, so to_axis_angle wraps the consistent pair getAngle + getAxis (a second to_axis_angle with a flipped axis would be the adapter's arithmetic)"},
      {"tf2::Quaternion::getAxis",
       "tf2/LinearMath/Quaternion.h:249", "to_axis_angle",
       ""},
      {"tf2::Quaternion::inverse",
       "tf2/LinearMath/Quaternion.h:259", "inverse",
       ""},
      {"tf2::inverse(const Quaternion&)",
       "tf2/LinearMath/Quaternion.h:421", "",
       "q.inverse() under a free name (Quaternion.h:421-424): the same code as inverse"},
      {"tf2::Quaternion::farthest / nearest (2 functions)",
       "tf2/LinearMath/Quaternion.h:290", "",
       "qd or -qd by the sign of the dot product (Quaternion.h:290-312): a hemisphere choice, no capability of the contract (align_keyframe_signs takes a sequence)"},
      {"tf2::Quaternion::slerp(q, t)",
       "tf2/LinearMath/Quaternion.h:316", "interpolate[slerp]",
       ""},
      {"tf2::slerp(q1, q2, t)",
       "tf2/LinearMath/Quaternion.h:432", "",
       "q1.slerp(q2, t) (Quaternion.h:432-435): the same code as interpolate[slerp]"},
      {"tf2::Quaternion::getIdentity",
       "tf2/LinearMath/Quaternion.h:342", "",
       "the constant identity: no input to check a law on"},
      {"tf2::Quaternion::getW / QuadWord accessors x(), y(), z(), w()",
       "tf2/LinearMath/Quaternion.h:348", "",
       "component accessors: the adapter's conversion out of tf2"},
      {"tf2::operator*(const Quaternion&, const Quaternion&)",
       "tf2/LinearMath/Quaternion.h:365", "multiply",
       ""},
      {"tf2::operator*(const Quaternion&, const Vector3&)",
       "tf2/LinearMath/Quaternion.h:373", "rotate",
       ""},
      {"tf2::operator*(const Vector3&, const Quaternion&)",
       "tf2/LinearMath/Quaternion.h:382", "",
       "the product (0, w)·q, half of a sandwich in the other order: no capability of the contract (rotate wraps quatRotate)"},
      {"tf2::operator-(const Quaternion&)",
       "tf2/LinearMath/Quaternion.h:356", "",
       "negation, the same rotation: no rotation arithmetic"},
      {"tf2::quatRotate(rotation, v)",
       "tf2/LinearMath/Quaternion.h:438", "rotate",
       ""},
      {"tf2::shortestArcQuat(v0, v1)",
       "tf2/LinearMath/Quaternion.h:446", "rotation_between",
       ""},
      {"tf2::shortestArcQuatNormalize2(v0, v1)",
       "tf2/LinearMath/Quaternion.h:465", "rotation_between",
       ""},
      {"tf2::Matrix3x3(xx, xy, xz, yx, yy, yz, zx, zy, zz)",
       "tf2/LinearMath/Matrix3x3.h:54", "",
       "the row-major constructor: the adapter's conversion into tf2"},
      {"tf2::Matrix3x3(const Quaternion&)",
       "tf2/LinearMath/Matrix3x3.h:45", "to_matrix",
       ""},
      {"tf2::Matrix3x3::setRotation(const Quaternion&)",
       "tf2/LinearMath/Matrix3x3.h:148", "to_matrix",
       ""},
      {"tf2::Matrix3x3::getRotation(Quaternion&)",
       "tf2/LinearMath/Matrix3x3.h:245", "from_matrix",
       ""},
      {"tf2::Matrix3x3::setEulerYPR(yaw, pitch, roll)",
       "tf2/LinearMath/Matrix3x3.h:182", "euler.to_quat[intrinsic zyx]",
       ""},
      {"tf2::Matrix3x3::setRPY(roll, pitch, yaw)",
       "tf2/LinearMath/Matrix3x3.h:205", "euler.to_quat[extrinsic xyz #2]",
       ""},
      {"tf2::Matrix3x3::setEulerZYX(yaw, pitch, roll) (ROS_DEPRECATED)",
       "tf2/LinearMath/Matrix3x3.h:168", "",
       "setEulerYPR(yaw, pitch, roll) (Matrix3x3.h:168-171): the same code as euler.to_quat[intrinsic zyx]"},
      {"tf2::Matrix3x3::getEulerYPR(yaw, pitch, roll, solution_number)",
       "tf2/LinearMath/Matrix3x3.h:294", "euler.from_quat[intrinsic zyx]",
       ""},
      {"tf2::Matrix3x3::getRPY(roll, pitch, yaw, solution_number)",
       "tf2/LinearMath/Matrix3x3.h:366", "euler.from_quat[extrinsic xyz]; euler.from_quat[extrinsic xyz #2]",
       ""},
      {"tf2::Matrix3x3::getEulerZYX(yaw, pitch, roll, solution_number) (ROS_DEPRECATED)",
       "tf2/LinearMath/Matrix3x3.h:284", "",
       "getEulerYPR(yaw, pitch, roll, solution_number) (Matrix3x3.h:284-287): the same code as euler.from_quat[intrinsic zyx] (solution 2: the code of euler.from_quat[extrinsic xyz #2])"},
      {"tf2::Matrix3x3::setValue / setIdentity / getIdentity / getRow / getColumn / operator[] (6 functions)",
       "tf2/LinearMath/Matrix3x3.h:137", "",
       "element access and constants: no rotation arithmetic"},
      {"tf2::Matrix3x3::setFromOpenGLSubMatrix / getOpenGLSubMatrix (2 functions)",
       "tf2/LinearMath/Matrix3x3.h:120", "",
       "column-major array copies: no rotation arithmetic"},
      {"tf2::Matrix3x3::operator*=(const Matrix3x3&)",
       "tf2/LinearMath/Matrix3x3.h:116", "",
       "in-place product by the same row-times-column formula as operator*(m1, m2) (Matrix3x3.h:525-531, 616-622): matrix_multiply wraps operator*"},
      {"tf2::operator*(const Matrix3x3&, const Matrix3x3&)",
       "tf2/LinearMath/Matrix3x3.h:616", "matrix_multiply",
       ""},
      {"tf2::operator*(const Matrix3x3&, const Vector3&)",
       "tf2/LinearMath/Matrix3x3.h:603", "matrix_apply",
       ""},
      {"tf2::operator*(const Vector3&, const Matrix3x3&)",
       "tf2/LinearMath/Matrix3x3.h:610", "",
       "the row vector v times m, i.e. the transpose applied: no capability of the contract"},
      {"tf2::Matrix3x3::transpose / inverse / adjoint / transposeTimes / timesTranspose / tf2MultTransposeLeft (6 functions)",
       "tf2/LinearMath/Matrix3x3.h:388", "",
       "general matrix algebra (a rotation's inverse is its transpose): no capability of the contract inverts or transposes a matrix"},
      {"tf2::Matrix3x3::scaled / determinant / absolute / tdotx / tdoty / tdotz (6 functions)",
       "tf2/LinearMath/Matrix3x3.h:374", "",
       "general matrix helpers: not rotations"},
      {"tf2::Matrix3x3::diagonalize(rot, threshold, maxSteps)",
       "tf2/LinearMath/Matrix3x3.h:418", "",
       "Jacobi eigen-decomposition of a SYMMETRIC matrix, rot the eigenvector rotation: no capability of the contract (nearest_rotation / orthonormalize take any matrix)"},
      {"tf2::Matrix3x3::serialize / deSerialize* (5 functions)",
       "tf2/LinearMath/Matrix3x3.h:663", "",
       "serialization, no arithmetic"},
      {"tf2::Vector3::rotate(wAxis, angle)",
       "tf2/LinearMath/Vector3.h:161", "",
       "rotates the vector about a unit axis by an angle (Vector3.h:478-486, the o + x cos + y sin form): no capability rotates a vector by an axis-angle"},
      {"tf2::Vector3::angle(v) / tf2::tf2Angle(v1, v2) (2 functions)",
       "tf2/LinearMath/Vector3.h:165", "",
       "the angle between two vectors: not a rotation"},
      {"tf2::Transform(const Quaternion&, const Vector3&) / Transform(const Matrix3x3&, const Vector3&) (2 constructors)",
       "tf2/LinearMath/Transform.h:46", "",
       "tf2::Transform is rigid (basis and origin, no scale): the contract's transform laws draw a uniform scale in [2^-4, 2^4), which it cannot hold; no rigid-transform capability exists in backend.hpp"},
      {"tf2::Transform::operator()(const Vector3&) / operator*(const Vector3&) / invXform (3 functions)",
       "tf2/LinearMath/Transform.h:91", "",
       "tf2::Transform is rigid (basis and origin, no scale): the contract's transform laws draw a uniform scale in [2^-4, 2^4), which it cannot hold; no rigid-transform capability exists in backend.hpp"},
      {"tf2::Transform::operator*(const Transform&) / operator*= / mult (3 functions)",
       "tf2/LinearMath/Transform.h:199", "",
       "tf2::Transform is rigid (basis and origin, no scale): the contract's transform laws draw a uniform scale in [2^-4, 2^4), which it cannot hold; no rigid-transform capability exists in backend.hpp"},
      {"tf2::Transform::inverse / inverseTimes (2 functions)",
       "tf2/LinearMath/Transform.h:187", "",
       "tf2::Transform is rigid (basis and origin, no scale): the contract's transform laws draw a uniform scale in [2^-4, 2^4), which it cannot hold; no rigid-transform capability exists in backend.hpp"},
      {"tf2::Transform::operator*(const Quaternion&)",
       "tf2/LinearMath/Transform.h:105", "",
       "getRotation() * q (Transform.h:105-108): from_matrix followed by multiply, no code of its own"},
      {"tf2::Transform::getRotation / setRotation / getBasis / setBasis / getOrigin / setOrigin (6 functions)",
       "tf2/LinearMath/Transform.h:121", "",
       "getRotation is m_basis.getRotation (from_matrix's code) and setRotation m_basis.setRotation (to_matrix's code) (Transform.h:121-168); the others are member access"},
      {"tf2::Transform::setFromOpenGLMatrix / getOpenGLMatrix / setIdentity / getIdentity / serialize (5 functions)",
       "tf2/LinearMath/Transform.h:130", "",
       "array copies and constants: no rotation arithmetic"},
      {"tf2::getEulerYPR(q, yaw, pitch, roll) / tf2::getYaw(q) (tf2/utils.h)",
       "tf2/utils.h:31", "",
       "<tf2/utils.h> cannot be compiled as C++20: its include chain (tf2_geometry_msgs, geometry_msgs, std_msgs) uses std::allocator<void>::rebind, removed in C++20"},
      {"tf2::BufferCore::setTransform / lookupTransform (tf2/buffer_core.h)",
       "tf2/buffer_core.h:112", "",
       "the time-stamped transform tree of libtf2.so (frames, ros::Time, geometry_msgs): needs a populated buffer, no law of a rotation function"}
  };
}

}  // namespace orientcheck::backends
