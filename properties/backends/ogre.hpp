// properties/backends/ogre.hpp — OGRE 1.12.10 (libogre-1.12-dev, /usr/include/OGRE, libOgreMain)
// as a backend of the catalogue.
//
// OGRE's math is declared in OgreQuaternion.h, OgreMatrix3.h, OgreVector.h and OgreMath.h (cited
// as file:line, Debian 1.12.10+dfsg2-3) and mostly compiled into libOgreMain (OgreQuaternion.cpp,
// OgreMatrix3.cpp: Debian does not install the source). Where a statement below is about compiled
// code, it was established by probing libOgreMain.so with known inputs (a throwaway program, and
// the adapter test properties/tests/ogre_adapter_test.cpp, which pins each of these statements).
//
// OGRE's conventions, and how they are mapped onto orient's (lib/README.md):
//  * scalar: Ogre::Real is float (OgreBuildSettings.h:33 `OGRE_DOUBLE_PRECISION 0`,
//    OgrePrerequisites.h:49-54), and Ogre::Quaternion and Ogre::Radian store float regardless
//    (OgreQuaternion.h:344 `float w, x, y, z;`, OgreMath.h:59 `float mRad;`): the backend exists
//    for float only.
//  * argument and storage order: Quaternion(fW, fX, fY, fZ) (OgreQuaternion.h:69-74), real part
//    first, and the members w, x, y, z (OgreQuaternion.h:344); the adapter uses only those.
//  * product: Quaternion::operator*(Quaternion) (OgreQuaternion.h:185, OgreQuaternion.cpp) is the
//    Hamilton product (probed: equal to orient's a*b on generic unit quaternions; i*j = k), so
//    `a * b` applies b first, as in orient.
//  * vector rotation: Quaternion::operator*(Vector3) (OgreQuaternion.h:225) is the active rotation
//    of a column vector (probed: 90° about z maps x to y).
//  * matrices: Matrix3 is row-major `Real m[3][3]` with `mat[r][c]` (OgreMatrix3.h:96-105, 309),
//    multiplies column vectors (`Matrix3 * Vector3`, OgreMatrix3.h:316-322) and its axis rotations
//    are the active ones (OgreMatrix3.h:38-51). ToRotationMatrix gives orient's matrix_from_quat
//    entry for entry (probed on an asymmetric rotation, 5e-8): no transposition, m(r, c) ↔
//    mat[r][c].
//  * angles are Ogre::Radian (OgreMath.h:57-62, explicit constructor from float radians); the
//    Degree overloads are not used.
//  * axis-angle: FromAngleAxis(Radian, Vector3) (OgreQuaternion.h:144) is (cos θ/2, sin θ/2 · axis)
//    with the axis used as given (NOT normalized: the contract passes a unit axis; probed);
//    ToAngleAxis (OgreQuaternion.h:145) returns 2·acos(w) ∈ [0, 2π] and axis v/|v| without a
//    flip for w < 0 (probed: −(90° about z) reads as 270° about −z), (0, (1, 0, 0)) for v = 0.
//  * Euler: Matrix3::FromEulerAnglesABC(θ1, θ2, θ3) (OgreMatrix3.h:249-254) is orient's INTRINSIC
//    a-b-c with the angles in that order, and ToEulerAnglesABC (OgreMatrix3.h:237-248) inverts
//    it, returning false at gimbal lock (see euler_conventions()).
//  * interpolation: Slerp and nlerp take `shortestPath = false` by default (OgreQuaternion.h:
//    299-300, 334-335): the default follows the given sign (the long way for p·q < 0). Both the
//    default and the shortestPath = true variants are listed (interpolators()).
//  * exp/log: Quaternion::Exp/Log (OgreQuaternion.h:221-222): exp of the pure quaternion (0, v) is
//    (cos|v|, sin|v| v/|v|), log of a unit quaternion is (0, acos(w) v/|v|) (probed), so the
//    rotation vector r corresponds to Exp((0, r/2)) and to 2·Log(q).xyz.
//  * rotation between vectors: Vector3::getRotationTo(dest, fallbackAxis = ZERO) (OgreVector.h:
//    822-849, inline): Hocevar's half-way formula, identity when RealEqual(b, 2a) (an ABSOLUTE
//    tolerance of FLT_EPSILON on b − 2a = |u||v|(1 − cos), OgreMath.h:678-681), and a half turn
//    about an axis orthogonal to the source for b < 1e-6·a.
//  * transforms: Affine3 (OgreMatrix4.h:318-390) is OGRE's (position, orientation, scale) transform,
//    built by makeTransform(position, scale, orientation) ("Transform is performed in the order
//    scale, rotate, translation", OgreMatrix4.h:202-209: p ↦ R·(s p) + t, orient's apply for a
//    uniform s), composed by operator*(Affine3, Affine3) (OgreMatrix4.h:522, the 3×4 product, the
//    right operand applied first), inverted by makeInverseTransform(position, scale, orientation)
//    ("performing -translation, -rotate, 1/scale in that order", OgreMatrix4.h:211-216), applied to
//    a point by operator*(Affine3, Vector3) (OgreMatrix4.h:563) and decomposed back into (position,
//    scale, orientation) by Affine3::decomposition (OgreMatrix4.h:388, compiled: the adapter test
//    pins that the scale of 2·R comes back as 2 to a few ε and the orientation as R). orient's
//    uniform scale s goes in as Vector3(s, s, s) and comes back as the decomposed scale's x (the
//    three agree to rounding for the uniform scales the laws generate). (This adapter used to leave
//    transforms n/a as "the adapter's algorithm"; decomposition is OGRE's own function, so they are
//    mapped now.)
// Capabilities not defined (their properties are n/a): nearest_rotation (Matrix3 has an SVD and
// a QDU decomposition, but no function returning the nearest rotation), and orient's bad-input
// behaviour.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <OgreMath.h>
#include <OgreMatrix3.h>
#include <OgreMatrix4.h>
#include <OgrePrerequisites.h>
#include <OgreQuaternion.h>
#include <OgreVector.h>

#include <orient/interpolate.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace ogre_detail {

/// orient (w, x, y, z) → Quaternion(fW, fX, fY, fZ) (OgreQuaternion.h:69-74).
inline Ogre::Quaternion to_ogre(const Quat<float>& q) { return Ogre::Quaternion(q.w, q.x, q.y, q.z); }
/// OGRE → orient through the named members (OgreQuaternion.h:344), never ptr() or operator[].
inline Quat<float> from_ogre(const Ogre::Quaternion& q) { return Quat<float>{q.w, q.x, q.y, q.z}; }
inline Ogre::Vector3 to_ogre(const Vec3<float>& v) { return Ogre::Vector3(v.x, v.y, v.z); }
inline Vec3<float> from_ogre(const Ogre::Vector3& v) { return Vec3<float>{v.x, v.y, v.z}; }
/// orient's row-major m(r, c) ↔ Matrix3 mat[r][c] (OgreMatrix3.h:96-105): element by element.
inline Ogre::Matrix3 to_ogre(const Mat3<float>& a) {
  Ogre::Matrix3 m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m[r][c] = a.m[r][c];
  return m;
}
inline Mat3<float> from_ogre(const Ogre::Matrix3& m) {
  Mat3<float> a;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) a.m[r][c] = m[r][c];
  return a;
}

/// orient's Transform (translation, rotation, uniform scale) → Affine3(position, orientation, scale)
/// (OgreMatrix4.h:325, makeTransform) with the scale Vector3(s, s, s).
inline Ogre::Affine3 affine(const Transform<float>& a) {
  return Ogre::Affine3(to_ogre(a.translation), to_ogre(a.rotation), Ogre::Vector3(a.scale, a.scale, a.scale));
}
/// Affine3::decomposition(position, scale, orientation) (OgreMatrix4.h:388) → orient's Transform; the
/// uniform scale is the decomposed scale's x.
inline Transform<float> decomposed(const Ogre::Affine3& m) {
  Ogre::Vector3 position, scale;
  Ogre::Quaternion orientation;
  m.decomposition(position, scale, orientation);
  return Transform<float>{from_ogre(position), from_ogre(orientation), scale.x};
}
using FromEuler = void (Ogre::Matrix3::*)(const Ogre::Radian&, const Ogre::Radian&, const Ogre::Radian&);
using ToEuler = bool (Ogre::Matrix3::*)(Ogre::Radian&, Ogre::Radian&, Ogre::Radian&) const;

/// One Matrix3 pair FromEulerAnglesABC / ToEulerAnglesABC, through Quaternion(Matrix3)
/// (OgreQuaternion.h:76-79, FromRotationMatrix) and Quaternion::ToRotationMatrix.
inline EulerConvention<float> matrix3_pair(EulerSequence s, const std::string& abc, FromEuler make, ToEuler extract) {
  EulerConvention<float> c;
  c.sequence = s;
  c.functions = "Ogre::Matrix3::FromEulerAngles" + abc + " + Quaternion::FromRotationMatrix, " +
                "Quaternion::ToRotationMatrix + Matrix3::ToEulerAngles" + abc;
  c.to_quat = [make](const EulerAngles<float>& e) {
    Ogre::Matrix3 m;
    (m.*make)(Ogre::Radian(e[0]), Ogre::Radian(e[1]), Ogre::Radian(e[2]));
    return from_ogre(Ogre::Quaternion(m));
  };
  c.from_quat = [extract](const Quat<float>& q) {
    Ogre::Matrix3 m;
    to_ogre(q).ToRotationMatrix(m);
    Ogre::Radian a0, a1, a2;
    (m.*extract)(a0, a1, a2);
    return EulerAngles<float>{{a0.valueRadians(), a1.valueRadians(), a2.valueRadians()}};
  };
  // Outer angles from Math::ATan2, the middle from Math::ASin (OgreMatrix3.cpp; probed on 10^4
  // uniform rotations for ZXY: outer in (−π, π], middle in [−π/2, π/2]): claimed to be orient's
  // ranges, so that euler.canonical_ranges checks every function.
  c.canonical_ranges = true;
  // ToEulerAngles* returns false when it takes its "not a unique solution" branch, i.e. when the
  // Math::ASin of the matrix entry that is ±sin θ1 saturates at ±HALF_PI (the entry rounds to
  // |1| in float; then the third angle is 0): OGRE's own lock flag, passed on as it is.
  c.reports_gimbal_lock = true;
  c.gimbal_lock = [extract](const Quat<float>& q) {
    Ogre::Matrix3 m;
    to_ogre(q).ToRotationMatrix(m);
    Ogre::Radian a0, a1, a2;
    return !(m.*extract)(a0, a1, a2);
  };
  return c;
}

}  // namespace ogre_detail

/// OGRE computes in float only (see the header comment): only OgreBackend<float> exists.
template <class T>
struct OgreBackend {
  static_assert(std::is_same_v<T, float> && std::is_same_v<Ogre::Real, float>,
                "OGRE's Quaternion and Radian are float (OGRE_DOUBLE_PRECISION 0)");
  using scalar = T;
  static constexpr std::string_view name = "ogre";
  /// OGRE_VERSION_MAJOR/MINOR/PATCH (OgreBuildSettings.h:7-10): "1.12.10".
  static std::string version() {
    return std::to_string(OGRE_VERSION_MAJOR) + "." + std::to_string(OGRE_VERSION_MINOR) + "." +
           std::to_string(OGRE_VERSION_PATCH) + OGRE_VERSION_SUFFIX;
  }

  // OgreQuaternion.h:185 operator*(Quaternion): Hamilton, b applied first (header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return ogre_detail::from_ogre(ogre_detail::to_ogre(a) * ogre_detail::to_ogre(b));
  }
  // OgreQuaternion.h:220 UnitInverse() ("Apply to unit-length quaternion") is (w, −x, −y, −z):
  // OGRE's conjugate, for any q (probed on (1, 2, 3, 4)). OGRE has no function named conjugate.
  static Quat<T> conjugate(const Quat<T>& q) { return ogre_detail::from_ogre(ogre_detail::to_ogre(q).UnitInverse()); }
  // OgreQuaternion.h:219 Inverse() ("Apply to non-zero quaternion"): conjugate / norm²; ZERO for
  // the zero quaternion (probed).
  static Quat<T> inverse(const Quat<T>& q) { return ogre_detail::from_ogre(ogre_detail::to_ogre(q).Inverse()); }
  // OgreQuaternion.h:212-218 normalise(): in place, `*this = 1.0f / len * *this`, returns the old
  // length (ignored here); the zero quaternion gives NaN (0 · Inf).
  static Quat<T> normalize(const Quat<T>& q) {
    Ogre::Quaternion o = ogre_detail::to_ogre(q);
    o.normalise();
    return ogre_detail::from_ogre(o);
  }
  // OgreQuaternion.h:225 operator*(Vector3): active rotation (closed form), assumes a unit q.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return ogre_detail::from_ogre(Ogre::Vector3(ogre_detail::to_ogre(q) * ogre_detail::to_ogre(p)));
  }
  // q·(0, p)·q⁻¹ with OGRE's own product (OgreQuaternion.h:185) and Inverse() (:219).
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const Ogre::Quaternion o = ogre_detail::to_ogre(q);
    const Ogre::Quaternion r = o * Ogre::Quaternion(0.0f, p.x, p.y, p.z) * o.Inverse();
    return Vec3<T>{r.x, r.y, r.z};
  }
  // OgreQuaternion.h:140 ToRotationMatrix(Matrix3&) (the active matrix, row-major as orient).
  static Mat3<T> to_matrix(const Quat<T>& q) {
    Ogre::Matrix3 m;
    ogre_detail::to_ogre(q).ToRotationMatrix(m);
    return ogre_detail::from_ogre(m);
  }
  // OgreQuaternion.h:139 FromRotationMatrix(const Matrix3&) (Shoemake's trace/diagonal branch).
  static Quat<T> from_matrix(const Mat3<T>& m) {
    Ogre::Quaternion q;
    q.FromRotationMatrix(ogre_detail::to_ogre(m));
    return ogre_detail::from_ogre(q);
  }
  // OgreMatrix3.h:148 Matrix3 * Matrix3 and OgreMatrix3.h:316-322 Matrix3 * Vector3 (column vector).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return ogre_detail::from_ogre(Ogre::Matrix3(ogre_detail::to_ogre(a) * ogre_detail::to_ogre(b)));
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return ogre_detail::from_ogre(Ogre::Vector3(ogre_detail::to_ogre(a) * ogre_detail::to_ogre(v)));
  }
  // OgreQuaternion.h:144 FromAngleAxis(Radian, Vector3): (cos θ/2, sin θ/2 · axis), axis as given.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    Ogre::Quaternion q;
    q.FromAngleAxis(Ogre::Radian(angle), ogre_detail::to_ogre(axis));
    return ogre_detail::from_ogre(q);
  }
  // OgreQuaternion.h:145 ToAngleAxis(Radian&, Vector3&): 2·acos(w) ∈ [0, 2π], no flip for w < 0.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    Ogre::Radian angle;
    Ogre::Vector3 axis;
    ogre_detail::to_ogre(q).ToAngleAxis(angle, axis);
    return AxisAngle<T>{ogre_detail::from_ogre(axis), angle.valueRadians()};
  }
  // OgreQuaternion.h:221 Exp() of the pure quaternion (0, r/2): the rotation by |r| about r/|r|
  // (the halving is exact except for subnormal components).
  static Quat<T> from_rotation_vector(const Vec3<T>& r) {
    const Ogre::Quaternion half(0.0f, r.x / 2.0f, r.y / 2.0f, r.z / 2.0f);
    return ogre_detail::from_ogre(half.Exp());
  }
  // OgreQuaternion.h:222 Log(): (0, acos(w) v/|v|) for |w| < 1, so the rotation vector is
  // 2·Log(q).xyz (its length is in [0, 2π]: OGRE does not pick the short representative).
  static Vec3<T> to_rotation_vector(const Quat<T>& q) {
    const Ogre::Quaternion l = ogre_detail::to_ogre(q).Log();
    return Vec3<T>{2.0f * l.x, 2.0f * l.y, 2.0f * l.z};
  }
  // OgreVector.h:822-849 getRotationTo(dest) with the default fallbackAxis = ZERO (OgreVector.h:
  // 233): the rotation taking the direction of *this to that of dest (any lengths: the formula
  // uses sqrt(|u|²|v|²)).
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    return ogre_detail::from_ogre(ogre_detail::to_ogre(a).getRotationTo(ogre_detail::to_ogre(b)));
  }
  // OgreMatrix3.h:188-214 orthonormalised(): Gram-Schmidt on the columns (orient's columns, no
  // transposition). Called as is: OgreMatrix3.h:211 ADDS dot1·q1 where Gram-Schmidt subtracts it.
  static Mat3<T> orthonormalize(const Mat3<T>& m) { return ogre_detail::from_ogre(ogre_detail::to_ogre(m).orthonormalised()); }

  // OgreMatrix4.h:325 Affine3(position, orientation, scale) = makeTransform, then OgreMatrix4.h:563
  // operator*(Affine3, Vector3).
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) {
    return ogre_detail::from_ogre(Ogre::Vector3(ogre_detail::affine(a) * ogre_detail::to_ogre(p)));
  }
  // OgreMatrix4.h:522 operator*(Affine3, Affine3) (b applied first), then Affine3::decomposition.
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) {
    return ogre_detail::decomposed(ogre_detail::affine(a) * ogre_detail::affine(b));
  }
  // OgreMatrix4.h:216 makeInverseTransform(position, scale, orientation), then Affine3::decomposition.
  static Transform<T> transform_inverse(const Transform<T>& a) {
    Ogre::Affine3 inv;
    inv.makeInverseTransform(ogre_detail::to_ogre(a.translation), Ogre::Vector3(a.scale, a.scale, a.scale),
                             ogre_detail::to_ogre(a.rotation));
    return ogre_detail::decomposed(inv);
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The OGRE function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "Ogre::Quaternion::operator*(Quaternion)"},
            {"conjugate", "Ogre::Quaternion::UnitInverse()"},
            {"inverse", "Ogre::Quaternion::Inverse()"},
            {"normalize", "Ogre::Quaternion::normalise()"},
            {"rotate", "Ogre::Quaternion::operator*(Vector3)"},
            {"rotate_sandwich", "Ogre::Quaternion::operator*(Quaternion), Ogre::Quaternion::Inverse()"},
            {"to_matrix", "Ogre::Quaternion::ToRotationMatrix(Matrix3&)"},
            {"from_matrix", "Ogre::Quaternion::FromRotationMatrix(Matrix3)"},
            {"matrix_multiply", "Ogre::Matrix3::operator*(Matrix3)"},
            {"matrix_apply", "Ogre::operator*(Matrix3, Vector3)"},
            {"from_axis_angle", "Ogre::Quaternion::FromAngleAxis(Radian, Vector3)"},
            {"to_axis_angle", "Ogre::Quaternion::ToAngleAxis(Radian&, Vector3&)"},
            {"from_rotation_vector", "Ogre::Quaternion::Exp() of (0, r/2)"},
            {"to_rotation_vector", "Ogre::Quaternion::Log(), times 2"},
            {"rotation_between", "Ogre::Vector3::getRotationTo(dest) (fallbackAxis = ZERO)"},
            {"orthonormalize", "Ogre::Matrix3::orthonormalised()"},
            {"transform_apply",
             "Ogre::Affine3(position, orientation, scale) (makeTransform), operator*(Affine3, Vector3)"},
            {"transform_compose", "operator*(Affine3, Affine3), Ogre::Affine3::decomposition"},
            {"transform_inverse", "Ogre::Affine3::makeInverseTransform, Ogre::Affine3::decomposition"}};
  }

  /// The conventions OGRE documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include). Considered and not declared: the
  /// inverse — the adapter's inverse is Inverse(), "Apply to non-zero quaternion"
  /// (OgreQuaternion.h:219), a true inverse; UnitInverse() ("Apply to unit-length quaternion",
  /// :220) is mapped as conjugate, exact for any q; ToAngleAxis's angle in [0, 2pi], Log()'s
  /// branch and ToEulerAngles*'s lock flag (undocumented in the headers: OgreQuaternion.h:145, 222,
  /// OgreMatrix3.h:237-248); getPitch/getYaw/getRoll's "co-domain ... from -180 to 180 degrees"
  /// (OgreQuaternion.h:227-259), which is said of reprojectAxis = true, not of the false the
  /// adapter passes.
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"two_vectors.antiparallel",
             "getRotationTo(dest) with fallbackAxis = ZERO returns a 180 degree turn about a generated axis "
             "when dest is close to the inverse of the source (in the code: b < 1e-6 a), not the exact minimal "
             "rotation",
             "OGRE/OgreVector.h:228-231: If you call this with a dest vector that is close to the inverse of this "
             "vector, we will rotate 180 degrees around the 'fallbackAxis' (if specified, or a generated axis if "
             "not) since in this case ANY axis of rotation is valid."}};
  }
};

// Euler conventions. Established numerically (50 random angle triples in [−1.4, 1.4] per
// function, the matrix from FromEulerAnglesABC compared entry-wise with orient::matrix_from_euler
// for all 24 orient sequences and all 6 angle permutations, agreement to 1e-6 in float): each of
// the 6 functions matches exactly two (sequence, permutation) pairs, orient's INTRINSIC a-b-c with
// the angles in argument order and (by construction the same rotation) extrinsic c-b-a with the
// angles reversed; ToEulerAnglesABC returned true and the same three angles (to 1.2e-7) for all of
// them, and false on the exact lock matrices (middle angle ±π/2), with the third angle 0. This
// agrees with the matrices of OgreMatrix3.h:38-51 (active axis rotations) multiplied in the order
// of the name. (At the lock, the first angle OGRE returns is right for XYZ, YZX, ZXY and for ZYX
// at +π/2 only; near the lock the flag stays clear and the rotation is lost: library defects,
// not corrected here — see the adapter test.)
//
// The 7th convention is Quaternion::getPitch/getYaw/getRoll(reprojectAxis = false)
// (OgreQuaternion.h:237-259: "the rotation around X/Y/Z axis that could be used to implement the
// quaternion using some non-intuitive order"): probed on 1000 random triples, (pitch, yaw, roll)
// are orient's EXTRINSIC x-y-z angles in that order (max error 1e-6 in float), i.e. intrinsic
// z-y-x with (roll, yaw, pitch). OGRE has no inverse of these three getters; its own function for
// that rotation is Matrix3::FromEulerAnglesZYX(roll, yaw, pitch), which to_quat calls (with the
// angles reversed into its argument order). The getters have no lock flag. With reprojectAxis =
// true (the default) they are not an Euler decomposition and are not mapped.
template <class T>
std::vector<EulerConvention<T>> OgreBackend<T>::euler_conventions() {
  using ogre_detail::matrix3_pair;
  using orient::Axis;
  using M3 = Ogre::Matrix3;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  std::vector<EulerConvention<T>> out;
  out.push_back(matrix3_pair(EulerSequence::intrinsic(X, Y, Z), "XYZ", &M3::FromEulerAnglesXYZ, &M3::ToEulerAnglesXYZ));
  out.push_back(matrix3_pair(EulerSequence::intrinsic(X, Z, Y), "XZY", &M3::FromEulerAnglesXZY, &M3::ToEulerAnglesXZY));
  out.push_back(matrix3_pair(EulerSequence::intrinsic(Y, X, Z), "YXZ", &M3::FromEulerAnglesYXZ, &M3::ToEulerAnglesYXZ));
  out.push_back(matrix3_pair(EulerSequence::intrinsic(Y, Z, X), "YZX", &M3::FromEulerAnglesYZX, &M3::ToEulerAnglesYZX));
  out.push_back(matrix3_pair(EulerSequence::intrinsic(Z, X, Y), "ZXY", &M3::FromEulerAnglesZXY, &M3::ToEulerAnglesZXY));
  out.push_back(matrix3_pair(EulerSequence::intrinsic(Z, Y, X), "ZYX", &M3::FromEulerAnglesZYX, &M3::ToEulerAnglesZYX));
  {
    EulerConvention<T> c;
    c.sequence = EulerSequence::extrinsic(X, Y, Z);
    c.functions = "Ogre::Matrix3::FromEulerAnglesZYX(roll, yaw, pitch) + Quaternion::FromRotationMatrix, "
                  "Quaternion::getPitch/getYaw/getRoll(false)";
    c.to_quat = [](const EulerAngles<T>& e) {
      M3 m;
      m.FromEulerAnglesZYX(Ogre::Radian(e[2]), Ogre::Radian(e[1]), Ogre::Radian(e[0]));
      return ogre_detail::from_ogre(Ogre::Quaternion(m));
    };
    c.from_quat = [](const Quat<T>& q) {
      const Ogre::Quaternion o = ogre_detail::to_ogre(q);
      return EulerAngles<T>{{o.getPitch(false).valueRadians(), o.getYaw(false).valueRadians(),
                             o.getRoll(false).valueRadians()}};
    };
    // atan2 for pitch and roll, asin for yaw (OgreQuaternion.h:237-259 co-domain "-180 to 180"):
    // claimed canonical, so that the range law checks it.
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// Interpolators (OgreQuaternion.h:287-335). Traits from the documentation and the probed code:
//  * Slerp(t, p, q, shortestPath): "Slerp(0, A, B) = A, Slerp(1, A, B) = B", "performing the
//    interpolation at constant velocity" (OgreQuaternion.h:287-298): exact slerp claimed. With
//    shortestPath = false (the default) it follows the given sign (probed: toward −(90° about z)
//    the midpoint is 135° the long way), with true it negates q for p·q < 0. For |p·q| >= 1 − 1e-3
//    (msEpsilon) it returns the normalized lerp (probed): a unit result, held to exact slerp.
//  * nlerp(t, p, q, shortestPath): "Normalised linear interpolation ... commutative ...
//    non-constant velocity" (OgreQuaternion.h:320-333): p + t(q − p), normalized (probed), the
//    sign as for Slerp. Its exact-arithmetic counterpart is orient::nlerp with the same path
//    (the same blend (1 − t)p + t q'), evaluated in Reference precision.
//  * SlerpExtraSpins(t, p, q, iExtraSpins = 0) (OgreQuaternion.h:302-308): slerp along the given
//    sign (no shortest path, probed) plus iExtraSpins extra half-turns of the 4D angle; with 0
//    spins it claims to be Slerp. Other spin counts are not interpolations between p and q in the
//    catalogue's sense (they end at ±q after extra turns) and are not listed.
template <class T>
std::vector<Interpolator<T>> OgreBackend<T>::interpolators() {
  using ogre_detail::from_ogre;
  using ogre_detail::to_ogre;
  std::vector<Interpolator<T>> v;
  const InterpolatorTraits unit;  // unit, shortest path, symmetric, monotone, endpoints
  for (const bool shortest : {false, true}) {
    Interpolator<T> m;
    m.name = shortest ? "slerp_shortest" : "slerp";
    m.functions = shortest ? "Ogre::Quaternion::Slerp(t, p, q, shortestPath = true)"
                           : "Ogre::Quaternion::Slerp(t, p, q) (shortestPath = false, the default)";
    m.traits = unit;
    m.traits.shortest_path = shortest;
    m.traits.exact_slerp = true;
    m.fn = [shortest](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return from_ogre(Ogre::Quaternion::Slerp(t, to_ogre(p), to_ogre(q), shortest));
    };
    v.push_back(std::move(m));
  }
  for (const bool shortest : {false, true}) {
    Interpolator<T> m;
    m.name = shortest ? "nlerp_shortest" : "nlerp";
    m.functions = shortest ? "Ogre::Quaternion::nlerp(t, p, q, shortestPath = true)"
                           : "Ogre::Quaternion::nlerp(t, p, q) (shortestPath = false, the default)";
    m.traits = unit;
    m.traits.shortest_path = shortest;
    m.traits.linear_blend = true;
    m.fn = [shortest](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return from_ogre(Ogre::Quaternion::nlerp(t, to_ogre(p), to_ogre(q), shortest));
    };
    const orient::Path path = shortest ? orient::Path::shortest : orient::Path::as_given;
    m.exact = [path](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return orient::nlerp(p, q, t, path);
    };
    v.push_back(std::move(m));
  }
  {
    // Squad(t, p, a, b, q) with its inner controls at the end points (a = p, b = q) and the default
    // shortestPath = false: OgreQuaternion.cpp computes Slerp(2t(1 − t), Slerp(t, p, q, shortestPath),
    // Slerp(t, a, b)), whose two inner slerps are then the same Slerp(t, p, q) along the given sign, and
    // the outer slerp of two equal quaternions is that quaternion (its |dot| = 1 branch is the
    // normalized lerp). So it reduces to Slerp(t, p, q) as given: held to exact slerp, no shortest path
    // (probed in the adapter test). With shortestPath = true only the first inner slerp flips, and the
    // result is not an interpolation between p and q (not listed).
    Interpolator<T> m;
    m.name = "squad_endpoint_controls";
    m.functions = "Ogre::Quaternion::Squad(t, p, p, q, q) (shortestPath = false, the default)";
    m.traits = unit;
    m.traits.shortest_path = false;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return from_ogre(Ogre::Quaternion::Squad(t, to_ogre(p), to_ogre(p), to_ogre(q), to_ogre(q)));
    };
    v.push_back(std::move(m));
  }
  {
    Interpolator<T> m;
    m.name = "slerp_extra_spins_0";
    m.functions = "Ogre::Quaternion::SlerpExtraSpins(t, p, q, 0)";
    m.traits = unit;
    m.traits.shortest_path = false;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return from_ogre(Ogre::Quaternion::SlerpExtraSpins(t, to_ogre(p), to_ogre(q), 0));
    };
    v.push_back(std::move(m));
  }
  return v;
}

// Every public function of OGRE's math that takes or returns a rotation (backend.hpp, ApiFunction),
// read from the installed headers (paths under /usr/include: OgreQuaternion.h, OgreMatrix3.h,
// OgreMatrix4.h, OgreMath.h, OgreVector.h), plus the scene-graph entry points of OgreNode.h and
// OgreSceneNode.h. The Degree overloads are listed with the Radian ones they convert to.
template <class T>
std::vector<ApiFunction> OgreBackend<T>::api_functions() {
  const std::string q = "OGRE/OgreQuaternion.h:";
  const std::string m3 = "OGRE/OgreMatrix3.h:";
  const std::string m4 = "OGRE/OgreMatrix4.h:";
  const std::string scene = "needs a scene graph (a Node's orientation, composed with its parents')";
  std::vector<ApiFunction> v{
      {"Ogre::Quaternion::Quaternion(float fW, float fX, float fY, float fZ)", q + "69", "",
       "the component constructor: the adapter's conversion into OGRE, used by every capability"},
      {"Ogre::Quaternion::Quaternion(const Matrix3& rot)", q + "76", "",
       "calls FromRotationMatrix(rot) (OgreQuaternion.h:78): same code as from_matrix"},
      {"Ogre::Quaternion::Quaternion(const Radian& rfAngle, const Vector3& rkAxis)", q + "81", "",
       "calls FromAngleAxis(rfAngle, rkAxis) (OgreQuaternion.h:83): same code as from_axis_angle"},
      {"Ogre::Quaternion::Quaternion(const Vector3& xaxis, const Vector3& yaxis, const Vector3& zaxis)", q + "86", "",
       "calls FromAxes(xaxis, yaxis, zaxis) (OgreQuaternion.h:88)"},
      {"Ogre::Quaternion::Quaternion(const Vector3* akAxis)", q + "91", "",
       "calls FromAxes(akAxis) (OgreQuaternion.h:93)"},
      {"Ogre::Quaternion::FromRotationMatrix(const Matrix3& kRot)", q + "139", "from_matrix", ""},
      {"Ogre::Quaternion::ToRotationMatrix(Matrix3& kRot)", q + "140", "to_matrix", ""},
      {"Ogre::Quaternion::FromAngleAxis(const Radian& rfAngle, const Vector3& rkAxis)", q + "144", "from_axis_angle",
       ""},
      {"Ogre::Quaternion::ToAngleAxis(Radian& rfAngle, Vector3& rkAxis)", q + "145", "to_axis_angle", ""},
      {"Ogre::Quaternion::ToAngleAxis(Degree& dAngle, Vector3& rkAxis)", q + "146", "",
       "degrees wrapper of ToAngleAxis(Radian&, Vector3&) (OgreQuaternion.h:146-150)"},
      {"Ogre::Quaternion::FromAxes(const Vector3& xAxis, const Vector3& yAxis, const Vector3& zAxis) (and Vector3*)",
       q + "155", "",
       "builds the Matrix3 with the axes as columns and calls FromRotationMatrix (OgreQuaternion.cpp): a second "
       "from_matrix taking columns; FromRotationMatrix is the primary"},
      {"Ogre::Quaternion::ToAxes(Vector3& xAxis, Vector3& yAxis, Vector3& zAxis) (and Vector3*)", q + "158", "",
       "ToRotationMatrix, then its columns (OgreQuaternion.cpp): a second to_matrix giving columns"},
      {"Ogre::Quaternion::xAxis(), yAxis(), zAxis()", q + "163", "",
       "one column of the rotation matrix each (the images of the axes): parts of to_matrix, no capability of "
       "their own"},
      {"Ogre::Quaternion::operator+, operator-, operator*(float), operator*(float, Quaternion)", q + "183", "",
       "linear quaternion arithmetic, not a rotation operation: no capability"},
      {"Ogre::Quaternion::operator*(const Quaternion& rkQ)", q + "185", "multiply", ""},
      {"Ogre::Quaternion::operator-()", q + "194", "", "negation, the same rotation: no capability"},
      {"Ogre::Quaternion::Dot(const Quaternion& rkQ)", q + "206", "", "4D dot product: no capability"},
      {"Ogre::Quaternion::Norm()", q + "211", "", "the norm: no capability (normalise is mapped as normalize)"},
      {"Ogre::Quaternion::normalise()", q + "213", "normalize", ""},
      {"Ogre::Quaternion::Inverse()", q + "219", "inverse", ""},
      {"Ogre::Quaternion::UnitInverse()", q + "220", "conjugate", ""},
      {"Ogre::Quaternion::Exp()", q + "221", "from_rotation_vector", ""},
      {"Ogre::Quaternion::Log()", q + "222", "to_rotation_vector", ""},
      {"Ogre::Quaternion::operator*(const Vector3& rkVector)", q + "225", "rotate", ""},
      {"Ogre::Quaternion::getRoll(bool reprojectAxis = false)", q + "237", "euler.from_quat[extrinsic xyz]", ""},
      {"Ogre::Quaternion::getPitch(bool reprojectAxis = false)", q + "248", "euler.from_quat[extrinsic xyz]", ""},
      {"Ogre::Quaternion::getYaw(bool reprojectAxis = false)", q + "259", "euler.from_quat[extrinsic xyz]", ""},
      {"Ogre::Quaternion::getRoll(bool reprojectAxis = true), getPitch, getYaw (the default)", q + "237", "",
       "the angle of the reprojected local axis about one world axis (OgreQuaternion.h:227-236): each a separate "
       "projection, not the angles of one Euler decomposition, so no Euler law applies"},
      {"Ogre::Quaternion::equals(const Quaternion& rhs, const Radian& tolerance)", q + "265", "",
       "a comparison with a tolerance (acos(2 d^2 - 1) <= tolerance): no capability"},
      {"Ogre::Quaternion::orientationEquals(const Quaternion& other, float tolerance)", q + "281", "",
       "a comparison with a tolerance (1 - d^2 < tolerance): no capability"},
      {"Ogre::Quaternion::Slerp(Real fT, const Quaternion& rkP, const Quaternion& rkQ, bool shortestPath)", q + "299",
       "interpolate[slerp]", ""},
      {"Ogre::Quaternion::Slerp(..., shortestPath = true)", q + "299", "interpolate[slerp_shortest]", ""},
      {"Ogre::Quaternion::SlerpExtraSpins(Real fT, const Quaternion& rkP, const Quaternion& rkQ, int iExtraSpins)",
       q + "306", "interpolate[slerp_extra_spins_0]", ""},
      {"Ogre::Quaternion::Intermediate(rkQ0, rkQ1, rkQ2, rka, rkB)", q + "311", "",
       "computes squad's inner control points from three keys (OgreQuaternion.h:310-313): not an interpolation of "
       "(p, q, t); squad itself is mapped with endpoint controls"},
      {"Ogre::Quaternion::Squad(Real fT, rkP, rkA, rkB, rkQ, bool shortestPath)", q + "316",
       "interpolate[squad_endpoint_controls]", ""},
      {"Ogre::Quaternion::nlerp(Real fT, const Quaternion& rkP, const Quaternion& rkQ, bool shortestPath)", q + "334",
       "interpolate[nlerp]", ""},
      {"Ogre::Quaternion::nlerp(..., shortestPath = true)", q + "334", "interpolate[nlerp_shortest]", ""},
      {"Ogre::Quaternion::isNaN()", q + "347", "", "a NaN test: no capability"},
      {"Ogre::Matrix3::FromAxes(const Vector3& xAxis, const Vector3& yAxis, const Vector3& zAxis)", m3 + "119", "",
       "sets the three columns (OgreMatrix3.h:121-123): storage, no computation"},
      {"Ogre::Matrix3::operator*(const Matrix3& rkMatrix)", m3 + "148", "matrix_multiply", ""},
      {"Ogre::operator*(const Vector3& rkVector, const Matrix3& rkMatrix)", m3 + "152", "",
       "row vector times matrix, v^T M = M^T v: the inverse rotation; the column form is matrix_apply"},
      {"Ogre::Matrix3::Transpose(), transpose()", m3 + "162", "",
       "the transpose (the inverse of a rotation matrix): no capability inverts a matrix"},
      {"Ogre::Matrix3::Inverse(Matrix3& rkInverse, Real fTolerance), Inverse(Real), inverse()", m3 + "163", "",
       "general 3x3 inverse: no capability inverts a matrix"},
      {"Ogre::Matrix3::SingularValueDecomposition(Matrix3& rkL, Vector3& rkS, Matrix3& rkR)", m3 + "182", "",
       "an SVD, not a rotation: the nearest rotation L R^T would be the adapter's algorithm (nearest_rotation n/a)"},
      {"Ogre::Matrix3::SingularValueComposition(const Matrix3& rkL, const Vector3& rkS, const Matrix3& rkR)",
       m3 + "184", "", "L diag(S) R: the inverse of the SVD, no capability"},
      {"Ogre::Matrix3::orthonormalised()", m3 + "188", "orthonormalize", ""},
      {"Ogre::Matrix3::Orthonormalize() (deprecated)", m3 + "217", "",
       "*this = orthonormalised() (OgreMatrix3.h:217): same code as orthonormalize"},
      {"Ogre::Matrix3::QDUDecomposition(Matrix3& rkQ, Vector3& rkD, Vector3& rkU)", m3 + "220", "",
       "Gram-Schmidt QDU factorization (OgreMatrix3.cpp); its Q is a second orthonormalization, and "
       "orthonormalised() is the primary (the contract has one orthonormalize slot)"},
      {"Ogre::Matrix3::ToAngleAxis(Vector3& rkAxis, Radian& rfAngle)", m3 + "226", "",
       "the matrix form of Quaternion::ToAngleAxis (the primary, mapped as to_axis_angle); no capability takes "
       "a matrix to an axis-angle"},
      {"Ogre::Matrix3::ToAngleAxis(Vector3& rkAxis, Degree& rfAngle)", m3 + "227", "",
       "degrees wrapper of Matrix3::ToAngleAxis(Vector3&, Radian&)"},
      {"Ogre::Matrix3::FromAngleAxis(const Vector3& rkAxis, const Radian& fRadians)", m3 + "232", "",
       "the matrix form of Quaternion::FromAngleAxis (the primary, mapped as from_axis_angle); no capability "
       "takes an axis-angle to a matrix"},
      {"Ogre::Matrix3::EigenSolveSymmetric(Real afEigenvalue[3], Vector3 akEigenvector[3])", m3 + "256", "",
       "eigen-decomposition of a symmetric matrix: no capability"},
      {"Ogre::Matrix3::TensorProduct(const Vector3& rkU, const Vector3& rkV, Matrix3& rkProduct)", m3 + "259", "",
       "the outer product u v^T: no rotation"},
      {"Ogre::Matrix3::hasScale()", m3 + "263", "", "tests the column lengths against 1: no capability"},
      {"Ogre::operator*(const Matrix3& m, const Vector3& v)", m3 + "316", "matrix_apply", ""},
      {"Ogre::Math::lookRotation(const Vector3& direction, const Vector3& yaw)", m3 + "324", "",
       "a look-at basis (x = yaw x direction, y = direction x x, z = direction; OgreMatrix3.h:324-333): no look-at "
       "capability in backend.hpp"},
      {"Ogre::Math::makeViewMatrix(const Vector3& position, const Quaternion& orientation, const Affine3* "
       "reflectMatrix)",
       "OGRE/OgreMath.h:721", "",
       "the inverse of a camera's (position, orientation) with an optional reflection: a view matrix, no "
       "capability"},
      {"Ogre::TransformBaseReal::makeTransform(const Vector3& position, const Vector3& scale, const Quaternion& "
       "orientation)",
       m4 + "209", "transform_apply", ""},
      {"Ogre::TransformBaseReal::makeInverseTransform(const Vector3& position, const Vector3& scale, const "
       "Quaternion& orientation)",
       m4 + "216", "transform_inverse", ""},
      {"Ogre::Matrix4::Matrix4(const Matrix3& m3x3), Matrix4(const Quaternion& rot), operator=(const Matrix3&)",
       m4 + "248", "",
       "a 4x4 holder of Matrix3 (or of rot.ToRotationMatrix, OgreMatrix4.h:257-262): to_matrix's code in a 4x4"},
      {"Ogre::TransformBaseReal::linear(), set3x3Matrix(const Matrix3&)", m4 + "189", "",
       "read/write the upper 3x3: storage, no computation"},
      {"Ogre::TransformBaseReal::extract3x3Matrix(Matrix3&) (deprecated)", m4 + "196", "", "m3x3 = linear(): storage"},
      {"Ogre::TransformBaseReal::extractQuaternion() (deprecated)", m4 + "197", "",
       "Quaternion(linear()) (OgreMatrix4.h:197): same code as from_matrix"},
      {"Ogre::Affine3::Affine3(const Vector3& position, const Quaternion& orientation, const Vector3& scale)",
       m4 + "325", "transform_apply", ""},
      {"Ogre::Matrix4::inverse(), adjoint()", m4 + "314", "",
       "general 4x4 inverse / adjugate: no capability inverts a matrix (transform_inverse is makeInverseTransform)"},
      {"Ogre::Affine3::inverse()", m4 + "384", "",
       "the inverse of an affine 3x4 (compiled); a second function for transform_inverse, whose primary is "
       "makeInverseTransform (it takes orient's (position, scale, orientation) triple)"},
      {"Ogre::Affine3::decomposition(Vector3& position, Vector3& scale, Quaternion& orientation)", m4 + "388",
       "transform_compose", ""},
      {"Ogre::operator*(const Matrix4& m, const Matrix4& m2)", m4 + "497", "",
       "4x4 product: no capability composes 4x4 matrices (transform_compose uses the Affine3 product)"},
      {"Ogre::operator*(const Affine3& m, const Affine3& m2)", m4 + "522", "transform_compose", ""},
      {"Ogre::operator*(const Matrix4& m, const Vector3& v)", m4 + "550", "",
       "the projective form of the Affine3 product (divides by w): the transform_apply arithmetic plus a divide"},
      {"Ogre::operator*(const Affine3& m, const Vector3& v)", m4 + "563", "transform_apply", ""},
      {"Ogre::Vector3::getRotationTo(const Vector3& dest, const Vector3& fallbackAxis)", "OGRE/OgreVector.h:822",
       "rotation_between", ""},
      {"Ogre::Vector3::randomDeviant(const Radian& angle, const Vector3& up)", "OGRE/OgreVector.h:223", "",
       "a random rotation of the vector by angle about a random axis: not deterministic, no capability"},
      {"Ogre::Node::setOrientation(const Quaternion& q), getOrientation(), setOrientation(w, x, y, z)",
       "OGRE/OgreNode.h:257", "", scene},
      {"Ogre::Node::roll(const Radian& angle, TransformSpace relativeTo), pitch, yaw", "OGRE/OgreNode.h:410", "",
       scene},
      {"Ogre::Node::rotate(const Vector3& axis, const Radian& angle, TransformSpace relativeTo)", "OGRE/OgreNode.h:422",
       "", scene},
      {"Ogre::Node::rotate(const Quaternion& q, TransformSpace relativeTo)", "OGRE/OgreNode.h:426", "", scene},
      {"Ogre::Node::_getDerivedOrientation()", "OGRE/OgreNode.h:522", "", scene},
      {"Ogre::SceneNode::setDirection(const Vector3& vec, TransformSpace relativeTo, const Vector3& "
       "localDirectionVector)",
       "OGRE/OgreSceneNode.h:376", "", scene},
      {"Ogre::SceneNode::lookAt(const Vector3& targetPoint, TransformSpace relativeTo, const Vector3& "
       "localDirectionVector)",
       "OGRE/OgreSceneNode.h:384", "", scene},
  };
  // The six Matrix3 Euler pairs, one convention each (euler_conventions()).
  struct Pair {
    const char* abc;
    int from_line, to_line;
  };
  for (const Pair& p : {Pair{"XYZ", 249, 237}, Pair{"XZY", 250, 239}, Pair{"YXZ", 251, 241}, Pair{"YZX", 252, 243},
                        Pair{"ZXY", 253, 245}, Pair{"ZYX", 254, 247}}) {
    std::string seq = "intrinsic ";
    for (const char* c = p.abc; *c != '\0'; ++c) seq += static_cast<char>(*c - 'X' + 'x');
    const std::string abc(p.abc);
    v.push_back({"Ogre::Matrix3::FromEulerAngles" + abc + "(const Radian&, const Radian&, const Radian&)",
                 m3 + std::to_string(p.from_line), "euler.to_quat[" + seq + "]", ""});
    v.push_back({"Ogre::Matrix3::ToEulerAngles" + abc + "(Radian&, Radian&, Radian&)", m3 + std::to_string(p.to_line),
                 "euler.from_quat[" + seq + "]", ""});
  }
  // FromEulerAnglesZYX is also the to_quat of the 7th convention (extrinsic x-y-z, getPitch/Yaw/Roll).
  v.push_back({"Ogre::Matrix3::FromEulerAnglesZYX(roll, yaw, pitch) as extrinsic x-y-z", m3 + "254",
               "euler.to_quat[extrinsic xyz]", ""});
  return v;
}

}  // namespace orientcheck::backends
