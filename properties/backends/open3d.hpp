// properties/backends/open3d.hpp — Open3D 0.16 (Debian libopen3d-dev 0.16.1, /usr/include/open3d)
// as a backend of the catalogue: the rotation helpers of geometry/Geometry3D.h and utility/Eigen.h,
// the rotation of a point cloud, and the point-to-point registration estimator.
//
// Open3D has no quaternion or rotation type of its own: its rotation functions take and return
// Eigen types (Eigen::Matrix3d, Eigen::Matrix4d, Eigen::Vector3d, and Eigen::Vector4d for a
// quaternion), and it has no quaternion arithmetic, no matrix → quaternion conversion and no
// slerp. Scalar type: double only (every signature is Eigen::...d; the legacy geometry stores
// Eigen::Vector3d points, geometry/PointCloud.h). Line numbers below are those of the installed
// 0.16.1 headers, paths relative to /usr/include; the bodies live in libOpen3D.so and were
// established numerically, as said at each.
//
// Open3D's conventions, mapped onto orient's (lib/README.md):
//   * quaternion argument order: GetRotationMatrixFromQuaternion(const Eigen::Vector4d&)
//     (geometry/Geometry3D.h:130, "Get Rotation Matrix from Quaternion.", no order documented)
//     takes (w, x, y, z), REAL PART FIRST: for the asymmetric unit q = (0.9, 0.1, −0.3, 0.2)/|.|
//     passed as Vector4d(w, x, y, z) its matrix equals orient::matrix_from_quat(q) exactly (0
//     difference), so it is also Hamilton's active matrix. It normalizes first (2q gives the same
//     matrix, difference 0).
//   * matrices are Eigen::Matrix3d, indexed m(row, col); the adapter converts element by element
//     through operator()(r, c), orient's m.m[r][c]: no transposition.
//   * rotation: active, column vectors — Rotate(R, center) transforms "a given point p ... according
//     to R (p - c) + c" (geometry/Geometry3D.h:98-99); GetRotationMatrixFromAxisAngle((0, 0, π/2))
//     applied by PointCloud::Rotate maps x to y.
//   * angles: radians (RotationMatrixX(double radians), utility/Eigen.h:124).
//   * rotation vectors: GetRotationMatrixFromAxisAngle(const Eigen::Vector3d& rotation)
//     (geometry/Geometry3D.h:127) takes ONE 3-vector: observed, its direction is the axis and its
//     norm the angle (a rotation vector, as Open3D's Python documentation of
//     get_rotation_matrix_from_axis_angle says); (0, 0, 0) and (1e-300, 0, 0) give the identity.
//   * Euler angles: GetRotationMatrixFromABC(rotation) (geometry/Geometry3D.h:109-126, "Get
//     Rotation Matrix from XYZ RotationType.") is orient's INTRINSIC a-b-c with the angles in order;
//     utility::TransformVector6dToMatrix4d's rotation block is EXTRINSIC x-y-z with (α, β, γ) =
//     input(0..2), and TransformMatrix4dToVector6d inverts it. See euler_conventions().
// The adapter reaches orient's quaternion-valued capabilities through Eigen's matrix → quaternion
// constructor, Eigen::Quaterniond(Matrix3d), the type Open3D's API is written in (Open3D has none
// of its own); it is named in each capability's library functions.
// Capabilities Open3D lacks (n/a in the report): multiply, conjugate, inverse, normalize,
// rotate_sandwich, from_matrix, matrix_multiply, to_axis_angle, to_rotation_vector,
// rotation_between, orthonormalize, transforms (Geometry3D::Transform applies a 4×4 matrix, but
// composing and inverting 4×4 matrices is Eigen's), interpolation of any kind.
#pragma once

#include <Eigen/Geometry>

#include <open3d/Open3DConfig.h>
#include <open3d/geometry/Geometry3D.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <open3d/utility/Eigen.h>

#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace open3d_detail {

/// orient (w, x, y, z) → the Vector4d(w, x, y, z) GetRotationMatrixFromQuaternion reads.
inline Eigen::Vector4d to_open3d(const Quat<double>& q) { return Eigen::Vector4d(q.w, q.x, q.y, q.z); }
inline Quat<double> from_eigen(const Eigen::Quaterniond& q) { return Quat<double>{q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Vector3d to_open3d(const Vec3<double>& v) { return Eigen::Vector3d(v.x, v.y, v.z); }
inline Vec3<double> from_open3d(const Eigen::Vector3d& v) { return Vec3<double>{v.x(), v.y(), v.z()}; }
/// Mat3 m(r, c) ↔ Eigen::Matrix3d (r, c): both (row, column).
inline Eigen::Matrix3d to_open3d(const Mat3<double>& m) {
  Eigen::Matrix3d g;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g(r, c) = m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return g;
}
inline Mat3<double> from_open3d(const Eigen::Matrix3d& g) {
  Mat3<double> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = g(r, c);
  return m;
}
/// A rotation matrix of Open3D's to a quaternion, by Eigen's Quaterniond(Matrix3d).
inline Quat<double> quat_of(const Eigen::Matrix3d& m) { return from_eigen(Eigen::Quaterniond(m)); }

/// PointCloud::Rotate(R, center = 0) (geometry/PointCloud.h:80) on a cloud of the one point p.
inline Vec3<double> rotate_point(const Eigen::Matrix3d& r, const Vec3<double>& p) {
  open3d::geometry::PointCloud cloud;
  cloud.points_.push_back(to_open3d(p));
  cloud.Rotate(r, Eigen::Vector3d::Zero());
  return from_open3d(cloud.points_[0]);
}

using ToMatrix = Eigen::Matrix3d (*)(const Eigen::Vector3d&);

}  // namespace open3d_detail

template <class T = double>
struct Open3dBackend {
  static_assert(std::is_same_v<T, double>, "Open3D's rotation functions compute in double only (Eigen::...d)");
  using scalar = T;
  static constexpr std::string_view name = "open3d";
  // open3d/Open3DConfig.h:29-31: OPEN3D_VERSION_MAJOR, OPEN3D_VERSION_MINOR, OPEN3D_VERSION_PATCH.
  static std::string version() {
    return std::to_string(OPEN3D_VERSION_MAJOR) + "." + std::to_string(OPEN3D_VERSION_MINOR) + "." +
           std::to_string(OPEN3D_VERSION_PATCH);
  }

  // GetRotationMatrixFromQuaternion(Vector4d(w, x, y, z)), geometry/Geometry3D.h:130.
  static Mat3<double> to_matrix(const Quat<double>& q) {
    return open3d_detail::from_open3d(open3d::geometry::Geometry3D::GetRotationMatrixFromQuaternion(open3d_detail::to_open3d(q)));
  }
  // Open3D's own path from a quaternion to a rotated vector: GetRotationMatrixFromQuaternion,
  // then PointCloud::Rotate(R, 0) of a one-point cloud (as `pcd.rotate(get_rotation_matrix_from_quaternion(q))`).
  static Vec3<double> rotate(const Quat<double>& q, const Vec3<double>& p) {
    return open3d_detail::rotate_point(open3d::geometry::Geometry3D::GetRotationMatrixFromQuaternion(open3d_detail::to_open3d(q)), p);
  }
  // PointCloud::Rotate(R, center = 0), geometry/PointCloud.h:80: R (p − 0) + 0.
  static Vec3<double> matrix_apply(const Mat3<double>& m, const Vec3<double>& p) {
    return open3d_detail::rotate_point(open3d_detail::to_open3d(m), p);
  }
  // GetRotationMatrixFromAxisAngle(rotation vector), geometry/Geometry3D.h:127, then
  // Eigen::Quaterniond(Matrix3d).
  static Quat<double> from_rotation_vector(const Vec3<double>& r) {
    return open3d_detail::quat_of(open3d::geometry::Geometry3D::GetRotationMatrixFromAxisAngle(open3d_detail::to_open3d(r)));
  }
  // TransformationEstimationPointToPoint::ComputeTransformation (pipelines/registration/
  // TransformationEstimation.h:112; with_scaling_ = false, "T = [ cR t] ... Sets c=1",
  // TransformationEstimation.h:119-124): the least-squares rigid motion taking source points to
  // target points. Fed the six correspondences ±e_i → ±m_i (m_i the columns of M), both centroids
  // are exactly 0 and the cross-covariance is (1/3)·M, so the estimated rotation maximizes
  // tr(Rᵀ M): the rotation nearest M in the Frobenius norm, orient's nearest_rotation (observed:
  // 7.8e-16 from orient's for a well-conditioned M; the translation is 0 to 1e-17). The rotation
  // block of the returned 4×4 is the result.
  static Mat3<double> nearest_rotation(const Mat3<double>& m) {
    open3d::geometry::PointCloud source, target;
    open3d::pipelines::registration::CorrespondenceSet corres;
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(static_cast<Eigen::Index>(i));
      const Eigen::Vector3d col(m.m[0][i], m.m[1][i], m.m[2][i]);
      source.points_.push_back(e);
      source.points_.push_back(-e);
      target.points_.push_back(col);
      target.points_.push_back(-col);
      const int k = static_cast<int>(2 * i);
      corres.push_back(Eigen::Vector2i(k, k));
      corres.push_back(Eigen::Vector2i(k + 1, k + 1));
    }
    const open3d::pipelines::registration::TransformationEstimationPointToPoint estimation(false);
    const Eigen::Matrix4d t = estimation.ComputeTransformation(source, target, corres);
    return open3d_detail::from_open3d(Eigen::Matrix3d(t.block<3, 3>(0, 0)));
  }

  static std::vector<EulerConvention<double>> euler_conventions();

  /// The Open3D function behind each capability (the Euler conventions carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"to_matrix", "open3d::geometry::Geometry3D::GetRotationMatrixFromQuaternion(Vector4d w, x, y, z)"},
            {"rotate",
             "open3d::geometry::Geometry3D::GetRotationMatrixFromQuaternion, open3d::geometry::PointCloud::Rotate(R, "
             "center 0)"},
            {"matrix_apply", "open3d::geometry::PointCloud::Rotate(R, center 0)"},
            {"from_rotation_vector",
             "open3d::geometry::Geometry3D::GetRotationMatrixFromAxisAngle(Vector3d), Eigen::Quaterniond(Matrix3d)"},
            {"nearest_rotation",
             "open3d::pipelines::registration::TransformationEstimationPointToPoint::ComputeTransformation "
             "(correspondences +-e_i -> +-m_i)"}};
  }

  /// The conventions Open3D documents that differ from orient's: none. The rotation helpers are
  /// documented only by their names ("Get Rotation Matrix from XYZ RotationType.",
  /// geometry/Geometry3D.h:108-129; "Function to transform 6D motion vector to 4D motion matrix",
  /// utility/Eigen.h:64): no range, lock split or quaternion order is stated.
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }

  /// What Open3D documents for bad input: nothing (the same header lines say nothing of zero,
  /// NaN or Inf input).
  static std::vector<DeclaredBadInput> declared_bad_input() { return {}; }

  static std::vector<ApiFunction> api_functions();
};

// Euler conventions. Each mapping was established numerically: for each of the six
// GetRotationMatrixFromABC functions and for the rotation block of TransformVector6dToMatrix4d,
// 50 random angle triples in [-3, 3]^3 compared entry by entry against orient::matrix_from_euler
// for all 24 orient sequences × 6 angle permutations; exactly these matched (to 1e-12; each also
// matched its mirror reading — the reversed sequence in the other frame with the angles reversed —
// which is the same rotation by construction):
//  * GetRotationMatrixFromXYZ / YZX / ZXY / XZY / ZYX / YXZ (geometry/Geometry3D.h:109-126): orient's
//    INTRINSIC a-b-c with rotation(0), rotation(1), rotation(2) in that order (R = R_a·R_b·R_c).
//    Open3D has no inverse of these; from_quat is empty.
//  * utility::TransformVector6dToMatrix4d(α, β, γ, tx, ty, tz) (utility/Eigen.h:67), with a zero
//    translation: rotation block Rz(γ)·Ry(β)·Rx(α), orient's EXTRINSIC x-y-z with (α, β, γ).
//    utility::TransformMatrix4dToVector6d (utility/Eigen.h:74, "consistent with the matlab
//    function in the Aerospace Toolbox") inverts it: 1000 random triples round-trip to 4.7e-15 in
//    the matrix. Ranges (observed): α and γ from atan2, β from atan2 of a non-negative second
//    argument, i.e. orient's ranges; claimed, so that the range law shows any departure. No lock
//    flag.
// The matrices go to quaternions by Eigen::Quaterniond(Matrix3d), and from_quat's quaternion to a
// 4×4 by Eigen::Quaterniond::normalized().toRotationMatrix() (Open3D has no such conversions).
template <class T>
std::vector<EulerConvention<double>> Open3dBackend<T>::euler_conventions() {
  using open3d::geometry::Geometry3D;
  using open3d_detail::quat_of;
  using orient::Axis;
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  const auto from_geometry3d = [](EulerSequence s, const std::string& abc, open3d_detail::ToMatrix to) {
    EulerConvention<double> c;
    c.sequence = s;
    c.functions = "open3d::geometry::Geometry3D::GetRotationMatrixFrom" + abc + " + Eigen::Quaterniond(Matrix3d)";
    c.to_quat = [to](const EulerAngles<double>& a) { return quat_of(to(Eigen::Vector3d(a[0], a[1], a[2]))); };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    return c;
  };
  std::vector<EulerConvention<double>> out{
      from_geometry3d(EulerSequence::intrinsic(X, Y, Z), "XYZ", Geometry3D::GetRotationMatrixFromXYZ),
      from_geometry3d(EulerSequence::intrinsic(Y, Z, X), "YZX", Geometry3D::GetRotationMatrixFromYZX),
      from_geometry3d(EulerSequence::intrinsic(Z, X, Y), "ZXY", Geometry3D::GetRotationMatrixFromZXY),
      from_geometry3d(EulerSequence::intrinsic(X, Z, Y), "XZY", Geometry3D::GetRotationMatrixFromXZY),
      from_geometry3d(EulerSequence::intrinsic(Z, Y, X), "ZYX", Geometry3D::GetRotationMatrixFromZYX),
      from_geometry3d(EulerSequence::intrinsic(Y, X, Z), "YXZ", Geometry3D::GetRotationMatrixFromYXZ),
  };
  EulerConvention<double> v6;
  v6.sequence = EulerSequence::extrinsic(X, Y, Z);
  v6.functions =
      "open3d::utility::TransformVector6dToMatrix4d + Eigen::Quaterniond(Matrix3d), Eigen::Quaterniond::"
      "normalized().toRotationMatrix + open3d::utility::TransformMatrix4dToVector6d";
  v6.to_quat = [](const EulerAngles<double>& a) {
    Eigen::Vector6d in;
    in << a[0], a[1], a[2], 0.0, 0.0, 0.0;
    const Eigen::Matrix4d m = open3d::utility::TransformVector6dToMatrix4d(in);
    return quat_of(Eigen::Matrix3d(m.block<3, 3>(0, 0)));
  };
  v6.from_quat = [](const Quat<double>& q) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    // normalized() first: TransformMatrix4dToVector6d takes a rigid transform, and Eigen's
    // toRotationMatrix() of a non-unit q is no rotation (the robust laws pass |q| = 1 + d).
    m.block<3, 3>(0, 0) = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    const Eigen::Vector6d pose = open3d::utility::TransformMatrix4dToVector6d(m);
    return EulerAngles<double>{{pose(0), pose(1), pose(2)}};
  };
  v6.canonical_ranges = true;
  v6.reports_gimbal_lock = false;
  out.push_back(std::move(v6));
  return out;
}

// Every public Open3D function that takes or returns a rotation (grep of /usr/include/open3d for
// Rotat, Quaternion, Euler, AxisAngle, Matrix3d and Matrix4d in geometry/, utility/, pipelines/,
// camera/, visualization/ and t/), each wrapped or with the reason no law can check it.
template <class T>
std::vector<ApiFunction> Open3dBackend<T>::api_functions() {
  const std::string g = "open3d/geometry/Geometry3D.h:";
  const std::string e = "open3d/utility/Eigen.h:";
  return {
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromXYZ", g + "109", "euler.to_quat[intrinsic xyz]", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromYZX", g + "112", "euler.to_quat[intrinsic yzx]", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromZXY", g + "115", "euler.to_quat[intrinsic zxy]", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromXZY", g + "118", "euler.to_quat[intrinsic xzy]", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromZYX", g + "121", "euler.to_quat[intrinsic zyx]", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromYXZ", g + "124", "euler.to_quat[intrinsic yxz]", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromAxisAngle", g + "127", "from_rotation_vector", ""},
      {"open3d::geometry::Geometry3D::GetRotationMatrixFromQuaternion", g + "130", "to_matrix", ""},
      {"open3d::geometry::PointCloud::Rotate(R, center)", "open3d/geometry/PointCloud.h:80", "matrix_apply", ""},
      {"open3d::geometry::Geometry3D::Rotate(R, center) (pure virtual)", g + "103", "",
       "the interface of the Rotate overrides; its PointCloud override is wrapped as matrix_apply"},
      {"open3d::geometry::Geometry3D::Rotate(R)", g + "106", "",
       "Rotate(R, GetCenter()): the same R (p - c) + c about the geometry's centroid, the code of matrix_apply"},
      {"Rotate(R, center) of TriangleMesh / MeshBase / LineSet / VoxelGrid / Octree (5 overrides)",
       "open3d/geometry/TriangleMesh.h:72", "",
       "the same R (p - c) + c of the protected Geometry3D::RotatePoints (Geometry3D.h:201) on other geometries' "
       "vertices (and normals): the code of matrix_apply, which needs no mesh, grid or octree"},
      {"open3d::geometry::OrientedBoundingBox::Rotate / AxisAlignedBoundingBox::Rotate (2 overrides)",
       "open3d/geometry/BoundingVolume.h:85", "",
       "rotate a box: OrientedBoundingBox composes R with its R_ member (Eigen's matrix product); the axis-aligned "
       "box cannot hold a rotation (\"This method will throw an error\", BoundingVolume.h:203-204): no capability of the contract"},
      {"open3d::geometry::Geometry3D::GetOrientedBoundingBox / OrientedBoundingBox::CreateFromPoints (2 functions)",
       "open3d/geometry/Geometry3D.h:75", "",
       "a box orientation R_ from the PCA of a point set's convex hull: no unique rotation to compare (axis order "
       "and signs are the eigen-solver's)"},
      {"open3d::geometry::Geometry3D::Transform(Matrix4d) and its overrides", g + "78", "",
       "applies a 4x4 matrix to a geometry; the transform capability also needs compose and inverse, which are "
       "Eigen's matrix product and inverse, not Open3D's"},
      {"open3d::utility::TransformVector6dToMatrix4d", e + "67", "euler.to_quat[extrinsic xyz]", ""},
      {"open3d::utility::TransformMatrix4dToVector6d", e + "74", "euler.from_quat[extrinsic xyz]", ""},
      {"open3d::utility::RotationMatrixX / RotationMatrixY / RotationMatrixZ (3 functions)", e + "124", "",
       "a rotation about one coordinate axis: the factors of the GetRotationMatrixFrom* products wrapped above (each "
       "is the Euler convention with two zero angles); no capability takes a coordinate axis"},
      {"open3d::utility::SkewMatrix", e + "62", "", "the so(3) hat map of a vector, not a rotation"},
      {"open3d::utility::SolveJacobianSystemAndObtainExtrinsicMatrix (and ...Array)", e + "88", "",
       "solves a 6x6 linear system and passes the solution to TransformVector6dToMatrix4d: its rotation code is "
       "euler.to_quat[extrinsic xyz]; the linear solve has no capability"},
      {"open3d::pipelines::registration::TransformationEstimationPointToPoint::ComputeTransformation",
       "open3d/pipelines/registration/TransformationEstimation.h:112", "nearest_rotation", ""},
      {"open3d::pipelines::registration::TransformationEstimationPointToPlane::ComputeTransformation",
       "open3d/pipelines/registration/TransformationEstimation.h:154", "",
       "one Gauss-Newton step of point-to-plane ICP (needs normals; SolveJacobianSystemAndObtainExtrinsicMatrix, "
       "a linearized rotation): not the exact solution of any capability"},
      {"open3d::pipelines::registration::TransformationEstimationForGeneralizedICP::ComputeTransformation",
       "open3d/pipelines/registration/GeneralizedICP.h:68", "",
       "one linearized step of generalized ICP (needs covariances): not the exact solution of any capability"},
      {"open3d::pipelines::registration::TransformationEstimationForColoredICP::ComputeTransformation",
       "open3d/pipelines/registration/ColoredICP.h:68", "",
       "one linearized step of colored ICP (needs colors and normals): not the exact solution of any capability"},
      {"open3d::pipelines::registration::RegistrationICP / RegistrationRANSAC* / EvaluateRegistration",
       "open3d/pipelines/registration/Registration.h:169", "",
       "iterative or randomized registration pipelines whose rotation comes from the estimators above: need point "
       "clouds, correspondence search and convergence criteria"},
      {"open3d::t::pipelines::kernel::PoseToTransformation / RtToTransformation (2 functions)",
       "open3d/t/pipelines/kernel/TransformationConverter.h:50", "",
       "internal kernels of the tensor pipelines on core::Tensor (Float32 documented): PoseToTransformationImpl "
       "(TransformationConverterImpl.h:42-61) writes the same Rz(gamma) Ry(beta) Rx(alpha) as "
       "TransformVector6dToMatrix4d; RtToTransformation only copies R and t into a 4x4"},
      {"open3d::t::geometry::PointCloud / TriangleMesh / LineSet::Rotate(Tensor R, Tensor center) (3 functions)",
       "open3d/t/geometry/PointCloud.h:319", "",
       "the tensor-geometry twins of the legacy Rotate (R (p - c) + c on core::Tensor data): the same formula as "
       "matrix_apply, on another storage"},
      {"open3d::visualization::ViewControl::Rotate / CameraLocalRotate (2 functions)",
       "open3d/visualization/visualizer/ViewControl.h:118", "",
       "rotate the view camera by mouse-motion pixels: needs a visualizer window"},
  };
}

}  // namespace orientcheck::backends
