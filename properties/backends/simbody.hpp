// properties/backends/simbody.hpp — Simbody 3.7 (Debian libsimbody-dev 3.7+dfsg-3, SimTKcommon,
// headers under /usr/include/simbody) as a backend of the catalogue.
//
// Simbody's orientation classes are SimTK::Rotation_<P> (SimTKcommon/internal/Rotation.h), a
// Mat<3,3,P> that is a rotation matrix, and SimTK::Quaternion_<P> (SimTKcommon/internal/
// Quaternion.h), a Vec<4,P> that holds a unit quaternion. Quaternion_ has NO arithmetic: no product,
// conjugate or inverse, and no vector rotation of its own; everything goes through Rotation_. Both
// are templates on the precision P, instantiated in libSimTKcommon.so for float and double (the
// non-inline members, e.g. Rotation_<float>::convertRotationToQuaternion, are exported for both),
// so the adapter exists for float and double. Line numbers below are those of the installed 3.7
// headers (paths relative to /usr/include); the out-of-line bodies are in libSimTKcommon.so
// (Rotation.cpp is not installed) and were established numerically, as said at each.
//
// Simbody's conventions, mapped onto orient's (lib/README.md):
//   * quaternion storage: (w, x, y, z), scalar first — simbody/SimTKcommon/internal/Quaternion.h:52
//     "angle a, axis unit vector v, as:  q = [ cos(a/2) sin(a/2)*v ]". The adapter builds a
//     Quaternion_ with the NON-normalizing constructor Quaternion_(Vec4, bool) (Quaternion.h:154,
//     "Use this constructor only if you are *sure* v is normalized"), so that the input reaches
//     Simbody unchanged, and reads q[0..3] back as (w, x, y, z).
//   * canonical form: Quaternion.h:53 "A quaternion is in "canonical form" when its first element
//     is nonnegative."; convertRotationToQuaternion (Rotation.h:807-808 "in canonical form (meaning
//     its scalar element is nonnegative)") and setQuaternionFromAngleAxis (Quaternion.h:105, 111)
//     return w >= 0: the sign of a quaternion is not kept, only the rotation.
//   * matrices: Rotation_ is indexed (row, column) — setRotationFromAngleAboutZ (Rotation.h:210-213)
//     sets R[0][1] = −sin, R[1][0] = sin: the active matrix of column vectors (Rotation(π/2, ZAxis)
//     maps x to y), and Rotation_(q) equals orient::matrix_from_quat(q). The adapter copies element
//     (r, c) to m.m[r][c] (no transposition) and builds a Rotation_ from an orient Mat3 with the
//     trusting Rotation_(Mat33, bool) (Rotation.h:277-279), so no orthogonalization happens on input.
//   * composition: operator*(Rotation_, Rotation_) (Rotation.h:1437) is the matrix product R1·R2,
//     applying R2 first, as orient's Mat3.
//   * angle–axis: packed Vec4 [a vx vy vz], angle first. convertQuaternionToAngleAxis
//     (Quaternion.h:114-115) "Returns [ a vx vy vz ] with (a,v) in canonical form, i.e., -180 < a <=
//     180 and |v|=1." — a signed angle in (−π, π] where orient returns [0, π] (declared,
//     axis_angle.angle_range). Observed: the identity gives angle 0 and axis (1, 0, 0), as orient.
//     setQuaternionFromAngleAxis(Vec4) (Quaternion.h:104-108) normalizes the axis part and sets all
//     NaN for a zero axis (declared bad input). Observed (undocumented, left to the report): this
//     overload returns the identity for |a| below machine epsilon (2.2e-16 in double, 1.2e-7 in
//     float), where the UnitVec overload (Quaternion.h:112) keeps sin(a/2)·v.
//   * Euler angles: setRotationFromThreeAnglesThreeAxes(BodyOrSpaceType, a1, axis1, a2, axis2, a3,
//     axis3) (Rotation.h:258) and convertThreeAxesRotationToThreeAngles(BodyOrSpaceType, axis1,
//     axis2, axis3) (Rotation.h:803) cover all 12 axis orders in both BodyRotationSequence and
//     SpaceRotationSequence (Rotation.h:40): established numerically, Body = orient's INTRINSIC
//     (R = R1(a1)·R2(a2)·R3(a3)) and Space = orient's EXTRINSIC (R = R3(a3)·R2(a2)·R1(a1)), angles
//     in sequence order in both. That is all 24 of orient's sequences. No ranges, no gimbal-lock
//     handling and no lock flag are documented ("The result is most meaningful if the Rotation_
//     matrix is one that can be produced by such a sequence", Rotation.h:800-801). Observed: outer
//     angles of exactly ±fl(π) both occur (the closed [−π, π]), and within ~1e-15 (double) of
//     Tait–Bryan gimbal lock the returned angles do not reproduce the rotation (left to the report).
//   * angles: radians (Rotation.h:159 "right-handed rotation by an angle (in radians)").
//   * normalize: Quaternion_::normalize() (Quaternion.h:141-147, see normalizeThis, :121-131):
//     exactly zero → [1 0 0 0] (declared bad input), 0 < |q| < machine epsilon → all NaN, else q/|q|.
//   * approximate matrices: the explicit Rotation_(Mat33) (Rotation.h:269-271, "Constructs an
//     (hopefully nearby) orthogonal rotation matrix from a generic Mat33P") is Simbody's only repair
//     of a non-orthogonal matrix; mapped as nearest_rotation. Simbody does not claim the NEAREST
//     rotation (Frobenius); the nearest_rotation laws show what it does.
//
// Capabilities Simbody lacks (n/a in the report): multiply, conjugate, inverse (Quaternion_ has no
// arithmetic), rotate_sandwich (no product to build it from), rotation vectors (none in the API),
// rotation_between (setRotationFromOneAxis makes an arbitrary frame with one given axis, not the
// minimal rotation), orthonormalize (no Gram–Schmidt), transforms (Transform_, Transform.h:108, is a
// rigid transform without orient's uniform scale, which the transform laws draw in [1e-4, 1e4]),
// matrix interpolation, keyframe alignment and interpolators (no slerp/nlerp in SimTKcommon).
#pragma once

#include <SimTKcommon/internal/Quaternion.h>
#include <SimTKcommon/internal/Rotation.h>
#include <SimTKcommon/internal/common.h>

#include <concepts>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <orient/euler.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace simbody_detail {

template <class T>
using SQuat = SimTK::Quaternion_<T>;
template <class T>
using SRot = SimTK::Rotation_<T>;
template <class T>
using SVec3 = SimTK::Vec<3, T>;
template <class T>
using SVec4 = SimTK::Vec<4, T>;
template <class T>
using SMat33 = SimTK::Mat<3, 3, T>;

/// orient (w, x, y, z) → Quaternion_ [w x y z] (Quaternion.h:52) by the non-normalizing
/// Quaternion_(Vec4, bool) (Quaternion.h:154): the components arrive unchanged.
template <class T>
SQuat<T> to_sb(const Quat<T>& q) {
  return SQuat<T>(SVec4<T>(q.w, q.x, q.y, q.z), true);
}
template <class T>
Quat<T> from_sb(const SQuat<T>& q) {
  return Quat<T>{q[0], q[1], q[2], q[3]};
}
template <class T>
SVec3<T> to_sb(const Vec3<T>& v) {
  return SVec3<T>(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_sb(const SVec3<T>& v) {
  return Vec3<T>{v[0], v[1], v[2]};
}
/// orient m(r, c) → Mat33 (r, c): both (row, column), no transposition.
template <class T>
SMat33<T> to_mat33(const Mat3<T>& m) {
  SMat33<T> s;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s(r, c) = m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return s;
}
/// orient Mat3 → Rotation_ by the trusting Rotation_(Mat33, bool) (Rotation.h:279): no repair.
template <class T>
SRot<T> to_sb(const Mat3<T>& m) {
  return SRot<T>(to_mat33(m), true);
}
template <class T>
Mat3<T> from_sb(const SMat33<T>& s) {
  Mat3<T> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = s(r, c);
  return m;
}

inline SimTK::CoordinateAxis axis_of(orient::Axis a) {
  switch (a) {
    case orient::Axis::x:
      return SimTK::XAxis;
    case orient::Axis::y:
      return SimTK::YAxis;
    default:
      return SimTK::ZAxis;
  }
}

}  // namespace simbody_detail

template <class T>
  requires(std::same_as<T, float> || std::same_as<T, double>)
struct SimbodyBackend {
  using scalar = T;
  static constexpr std::string_view name = "simbody";
  // simbody/SimTKcommon/internal/common.h:234 SimTK_version_SimTKcommon(int* major, int* minor,
  // int* build): the loaded library's version (SimTKcommon has no version macro).
  static std::string version() {
    int major = 0, minor = 0, build = 0;
    SimTK_version_SimTKcommon(&major, &minor, &build);
    return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(build);
  }

  // Quaternion_::normalize() (Quaternion.h:147), on the unnormalized input.
  static Quat<T> normalize(const Quat<T>& q) { return simbody_detail::from_sb(simbody_detail::to_sb(q).normalize()); }
  // Rotation_(const Quaternion_&) (Rotation.h:264, setRotationFromQuaternion), then
  // Mat33 * Vec3 (SimTKcommon/internal/SmallMatrixMixed.h:184): Simbody's only quaternion →
  // rotated vector path.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    const simbody_detail::SRot<T> r(simbody_detail::to_sb(q));
    return simbody_detail::from_sb(simbody_detail::SVec3<T>(r * simbody_detail::to_sb(p)));
  }
  // Rotation_(const Quaternion_&), Rotation.h:264 / setRotationFromQuaternion, :267.
  static Mat3<T> to_matrix(const Quat<T>& q) {
    return simbody_detail::from_sb(simbody_detail::SRot<T>(simbody_detail::to_sb(q)).asMat33());
  }
  // Rotation_::convertRotationToQuaternion(), Rotation.h:817 (Spurrier; canonical, w >= 0).
  static Quat<T> from_matrix(const Mat3<T>& m) {
    return simbody_detail::from_sb(simbody_detail::to_sb(m).convertRotationToQuaternion());
  }
  // operator*(const Rotation_&, const Rotation_&), Rotation.h:1437.
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return simbody_detail::from_sb((simbody_detail::to_sb(a) * simbody_detail::to_sb(b)).asMat33());
  }
  // Mat33 * Vec3 (SmallMatrixMixed.h:184) on the Rotation_ (a Mat33, Rotation.h:111).
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return simbody_detail::from_sb(simbody_detail::SVec3<T>(simbody_detail::to_sb(a) * simbody_detail::to_sb(v)));
  }
  // Quaternion_::setQuaternionFromAngleAxis(const Vec4& av), Quaternion.h:108, av = [a vx vy vz].
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    simbody_detail::SQuat<T> q;
    q.setQuaternionFromAngleAxis(simbody_detail::SVec4<T>(angle, axis.x, axis.y, axis.z));
    return simbody_detail::from_sb(q);
  }
  // Quaternion_::convertQuaternionToAngleAxis(), Quaternion.h:116: [a vx vy vz], a in (−π, π].
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const simbody_detail::SVec4<T> av = simbody_detail::to_sb(q).convertQuaternionToAngleAxis();
    return AxisAngle<T>{Vec3<T>{av[1], av[2], av[3]}, av[0]};
  }
  // explicit Rotation_(const Mat33&) (Rotation.h:271) = setRotationFromApproximateMat33 (:275).
  static Mat3<T> nearest_rotation(const Mat3<T>& m) {
    return simbody_detail::from_sb(simbody_detail::SRot<T>(simbody_detail::to_mat33(m)).asMat33());
  }

  static std::vector<EulerConvention<T>> euler_conventions();

  /// The Simbody function behind each capability (Euler conventions carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"normalize", "SimTK::Quaternion_::normalize()"},
            {"rotate", "SimTK::Rotation_(const Quaternion_&), SimTK::Mat33 operator*(Vec3)"},
            {"to_matrix", "SimTK::Rotation_(const Quaternion_&) (setRotationFromQuaternion)"},
            {"from_matrix", "SimTK::Rotation_::convertRotationToQuaternion()"},
            {"matrix_multiply", "SimTK::operator*(const Rotation_&, const Rotation_&)"},
            {"matrix_apply", "SimTK::Mat33 operator*(Vec3) on a Rotation_"},
            {"from_axis_angle", "SimTK::Quaternion_::setQuaternionFromAngleAxis(Vec4 [a vx vy vz])"},
            {"to_axis_angle", "SimTK::Quaternion_::convertQuaternionToAngleAxis()"},
            {"nearest_rotation", "SimTK::Rotation_(const Mat33&) (setRotationFromApproximateMat33)"}};
  }

  /// The conventions Simbody documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include). Considered and not declared:
  /// convertRotationToAngleAxis's "If the rotation angle is zero (or very very close to zero) then
  /// the returned unit vector is arbitrary." (Rotation.h:823-824: a function the adapter does not
  /// wrap; the wrapped convertQuaternionToAngleAxis returns (1, 0, 0), as orient); the canonical
  /// w >= 0 of convertRotationToQuaternion and setQuaternionFromAngleAxis (Quaternion.h:53, 105,
  /// 111; Rotation.h:807-808: no key of backend.hpp is about the sign of a returned quaternion, and
  /// orient's laws compare rotations, not signs, there); the Euler functions' "most meaningful if
  /// the Rotation_ matrix is one that can be produced by such a sequence" (Rotation.h:800-801, no
  /// range or lock split stated).
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"axis_angle.angle_range",
             "convertQuaternionToAngleAxis returns a signed angle in (-pi, pi] (the axis flips with it), where "
             "orient returns an angle in [0, pi]",
             "simbody/SimTKcommon/internal/Quaternion.h:114-115: Returns [ a vx vy vz ] with (a,v) in canonical "
             "form, i.e., -180 < a <= 180 and |v|=1."}};
  }

  /// What Simbody documents for bad input (backend.hpp, DeclaredBadInput), with its header line
  /// (relative to /usr/include). Considered and not declared: normalize's "If its magnitude is 0 <
  /// magnitude < epsilon ... set it to NaN" (Quaternion.h:127-129: a tiny nonzero quaternion is not
  /// an input class of the probes).
  static std::vector<DeclaredBadInput> declared_bad_input() {
    return {{"normalize", BadInput::zero_quaternion, BadInputOutcome::identity,
             "simbody/SimTKcommon/internal/Quaternion.h:127: If the quaternion is \\e exactly zero, set it to [1 0 0 0]."},
            {"from_axis_angle", BadInput::zero_vector, BadInputOutcome::non_finite,
             "simbody/SimTKcommon/internal/Quaternion.h:106-107: If the \"axis\" portion of av is a zero vector on "
             "input, the quaternion is set to all-NaN."}};
  }

  /// Every public function of SimTKcommon 3.7 that takes or returns a rotation (grep of
  /// simbody/SimTKcommon/internal/{Rotation,Quaternion,Transform}.h; the private obsolete aliases of
  /// Rotation.h:1139-1275 are not public and not listed).
  static std::vector<ApiFunction> api_functions() {
    const std::string r = "simbody/SimTKcommon/internal/Rotation.h:";
    const std::string q = "simbody/SimTKcommon/internal/Quaternion.h:";
    const std::string t = "simbody/SimTKcommon/internal/Transform.h:";
    const std::string deriv = "a kinematic (time-derivative) relation between angle or quaternion rates and angular "
                              "velocity; no law checks derivatives";
    return {
        // wrapped
        {"SimTK::Quaternion_::normalize", q + "147", "normalize", ""},
        {"SimTK::Quaternion_::setQuaternionFromAngleAxis(const Vec4&)", q + "108", "from_axis_angle", ""},
        {"SimTK::Quaternion_::convertQuaternionToAngleAxis", q + "116", "to_axis_angle", ""},
        {"SimTK::Rotation_::setRotationFromQuaternion (and explicit Rotation_(const Quaternion_&), line 264)",
         r + "267", "to_matrix", ""},
        {"SimTK::Rotation_::convertRotationToQuaternion", r + "817", "from_matrix", ""},
        {"SimTK::operator*(const Rotation_&, const Rotation_&)", r + "1437", "matrix_multiply", ""},
        {"SimTK::operator*(const Mat&, const Vec&) (a Rotation_ times a Vec3)",
         "simbody/SimTKcommon/internal/SmallMatrixMixed.h:184", "matrix_apply", ""},
        {"SimTK::Rotation_::setRotationFromApproximateMat33 (and explicit Rotation_(const Mat33&), line 271)",
         r + "275", "nearest_rotation", ""},
        {"SimTK::Rotation_::setRotationFromThreeAnglesThreeAxes(BodyRotationSequence, ...) (and its constructor, "
         "line 249): the 12 axis orders, each wrapped by euler.to_quat[intrinsic <abc>]",
         r + "258", "euler.to_quat[intrinsic *]", ""},
        {"SimTK::Rotation_::setRotationFromThreeAnglesThreeAxes(SpaceRotationSequence, ...): the 12 axis orders, "
         "each wrapped by euler.to_quat[extrinsic <abc>]",
         r + "258", "euler.to_quat[extrinsic *]", ""},
        {"SimTK::Rotation_::convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ...): the 12 axis orders, "
         "each wrapped by euler.from_quat[intrinsic <abc>]",
         r + "803", "euler.from_quat[intrinsic *]", ""},
        {"SimTK::Rotation_::convertThreeAxesRotationToThreeAngles(SpaceRotationSequence, ...): the 12 axis "
         "orders, each wrapped by euler.from_quat[extrinsic <abc>]",
         r + "803", "euler.from_quat[extrinsic *]", ""},
        // quaternion, not wrapped
        {"SimTK::Quaternion_(RealP e0, e1, e2, e3) and explicit Quaternion_(const Vec4&) (2 constructors)", q + "85",
         "", "normalizing constructors: the same normalizeThis() as normalize"},
        {"SimTK::Quaternion_::normalizeThis", q + "132", "", "in-place form of normalize (normalize calls it)"},
        {"SimTK::Quaternion_(const Rotation_&)", q + "94", "",
         "a second matrix-to-quaternion conversion ('Constructs a canonical quaternion from a rotation matrix'); "
         "from_matrix wraps Rotation_::convertRotationToQuaternion, the documented Spurrier method"},
        {"SimTK::Quaternion_::setQuaternionFromAngleAxis(const RealP&, const UnitVec3&)", q + "112", "",
         "the unit-axis overload of the axis-angle conversion; from_axis_angle wraps the general Vec4 overload, "
         "whose zero-axis result is documented (observed: this overload, unlike the Vec4 one, keeps angles below "
         "machine epsilon)"},
        {"SimTK::Quaternion_::setQuaternionToZeroRotation, setQuaternionToNaN (2 functions)", q + "98", "",
         "constant setters (identity, NaN)"},
        // rotation matrix construction, not wrapped
        {"SimTK::Rotation_(RealP angle, const CoordinateAxis&), setRotationFromAngleAboutAxis, "
         "setRotationFromAngleAboutX/Y/Z (angle or cos, sin) (10 functions)",
         r + "161", "",
         "a rotation matrix about a coordinate axis; the coordinate-axis case of euler.to_quat (one angle) and of "
         "from_axis_angle, which returns a quaternion"},
        {"SimTK::Rotation_::setRotationFromAngleAboutUnitVector (and Rotation_(angle, const UnitVec3&), line 217)",
         r + "222", "",
         "a second axis-angle conversion, to a matrix; from_axis_angle (a quaternion) wraps "
         "Quaternion_::setQuaternionFromAngleAxis"},
        {"SimTK::Rotation_::setRotationFromAngleAboutNonUnitVector (and Rotation_(angle, const Vec3&), line 226)",
         r + "231", "", "inline: normalizes the axis into a UnitVec3 and calls setRotationFromAngleAboutUnitVector"},
        {"SimTK::Rotation_::setRotationFromTwoAnglesTwoAxes (and its constructor, line 236)", r + "243", "",
         "two-angle sequences; the Euler laws are about three angles"},
        {"SimTK::Rotation_::setRotationToBodyFixedXY", r + "327", "",
         "inline two-angle case of setRotationFromTwoAnglesTwoAxes"},
        {"SimTK::Rotation_::setRotationToBodyFixedXYZ(const Vec3&)", r + "336", "",
         "inline: setRotationFromThreeAnglesThreeAxes(BodyRotationSequence, X, Y, Z), wrapped by "
         "euler.to_quat[intrinsic xyz]"},
        {"SimTK::Rotation_::setRotationToBodyFixedXYZ(const Vec3& c, const Vec3& s)", r + "342", "",
         "body-fixed XYZ from precomputed cosines and sines: the adapter would have to compute the trigonometry; "
         "the same sequence as euler.to_quat[intrinsic xyz]"},
        {"SimTK::Rotation_::setRotationFromOneAxis (and Rotation_(const UnitVec3&, CoordinateAxis), line 297)",
         r + "302", "",
         "a frame with one given axis, the others 'perpendicular (but somewhat arbitrarily so)': not the minimal "
         "rotation that rotation_between asks for"},
        {"SimTK::Rotation_::setRotationFromTwoAxes (and its constructor, line 310)", r + "320", "",
         "a frame from one exact and one approximate axis (look-at style); no capability builds a frame"},
        {"SimTK::Rotation_(const Mat33&, bool), setRotationFromMat33TrustMe, setRotationColFromUnitVecTrustMe, "
         "setRotationFromUnitVecsTrustMe (4 functions)",
         r + "279", "", "unchecked copies of a matrix or columns (the adapter's own input conversion)"},
        {"SimTK::Rotation_::setRotationToIdentityMatrix, setRotationToNaN (2 functions)", r + "156", "",
         "constant setters (identity, NaN)"},
        // rotation matrix arithmetic and queries, not wrapped
        {"SimTK::Rotation_::operator~, transpose, invert, updInvert (InverseRotation_ views)", r + "357", "",
         "the inverse as a transposed view; no capability inverts a matrix"},
        {"SimTK::Rotation_::operator*=, operator/= (4 overloads)", r + "380", "",
         "in-place forms of operator* (same code); operator/ composes with an inverse"},
        {"SimTK::operator*(Rotation_/InverseRotation_, Rotation_/InverseRotation_) (3 more overloads)", r + "1440",
         "", "the InverseRotation_ overloads of operator*, the same product"},
        {"SimTK::operator/(Rotation_/InverseRotation_, ...) (4 overloads)", r + "1454", "",
         "R1 * ~R2: composition with an inverse; no capability"},
        {"SimTK::operator*(const Rotation_&, const UnitVec&) and its InverseRotation_ / UnitRow overloads "
         "(4 overloads)",
         r + "1400", "", "the UnitVec overload of the matrix-vector product wrapped as matrix_apply, same product"},
        {"SimTK::Rotation_::reexpressSymMat33", r + "772", "", "R S R^T of a symmetric (inertia) matrix; no capability"},
        {"SimTK::Rotation_::convertOneAxisRotationToOneAngle", r + "789", "", "one-angle extraction; no law"},
        {"SimTK::Rotation_::convertTwoAxesRotationToTwoAngles", r + "795", "",
         "two-angle extraction; the Euler laws are about three angles"},
        {"SimTK::Rotation_::convertRotationToAngleAxis", r + "836", "",
         "inline: convertRotationToQuaternion().convertQuaternionToAngleAxis(), both wrapped (from_matrix, "
         "to_axis_angle)"},
        {"SimTK::Rotation_::convertRotationToBodyFixedXY", r + "840", "",
         "inline two-angle case of convertTwoAxesRotationToTwoAngles"},
        {"SimTK::Rotation_::convertRotationToBodyFixedXYZ", r + "843", "",
         "inline: convertThreeAxesRotationToThreeAngles(BodyRotationSequence, X, Y, Z), wrapped by "
         "euler.from_quat[intrinsic xyz]"},
        {"SimTK::Rotation_::multiplyByBodyXYZ_N_P, _NT_P, _NInv_P, _NInvT_P (4 functions)", r + "395", "", deriv},
        {"SimTK::Rotation_::calcNForBodyXYZInBodyFrame, calcNForBodyXYZInParentFrame, calcNDotFor..., "
         "calcNInvFor... (12 functions)",
         r + "511", "", deriv},
        {"SimTK::Rotation_::calcUnnormalizedNForQuaternion, calcUnnormalizedNDotForQuaternion, "
         "calcUnnormalizedNInvForQuaternion (3 functions)",
         r + "712", "", deriv},
        {"SimTK::Rotation_::convertAngVelToBodyFixed321Dot, convertBodyFixed321DotToAngVel, "
         "convertAngVelDotToBodyFixed321DotDot, convertAngVelInBodyFrameToBodyXYZDot, "
         "convertBodyXYZDotToAngVelInBodyFrame, convertAngVelDotInBodyFrameToBodyXYZDotDot, "
         "convertAngVelToQuaternionDot, convertQuaternionDotToAngVel, convertAngVelDotToQuaternionDotDot, "
         "convertAngVelInParentToBodyXYZDot, convertAngAccInParentToBodyXYZDotDot (15 functions)",
         r + "851", "", deriv},
        {"SimTK::Rotation_::isSameRotationToWithinAngle, isSameRotationToWithinAngleOfMachinePrecision, "
         "getMaxAbsDifferenceInRotationElements, areAllRotationElementsSameToEpsilon, "
         "areAllRotationElementsSameToMachinePrecision (5 functions)",
         r + "1069", "", "comparisons of two rotations; no capability"},
        {"SimTK::Rotation_::row, col, operator[], operator(), x, y, z, getAxisUnitVec (accessors)", r + "461", "",
         "accessors of the matrix's rows and columns"},
        {"SimTK::InverseRotation_ (its members mirror Rotation_'s)", r + "1283", "",
         "the transposed view of a Rotation_; the same functions through ~R"},
        // transforms
        {"SimTK::Transform_ (constructors from Rotation_ and Vec3, set, compose, invert, operator~, "
         "shiftFrameStationToBase, operator*(Transform_, Vec3), ...)",
         t + "108", "",
         "rigid transforms without orient's uniform scale, which the transform laws draw in [1e-4, 1e4]"},
        // needs a multibody system
        {"SimTK::MobilizedBody::setQToFitRotation, setQToFitTransform (and the MobilizedBody_Ball/Free/Gimbal "
         "quaternion or Euler coordinates)",
         "simbody/simbody/internal/MobilizedBody.h:617", "", "needs a multibody System and its State"},
    };
  }
};

// Euler conventions: for each of the 12 axis orders (a, b, c) of orient (proper and Tait–Bryan),
// BodyRotationSequence is orient's intrinsic a-b-c and SpaceRotationSequence orient's extrinsic
// a-b-c, angles in sequence order (established numerically for all 24, see the adapter test).
//   to_quat:   Rotation_(bodyOrSpace, t0, a, t1, b, t2, c) (Rotation.h:249-253 →
//              setRotationFromThreeAnglesThreeAxes, :258), then convertRotationToQuaternion (:817).
//   from_quat: Rotation_(q) (:264), then convertThreeAxesRotationToThreeAngles(bodyOrSpace, a, b, c)
//              (:803).
// Ranges: Simbody documents none. canonical_ranges is claimed (the outputs sampled in the adapter
// test lie in orient's ranges: middle in [-pi/2, pi/2] for Tait-Bryan and [0, pi] for proper Euler,
// outer angles in (-pi, pi]) so that the ranges law shows any exception. No lock flag.
template <class T>
  requires(std::same_as<T, float> || std::same_as<T, double>)
std::vector<EulerConvention<T>> SimbodyBackend<T>::euler_conventions() {
  std::vector<EulerConvention<T>> out;
  for (const orient::EulerSequence& s : orient::all_euler_sequences) {
    const SimTK::BodyOrSpaceType bs = s.frame == orient::Frame::intrinsic ? SimTK::BodyRotationSequence
                                                                                : SimTK::SpaceRotationSequence;
    const SimTK::CoordinateAxis a = simbody_detail::axis_of(s.first), b = simbody_detail::axis_of(s.second),
                                c = simbody_detail::axis_of(s.third);
    const std::string kind = bs == SimTK::BodyRotationSequence ? "BodyRotationSequence" : "SpaceRotationSequence";
    EulerConvention<T> e;
    e.sequence = s;
    const auto ax = [](orient::Axis x) { return std::string(1, char(orient::axis_name(x) - 'x' + 'X')) + "Axis"; };
    e.functions = "SimTK::Rotation_(" + kind + ", t0, " + ax(s.first) + ", t1, " + ax(s.second) + ", t2, " +
                  ax(s.third) + ") + convertRotationToQuaternion; Rotation_(q) + convertThreeAxesRotationToThreeAngles";
    e.to_quat = [bs, a, b, c](const EulerAngles<T>& t) {
      const simbody_detail::SRot<T> r(bs, t[0], a, t[1], b, t[2], c);
      return simbody_detail::from_sb(r.convertRotationToQuaternion());
    };
    e.from_quat = [bs, a, b, c](const Quat<T>& q) {
      const simbody_detail::SRot<T> r(simbody_detail::to_sb(q));
      const simbody_detail::SVec3<T> v = r.convertThreeAxesRotationToThreeAngles(bs, a, b, c);
      return EulerAngles<T>{{v[0], v[1], v[2]}};
    };
    e.canonical_ranges = true;
    e.reports_gimbal_lock = false;
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace orientcheck::backends
