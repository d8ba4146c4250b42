// properties/backends/kdl.hpp — orocos KDL 1.5.1 (liborocos-kdl-dev, /usr/include/kdl) as a
// backend of the catalogue.
//
// KDL has no quaternion type: KDL::Rotation is a 3×3 double matrix, and its "quaternion"
// functions are conversions to and from that matrix. The adapter therefore reaches every
// capability through a Rotation: a quaternion goes in through Rotation::Quaternion(x, y, z, w),
// comes out through Rotation::GetQuaternion(x, y, z, w), and in between only KDL's own functions
// act. Scalar type: double only (Rotation::data is `double data[9]`, frames.hpp:304). Line
// numbers below are those of the Debian 1.5.1-2 headers, /usr/include/kdl/...; the function
// bodies that live in liborocos-kdl.so (frames.cpp is not installed) were established
// numerically, as said at each.
//
// KDL's conventions, mapped onto orient's (lib/README.md):
//   * matrix storage: row-major — frames.inl:488-496 `operator()(int i,int j)` returns
//     `data[i*3+j]`, row i, column j, and the 9-argument constructor (frames.inl:498-505)
//     takes (Xx, Yx, Zx, Xy, ...) into data[0..8], i.e. row by row with the columns being the
//     images of the axes (UnitX() = (data[0], data[3], data[6]), frames.hpp:510). The adapter
//     converts element by element through operator()(r, c) only: no transposition.
//   * rotation: active, column vectors — Rotation::operator*(Vector) (frames.inl:526-532) is
//     the row-times-column product R·v, and RotZ(θ) (frames.inl:615-618) is
//     [[c, −s, 0], [s, c, 0], [0, 0, 1]]: RotZ(π/2)·x = y. (The class comment, frames.hpp:282-297,
//     speaks of "the frame rotated with −angle": the passive reading of the same matrix.)
//   * composition: Rotation*Rotation (frames.hpp:328, in the .so) is the matrix product, so
//     `A * B` applies B first, as orient's Mat3 (checked in the adapter test).
//   * quaternion argument order: Rotation::Quaternion(double x, double y, double z, double w)
//     (frames.hpp:419) and GetQuaternion(double& x, double& y, double& z, double& w)
//     (frames.hpp:423): the REAL PART LAST. The adapter passes (q.x, q.y, q.z, q.w) and reads
//     back into (x, y, z, w) by name. Quaternion(q) equals orient::matrix_from_quat(q) (the
//     Hamilton active matrix, 2(xy − wz) above the diagonal in row 0) to 3e-16 for an
//     asymmetric q, so KDL's quaternions are Hamilton's. "the norm of (x,y,z,w) should be equal
//     to 1" (frames.hpp:418): the catalogue passes unit quaternions wherever it calls these.
//   * GetQuaternion (in the .so; its disassembly uses only double sqrt, so the old
//     `float s = sqrtf(...)` branch of earlier KDL releases is gone) returns w > 0 on its trace
//     branch: it does not preserve the sign of a quaternion, only the rotation.
//   * angles: radians (RotX/RotY/RotZ take cos/sin of the argument, frames.inl:605-618).
//   * axis-angle: Rotation::Rot(rotvec, angle) (frames.hpp:370) normalizes the axis ("It is not
//     necessary to normalize rotvec") — with Vector::Normalize's default eps = KDL::epsilon,
//     which is 1e-6 in this build (utility.h:195 says 1e-7; the exported variable reads 1e-6), so
//     an axis shorter than that becomes (1, 0, 0). GetRotAngle(axis, eps = KDL::epsilon)
//     (frames.hpp:387) returns the angle in [0, π] and fills the axis; identity gives angle 0 and
//     axis (0, 0, 1). Observed: a rotation by less than about 1e-7 rad is reported as angle 0,
//     and one within a few 1e-7 of π as exactly π (its symmetry test uses eps = 1e-6 on the
//     off-diagonal differences).
//   * rotation vectors: the free function KDL::Rot(const Vector& axis_a_b) (frames.inl:1107-1126)
//     builds the matrix of the rotation vector (Rodrigues; rotvec.Normalize(1E-10), so a vector
//     shorter than 1e-10 gives the identity), and Rotation::GetRot() (frames.hpp:377) returns
//     axis·angle from GetRotAngle.
//   * Euler angles: see euler_conventions() below (three conventions, established numerically).
//   * interpolation: RotationalInterpolation_SingleAxis (rotational_interpolation_sa.hpp:63)
//     interpolates two Rotations about the single axis of R_start⁻¹·R_end, parametrized by the
//     ANGLE θ ∈ [0, Angle()] (rotational_interpolation.hpp:70-82: "Returns the rotation matrix at
//     angle theta"). It is a matrix interpolation, so it is mapped as interpolate_matrices (the
//     catalogue's matrix_laws), with θ = t·Angle(); and, since the catalogue's interpolation
//     laws are stated on quaternions, also as the interpolator "single_axis" (quaternions in
//     through Rotation::Quaternion, out through GetQuaternion; see interpolators()).
// Capabilities KDL lacks: the quaternion product, conjugate, inverse, normalize and a
// quaternion slerp (KDL has no quaternion arithmetic), the q·p·q⁻¹ sandwich (no quaternion
// product to build it from; KDL's only interpolation is the single-axis one above),
// rotation_between, nearest_rotation / orthonormalize, and
// transforms: KDL::Frame is a rigid transform without orient's uniform scale, which the
// transform laws generate, so it cannot stand for orient::Transform. They are not defined, so
// their properties are n/a.
#pragma once

#include <kdl/config.h>
#include <kdl/frames.hpp>
#include <kdl/rotational_interpolation_sa.hpp>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace kdl_detail {

/// orient (w, x, y, z) → KDL::Rotation::Quaternion(x, y, z, w): real part LAST (frames.hpp:419).
inline KDL::Rotation to_kdl(const Quat<double>& q) { return KDL::Rotation::Quaternion(q.x, q.y, q.z, q.w); }
/// KDL::Rotation → orient (w, x, y, z) by GetQuaternion(x, y, z, w) (frames.hpp:423), by name.
inline Quat<double> quat_of(const KDL::Rotation& r) {
  double x = 0, y = 0, z = 0, w = 0;
  r.GetQuaternion(x, y, z, w);
  return Quat<double>{w, x, y, z};
}
inline KDL::Vector to_kdl(const Vec3<double>& v) { return KDL::Vector(v.x, v.y, v.z); }
inline Vec3<double> from_kdl(const KDL::Vector& v) { return Vec3<double>{v.x(), v.y(), v.z()}; }
/// Mat3 m(r, c) ↔ Rotation (r, c): both are (row, column), frames.inl:488-496.
inline KDL::Rotation to_kdl(const Mat3<double>& m) {
  KDL::Rotation r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return r;
}
inline Mat3<double> from_kdl(const KDL::Rotation& r) {
  Mat3<double> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = r(i, j);
  return m;
}

}  // namespace kdl_detail

struct KdlBackend {
  using scalar = double;
  static constexpr std::string_view name = "kdl";
  // kdl/config.h: KDL_VERSION_MAJOR/MINOR/PATCH (KDL has no run-time version function).
  static std::string version() {
    return std::to_string(KDL_VERSION_MAJOR) + "." + std::to_string(KDL_VERSION_MINOR) + "." +
           std::to_string(KDL_VERSION_PATCH);
  }

  // Rotation::Quaternion(x, y, z, w) (frames.hpp:419) * Vector (frames.inl:526): KDL's own path
  // from a quaternion to a rotated vector (through its matrix).
  static Vec3<double> rotate(const Quat<double>& q, const Vec3<double>& p) {
    return kdl_detail::from_kdl(kdl_detail::to_kdl(q) * kdl_detail::to_kdl(p));
  }
  // Rotation::Quaternion(x, y, z, w), frames.hpp:419.
  static Mat3<double> to_matrix(const Quat<double>& q) { return kdl_detail::from_kdl(kdl_detail::to_kdl(q)); }
  // Rotation::GetQuaternion(x, y, z, w), frames.hpp:423.
  static Quat<double> from_matrix(const Mat3<double>& m) { return kdl_detail::quat_of(kdl_detail::to_kdl(m)); }
  // operator*(const Rotation&, const Rotation&), frames.hpp:328.
  static Mat3<double> matrix_multiply(const Mat3<double>& a, const Mat3<double>& b) {
    return kdl_detail::from_kdl(kdl_detail::to_kdl(a) * kdl_detail::to_kdl(b));
  }
  // Rotation::operator*(const Vector&), frames.inl:526-532.
  static Vec3<double> matrix_apply(const Mat3<double>& a, const Vec3<double>& v) {
    return kdl_detail::from_kdl(kdl_detail::to_kdl(a) * kdl_detail::to_kdl(v));
  }
  // Rotation::Rot(axis, angle) (frames.hpp:370, normalizes the axis), then GetQuaternion.
  static Quat<double> from_axis_angle(const Vec3<double>& axis, const double& angle) {
    return kdl_detail::quat_of(KDL::Rotation::Rot(kdl_detail::to_kdl(axis), angle));
  }
  // Rotation::Quaternion(x, y, z, w), then GetRotAngle(axis) with its default eps (frames.hpp:387):
  // angle in [0, π].
  static AxisAngle<double> to_axis_angle(const Quat<double>& q) {
    KDL::Vector axis;
    const double angle = kdl_detail::to_kdl(q).GetRotAngle(axis);
    return AxisAngle<double>{kdl_detail::from_kdl(axis), angle};
  }
  // KDL::Rot(const Vector&) (frames.inl:1107), then GetQuaternion.
  static Quat<double> from_rotation_vector(const Vec3<double>& r) {
    return kdl_detail::quat_of(KDL::Rot(kdl_detail::to_kdl(r)));
  }
  // Rotation::Quaternion(x, y, z, w), then Rotation::GetRot() (frames.hpp:377).
  static Vec3<double> to_rotation_vector(const Quat<double>& q) {
    return kdl_detail::from_kdl(kdl_detail::to_kdl(q).GetRot());
  }
  // RotationalInterpolation_SingleAxis (rotational_interpolation_sa.hpp:63): SetStartEnd(a, b),
  // then Pos(θ) at the ANGLE θ = t·Angle() (KDL's parameter is the angle turned, not a fraction).
  static Mat3<double> interpolate_matrices(const Mat3<double>& a, const Mat3<double>& b, const double& t) {
    KDL::RotationalInterpolation_SingleAxis sa;
    sa.SetStartEnd(kdl_detail::to_kdl(a), kdl_detail::to_kdl(b));
    return kdl_detail::from_kdl(sa.Pos(t * sa.Angle()));
  }

  static std::vector<EulerConvention<double>> euler_conventions();
  static std::vector<Interpolator<double>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The KDL function behind each capability (Euler conventions carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"rotate", "KDL::Rotation::Quaternion(x, y, z, w), KDL::Rotation::operator*(Vector)"},
            {"to_matrix", "KDL::Rotation::Quaternion(x, y, z, w)"},
            {"from_matrix", "KDL::Rotation::GetQuaternion(x, y, z, w)"},
            {"matrix_multiply", "KDL::operator*(Rotation, Rotation)"},
            {"matrix_apply", "KDL::Rotation::operator*(Vector)"},
            {"from_axis_angle", "KDL::Rotation::Rot(axis, angle), KDL::Rotation::GetQuaternion"},
            {"to_axis_angle", "KDL::Rotation::Quaternion, KDL::Rotation::GetRotAngle(axis)"},
            {"from_rotation_vector", "KDL::Rot(Vector), KDL::Rotation::GetQuaternion"},
            {"to_rotation_vector", "KDL::Rotation::Quaternion, KDL::Rotation::GetRot()"},
            {"interpolate_matrices",
             "KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle())"}};
  }

  /// The conventions KDL documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include). The two Euler ranges are those for
  /// which canonical_ranges is not claimed (euler_conventions()). Considered and not declared,
  /// because they do not differ from orient's: GetRotAngle's angle "between [0..PI]"
  /// (frames.hpp:385); GetEulerZYZ's "(-PI <  alpha  <= PI)", "(0   <= beta  <= PI)"
  /// (frames.hpp:406-408, orient's ranges, canonical_ranges claimed); the lock choices "gamma is
  /// chosen to be zero" (frames.hpp:410), "The solution where roll==0" (frames.hpp:447), "The
  /// solution where gamma==0" (frames.hpp:483), each the first angle applied set to 0, as orient
  /// does. Documented but without a key of backend.hpp: at angle PI, "positive Z-component of the
  /// axis is chosen" (frames.hpp:383-384; orient makes the first nonzero component positive).
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"axis_angle.identity_axis",
             "GetRotAngle gives the identity (angle 0) the axis +z or -z, where orient gives (1, 0, 0)",
             "kdl/frames.hpp:381-382: in the case of angle == 0 : rot axis is undefined and chosen to be +/- Z-axis"},
            {"euler.ranges[extrinsic xyz]",
             "GetRPY returns roll (and yaw, the next line) in the closed [-pi, pi]: -pi is allowed",
             "kdl/frames.hpp:438: -PI <= roll <= PI"},
            {"euler.ranges[intrinsic zyx]",
             "GetEulerZYX returns alfa (and gamma, the next line) in the closed [-pi, pi]: -pi is allowed",
             "kdl/frames.hpp:479: -PI <= alfa <= PI"}};
  }

  /// What KDL documents for bad input (backend.hpp, DeclaredBadInput), with its header line
  /// (relative to /usr/include). Considered and not declared: GetQuaternion's "\post the norm of
  /// (x,y,z,w) is 1" (frames.hpp:422: a unit result is the identity or another finite value, not
  /// one outcome, and it is no statement about a zero or non-finite matrix); Quaternion(x, y, z, w)'s
  /// "the norm of (x,y,z,w) should be equal to 1" (frames.hpp:418, a precondition); GetRotAngle's
  /// +/- Z axis "in the case of angle == 0" (frames.hpp:381-382, said of the identity rotation, not
  /// of a zero quaternion); Vector::Normalize's (1, 0, 0) below eps (frames.hpp:234, a function the
  /// adapter does not call itself).
  static std::vector<DeclaredBadInput> declared_bad_input() {
    // from_axis_angle is Rotation::Rot(axis, angle), then GetQuaternion: a zero axis is the
    // documented identity matrix, whose quaternion is the identity. Measured: KDL 1.5.1 does not
    // keep it (Rot(0, 0.75) is RotX(0.75), Vector::Normalize's (1, 0, 0)); the declaration stays so
    // that its law reports the broken promise.
    return {{"from_axis_angle", BadInput::zero_vector, BadInputOutcome::identity,
             "kdl/frames.hpp:367-368: returns identity rotation matrix in the case that the norm of rotvec is to "
             "small to be used."}};
  }
};

// Interpolators. KDL::RotationalInterpolation_SingleAxis (rotational_interpolation_sa.hpp:56-79,
// the only RotationalInterpolation in KDL 1.5) through the quaternion conversions:
// f(p, q, t) = GetQuaternion(sa.Pos(t·sa.Angle())) after sa.SetStartEnd(Quaternion(p),
// Quaternion(q)). Pos(θ) turns the start by θ about the single axis of R_start⁻¹·R_end, Angle()
// being that rotation's angle (GetRotAngle, in [0, π]); so in exact arithmetic it is exact slerp of
// the ROTATIONS: the short arc whatever the signs of p and q (matrices have no sign: −q gives the
// same result as q), constant angular velocity, symmetric, p at t = 0 and q at t = 1. Traits:
//  * normalizes: GetQuaternion's "\post the norm of (x,y,z,w) is 1" (frames.hpp:422);
//  * shortest_path, exact_slerp, symmetric, endpoints: as just said;
//  * monotone = false: the law measures the 4D angle from the quaternion p, but the output is
//    GetQuaternion's representative of the rotation (w > 0 on its trace branch), not the one
//    continuous with p: for p with w < 0, f(p, q, 0) = −p, 4D angle π, and the 4D angle then
//    DEcreases. As rotations the method is monotone, and constant_angular_velocity (angle_between,
//    sign-blind) holds it to that more strictly.
// KDL's documentation warns: "it is not recommended to try to interpolate a 180 degrees rotation"
// (rotational_interpolation_sa.hpp:56-60). Observed consequences of GetRotAngle's thresholds
// (see the header comment), not worked around: within about 3e-7 of π the angle is snapped to π
// and the axis chosen with a positive z component, so SetStartEnd(I, RotZ(−(π − 1e-7))) then
// Pos(Angle()/2) is RotZ(+π/2), not RotZ(−π/2 + 5e-8) — the long way round; and below about
// 1e-7 rad the angle is 0, so the method stays at p for the whole of t.
inline std::vector<Interpolator<double>> KdlBackend::interpolators() {
  Interpolator<double> m;
  m.name = "single_axis";
  m.functions =
      "KDL::Rotation::Quaternion, KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle()), "
      "KDL::Rotation::GetQuaternion";
  m.traits = InterpolatorTraits{};
  m.traits.exact_slerp = true;
  m.traits.monotone = false;
  m.fn = [](const Quat<double>& p, const Quat<double>& q, const double& t) {
    KDL::RotationalInterpolation_SingleAxis sa;
    sa.SetStartEnd(kdl_detail::to_kdl(p), kdl_detail::to_kdl(q));
    return kdl_detail::quat_of(sa.Pos(t * sa.Angle()));
  };
  return {m};
}

// Euler conventions. Each mapping was established numerically: for each of KDL's three
// constructors, 50 random angle triples in [-3, 3]^3 compared (matrix entries and
// orient::angle_between of GetQuaternion) against orient::matrix_from_euler /
// quat_from_euler for all 24 orient sequences × 6 angle permutations; exactly these matched (to
// 6e-16), and they agree with the header documentation:
//  * Rotation::RPY(roll, pitch, yaw) (frames.hpp:435): "first rotate around X with roll, then
//    around the old Y with pitch, then around old Z with yaw" = orient's EXTRINSIC x-y-z with
//    angles (roll, pitch, yaw) in that order (R = Rz(yaw)·Ry(pitch)·Rx(roll)); GetRPY (frames.hpp:455)
//    inverts it (1000 random triples round-trip to 2.2e-16).
//  * Rotation::EulerZYX(Alfa, Beta, Gamma) (frames.hpp:469, inline: RPY(Gamma, Beta, Alfa)) =
//    orient's INTRINSIC z-y-x with angles (Alfa, Beta, Gamma) (R = Rz(Alfa)·Ry(Beta)·Rx(Gamma));
//    GetEulerZYX (frames.hpp:493, inline: GetRPY(Gamma, Beta, Alfa)) inverts it. It is the same
//    rotation as RPY with the angle list reversed, but a separate KDL entry point, so it is
//    listed as its own convention.
//  * Rotation::EulerZYZ(Alfa, Beta, Gamma) (frames.hpp:398) = orient's INTRINSIC z-y-z with angles
//    (Alfa, Beta, Gamma); GetEulerZYZ (frames.hpp:415) inverts it.
// (Each also matched the extrinsic reading of the reversed sequence with the angles reversed,
// which is the same rotation by construction; the intrinsic/extrinsic choice above is the one
// KDL's documentation states.)
// Ranges: GetRPY/GetEulerZYX document "-PI <= roll <= PI", "-PI/2 <= pitch <= PI/2", "-PI <= yaw
// <= PI" (frames.hpp:437-440, 478-481): closed intervals, −π allowed (atan2 of a −0 gives it:
// the matrix of Rz(π) with a −0 in data[3] yields yaw = −π), so canonical_ranges is NOT claimed.
// GetEulerZYZ documents "(-PI < alpha <= PI), (0 <= beta <= PI), (-PI < gamma <= PI)"
// (frames.hpp:405-408), exactly orient's ranges: claimed (canonical_ranges = true), so the
// catalogue holds KDL to its documentation.
// Gimbal lock: KDL returns no flag (reports_gimbal_lock = false). At lock it sets the third
// intrinsic angle to zero, as orient does (GetRPY: "The solution where roll==0 is chosen",
// frames.hpp:447; GetEulerZYX: gamma == 0, frames.hpp:483; GetEulerZYZ: "gamma is chosen to be
// zero", frames.hpp:410). Its thresholds (in the .so, observed): GetRPY takes the lock branch
// when |pitch| > π/2 − 1e-12 (pitch = π/2 − 1e-13 is decomposed with roll = 0 and reproduces
// the rotation only to 3e-14); GetEulerZYZ when |R(2,2)| > 1 − 1e-12, i.e. beta below
// sqrt(2e-12) ≈ 1.4e-6, and it then returns beta = 0 EXACTLY: EulerZYZ(0.3, 1e-6, 0.5) comes back
// as (0.8, 0, 0), a rotation 1e-6 rad away (a library defect the catalogue should show).
inline std::vector<EulerConvention<double>> KdlBackend::euler_conventions() {
  using orient::Axis;
  using kdl_detail::quat_of;
  using kdl_detail::to_kdl;
  std::vector<EulerConvention<double>> out;
  {
    EulerConvention<double> c;
    c.sequence = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
    c.functions = "KDL::Rotation::RPY(roll, pitch, yaw), KDL::Rotation::GetRPY(roll, pitch, yaw)";
    c.to_quat = [](const EulerAngles<double>& e) { return quat_of(KDL::Rotation::RPY(e[0], e[1], e[2])); };
    c.from_quat = [](const Quat<double>& q) {
      double roll = 0, pitch = 0, yaw = 0;
      to_kdl(q).GetRPY(roll, pitch, yaw);
      return EulerAngles<double>{{roll, pitch, yaw}};
    };
    c.canonical_ranges = false;  // frames.hpp:437-440: closed [-PI, PI]
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  {
    EulerConvention<double> c;
    c.sequence = EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x);
    c.functions = "KDL::Rotation::EulerZYX(Alfa, Beta, Gamma), KDL::Rotation::GetEulerZYX(Alfa, Beta, Gamma)";
    c.to_quat = [](const EulerAngles<double>& e) { return quat_of(KDL::Rotation::EulerZYX(e[0], e[1], e[2])); };
    c.from_quat = [](const Quat<double>& q) {
      double alfa = 0, beta = 0, gamma = 0;
      to_kdl(q).GetEulerZYX(alfa, beta, gamma);
      return EulerAngles<double>{{alfa, beta, gamma}};
    };
    c.canonical_ranges = false;  // frames.hpp:478-481: closed [-PI, PI]
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  {
    EulerConvention<double> c;
    c.sequence = EulerSequence::intrinsic(Axis::z, Axis::y, Axis::z);
    c.functions = "KDL::Rotation::EulerZYZ(Alfa, Beta, Gamma), KDL::Rotation::GetEulerZYZ(alpha, beta, gamma)";
    c.to_quat = [](const EulerAngles<double>& e) { return quat_of(KDL::Rotation::EulerZYZ(e[0], e[1], e[2])); };
    c.from_quat = [](const Quat<double>& q) {
      double alpha = 0, beta = 0, gamma = 0;
      to_kdl(q).GetEulerZYZ(alpha, beta, gamma);
      return EulerAngles<double>{{alpha, beta, gamma}};
    };
    c.canonical_ranges = true;  // frames.hpp:405-408: orient's ranges
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// Every public KDL function that takes or returns a rotation (backend.hpp, ApiFunction), read from the
// installed headers (paths under /usr/include: kdl/frames.hpp, frames.inl, rotational_interpolation_sa.hpp,
// framevel.hpp, frameacc.hpp). KDL has no quaternion type, so the quaternion capabilities it lacks
// (product, conjugate, inverse, normalize, quaternion slerp) have no entry of their own; the matrix
// functions that resemble them say why they are not those capabilities.
inline std::vector<ApiFunction> KdlBackend::api_functions() {
  const std::string f = "kdl/frames.hpp:";
  const std::string no_quat =
      "of a rotation MATRIX: the contract's quaternion capability takes any nonzero quaternion (the laws draw "
      "non-unit ones), which KDL cannot take in (Rotation::Quaternion requires a unit one, frames.hpp:418), and "
      "KDL has no quaternion arithmetic";
  const std::string no_scale =
      "KDL::Frame is a rigid transform without orient's uniform scale, which the transform laws generate "
      "(transform laws n/a)";
  return {
      {"KDL::Rotation::Rotation(double Xx, double Yx, double Zx, double Xy, ...) (nine scalars)", f + "309", "",
       "the element constructor (row by row): storage; the adapter converts through operator()(i, j)"},
      {"KDL::Rotation::Rotation(const Vector& x, const Vector& y, const Vector& z)", f + "312", "",
       "builds the matrix from its columns: storage, no computation"},
      {"KDL::Rotation::operator*(const Vector& v)", f + "320", "matrix_apply", ""},
      {"KDL::operator*(const Rotation& lhs, const Rotation& rhs)", f + "328", "matrix_multiply", ""},
      {"KDL::Rotation::SetInverse()", f + "331", "", "in-place transpose; the Inverse() entry says why not mapped"},
      {"KDL::Rotation::Inverse()", f + "334", "", "the transpose, i.e. the inverse " + no_quat},
      {"KDL::Rotation::Inverse(const Vector& v)", f + "337", "",
       "R^T v, the inverse rotation applied to a vector (\"The same as R.Inverse()*v\", frames.hpp:336): no "
       "capability applies an inverse"},
      {"KDL::Rotation::Inverse(const Wrench& arg), Inverse(const Twist& arg)", f + "340", "",
       "R^T applied to both 3-vectors of a wrench or twist: the code of Inverse(const Vector&), twice"},
      {"KDL::Rotation::Identity()", f + "346", "", "a constant"},
      {"KDL::Rotation::RotX(double angle)", f + "351", "",
       "the rotation about x only (frames.inl:605-609): a special case of Rot(axis, angle), no capability of its "
       "own"},
      {"KDL::Rotation::RotY(double angle)", f + "353", "", "the rotation about y only: as RotX"},
      {"KDL::Rotation::RotZ(double angle)", f + "355", "", "the rotation about z only: as RotX"},
      {"KDL::Rotation::DoRotX(double angle), DoRotY, DoRotZ", f + "358", "",
       "*this = *this * RotX(angle) in place (frames.hpp:356-357): RotX and matrix_multiply's product, fused"},
      {"KDL::Rotation::Rot(const Vector& rotvec, double angle)", f + "370", "from_axis_angle", ""},
      {"KDL::Rotation::Rot2(const Vector& rotvec, double angle)", f + "373", "",
       "the unit-axis form of Rot (\"rotvec should be normalized\", frames.hpp:372): a second function for "
       "from_axis_angle, whose primary is Rot (\"It is not necessary to normalize rotvec\", frames.hpp:366)"},
      {"KDL::Rotation::GetRot()", f + "377", "to_rotation_vector", ""},
      {"KDL::Rotation::GetRotAngle(Vector& axis, double eps)", f + "387", "to_axis_angle", ""},
      {"KDL::Rotation::EulerZYZ(double Alfa, double Beta, double Gamma)", f + "398", "euler.to_quat[intrinsic zyz]",
       ""},
      {"KDL::Rotation::GetEulerZYZ(double& alpha, double& beta, double& gamma)", f + "415",
       "euler.from_quat[intrinsic zyz]", ""},
      {"KDL::Rotation::Quaternion(double x, double y, double z, double w)", f + "419", "to_matrix", ""},
      {"KDL::Rotation::GetQuaternion(double& x, double& y, double& z, double& w)", f + "423", "from_matrix", ""},
      {"KDL::Rotation::RPY(double roll, double pitch, double yaw)", f + "435", "euler.to_quat[extrinsic xyz]", ""},
      {"KDL::Rotation::GetRPY(double& roll, double& pitch, double& yaw)", f + "455", "euler.from_quat[extrinsic xyz]",
       ""},
      {"KDL::Rotation::EulerZYX(double Alfa, double Beta, double Gamma)", f + "469", "euler.to_quat[intrinsic zyx]",
       ""},
      {"KDL::Rotation::GetEulerZYX(double& Alfa, double& Beta, double& Gamma)", f + "493",
       "euler.from_quat[intrinsic zyx]", ""},
      {"KDL::Rotation::operator*(const Twist& arg), operator*(const Wrench& arg)", f + "501", "",
       "R applied to both 3-vectors of a twist or wrench: the code of operator*(const Vector&), twice"},
      {"KDL::Rotation::UnitX(), UnitY(), UnitZ() (and the setters UnitX(const Vector&), ...)", f + "510", "",
       "read or write one column of the matrix: storage, no computation"},
      {"KDL::operator==(const Rotation& a, const Rotation& b), operator!=", f + "550", "",
       "the literal (exact) comparison (\"The literal equality operator==()\", frames.hpp:549): no capability"},
      {"KDL::Equal(const Rotation& a, const Rotation& b, double eps)", f + "557", "",
       "componentwise comparison with a tolerance: no capability"},
      {"KDL::Frame::Frame(const Rotation& R, const Vector& V), Frame(const Rotation& R)", f + "577", "", no_scale},
      {"KDL::Frame::Inverse(), Inverse(const Vector&), Inverse(const Wrench&), Inverse(const Twist&)", f + "602", "",
       no_scale},
      {"KDL::Frame::operator*(const Vector& arg), operator*(const Wrench&), operator*(const Twist&)", f + "618", "",
       no_scale},
      {"KDL::operator*(const Frame& lhs, const Frame& rhs)", f + "637", "", no_scale},
      {"KDL::Frame::Integrate(const Twist& t_this, double frequency)", f + "645", "",
       "a time-step integrator of a twist (frames.inl:624-634); " + no_scale},
      {"KDL::Frame::DH_Craig1989(double a, double alpha, double d, double theta), DH(...)", f + "693", "",
       "Denavit-Hartenberg link frames (RotX/RotZ products with translations): " + no_scale},
      {"KDL::Rotation2::Rotation2(double angle_rad), Rot(double angle), operator*, Inverse", f + "1059", "",
       "a 2D rotation (an angle in the plane): the catalogue's laws are three-dimensional"},
      {"KDL::diff(const Rotation& R_a_b1, const Rotation& R_a_b2, double dt)", f + "1175", "",
       "R_a_b1 * (R_a_b1^-1 R_a_b2).GetRot() / dt (frames.inl:1133-1136): with R_a_b1 = I the rotation "
       "vector of GetRot (the primary, mapped as to_rotation_vector) through two more matrix products"},
      {"KDL::diff(const Frame& F_a_b1, const Frame& F_a_b2, double dt)", f + "1185", "",
       "the twist between two frames: diff of the rotations plus the translation; " + no_scale},
      {"KDL::addDelta(const Rotation& R_w_a, const Vector& da_w, double dt)", f + "1220", "",
       "Rot(da_w * dt) * R_w_a (frames.inl:1160-1162): with R_w_a = I the free Rot(Vector) (the primary, mapped as "
       "from_rotation_vector) and a matrix product"},
      {"KDL::addDelta(const Frame& F_w_a, const Twist& da_w, double dt)", f + "1232", "",
       "addDelta of the rotation plus the translation; " + no_scale},
      {"KDL::Rot(const Vector& axis_a_b)", "kdl/frames.inl:1107", "from_rotation_vector", ""},
      {"KDL::RotationalInterpolation_SingleAxis::SetStartEnd(Rotation start, Rotation end)",
       "kdl/rotational_interpolation_sa.hpp:71", "interpolate_matrices", ""},
      {"KDL::RotationalInterpolation_SingleAxis::Angle()", "kdl/rotational_interpolation_sa.hpp:72", "",
       "the total angle of SetStartEnd's rotation: the end of Pos's parameter range, used inside both "
       "single-axis entries"},
      {"KDL::RotationalInterpolation_SingleAxis::Pos(double th)", "kdl/rotational_interpolation_sa.hpp:73",
       "interpolate[single_axis]", ""},
      {"KDL::RotationalInterpolation_SingleAxis::Vel(double th, double thd), Acc(double th, double thd, double thdd)",
       "kdl/rotational_interpolation_sa.hpp:74", "",
       "the angular velocity and acceleration along the single-axis path: no capability"},
      {"KDL::RotationVel (Rotation with its angular velocity: RotX/RotY/RotZ/Rot, Inverse, operator*)",
       "kdl/framevel.hpp:147", "",
       "a Rotation and its time derivative (automatic differentiation for kinematics): the rotation part is the "
       "Rotation code above"},
      {"KDL::RotationAcc (Rotation with angular velocity and acceleration)", "kdl/frameacc.hpp:110", "",
       "a Rotation and its first two time derivatives: the rotation part is the Rotation code above"},
  };
}

}  // namespace orientcheck::backends
