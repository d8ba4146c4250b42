// properties/backends/mujoco.hpp — MuJoCo 2.2.2 (Debian libmujoco-dev 2.2.2-3, /usr/include/mujoco)
// as a backend of the catalogue.
//
// MuJoCo's rotation API is a set of C functions on plain arrays (mujoco.h, "Vector math",
// "Quaternions" and "Poses" sections, lines 804-991): quaternions are mjtNum[4], rotation
// matrices mjtNum[9]. Their bodies live in libmujoco.so (engine_util_spatial.c is not
// installed); every convention below is either quoted from the installed header or was
// established numerically (each one is pinned in tests/mujoco_adapter_test.cpp). Line numbers are
// those of /usr/include/mujoco/... in 2.2.2-3.
//
// Scalar type: mjtNum, which this build fixes to double — mujoco/mjtnum.h:21
// "#define mjUSEDOUBLE               // single or double precision for mjtNum" and :26
// "typedef double mjtNum;". The library is compiled in that type, so the adapter exists for double
// only (MujocoBackend<double>; the template refuses any other T).
//
// MuJoCo's conventions, mapped onto orient's (lib/README.md):
//   * quaternion storage: (w, x, y, z), real part first. The header does not say so in words
//     (mujoco.h:941-975 only name the arguments quat[4]); established numerically:
//     mju_quat2Mat((cos 45°, 0, 0, sin 45°)) is the 90° turn about z, and mju_mulQuat of
//     (0, 1, 0, 0) and (0, 0, 1, 0) is (0, 0, 0, 1). The adapter copies q.w, q.x, q.y, q.z into
//     quat[0..3] and back by name.
//   * product: mju_mulQuat(res, quat1, quat2) (mujoco.h:947-948 "Multiply quaternions.") is the
//     Hamilton product quat1·quat2 (i·j = k above; JPL would give −k), so res applies quat2 first,
//     as orient's a * b. mju_mulPose (mujoco.h:980-983) composes poses the same way
//     (quat1*quat2).
//   * vector rotation: mju_rotVecQuat(res, vec, quat) (mujoco.h:941-942 "Rotate vector by
//     quaternion.") is the active rotation q·v·q⁻¹ of a column vector (90° about z maps x to y).
//     NOTE the argument order (result, vector, quaternion), and likewise
//     mju_rotVecMat(res, vec, mat) (mujoco.h:845-846 "Multiply vector by 3D rotation matrix:
//     res = mat * vec.").
//   * matrices: row-major mjtNum[9], mat[3*r + c] = entry (r, c): mju_mulMatVec's "res = mat *
//     vec" with (nr, nc) (mujoco.h:908-909) and mju_quat2Mat of 90° about z giving mat[3] = +1
//     (row 1, column 0: x goes to y) fix it. The adapter copies m.m[r][c] to mat[3*r + c]: no
//     transposition. mju_quat2Mat (mujoco.h:962-963) is the active (column-vector) matrix,
//     equal to orient::matrix_from_quat.
//   * conjugate: mju_negQuat (mujoco.h:944-945 "Conjugate quaternion, corresponding to opposite
//     rotation.") is (w, −x, −y, −z) despite its name (it does not negate w).
//   * angles: radians (mju_axisAngle2Quat(res, axis, angle) gives (cos(angle/2), sin(angle/2)·axis),
//     checked numerically).
//   * rotation vectors: MuJoCo calls them 3D (angular) velocities. mju_quat2Vel(res, quat, dt)
//     (mujoco.h:956-957 "Convert quaternion (corresponding to orientation difference) to 3D
//     velocity.") with dt = 1 is the rotation vector of quat (observed: angle folded into
//     [−π, π], i.e. the short branch, so (−0.5, 0.5, 0.5, 0.5) gives −2π/3 about (1,1,1)/√3).
//     mju_quatIntegrate(quat, vel, scale) (mujoco.h:971-972 "Integrate quaternion given 3D angular
//     velocity.") right-multiplies quat by the rotation of the rotation vector scale·vel; from the
//     identity with scale = 1 it is from_rotation_vector. Observed (undocumented, left to the
//     report): a vector shorter than mjMINVAL (mujoco/mjtnum.h:27, 1E-15) keeps its length as the angle
//     but loses its direction: the result turns about +x.
//   * matrix to quaternion: mju_mat2Quat (mujoco.h:965-966) — observed: a Shepperd-type branch on
//     the trace and diagonal, normalized result; it does not force w >= 0 (the matrix of
//     (−0.5, 0.5, 0.5, 0.5) comes back as (−0.5, 0.5, 0.5, 0.5)).
//   * normalize: mju_normalize4 (mujoco.h:863-864 "Normalize vector, return length before
//     normalization.") normalizes in place; observed: the zero quaternion becomes (1, 0, 0, 0).
// MuJoCo 2.2 documents no other convention (no ranges, no identity axis, no branch) and no
// bad-input result in its headers, so declared_conventions() and declared_bad_input() are empty.
//
// Capabilities MuJoCo 2.2 lacks (n/a in the report): inverse of a non-unit quaternion (only the
// conjugate, mju_negQuat), to_axis_angle (no function returns an axis and an angle; mju_quat2Vel
// returns their product, wrapped as to_rotation_vector), rotation_between of two arbitrary vectors
// (mju_quatZ2Vec only from the fixed +z axis), nearest_rotation / orthonormalize (mju_mat2Rot is
// not in 2.2.2), transforms (mju_mulPose/negPose/trnVecPose are rigid poses without orient's
// uniform scale, which the transform laws draw in [1e-4, 1e4]), matrix interpolation, keyframe
// alignment, Euler angles (no Euler function in the 2.2 API; "euler" in mujoco.h:254 is the
// integrator mj_Euler) and interpolation (no slerp/nlerp in the API).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <concepts>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace mujoco_detail {

using Q4 = std::array<mjtNum, 4>;
using V3 = std::array<mjtNum, 3>;
using M9 = std::array<mjtNum, 9>;

/// orient (w, x, y, z) → quat[0..3] = (w, x, y, z) (established numerically, header comment).
inline Q4 to_mj(const Quat<mjtNum>& q) { return {q.w, q.x, q.y, q.z}; }
inline Quat<mjtNum> quat_of(const Q4& q) { return Quat<mjtNum>{q[0], q[1], q[2], q[3]}; }
inline V3 to_mj(const Vec3<mjtNum>& v) { return {v.x, v.y, v.z}; }
inline Vec3<mjtNum> vec_of(const V3& v) { return Vec3<mjtNum>{v[0], v[1], v[2]}; }
/// orient's m(r, c) → mat[3 r + c]: both row-major (mujoco.h:908-909), no transposition.
inline M9 to_mj(const Mat3<mjtNum>& m) {
  M9 a{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) a[3 * r + c] = m.m[r][c];
  return a;
}
inline Mat3<mjtNum> mat_of(const M9& a) {
  Mat3<mjtNum> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = a[3 * r + c];
  return m;
}

}  // namespace mujoco_detail

template <class T>
  requires std::same_as<T, mjtNum>
struct MujocoBackend {
  using scalar = T;
  static constexpr std::string_view name = "mujoco";
  // mujoco.h:459-460 mj_versionString() "Return the current version of MuJoCo" (the library's run-time
  // version; the header's own is mjVERSION_HEADER, mujoco.h:27, checked equal to mj_version() in the test).
  static std::string version() { return std::string(mj_versionString()); }

  // mju_mulQuat(res, quat1, quat2), mujoco.h:948: Hamilton quat1·quat2.
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    const mujoco_detail::Q4 qa = mujoco_detail::to_mj(a), qb = mujoco_detail::to_mj(b);
    mujoco_detail::Q4 r{};
    mju_mulQuat(r.data(), qa.data(), qb.data());
    return mujoco_detail::quat_of(r);
  }
  // mju_negQuat(res, quat), mujoco.h:945: the conjugate (w, −x, −y, −z).
  static Quat<T> conjugate(const Quat<T>& q) {
    const mujoco_detail::Q4 a = mujoco_detail::to_mj(q);
    mujoco_detail::Q4 r{};
    mju_negQuat(r.data(), a.data());
    return mujoco_detail::quat_of(r);
  }
  // mju_normalize4(res), mujoco.h:864, in place (its returned length is discarded).
  static Quat<T> normalize(const Quat<T>& q) {
    mujoco_detail::Q4 a = mujoco_detail::to_mj(q);
    static_cast<void>(mju_normalize4(a.data()));
    return mujoco_detail::quat_of(a);
  }
  // mju_rotVecQuat(res, vec, quat), mujoco.h:942 — note (result, vector, quaternion).
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    const mujoco_detail::Q4 a = mujoco_detail::to_mj(q);
    const mujoco_detail::V3 v = mujoco_detail::to_mj(p);
    mujoco_detail::V3 r{};
    mju_rotVecQuat(r.data(), v.data(), a.data());
    return mujoco_detail::vec_of(r);
  }
  // q·(0, p)·q̄ from MuJoCo's own products: mju_mulQuatAxis(res, quat, axis) (mujoco.h:950-951
  // "Multiply quaternion and axis.", i.e. quat·(0, axis)), then mju_mulQuat by mju_negQuat(q).
  // MuJoCo has no quaternion inverse, so q⁻¹ is its conjugate: this is the sandwich of a UNIT q
  // (for |q| ≠ 1 the result is scaled by |q|²; the catalogue's laws for a non-unit sandwich are
  // orient-core only).
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const mujoco_detail::Q4 a = mujoco_detail::to_mj(q);
    const mujoco_detail::V3 v = mujoco_detail::to_mj(p);
    mujoco_detail::Q4 qv{}, conj{}, r{};
    mju_mulQuatAxis(qv.data(), a.data(), v.data());
    mju_negQuat(conj.data(), a.data());
    mju_mulQuat(r.data(), qv.data(), conj.data());
    return Vec3<T>{r[1], r[2], r[3]};
  }
  // mju_quat2Mat(res, quat), mujoco.h:963: row-major active matrix.
  static Mat3<T> to_matrix(const Quat<T>& q) {
    const mujoco_detail::Q4 a = mujoco_detail::to_mj(q);
    mujoco_detail::M9 m{};
    mju_quat2Mat(m.data(), a.data());
    return mujoco_detail::mat_of(m);
  }
  // mju_mat2Quat(quat, mat), mujoco.h:966.
  static Quat<T> from_matrix(const Mat3<T>& m) {
    const mujoco_detail::M9 a = mujoco_detail::to_mj(m);
    mujoco_detail::Q4 q{};
    mju_mat2Quat(q.data(), a.data());
    return mujoco_detail::quat_of(q);
  }
  // mju_mulMatMat(res, mat1, mat2, 3, 3, 3), mujoco.h:918-919 "res = mat1 * mat2".
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    const mujoco_detail::M9 ma = mujoco_detail::to_mj(a), mb = mujoco_detail::to_mj(b);
    mujoco_detail::M9 r{};
    mju_mulMatMat(r.data(), ma.data(), mb.data(), 3, 3, 3);
    return mujoco_detail::mat_of(r);
  }
  // mju_rotVecMat(res, vec, mat), mujoco.h:846 "res = mat * vec".
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    const mujoco_detail::M9 m = mujoco_detail::to_mj(a);
    const mujoco_detail::V3 x = mujoco_detail::to_mj(v);
    mujoco_detail::V3 r{};
    mju_rotVecMat(r.data(), x.data(), m.data());
    return mujoco_detail::vec_of(r);
  }
  // mju_axisAngle2Quat(res, axis, angle), mujoco.h:954 (axis assumed unit; the contract passes one).
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    const mujoco_detail::V3 a = mujoco_detail::to_mj(axis);
    mujoco_detail::Q4 r{};
    mju_axisAngle2Quat(r.data(), a.data(), angle);
    return mujoco_detail::quat_of(r);
  }
  // mju_quatIntegrate(quat, vel, scale), mujoco.h:972, from quat = identity with scale = 1:
  // identity·exp(vel), the rotation of the rotation vector vel.
  static Quat<T> from_rotation_vector(const Vec3<T>& r) {
    mujoco_detail::Q4 q{T(1), T(0), T(0), T(0)};
    const mujoco_detail::V3 v = mujoco_detail::to_mj(r);
    mju_quatIntegrate(q.data(), v.data(), T(1));
    return mujoco_detail::quat_of(q);
  }
  // mju_quat2Vel(res, quat, dt), mujoco.h:957, with dt = 1: the rotation vector.
  static Vec3<T> to_rotation_vector(const Quat<T>& q) {
    const mujoco_detail::Q4 a = mujoco_detail::to_mj(q);
    mujoco_detail::V3 r{};
    mju_quat2Vel(r.data(), a.data(), T(1));
    return mujoco_detail::vec_of(r);
  }

  /// The MuJoCo function behind each capability.
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "mju_mulQuat"},
            {"conjugate", "mju_negQuat"},
            {"normalize", "mju_normalize4"},
            {"rotate", "mju_rotVecQuat"},
            {"rotate_sandwich", "mju_mulQuatAxis, mju_negQuat, mju_mulQuat"},
            {"to_matrix", "mju_quat2Mat"},
            {"from_matrix", "mju_mat2Quat"},
            {"matrix_multiply", "mju_mulMatMat(res, a, b, 3, 3, 3)"},
            {"matrix_apply", "mju_rotVecMat"},
            {"from_axis_angle", "mju_axisAngle2Quat"},
            {"from_rotation_vector", "mju_quatIntegrate(identity, vel, 1)"},
            {"to_rotation_vector", "mju_quat2Vel(res, quat, 1)"}};
  }

  /// MuJoCo's documented conventions that differ from orient's: none. Considered (mujoco.h) and not
  /// declared: mju_negQuat's "Conjugate quaternion, corresponding to opposite rotation." (:944; the
  /// adapter wraps it as conjugate, and inverse is not defined, so no unit-only inverse is
  /// claimed); mju_quat2Vel's "quaternion (corresponding to orientation difference)" (:956, no
  /// branch or range stated); mju_quatZ2Vec's "rotation from z-axis to given vector" (:974, not
  /// wrapped). No angle range, identity axis, Euler or antiparallel convention is documented.
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
  /// MuJoCo documents no bad-input result for its rotation functions (mujoco.h:804-1006): none.
  static std::vector<DeclaredBadInput> declared_bad_input() { return {}; }

  /// Every public MuJoCo 2.2.2 function that takes or returns a rotation (grep of
  /// /usr/include/mujoco/mujoco.h for quat, mat[9], xmat, axis, pose, rotation, orientation).
  static std::vector<ApiFunction> api_functions() {
    const std::string h = "mujoco/mujoco.h:";
    return {
        {"mju_mulQuat", h + "948", "multiply", ""},
        {"mju_negQuat", h + "945", "conjugate", ""},
        {"mju_normalize4", h + "864", "normalize", ""},
        {"mju_rotVecQuat", h + "942", "rotate", ""},
        {"mju_mulQuatAxis", h + "951", "rotate_sandwich", ""},
        {"mju_quat2Mat", h + "963", "to_matrix", ""},
        {"mju_mat2Quat", h + "966", "from_matrix", ""},
        {"mju_mulMatMat", h + "918", "matrix_multiply", ""},
        {"mju_rotVecMat", h + "846", "matrix_apply", ""},
        {"mju_axisAngle2Quat", h + "954", "from_axis_angle", ""},
        {"mju_quatIntegrate", h + "972", "from_rotation_vector", ""},
        {"mju_quat2Vel", h + "957", "to_rotation_vector", ""},
        {"mju_rotVecMatT", h + "849", "",
         "res = mat' * vec, the transposed (inverse) application; no capability applies a transpose, and "
         "wrapping it as matrix_apply would need the adapter to transpose"},
        {"mju_mulMatVec", h + "909", "",
         "general nr x nc matrix-vector product; mju_rotVecMat is the 3x3 rotation one wrapped as matrix_apply"},
        {"mju_mulMatTVec", h + "912", "", "general transposed matrix-vector product (as mju_rotVecMatT)"},
        {"mju_transpose", h + "915", "",
         "general nr x nc transpose (the inverse of a rotation matrix); no capability inverts a matrix"},
        {"mju_mulMatMatT, mju_mulMatTMat (2 functions)", h + "922", "",
         "general products with one factor transposed; mju_mulMatMat is the product wrapped as matrix_multiply"},
        {"mju_subQuat", h + "960", "",
         "rotation vector of qb^-1 qa ('qb*quat(res) = qa'): a difference of two quaternions, for which no "
         "capability exists; its parts are mju_negQuat, mju_mulQuat and mju_quat2Vel, each wrapped"},
        {"mju_derivQuat", h + "969", "",
         "time derivative of a quaternion for an angular velocity (q (0, w) / 2), a differential quantity "
         "no law checks"},
        {"mju_quatZ2Vec", h + "975", "",
         "rotation from the fixed +z axis to vec only; rotation_between takes an arbitrary source vector"},
        {"mju_mulPose", h + "981", "",
         "rigid pose product (pos, quat); orient::Transform carries a uniform scale that the transform laws "
         "draw in [1e-4, 1e4], which a MuJoCo pose cannot represent"},
        {"mju_negPose", h + "986", "", "rigid pose inverse; no scale (as mju_mulPose)"},
        {"mju_trnVecPose", h + "990", "", "rigid pose applied to a point; no scale (as mju_mulPose)"},
        {"mju_eig3", h + "1006", "",
         "eigen-decomposition of a symmetric 3x3 matrix, returning the eigenvector frame as a quaternion; "
         "not a rotation conversion"},
        {"mju_transformSpatial", h + "934", "",
         "6D motion/force vector transform by a rotation matrix and an offset: spatial algebra, no capability"},
        {"mju_rayGeom", h + "481", "", "ray intersection with a geom posed by mat[9]: collision geometry"},
        {"mjv_alignToCamera", h + "521", "",
         "rotates vec in the horizontal plane by the heading of forward: a camera helper, no capability"},
        {"mj_normalizeQuat", h + "444", "",
         "normalizes the quaternions of a qpos vector; needs an mjModel for the joint layout (mju_normalize4 is "
         "the wrapped quaternion normalization)"},
        {"mj_local2Global", h + "447", "", "needs an mjData (body frames of a running model)"},
        {"mjv_room2model, mjv_model2room (2 functions)", h + "502", "", "pose transforms that need an mjvScene"},
        {"mjv_cameraInModel, mjv_cameraInRoom (2 functions)", h + "510", "", "camera frames of an mjvScene"},
        {"mjv_initGeom, mjv_makeConnector (2 functions)", h + "565", "",
         "fill an mjvGeom's float frame for rendering; need a scene geom"},
        {"mjv_movePerturb, mjv_moveModel, mjv_initPerturb, mjv_applyPerturbPose (4 functions)", h + "528", "",
         "mouse perturbation of a model's poses; need an mjModel/mjData/mjvScene"},
    };
  }
};

}  // namespace orientcheck::backends
