// properties/backends/cglm.hpp — cglm 0.8.8 (libcglm-dev, /usr/include/cglm) as a backend.
//
// cglm is a C library in float only. The adapter uses its header-only inline API (cglm/cglm.h,
// every function CGLM_INLINE = static inline, common.h:37), not the compiled glmc_* API of
// cglm/call.h, so nothing is linked. The headers compile as C++ under our warning set because
// they are SYSTEM includes (/usr/include); on x86-64 they take the SSE2 paths where cglm has
// them (glm_quat_mul → simd/sse2/quat.h:17, glm_mat3_mul → simd/sse2/mat3.h:17), as any user
// of the library on this machine gets. The adapter only converts between cglm's C arrays and
// orient's types and calls the cglm function named in each member. Evidence is the header line
// cited (paths relative to /usr/include/cglm, version 0.8.8) and, for Euler angles, the
// numerical identification described at euler_conventions().
//
// Conventions of cglm, and how they are mapped:
//  * Quaternion storage: `versor` is `vec4` (types.h:51-52, 16-byte aligned), stored
//    [x, y, z, w] with the real part LAST (quat.h:75-83 "cglm stores quat as [x, y, z, w] since
//    v0.3.6"; GLM_QUAT_IDENTITY_INIT {0, 0, 0, 1}, quat.h:85; glm_quat_real returns q[3],
//    quat.h:352). The adapter fills a versor with glm_quat_init(q, x, y, z, w) (quat.h:130,
//    argument order x, y, z, w) and reads it back as (w, x, y, z) = (q[3], q[0], q[1], q[2]).
//  * Product: glm_quat_mul(p, q, dest) (quat.h:434; the scalar formula at quat.h:446-449, the
//    SSE2 path computes the same) is the Hamilton product p·q: w = p.w q.w − p·q, v = p.w q +
//    q.w p + p × q, so ij = k and glm_quat_mul(p, q) applies q first, as orient's p * q.
//  * Vector rotation: glm_quat_rotatev(q, v, dest) (quat.h:790) is the active rotation of a
//    column vector, (w² − u·u) v + 2(u·v) u + 2w (u × v) — of normalized(q): it normalizes q
//    itself (quat.h:795). Library behaviour, not a fix of the adapter.
//  * Matrices: `mat3` is `vec3 mat3[3]` (types.h:53), COLUMN-major m[col][row]: glm_mat3_mulv
//    (mat3.h:230) computes res[r] = Σ_c m[c][r] v[c]. glm_quat_mat3 (quat.h:555) writes
//    dest[0][1] = 2(xy + wz), i.e. row 1 column 0: the active matrix of orient's
//    matrix_from_quat. Hence orient's row-major m(r, c) = cglm m[c][r]: to_cglm/from_cglm below
//    transpose the storage, not the matrix. Note glm_quat_mat3 scales by s = 2/|q| (quat.h:562),
//    not 2/|q|²: only a unit q gives a rotation matrix (shown by the catalogue, not fixed here).
//  * Angles are radians (glm_quatv "angle (radians)", quat.h:141; euler.h "in radians", :65).
//  * Transforms: cglm's affine transforms are mat4 (column-major, column vectors). orient's
//    Transform (p ↦ s·rotate(r, p) + t) is built with cglm's own builders: glm_translate_make(m,
//    t) (affine.h:52), glm_quat_rotate(m, q, dest) = m·R(q) (quat.h:818) and glm_scale_uni(m, s)
//    = m·diag(s, s, s) (affine.h:112), i.e. T·R·S; applied by glm_mat4_mulv3(m, p, 1, dest)
//    (mat4.h:482), composed by glm_mul (affine-mat.h:51, the affine product, b first), inverted
//    by glm_mat4_inv (mat4.h:618; glm_inv_tr assumes no scale, affine-mat.h:140-150) and read
//    back by glm_decompose(m, t, r, s) (affine.h:230: translation column, rotation as the
//    columns divided by their norms, scale vector) with glm_mat4_quat for the rotation and s[0]
//    for the scale. (Before issue 14 the transforms were left undefined on the ground that the
//    adapter would build and decompose the matrices itself; these builders and glm_decompose
//    are cglm's, so the adapter only converts.)
// Capabilities cglm 0.8.8 lacks, so not defined here (their laws are n/a): rotation vectors
// (no quaternion exp/log in quat.h), nearest rotation and orthonormalization, matrix
// interpolation, and orient's bad-input contract. rotate_sandwich IS defined: cglm has its own
// product and inverse.
#pragma once

#include <cglm/cglm.h>
#include <cglm/version.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/vec3.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace cglm_detail {

/// A versor by value (C arrays cannot be returned); the member keeps versor's 16-byte alignment.
struct CVersor {
  versor v;
};
struct CVec3 {
  vec3 v;
};
struct CMat3 {
  mat3 m;
};

struct CMat4 {
  CGLM_ALIGN_MAT mat4 m;
};

/// orient (w, x, y, z) → cglm [x, y, z, w] through glm_quat_init(q, x, y, z, w) (quat.h:130).
inline CVersor to_cglm(const Quat<float>& q) {
  CVersor r;
  glm_quat_init(r.v, q.x, q.y, q.z, q.w);
  return r;
}
/// cglm [x, y, z, w] → orient (w, x, y, z): the real part is q[3] (quat.h:78, glm_quat_real :352).
inline Quat<float> from_cglm(const versor q) { return {q[3], q[0], q[1], q[2]}; }
inline CVec3 to_cglm(const Vec3<float>& a) { return {{a.x, a.y, a.z}}; }
inline Vec3<float> from_cglm3(const vec3 a) { return {a[0], a[1], a[2]}; }
/// orient's row-major m(r, c) → cglm's column-major m[c][r] (the same matrix; mat3.h:230).
inline CMat3 to_cglm(const Mat3<float>& a) {
  CMat3 g;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) g.m[c][r] = a.m[r][c];
  return g;
}
inline Mat3<float> from_cglm(const mat3 g) {
  Mat3<float> a;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) a.m[r][c] = g[c][r];
  return a;
}

/// orient's Transform → the mat4 T·R·S of cglm's builders (see the header comment).
inline CMat4 to_cglm(const Transform<float>& a) {
  CMat4 t, r;
  CVec3 tr = to_cglm(a.translation);
  CVersor q = to_cglm(a.rotation);
  glm_translate_make(t.m, tr.v);
  glm_quat_rotate(t.m, q.v, r.m);
  glm_scale_uni(r.m, a.scale);
  return r;
}
/// mat4 → orient's Transform by glm_decompose (affine.h:230) and glm_mat4_quat (mat4.h:428).
inline Transform<float> from_cglm(CMat4 m) {
  CGLM_ALIGN(16) vec4 t;
  CMat4 r;
  CVec3 sc;
  glm_decompose(m.m, t, r.m, sc.v);
  CVersor q;
  glm_mat4_quat(r.m, q.v);
  Transform<float> a;
  a.translation = Vec3<float>{t[0], t[1], t[2]};
  a.rotation = from_cglm(q.v);
  a.scale = sc.v[0];
  return a;
}

/// The euler.h builders: angles in [X, Y, Z] order whatever the sequence (euler.h:9-14), a mat4 out.
using EulerBuilder = void (*)(vec3, mat4);

/// cglm's [X, Y, Z] angle vector for orient's angles e (in sequence order) of sequence s: the angle
/// about axis a goes to slot axis_index(a) (a Tait–Bryan sequence names each axis once).
inline CVec3 xyz_slots(const EulerSequence& s, const EulerAngles<float>& e) {
  CVec3 v{{0.0f, 0.0f, 0.0f}};
  v.v[orient::axis_index(s.first)] = e[0];
  v.v[orient::axis_index(s.second)] = e[1];
  v.v[orient::axis_index(s.third)] = e[2];
  return v;
}

/// The mat4 of a builder → quaternion by glm_mat4_quat (mat4.h:428; it reads the upper-left 3×3).
inline Quat<float> quat_of(mat4 m) {
  CVersor q;
  glm_mat4_quat(m, q.v);
  return from_cglm(q.v);
}

}  // namespace cglm_detail

/// cglm in float (its only scalar type).
struct CglmBackend {
  using scalar = float;
  using T = float;
  static constexpr std::string_view name = "cglm";
  static std::string version() {
    return std::to_string(CGLM_VERSION_MAJOR) + "." + std::to_string(CGLM_VERSION_MINOR) + "." +
           std::to_string(CGLM_VERSION_PATCH);  // version.h:11-13
  }

  // quat.h:434 glm_quat_mul: Hamilton, p·q applies q first (see the header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    cglm_detail::CVersor p = cglm_detail::to_cglm(a), q = cglm_detail::to_cglm(b), r;
    glm_quat_mul(p.v, q.v, r.v);
    return cglm_detail::from_cglm(r.v);
  }
  // quat.h:300 glm_quat_conjugate: negates x, y, z (negate all, then w back).
  static Quat<T> conjugate(const Quat<T>& q) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q), r;
    glm_quat_conjugate(a.v, r.v);
    return cglm_detail::from_cglm(r.v);
  }
  // quat.h:313 glm_quat_inv: conjugate · (1 / |q|²) ("inverse of non-zero quaternion").
  static Quat<T> inverse(const Quat<T>& q) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q), r;
    glm_quat_inv(a.v, r.v);
    return cglm_detail::from_cglm(r.v);
  }
  // quat.h:240 glm_quat_normalize_to: q / |q|; |q|² <= 0 gives the identity (quat.h:249-252).
  static Quat<T> normalize(const Quat<T>& q) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q), r;
    glm_quat_normalize_to(a.v, r.v);
    return cglm_detail::from_cglm(r.v);
  }
  // quat.h:790 glm_quat_rotatev: active rotation by normalized(q) (it normalizes, quat.h:795).
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q);
    cglm_detail::CVec3 v = cglm_detail::to_cglm(p), r;
    glm_quat_rotatev(a.v, v.v, r.v);
    return cglm_detail::from_cglm3(r.v);
  }
  // q·(0, p)·q⁻¹ with cglm's own glm_quat_mul (quat.h:434) and glm_quat_inv (quat.h:313):
  // independent of glm_quat_rotatev's closed form.
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q), pure, inv, t, r;
    glm_quat_init(pure.v, p.x, p.y, p.z, 0.0f);
    glm_quat_inv(a.v, inv.v);
    glm_quat_mul(a.v, pure.v, t.v);
    glm_quat_mul(t.v, inv.v, r.v);
    return {r.v[0], r.v[1], r.v[2]};
  }
  // quat.h:555 glm_quat_mat3 (column-major, converted); mat3.h:259 glm_mat3_quat (Shepperd-style
  // branch on the trace and the largest diagonal entry).
  static Mat3<T> to_matrix(const Quat<T>& q) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q);
    cglm_detail::CMat3 m;
    glm_quat_mat3(a.v, m.m);
    return cglm_detail::from_cglm(m.m);
  }
  static Quat<T> from_matrix(const Mat3<T>& m) {
    cglm_detail::CMat3 g = cglm_detail::to_cglm(m);
    cglm_detail::CVersor r;
    glm_mat3_quat(g.m, r.v);
    return cglm_detail::from_cglm(r.v);
  }
  // mat3.h:150 glm_mat3_mul(m1, m2, dest) = m1·m2; mat3.h:230 glm_mat3_mulv(m, v, dest) = m·v.
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    cglm_detail::CMat3 ga = cglm_detail::to_cglm(a), gb = cglm_detail::to_cglm(b), r;
    glm_mat3_mul(ga.m, gb.m, r.m);
    return cglm_detail::from_cglm(r.m);
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    cglm_detail::CMat3 g = cglm_detail::to_cglm(a);
    cglm_detail::CVec3 x = cglm_detail::to_cglm(v), r;
    glm_mat3_mulv(g.m, x.v, r.v);
    return cglm_detail::from_cglm3(r.v);
  }
  // quat.h:146 glm_quatv(q, angle, axis) = (sin(angle/2) k, cos(angle/2)) with k = the axis
  // normalized by cglm (quat.h:154). Argument order: angle before axis.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    cglm_detail::CVec3 k = cglm_detail::to_cglm(axis);
    cglm_detail::CVersor r;
    glm_quatv(r.v, angle, k.v);
    return cglm_detail::from_cglm(r.v);
  }
  // quat.h:399 glm_quat_angle = 2 atan2(|v|, w) ∈ [0, 2π]; quat.h:416 glm_quat_axis = v/|v|
  // (glm_vec3_normalize_to: the zero vector for the identity, vec3.h:563-566).
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    cglm_detail::CVersor a = cglm_detail::to_cglm(q);
    cglm_detail::CVec3 axis;
    glm_quat_axis(a.v, axis.v);
    const float angle = glm_quat_angle(a.v);
    return {cglm_detail::from_cglm3(axis.v), angle};
  }
  // quat.h:199 glm_quat_from_vecs(a, b, dest): the half-way quaternion (a × b, 1 + a·b)
  // normalized; identity for a·b >= 1 − FLT_EPSILON, an orthogonal axis (glm_vec3_ortho) for
  // a·b < −1 + FLT_EPSILON. Its contract (quat.h:193-194) REQUIRES unit vectors; the catalogue
  // passes any nonzero vectors, so the adapter normalizes both with orient::normalized first
  // (said in library_functions).
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    cglm_detail::CVec3 ga = cglm_detail::to_cglm(orient::normalized(a));
    cglm_detail::CVec3 gb = cglm_detail::to_cglm(orient::normalized(b));
    cglm_detail::CVersor r;
    glm_quat_from_vecs(ga.v, gb.v, r.v);
    return cglm_detail::from_cglm(r.v);
  }

  // Transforms as cglm mat4 (see the header comment).
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) {
    cglm_detail::CMat4 m = cglm_detail::to_cglm(a);
    cglm_detail::CVec3 v = cglm_detail::to_cglm(p), r;
    glm_mat4_mulv3(m.m, v.v, 1.0f, r.v);
    return cglm_detail::from_cglm3(r.v);
  }
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) {
    cglm_detail::CMat4 ma = cglm_detail::to_cglm(a), mb = cglm_detail::to_cglm(b), r;
    glm_mul(ma.m, mb.m, r.m);
    return cglm_detail::from_cglm(r);
  }
  static Transform<T> transform_inverse(const Transform<T>& a) {
    cglm_detail::CMat4 m = cglm_detail::to_cglm(a), r;
    glm_mat4_inv(m.m, r.m);
    return cglm_detail::from_cglm(r);
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The cglm function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "glm_quat_mul"},
            {"conjugate", "glm_quat_conjugate"},
            {"inverse", "glm_quat_inv"},
            {"normalize", "glm_quat_normalize_to"},
            {"rotate", "glm_quat_rotatev"},
            {"rotate_sandwich", "glm_quat_mul, glm_quat_inv"},
            {"to_matrix", "glm_quat_mat3"},
            {"from_matrix", "glm_mat3_quat"},
            {"matrix_multiply", "glm_mat3_mul"},
            {"matrix_apply", "glm_mat3_mulv"},
            {"from_axis_angle", "glm_quatv(q, angle, axis)"},
            {"to_axis_angle", "glm_quat_axis, glm_quat_angle"},
            {"rotation_between", "glm_quat_from_vecs (inputs normalized by orient::normalized)"},
            {"transform_apply", "glm_translate_make, glm_quat_rotate, glm_scale_uni, glm_mat4_mulv3"},
            {"transform_compose", "glm_translate_make, glm_quat_rotate, glm_scale_uni, glm_mul, glm_decompose, glm_mat4_quat"},
            {"transform_inverse", "glm_translate_make, glm_quat_rotate, glm_scale_uni, glm_mat4_inv, glm_decompose, glm_mat4_quat"}};
  }

  /// The conventions cglm documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Considered (paths relative to /usr/include/cglm) and not declared: glm_quat_angle
  /// ("returns angle of quaternion", quat.h:393: 2 atan2(|v|, w) in [0, 2pi], not documented) and
  /// glm_quat_axis ("axis of quaternion", quat.h:409: the zero vector for the identity, not
  /// documented); glm_quat_inv ("inverse of non-zero quaternion", quat.h:306: a true inverse);
  /// glm_euler_angles' lock branch ("Not a unique solution", euler.h:86: the third intrinsic
  /// angle set to 0, as orient does; no range documented); glm_quat_from_vecs at π (an axis from
  /// glm_vec3_ortho, quat.h:209, within orient's contract).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
};

// Euler conventions (euler.h). Each builder takes the angles as [X-angle, Y-angle, Z-angle]
// whatever its order (euler.h:9-14) and returns a mat4; the adapter puts orient's angle about
// axis a into slot a (cglm_detail::xyz_slots) and converts the mat4 with glm_mat4_quat.
// The mapping was established NUMERICALLY (/tmp program, not kept): for each of the 6 named
// builders glm_euler_abc (euler.h:110-316), glm_euler (:148, = glm_euler_xyz) and the 6 orders of
// glm_euler_by_order (:355), 50 random triples in (−3.1, 3.1) were compared with
// orient::quat_from_euler for all 24 orient sequences × 6 permutations of the arguments: each
// function matches exactly one intrinsic sequence (to 4e-7 rad in float, and its equivalent
// reversed extrinsic sequence), namely glm_euler_abc / GLM_EULER_ABC = orient's INTRINSIC a-b-c,
// R = R_a(θa)·R_b(θb)·R_c(θc), with θa = angles[a] etc. — e.g. glm_euler_zyx(v) =
// Rz(v[2])·Ry(v[1])·Rx(v[0]). The only extractor, glm_euler_angles(mat4, dest) (euler.h:72),
// inverts glm_euler_xyz: dest = [X, Y, Z] with Y = asin(m[2][0]) ∈ [−π/2, π/2] and X, Z from
// atan2 ∈ (−π, π] (orient's canonical ranges); round trip on 1000 random triples to 4e-7. At
// exact lock (m[2][0] = ±1, euler.h:80-95) it sets Z (the third intrinsic angle) to 0 and puts
// the whole turn in X, orient's choice; it has no lock flag. The other 11 builders have no
// extractor in cglm (from_quat empty).
inline std::vector<EulerConvention<float>> CglmBackend::euler_conventions() {
  namespace cd = cglm_detail;
  using orient::Axis;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  std::vector<EulerConvention<T>> out;
  const auto named = [&out](EulerSequence s, const char* fname, cd::EulerBuilder f) {
    EulerConvention<T> c;
    c.sequence = s;
    c.functions = std::string(fname) + " + glm_mat4_quat";
    c.to_quat = [s, f](const EulerAngles<T>& e) {
      cd::CVec3 v = cd::xyz_slots(s, e);
      mat4 m;
      f(v.v, m);
      return cd::quat_of(m);
    };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  };
  named(EulerSequence::intrinsic(X, Y, Z), "glm_euler_xyz", glm_euler_xyz);
  // The one extractor: glm_quat_mat4 (quat.h:461) + glm_euler_angles (euler.h:72), [X, Y, Z] =
  // orient's order for intrinsic x-y-z.
  out.back().functions = "glm_euler_xyz + glm_mat4_quat, glm_quat_mat4 + glm_euler_angles";
  out.back().from_quat = [](const Quat<T>& q) {
    cd::CVersor a = cd::to_cglm(q);
    mat4 m;
    glm_quat_mat4(a.v, m);
    cd::CVec3 d;
    glm_euler_angles(m, d.v);
    return EulerAngles<T>{{d.v[0], d.v[1], d.v[2]}};
  };
  named(EulerSequence::intrinsic(X, Z, Y), "glm_euler_xzy", glm_euler_xzy);
  named(EulerSequence::intrinsic(Y, X, Z), "glm_euler_yxz", glm_euler_yxz);
  named(EulerSequence::intrinsic(Y, Z, X), "glm_euler_yzx", glm_euler_yzx);
  named(EulerSequence::intrinsic(Z, X, Y), "glm_euler_zxy", glm_euler_zxy);
  named(EulerSequence::intrinsic(Z, Y, X), "glm_euler_zyx", glm_euler_zyx);
  // glm_euler_by_order(angles, ord, dest) (euler.h:355): its own formulas, the same meaning.
  const auto by_order = [&out](EulerSequence s, const char* oname, glm_euler_seq ord) {
    EulerConvention<T> c;
    c.sequence = s;
    c.functions = std::string("glm_euler_by_order(") + oname + ") + glm_mat4_quat";
    c.to_quat = [s, ord](const EulerAngles<T>& e) {
      cd::CVec3 v = cd::xyz_slots(s, e);
      mat4 m;
      glm_euler_by_order(v.v, ord, m);
      return cd::quat_of(m);
    };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  };
  by_order(EulerSequence::intrinsic(X, Y, Z), "GLM_EULER_XYZ", GLM_EULER_XYZ);
  by_order(EulerSequence::intrinsic(X, Z, Y), "GLM_EULER_XZY", GLM_EULER_XZY);
  by_order(EulerSequence::intrinsic(Y, X, Z), "GLM_EULER_YXZ", GLM_EULER_YXZ);
  by_order(EulerSequence::intrinsic(Y, Z, X), "GLM_EULER_YZX", GLM_EULER_YZX);
  by_order(EulerSequence::intrinsic(Z, X, Y), "GLM_EULER_ZXY", GLM_EULER_ZXY);
  by_order(EulerSequence::intrinsic(Z, Y, X), "GLM_EULER_ZYX", GLM_EULER_ZYX);
  return out;
}

// Interpolators (quat.h), from their code:
//  * glm_quat_slerp(from, to, t, dest) (quat.h:689): documented as SLERP; for dot < 0 it negates
//    FROM (quat.h:701-704), so it takes the short arc (starting at −p, the same rotation as p).
//    Claimed: unit, shortest path, exact slerp, monotone (as rotations; note that because it is
//    from that is negated, the 4D path starts at −p, which a law measuring the 4D angle from p
//    sees). Two branches the laws will judge: |dot| >= 1
//    returns `from` for every t (quat.h:696-699), and sinθ < 0.001 falls back to
//    glm_quat_lerp(from, to) with the ORIGINAL, unflipped from (quat.h:709-711), unnormalized.
//  * glm_quat_nlerp (quat.h:667): to or −to by the sign of the dot (dot >= 0 keeps to, as
//    orient::shortest_path), glm_quat_lerp, glm_quat_normalize. Its exact-arithmetic twin is
//    orient::nlerp(p, q, t, Path::shortest) in Reference precision.
//  * glm_quat_lerp (quat.h:636) = glm_vec4_lerp: from + t (to − from) (vec4.h:863), neither
//    normalized nor sign-aligned; glm_quat_lerpc (quat.h:651) the same with t clamped to [0, 1]
//    (vec4.h:885), identical on the catalogue's t ∈ [0, 1]. Exact twin: orient::lerp as given.
inline std::vector<Interpolator<float>> CglmBackend::interpolators() {
  namespace cd = cglm_detail;
  using Fn = void (*)(versor, versor, float, versor);
  const auto call = [](Fn f) {
    return [f](const Quat<T>& p, const Quat<T>& q, const T& t) {
      cd::CVersor a = cd::to_cglm(p), b = cd::to_cglm(q), r;
      f(a.v, b.v, t, r.v);
      return cd::from_cglm(r.v);
    };
  };
  std::vector<Interpolator<T>> v;
  {
    Interpolator<T> m;
    m.name = "slerp";
    m.functions = "glm_quat_slerp";
    m.traits = InterpolatorTraits{};
    m.traits.exact_slerp = true;
    m.fn = call(glm_quat_slerp);
    v.push_back(std::move(m));
  }
  {
    Interpolator<T> m;
    m.name = "nlerp";
    m.functions = "glm_quat_nlerp";
    m.traits = InterpolatorTraits{};
    m.traits.linear_blend = true;
    m.fn = call(glm_quat_nlerp);
    m.exact = [](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return orient::nlerp(p, q, t, orient::Path::shortest);
    };
    v.push_back(std::move(m));
  }
  using Named = std::pair<const char*, Fn>;
  for (const auto& [mname, f] : {Named{"lerp", glm_quat_lerp}, Named{"lerpc", glm_quat_lerpc}}) {
    Interpolator<T> m;
    m.name = mname;
    m.functions = std::string("glm_quat_") + mname;
    m.traits = InterpolatorTraits{};
    m.traits.normalizes = false;
    m.traits.shortest_path = false;
    m.traits.linear_blend = true;
    m.fn = call(f);
    m.exact = [](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return orient::lerp(p, q, t, orient::Path::as_given);
    };
    v.push_back(std::move(m));
  }
  return v;
}

// Every public rotation function of cglm 0.8.8 (quat.h, euler.h, mat3.h, mat4.h, affine*.h, vec3.h,
// cam.h; the struct and compiled APIs as one entry each), read from the installed headers (paths
// under /usr/include): wrapped by a capability, or listed with the reason no law can check it
// (backend.hpp, ApiFunction).
inline std::vector<ApiFunction> CglmBackend::api_functions() {
  return {
      {"glm_quat_identity",
       "cglm/quat.h:95", "",
       "writes the constant identity: no input to check a law on"},
      {"glm_quat_identity_array",
       "cglm/quat.h:110", "",
       "glm_quat_identity over an array"},
      {"glm_quat_init(q, x, y, z, w)",
       "cglm/quat.h:130", "",
       "component initialization [x, y, z, w]: the adapter's conversion into cglm, exercised by every capability"},
      {"glm_quatv(q, angle, axis)",
       "cglm/quat.h:146", "from_axis_angle",
       ""},
      {"glm_quat(q, angle, x, y, z)",
       "cglm/quat.h:173", "",
       "glm_quatv with the axis as three floats (quat.h:173-177): the same code as from_axis_angle"},
      {"glm_quat_copy",
       "cglm/quat.h:186", "",
       "a copy, no computation"},
      {"glm_quat_from_vecs(a, b, dest)",
       "cglm/quat.h:199", "rotation_between",
       ""},
      {"glm_quat_norm",
       "cglm/quat.h:228", "",
       "the 4-vector norm; no capability of the contract (normalize covers its use)"},
      {"glm_quat_normalize_to",
       "cglm/quat.h:240", "normalize",
       ""},
      {"glm_quat_normalize",
       "cglm/quat.h:276", "",
       "in-place glm_quat_normalize_to(q, q) (quat.h:276-278): the same code as normalize"},
      {"glm_quat_dot",
       "cglm/quat.h:288", "",
       "the 4-vector dot product; no capability of the contract"},
      {"glm_quat_conjugate",
       "cglm/quat.h:300", "conjugate",
       ""},
      {"glm_quat_inv",
       "cglm/quat.h:313", "inverse",
       ""},
      {"glm_quat_add / glm_quat_sub (2 functions)",
       "cglm/quat.h:328", "",
       "4-vector sums, no rotation"},
      {"glm_quat_real / glm_quat_imag (2 functions)",
       "cglm/quat.h:352", "",
       "component accessors (q[3], q[0..2]): no computation"},
      {"glm_quat_imagn",
       "cglm/quat.h:377", "to_axis_angle",
       ""},
      {"glm_quat_imaglen",
       "cglm/quat.h:388", "to_axis_angle",
       ""},
      {"glm_quat_angle",
       "cglm/quat.h:399", "to_axis_angle",
       ""},
      {"glm_quat_axis",
       "cglm/quat.h:416", "to_axis_angle",
       ""},
      {"glm_quat_mul(p, q, dest)",
       "cglm/quat.h:434", "multiply",
       ""},
      {"glm_quat_mat4",
       "cglm/quat.h:461", "euler.from_quat[intrinsic xyz]",
       ""},
      {"glm_quat_mat4t",
       "cglm/quat.h:508", "",
       "the transposed glm_quat_mat4, i.e. the matrix of the inverse rotation (quat.h:508-546, its own formula): no capability of the contract returns the inverse's matrix"},
      {"glm_quat_mat3",
       "cglm/quat.h:555", "to_matrix",
       ""},
      {"glm_quat_mat3t",
       "cglm/quat.h:594", "",
       "the transposed glm_quat_mat3 (quat.h:594-627): the inverse rotation's matrix, no capability of the contract"},
      {"glm_quat_lerp",
       "cglm/quat.h:636", "interpolate[lerp]",
       ""},
      {"glm_quat_lerpc",
       "cglm/quat.h:651", "interpolate[lerpc]",
       ""},
      {"glm_quat_nlerp",
       "cglm/quat.h:667", "interpolate[nlerp]",
       ""},
      {"glm_quat_slerp",
       "cglm/quat.h:689", "interpolate[slerp]",
       ""},
      {"glm_quat_look(eye, ori, dest)",
       "cglm/quat.h:732", "",
       "a view matrix from an eye position and an orientation: no capability of the contract (no law for look-at)"},
      {"glm_quat_for(dir, up, dest)",
       "cglm/quat.h:750", "",
       "look-at orientation from a direction and an up vector: no capability of the contract"},
      {"glm_quat_forp(from, to, up, dest)",
       "cglm/quat.h:775", "",
       "glm_quat_for(to - from, up) (quat.h:775-779): look-at, no capability of the contract"},
      {"glm_quat_rotatev(q, v, dest)",
       "cglm/quat.h:790", "rotate",
       ""},
      {"glm_quat_rotate(m, q, dest)",
       "cglm/quat.h:818", "transform_apply",
       ""},
      {"glm_quat_rotate_at / glm_quat_rotate_atm (2 functions)",
       "cglm/quat.h:833", "",
       "rotation of a transform about a pivot (translate, glm_quat_rotate, translate back): no capability takes a pivot"},
      {"glm_mat3_quat(m, dest)",
       "cglm/mat3.h:259", "from_matrix",
       ""},
      {"glm_mat4_quat(m, dest)",
       "cglm/mat4.h:428", "euler.to_quat[intrinsic xyz]",
       ""},
      {"glm_mat3_mul(m1, m2, dest)",
       "cglm/mat3.h:150", "matrix_multiply",
       ""},
      {"glm_mat3_mulv(m, v, dest)",
       "cglm/mat3.h:230", "matrix_apply",
       ""},
      {"glm_mat3_transpose_to / glm_mat3_transpose (2 functions)",
       "cglm/mat3.h:184", "",
       "the transpose of any matrix (a rotation's inverse): no capability of the contract inverts a matrix"},
      {"glm_mat3_inv",
       "cglm/mat3.h:341", "",
       "the general 3x3 inverse (adjugate over determinant): no capability of the contract inverts a matrix"},
      {"glm_mat4_mul(m1, m2, dest)",
       "cglm/mat4.h:299", "",
       "the general 4x4 product: transform_compose wraps glm_mul, cglm's affine product (affine-mat.h:51)"},
      {"glm_mat4_mulv3(m, v, last, dest)",
       "cglm/mat4.h:482", "transform_apply",
       ""},
      {"glm_mat4_inv(mat, dest)",
       "cglm/mat4.h:618", "transform_inverse",
       ""},
      {"glm_mat4_inv_fast",
       "cglm/mat4.h:681", "",
       "glm_mat4_inv with a reciprocal approximation ('You will lose precision, glm_mat4_inv is more accurate', mat4.h:676): transform_inverse wraps the accurate one"},
      {"glm_mul(m1, m2, dest)",
       "cglm/affine-mat.h:51", "transform_compose",
       ""},
      {"glm_mul_rot(m1, m2, dest)",
       "cglm/affine-mat.h:109", "transform_apply",
       ""},
      {"glm_inv_tr(mat)",
       "cglm/affine-mat.h:158", "",
       "the inverse of a rotation + translation matrix (affine-mat.h:140-150, transposes the rotation part): wrong for a scaled transform by design; the contract's transforms carry a scale, so transform_inverse wraps glm_mat4_inv"},
      {"glm_translate_make(m, v)",
       "cglm/affine.h:52", "transform_apply",
       ""},
      {"glm_scale_uni(m, s)",
       "cglm/affine.h:112", "transform_apply",
       ""},
      {"glm_rotate_make(m, angle, axis)",
       "cglm/affine.h:128", "",
       "the axis-angle matrix (Rodrigues, axis normalized; affine.h:128-151): no capability maps an axis-angle to a matrix (to_matrix takes a quaternion)"},
      {"glm_decompose(m, t, r, s)",
       "cglm/affine.h:230", "transform_compose",
       ""},
      {"glm_decompose_rs(m, r, s)",
       "cglm/affine.h:190", "",
       "the rotation and scale part of glm_decompose, which calls it (affine.h:230-233): the same code as the transform read-back"},
      {"glm_decompose_scalev(m, s)",
       "cglm/affine.h:158", "",
       "the column norms, the scale part of glm_decompose_rs: the same code"},
      {"glm_uniscaled(m)",
       "cglm/affine.h:174", "",
       "a predicate on the scale vector, no rotation"},
      {"glm_rotate_x / glm_rotate_y / glm_rotate_z (3 functions)",
       "cglm/affine-pre.h:144", "",
       "a transform times the elementary rotation about one axis: no capability of the contract (an elementary rotation)"},
      {"glm_rotate(m, angle, axis)",
       "cglm/affine-pre.h:218", "",
       "m times glm_rotate_make(angle, axis) (affine-pre.h:218-222): the axis-angle matrix, no capability of the contract"},
      {"glm_rotate_at / glm_rotate_atm (2 functions)",
       "cglm/affine-pre.h:235", "",
       "rotation about a pivot: no capability takes a pivot"},
      {"glm_rotated_x / glm_rotated_y / glm_rotated_z / glm_rotated / glm_rotated_at (5 functions)",
       "cglm/affine-post.h:121", "",
       "the post-multiplied (rotation applied after m) twins of glm_rotate_*: the same axis-angle matrix, no capability of the contract"},
      {"glm_vec3_rotate(v, angle, axis)",
       "cglm/vec3.h:637", "",
       "Rodrigues' rotation of a vector by an axis-angle (vec3.h:637-660): no capability rotates a vector by an axis-angle"},
      {"glm_vec3_rotate_m4(m, v, dest)",
       "cglm/vec3.h:675", "",
       "the upper-left 3x3 of m applied to v (vec3.h:675-690): the matrix_apply of a mat4, same arithmetic as glm_mat3_mulv"},
      {"glm_vec3_rotate_m3(m, v, dest)",
       "cglm/vec3.h:698", "",
       "m applied to v column by column (vec3.h:698-712): a second matrix-vector product; matrix_apply wraps glm_mat3_mulv"},
      {"glm_vec3_ortho(v, dest)",
       "cglm/vec3.h:811", "",
       "a vector orthogonal to v (used by glm_quat_from_vecs for antiparallel inputs): not a rotation"},
      {"glm_euler_order(ord, dest)",
       "cglm/euler.h:60", "",
       "decodes a glm_euler_seq into three axis indices: no rotation"},
      {"glm_euler_angles(m, dest)",
       "cglm/euler.h:72", "euler.from_quat[intrinsic xyz]",
       ""},
      {"glm_euler_xyz",
       "cglm/euler.h:110", "euler.to_quat[intrinsic xyz]",
       ""},
      {"glm_euler",
       "cglm/euler.h:148", "",
       "glm_euler_xyz(angles, dest) (euler.h:148-150): the same code as euler.to_quat[intrinsic xyz]"},
      {"glm_euler_xzy",
       "cglm/euler.h:160", "euler.to_quat[intrinsic xzy]",
       ""},
      {"glm_euler_yxz",
       "cglm/euler.h:200", "euler.to_quat[intrinsic yxz]",
       ""},
      {"glm_euler_yzx",
       "cglm/euler.h:239", "euler.to_quat[intrinsic yzx]",
       ""},
      {"glm_euler_zxy",
       "cglm/euler.h:278", "euler.to_quat[intrinsic zxy]",
       ""},
      {"glm_euler_zyx",
       "cglm/euler.h:316", "euler.to_quat[intrinsic zyx]",
       ""},
      {"glm_euler_by_order(angles, ord, dest)",
       "cglm/euler.h:355", "euler.to_quat[intrinsic * #2]",
       ""},
      {"glm_lookat / glm_look / glm_look_anyup (3 functions)",
       "cglm/cam.h:350", "",
       "view matrices from eye, target or direction and up: no capability of the contract (no law for look-at)"},
      {"glms_quat_mul (and every other glms_ function of the struct API)",
       "cglm/struct/quat.h:325", "",
       "the by-value struct API: each glms_ function calls the glm_ function of the same name on the struct's raw array (e.g. struct/quat.h glms_quat_mul calls glm_quat_mul): the same code"},
      {"glmc_quat_mul (and every other glmc_ function of the compiled API)",
       "cglm/call/quat.h:102", "",
       "the compiled copies in libcglm.so of the inline glm_ functions (call.h); the adapter uses the inline API, the same source"}
  };
}

}  // namespace orientcheck::backends
