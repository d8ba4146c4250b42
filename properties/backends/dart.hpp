// properties/backends/dart.hpp — DART 6.12 (Debian libdart-dev 6.12.1, /usr/include/dart) as a
// backend of the catalogue: the rotation functions of dart/math/Geometry.hpp.
//
// DART has no quaternion or matrix type of its own: its rotation functions take and return
// Eigen types (Eigen::Quaterniond, Eigen::Matrix3d, Eigen::Vector3d, Eigen::Isometry3d), and its
// quaternion arithmetic (product, conjugate, inverse, normalize, slerp) and quaternion ↔ matrix
// conversion are Eigen's own, which the Eigen backend (eigen.hpp) already checks. This adapter
// wraps only the functions DART defines (dart::math, in libdart.so). Scalar type: double only
// (every signature is Eigen::...d, Geometry.hpp:46-466). Line numbers below are those of the
// installed 6.12.1 headers, paths relative to /usr/include; the function bodies live in
// libdart.so (Geometry.cpp is not installed) and were established numerically, as said at each.
//
// DART's conventions, mapped onto orient's (lib/README.md):
//   * quaternions are Eigen::Quaterniond, constructed by Quaterniond(w, x, y, z) (real part
//     first, Eigen's Quaternion.h) and read by the named accessors .w() .x() .y() .z(): the
//     storage order (x, y, z, w in Eigen) never matters. Eigen's product is Hamilton's.
//   * matrices are Eigen::Matrix3d, indexed m(row, col); the adapter converts element by element
//     through operator()(r, c), orient's m.m[r][c]: no transposition.
//   * rotation: active, column vectors. rotatePoint(q, p) (Geometry.hpp:59) returns
//     (q·(0, p)·q⁻¹).vec() with Eigen's product and its true inverse (observed: 90° about z maps
//     x to y; 2q rotates as q does). Euler matrices are products of the active RotX/RotY/RotZ
//     ("equivalent to RotX(angle(0)) * RotY(angle(1)) * RotZ(angle(2))", Geometry.hpp:79-80).
//   * angles: radians (Helpers.hpp:58-65 toRadian/toDegree are the only unit helpers).
//   * rotation vectors ("exponential map"): expToQuat(v) (Geometry.hpp:53) returns the unit
//     quaternion of angle |v| about v/|v|; observed: a vector of norm below 1e-10 gives EXACTLY
//     the identity (expToQuat of |v| = 1e-12 is (1, 0, 0, 0)), at 1e-9 the first-order result.
//     quatToExp(q) (Geometry.hpp:56) returns angle·axis of Eigen's AngleAxisd(q): the angle in
//     [0, π] (observed: the rotation vector of a q with w < 0 has norm <= π), orient's branch.
//   * Euler angles: eulerABCToMatrix(angle) is R_A(angle(0))·R_B(angle(1))·R_C(angle(2)), the
//     header's own words for each of the 12 (Geometry.hpp:74-122), i.e. orient's INTRINSIC a-b-c
//     with the angles in sequence order; matrixToEulerABC (7 of them, Geometry.hpp:126-153) returns
//     the angles in the same order. See euler_conventions().
//   * no gimbal-lock flag. matrixToEulerXYZ (and the other Tait–Bryan inverses) take their
//     singular branch when the sine of the middle angle is beyond 1 − 1e-6 and then set the
//     FIRST angle to 0 (orient sets the third to 0). Observed, not documented.
// Capabilities DART lacks (n/a in the report), because DART has no function of its own for them:
// multiply, conjugate, inverse, normalize, rotate_sandwich (Eigen's operators; rotatePoint is
// already a sandwich, wrapped as rotate), to_matrix / from_matrix (Eigen's toRotationMatrix and
// Quaterniond(Matrix3d); DART 6.12 has no quatToMatrix / matrixToQuat), matrix_multiply /
// matrix_apply (Eigen's operator*), from_axis_angle / to_axis_angle (Eigen's AngleAxisd; DART's
// maps take rotation vectors), rotation_between (computeRotation takes ONE vector, see
// api_functions()), nearest_rotation / orthonormalize (none; the SE3 Normalize of
// Geometry.hpp:193-200 is commented out), transforms (Eigen::Isometry3d has no uniform scale),
// interpolation of any kind.
#pragma once

#include <Eigen/Geometry>

#include <dart/config.hpp>
#include <dart/math/Geometry.hpp>

#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace dart_detail {

/// orient (w, x, y, z) → Eigen::Quaterniond(w, x, y, z): real part first in Eigen's constructor.
inline Eigen::Quaterniond to_eigen(const Quat<double>& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline Quat<double> from_eigen(const Eigen::Quaterniond& q) { return Quat<double>{q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Vector3d to_eigen(const Vec3<double>& v) { return Eigen::Vector3d(v.x, v.y, v.z); }
inline Vec3<double> from_eigen(const Eigen::Vector3d& v) { return Vec3<double>{v.x(), v.y(), v.z()}; }
/// Mat3 m(r, c) ↔ Eigen::Matrix3d (r, c): both (row, column).
inline Eigen::Matrix3d to_eigen(const Mat3<double>& m) {
  Eigen::Matrix3d g;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g(r, c) = m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return g;
}
inline Mat3<double> from_eigen(const Eigen::Matrix3d& g) {
  Mat3<double> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = g(r, c);
  return m;
}

using ToMatrix = Eigen::Matrix3d (*)(const Eigen::Vector3d&);
using FromMatrix = Eigen::Vector3d (*)(const Eigen::Matrix3d&);

/// One DART Euler convention: eulerABCToMatrix, and matrixToEulerABC where DART has it. DART's
/// Euler functions are matrix-only and DART has no matrix ↔ quaternion conversion of its own, so
/// the quaternion goes through Eigen's (the types DART's API is written in): Eigen::Quaterniond(
/// Matrix3d) after eulerABCToMatrix, Quaterniond::normalized().toRotationMatrix() before
/// matrixToEulerABC.
inline EulerConvention<double> convention(EulerSequence s, const std::string& abc, ToMatrix to, FromMatrix from) {
  EulerConvention<double> c;
  c.sequence = s;
  c.functions = "dart::math::euler" + abc + "ToMatrix + Eigen::Quaterniond(Matrix3d)";
  c.to_quat = [to](const EulerAngles<double>& a) {
    return from_eigen(Eigen::Quaterniond(to(Eigen::Vector3d(a[0], a[1], a[2]))));
  };
  if (from != nullptr) {
    c.functions += ", Eigen::Quaterniond::normalized().toRotationMatrix + dart::math::matrixToEuler" + abc;
    c.from_quat = [from](const Quat<double>& q) {
      // normalized() first: DART's matrixToEuler* take a rotation matrix, and Eigen's
      // toRotationMatrix() of a non-unit q is not one (the robust laws pass |q| = 1 + d).
      const Eigen::Vector3d v = from(to_eigen(q).normalized().toRotationMatrix());
      return EulerAngles<double>{{v[0], v[1], v[2]}};
    };
  }
  // DART documents no ranges. The matrixToEuler* bodies (observed) use asin for the Tait–Bryan
  // middle angle, acos for XYX's, and atan2 / −atan2 for the outer ones: orient's ranges except
  // −atan2(+0, negative) = −π. Claimed, so that the range law shows any departure.
  c.canonical_ranges = true;
  c.reports_gimbal_lock = false;
  return c;
}

}  // namespace dart_detail

template <class T = double>
struct DartBackend {
  static_assert(std::is_same_v<T, double>, "DART computes in double only (Eigen::...d in every signature)");
  using scalar = T;
  static constexpr std::string_view name = "dart";
  // dart/config.hpp:8-10: DART_MAJOR_VERSION, DART_MINOR_VERSION, DART_PATCH_VERSION.
  static std::string version() {
    return std::to_string(DART_MAJOR_VERSION) + "." + std::to_string(DART_MINOR_VERSION) + "." +
           std::to_string(DART_PATCH_VERSION);
  }

  // rotatePoint(const Quaterniond&, const Vector3d&), Geometry.hpp:59.
  static Vec3<double> rotate(const Quat<double>& q, const Vec3<double>& p) {
    return dart_detail::from_eigen(dart::math::rotatePoint(dart_detail::to_eigen(q), dart_detail::to_eigen(p)));
  }
  // expToQuat(const Vector3d&), Geometry.hpp:53.
  static Quat<double> from_rotation_vector(const Vec3<double>& r) {
    return dart_detail::from_eigen(dart::math::expToQuat(dart_detail::to_eigen(r)));
  }
  // quatToExp(const Quaterniond&), Geometry.hpp:56.
  static Vec3<double> to_rotation_vector(const Quat<double>& q) {
    return dart_detail::from_eigen(dart::math::quatToExp(dart_detail::to_eigen(q)));
  }

  static std::vector<EulerConvention<double>> euler_conventions();

  /// The DART function behind each capability (the Euler conventions carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"rotate", "dart::math::rotatePoint(Quaterniond, Vector3d)"},
            {"from_rotation_vector", "dart::math::expToQuat(Vector3d)"},
            {"to_rotation_vector", "dart::math::quatToExp(Quaterniond)"}};
  }

  /// The conventions DART documents that differ from orient's: none for the functions wrapped.
  /// Considered (paths relative to /usr/include) and not declared: logMap's "When |Log(R)| = pi,
  /// Exp(LogR(R) = Exp(-Log(R)). The implementation returns only the positive one."
  /// (dart/math/Geometry.hpp:186-187): said of logMap(Matrix3d), which the adapter does not wrap
  /// (to_rotation_vector is quatToExp), and it states no branch that differs from orient's;
  /// "singularity : angle[1] = -+ 0.5*PI" and "singularity : angle[1] = 0, PI"
  /// (Geometry.hpp:112, 121), where the singularities are, not how the angles are split there.
  /// The Euler functions document no ranges; the other wrapped functions are documented by an
  /// empty "\brief" (Geometry.hpp:52-58).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }

  /// What DART documents for bad input: nothing. The headers of the wrapped functions say nothing
  /// of zero, NaN or Inf input (Geometry.hpp:52-58, 74-153: empty "\brief"s and the formulas).
  static std::vector<DeclaredBadInput> declared_bad_input() { return {}; }

  static std::vector<ApiFunction> api_functions();
};

// Euler conventions. Each mapping was established numerically: for each of DART's 12
// eulerABCToMatrix functions, 50 random angle triples in [-3, 3]^3 compared entry by entry
// against orient::matrix_from_euler for all 24 orient sequences × 6 angle permutations; exactly
// intrinsic a-b-c with the angles in order matched (to 1e-12; the other match, extrinsic c-b-a
// with the angles reversed, is the same rotation by construction), as each header comment says
// (Geometry.hpp:74-122). Each of the 7 matrixToEulerABC functions (Geometry.hpp:126-153;
// matrixToEulerXZX, YXY, YZY, ZXZ and ZYZ are commented out in the header) inverts its
// eulerABCToMatrix: 1000 random triples round-trip to 7e-15 in the matrix (XYX) and 7e-16 (the
// Tait–Bryan ones).
template <class T>
std::vector<EulerConvention<double>> DartBackend<T>::euler_conventions() {
  using dart_detail::convention;
  using orient::Axis;
  namespace dm = dart::math;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  return {
      convention(EulerSequence::intrinsic(X, Y, X), "XYX", dm::eulerXYXToMatrix, dm::matrixToEulerXYX),
      convention(EulerSequence::intrinsic(X, Y, Z), "XYZ", dm::eulerXYZToMatrix, dm::matrixToEulerXYZ),
      convention(EulerSequence::intrinsic(X, Z, X), "XZX", dm::eulerXZXToMatrix, nullptr),
      convention(EulerSequence::intrinsic(X, Z, Y), "XZY", dm::eulerXZYToMatrix, dm::matrixToEulerXZY),
      convention(EulerSequence::intrinsic(Y, X, Y), "YXY", dm::eulerYXYToMatrix, nullptr),
      convention(EulerSequence::intrinsic(Y, X, Z), "YXZ", dm::eulerYXZToMatrix, dm::matrixToEulerYXZ),
      convention(EulerSequence::intrinsic(Y, Z, X), "YZX", dm::eulerYZXToMatrix, dm::matrixToEulerYZX),
      convention(EulerSequence::intrinsic(Y, Z, Y), "YZY", dm::eulerYZYToMatrix, nullptr),
      convention(EulerSequence::intrinsic(Z, X, Y), "ZXY", dm::eulerZXYToMatrix, dm::matrixToEulerZXY),
      convention(EulerSequence::intrinsic(Z, Y, X), "ZYX", dm::eulerZYXToMatrix, dm::matrixToEulerZYX),
      convention(EulerSequence::intrinsic(Z, X, Z), "ZXZ", dm::eulerZXZToMatrix, nullptr),
      convention(EulerSequence::intrinsic(Z, Y, Z), "ZYZ", dm::eulerZYZToMatrix, nullptr),
  };
}

// Every public DART function that takes or returns a rotation (grep of /usr/include/dart for
// Quaterniond, Matrix3d, Isometry3d, AngleAxis and the Euler names; dart/math holds all but the
// joint converters of dart/dynamics), each wrapped or with the reason no law can check it.
template <class T>
std::vector<ApiFunction> DartBackend<T>::api_functions() {
  const std::string g = "dart/math/Geometry.hpp:";
  const auto to = [](const std::string& abc) { return "euler.to_quat[intrinsic " + abc + "]"; };
  const auto from = [](const std::string& abc) { return "euler.from_quat[intrinsic " + abc + "]"; };
  std::vector<ApiFunction> v = {
      {"dart::math::expToQuat(Vector3d)", g + "53", "from_rotation_vector", ""},
      {"dart::math::quatToExp(Quaterniond)", g + "56", "to_rotation_vector", ""},
      {"dart::math::rotatePoint(Quaterniond, Vector3d)", g + "59", "rotate", ""},
      {"dart::math::rotatePoint(Quaterniond, double x, double y, double z)", g + "63", "",
       "an overload of rotatePoint(q, Vector3d) taking the point as three doubles (its 76 bytes of code build the "
       "vector and call the other overload): the same code as rotate"},
      {"dart::math::quatDeriv(Quaterniond, int el)", g + "67", "",
       "the derivative of the rotation matrix with respect to one quaternion component (a Jacobian, not a "
       "rotation): no capability of the contract"},
      {"dart::math::quatSecondDeriv(Quaterniond, int el1, int el2)", g + "70", "",
       "the second derivative of the rotation matrix with respect to two quaternion components (constant "
       "matrices): no capability of the contract"},
      {"dart::math::eulerXYXToMatrix", g + "76", to("xyx"), ""},
      {"dart::math::eulerXYZToMatrix", g + "80", to("xyz"), ""},
      {"dart::math::eulerXZXToMatrix", g + "84", to("xzx"), ""},
      {"dart::math::eulerXZYToMatrix", g + "88", to("xzy"), ""},
      {"dart::math::eulerYXYToMatrix", g + "92", to("yxy"), ""},
      {"dart::math::eulerYXZToMatrix", g + "96", to("yxz"), ""},
      {"dart::math::eulerYZXToMatrix", g + "100", to("yzx"), ""},
      {"dart::math::eulerYZYToMatrix", g + "104", to("yzy"), ""},
      {"dart::math::eulerZXYToMatrix", g + "108", to("zxy"), ""},
      {"dart::math::eulerZYXToMatrix", g + "113", to("zyx"), ""},
      {"dart::math::eulerZXZToMatrix", g + "117", to("zxz"), ""},
      {"dart::math::eulerZYZToMatrix", g + "122", to("zyz"), ""},
      {"dart::math::matrixToEulerXYX", g + "126", from("xyx"), ""},
      {"dart::math::matrixToEulerXYZ", g + "129", from("xyz"), ""},
      {"dart::math::matrixToEulerXZY", g + "135", from("xzy"), ""},
      {"dart::math::matrixToEulerYXZ", g + "141", from("yxz"), ""},
      {"dart::math::matrixToEulerYZX", g + "144", from("yzx"), ""},
      {"dart::math::matrixToEulerZXY", g + "150", from("zxy"), ""},
      {"dart::math::matrixToEulerZYX", g + "153", from("zyx"), ""},
      {"dart::math::expMap(Vector6d)", g + "163", "",
       "the SE(3) exponential of a twist (w, v) to an Isometry3d: its rotation part is the same Rodrigues "
       "formula as expAngular; the contract has no twist (se(3)) capability"},
      {"dart::math::expAngular(Vector3d)", g + "169", "",
       "a second rotation-vector map (to an Isometry3d, its own Rodrigues code with a 1e-6 series switch): the "
       "contract has one from_rotation_vector slot, taken by expToQuat, which returns a quaternion directly"},
      {"dart::math::expMapRot(Vector3d)", g + "172", "",
       "a third rotation-vector map (to a Matrix3d; the one BallJoint and SO3Space use): the contract has one "
       "from_rotation_vector slot, taken by expToQuat, and no rotation-vector-to-matrix capability"},
      {"dart::math::expMapJac(Vector3d)", g + "175", "",
       "the Jacobian of the exponential map (a 3x3 linear map, not a rotation): no capability of the contract"},
      {"dart::math::expMapJacDot(Vector3d, Vector3d)", g + "178", "",
       "the time derivative of the exponential map's Jacobian: no capability of the contract"},
      {"dart::math::expMapJacDeriv(Vector3d, int)", g + "183", "",
       "the derivative of the exponential map's Jacobian with respect to one coordinate (expMapJacDot with a unit "
       "rate): no capability of the contract"},
      {"dart::math::logMap(Matrix3d)", g + "188", "",
       "matrix to rotation vector: the contract's to_rotation_vector takes a quaternion and is quatToExp; both "
       "return angle * axis of an Eigen::AngleAxisd (no separate DART arithmetic)"},
      {"dart::math::logMap(Isometry3d)", g + "191", "",
       "the SE(3) logarithm of a transform to a twist: no twist capability; its rotation part is the matrix "
       "logarithm"},
      {"dart::math::AdT / getAdTMatrix / AdTJac / AdTJacFixed (4 functions)", g + "209", "",
       "the adjoint action of a rigid transform on twists (and its 6x6 matrix, column by column on a Jacobian): "
       "no twist capability in the contract"},
      {"dart::math::AdR / AdTAngular / AdTLinear / AdRJac / AdRInvJac (5 functions)", g + "258", "",
       "special cases of the adjoint action (rotation only, angular or linear part only, on Jacobians): the "
       "rotation part is Isometry3d::linear() * w, Eigen's matrix product; no twist capability"},
      {"dart::math::AdInvT / AdInvTJac / AdInvTJacFixed / AdInvRLinear (4 functions)", g + "330", "",
       "the adjoint action of the inverse transform (R^T, Eigen's transpose product): no twist capability"},
      {"dart::math::dAdT / dAdInvT / dAdInvR (3 functions)", g + "394", "",
       "the dual adjoint action on wrenches: no wrench capability in the contract"},
      {"dart::math::transformInertia(Isometry3d, Inertia)", g + "425", "",
       "transforms a 6x6 spatial inertia by a rigid transform: no inertia capability in the contract"},
      {"dart::math::computeRotation(Vector3d axis, AxisType)", g + "444", "",
       "a rotation whose column axisType is axis/|axis|, the other columns from a cross product with x (or y): one "
       "vector in, not rotation_between(v1, v2); the contract has no single-vector frame capability (see the "
       "report)"},
      {"dart::math::computeTransform(Vector3d axis, Vector3d translation, AxisType)", g + "450", "",
       "computeRotation with a translation added to an Isometry3d: the same rotation code"},
      {"dart::math::getFrameOriginAxisZ(Vector3d origin, Vector3d axisZ)", g + "457", "",
       "deprecated since DART 6.0 (DART_DEPRECATED(6.0), Geometry.hpp:456): a frame from an origin and a z axis, "
       "a single-vector frame like computeRotation"},
      {"dart::math::verifyRotation(Matrix3d)", g + "462", "",
       "a predicate (no NaN and |det - 1| <= 1e-6), no rotation result: no capability of the contract "
       "(orient's is_rotation is the catalogue's own check)"},
      {"dart::math::verifyTransform(Isometry3d)", g + "466", "",
       "the same predicate on the rotation part of a transform: no capability of the contract"},
      {"dart::math::makeSkewSymmetric / fromSkewSymmetric (2 functions)", g + "46", "",
       "the so(3) hat and vee maps between a vector and a skew-symmetric matrix, not rotations"},
      {"dart::math::toEuclideanPoint<SO3Space> / toManifoldPoint<SO3Space> (2 templates)",
       "dart/math/ConfigurationSpace.hpp:117", "",
       "SO3Space's charts: logMap(Matrix3d) and expMapRot (detail/ConfigurationSpace.hpp:80-125), listed above"},
      {"dart::math::integratePosition<SO3Space>", "dart/math/ConfigurationSpace.hpp:127", "",
       "pos * expMapRot(vel * dt) (detail/ConfigurationSpace.hpp:158-166): Eigen's matrix product after expMapRot"},
      {"dart::math::toRadian / toDegree / operator\"\"_deg / operator\"\"_rad (4 functions)",
       "dart/math/Helpers.hpp:58", "", "angle unit conversions, no rotation"},
      {"dart::dynamics::BallJoint::convertToPositions / convertToRotation / convertToTransform (3 functions)",
       "dart/dynamics/BallJoint.hpp:82", "",
       "joint-coordinate wrappers: convertToPositions returns math::logMap(rotation) (BallJoint.hpp:84), the "
       "others build the matrix / transform of the rotation vector (in libdart.so); the exponential and "
       "logarithm maps listed above, and dart::dynamics is outside dart/math, which this adapter covers"},
      {"dart::dynamics::EulerJoint::convertToPositions / convertToRotation / convertToTransform (6 overloads)",
       "dart/dynamics/EulerJoint.hpp:105", "",
       "joint-coordinate wrappers for AxisOrder XYZ and ZYX only: convertToPositions calls math::matrixToEulerXYZ "
       "/ matrixToEulerZYX (EulerJoint.hpp:110-113), wrapped above as euler.from_quat[intrinsic xyz] / [intrinsic "
       "zyx]; any other order returns a zero vector with a warning"},
      {"dart::dynamics::FreeJoint::convertToPositions / convertToTransform (2 functions)",
       "dart/dynamics/FreeJoint.hpp:86", "",
       "6D joint coordinates (rotation vector and translation) of a transform and back: the rotation part is "
       "the matrix exp/log listed above"},
  };
  return v;
}

}  // namespace orientcheck::backends
