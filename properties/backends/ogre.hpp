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
// Capabilities not defined (their properties are n/a): nearest_rotation (Matrix3 has an SVD and
// a QDU decomposition, but no function returning the nearest rotation), transforms (Matrix4 /
// Affine3 are matrices, not orient's (translation, rotation, uniform scale) triple; composing and
// decomposing them would be the adapter's algorithm, not OGRE's), and orient's bad-input behaviour.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <OgreMath.h>
#include <OgreMatrix3.h>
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

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();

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
            {"orthonormalize", "Ogre::Matrix3::orthonormalised()"}};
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

}  // namespace orientcheck::backends
