// properties/backends/glm.hpp — glm 0.9.9.8 as a backend of the catalogue (issue #4).
//
// glm is header-only; the adapter only converts between glm's types and orient's and calls the
// glm function named in each member. Evidence for every convention is the glm header cited
// (paths relative to /usr/include/glm, version 0.9.9.8) and, for the Euler functions, the
// numerical identification described at euler_conventions().
//
// Conventions of glm, and how they are mapped:
//  * Quaternion argument order: detail/type_quat.hpp:91 declares `qua(T w, T x, T y, T z)`,
//    real part first (checked for the installed 0.9.9.8 only). Storage is `T x, y, z, w`
//    (detail/type_quat.hpp:45-48 and 54-58) unless
//    GLM_FORCE_QUAT_DATA_WXYZ, which this adapter does NOT define: the adapter only uses the
//    named members .w .x .y .z and the (w, x, y, z) constructor, so storage order never matters.
//  * Product: detail/type_quat.inl operator*=(qua) is the Hamilton product (w = p.w q.w − p·q,
//    v = p.w q + q.w p + p × q), so glm's ij = k and `a * b` applies b first, as in orient.
//  * Vector rotation: `q * vec3` (detail/type_quat.inl operator*(qua, vec3)) is the active
//    rotation v + 2w(u × v) + 2u × (u × v) of a column vector, as orient::rotate.
//  * Matrices: glm's mat3 is column-major, m[c][r] is column c, row r (detail/type_mat3x3.hpp);
//    mat3_cast (gtc/quaternion.inl:41) returns the active rotation matrix acting on column
//    vectors (Result[0] is the image of x). Hence orient's row-major m(r, c) = glm m[c][r]:
//    to_glm/from_glm below transpose the storage, not the matrix.
//  * Angles are radians (glm has no GLM_FORCE_DEGREES since 0.9.6).
//  * Matrix interpolation: gtx/matrix_interpolation.hpp:54 interpolate(m1, m2, delta) (mat4) is
//    axisAngleMatrix(axis, angle·delta)·m1 with (axis, angle) = axisAngle(m2·m1ᵀ)
//    (gtx/matrix_interpolation.inl:120-131): m1 at delta = 0, the rotation applied on the left.
//    The adapter embeds orient's 3×3 as the upper-left block of a mat4 (translation 0) and reads
//    the block back.
//  * Transforms: orient's Transform (p ↦ s·rotate(r, p) + t) is the mat4 glm::translate(t) ·
//    glm::mat4_cast(r) · glm::scale((s, s, s)) (gtx/transform.hpp:39, 54; column vectors, so the
//    scale acts first); apply is mat4 · vec4(p, 1), compose the mat4 product (b first),
//    inverse glm::affineInverse (gtc/matrix_inverse.hpp:37); back to orient by glm::decompose
//    (gtx/matrix_decompose.hpp:39: scale, orientation, translation, skew, perspective), the scale
//    being its x component.
// The only GLM_ macro defined is GLM_ENABLE_EXPERIMENTAL, required by the gtx headers
// (gtx/quaternion.hpp, gtx/euler_angles.hpp, gtx/orthonormalize.hpp); it changes no semantics.
#pragma once

#ifndef GLM_ENABLE_EXPERIMENTAL
#define GLM_ENABLE_EXPERIMENTAL
#endif
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/ext/matrix_common.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/matrix_decompose.hpp>
#include <glm/gtx/matrix_interpolation.hpp>
#include <glm/gtx/orthonormalize.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/transform.hpp>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include <orient/interpolate.hpp>
#include <orient/vec3.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace glm_detail {

template <class T>
glm::qua<T, glm::defaultp> to_glm(const Quat<T>& q) {
  return glm::qua<T, glm::defaultp>(q.w, q.x, q.y, q.z);  // (w, x, y, z): detail/type_quat.hpp:91
}
template <class T>
Quat<T> from_glm(const glm::qua<T, glm::defaultp>& q) {
  return {q.w, q.x, q.y, q.z};
}
template <class T>
glm::vec<3, T, glm::defaultp> to_glm(const Vec3<T>& v) {
  return glm::vec<3, T, glm::defaultp>(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_glm(const glm::vec<3, T, glm::defaultp>& v) {
  return {v.x, v.y, v.z};
}
/// orient's row-major m(r, c) → glm's column-major M[c][r] (same matrix).
template <class T>
glm::mat<3, 3, T, glm::defaultp> to_glm(const Mat3<T>& m) {
  glm::mat<3, 3, T, glm::defaultp> g(T(1));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g[c][r] = m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return g;
}
template <class T>
Mat3<T> from_glm(const glm::mat<3, 3, T, glm::defaultp>& g) {
  Mat3<T> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = g[c][r];
  return m;
}

template <class T>
using gmat4 = glm::mat<4, 4, T, glm::defaultp>;
/// orient's 3×3 as the upper-left block of a mat4 (no translation), and back.
template <class T>
gmat4<T> to_glm4(const Mat3<T>& m) {
  return gmat4<T>(to_glm(m));
}
template <class T>
Mat3<T> from_glm4(const gmat4<T>& g) {
  return from_glm(glm::mat<3, 3, T, glm::defaultp>(g));
}
/// orient's Transform → translate(t) · mat4_cast(r) · scale((s, s, s)) (gtx/transform.hpp:39, 54).
template <class T>
gmat4<T> to_glm(const Transform<T>& a) {
  using gvec3 = glm::vec<3, T, glm::defaultp>;
  return glm::translate(to_glm(a.translation)) * glm::mat4_cast(to_glm(a.rotation)) * glm::scale(gvec3(a.scale));
}
/// mat4 → orient's Transform by glm::decompose (gtx/matrix_decompose.hpp:39); the scale is its x
/// component (a uniform scale gives three equal ones). decompose returns false, leaving its
/// outputs unwritten, when m[3][3] == 0 or the matrix is singular (gtx/matrix_decompose.inl):
/// the outputs start as NaN, so such a result shows as a non-finite transform, not as garbage.
template <class T>
Transform<T> from_glm(const gmat4<T>& m) {
  const T nan = std::numeric_limits<T>::quiet_NaN();
  glm::vec<3, T, glm::defaultp> scale(nan), translation(nan), skew(nan);
  glm::vec<4, T, glm::defaultp> perspective(nan);
  glm::qua<T, glm::defaultp> orientation(nan, nan, nan, nan);
  (void)glm::decompose(m, scale, orientation, translation, skew, perspective);
  Transform<T> a;
  a.translation = from_glm(translation);
  a.rotation = from_glm(orientation);
  a.scale = scale.x;
  return a;
}

using orient::Axis;
/// One gtx/euler_angles.hpp pair: eulerAngleABC(t1, t2, t3) -> mat4 and
/// extractEulerAngleABC(mat4, t1, t2, t3). The quaternion goes to mat4 by glm::mat4_cast, the
/// matrix back by glm::quat_cast (gtc/quaternion.inl:120, the upper-left 3×3).
template <class T, class Make, class Extract>
EulerConvention<T> gtx_pair(EulerSequence s, std::string abc, Make make, Extract extract) {
  EulerConvention<T> c;
  c.sequence = s;
  c.functions = "glm::eulerAngle" + abc + " + glm::quat_cast, glm::mat4_cast + glm::extractEulerAngle" + abc;
  c.to_quat = [make](const EulerAngles<T>& a) { return from_glm<T>(glm::quat_cast(make(a[0], a[1], a[2]))); };
  c.from_quat = [extract](const Quat<T>& q) {
    T t1(0), t2(0), t3(0);
    extract(glm::mat4_cast(to_glm(q)), t1, t2, t3);
    return EulerAngles<T>{{t1, t2, t3}};
  };
  // extractEulerAngle* uses atan2 for the outer angles and atan2 of a non-negative/any-sign
  // pair for the middle one (gtx/euler_angles.inl); sampled outputs lie in orient's ranges
  // (middle in [-pi/2, pi/2] for Tait-Bryan, [0, pi] for proper Euler). glm has no lock flag.
  c.canonical_ranges = true;
  c.reports_gimbal_lock = false;
  return c;
}

}  // namespace glm_detail

template <class T>
struct GlmBackend {
  using scalar = T;
  using gquat = glm::qua<T, glm::defaultp>;
  using gvec3 = glm::vec<3, T, glm::defaultp>;
  using gmat3 = glm::mat<3, 3, T, glm::defaultp>;
  static constexpr std::string_view name = "glm";
  static std::string version() {
    return std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) + "." +
           std::to_string(GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION);
  }

  // detail/type_quat.inl operator*: Hamilton (see the header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return glm_detail::from_glm(glm_detail::to_glm(a) * glm_detail::to_glm(b));
  }
  // ext/quaternion_common.inl:113 conjugate = (w, −x, −y, −z).
  static Quat<T> conjugate(const Quat<T>& q) { return glm_detail::from_glm(glm::conjugate(glm_detail::to_glm(q))); }
  // ext/quaternion_common.inl:119 inverse = conjugate(q) / dot(q, q) (any nonzero q).
  static Quat<T> inverse(const Quat<T>& q) { return glm_detail::from_glm(glm::inverse(glm_detail::to_glm(q))); }
  // ext/quaternion_geometric.inl normalize: q / length(q); zero → (1, 0, 0, 0).
  static Quat<T> normalize(const Quat<T>& q) { return glm_detail::from_glm(glm::normalize(glm_detail::to_glm(q))); }
  // detail/type_quat.inl operator*(qua, vec3): active rotation for unit q.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return glm_detail::from_glm(gvec3(glm_detail::to_glm(q) * glm_detail::to_glm(p)));
  }
  // q·(0, p)·q⁻¹ with glm's own product and glm::inverse: independent of the closed form.
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const gquat g = glm_detail::to_glm(q);
    const gquat r = g * gquat(T(0), p.x, p.y, p.z) * glm::inverse(g);
    return {r.x, r.y, r.z};
  }
  // gtc/quaternion.inl:41 mat3_cast (column-major, converted), gtc/quaternion.inl quat_cast(mat3).
  static Mat3<T> to_matrix(const Quat<T>& q) { return glm_detail::from_glm(glm::mat3_cast(glm_detail::to_glm(q))); }
  static Quat<T> from_matrix(const Mat3<T>& m) { return glm_detail::from_glm(glm::quat_cast(glm_detail::to_glm(m))); }
  // detail/type_mat3x3.inl operator*(mat3, mat3), operator*(mat3, vec3).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return glm_detail::from_glm(gmat3(glm_detail::to_glm(a) * glm_detail::to_glm(b)));
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return glm_detail::from_glm(gvec3(glm_detail::to_glm(a) * glm_detail::to_glm(v)));
  }
  // ext/quaternion_trigonometric.inl:27 angleAxis(angle, v) = (cos(angle/2), v sin(angle/2)),
  // v assumed unit (the contract passes a unit axis).
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return glm_detail::from_glm(glm::angleAxis(angle, glm_detail::to_glm(axis)));
  }
  // ext/quaternion_trigonometric.inl:6 angle (2 acos w, or 2 asin |v| near w = ±1) and :17 axis
  // (v / sqrt(1 − w²), (0, 0, 1) when 1 − w² <= 0).
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const gquat g = glm_detail::to_glm(q);
    return {glm_detail::from_glm(gvec3(glm::axis(g))), T(glm::angle(g))};
  }
  // ext/quaternion_exponential.inl exp(0, r/2) = (cos|r/2|, sin|r/2| r/|r|); identity if
  // |r/2| < epsilon. log(q) = (log|q|, atan2(|v|, w) v/|v|), so the rotation vector is 2 log(q).v.
  static Quat<T> from_rotation_vector(const Vec3<T>& r) {
    return glm_detail::from_glm(glm::exp(gquat(T(0), T(r.x / T(2)), T(r.y / T(2)), T(r.z / T(2)))));
  }
  static Vec3<T> to_rotation_vector(const Quat<T>& q) {
    const gquat l = glm::log(glm_detail::to_glm(q));
    return {T(T(2) * l.x), T(T(2) * l.y), T(T(2) * l.z)};
  }
  // gtx/quaternion.inl:122 rotation(orig, dest) ASSUMES unit vectors (cosTheta = dot(orig, dest),
  // Melax's half-way formula without normalization). The contract passes arbitrary nonzero
  // vectors, so the adapter normalizes both with orient::normalized first (said in functions
  // of the report: "orient::normalized + glm::rotation").
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    return glm_detail::from_glm(
        glm::rotation(glm_detail::to_glm(orient::normalized(a)), glm_detail::to_glm(orient::normalized(b))));
  }
  // gtx/orthonormalize.inl:6 Gram–Schmidt on the columns r[0], r[1], r[2] (glm columns are
  // orient's columns).
  static Mat3<T> orthonormalize(const Mat3<T>& m) { return glm_detail::from_glm(glm::orthonormalize(glm_detail::to_glm(m))); }
  // gtx/matrix_interpolation.hpp:54 interpolate(m1, m2, delta) on the mat4 embeddings.
  static Mat3<T> interpolate_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) {
    return glm_detail::from_glm4(glm::interpolate(glm_detail::to_glm4(a), glm_detail::to_glm4(b), t));
  }
  // ext/matrix_common.hpp:31 mix(mat3 x, mat3 y, a) = x (1 − a) + y a, elementwise (ext/matrix_common.inl).
  static Mat3<T> lerp_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) {
    return glm_detail::from_glm(gmat3(glm::mix(glm_detail::to_glm(a), glm_detail::to_glm(b), t)));
  }
  // Transforms as mat4 (see the header comment): mat4 · vec4(p, 1), mat4 · mat4, affineInverse.
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) {
    const glm::vec<4, T, glm::defaultp> r = glm_detail::to_glm(a) * glm::vec<4, T, glm::defaultp>(p.x, p.y, p.z, T(1));
    return {r.x, r.y, r.z};
  }
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) {
    return glm_detail::from_glm<T>(glm_detail::gmat4<T>(glm_detail::to_glm(a) * glm_detail::to_glm(b)));
  }
  static Transform<T> transform_inverse(const Transform<T>& a) {
    return glm_detail::from_glm<T>(glm::affineInverse(glm_detail::to_glm(a)));
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();

  /// The glm function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "glm::qua operator*(qua, qua)"},
            {"conjugate", "glm::conjugate(qua)"},
            {"inverse", "glm::inverse(qua)"},
            {"normalize", "glm::normalize(qua)"},
            {"rotate", "glm::qua operator*(qua, vec3)"},
            {"rotate_sandwich", "glm::qua operator*(qua, qua), glm::inverse(qua)"},
            {"to_matrix", "glm::mat3_cast(qua)"},
            {"from_matrix", "glm::quat_cast(mat3)"},
            {"matrix_multiply", "glm::mat3 operator*(mat3, mat3)"},
            {"matrix_apply", "glm::mat3 operator*(mat3, vec3)"},
            {"from_axis_angle", "glm::angleAxis(angle, axis)"},
            {"to_axis_angle", "glm::angle(qua), glm::axis(qua)"},
            {"from_rotation_vector", "glm::exp(qua)"},
            {"to_rotation_vector", "glm::log(qua)"},
            {"rotation_between", "glm::rotation(vec3, vec3) (inputs normalized by orient::normalized)"},
            {"orthonormalize", "glm::orthonormalize(mat3)"},
            {"interpolate_matrices", "glm::interpolate(mat4, mat4, T) (gtx/matrix_interpolation)"},
            {"lerp_matrices", "glm::mix(mat3, mat3, T) (ext/matrix_common)"},
            {"transform_apply", "glm::translate, glm::mat4_cast, glm::scale, mat4 operator*(mat4, vec4)"},
            {"transform_compose", "glm::translate, glm::mat4_cast, glm::scale, mat4 operator*(mat4, mat4), glm::decompose"},
            {"transform_inverse", "glm::translate, glm::mat4_cast, glm::scale, glm::affineInverse(mat4), glm::decompose"}};
  }

  static std::vector<ApiFunction> api_functions();

  /// The conventions glm documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Considered (paths relative to /usr/include/glm) and not declared: glm::angle /
  /// glm::axis (ext/quaternion_trigonometric.hpp:36, 43, "Returns the quaternion rotation angle." /
  /// "Returns the q rotation axis.": no range, no axis for the identity documented);
  /// glm::inverse ("Returns the q inverse.", ext/quaternion_common.hpp:101; conjugate / dot, a true
  /// inverse); glm::log (ext/quaternion_exponential.hpp:39, no branch documented);
  /// glm::eulerAngles (gtc/quaternion.hpp:43, "pitch as x, yaw as y, roll as z", no ranges) and
  /// gtx/euler_angles.hpp (no ranges, no lock handling); glm::rotation's antiparallel case
  /// ("any will do as long as it's perpendicular to start", gtx/quaternion.inl:136, a code comment
  /// that agrees with orient's contract: any half turn about an axis perpendicular to the source).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
};

// Euler conventions. Each mapping was established numerically (50 random angle triples, all
// 24 orient sequences × 6 angle permutations, matrix agreement to 1e-12 in double) and agrees
// with the formulas in the cited glm source:
//  * glm::eulerAngles(q) (gtc/quaternion.inl:10) returns (pitch, yaw, roll) with pitch =
//    atan2(2(yz + wx), w² − x² − y² + z²) about x, yaw = asin(−2(xz − wy)) about y, roll =
//    atan2(2(xy + wz), w² + x² − y² − z²) about z. It inverts orient's EXTRINSIC x-y-z with the
//    angles (pitch, yaw, roll) in that order (R = Rz(roll)·Ry(yaw)·Rx(pitch)); equivalently
//    intrinsic z-y-x with (roll, yaw, pitch). Its inverse in glm is the constructor
//    qua(vec3 eulerAngle) (detail/type_quat.inl:204), which matches extrinsic x-y-z likewise.
//    Ranges: pitch and roll from atan2 (−π, π], yaw from asin [−π/2, π/2] — orient's ranges —
//    except the singular branch pitch = 2 atan2(x, w) (gtc/quaternion.inl:28-29), which can
//    reach (−2π, 2π]; canonical_ranges is claimed so that the law shows it.
//  * gtx/euler_angles.hpp eulerAngleABC(t1, t2, t3) (12 functions) is orient's INTRINSIC a-b-c
//    with angles (t1, t2, t3) in that order (R = R_a(t1)·R_b(t2)·R_c(t3)), for every one of the
//    12 names; extractEulerAngleABC(M, t1, t2, t3) inverts it (round trip to 5e-16).
template <class T>
std::vector<EulerConvention<T>> GlmBackend<T>::euler_conventions() {
  using glm_detail::gtx_pair;
  using orient::Axis;
  using M4 = glm::mat<4, 4, T, glm::defaultp>;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  std::vector<EulerConvention<T>> out;
  {
    EulerConvention<T> c;
    c.sequence = EulerSequence::extrinsic(X, Y, Z);
    c.functions = "glm::qua(vec3 eulerAngle), glm::eulerAngles (pitch, yaw, roll)";
    c.to_quat = [](const EulerAngles<T>& a) { return glm_detail::from_glm(gquat(gvec3(a[0], a[1], a[2]))); };
    c.from_quat = [](const Quat<T>& q) {
      const gvec3 v = glm::eulerAngles(glm_detail::to_glm(q));
      return EulerAngles<T>{{v.x, v.y, v.z}};
    };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
#define ORIENTCHECK_GLM_EULER(A, B, C)                                                                   \
  out.push_back(gtx_pair<T>(                                                                             \
      EulerSequence::intrinsic(A, B, C), #A #B #C,                                                       \
      [](const T& t1, const T& t2, const T& t3) -> M4 { return glm::eulerAngle##A##B##C(t1, t2, t3); }, \
      [](const M4& m, T& t1, T& t2, T& t3) { glm::extractEulerAngle##A##B##C(m, t1, t2, t3); }))
  ORIENTCHECK_GLM_EULER(X, Y, Z);
  ORIENTCHECK_GLM_EULER(Y, X, Z);
  ORIENTCHECK_GLM_EULER(X, Z, X);
  ORIENTCHECK_GLM_EULER(X, Y, X);
  ORIENTCHECK_GLM_EULER(Y, X, Y);
  ORIENTCHECK_GLM_EULER(Y, Z, Y);
  ORIENTCHECK_GLM_EULER(Z, Y, Z);
  ORIENTCHECK_GLM_EULER(Z, X, Z);
  ORIENTCHECK_GLM_EULER(X, Z, Y);
  ORIENTCHECK_GLM_EULER(Y, Z, X);
  ORIENTCHECK_GLM_EULER(Z, Y, X);
  ORIENTCHECK_GLM_EULER(Z, X, Y);
#undef ORIENTCHECK_GLM_EULER
  {
    // gtx/euler_angles.hpp:211 yawPitchRoll(yaw, pitch, roll) (gtx/euler_angles.inl: Result[2][1]
    // = −sin(pitch), ...): R = Ry(yaw)·Rx(pitch)·Rz(roll), orient's INTRINSIC y-x-z with the angles
    // in argument order — the same sequence as eulerAngleYXZ by a separate formula (identified
    // numerically in the unit test). glm has no inverse of it (extractEulerAngleYXZ belongs to
    // eulerAngleYXZ), so from_quat is empty.
    EulerConvention<T> c;
    c.sequence = EulerSequence::intrinsic(Y, X, Z);
    c.functions = "glm::yawPitchRoll + glm::quat_cast";
    c.to_quat = [](const EulerAngles<T>& a) { return glm_detail::from_glm<T>(glm::quat_cast(glm::yawPitchRoll(a[0], a[1], a[2]))); };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// Interpolators (ext/quaternion_common.inl):
//  * glm::slerp (line 41): negates y when dot < 0 (shortest path); slerp formula, but for
//    dot > 1 − epsilon a component-wise mix WITHOUT normalization. Claims exact slerp.
//  * glm::mix (line 4): the same without the sign flip: as given (long way when dot < 0).
//  * glm::lerp (line 29): x(1 − a) + y a, not normalized, no sign flip; asserts 0 <= a <= 1
//    (the catalogue's t is in [0, 1]). Its exact-arithmetic counterpart is orient::lerp with
//    Path::as_given (the same formula), evaluated in Reference precision.
template <class T>
std::vector<Interpolator<T>> GlmBackend<T>::interpolators() {
  std::vector<Interpolator<T>> v;
  InterpolatorTraits unit;
  {
    Interpolator<T> m;
    m.name = "slerp";
    m.functions = "glm::slerp(qua, qua, T)";
    m.traits = unit;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return glm_detail::from_glm(glm::slerp(glm_detail::to_glm(p), glm_detail::to_glm(q), t));
    };
    v.push_back(std::move(m));
  }
  {
    Interpolator<T> m;
    m.name = "mix";
    m.functions = "glm::mix(qua, qua, T)";
    m.traits = unit;
    m.traits.shortest_path = false;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return glm_detail::from_glm(glm::mix(glm_detail::to_glm(p), glm_detail::to_glm(q), t));
    };
    v.push_back(std::move(m));
  }
  {
    Interpolator<T> m;
    m.name = "lerp";
    m.functions = "glm::lerp(qua, qua, T)";
    m.traits = unit;
    m.traits.normalizes = false;
    m.traits.shortest_path = false;
    m.traits.linear_blend = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return glm_detail::from_glm(glm::lerp(glm_detail::to_glm(p), glm_detail::to_glm(q), t));
    };
    m.exact = [](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return orient::lerp(p, q, t, orient::Path::as_given);
    };
    v.push_back(std::move(m));
  }
  {
    // ext/quaternion_common.hpp:92 slerp(x, y, a, k) with k = 0 extra spins: the same sign flip and
    // near-parallel lerp as slerp, then sin(angle − a·phi)·x + sin(a·phi)·z over sin(angle) with
    // phi = angle + k·π (ext/quaternion_common.inl): a formula of its own. k ≠ 0 adds whole turns
    // (not an interpolation from p to q along an arc, listed in api_functions()).
    Interpolator<T> m;
    m.name = "slerp_spin0";
    m.functions = "glm::slerp(qua, qua, T, int k = 0)";
    m.traits = unit;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return glm_detail::from_glm(glm::slerp(glm_detail::to_glm(p), glm_detail::to_glm(q), t, 0));
    };
    v.push_back(std::move(m));
  }
  {
    // gtx/quaternion.hpp:141 shortMix(x, y, a): x for a <= 0, y for a >= 1, else y negated when
    // dot < 0 and k0 x + k1 y with k = sin(·θ)/sin θ, θ = atan(sin, cos) (gtx/quaternion.inl):
    // slerp along the short arc.
    Interpolator<T> m;
    m.name = "shortMix";
    m.functions = "glm::shortMix(qua, qua, T)";
    m.traits = unit;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return glm_detail::from_glm(glm::shortMix(glm_detail::to_glm(p), glm_detail::to_glm(q), t));
    };
    v.push_back(std::move(m));
  }
  {
    // gtx/quaternion.hpp:150 fastMix(x, y, a) = normalize(x (1 − a) + y a) (gtx/quaternion.inl):
    // nlerp, no sign flip. Its exact-arithmetic counterpart is orient::nlerp with Path::as_given
    // (the same formula) in Reference precision.
    Interpolator<T> m;
    m.name = "fastMix";
    m.functions = "glm::fastMix(qua, qua, T)";
    m.traits = unit;
    m.traits.shortest_path = false;
    m.traits.linear_blend = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      return glm_detail::from_glm(glm::fastMix(glm_detail::to_glm(p), glm_detail::to_glm(q), t));
    };
    m.exact = [](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return orient::nlerp(p, q, t, orient::Path::as_given);
    };
    v.push_back(std::move(m));
  }
  {
    // gtx/quaternion.hpp:63 squad(q1, q2, s1, s2, h) = mix(mix(q1, q2, h), mix(s1, s2, h), 2h(1 − h))
    // (gtx/quaternion.inl). With the inner controls equal to the end points (s1 = q1, s2 = q2) the
    // outer mix is of a quaternion with itself, so squad reduces to mix(q1, q2, h): slerp the given
    // way. Wrapped so; squad with other controls is no interpolator of (p, q, t).
    Interpolator<T> m;
    m.name = "squad_endpoint_controls";
    m.functions = "glm::squad(p, q, p, q, t)";
    m.traits = unit;
    m.traits.shortest_path = false;
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      const gquat a = glm_detail::to_glm(p), b = glm_detail::to_glm(q);
      return glm_detail::from_glm(glm::squad(a, b, a, b, t));
    };
    v.push_back(std::move(m));
  }
  return v;
}

// Every public function of glm 0.9.9.8 that takes or returns a rotation (quaternions of
// detail/type_quat, ext/quaternion_*, gtc/quaternion, gtx/quaternion, gtx/euler_angles,
// gtx/matrix_interpolation, gtx/matrix_decompose, gtx/rotate_vector, gtx/rotate_normalized_axis,
// gtx/transform, ext/matrix_transform, gtx/orthonormalize, gtx/dual_quaternion, gtx/matrix_factorisation),
// read from the installed headers (paths under /usr/include): wrapped by a capability, or listed
// with the reason no law can check it (backend.hpp, ApiFunction).
template <class T>
std::vector<ApiFunction> GlmBackend<T>::api_functions() {
  return {
      {"glm::qua(T w, T x, T y, T z)",
       "glm/detail/type_quat.hpp:91", "",
       "the (w, x, y, z) constructor: the adapter's conversion into glm, exercised by every capability"},
      {"glm::qua(T s, vec3 v)",
       "glm/detail/type_quat.hpp:90", "",
       "construction from a real part and a vector part: no computation (rotate_sandwich builds its pure quaternion with the (w, x, y, z) constructor)"},
      {"glm::qua operator*(qua, qua)",
       "glm/detail/type_quat.hpp:152", "multiply",
       ""},
      {"glm::qua::operator*=(qua)",
       "glm/detail/type_quat.hpp:128", "",
       "operator*= of multiply: operator* is qua(q) *= p (detail/type_quat.inl), the same code"},
      {"glm::qua operator*(qua, vec3)",
       "glm/detail/type_quat.hpp:155", "rotate",
       ""},
      {"glm::qua operator*(vec3, qua)",
       "glm/detail/type_quat.hpp:158", "",
       "v * q = inverse(q) * v (detail/type_quat.inl): the inverse rotation by the same operator*(qua, vec3) code"},
      {"glm::qua operator*(qua, vec4) / operator*(vec4, qua) (2 overloads)",
       "glm/detail/type_quat.hpp:161", "",
       "the vec3 rotation on the xyz part, w kept (detail/type_quat.inl): the same code as rotate"},
      {"glm::qua operator+ / operator- / operator*(qua, T) / operator/(qua, T) (6 overloads)",
       "glm/detail/type_quat.hpp:146", "",
       "4-vector arithmetic (sums, negation, scaling), no rotation; used inside lerp and mix"},
      {"glm::qua operator== / operator!= (2 overloads)",
       "glm/detail/type_quat.hpp:178", "",
       "exact comparison of components, no rotation arithmetic"},
      {"glm::qua(vec3 u, vec3 v)",
       "glm/detail/type_quat.hpp:110", "",
       "a second two-vector rotation (normalize(|u||v| + u.v, u x v), an orthogonal axis when real part < 1e-6 |u||v|; detail/type_quat.inl): rotation_between wraps glm::rotation (the gtx function the adapter has mapped since issue 4), and the contract has one rotation_between"},
      {"glm::qua(vec3 eulerAngles)",
       "glm/detail/type_quat.hpp:113", "euler.to_quat[extrinsic xyz]",
       ""},
      {"glm::qua(mat3) / qua(mat4) (2 overloads)",
       "glm/detail/type_quat.hpp:114", "",
       "the constructors call quat_cast (detail/type_quat.inl): the same code as from_matrix"},
      {"glm::qua::operator mat<3, 3> / operator mat<4, 4> (2 conversions)",
       "glm/detail/type_quat.hpp:100", "",
       "the conversions call mat3_cast / mat4_cast (detail/type_quat.inl): the same code as to_matrix"},
      {"glm::conjugate(qua)",
       "glm/ext/quaternion_common.hpp:99", "conjugate",
       ""},
      {"glm::inverse(qua)",
       "glm/ext/quaternion_common.hpp:106", "inverse",
       ""},
      {"glm::mix(qua, qua, T)",
       "glm/ext/quaternion_common.hpp:53", "interpolate[mix]",
       ""},
      {"glm::lerp(qua, qua, T)",
       "glm/ext/quaternion_common.hpp:65", "interpolate[lerp]",
       ""},
      {"glm::slerp(qua, qua, T)",
       "glm/ext/quaternion_common.hpp:77", "interpolate[slerp]",
       ""},
      {"glm::slerp(qua, qua, T, S k)",
       "glm/ext/quaternion_common.hpp:92", "interpolate[slerp_spin0]",
       ""},
      {"glm::isnan(qua) / isinf(qua) (2 functions)",
       "glm/ext/quaternion_common.hpp:119", "",
       "component classification, no rotation arithmetic"},
      {"glm::length(qua)",
       "glm/ext/quaternion_geometric.hpp:38", "",
       "the 4-vector norm; no capability of the contract (normalize covers its use)"},
      {"glm::normalize(qua)",
       "glm/ext/quaternion_geometric.hpp:47", "normalize",
       ""},
      {"glm::dot(qua, qua)",
       "glm/ext/quaternion_geometric.hpp:56", "",
       "the 4-vector dot product; no capability of the contract"},
      {"glm::cross(qua, qua)",
       "glm/ext/quaternion_geometric.hpp:65", "",
       "a second Hamilton product by its own formula (ext/quaternion_geometric.inl); the contract has one multiply, which wraps operator*"},
      {"glm::angle(qua)",
       "glm/ext/quaternion_trigonometric.hpp:41", "to_axis_angle",
       ""},
      {"glm::axis(qua)",
       "glm/ext/quaternion_trigonometric.hpp:48", "to_axis_angle",
       ""},
      {"glm::angleAxis(angle, axis)",
       "glm/ext/quaternion_trigonometric.hpp:58", "from_axis_angle",
       ""},
      {"glm::exp(qua)",
       "glm/ext/quaternion_exponential.hpp:37", "from_rotation_vector",
       ""},
      {"glm::log(qua)",
       "glm/ext/quaternion_exponential.hpp:44", "to_rotation_vector",
       ""},
      {"glm::pow(qua, T)",
       "glm/ext/quaternion_exponential.hpp:51", "",
       "a real power of a quaternion (the rotation by y times the angle): no capability of the contract"},
      {"glm::sqrt(qua)",
       "glm/ext/quaternion_exponential.hpp:58", "",
       "pow(q, 0.5) (ext/quaternion_exponential.inl): no capability of the contract"},
      {"glm::rotate(qua, angle, axis)",
       "glm/ext/quaternion_transform.hpp:43", "",
       "q times the rotation by angle about axis (normalized if not unit; ext/quaternion_transform.inl): an angleAxis-like product by its own formula, no capability composes a quaternion with an axis-angle"},
      {"glm::equal / notEqual(qua, qua[, epsilon]) (4 overloads)",
       "glm/ext/quaternion_relational.hpp:36", "",
       "comparisons of components, no rotation arithmetic"},
      {"glm::eulerAngles(qua)",
       "glm/gtc/quaternion.hpp:50", "euler.from_quat[extrinsic xyz]",
       ""},
      {"glm::roll(qua) / pitch(qua) / yaw(qua) (3 functions)",
       "glm/gtc/quaternion.hpp:58", "",
       "the three components of eulerAngles, which calls them (gtc/quaternion.inl: vec3(pitch(x), yaw(x), roll(x))): the same code as euler.from_quat[extrinsic xyz]"},
      {"glm::mat3_cast(qua)",
       "glm/gtc/quaternion.hpp:82", "to_matrix",
       ""},
      {"glm::mat4_cast(qua)",
       "glm/gtc/quaternion.hpp:90", "euler.from_quat[intrinsic xyz]",
       ""},
      {"glm::quat_cast(mat3)",
       "glm/gtc/quaternion.hpp:98", "from_matrix",
       ""},
      {"glm::quat_cast(mat4)",
       "glm/gtc/quaternion.hpp:106", "euler.to_quat[intrinsic xyz]",
       ""},
      {"glm::lessThan / lessThanEqual / greaterThan / greaterThanEqual(qua, qua) (4 functions)",
       "glm/gtc/quaternion.hpp:115", "",
       "componentwise comparisons, no rotation arithmetic"},
      {"glm::quatLookAt / quatLookAtRH / quatLookAtLH (3 functions)",
       "glm/gtc/quaternion.hpp:149", "",
       "look-at orientation from a direction and an up vector: no capability of the contract (no law for look-at)"},
      {"glm::quat_identity()",
       "glm/gtx/quaternion.hpp:40", "",
       "the constant identity: no input to check a law on"},
      {"glm::cross(vec3, qua) / cross(qua, vec3) (2 overloads)",
       "glm/gtx/quaternion.hpp:46", "",
       "inverse(q) * v and q * v under another name (gtx/quaternion.inl): the operator*(qua, vec3) code of rotate"},
      {"glm::squad(q1, q2, s1, s2, h)",
       "glm/gtx/quaternion.hpp:63", "interpolate[squad_endpoint_controls]",
       ""},
      {"glm::intermediate(prev, curr, next)",
       "glm/gtx/quaternion.hpp:74", "",
       "the squad control point from three keys: no interpolation law of (p, q, t) fixes it"},
      {"glm::rotate(qua, vec3)",
       "glm/gtx/quaternion.hpp:90", "",
       "q * v (gtx/quaternion.inl): the same operator*(qua, vec3) code as rotate"},
      {"glm::rotate(qua, vec4)",
       "glm/gtx/quaternion.hpp:98", "",
       "q * v on a vec4 (gtx/quaternion.inl): the same code as rotate"},
      {"glm::extractRealComponent(qua)",
       "glm/gtx/quaternion.hpp:106", "",
       "w from x, y, z of a unit quaternion (sqrt(1 - |v|^2), sign lost): no capability of the contract"},
      {"glm::toMat3(qua) / toMat4(qua) (2 functions)",
       "glm/gtx/quaternion.hpp:113", "",
       "call mat3_cast / mat4_cast (gtx/quaternion.hpp): the same code as to_matrix"},
      {"glm::toQuat(mat3) / toQuat(mat4) (2 overloads)",
       "glm/gtx/quaternion.hpp:127", "",
       "call quat_cast (gtx/quaternion.hpp): the same code as from_matrix"},
      {"glm::shortMix(qua, qua, T)",
       "glm/gtx/quaternion.hpp:141", "interpolate[shortMix]",
       ""},
      {"glm::fastMix(qua, qua, T)",
       "glm/gtx/quaternion.hpp:150", "interpolate[fastMix]",
       ""},
      {"glm::rotation(vec3 orig, vec3 dest)",
       "glm/gtx/quaternion.hpp:161", "rotation_between",
       ""},
      {"glm::length2(qua)",
       "glm/gtx/quaternion.hpp:169", "",
       "the squared 4-vector norm: no capability of the contract"},
      {"glm::eulerAngleX / eulerAngleY / eulerAngleZ (3 functions)",
       "glm/gtx/euler_angles.hpp:37", "",
       "the elementary rotation about one axis (a mat4): the single factors of every three-angle convention, covered by the 12 eulerAngleABC functions"},
      {"glm::derivedEulerAngleX / derivedEulerAngleY / derivedEulerAngleZ (3 functions)",
       "glm/gtx/euler_angles.hpp:55", "",
       "the derivative of an elementary rotation with respect to its angle: not a rotation"},
      {"glm::eulerAngleXY / YX / XZ / ZX / YZ / ZY (6 functions)",
       "glm/gtx/euler_angles.hpp:73", "",
       "two-angle products: no Euler convention of three angles (the catalogue's Euler laws are on the 24 three-axis sequences)"},
      {"glm::eulerAngleXYZ",
       "glm/gtx/euler_angles.hpp:115", "euler.to_quat[intrinsic xyz]",
       ""},
      {"glm::extractEulerAngleXYZ",
       "glm/gtx/euler_angles.hpp:239", "euler.from_quat[intrinsic xyz]",
       ""},
      {"glm::eulerAngleYXZ",
       "glm/gtx/euler_angles.hpp:123", "euler.to_quat[intrinsic yxz]",
       ""},
      {"glm::extractEulerAngleYXZ",
       "glm/gtx/euler_angles.hpp:247", "euler.from_quat[intrinsic yxz]",
       ""},
      {"glm::eulerAngleXZX",
       "glm/gtx/euler_angles.hpp:131", "euler.to_quat[intrinsic xzx]",
       ""},
      {"glm::extractEulerAngleXZX",
       "glm/gtx/euler_angles.hpp:255", "euler.from_quat[intrinsic xzx]",
       ""},
      {"glm::eulerAngleXYX",
       "glm/gtx/euler_angles.hpp:139", "euler.to_quat[intrinsic xyx]",
       ""},
      {"glm::extractEulerAngleXYX",
       "glm/gtx/euler_angles.hpp:263", "euler.from_quat[intrinsic xyx]",
       ""},
      {"glm::eulerAngleYXY",
       "glm/gtx/euler_angles.hpp:147", "euler.to_quat[intrinsic yxy]",
       ""},
      {"glm::extractEulerAngleYXY",
       "glm/gtx/euler_angles.hpp:271", "euler.from_quat[intrinsic yxy]",
       ""},
      {"glm::eulerAngleYZY",
       "glm/gtx/euler_angles.hpp:155", "euler.to_quat[intrinsic yzy]",
       ""},
      {"glm::extractEulerAngleYZY",
       "glm/gtx/euler_angles.hpp:279", "euler.from_quat[intrinsic yzy]",
       ""},
      {"glm::eulerAngleZYZ",
       "glm/gtx/euler_angles.hpp:163", "euler.to_quat[intrinsic zyz]",
       ""},
      {"glm::extractEulerAngleZYZ",
       "glm/gtx/euler_angles.hpp:287", "euler.from_quat[intrinsic zyz]",
       ""},
      {"glm::eulerAngleZXZ",
       "glm/gtx/euler_angles.hpp:171", "euler.to_quat[intrinsic zxz]",
       ""},
      {"glm::extractEulerAngleZXZ",
       "glm/gtx/euler_angles.hpp:295", "euler.from_quat[intrinsic zxz]",
       ""},
      {"glm::eulerAngleXZY",
       "glm/gtx/euler_angles.hpp:179", "euler.to_quat[intrinsic xzy]",
       ""},
      {"glm::extractEulerAngleXZY",
       "glm/gtx/euler_angles.hpp:303", "euler.from_quat[intrinsic xzy]",
       ""},
      {"glm::eulerAngleYZX",
       "glm/gtx/euler_angles.hpp:187", "euler.to_quat[intrinsic yzx]",
       ""},
      {"glm::extractEulerAngleYZX",
       "glm/gtx/euler_angles.hpp:311", "euler.from_quat[intrinsic yzx]",
       ""},
      {"glm::eulerAngleZYX",
       "glm/gtx/euler_angles.hpp:195", "euler.to_quat[intrinsic zyx]",
       ""},
      {"glm::extractEulerAngleZYX",
       "glm/gtx/euler_angles.hpp:319", "euler.from_quat[intrinsic zyx]",
       ""},
      {"glm::eulerAngleZXY",
       "glm/gtx/euler_angles.hpp:203", "euler.to_quat[intrinsic zxy]",
       ""},
      {"glm::extractEulerAngleZXY",
       "glm/gtx/euler_angles.hpp:327", "euler.from_quat[intrinsic zxy]",
       ""},
      {"glm::yawPitchRoll(yaw, pitch, roll)",
       "glm/gtx/euler_angles.hpp:211", "euler.to_quat[intrinsic yxz #2]",
       ""},
      {"glm::orientate2(angle)",
       "glm/gtx/euler_angles.hpp:219", "",
       "a 2D rotation matrix: the catalogue's laws are on 3D rotations"},
      {"glm::orientate3(T angle)",
       "glm/gtx/euler_angles.hpp:224", "",
       "a 3x3 homogeneous 2D rotation by one angle: no three-angle convention"},
      {"glm::orientate3(vec3 angles) / orientate4(vec3 angles) (2 functions)",
       "glm/gtx/euler_angles.hpp:229", "",
       "yawPitchRoll(angles.z, angles.x, angles.y) (gtx/euler_angles.inl): an argument permutation of euler.to_quat[intrinsic yxz #2]"},
      {"glm::decompose(mat4, scale, orientation, translation, skew, perspective)",
       "glm/gtx/matrix_decompose.hpp:39", "transform_compose",
       ""},
      {"glm::axisAngle(mat4, axis, angle)",
       "glm/gtx/matrix_interpolation.hpp:35", "interpolate_matrices",
       ""},
      {"glm::axisAngleMatrix(axis, angle)",
       "glm/gtx/matrix_interpolation.hpp:41", "interpolate_matrices",
       ""},
      {"glm::extractMatrixRotation(mat4)",
       "glm/gtx/matrix_interpolation.hpp:47", "interpolate_matrices",
       ""},
      {"glm::interpolate(mat4, mat4, T)",
       "glm/gtx/matrix_interpolation.hpp:54", "interpolate_matrices",
       ""},
      {"glm::slerp(vec3, vec3, T)",
       "glm/gtx/rotate_vector.hpp:43", "",
       "spherical interpolation of two vectors (not rotations): no capability of the contract"},
      {"glm::rotate(vec2, angle)",
       "glm/gtx/rotate_vector.hpp:51", "",
       "a 2D rotation: the catalogue's laws are on 3D rotations"},
      {"glm::rotate(vec3, angle, normal) / rotate(vec4, angle, normal) (2 overloads)",
       "glm/gtx/rotate_vector.hpp:58", "",
       "rotates a vector by an axis-angle through glm::rotate(angle, normal) as a matrix (gtx/rotate_vector.inl): no capability rotates a vector by an axis-angle"},
      {"glm::rotateX / rotateY / rotateZ (vec3 and vec4, 6 overloads)",
       "glm/gtx/rotate_vector.hpp:74", "",
       "rotation of a vector about one coordinate axis by explicit formulas: no capability of the contract (an elementary rotation)"},
      {"glm::orientation(normal, up)",
       "glm/gtx/rotate_vector.hpp:116", "",
       "a second two-vector rotation, as a mat4 (identity if normal == up, else rotate(acos(dot), cross(up, normal)); gtx/rotate_vector.inl): the contract's rotation_between wraps glm::rotation"},
      {"glm::rotateNormalizedAxis(mat4, angle, axis) / rotateNormalizedAxis(qua, angle, axis) (2 overloads)",
       "glm/gtx/rotate_normalized_axis.hpp:47", "",
       "m (or q) times the rotation by angle about a unit axis: the composition of an axis-angle matrix/quaternion with another, no capability of the contract"},
      {"glm::rotate(angle, axis) (gtx/transform)",
       "glm/gtx/transform.hpp:46", "",
       "rotate(mat4(1), angle, axis) (gtx/transform.inl): the ext/matrix_transform rotate below"},
      {"glm::translate(vec3) / scale(vec3) (gtx/transform, 2 functions)",
       "glm/gtx/transform.hpp:39", "transform_apply",
       ""},
      {"glm::rotate(mat4, angle, axis)",
       "glm/ext/matrix_transform.hpp:76", "",
       "m times the axis-angle matrix (Rodrigues, axis normalized; ext/matrix_transform.inl): no capability maps an axis-angle to a matrix (to_matrix takes a quaternion)"},
      {"glm::lookAt / lookAtRH / lookAtLH (3 functions)",
       "glm/ext/matrix_transform.hpp:138", "",
       "a view matrix from eye, center and up: no capability of the contract (no law for look-at)"},
      {"glm::orthonormalize(mat3)",
       "glm/gtx/orthonormalize.hpp:38", "orthonormalize",
       ""},
      {"glm::orthonormalize(vec3 x, vec3 y)",
       "glm/gtx/orthonormalize.hpp:44", "",
       "one Gram-Schmidt step of a vector against another: not a rotation"},
      {"glm::affineInverse(mat4)",
       "glm/gtc/matrix_inverse.hpp:37", "transform_inverse",
       ""},
      {"glm::inverse(mat)",
       "glm/matrix.hpp:156", "",
       "the general matrix inverse (cofactors over the determinant): transform_inverse wraps affineInverse, the transform-specific one; a rotation's inverse is its transpose"},
      {"glm::tdualquat (class: dualquat(orientation, translation), operator*, inverse, normalize, lerp, mat2x4_cast / mat3x4_cast / dualquat_cast)",
       "glm/gtx/dual_quaternion.hpp:37", "",
       "rigid transforms without scale: orient's Transform laws draw scales in [2^-4, 2^4), which a dual quaternion cannot hold; the contract's transforms wrap mat4 (translate, mat4_cast, scale, decompose)"},
      {"glm::qr_decompose / rq_decompose (2 functions)",
       "glm/gtx/matrix_factorisation.hpp:55", "",
       "QR / RQ factorization by Gram-Schmidt of a general matrix: the orthogonal factor may be a reflection; no capability of the contract (nearest_rotation is the polar factor)"},
      {"glm::mix(mat, mat, U a) / mix(mat, mat, mat a) (2 overloads)",
       "glm/ext/matrix_common.hpp:31", "lerp_matrices",
       ""},
      {"glm::mat3 operator*(mat3, mat3)",
       "glm/detail/type_mat3x3.hpp:150", "matrix_multiply",
       ""},
      {"glm::mat3 operator*(mat3, vec3)",
       "glm/detail/type_mat3x3.hpp:144", "matrix_apply",
       ""},
      {"glm::mat4 operator*(mat4, vec4)",
       "glm/detail/type_mat4x4.hpp:149", "transform_apply",
       ""},
      {"glm::mat4 operator*(mat4, mat4)",
       "glm/detail/type_mat4x4.hpp:161", "transform_compose",
       ""}
  };
}

}  // namespace orientcheck::backends
