// properties/backends/ode.hpp — the Open Dynamics Engine 0.16.2 (Debian libode-dev, /usr/include/ode)
// as a backend of the catalogue.
//
// ODE's rotation functions (ode/rotation.h) are compiled into libode.so for ONE scalar type,
// dReal, fixed when ODE was built: the installed ode/precision.h:9-13 defines dDOUBLE unless
// dIDESINGLE is defined (the adapter defines neither), ode.pc says "precision=dDOUBLE", and the
// library reports "ODE_double_precision" (dCheckConfiguration, checked by the adapter test), so
// the backend is double only (common.h:62 `typedef double dReal;`). The small matrix helpers of
// ode/odemath.h are inline (ODE_PURE_INLINE). Line numbers are those of the 0.16.2 headers; the
// bodies of the rotation.h functions (rotation.cpp is not installed) were established numerically
// (adapter test). None of the wrapped functions needs dInitODE2 (they touch no world, space or
// thread state; the adapter test runs them without it).
//
// ODE's conventions, mapped onto orient's (lib/README.md):
//  * quaternion storage: dQuaternion is dReal[4] indexed by dQUE_R = 0, dQUE_I, dQUE_J, dQUE_K
//    (common.h:253-267): real part first, (w, x, y, z). The adapter copies by name.
//  * product: dQMultiply0(qa, qb, qc): "qa = rotate by qc, then qb" (rotation.h:52), i.e.
//    qa = qb·qc with qc applied first. multiply(a, b) passes qb = a, qc = b. That the product is
//    Hamilton's (i·j = k) is not written in the header; it is pinned by the adapter test
//    (dQMultiply0(i, j) = k, and dRfromQ(a·b) = dRfromQ(a)·dRfromQ(b)).
//  * "inverse": dQMultiply1 is "qa = rotate by qc, then by inverse of qb" (rotation.h:54), so
//    dQMultiply1(q, identity) is ODE's inverse rotation of q, mapped as `inverse`; it computes the
//    CONJUGATE (exactly: each component is one product by 1, the rest by 0), the inverse only of a
//    unit q. ODE does not say "unit only", so nothing is declared: the catalogue's inverse laws for
//    non-unit q judge it. dQMultiply2 ("qa = rotate by inverse of qc, then by qb", rotation.h:56)
//    gives the sandwich: rotate_sandwich(q, p) = dQMultiply2(dQMultiply0(q, (0, p)), q), ODE's own
//    q·(0, p)·"q⁻¹" (again the conjugate: the rotation of p scaled by |q|² for non-unit q).
//  * matrices: dMatrix3 is dReal[12], three ROWS of four (the fourth a pad): common.h:166
//    `dM3E__X_MIN = dM3E__MIN + dSA_X * dV3E__MAX` with dV3E__MAX = 4 (common.h:147), and
//    common.h:171 `dM3E_XY = dM3E__X_MIN + dV3E_Y` — element (row X, column Y) at 4·0 + 1. So
//    orient's m(r, c) = R[4r + c]; the adapter writes the pads as 0 and ignores them on output.
//    dRfromQ gives the active matrix (row 0 = (1 − 2(y² + z²), 2(xy − wz), 2(xz + wy)); 90° about z
//    maps x to y) and dMultiply0_331(res, R, v) = R·v, rows dotted with v (odemath.h:317-324,
//    354-357): active rotation of column vectors, as orient. dMultiply0_333(A, B) = A·B
//    (odemath.h:369-374).
//  * vector rotation: ODE has no quaternion-rotates-vector function: `rotate` is dRfromQ then
//    dMultiply0_331 (ODE's own path from a quaternion to a rotated vector, as a body's
//    dBodyVectorToWorld does through its matrix).
//  * angles: radians (dQFromAxisAndAngle takes the angle to dCos(angle/2), observed: 90° about z is
//    (cos 45°, 0, 0, sin 45°)).
//  * axis–angle: dQFromAxisAndAngle(q, ax, ay, az, angle) normalizes the axis itself (observed:
//    axis (0, 0, 2) gives the unit result) and returns the identity for a zero axis (observed;
//    undocumented). ODE has no quaternion or matrix → axis–angle or rotation-vector function.
//  * normalize: dNormalize4 (odemath.h:524, "Potentially asserts on zero vec"): for a zero
//    quaternion it ABORTS the process ("ODE INTERNAL ERROR 1: assertion "!bSafeNormalize4Fault"
//    failed in dxNormalize4()", observed); the bad-input survey runs each probe in a child process,
//    so this is a result, not guarded here.
//  * orthonormalize: dOrthogonalizeR(m) (odemath.h:536, "Makes sure the matrix is a proper
//    rotation, returns a boolean status"), in place. Observed (adapter test): it works on the ROWS
//    — row 0 is normalized, row 2 is made orthogonal to row 0 and normalized — and leaves row 1 AS
//    GIVEN, so its result is no rotation unless row 1 already was row 2 × row 0: a defect of ODE
//    0.16.2 against its own comment, which the catalogue's orthonormalize laws show. orient's
//    Gram–Schmidt works on columns; the adapter passes the matrix unchanged (no transposition).
//  * Euler angles: see euler_conventions() (dRFromEulerAngles: the PASSIVE matrix of its angles).
// Capabilities ODE 0.16 lacks (not defined, their laws n/a): conjugate by that name (the conjugate
// is only reachable as dQMultiply1/2's "inverse", mapped as inverse), to_axis_angle,
// from_rotation_vector / to_rotation_vector, rotation_between (dRFrom2Axes and dRFromZAxis build
// frames, see api_functions()), nearest_rotation, transforms, matrix interpolation, keyframe
// alignment and interpolators (ODE has no quaternion interpolation).
#pragma once

#include <ode/odemath.h>
#include <ode/odeinit.h>
#include <ode/rotation.h>
#include <ode/version.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

static_assert(sizeof(dReal) == sizeof(double), "the ODE backend is double: ode/precision.h defines dDOUBLE");

namespace ode_detail {

/// orient (w, x, y, z) → dQuaternion [dQUE_R, dQUE_I, dQUE_J, dQUE_K] (common.h:253-267).
inline void to_ode(const Quat<double>& q, dQuaternion out) {
  out[dQUE_R] = q.w;
  out[dQUE_I] = q.x;
  out[dQUE_J] = q.y;
  out[dQUE_K] = q.z;
}
inline Quat<double> quat_from(const dQuaternion q) { return Quat<double>{q[dQUE_R], q[dQUE_I], q[dQUE_J], q[dQUE_K]}; }
inline void to_ode(const Vec3<double>& v, dVector3 out) {
  out[dV3E_X] = v.x;
  out[dV3E_Y] = v.y;
  out[dV3E_Z] = v.z;
  out[dV3E_PAD] = 0;
}
inline Vec3<double> vec_from(const dVector3 v) { return Vec3<double>{v[dV3E_X], v[dV3E_Y], v[dV3E_Z]}; }
/// orient m(r, c) → dMatrix3 R[4r + c] (common.h:166-171), pads 0.
inline void to_ode(const Mat3<double>& m, dMatrix3 out) {
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) out[4 * r + c] = m.m[r][c];
    out[4 * r + 3] = 0;
  }
}
inline Mat3<double> mat_from(const dMatrix3 R) {
  Mat3<double> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = R[4 * r + c];
  return m;
}

}  // namespace ode_detail

struct OdeBackend {
  using scalar = double;
  static constexpr std::string_view name = "ode";
  // ode/version.h:4 dODE_VERSION ("0.16.2").
  static std::string version() { return dODE_VERSION; }

  // rotation.h:52-53 dQMultiply0(qa, qb, qc): qa = qb·qc, "rotate by qc, then qb".
  static Quat<double> multiply(const Quat<double>& a, const Quat<double>& b) {
    dQuaternion qb, qc, qa;
    ode_detail::to_ode(a, qb);
    ode_detail::to_ode(b, qc);
    dQMultiply0(qa, qb, qc);
    return ode_detail::quat_from(qa);
  }
  // rotation.h:54-55 dQMultiply1(qa, q, identity): "rotate by qc [the identity], then by inverse of
  // qb [q]"; computes the conjugate (see the header comment).
  static Quat<double> inverse(const Quat<double>& q) {
    dQuaternion qb, id, qa;
    ode_detail::to_ode(q, qb);
    dQSetIdentity(id);
    dQMultiply1(qa, qb, id);
    return ode_detail::quat_from(qa);
  }
  // odemath.h:524 dNormalize4 (in place; aborts on a zero quaternion, "Potentially asserts on zero vec").
  static Quat<double> normalize(const Quat<double>& q) {
    dQuaternion v;
    ode_detail::to_ode(q, v);
    dNormalize4(v);
    return ode_detail::quat_from(v);
  }
  // rotation.h:61 dRfromQ, then odemath.h:354 dMultiply0_331 (R·p).
  static Vec3<double> rotate(const Quat<double>& q, const Vec3<double>& p) {
    dQuaternion cq;
    dMatrix3 R;
    dVector3 v, out;
    ode_detail::to_ode(q, cq);
    dRfromQ(R, cq);
    ode_detail::to_ode(p, v);
    dMultiply0_331(out, R, v);
    return ode_detail::vec_from(out);
  }
  // dQMultiply0(t, q, (0, p)) then dQMultiply2(r, t, q) = t·"q⁻¹" (rotation.h:52-57): ODE's products.
  static Vec3<double> rotate_sandwich(const Quat<double>& q, const Vec3<double>& p) {
    dQuaternion cq, cp, t, r;
    ode_detail::to_ode(q, cq);
    ode_detail::to_ode(Quat<double>{0.0, p.x, p.y, p.z}, cp);
    dQMultiply0(t, cq, cp);
    dQMultiply2(r, t, cq);
    return Vec3<double>{r[dQUE_I], r[dQUE_J], r[dQUE_K]};
  }
  // rotation.h:61 dRfromQ(R, q).
  static Mat3<double> to_matrix(const Quat<double>& q) {
    dQuaternion cq;
    dMatrix3 R;
    ode_detail::to_ode(q, cq);
    dRfromQ(R, cq);
    return ode_detail::mat_from(R);
  }
  // rotation.h:62 dQfromR(q, R).
  static Quat<double> from_matrix(const Mat3<double>& m) {
    dMatrix3 R;
    dQuaternion q;
    ode_detail::to_ode(m, R);
    dQfromR(q, R);
    return ode_detail::quat_from(q);
  }
  // odemath.h:369 dMultiply0_333(res, A, B) = A·B.
  static Mat3<double> matrix_multiply(const Mat3<double>& a, const Mat3<double>& b) {
    dMatrix3 A, Bm, C;
    ode_detail::to_ode(a, A);
    ode_detail::to_ode(b, Bm);
    dMultiply0_333(C, A, Bm);
    return ode_detail::mat_from(C);
  }
  // odemath.h:354 dMultiply0_331(res, R, v) = R·v.
  static Vec3<double> matrix_apply(const Mat3<double>& a, const Vec3<double>& v) {
    dMatrix3 A;
    dVector3 x, out;
    ode_detail::to_ode(a, A);
    ode_detail::to_ode(v, x);
    dMultiply0_331(out, A, x);
    return ode_detail::vec_from(out);
  }
  // rotation.h:48 dQFromAxisAndAngle(q, ax, ay, az, angle).
  static Quat<double> from_axis_angle(const Vec3<double>& axis, const double& angle) {
    dQuaternion q;
    dQFromAxisAndAngle(q, axis.x, axis.y, axis.z, angle);
    return ode_detail::quat_from(q);
  }
  // odemath.h:536 dOrthogonalizeR(m), in place (its status is not part of the capability).
  static Mat3<double> orthonormalize(const Mat3<double>& m) {
    dMatrix3 R;
    ode_detail::to_ode(m, R);
    (void)dOrthogonalizeR(R);
    return ode_detail::mat_from(R);
  }

  static std::vector<EulerConvention<double>> euler_conventions();

  /// The ODE function behind each capability (the Euler convention carries its own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "dQMultiply0(qa, qb, qc)"},
            {"inverse", "dQMultiply1(qa, q, identity) (\"then by inverse of qb\"; dQSetIdentity)"},
            {"normalize", "dNormalize4(q)"},
            {"rotate", "dRfromQ(R, q), dMultiply0_331(res, R, p)"},
            {"rotate_sandwich", "dQMultiply0(t, q, (0, p)), dQMultiply2(r, t, q)"},
            {"to_matrix", "dRfromQ(R, q)"},
            {"from_matrix", "dQfromR(q, R)"},
            {"matrix_multiply", "dMultiply0_333(res, A, B)"},
            {"matrix_apply", "dMultiply0_331(res, R, v)"},
            {"from_axis_angle", "dQFromAxisAndAngle(q, ax, ay, az, angle)"},
            {"orthonormalize", "dOrthogonalizeR(m)"}};
  }

  /// The conventions ODE documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. ODE's headers document almost nothing of its rotation functions: the dQMultiply comments
  /// (rotation.h:51-58) say which factor is applied first and call the conjugate an "inverse"
  /// without restricting it to unit quaternions, so inverse.unit_only is NOT declared;
  /// dOrthogonalizeR's "Makes sure the matrix is a proper rotation" (odemath.h:535) says nothing of
  /// rows or columns; dRFromEulerAngles (rotation.h:40) has no comment at all (its passive meaning is
  /// established numerically and mapped, see euler_conventions()).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }

  /// What ODE documents for bad input (backend.hpp, DeclaredBadInput): no outcome. dNormalize4's
  /// "Potentially asserts on zero vec" (odemath.h:524) documents an abort, which is no
  /// BadInputOutcome (the survey records the crash); dSafeNormalize4's status (odemath.h:522) belongs
  /// to a function the adapter does not call; dInvertMatrix3's "returns 0 and does nothing if the
  /// matrix is singular" (odemath.h:458-461) is not about rotations.
  static std::vector<DeclaredBadInput> declared_bad_input() { return {}; }

  /// Every public function of ODE 0.16 that takes or returns a rotation (backend.hpp, ApiFunction):
  /// all of ode/rotation.h; the matrix and normalization helpers of ode/odemath.h (and the legacy
  /// macros of odemath_legacy.h); the body, geom, mass and joint functions of objects.h,
  /// collision.h, mass.h and their C++ wrappers (odecpp.h, odecpp_collision.h).
  static std::vector<ApiFunction> api_functions() {
    const std::string r = "ode/rotation.h:", m = "ode/odemath.h:";
    const std::string world =
        "needs a physics world: the orientation of a body (dWorldCreate, dBodyCreate) or geom (a space) is "
        "stored by these functions, not computed; ";
    return {
        {"dRSetIdentity(R)", r + "34", "", "writes the identity dMatrix3: a constant, no conversion"},
        {"dQSetIdentity(q)", r + "46", "",
         "writes the identity quaternion (1, 0, 0, 0): a constant (used by inverse)"},
        {"dRFromAxisAndAngle(R, ax, ay, az, angle)", r + "36", "",
         "axis-angle -> dMatrix3; ODE computes it as dQFromAxisAndAngle then dRfromQ (established: equal bit for "
         "bit to that composition), both wrapped (from_axis_angle, to_matrix); backend.hpp has no axis-angle -> "
         "matrix capability"},
        {"dQFromAxisAndAngle(q, ax, ay, az, angle)", r + "48", "from_axis_angle", ""},
        {"dRFromEulerAngles(R, phi, theta, psi)", r + "39", "euler.to_quat[intrinsic xyz]", ""},
        {"dRFrom2Axes(R, ax, ay, az, bx, by, bz)", r + "41", "",
         "builds the frame whose x and y columns are a and the part of b orthogonal to a (Gram-Schmidt of two "
         "axes), not the minimal rotation taking one vector to another: backend.hpp has no frame-from-axes "
         "capability"},
        {"dRFromZAxis(R, ax, ay, az)", r + "44", "",
         "builds some frame whose z column is a (x, y from dPlaneSpace); the rotation is not determined by a "
         "alone, so no law can state it"},
        {"dQMultiply0(qa, qb, qc)", r + "53", "multiply", ""},
        {"dQMultiply1(qa, qb, qc)", r + "55", "inverse", ""},
        {"dQMultiply2(qa, qb, qc)", r + "57", "rotate_sandwich", ""},
        {"dQMultiply3(qa, qb, qc)", r + "59", "",
         "qa = conj(qb) * conj(qc), \"rotate by inverse of qc, then by inverse of qb\": the product of two "
         "inverses; with multiply (dQMultiply0) and inverse (dQMultiply1) wrapped, backend.hpp has no capability "
         "left for it"},
        {"dRfromQ(R, q)", r + "61", "to_matrix", ""},
        {"dQfromR(q, R)", r + "62", "from_matrix", ""},
        {"dDQfromW(dq, w, q)", r + "63", "",
         "the time derivative dq = 1/2 (0, w) q of q under the angular velocity w (an integrator's helper): no "
         "capability of backend.hpp"},
        {"dMultiply0_331(res, R, v)", m + "354", "matrix_apply", ""},
        {"dMultiply0_333(res, A, B)", m + "369", "matrix_multiply", ""},
        {"dMultiply1_331(res, R, v)", m + "359", "",
         "R^T v (the inverse rotation of v); backend.hpp has no transposed apply, matrix_apply is dMultiply0_331"},
        {"dMultiply0_133(res, v, R)", m + "364", "", "v^T R = R^T v as a row vector: the same as dMultiply1_331"},
        {"dMultiply1_333(res, A, B) / dMultiply2_333(res, A, B)", m + "376", "",
         "A^T B and A B^T: products with a transposed (inverse) factor; matrix_multiply is dMultiply0_333"},
        {"dMultiplyAdd0_331 / dMultiplyAdd1_331 / dMultiplyAdd0_133 / dMultiplyAdd0_333 / dMultiplyAdd1_333 / "
         "dMultiplyAdd2_333",
         m + "390", "", "res += the corresponding dMultiply product: an accumulation, same code as the products"},
        {"dMULTIPLY0_331, dMULTIPLY1_331, dMULTIPLY0_133, dMULTIPLY0_333, ... (legacy macros)",
         "ode/odemath_legacy.h:140", "", "macros expanding to the dMultiply* functions above: same code"},
        {"dCalcMatrix3Det(mat) / dInvertMatrix3(dst, ma)", m + "444", "",
         "determinant and closed-form inverse of a general 3x3 matrix, not rotation functions; no capability"},
        {"dNormalize4(q)", m + "524", "normalize", ""},
        {"dSafeNormalize4(q)", m + "522", "",
         "the same normalization returning a status instead of asserting (dNormalize4 is it plus an assertion); "
         "normalize is dNormalize4, the plain form"},
        {"dPlaneSpace(n, p, q)", m + "534", "",
         "two vectors spanning the plane perpendicular to n (used by dRFromZAxis): a basis completion, no rotation"},
        {"dOrthogonalizeR(m)", m + "536", "orthonormalize", ""},
        {"dBodySetRotation / dBodySetQuaternion", "ode/objects.h:947", "", world + "dBodySetQuaternion normalizes"},
        {"dBodyGetRotation / dBodyCopyRotation / dBodyGetQuaternion / dBodyCopyQuaternion", "ode/objects.h:998", "",
         world + "they return the stored orientation"},
        {"dBodyVectorToWorld / dBodyVectorFromWorld / dBodyGetRelPointPos / dBodyGetPosRelPoint",
         "ode/objects.h:1197", "", world + "R v, R^T v (and with the body's position) by the body's matrix"},
        {"dBodySetFiniteRotationMode / dBodySetFiniteRotationAxis (and getters)", "ode/objects.h:1231", "",
         world + "they choose how dWorldStep integrates the rotation"},
        {"dGeomSetRotation / dGeomSetQuaternion / dGeomGetRotation / dGeomCopyRotation / dGeomGetQuaternion",
         "ode/collision.h:146", "", world + "a placeable geom's orientation"},
        {"dGeomSetOffsetRotation / dGeomSetOffsetQuaternion / dGeomSetOffsetWorldRotation / "
         "dGeomSetOffsetWorldQuaternion / dGeomGetOffsetRotation / dGeomCopyOffsetRotation / "
         "dGeomGetOffsetQuaternion",
         "ode/collision.h:558", "", world + "a geom's orientation relative to its body"},
        {"dGeomVectorToWorld / dGeomVectorFromWorld / dGeomGetRelPointPos / dGeomGetPosRelPoint",
         "ode/collision.h:502", "", world + "as the body forms, for a geom"},
        {"dMassRotate(mass, R)", "ode/mass.h:78", "",
         "rotates an inertia tensor (R I R^T): takes a rotation but returns a mass, no capability"},
        {"dBoxBox / dBoxTouchesBox", "ode/collision.h:1478", "", "box collision tests taking two orientations"},
        {"dJointGetHingeAngle / dJointGetAMotorAngle / dJointSetAMotorAngle / dJointSetHingeAxisOffset (angle "
         "getters of joints)",
         "ode/objects.h:2508", "",
         "needs a physics world with two bodies and a joint: the angles are of the joint's relative rotation"},
        {"dBody::setRotation / setQuaternion / getRotation / getQuaternion / vectorToWorld / vectorFromWorld",
         "ode/odecpp.h:225", "", "C++ wrappers of the dBody* functions above: same code; " + world},
        {"dGeom::setRotation / getRotation / setQuaternion / getQuaternion", "ode/odecpp_collision.h:79", "",
         "C++ wrappers of the dGeom* functions above: same code; " + world},
    };
  }
};

// Euler conventions. ODE has ONE Euler function, dRFromEulerAngles(R, phi, theta, psi)
// (rotation.h:39), undocumented in the header, and no matrix → Euler function (from_quat empty).
// Identified numerically (adapter test): for angles of distinct sizes, over all 24 orient sequences
// × 6 angle orders × 8 sign patterns, dRFromEulerAngles(φ, θ, ψ) equals exactly orient's
// INTRINSIC x-y-z with the angles (−φ, −θ, −ψ) — R = Rx(−φ)·Ry(−θ)·Rz(−ψ) = (Rz(ψ)·Ry(θ)·Rx(φ))ᵀ —
// and, the same rotation by construction, extrinsic z-y-x with (−ψ, −θ, −φ). It is the PASSIVE
// (frame) matrix of the aerospace z-y-x sequence (row 0 = (cψ cθ, sψ cθ, −sθ)). The adapter maps it
// as intrinsic x-y-z with to_quat(a0, a1, a2) = dQfromR(dRFromEulerAngles(−a0, −a1, −a2)): negating
// the angles is the only conversion (exact), the matrix is ODE's.
inline std::vector<EulerConvention<double>> OdeBackend::euler_conventions() {
  using orient::Axis;
  EulerConvention<double> c;
  c.sequence = EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z);
  c.functions = "dRFromEulerAngles(R, phi = -a0, theta = -a1, psi = -a2) + dQfromR";
  c.to_quat = [](const EulerAngles<double>& a) {
    dMatrix3 R;
    dQuaternion q;
    dRFromEulerAngles(R, -a[0], -a[1], -a[2]);
    dQfromR(q, R);
    return ode_detail::quat_from(q);
  };
  c.canonical_ranges = true;  // no output angles to be out of range
  c.reports_gimbal_lock = false;
  return {c};
}

}  // namespace orientcheck::backends
