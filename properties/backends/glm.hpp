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
// The only GLM_ macro defined is GLM_ENABLE_EXPERIMENTAL, required by the gtx headers
// (gtx/quaternion.hpp, gtx/euler_angles.hpp, gtx/orthonormalize.hpp); it changes no semantics.
#pragma once

#ifndef GLM_ENABLE_EXPERIMENTAL
#define GLM_ENABLE_EXPERIMENTAL
#endif
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/orthonormalize.hpp>
#include <glm/gtx/quaternion.hpp>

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
            {"orthonormalize", "glm::orthonormalize(mat3)"}};
  }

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
  return v;
}

}  // namespace orientcheck::backends
