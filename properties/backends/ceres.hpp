// properties/backends/ceres.hpp — Ceres Solver 2.1 (Debian libceres-dev 2.1.0, ceres/rotation.h)
// as a backend of the catalogue.
//
// ceres/rotation.h is header-only: every function is a template on T (written for T = double,
// float and ceres::Jet), operating on raw arrays. The adapter instantiates them for float and
// double (both are real computations of the templates, not conversions of one type), only copies
// orient's values into and out of arrays, and calls the function named at each member. The
// header includes glog/logging.h (its DCHECK_NE guards against in-place calls); nothing of
// libceres.so is called (the manifolds, which live there, are inventoried in api_functions()
// only). Line numbers are those of /usr/include/ceres/rotation.h in 2.1.0.
//
// Ceres's conventions, mapped onto orient's (lib/README.md):
//  * quaternion storage: w first — rotation.h:38-41 "q[0]  scalar part. / q[1]  coefficient of i.
//    / q[2]  coefficient of j. / q[3]  coefficient of k." The adapter copies (w, x, y, z) into
//    q[0..3] by name.
//  * product: Hamilton — rotation.h:43 "where: i*i = j*j = k*k = -1 and i*j = k, j*k = i, k*i = j."
//    QuaternionProduct(z, w, zw) (rotation.h:198 "zw = z * w") is z·w: multiply(a, b) passes
//    z = a, w = b, so b is applied first, as in orient (pinned by the adapter test).
//  * vector rotation: active, column vectors — rotation.h:178 "result = R(q) * pt";
//    UnitQuaternionRotatePoint (rotation.h:180 "Assumes the quaternion is unit norm") is the closed
//    form pt + 2w(u × pt) + 2u × (u × pt), mapped as `rotate`. QuaternionRotatePoint (rotation.h:190
//    "With this function you do not need to assume that q has unit norm.") scales q by 1/|q| and
//    calls the same closed form; it is Ceres's rotation by ANY nonzero q, so it is mapped as
//    `rotate_sandwich`, whose laws (bad_input.non_unit_where_unit_expected, the non-finite
//    quaternion law) are exactly about that: "the sandwich rotation of any nonzero q rotates by
//    normalize(q)". It is not a product-form q·(0, p)·q⁻¹ (Ceres has no quaternion inverse to
//    build one from), so it is no second, independent evaluation of the closed form.
//  * matrices: TWO layouts. QuaternionToRotation / QuaternionToScaledRotation write a ROW-MAJOR
//    array (rotation.h:168 "WARNING: The rotation matrix is ROW MAJOR"); RotationMatrixToQuaternion,
//    RotationMatrixToAngleAxis and AngleAxisToRotationMatrix read/write COLUMN-MAJOR arrays
//    (rotation.h:99 "Conversions between 3x3 rotation matrix (in column major order) and");
//    EulerAnglesToRotationMatrix writes row-major (rotation.h:126 "Conversions between 3x3 rotation
//    matrix (in row major order) and"). to_row_major / from_row_major / to_column_major below are
//    the only layout conversions; orient's m(r, c) is R[3r + c] row-major, R[r + 3c] column-major.
//    The matrix is the active one (R(0, 1) = 2(bc − ad) = 2(xy − wz), rotation.h:491), pinned by the
//    adapter test for both layouts.
//  * angles: radians (rotation.h:82 "The value angle_axis is a triple whose norm is an angle in
//    radians,"), except EulerAnglesToRotationMatrix: "Euler angle (in degrees)" (rotation.h:127).
//    The adapter converts orient's radians to degrees (θ·180/π, in T) for it; Ceres converts back
//    by kPi / 180.0 (rotation.h:437-438).
//  * axis–angle: Ceres's "angle_axis" is the ROTATION VECTOR (angle·axis, rotation.h:82-84): it is
//    mapped as from_rotation_vector (AngleAxisToQuaternion) / to_rotation_vector
//    (QuaternionToAngleAxis). Ceres has no (axis, angle) pair API, so from_axis_angle /
//    to_axis_angle are not defined (n/a) rather than built by the adapter from the rotation vector.
//    QuaternionToAngleAxis "must be a unit quaternion - it is not normalized first"
//    (rotation.h:91) — the catalogue passes unit quaternions to to_rotation_vector; for w < 0 it
//    takes the branch atan2(−sin, −cos) (rotation.h:303-305), so the result has norm ≤ π, as
//    orient's.
//  * Euler angles: one convention (euler_conventions()).
// Capabilities Ceres 2.1 lacks (not defined, their laws n/a): conjugate, inverse, normalize (no
// such functions), matrix_multiply / matrix_apply (no matrix type or product), from_axis_angle /
// to_axis_angle (above), rotation_between, nearest_rotation, orthonormalize, transforms, matrix
// interpolation, keyframe alignment, and interpolators (Ceres has no quaternion interpolation;
// the manifold Plus/Minus of libceres.so are listed in api_functions()).
#pragma once

#include <ceres/rotation.h>
#include <ceres/version.h>

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace ceres_detail {

/// orient (w, x, y, z) → Ceres q[0] scalar, q[1..3] i, j, k (rotation.h:38-41).
template <class T>
std::array<T, 4> to_ceres(const Quat<T>& q) {
  return {q.w, q.x, q.y, q.z};
}
template <class T>
Quat<T> quat_from(const std::array<T, 4>& q) {
  return Quat<T>{q[0], q[1], q[2], q[3]};
}
template <class T>
std::array<T, 3> to_ceres(const Vec3<T>& v) {
  return {v.x, v.y, v.z};
}
template <class T>
Vec3<T> vec_from(const std::array<T, 3>& v) {
  return Vec3<T>{v[0], v[1], v[2]};
}
/// A ROW-major Ceres array R[3r + c] → orient m(r, c).
template <class T>
Mat3<T> from_row_major(const std::array<T, 9>& a) {
  Mat3<T> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = a[3 * r + c];
  return m;
}
/// orient m(r, c) → a COLUMN-major Ceres array R[r + 3c] (rotation.h:99).
template <class T>
std::array<T, 9> to_column_major(const Mat3<T>& m) {
  std::array<T, 9> a{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) a[r + 3 * c] = m.m[r][c];
  return a;
}

/// orient's radians → Ceres's degrees for EulerAnglesToRotationMatrix (rotation.h:127).
template <class T>
T degrees(const T& radians) {
  return radians * T(180.0L / 3.14159265358979323846264338327950288L);
}

}  // namespace ceres_detail

template <class T>
struct CeresBackend {
  using scalar = T;
  static constexpr std::string_view name = "ceres";
  // ceres/version.h:44 CERES_VERSION_STRING ("2.1.0").
  static std::string version() { return CERES_VERSION_STRING; }

  // rotation.h:204 QuaternionProduct(z, w, zw): zw = z * w (Hamilton, rotation.h:43).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    const auto z = ceres_detail::to_ceres(a), w = ceres_detail::to_ceres(b);
    std::array<T, 4> zw{};
    ceres::QuaternionProduct(z.data(), w.data(), zw.data());
    return ceres_detail::quat_from(zw);
  }
  // rotation.h:188 UnitQuaternionRotatePoint(q, pt, result): R(q)·pt for unit q.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    const auto cq = ceres_detail::to_ceres(q);
    const auto pt = ceres_detail::to_ceres(p);
    std::array<T, 3> out{};
    ceres::UnitQuaternionRotatePoint(cq.data(), pt.data(), out.data());
    return ceres_detail::vec_from(out);
  }
  // rotation.h:196 QuaternionRotatePoint(q, pt, result): the rotation by any nonzero q (it scales
  // q by 1/|q| first). See the header comment for why it stands for rotate_sandwich.
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const auto cq = ceres_detail::to_ceres(q);
    const auto pt = ceres_detail::to_ceres(p);
    std::array<T, 3> out{};
    ceres::QuaternionRotatePoint(cq.data(), pt.data(), out.data());
    return ceres_detail::vec_from(out);
  }
  // rotation.h:170 QuaternionToRotation(q, R): ROW-major R, divided by |q|² (rotation.h:505-514).
  static Mat3<T> to_matrix(const Quat<T>& q) {
    const auto cq = ceres_detail::to_ceres(q);
    std::array<T, 9> r{};
    ceres::QuaternionToRotation(cq.data(), r.data());
    return ceres_detail::from_row_major(r);
  }
  // rotation.h:103 RotationMatrixToQuaternion(R, q): COLUMN-major R (rotation.h:99), Shoemake's
  // branch on the trace, then the largest diagonal entry (rotation.h:327-359).
  static Quat<T> from_matrix(const Mat3<T>& m) {
    const auto r = ceres_detail::to_column_major(m);
    std::array<T, 4> q{};
    ceres::RotationMatrixToQuaternion(r.data(), q.data());
    return ceres_detail::quat_from(q);
  }
  // rotation.h:88 AngleAxisToQuaternion(angle_axis, q): angle_axis is the rotation vector.
  static Quat<T> from_rotation_vector(const Vec3<T>& r) {
    const auto aa = ceres_detail::to_ceres(r);
    std::array<T, 4> q{};
    ceres::AngleAxisToQuaternion(aa.data(), q.data());
    return ceres_detail::quat_from(q);
  }
  // rotation.h:97 QuaternionToAngleAxis(q, angle_axis): the rotation vector of a unit q.
  static Vec3<T> to_rotation_vector(const Quat<T>& q) {
    const auto cq = ceres_detail::to_ceres(q);
    std::array<T, 3> aa{};
    ceres::QuaternionToAngleAxis(cq.data(), aa.data());
    return ceres_detail::vec_from(aa);
  }

  static std::vector<EulerConvention<T>> euler_conventions();

  /// The Ceres function behind each capability (the Euler convention carries its own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "ceres::QuaternionProduct(z, w, zw)"},
            {"rotate", "ceres::UnitQuaternionRotatePoint(q, pt, result)"},
            {"rotate_sandwich", "ceres::QuaternionRotatePoint(q, pt, result) (normalizes q, then the closed form)"},
            {"to_matrix", "ceres::QuaternionToRotation(q, R) (row-major R)"},
            {"from_matrix", "ceres::RotationMatrixToQuaternion(R, q) (column-major R)"},
            {"from_rotation_vector", "ceres::AngleAxisToQuaternion(angle_axis, q)"},
            {"to_rotation_vector", "ceres::QuaternionToAngleAxis(q, angle_axis)"}};
  }

  /// The conventions Ceres documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Considered (rotation.h) and not declared: QuaternionToAngleAxis "must be a unit
  /// quaternion - it is not normalized first" (line 91: a precondition, and the catalogue's
  /// to_rotation_vector laws pass unit quaternions; no key covers it); its branch for w < 0
  /// (lines 288-305, a code comment: norm ≤ π, orient's branch); the degrees of
  /// EulerAnglesToRotationMatrix (line 127: a unit, converted by the adapter, not a range); the
  /// two matrix layouts (lines 99, 126, 157, 168: converted by the adapter). Ceres documents no
  /// Euler ranges or gimbal-lock split (it has no matrix → Euler function), no axis for the
  /// identity (it has no axis–angle pair), no inverse and no two-vector rotation.
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }

  /// What Ceres documents for bad input (backend.hpp, DeclaredBadInput): nothing with an outcome.
  /// Considered: QuaternionRotatePoint "does assume that the norm is non-zero" (rotation.h:191, a
  /// precondition without a documented result); QuaternionToScaledRotation's "No normalization of
  /// the quaternion is performed" (rotation.h:153, about non-unit q, not bad input); the Taylor
  /// branches at the origin of AngleAxisToQuaternion / QuaternionToAngleAxis (rotation.h:265-268,
  /// 311-314: the zero rotation vector is the identity, an ordinary input, and those are code
  /// comments about derivatives). The bad-input survey lists what each function does.
  static std::vector<DeclaredBadInput> declared_bad_input() { return {}; }

  /// Every public function of Ceres 2.1 that takes or returns a rotation (backend.hpp, ApiFunction),
  /// from /usr/include/ceres: rotation.h (all of it), manifold.h and local_parameterization.h (the
  /// quaternion manifolds), cubic_interpolation.h (whose comment suggests it for axis–angle data).
  static std::vector<ApiFunction> api_functions() {
    const std::string h = "ceres/rotation.h:";
    return {
        {"ceres::QuaternionProduct(z, w, zw)", h + "204", "multiply", ""},
        {"ceres::UnitQuaternionRotatePoint(q, pt, result)", h + "188", "rotate", ""},
        {"ceres::QuaternionRotatePoint(q, pt, result)", h + "196", "rotate_sandwich", ""},
        {"ceres::QuaternionToRotation(q, T R[9])", h + "170", "to_matrix", ""},
        {"ceres::QuaternionToRotation(q, MatrixAdapter R)", h + "173", "",
         "the MatrixAdapter form of QuaternionToRotation; the T R[9] form (wrapped by to_matrix) calls it with "
         "RowMajorAdapter3x3 (rotation.h:497-500): same code path"},
        {"ceres::QuaternionToScaledRotation (2 overloads: T R[9], MatrixAdapter)", h + "159", "",
         "|q|^2 times the rotation matrix without the division; QuaternionToRotation (to_matrix) calls it and "
         "then divides by |q|^2 (rotation.h:502-515), so every to_matrix law runs this code; no capability "
         "returns an unnormalized matrix"},
        {"ceres::RotationMatrixToQuaternion(const T* R, q)", h + "103", "from_matrix", ""},
        {"ceres::RotationMatrixToQuaternion(MatrixAdapter R, q)", h + "106", "",
         "the MatrixAdapter form; the const T* form (wrapped by from_matrix) calls it with ColumnMajorAdapter3x3 "
         "(rotation.h:322-325): same code path"},
        {"ceres::RotationMatrixToAngleAxis (2 overloads: const T* R, MatrixAdapter)", h + "113", "",
         "RotationMatrixToQuaternion followed by QuaternionToAngleAxis (rotation.h:371-377), both wrapped "
         "(from_matrix, to_rotation_vector); backend.hpp has no matrix -> rotation-vector capability"},
        {"ceres::AngleAxisToRotationMatrix (2 overloads: T* R, MatrixAdapter)", h + "120", "",
         "rotation vector -> column-major matrix by its own Rodrigues formula (first-order Taylor for |r|^2 <= "
         "DBL_EPSILON, rotation.h:385-424); backend.hpp has no rotation-vector -> matrix capability, and "
         "from_rotation_vector is AngleAxisToQuaternion, the primary conversion"},
        {"ceres::AngleAxisToQuaternion(angle_axis, q)", h + "88", "from_rotation_vector", ""},
        {"ceres::QuaternionToAngleAxis(q, angle_axis)", h + "97", "to_rotation_vector", ""},
        {"ceres::EulerAnglesToRotationMatrix(euler, row_stride, T* R)", h + "133", "euler.to_quat[extrinsic xyz]",
         ""},
        {"ceres::EulerAnglesToRotationMatrix(euler, MatrixAdapter R)", h + "136", "",
         "the MatrixAdapter form; the row_stride form (wrapped) calls it with RowMajorAdapter3x3 and ignores its "
         "row_stride argument (rotation.h:428-432): same code path"},
        {"ceres::AngleAxisRotatePoint(angle_axis, pt, result)", h + "222", "",
         "rotates a point by a rotation vector (own Rodrigues code, first-order below |r|^2 <= DBL_EPSILON, "
         "rotation.h:587-651); backend.hpp has no capability taking a rotation vector and a point (rotate takes "
         "a quaternion)"},
        {"ceres::CrossProduct(x, y, x_cross_y)", h + "212", "",
         "a vector cross product, listed with the rotation functions of rotation.h; takes no rotation"},
        {"ceres::DotProduct(x, y)", h + "215", "",
         "a vector dot product, listed with the rotation functions of rotation.h; takes no rotation"},
        {"ceres::MatrixAdapter, ColumnMajorAdapter3x3, RowMajorAdapter3x3", h + "70", "",
         "layout helpers (a strided view of an array) for the matrix conversions; no rotation of their own"},
        {"ceres::QuaternionManifold::Plus / Minus", "ceres/manifold.h:371", "",
         "an optimizer's retraction, compiled in libceres.so: Plus(x, delta) = [cos|delta|, sin|delta| "
         "delta/|delta|] * x with delta HALF a rotation vector (manifold.h:359), Minus its inverse; backend.hpp "
         "has no exponential-map capability, and the rotation-vector capabilities are AngleAxisToQuaternion / "
         "QuaternionToAngleAxis"},
        {"ceres::QuaternionManifold::PlusJacobian / MinusJacobian", "ceres/manifold.h:374", "",
         "derivatives of the retraction for the optimizer (4x3 / 3x4 matrices), not rotations"},
        {"ceres::EigenQuaternionManifold::Plus / Minus / PlusJacobian / MinusJacobian", "ceres/manifold.h:395", "",
         "QuaternionManifold for Eigen's (x, y, z, w) storage (manifold.h:381-388); the same retraction and "
         "derivatives, compiled in libceres.so"},
        {"ceres::QuaternionParameterization::Plus / ComputeJacobian", "ceres/local_parameterization.h:213", "",
         "deprecated (\"Use QuaternionManifold instead.\", local_parameterization.h:210); the same retraction "
         "as QuaternionManifold::Plus and its Jacobian, compiled in libceres.so"},
        {"ceres::EigenQuaternionParameterization::Plus / ComputeJacobian", "ceres/local_parameterization.h:236",
         "",
         "deprecated (\"Use EigenQuaternionManifold instead.\"); the (x, y, z, w) form of "
         "QuaternionParameterization"},
        {"ceres::CubicInterpolator::Evaluate", "ceres/cubic_interpolation.h:133", "",
         "component-wise cubic Hermite interpolation of a 1-D grid of arbitrary data (its comment, "
         "cubic_interpolation.h:106, suggests axis-angle triples): no (p, q, t) rotation interpolator"},
    };
  }
};

// Euler conventions. Ceres 2.1 has ONE Euler function, EulerAnglesToRotationMatrix (rotation.h:
// 126-136; the EulerAnglesToRotation<Order> family and RotationMatrixToEulerAngles of later Ceres
// releases are not in 2.1), and no matrix → Euler function, so from_quat is empty. Documented:
// "The {pitch,roll,yaw} Euler angles are rotations around the {x,y,z} axes, respectively.  They are
// applied in that same order, so the total rotation R is Rz * Ry * Rx." (rotation.h:129-131), in
// degrees, row-major R. That is orient's EXTRINSIC x-y-z with the angles (pitch, roll, yaw) in that
// order: R = Rz(yaw)·Ry(roll)·Rx(pitch). Established numerically as well: 50 random angle triples
// in [−3, 3]³ (radians, converted to degrees) against orient::matrix_from_euler for all 24
// sequences × 6 angle permutations matched extrinsic x-y-z with the angles in order (and, by
// construction, intrinsic z-y-x with them reversed) and nothing else, to 4e-16 in double; the
// adapter test pins it. The matrix goes to a quaternion by RotationMatrixToQuaternion (column-major,
// so the row-major output is transposed into a column-major array in between, a layout change).
// The raw-pointer form's row_stride argument is IGNORED (rotation.h:428-432 always uses
// RowMajorAdapter3x3): the adapter passes 3, the value it would need anyway.
template <class T>
std::vector<EulerConvention<T>> CeresBackend<T>::euler_conventions() {
  using orient::Axis;
  EulerConvention<T> c;
  c.sequence = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
  c.functions =
      "ceres::EulerAnglesToRotationMatrix(euler in degrees (pitch, roll, yaw), 3, R) + "
      "ceres::RotationMatrixToQuaternion";
  c.to_quat = [](const EulerAngles<T>& a) {
    const std::array<T, 3> deg{ceres_detail::degrees(a[0]), ceres_detail::degrees(a[1]), ceres_detail::degrees(a[2])};
    std::array<T, 9> r{};
    ceres::EulerAnglesToRotationMatrix(deg.data(), 3, r.data());
    const auto col = ceres_detail::to_column_major(ceres_detail::from_row_major(r));
    std::array<T, 4> q{};
    ceres::RotationMatrixToQuaternion(col.data(), q.data());
    return ceres_detail::quat_from(q);
  };
  // No matrix → Euler function in Ceres 2.1: from_quat stays empty.
  c.canonical_ranges = true;  // no output angles to be out of range
  c.reports_gimbal_lock = false;
  return {c};
}

}  // namespace orientcheck::backends
