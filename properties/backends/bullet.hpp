// properties/backends/bullet.hpp — Bullet 3.24 LinearMath (libbullet-dev, /usr/include/bullet) as a
// backend.
//
// Evidence for every convention is the Bullet header cited (paths relative to
// /usr/include/bullet/LinearMath, Debian 3.24+dfsg-2) and, for the Euler functions, the numerical
// identification described at euler_conventions().
//
// Precision. btScalar is `float`, or `double` when BT_USE_DOUBLE_PRECISION is defined
// (btScalar.h:309-315). Debian ships BOTH builds: libLinearMath.so (float; bullet.pc has no
// define) and libLinearMath-float64.so (double; bullet-float64.pc and BulletConfig-float64.cmake
// pass -DBT_USE_DOUBLE_PRECISION; `nm -D` shows btPolarDecomposition(double, unsigned) there and
// (float, unsigned) in libLinearMath.so). The precision is a property of the translation unit,
// not a template parameter: BulletBackend<T> static_asserts T == btScalar, and
// backends/bullet.cmake compiles each precision's files with the matching definition.
// The two precisions must still live in ONE program (the conformance command links every
// catalogue), and Bullet does not allow that by itself: its classes and inline functions have the
// same mangled names in both precisions (btQuaternion::getAngle() const, operator*(const
// btQuaternion&, const btQuaternion&), ...: the linker keeps one precision's copy for both), and
// both libraries export the same polarDecompose(const btMatrix3x3&, btMatrix3x3&, btMatrix3x3&) (the
// dynamic linker binds both precisions' calls to one of them; a BT_USE_DOUBLE_PRECISION unit that
// reaches the float polarDecompose gets |u - R| = 2e307, measured). Hence:
//  * double: Bullet's headers are included normally and libLinearMath-float64.so is linked (for
//    polarDecompose, the one out-of-line function the adapter calls);
//  * float: Bullet's headers are included inside an unnamed namespace (below), so every Bullet
//    class and function of a float translation unit has internal linkage and cannot meet the
//    double ones; this works because every LinearMath function the float adapter calls is inline
//    (an out-of-line one would fail to link), and it is why the float backend has no
//    nearest_rotation (polarDecompose is out of line) and libLinearMath.so is NOT linked (its
//    polarDecompose would shadow the double one). The C headers Bullet includes are included first,
//    so that their guards keep them out of the namespace.
// Everything of the adapter itself is a template on T, so our own code cannot collide either.
//
// Conventions of Bullet, and how they are mapped:
//  * Quaternion argument order: btQuaternion.h:82 `btQuaternion(const btScalar& _x, const btScalar&
//    _y, const btScalar& _z, const btScalar& _w)`, real part LAST; storage m_floats[4] = x, y, z, w
//    (btQuadWord.h:119 `w() const { return m_floats[3]; }`). The adapter uses only that constructor
//    and the accessors x(), y(), z(), w(), so storage order cannot leak.
//  * Product: btQuaternion.h:632-718 operator*(q1, q2) (the scalar branch; BT_USE_SSE_IN_API and
//    BT_USE_NEON are not defined on Linux x86-64, btScalar.h:212-300) is x = q1.w q2.x + q1.x q2.w +
//    q1.y q2.z − q1.z q2.y, ..., w = q1.w q2.w − q1·q2: the Hamilton product (ij = k), so `a * b`
//    applies b first, as orient.
//  * Inverse: btQuaternion.h:497-506 inverse() returns (−x, −y, −z, w), the CONJUGATE, although it
//    is documented "Return the inverse of this quaternion": the inverse only of a unit quaternion.
//    Mapped as `inverse` (the function the library offers under that name), so the catalogue's
//    inverse laws for non-unit q show the difference. Bullet has no function named conjugate:
//    `conjugate` is not mapped.
//  * Vector rotation: quatRotate(rotation, v) (btQuaternion.h:925-937) is the sandwich
//    (rotation * v) * rotation.inverse() with Bullet's own products, i.e. Bullet has no closed
//    form: it is mapped as `rotate`, and `rotate_sandwich` is not mapped (there is no second,
//    independent q·p·q⁻¹ path in the library).
//  * Matrices: btMatrix3x3 stores rows, m_el[3] "each vector is a row of the matrix"
//    (btMatrix3x3.h:51); the nine-scalar constructor is "row major formatting" (btMatrix3x3.h:69).
//    setRotation(q) (btMatrix3x3.h:215-282) gives row 0 = (1 − 2(y² + z²), 2(xy − wz), 2(xz + wy)):
//    the active rotation of column vectors, orient::matrix_from_quat (it divides by |q|², so any
//    nonzero q gives a rotation). operator*(m, v) (btMatrix3x3.h:1214) is m·v with v a column
//    (rows dotted with v). So orient's m(r, c) = Bullet m_el[r][c], element by element.
//  * Axis-angle: btQuaternion(axis, angle) → setRotation (btQuaternion.h:108-115) = (cos(θ/2),
//    sin(θ/2)·axis/|axis|); getAngle() = 2 acos(w) in [0, 2π] (btQuaternion.h:468), getAxis() =
//    v / sqrt(1 − w²), or (1, 0, 0) when 1 − w² < 10 ε (btQuaternion.h:486-494). getAngle and getAxis
//    are the consistent pair (getAngleShortestPath, [0, π], would need the axis flipped for w < 0,
//    which Bullet does not offer).
//  * Angles are radians (btQuaternion.h:88 "(Radians)").
//  * Rotation vector: Bullet has no quaternion exp/log, but btTransformUtil::calculateVelocityQuaternion
//    (btTransformUtil.h:84-98, inline) returns the angular velocity that turns orn0 into orn1 in
//    timeStep: angVel = axis·angle/timeStep from calculateDiffAxisAngleQuaternion (btTransformUtil.h:
//    100-113: orn1 := orn0.nearest(orn1a), i.e. the hemisphere of orn0, dorn = orn1·orn0⁻¹, angle =
//    dorn.getAngle() = 2 acos(w), axis = dorn's vector part normalized, (1, 0, 0) below ε²), or 0 when
//    orn0 == orn1 exactly. With orn0 = identity and timeStep = 1 that is the logarithm map, the rotation
//    vector of q with length in [0, π]: mapped as to_rotation_vector. Its inverse direction,
//    integrateTransform (btTransformUtil.h:32-81, the exponential map of a time step), clamps the angle
//    to ANGULAR_MOTION_THRESHOLD = π/4 (btTransformUtil.h:19, 52-56: "limit the angular motion"), so it
//    is a physics integrator, not from_rotation_vector (listed in api_functions()).
// Not mapped: from_rotation_vector (see above), orthonormalize (no Gram–Schmidt
// of a btMatrix3x3; btModifiedGramSchmidt.h is for btReducedVector), transforms (btTransform has
// no scale; orient::Transform has a uniform scale), the angle functions (angle, angleShortestPath,
// getAngleShortestPath: no capability of the contract), nearest_rotation in float (see above), and
// btMatrix3x3::extractRotation (an inline iterative rotation extraction that needs a starting
// quaternion and stops at |ω| < 1e-9: measured 1e-9 off the polar factor in double and stuck at the
// start for a 180° rotation from the identity; polarDecompose is the library's polar
// decomposition, so it is the one mapped where it can be).
#pragma once

#if defined(BT_USE_DOUBLE_PRECISION)
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btPolarDecomposition.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btScalar.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btTransformUtil.h>
#include <LinearMath/btVector3.h>
#else
#if defined(BT_SCALAR_H)
#error "float Bullet: include backends/bullet.hpp before any Bullet header (it isolates them in an unnamed namespace)"
#endif
// Everything LinearMath/{btScalar,btMinMax,btAlignedAllocator,btVector3,btQuadWord,btQuaternion,
// btMatrix3x3,btTransform,btTransformUtil}.h include on Linux x86-64 (no SSE/NEON branch is active
// there, btScalar.h:212-300).
#include <assert.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
namespace {  // NOLINT(google-build-namespaces, cert-dcl59-cpp): internal linkage is the point (see above)
#include <LinearMath/btScalar.h>
#include <LinearMath/btVector3.h>
#include <LinearMath/btQuadWord.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btTransformUtil.h>
}  // namespace
#endif

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace bullet_detail {

// Every helper is a template on T (= btScalar): a non-template inline function whose signature
// does not spell T (e.g. Quat<T> from_bt(const btQuaternion&)) would have the same mangled name in
// a float and a double translation unit.

/// orient (w, x, y, z) → btQuaternion(x, y, z, w) (btQuaternion.h:82).
template <class T>
btQuaternion to_bt(const Quat<T>& q) {
  return btQuaternion(q.x, q.y, q.z, q.w);
}
/// btQuaternion → orient, through the accessors (btQuadWord.h:113-119).
template <class T>
Quat<T> from_bt(const btQuaternion& q) {
  return Quat<T>{q.w(), q.x(), q.y(), q.z()};
}
template <class T>
btVector3 to_bt(const Vec3<T>& v) {
  return btVector3(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_bt(const btVector3& v) {
  return Vec3<T>{v.x(), v.y(), v.z()};
}
/// orient's row-major m(r, c) → btMatrix3x3's "row major formatting" constructor (btMatrix3x3.h:69-77).
template <class T>
btMatrix3x3 to_bt(const Mat3<T>& a) {
  const auto& m = a.m;
  return btMatrix3x3(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);
}
/// getRow(r) is row r (btMatrix3x3.h:149): orient m(r, c) = getRow(r)[c].
template <class T>
Mat3<T> from_bt(const btMatrix3x3& b) {
  Mat3<T> a;
  for (int r = 0; r < 3; ++r) {
    const btVector3& row = b.getRow(r);
    const auto i = static_cast<std::size_t>(r);
    a.m[i][0] = row.x();
    a.m[i][1] = row.y();
    a.m[i][2] = row.z();
  }
  return a;
}
/// A rotation matrix's quaternion by btMatrix3x3::getRotation (btMatrix3x3.h:420-520).
template <class T>
Quat<T> quat_of(const btMatrix3x3& m) {
  btQuaternion q;
  m.getRotation(q);
  return from_bt<T>(q);
}

template <class T>
EulerConvention<T> convention(EulerSequence s, std::string functions,
                              std::function<Quat<T>(const EulerAngles<T>&)> to_quat,
                              std::function<EulerAngles<T>(const Quat<T>&)> from_quat, bool canonical_ranges) {
  EulerConvention<T> c;
  c.sequence = s;
  c.functions = std::move(functions);
  c.to_quat = std::move(to_quat);
  c.from_quat = std::move(from_quat);
  c.canonical_ranges = canonical_ranges;
  c.reports_gimbal_lock = false;  // no Bullet Euler getter reports lock
  return c;
}

}  // namespace bullet_detail

template <class T>
struct BulletBackend {
  static_assert(std::is_same_v<T, btScalar>,
                "Bullet computes in btScalar only: float, or double with BT_USE_DOUBLE_PRECISION (set by "
                "backends/bullet.cmake together with the matching libLinearMath)");
  using scalar = T;
  static constexpr std::string_view name = "bullet";
  /// btScalar.h:28-33: BT_BULLET_VERSION / btGetVersion() = 100 major + minor (324).
  static std::string version() {
    const int v = btGetVersion();
    return std::to_string(v / 100) + "." + std::to_string(v % 100);
  }

  // btQuaternion.h:632 operator*(q1, q2): Hamilton (see the header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return bullet_detail::from_bt<T>(bullet_detail::to_bt(a) * bullet_detail::to_bt(b));
  }
  // btQuaternion.h:497 inverse(): (−x, −y, −z, w), the conjugate (the inverse of unit q only).
  static Quat<T> inverse(const Quat<T>& q) { return bullet_detail::from_bt<T>(bullet_detail::to_bt(q).inverse()); }
  // btQuaternion.h:442 normalized(): *this / length() (no zero guard; btAssert is compiled out).
  static Quat<T> normalize(const Quat<T>& q) { return bullet_detail::from_bt<T>(bullet_detail::to_bt(q).normalized()); }
  // btQuaternion.h:925 quatRotate(rotation, v) = (rotation * v) * rotation.inverse().
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return bullet_detail::from_bt<T>(quatRotate(bullet_detail::to_bt(q), bullet_detail::to_bt(p)));
  }
  // btMatrix3x3.h:61 btMatrix3x3(q) → setRotation (btMatrix3x3.h:215); btMatrix3x3.h:420 getRotation.
  static Mat3<T> to_matrix(const Quat<T>& q) { return bullet_detail::from_bt<T>(btMatrix3x3(bullet_detail::to_bt(q))); }
  static Quat<T> from_matrix(const Mat3<T>& m) { return bullet_detail::quat_of<T>(bullet_detail::to_bt(m)); }
  // btMatrix3x3.h:1264 operator*(m1, m2) (row i of m1 times the columns of m2), 1214 operator*(m, v).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return bullet_detail::from_bt<T>(bullet_detail::to_bt(a) * bullet_detail::to_bt(b));
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return bullet_detail::from_bt<T>(bullet_detail::to_bt(a) * bullet_detail::to_bt(v));
  }
  // btQuaternion.h:89 btQuaternion(axis, angle) → setRotation: sin(θ/2)/|axis| · axis, cos(θ/2).
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return bullet_detail::from_bt<T>(btQuaternion(bullet_detail::to_bt(axis), angle));
  }
  // btQuaternion.h:468 getAngle() = 2 acos(w) ∈ [0, 2π], btQuaternion.h:486 getAxis().
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const btQuaternion b = bullet_detail::to_bt(q);
    return AxisAngle<T>{bullet_detail::from_bt<T>(b.getAxis()), b.getAngle()};
  }
  // btQuaternion.h:939 shortestArcQuat(v0, v1) requires normalized inputs ("make sure v0,v1 are
  // normalized", Game Programming Gems 2.10: the half-way formula; for v0·v1 < −1 + ε a 180° turn
  // about btPlaneSpace1's normal). Bullet's own shortestArcQuatNormalize2(v0&, v1&)
  // (btQuaternion.h:958) normalizes its (copied) arguments in place with btVector3::normalize()
  // first, so the adapter calls that one and does no pre-processing of its own.
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    btVector3 v0 = bullet_detail::to_bt(a), v1 = bullet_detail::to_bt(b);
    return bullet_detail::from_bt<T>(shortestArcQuatNormalize2(v0, v1));
  }
  // btTransformUtil.h:84 calculateVelocityQuaternion(pos0, pos1, orn0 = identity, orn1 = q, timeStep = 1,
  // linVel, angVel): angVel = axis·angle of q.nearest-to-identity (the header comment); the positions are
  // zero and linVel is dropped.
  static Vec3<T> to_rotation_vector(const Quat<T>& q) {
    const btVector3 zero(T(0), T(0), T(0));
    btVector3 lin_vel, ang_vel;
    btTransformUtil::calculateVelocityQuaternion(zero, zero, btQuaternion::getIdentity(), bullet_detail::to_bt(q), T(1),
                                                 lin_vel, ang_vel);
    return bullet_detail::from_bt<T>(ang_vel);
  }
#if defined(BT_USE_DOUBLE_PRECISION)
  // btPolarDecomposition.h: polarDecompose(a, u, h), out of line in libLinearMath-float64: A = U H
  // with U orthogonal (the nearest orthogonal matrix in Frobenius norm, a rotation when det A > 0)
  // and H symmetric positive definite; default convergence tolerance 1e-4 and 16 iterations
  // (btPolarDecomposition(btScalar tolerance = 0.0001, unsigned maxIterations = 16)). U is returned;
  // the iteration count (16 = not converged) is dropped, as the contract has no place for it.
  static Mat3<T> nearest_rotation(const Mat3<T>& m) {
    btMatrix3x3 u, h;
    (void)polarDecompose(bullet_detail::to_bt(m), u, h);
    return bullet_detail::from_bt<T>(u);
  }
#endif  // float: no nearest_rotation (polarDecompose is out of line; see the header comment)

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The Bullet function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    std::map<std::string, std::string> f{{"multiply", "operator*(const btQuaternion&, const btQuaternion&)"},
            {"inverse", "btQuaternion::inverse() (returns the conjugate)"},
            {"normalize", "btQuaternion::normalized()"},
            {"rotate", "quatRotate(btQuaternion, btVector3)"},
            {"to_matrix", "btMatrix3x3(const btQuaternion&) (setRotation)"},
            {"from_matrix", "btMatrix3x3::getRotation(btQuaternion&)"},
            {"matrix_multiply", "operator*(const btMatrix3x3&, const btMatrix3x3&)"},
            {"matrix_apply", "operator*(const btMatrix3x3&, const btVector3&)"},
            {"from_axis_angle", "btQuaternion(const btVector3& axis, const btScalar& angle)"},
            {"to_axis_angle", "btQuaternion::getAngle(), btQuaternion::getAxis()"},
            {"rotation_between",
             "shortestArcQuatNormalize2(btVector3&, btVector3&) (normalizes, then shortestArcQuat)"},
            {"to_rotation_vector",
             "btTransformUtil::calculateVelocityQuaternion(0, 0, identity, q, 1, linVel, angVel) (angVel = "
             "axis * angle of calculateDiffAxisAngleQuaternion)"}};
#if defined(BT_USE_DOUBLE_PRECISION)
    f["nearest_rotation"] = "polarDecompose(const btMatrix3x3&, btMatrix3x3& u, btMatrix3x3& h) (u)";
#endif
    return f;
  }

  /// The conventions Bullet documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include). Considered and not declared, because
  /// Bullet does not document them or they do not differ from orient's: inverse() being the
  /// conjugate (documented only as "Return the inverse of this quaternion", btQuaternion.h:496);
  /// getAxis()'s (1, 0, 0) near the identity ("// Arbitrary", btQuaternion.h:491: orient's axis at
  /// the identity too); shortestArcQuat's "just pick any vector that is orthogonal to v0"
  /// (btQuaternion.h:949: any half turn about an axis ⟂ v0 is what orient's contract accepts); the
  /// Euler getters (no range or lock handling documented, btQuaternion.h:157-160,
  /// btMatrix3x3.h:522-525, 548-552).
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"axis_angle.angle_range",
             "getAngle() = 2 acos(w) returns the angle in [0, 2pi]: q and -q give t and 2pi - t",
             "bullet/LinearMath/btQuaternion.h:467: Return the angle [0, 2Pi] of rotation represented by this "
             "quaternion"}};
  }
};

// Euler conventions. Each mapping was established numerically, in float and in double (throwaway
// program, 50 random angle triples in (−1.4, 1.4)³ against all 24 orient sequences × 6 angle
// permutations; rotation agreement to 2e-5 in float and 1e-12 in double; the only matches are the
// one listed and its equivalent in the other frame with the angles reversed), then the getter
// was checked to invert the setter (20000 uniform rotations: to_quat(from_quat(q)) = q, and
// from_quat(to_quat(a)) = a away from lock). The formulas in the cited source agree:
//  * btQuaternion::setEuler(yaw, pitch, roll) (btQuaternion.h:120-135, also the btQuaternion(yaw,
//    pitch, roll) constructor, btQuaternion.h:97, unless BT_EULER_DEFAULT_ZYX, which this adapter
//    does not define): "yaw around Y, pitch around X, roll around Z", R = Ry(yaw)·Rx(pitch)·Rz(roll):
//    orient's INTRINSIC y-x-z with (yaw, pitch, roll). Bullet has no getter for it (from_quat empty).
//  * btQuaternion::setEulerZYX(yawZ, pitchY, rollX) (btQuaternion.h:140) and getEulerZYX(yawZ,
//    pitchY, rollX) (btQuaternion.h:161-196): R = Rz(yaw)·Ry(pitch)·Rx(roll), INTRINSIC z-y-x with
//    (yaw, pitch, roll). The getter uses asin for pitch and atan2 for the others (orient's ranges),
//    but treats sin(pitch) = −2(xz − wy) beyond ±0.99999 as lock: pitch := ±π/2, roll := 0, yaw :=
//    2 atan2(∓x, ±y) (which can leave (−π, π]); canonical_ranges is claimed, so the laws show it.
//  * btMatrix3x3::setEulerYPR(yaw, pitch, roll) (btMatrix3x3.h:289, = setEulerZYX(roll, pitch,
//    yaw)) and getEulerYPR(yaw, pitch, roll) (btMatrix3x3.h:526-546). Both are documented "around
//    YXZ" / "yaw about Y axis", but the code is R = Rz(yaw)·Ry(pitch)·Rx(roll) (yaw = atan2(m10,
//    m00), pitch = asin(−m20), roll = atan2(m21, m22)): INTRINSIC z-y-x with (yaw, pitch, roll), as
//    measured. At |pitch| == π/2 exactly the getter shifts yaw and roll by ±π (stays in (−π, π]).
//  * btMatrix3x3::setEulerZYX(eulerX, eulerY, eulerZ) (btMatrix3x3.h:303-320, "a vector is first
//    rotated about X then Y and then Z") is R = Rz(eulerZ)·Ry(eulerY)·Rx(eulerX): orient's EXTRINSIC
//    x-y-z with the arguments in their order (X, Y, Z). Its getter getEulerZYX(yaw, pitch, roll,
//    solution_number) (btMatrix3x3.h:553-617) returns yaw about Z, pitch about Y, roll about X, so in
//    orient's order the angles are (roll, pitch, yaw). Solution 1 has pitch = −asin(m20) ∈ [−π/2,
//    π/2] and atan2 outer angles (canonical); solution 2 is the twin (pitch π − pitch₁ ∈ [π/2,
//    3π/2], outer angles shifted by π): listed separately with canonical_ranges = false. At |m20| >=
//    1 (exactly) both take a lock branch (btMatrix3x3.h:567-588) that sets pitch = +π/2 for m20 > 0
//    although m20 = −sin(pitch), and roll = ±π/2 + atan2(m00, m02): a different rotation (the laws
//    show it; the adapter passes the result on unchanged).
// Going through btMatrix3x3 (the last three): a quaternion becomes a matrix by btMatrix3x3(q) and
// back by getRotation, the library's own conversions (to_matrix / from_matrix above).
template <class T>
std::vector<EulerConvention<T>> BulletBackend<T>::euler_conventions() {
  namespace bd = bullet_detail;
  using orient::Axis;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  std::vector<EulerConvention<T>> out;
  out.push_back(bd::convention<T>(
      EulerSequence::intrinsic(Y, X, Z), "btQuaternion::setEuler(yaw, pitch, roll) (= btQuaternion(yaw, pitch, roll))",
      [](const EulerAngles<T>& a) {
        btQuaternion q;
        q.setEuler(a[0], a[1], a[2]);
        return bd::from_bt<T>(q);
      },
      {}, true));
  out.push_back(bd::convention<T>(
      EulerSequence::intrinsic(Z, Y, X), "btQuaternion::setEulerZYX(yawZ, pitchY, rollX), btQuaternion::getEulerZYX",
      [](const EulerAngles<T>& a) {
        btQuaternion q;
        q.setEulerZYX(a[0], a[1], a[2]);
        return bd::from_bt<T>(q);
      },
      [](const Quat<T>& q) {
        T yaw(0), pitch(0), roll(0);
        bd::to_bt(q).getEulerZYX(yaw, pitch, roll);
        return EulerAngles<T>{{yaw, pitch, roll}};
      },
      true));
  out.push_back(bd::convention<T>(
      EulerSequence::intrinsic(Z, Y, X),
      "btMatrix3x3::setEulerYPR(yaw, pitch, roll) + getRotation, btMatrix3x3(q).getEulerYPR(yaw, pitch, roll)",
      [](const EulerAngles<T>& a) {
        btMatrix3x3 m;
        m.setEulerYPR(a[0], a[1], a[2]);
        return bd::quat_of<T>(m);
      },
      [](const Quat<T>& q) {
        T yaw(0), pitch(0), roll(0);
        btMatrix3x3(bd::to_bt(q)).getEulerYPR(yaw, pitch, roll);
        return EulerAngles<T>{{yaw, pitch, roll}};
      },
      true));
  for (const unsigned solution : {1U, 2U}) {
    out.push_back(bd::convention<T>(
        EulerSequence::extrinsic(X, Y, Z),
        "btMatrix3x3::setEulerZYX(eulerX, eulerY, eulerZ) + getRotation, btMatrix3x3(q).getEulerZYX(yaw, pitch, "
        "roll, solution_number = " +
            std::to_string(solution) + ") as (roll, pitch, yaw)",
        [](const EulerAngles<T>& a) {
          btMatrix3x3 m;
          m.setEulerZYX(a[0], a[1], a[2]);
          return bd::quat_of<T>(m);
        },
        [solution](const Quat<T>& q) {
          T yaw(0), pitch(0), roll(0);
          btMatrix3x3(bd::to_bt(q)).getEulerZYX(yaw, pitch, roll, solution);
          return EulerAngles<T>{{roll, pitch, yaw}};
        },
        solution == 1U));
  }
  return out;
}

// Interpolator: btQuaternion::slerp(q, t) (btQuaternion.h:577-606; the free slerp(q1, q2, t),
// btQuaternion.h:919, calls it). Documented "If t = 0 the result is this, if t=1 the result is q
// ... constant velocity". It takes the short way: for p·q < 0 it uses sin(−tθ) as q's weight with
// θ = acos|p·q| (btQuaternion.h:588-594), i.e. it interpolates towards −q (shortest_path = true).
// The weights are sin((1 − t)θ)/sin θ and sin(tθ)/sin θ, exact slerp for unit inputs (normalizes,
// exact_slerp, symmetric, monotone, endpoints). When |p·q| >= 1 − ε it returns p itself for every t
// (btQuaternion.h:602-605): the laws are left to show what that costs at t = 1.
template <class T>
std::vector<Interpolator<T>> BulletBackend<T>::interpolators() {
  namespace bd = bullet_detail;
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = "btQuaternion::slerp(q, t) (= slerp(q1, q2, t))";
  m.traits = InterpolatorTraits{};
  m.traits.exact_slerp = true;  // claims slerp; no Reference-precision twin (allowance: rounding only)
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    return bd::from_bt<T>(bd::to_bt(p).slerp(bd::to_bt(q), t));
  };
  return {m};
}

// Every public LinearMath function that takes or returns a rotation (backend.hpp, ApiFunction), read
// from the installed headers (paths under /usr/include; grep of btQuaternion.h, btMatrix3x3.h,
// btTransform.h, btTransformUtil.h, btPolarDecomposition.h, btVector3.h). Serialization, the SIMD
// constructors and the plain accessors (x(), getRow(), ...) are storage, not rotation functions, and
// are not listed; the btMatrix3x3/btTransform members that never touch the rotation part (setOrigin,
// scaled, absolute, cofac, ...) neither.
template <class T>
std::vector<ApiFunction> BulletBackend<T>::api_functions() {
  const std::string q = "bullet/LinearMath/btQuaternion.h:";
  const std::string m = "bullet/LinearMath/btMatrix3x3.h:";
  const std::string tr = "bullet/LinearMath/btTransform.h:";
  const std::string tu = "bullet/LinearMath/btTransformUtil.h:";
  const std::string pd = "bullet/LinearMath/btPolarDecomposition.h:";
  const std::string no_scale =
      "btTransform is a rigid transform without scale; orient::Transform's uniform scale, which the transform "
      "laws generate, has no counterpart (transform laws n/a)";
  std::vector<ApiFunction> v{
      {"btQuaternion(const btScalar& x, y, z, w)", q + "82", "",
       "the component constructor: the adapter's conversion into Bullet, used by every capability"},
      {"btQuaternion(const btVector3& axis, const btScalar& angle)", q + "89", "from_axis_angle", ""},
      {"btQuaternion(const btScalar& yaw, pitch, roll)", q + "97", "",
       "calls setEuler(yaw, pitch, roll) (btQuaternion.h:99-100; BT_EULER_DEFAULT_ZYX is not defined): same "
       "code as euler.to_quat[intrinsic yxz]"},
      {"btQuaternion::setRotation(const btVector3& axis, const btScalar& angle)", q + "108", "",
       "what the (axis, angle) constructor calls (btQuaternion.h:91): same code as from_axis_angle"},
      {"btQuaternion::setEuler(yaw, pitch, roll)", q + "120", "euler.to_quat[intrinsic yxz]", ""},
      {"btQuaternion::setEulerZYX(yawZ, pitchY, rollX)", q + "140", "euler.to_quat[intrinsic zyx]", ""},
      {"btQuaternion::getEulerZYX(yawZ, pitchY, rollX)", q + "161", "euler.from_quat[intrinsic zyx]", ""},
      {"btQuaternion::operator+=, operator-=, operator+, operator-, operator*(btScalar), operator/(btScalar)",
       q + "200", "", "linear quaternion arithmetic, not a rotation operation: no capability"},
      {"btQuaternion::operator*=(const btQuaternion&)", q + "254", "",
       "in-place twin of operator*(q1, q2) with the same Hamilton formula (btQuaternion.h:254-336); the free "
       "operator* is the one mapped as multiply"},
      {"btQuaternion::dot(const btQuaternion&)", q + "337", "",
       "4D dot product (used inside slerp and nearest); no capability"},
      {"btQuaternion::length(), length2()", q + "364", "",
       "the norm; no capability (normalize is mapped to normalized())"},
      {"btQuaternion::safeNormalize()", q + "374", "",
       "in-place normalize() only when length2() > SIMD_EPSILON (btQuaternion.h:376-380), else unchanged: "
       "a guarded twin of normalized(), which is the primary (the contract has one normalize slot)"},
      {"btQuaternion::normalize()", q + "385", "",
       "the in-place form of normalized() (which is *this / length()), same arithmetic"},
      {"btQuaternion::normalized()", q + "442", "normalize", ""},
      {"btQuaternion::angle(const btQuaternion&)", q + "448", "",
       "half the 4D angle between two quaternions (acos of the dot): no capability returns an angle between "
       "rotations"},
      {"btQuaternion::angleShortestPath(const btQuaternion&)", q + "457", "",
       "the 4D angle between two quaternions taking the shorter sign: no capability"},
      {"btQuaternion::getAngle()", q + "468", "to_axis_angle", ""},
      {"btQuaternion::getAngleShortestPath()", q + "475", "",
       "angle in [0, pi] without a matching axis (getAxis is not flipped for w < 0): the consistent pair for "
       "to_axis_angle is getAngle/getAxis"},
      {"btQuaternion::getAxis()", q + "486", "to_axis_angle", ""},
      {"btQuaternion::inverse()", q + "497", "inverse", ""},
      {"btQuaternion::operator-()", q + "540", "", "negation, the same rotation: no capability"},
      {"btQuaternion::farthest(const btQuaternion&)", q + "552", "",
       "picks the sign of qd farther from *this (a hemisphere choice, no rotation computed): no capability"},
      {"btQuaternion::nearest(const btQuaternion&)", q + "563", "",
       "picks the sign of qd nearer to *this; used inside to_rotation_vector's calculateDiffAxisAngleQuaternion; "
       "no capability of its own"},
      {"btQuaternion::slerp(const btQuaternion& q, const btScalar& t)", q + "577", "interpolate[slerp]", ""},
      {"btQuaternion::getIdentity()", q + "608", "", "a constant (0, 0, 0, 1)"},
      {"operator*(const btQuaternion& q1, const btQuaternion& q2)", q + "633", "multiply", ""},
      {"operator*(const btQuaternion& q, const btVector3& w)", q + "721", "",
       "q * (w, 0), half of quatRotate's sandwich (btQuaternion.h:931): covered by rotate"},
      {"operator*(const btVector3& w, const btQuaternion& q)", q + "804", "",
       "(w, 0) * q: the product with a pure quaternion on the left; no capability (quatRotate uses the other "
       "order)"},
      {"dot(const btQuaternion&, const btQuaternion&)", q + "888", "", "free form of btQuaternion::dot"},
      {"length(const btQuaternion&)", q + "895", "", "free form of btQuaternion::length"},
      {"btAngle(const btQuaternion&, const btQuaternion&)", q + "902", "", "free form of btQuaternion::angle"},
      {"inverse(const btQuaternion&)", q + "909", "", "free form of btQuaternion::inverse(), same code"},
      {"slerp(const btQuaternion& q1, const btQuaternion& q2, const btScalar& t)", q + "920", "",
       "calls q1.slerp(q2, t) (btQuaternion.h:921): same code as interpolate[slerp]"},
      {"quatRotate(const btQuaternion& rotation, const btVector3& v)", q + "926", "rotate", ""},
      {"shortestArcQuat(const btVector3& v0, const btVector3& v1)", q + "940", "",
       "requires normalized inputs (\"make sure v0,v1 are normalized\"); shortestArcQuatNormalize2 normalizes "
       "and calls it (btQuaternion.h:958-962), and that one is mapped as rotation_between"},
      {"shortestArcQuatNormalize2(btVector3& v0, btVector3& v1)", q + "959", "rotation_between", ""},
      {"btMatrix3x3(const btQuaternion& q)", m + "61", "to_matrix", ""},
      {"btMatrix3x3(const btScalar& xx, xy, xz, yx, ...) (nine scalars, row major)", m + "70", "",
       "the element constructor: the adapter's conversion into Bullet"},
      {"btMatrix3x3::operator*=(const btMatrix3x3&)", m + "174", "",
       "in-place matrix product, the same row-by-column sums as operator*(m1, m2) (mapped as matrix_multiply)"},
      {"btMatrix3x3::setFromOpenGLSubMatrix(const btScalar*), getOpenGLSubMatrix(btScalar*)", m + "188", "",
       "column-major storage input/output: no computation"},
      {"btMatrix3x3::setRotation(const btQuaternion& q)", m + "215", "",
       "what btMatrix3x3(q) calls (btMatrix3x3.h:61): same code as to_matrix"},
      {"btMatrix3x3::setEulerYPR(yaw, pitch, roll)", m + "289", "euler.to_quat[intrinsic zyx #2]", ""},
      {"btMatrix3x3::setEulerZYX(eulerX, eulerY, eulerZ)", m + "303", "euler.to_quat[extrinsic xyz]; euler.to_quat[extrinsic xyz #2]", ""},
      {"btMatrix3x3::getIdentity(), setIdentity()", m + "350", "", "a constant"},
      {"btMatrix3x3::getRotation(btQuaternion& q)", m + "420", "from_matrix", ""},
      {"btMatrix3x3::getEulerYPR(yaw, pitch, roll)", m + "526", "euler.from_quat[intrinsic zyx #2]", ""},
      {"btMatrix3x3::getEulerZYX(yaw, pitch, roll, solution_number)", m + "553", "euler.from_quat[extrinsic xyz]; euler.from_quat[extrinsic xyz #2]",
       ""},
      {"btMatrix3x3::transpose()", m + "641", "",
       "the transpose (the inverse of a rotation matrix): no capability inverts a matrix"},
      {"btMatrix3x3::inverse()", m + "643", "",
       "general 3x3 inverse by cofactors (btMatrix3x3.h:1093-1103): no capability inverts a matrix"},
      {"btMatrix3x3::transposeTimes(const btMatrix3x3&), timesTranspose(const btMatrix3x3&)", m + "666", "",
       "A^T B and A B^T, products with an inverse rotation: no capability"},
      {"btMatrix3x3::tdotx(const btVector3&), tdoty, tdotz", m + "669", "",
       "column dot products, the pieces of v * m (operator*(v, m)): no capability of their own"},
      {"btMatrix3x3::extractRotation(btQuaternion& q, btScalar tolerance, int maxIter)", m + "688", "",
       "iterative rotation extraction that refines a caller-supplied start quaternion and stops at "
       "|omega| < 1e-9; second function for nearest_rotation, whose primary is polarDecompose (header comment: "
       "1e-9 off the polar factor in double, stuck at the start for a half turn from the identity)"},
      {"btMatrix3x3::diagonalize(btMatrix3x3& rot, btScalar threshold, int maxSteps)", m + "716", "",
       "Jacobi eigen-decomposition of a SYMMETRIC matrix, rot its eigenvector rotation: no capability"},
      {"operator*(const btMatrix3x3& m, const btVector3& v)", m + "1215", "matrix_apply", ""},
      {"operator*(const btVector3& v, const btMatrix3x3& m)", m + "1225", "",
       "row vector times matrix, v^T m = m^T v: the inverse rotation; the column form is matrix_apply"},
      {"operator*(const btMatrix3x3& m1, const btMatrix3x3& m2)", m + "1265", "matrix_multiply", ""},
      {"btMultTransposeLeft(const btMatrix3x3& m1, const btMatrix3x3& m2)", m + "1350", "",
       "m1^T m2, a product with an inverse rotation: no capability"},
      {"btTransform(const btQuaternion& q, const btVector3& c)", tr + "43", "", no_scale},
      {"btTransform(const btMatrix3x3& b, const btVector3& c)", tr + "53", "", no_scale},
      {"btTransform::mult(const btTransform&, const btTransform&), operator*=(const btTransform&), "
       "operator*(const btTransform&)",
       tr + "77", "", no_scale},
      {"btTransform::operator()(const btVector3&), operator*(const btVector3&)", tr + "91", "",
       no_scale + "; the rotation part is m_basis * x (btTransform.h:93), matrix_apply's code"},
      {"btTransform::operator*(const btQuaternion& q)", tr + "103", "",
       "getRotation() * q (btTransform.h:105): from_matrix then multiply, both mapped"},
      {"btTransform::getRotation()", tr + "119", "",
       "m_basis.getRotation(q) (btTransform.h:122): same code as from_matrix"},
      {"btTransform::setFromOpenGLMatrix(const btScalar*), getOpenGLMatrix(btScalar*)", tr + "128", "",
       "column-major 4x4 storage input/output: no computation"},
      {"btTransform::invXform(const btVector3&)", tr + "152", "", no_scale},
      {"btTransform::setRotation(const btQuaternion& q)", tr + "161", "",
       "m_basis.setRotation(q) (btTransform.h:163): same code as to_matrix"},
      {"btTransform::inverse()", tr + "183", "", no_scale},
      {"btTransform::inverseTimes(const btTransform&)", tr + "192", "", no_scale},
      {"btTransformUtil::integrateTransform(curTrans, linvel, angvel, timeStep, predictedTransform)", tu + "32", "",
       "a physics time-step integrator: the exponential map with the angle clamped to "
       "ANGULAR_MOTION_THRESHOLD = pi/4 (btTransformUtil.h:19, 52-56 \"limit the angular motion\"), so it is "
       "not from_rotation_vector for |r| > pi/4 by design"},
      {"btTransformUtil::calculateVelocityQuaternion(pos0, pos1, orn0, orn1, timeStep, linVel, angVel)",
       tu + "84", "to_rotation_vector", ""},
      {"btTransformUtil::calculateDiffAxisAngleQuaternion(orn0, orn1a, axis, angle)", tu + "100", "",
       "what calculateVelocityQuaternion calls (btTransformUtil.h:91): same code as to_rotation_vector"},
      {"btTransformUtil::calculateVelocity(transform0, transform1, timeStep, linVel, angVel)", tu + "115", "",
       "the matrix form of calculateVelocityQuaternion: calculateDiffAxisAngle (below), then axis * angle / "
       "timeStep"},
      {"btTransformUtil::calculateDiffAxisAngle(transform0, transform1, axis, angle)", tu + "124", "",
       "the relative rotation of two btTransforms through getRotation, normalize, getAngle and the vector part "
       "(btTransformUtil.h:126-139): the code of from_matrix and to_axis_angle, composed"},
      {"btPolarDecomposition::decompose(const btMatrix3x3& a, btMatrix3x3& u, btMatrix3x3& h)", pd + "39", "",
       "the class behind polarDecompose (btPolarDecomposition.h:67), which constructs it with the default "
       "tolerance and calls decompose: same code as the polarDecompose entry"},
      {"btVector3::rotate(const btVector3& wAxis, const btScalar angle)", "bullet/LinearMath/btVector3.h:352", "",
       "rotates this vector about a unit axis (Rodrigues' formula, btVector3.h:956-990): no capability takes "
       "(axis, angle, vector)"},
  };
#if defined(BT_USE_DOUBLE_PRECISION)
  v.push_back(
      {"polarDecompose(const btMatrix3x3& a, btMatrix3x3& u, btMatrix3x3& h)", pd + "67", "nearest_rotation", ""});
#else
  v.push_back({"polarDecompose(const btMatrix3x3& a, btMatrix3x3& u, btMatrix3x3& h)", pd + "67", "",
               "out of line in libLinearMath.so, which the float backend cannot link next to the double one "
               "(bullet.hpp header comment); mapped as nearest_rotation in double"});
#endif
  return v;
}

}  // namespace orientcheck::backends
