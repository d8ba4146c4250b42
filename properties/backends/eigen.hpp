// properties/backends/eigen.hpp — Eigen 3.4 (libeigen3-dev, /usr/include/eigen3) as a backend.
//
// Every conversion between orient's types and Eigen's is in the to_eigen / from_eigen helpers
// below, each with the Eigen header line that is its evidence (line numbers are Eigen 3.4.0 as
// shipped by Debian, /usr/include/eigen3/Eigen/src/Geometry/...).
//
// Eigen's conventions, mapped onto orient's (lib/README.md):
//   * quaternion coefficients: the constructor takes (w, x, y, z) —
//       Quaternion.h:297  `inline Quaternion(const Scalar& w, const Scalar& x, const Scalar& y,
//                          const Scalar& z) : m_coeffs(x, y, z, w){}`
//     but the storage (coeffs()) is (x, y, z, w) — Quaternion.h:72 `w() const { return
//     this->derived().coeffs().coeff(3); }`, and the doc of Quaternion.h:418 `*coeffs == {x, y, z,
//     w}`. The adapter never touches coeffs(): it goes through w(), x(), y(), z() and the (w, x, y, z)
//     constructor only, so the storage order cannot leak.
//   * product: Hamilton — Quaternion.h:492-495 (quat_product) is w = aw bw − ax bx − ay by − az bz,
//     x = aw bx + ax bw + ay bz − az by, ...: i·j = k. `a * b` applies b first (Quaternion.h:501
//     "the concatenation of two rotations as a quaternion-quaternion product"), as orient.
//   * vector rotation: active, column vectors — `q * v` dispatches (RotationBase.h:128) to
//     _transformVector (Quaternion.h:531-538): v + 2w(u×v) + u×(2 u×v), the closed form of
//     q·(0,v)·q⁻¹ for unit q.
//   * matrix: toRotationMatrix (Quaternion.h:613-621) gives res(0,1) = 2(xy − wz), res(1,0) =
//     2(xy + wz): the active matrix, the same as orient::matrix_from_quat. Eigen's Matrix3 is
//     column-major in memory, but operator()(row, col) is by row and column, so Mat3 m(r, c) ↔
//     Eigen (r, c) element by element (no transposition).
//   * axis-angle: Quaternion(AngleAxis) (Quaternion.h:561-568) is (cos(θ/2), sin(θ/2)·axis) with
//     the axis used as given (not normalized: callers pass a unit axis); AngleAxis(q)
//     (AngleAxis.h:170-191) returns angle 2·atan2(|v|, |w|) ∈ [0, π] and flips the axis for w < 0;
//     identity gives angle 0, axis (1, 0, 0).
//   * Euler: Matrix3::eulerAngles(a0, a1, a2) (EulerAngles.h:18-31) returns ea with
//     mat == AngleAxis(ea[0], a0) * AngleAxis(ea[1], a1) * AngleAxis(ea[2], a2): by the product
//     convention above that is R = R_a0(θ0)·R_a1(θ1)·R_a2(θ2), orient's INTRINSIC a0-a1-a2 with
//     angles in sequence order. Ranges: "[0:pi]x[-pi:pi]x[-pi:pi]" (EulerAngles.h:31): the FIRST
//     angle in [0, π], not orient's canonical ranges (canonical_ranges = false). No gimbal flag.
//   * unsupported/Eigen/EulerAngles: EulerAngles<T, EulerSystem<A, B, C>> converts to a quaternion
//     as AngleAxis(alpha, A) * AngleAxis(beta, B) * AngleAxis(gamma, C)
//     (unsupported/Eigen/src/EulerAngles/EulerAngles.h:276-281): intrinsic A-B-C again
//     (EulerSystem.h:103-107 "Only intrinsic Euler systems are supported"). Ranges
//     (EulerAngles.h:153-159): alpha and gamma in [−π, π] (closed, orient's are (−π, π]), beta in
//     [−π/2, π/2] (Tait–Bryan) or [0, π] (proper, positive axis): not claimed canonical, because
//     −π is allowed by the documentation.
//   * slerp: p.slerp(t, q) (Quaternion.h:782-810) is p at t = 0, q at t = 1, negates the weight
//     of q when p·q < 0 (shortest path), and falls back to an unnormalized lerp when |p·q| ≥
//     1 − ε. It claims to be slerp.
//   * FromTwoVectors(a, b) (Quaternion.h:638-672): the rotation taking direction a to direction b,
//     half-way formula, an SVD for the axis when a·b < −1 + dummy_precision.
//   * rotate_sandwich: q * Quaternion(0, p) * q.inverse() with Eigen's own product and inverse()
//     (Quaternion.h:150, 154): an evaluation independent of _transformVector.
//   * nearest_rotation is not wrapped, although Transform<T, 3, Affine>::rotation() (Transform.h:
//     1066-1069, computeRotationScaling's JacobiSVD polar factor) computes it: for a matrix with a
//     NaN entry it returns uninitialized memory, different in every run (api_functions()).
//   * transforms: orient's Transform (p ↦ s·rotate(r, p) + t) is Eigen's Transform<T, 3, Affine>
//     built by fromPositionOrientationScale(t, r, (s, s, s)) (Transform.h:1151-1160: linear =
//     R·diag(scale), translation = position); apply is Transform * Vector3 (linear·p +
//     translation, Transform.h:416), compose is Transform * Transform (Transform.h:1498), inverse
//     is inverse(Affine) (Transform.h:1223). Back to orient: translation(), and
//     computeRotationScaling(&R, &S) for the rotation (Quaternion(R)) and the scale S(0, 0) (S is
//     s·I for a uniform scale).
// Capabilities Eigen lacks (rotation vectors, orthonormalization by Gram–Schmidt, orient's
// bad-input behaviour) are not defined, so their properties are n/a. api_functions() lists every
// public rotation function of Eigen's Geometry module and unsupported EulerAngles module.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/EulerAngles>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace eigen_detail {

template <class T>
using EQuat = Eigen::Quaternion<T>;
template <class T>
using EVec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using EMat3 = Eigen::Matrix<T, 3, 3>;

/// orient (w, x, y, z) → Eigen: the (w, x, y, z) constructor (Quaternion.h:297).
template <class T>
EQuat<T> to_eigen(const Quat<T>& q) {
  return EQuat<T>(q.w, q.x, q.y, q.z);
}
/// Eigen → orient: the named accessors (Quaternion.h:72-78), never coeffs() (stored x, y, z, w).
template <class T>
Quat<T> from_eigen(const EQuat<T>& q) {
  return Quat<T>{q.w(), q.x(), q.y(), q.z()};
}
template <class T>
EVec3<T> to_eigen(const Vec3<T>& v) {
  return EVec3<T>(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_eigen(const EVec3<T>& v) {
  return Vec3<T>{v.x(), v.y(), v.z()};
}
/// Mat3 is row-major m[r][c]; Eigen's operator()(r, c) is row r, column c whatever the storage.
template <class T>
EMat3<T> to_eigen(const Mat3<T>& a) {
  EMat3<T> e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = a.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return e;
}
template <class T>
Mat3<T> from_eigen(const EMat3<T>& e) {
  Mat3<T> a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = e(r, c);
  return a;
}

template <class T>
using EAffine = Eigen::Transform<T, 3, Eigen::Affine>;

/// orient's Transform (p ↦ s·rotate(r, p) + t) → Eigen's Affine transform by
/// fromPositionOrientationScale(position, orientation, scale) (Transform.h:1151-1160).
template <class T>
EAffine<T> to_eigen(const Transform<T>& a) {
  EAffine<T> e;
  e.fromPositionOrientationScale(to_eigen(a.translation), to_eigen(a.rotation), EVec3<T>::Constant(a.scale));
  return e;
}
/// Eigen's Affine → orient: translation(), and computeRotationScaling (Transform.h:1098) for the
/// rotation matrix (to a quaternion by Quaternion(MatrixBase), Quaternion.h:313) and the scaling
/// matrix, s·I for a uniform scale: its (0, 0) entry is the scale.
template <class T>
Transform<T> from_eigen(const EAffine<T>& e) {
  EMat3<T> rotation, scaling;
  e.computeRotationScaling(&rotation, &scaling);
  Transform<T> a;
  a.translation = from_eigen<T>(EVec3<T>(e.translation()));
  a.rotation = from_eigen<T>(EQuat<T>(rotation));
  a.scale = scaling(0, 0);
  return a;
}

/// The unit vector of orient's axis, as Eigen's UnitX/UnitY/UnitZ.
template <class T>
EVec3<T> unit(orient::Axis a) {
  switch (a) {
    case orient::Axis::x: return EVec3<T>::UnitX();
    case orient::Axis::y: return EVec3<T>::UnitY();
    case orient::Axis::z: break;
  }
  return EVec3<T>::UnitZ();
}

/// Eigen's integer axis index (EulerAngles.h:20: "an integer in {0,1,2}", 0 = x).
inline Eigen::Index index(orient::Axis a) { return static_cast<Eigen::Index>(orient::axis_index(a)); }

/// One of the unsupported module's systems: EulerAngles<T, EulerSystem<A, B, C>>.
template <class T, int A, int B, int C>
EulerConvention<T> unsupported_convention(orient::Axis a0, orient::Axis a1, orient::Axis a2) {
  using System = Eigen::EulerSystem<A, B, C>;
  using EA = Eigen::EulerAngles<T, System>;
  EulerConvention<T> c;
  c.sequence = EulerSequence::intrinsic(a0, a1, a2);
  c.functions = "Eigen::EulerAngles<T, EulerSystem>(alpha, beta, gamma) -> Quaternion, EulerAngles(Quaternion)";
  // EulerAngles.h:276-281: operator QuaternionType() = AngleAxis(alpha, A)·AngleAxis(beta, B)·AngleAxis(gamma, C).
  c.to_quat = [](const EulerAngles<T>& e) { return from_eigen<T>(static_cast<EQuat<T>>(EA(e[0], e[1], e[2]))); };
  // EulerAngles.h:176: EulerAngles(const RotationBase<Derived, 3>&) decomposes rot.toRotationMatrix().
  c.from_quat = [](const Quat<T>& q) {
    const EA ea(to_eigen(q));
    return EulerAngles<T>{{ea.alpha(), ea.beta(), ea.gamma()}};
  };
  c.canonical_ranges = false;  // alpha, gamma in the closed [−π, π] (EulerAngles.h:154)
  c.reports_gimbal_lock = false;
  return c;
}

}  // namespace eigen_detail

template <class T>
struct Eigen3Backend {
  using scalar = T;
  static constexpr std::string_view name = "eigen";
  static std::string version() {
    return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
           std::to_string(EIGEN_MINOR_VERSION);
  }

  // Quaternion.h:501-508: operator*, Hamilton (quat_product, Quaternion.h:492-495).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return eigen_detail::from_eigen<T>(eigen_detail::to_eigen(a) * eigen_detail::to_eigen(b));
  }
  // Quaternion.h:751 conjugate(): (w, −x, −y, −z).
  static Quat<T> conjugate(const Quat<T>& q) { return eigen_detail::from_eigen<T>(eigen_detail::to_eigen(q).conjugate()); }
  // Quaternion.h:720-729 inverse(): conjugate / squaredNorm; zero for the zero quaternion.
  static Quat<T> inverse(const Quat<T>& q) { return eigen_detail::from_eigen<T>(eigen_detail::to_eigen(q).inverse()); }
  // Quaternion.h:132 normalized(): coeffs().normalized().
  static Quat<T> normalize(const Quat<T>& q) { return eigen_detail::from_eigen<T>(eigen_detail::to_eigen(q).normalized()); }
  // RotationBase.h:128 → Quaternion.h:531 _transformVector (assumes a unit quaternion).
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    const eigen_detail::EVec3<T> r = eigen_detail::to_eigen(q) * eigen_detail::to_eigen(p);
    return eigen_detail::from_eigen<T>(r);
  }
  // Quaternion.h:598-623 toRotationMatrix().
  static Mat3<T> to_matrix(const Quat<T>& q) {
    return eigen_detail::from_eigen<T>(eigen_detail::EMat3<T>(eigen_detail::to_eigen(q).toRotationMatrix()));
  }
  // Quaternion.h:313 Quaternion(const MatrixBase&) → quaternionbase_assign_impl<Other,3,3> (Quaternion.h:816).
  static Quat<T> from_matrix(const Mat3<T>& m) {
    return eigen_detail::from_eigen<T>(eigen_detail::EQuat<T>(eigen_detail::to_eigen(m)));
  }
  // Matrix3 * Matrix3 and Matrix3 * Vector3: Eigen's dense products, (r, c) indexing as orient.
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return eigen_detail::from_eigen<T>(eigen_detail::EMat3<T>(eigen_detail::to_eigen(a) * eigen_detail::to_eigen(b)));
  }
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return eigen_detail::from_eigen<T>(eigen_detail::EVec3<T>(eigen_detail::to_eigen(a) * eigen_detail::to_eigen(v)));
  }
  // AngleAxis.h:80 AngleAxis(angle, axis) (argument order angle first!), Quaternion.h:306/561.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return eigen_detail::from_eigen<T>(eigen_detail::EQuat<T>(Eigen::AngleAxis<T>(angle, eigen_detail::to_eigen(axis))));
  }
  // AngleAxis.h:85/170-191 AngleAxis(q): angle in [0, π], axis flipped for w < 0.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    const Eigen::AngleAxis<T> aa(eigen_detail::to_eigen(q));
    return AxisAngle<T>{eigen_detail::from_eigen<T>(eigen_detail::EVec3<T>(aa.axis())), aa.angle()};
  }
  // Quaternion.h:705 FromTwoVectors(a, b): the rotation taking a to b (setFromTwoVectors, 638).
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    return eigen_detail::from_eigen<T>(
        eigen_detail::EQuat<T>::FromTwoVectors(eigen_detail::to_eigen(a), eigen_detail::to_eigen(b)));
  }
  // q * (0, p) * q.inverse(): Eigen's product (Quaternion.h:150) and inverse() (:154), not the
  // closed form; the vector part of the result.
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const eigen_detail::EQuat<T> e = eigen_detail::to_eigen(q);
    const eigen_detail::EQuat<T> r = e * eigen_detail::EQuat<T>(T(0), p.x, p.y, p.z) * e.inverse();
    return Vec3<T>{r.x(), r.y(), r.z()};
  }
  // Transform * Vector3 (Transform.h:416: linear * p + translation).
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) {
    return eigen_detail::from_eigen<T>(eigen_detail::EVec3<T>(eigen_detail::to_eigen(a) * eigen_detail::to_eigen(p)));
  }
  // Transform * Transform (Transform.h:1498-1510): the right operand first.
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) {
    return eigen_detail::from_eigen<T>(eigen_detail::EAffine<T>(eigen_detail::to_eigen(a) * eigen_detail::to_eigen(b)));
  }
  // Transform::inverse(Affine) (Transform.h:1223-1240: the linear part inverted, translation −L⁻¹t).
  static Transform<T> transform_inverse(const Transform<T>& a) {
    return eigen_detail::from_eigen<T>(eigen_detail::EAffine<T>(eigen_detail::to_eigen(a).inverse(Eigen::Affine)));
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();

  /// The Eigen function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "Eigen::Quaternion::operator*(Quaternion)"},
            {"conjugate", "Eigen::Quaternion::conjugate()"},
            {"inverse", "Eigen::Quaternion::inverse()"},
            {"normalize", "Eigen::Quaternion::normalized()"},
            {"rotate", "Eigen::Quaternion::operator*(Vector3) (_transformVector)"},
            {"to_matrix", "Eigen::Quaternion::toRotationMatrix()"},
            {"from_matrix", "Eigen::Quaternion(const MatrixBase&)"},
            {"matrix_multiply", "Eigen::Matrix3 operator*(Matrix3)"},
            {"matrix_apply", "Eigen::Matrix3 operator*(Vector3)"},
            {"from_axis_angle", "Eigen::Quaternion(AngleAxis(angle, axis))"},
            {"to_axis_angle", "Eigen::AngleAxis(Quaternion)"},
            {"rotation_between", "Eigen::Quaternion::FromTwoVectors(a, b)"},
            {"rotate_sandwich", "Eigen::Quaternion::operator*(Quaternion), Eigen::Quaternion::inverse()"},
            {"transform_apply", "Eigen::Transform::fromPositionOrientationScale, Transform operator*(Vector3), "
                                "computeRotationScaling"},
            {"transform_compose", "Eigen::Transform::fromPositionOrientationScale, Transform operator*(Transform), "
                                  "computeRotationScaling"},
            {"transform_inverse", "Eigen::Transform::fromPositionOrientationScale, Transform::inverse(Affine), "
                                  "computeRotationScaling"}};
  }

  static std::vector<ApiFunction> api_functions();

  /// The conventions Eigen documents that differ from orient's (backend.hpp, DeclaredConvention),
  /// each with its header line (relative to /usr/include). Both Euler families cover the same 12
  /// intrinsic sequences, so both are declared for all of them (plain "euler.ranges"); neither
  /// claims canonical_ranges. Considered and not declared, because they do not differ from
  /// orient's: AngleAxis(q)'s angle "in the [0,pi] range" with a normalized axis (AngleAxis.h:164)
  /// and its (1, 0, 0) for the identity; inverse(), documented as "the multiplicative inverse"
  /// (Quaternion.h:713), not the conjugate (its zero result for a zero squaredNorm, "return an
  /// invalid result to flag the error", Quaternion.h:728, is no convention of the list: it is a
  /// documented bad-input result, declared_bad_input() below);
  /// FromTwoVectors near antiparallel (an SVD axis orthogonal to both, Quaternion.h:645-652: a half
  /// turn about such an axis is what orient's contract accepts).
  static std::vector<DeclaredConvention> declared_conventions() {
    return {{"euler.ranges",
             "Matrix3::eulerAngles(a0, a1, a2) returns the first angle in [0, pi] and the other two in [-pi, pi]",
             "eigen3/Eigen/src/Geometry/EulerAngles.h:31: The returned angles are in the ranges "
             "[0:pi]x[-pi:pi]x[-pi:pi]."},
            {"euler.ranges",
             "unsupported EulerAngles(rotation) returns alpha and gamma in the closed [-pi, pi] (-pi allowed)",
             "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:168: Otherwise, alpha and gamma angles will be "
             "in the range [-PI, PI].<BR>"}};
  }

  /// What Eigen documents for bad input (backend.hpp, DeclaredBadInput), each with its header line
  /// (relative to /usr/include). Considered and not declared: inverse() of a non-finite quaternion
  /// (the "invalid result" branch is taken for a NaN squaredNorm but not for an infinite one, so
  /// the statement covers only part of the class); toRotationMatrix of a non-unit quaternion
  /// ("otherwise the result is undefined", Quaternion.h:588: no outcome); AngleAxis(angle, axis)
  /// with an axis that is not normalized ("represents an invalid rotation", AngleAxis.h:76-77: no
  /// outcome); AngleAxis(q)'s normalized axis (AngleAxis.h:164, said of a unit quaternion only).
  static std::vector<DeclaredBadInput> declared_bad_input() {
    return {// Quaternion::normalized() is Quaternion(coeffs().normalized()) (Quaternion.h:130-132, which
            // refers to MatrixBase::normalized()): a zero quaternion comes back as its copy, zero.
            {"normalize", BadInput::zero_quaternion, BadInputOutcome::zero,
             "eigen3/Eigen/src/Core/Dot.h:115-116: If the input vector is too small (i.e., this->norm()==0), "
             "then this function returns a copy of the input."},
            // The intent comment of inverse()'s squaredNorm() == 0 branch; the invalid result it
            // returns is the zero quaternion, on the next line.
            {"inverse", BadInput::zero_quaternion, BadInputOutcome::zero,
             "eigen3/Eigen/src/Geometry/Quaternion.h:728-729: return an invalid result to flag the error "
             "return Quaternion<Scalar>(Coefficients::Zero());"}};
  }
};

template <class T>
std::vector<EulerConvention<T>> Eigen3Backend<T>::euler_conventions() {
  namespace ed = eigen_detail;
  using orient::Axis;
  std::vector<EulerConvention<T>> out;
  // Matrix3::eulerAngles(a0, a1, a2) accepts any a0 != a1 != a2 (EulerAngles.h:42 asserts
  // a0, a1, a2 in [0, 2]): the 12 intrinsic sequences of orient.
  for (const EulerSequence& s : orient::all_euler_sequences) {
    if (s.frame != orient::Frame::intrinsic) continue;
    EulerConvention<T> c;
    c.sequence = s;
    c.functions = "AngleAxis*AngleAxis*AngleAxis -> Quaternion, Quaternion::toRotationMatrix().eulerAngles(a0, a1, a2)";
    // EulerAngles.h:26-28: mat == AngleAxis(ea[0], a0) * AngleAxis(ea[1], a1) * AngleAxis(ea[2], a2).
    c.to_quat = [s](const EulerAngles<T>& e) {
      const ed::EQuat<T> q = ed::EQuat<T>(Eigen::AngleAxis<T>(e[0], ed::unit<T>(s.first))) *
                             ed::EQuat<T>(Eigen::AngleAxis<T>(e[1], ed::unit<T>(s.second))) *
                             ed::EQuat<T>(Eigen::AngleAxis<T>(e[2], ed::unit<T>(s.third)));
      return ed::from_eigen<T>(q);
    };
    c.from_quat = [s](const Quat<T>& q) {
      const ed::EMat3<T> m = ed::to_eigen(q).toRotationMatrix();
      const ed::EVec3<T> ea = m.eulerAngles(ed::index(s.first), ed::index(s.second), ed::index(s.third));
      return EulerAngles<T>{{ea[0], ea[1], ea[2]}};
    };
    c.canonical_ranges = false;  // EulerAngles.h:31: [0:pi]x[-pi:pi]x[-pi:pi]
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  // unsupported/Eigen/EulerAngles (EulerSystem.h:289-302: the 12 positive-axis systems).
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  using Eigen::EULER_X;
  using Eigen::EULER_Y;
  using Eigen::EULER_Z;
  out.push_back(ed::unsupported_convention<T, EULER_X, EULER_Y, EULER_Z>(X, Y, Z));
  out.push_back(ed::unsupported_convention<T, EULER_X, EULER_Z, EULER_Y>(X, Z, Y));
  out.push_back(ed::unsupported_convention<T, EULER_Y, EULER_X, EULER_Z>(Y, X, Z));
  out.push_back(ed::unsupported_convention<T, EULER_Y, EULER_Z, EULER_X>(Y, Z, X));
  out.push_back(ed::unsupported_convention<T, EULER_Z, EULER_X, EULER_Y>(Z, X, Y));
  out.push_back(ed::unsupported_convention<T, EULER_Z, EULER_Y, EULER_X>(Z, Y, X));
  out.push_back(ed::unsupported_convention<T, EULER_X, EULER_Y, EULER_X>(X, Y, X));
  out.push_back(ed::unsupported_convention<T, EULER_X, EULER_Z, EULER_X>(X, Z, X));
  out.push_back(ed::unsupported_convention<T, EULER_Y, EULER_X, EULER_Y>(Y, X, Y));
  out.push_back(ed::unsupported_convention<T, EULER_Y, EULER_Z, EULER_Y>(Y, Z, Y));
  out.push_back(ed::unsupported_convention<T, EULER_Z, EULER_X, EULER_Z>(Z, X, Z));
  out.push_back(ed::unsupported_convention<T, EULER_Z, EULER_Y, EULER_Z>(Z, Y, Z));
  return out;
}

template <class T>
std::vector<Interpolator<T>> Eigen3Backend<T>::interpolators() {
  namespace ed = eigen_detail;
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = "Eigen::Quaternion::slerp(t, other)";
  m.traits = InterpolatorTraits{};  // unit, shortest path (Quaternion.h:807), symmetric, monotone
  m.traits.exact_slerp = true;      // claims slerp; no Reference-precision twin (allowance: rounding only)
  // Quaternion.h:782: this->slerp(t, other) is *this at t = 0 and other at t = 1.
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    return ed::from_eigen<T>(ed::to_eigen(p).slerp(t, ed::to_eigen(q)));
  };
  return {m};
}

// Every public function of Eigen's Geometry module (and of unsupported/Eigen/EulerAngles) that takes
// or returns a rotation, read from the installed headers (paths under /usr/include, Eigen 3.4.0):
// wrapped by a capability, or listed with the reason no law can check it (backend.hpp, ApiFunction).
// One entry for several overloads or accessors when they share one code path.
template <class T>
std::vector<ApiFunction> Eigen3Backend<T>::api_functions() {
  return {
      {"Eigen::Quaternion(w, x, y, z)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:297", "",
       "the (w, x, y, z) constructor: the adapter's conversion into Eigen, exercised by every capability"},
      {"Eigen::Quaternion(const Scalar* data)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:300", "",
       "construction from an (x, y, z, w) array: a storage view, no computation"},
      {"Eigen::Map<Quaternion> (2 classes)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:421", "",
       "a Quaternion view of an (x, y, z, w) array: the same QuaternionBase code as Quaternion"},
      {"Eigen::Quaternion(const Quaternion<OtherScalar>&) / cast<NewScalar>() (2 overloads)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:195", "",
       "scalar conversion, no rotation arithmetic"},
      {"Eigen::QuaternionBase::w/x/y/z/vec/coeffs",
       "eigen3/Eigen/src/Geometry/Quaternion.h:72", "",
       "component accessors: the adapter's conversion out of Eigen"},
      {"Eigen::QuaternionBase::operator*(QuaternionBase)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:150", "multiply",
       ""},
      {"Eigen::QuaternionBase::operator*=(QuaternionBase)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:151", "",
       "operator*= of multiply: operator* calls the same quat_product (Quaternion.h:516-520)"},
      {"Eigen::QuaternionBase::conjugate",
       "eigen3/Eigen/src/Geometry/Quaternion.h:157", "conjugate",
       ""},
      {"Eigen::QuaternionBase::inverse",
       "eigen3/Eigen/src/Geometry/Quaternion.h:154", "inverse",
       ""},
      {"Eigen::QuaternionBase::normalized",
       "eigen3/Eigen/src/Geometry/Quaternion.h:132", "normalize",
       ""},
      {"Eigen::QuaternionBase::normalize",
       "eigen3/Eigen/src/Geometry/Quaternion.h:129", "",
       "in-place twin of normalized(): both are coeffs().normalize[d]() (Quaternion.h:129-132)"},
      {"Eigen::QuaternionBase::norm / squaredNorm (2 functions)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:125", "",
       "the 4-vector norms of coeffs(), no capability of the contract (normalize covers their use)"},
      {"Eigen::QuaternionBase::dot",
       "eigen3/Eigen/src/Geometry/Quaternion.h:139", "",
       "the 4-vector dot product of coeffs(); no capability of the contract"},
      {"Eigen::QuaternionBase::angularDistance",
       "eigen3/Eigen/src/Geometry/Quaternion.h:141", "",
       "the angle between two rotations: no capability of the contract (orient::angle_between is the catalogue's reference, not a backend capability)"},
      {"Eigen::QuaternionBase::isApprox / operator== / operator!= (3 functions)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:182", "",
       "comparisons of coefficients, no rotation arithmetic"},
      {"Eigen::QuaternionBase::Identity / setIdentity (2 functions)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:111", "",
       "the constant identity quaternion: no input to check a law on"},
      {"Eigen::Quaternion::UnitRandom",
       "eigen3/Eigen/src/Geometry/Quaternion.h:335", "",
       "a random rotation from std::rand: a generator, no input to check a law on"},
      {"Eigen::QuaternionBase::_transformVector / operator*(Vector3)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:186", "rotate",
       ""},
      {"Eigen::QuaternionBase::toRotationMatrix",
       "eigen3/Eigen/src/Geometry/Quaternion.h:144", "to_matrix",
       ""},
      {"Eigen::RotationBase::matrix / toRotationMatrix (2 functions)",
       "eigen3/Eigen/src/Geometry/RotationBase.h:50", "",
       "forward to the derived class's toRotationMatrix() (RotationBase.h:45-50): the same code as to_matrix"},
      {"Eigen::Quaternion(const MatrixBase&)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:313", "from_matrix",
       ""},
      {"Eigen::QuaternionBase::operator=(const MatrixBase&)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:106", "",
       "the assignment the matrix constructor calls (Quaternion.h:313 is *this = other): the same quaternionbase_assign_impl as from_matrix"},
      {"Eigen::Quaternion(const AngleAxis&)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:306", "from_axis_angle",
       ""},
      {"Eigen::QuaternionBase::operator=(const AngleAxis&)",
       "eigen3/Eigen/src/Geometry/Quaternion.h:105", "",
       "the assignment the AngleAxis constructor calls (Quaternion.h:306 is *this = aa): the same code as from_axis_angle"},
      {"Eigen::Quaternion::FromTwoVectors",
       "eigen3/Eigen/src/Geometry/Quaternion.h:338", "rotation_between",
       ""},
      {"Eigen::QuaternionBase::setFromTwoVectors",
       "eigen3/Eigen/src/Geometry/Quaternion.h:148", "",
       "in-place form of FromTwoVectors, which calls it (Quaternion.h:705-710): the same code as rotation_between"},
      {"Eigen::QuaternionBase::slerp",
       "eigen3/Eigen/src/Geometry/Quaternion.h:159", "interpolate[slerp]",
       ""},
      {"Eigen::AngleAxis(angle, axis)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:80", "from_axis_angle",
       ""},
      {"Eigen::AngleAxis(const QuaternionBase&)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:85", "to_axis_angle",
       ""},
      {"Eigen::AngleAxis::operator=(const QuaternionBase&)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:120", "",
       "the assignment AngleAxis(q) calls (AngleAxis.h:85 is *this = q): the same code as to_axis_angle"},
      {"Eigen::AngleAxis::angle / axis (2 accessors)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:91", "to_axis_angle",
       ""},
      {"Eigen::AngleAxis(const MatrixBase&)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:88", "",
       "matrix to axis-angle: AngleAxis.h:197-213 converts by Quaternion(mat) (from_matrix) and then AngleAxis(q) (to_axis_angle); no separate code"},
      {"Eigen::AngleAxis::fromRotationMatrix / operator=(const MatrixBase&) (2 functions)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:125", "",
       "the same Quaternion(mat) then AngleAxis(q) path as AngleAxis(const MatrixBase&) (AngleAxis.h:197-213)"},
      {"Eigen::AngleAxis::toRotationMatrix",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:126", "",
       "axis-angle straight to a matrix (Rodrigues, AngleAxis.h:218-241): no capability of the contract maps an axis-angle to a matrix (to_matrix takes a quaternion)"},
      {"Eigen::AngleAxis::operator*(AngleAxis) / operator*(Quaternion) / operator*(Quaternion, AngleAxis) (3 overloads)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:104", "euler.to_quat[intrinsic *]",
       ""},
      {"Eigen::AngleAxis::inverse",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:116", "",
       "AngleAxis(-angle, axis) (AngleAxis.h:116-117): negation of a stored angle, no capability on axis-angles"},
      {"Eigen::AngleAxis::Identity / isApprox / cast (3 functions)",
       "eigen3/Eigen/src/Geometry/AngleAxis.h:145", "",
       "a constant, a coefficient comparison and a scalar conversion: no rotation arithmetic"},
      {"Eigen::MatrixBase::eulerAngles(a0, a1, a2)",
       "eigen3/Eigen/src/Core/MatrixBase.h:400", "euler.from_quat[intrinsic *]",
       ""},
      {"Eigen::EulerAngles<T, EulerSystem>(alpha, beta, gamma)",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:142", "euler.to_quat[intrinsic * #2]",
       ""},
      {"Eigen::EulerAngles::operator QuaternionType",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:276", "euler.to_quat[intrinsic * #2]",
       ""},
      {"Eigen::EulerAngles(const RotationBase&)",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:176", "euler.from_quat[intrinsic * #2]",
       ""},
      {"Eigen::EulerAngles(const MatrixBase&) / operator=(const MatrixBase&) (2 functions)",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:162", "",
       "the matrix (or 3-vector of angles) form of EulerAngles(const RotationBase&): both reach System::CalcEulerAngles on the rotation matrix (EulerAngles.h:176, 336-345), the from_quat path"},
      {"Eigen::EulerAngles::operator=(const RotationBase&)",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:255", "",
       "assignment twin of EulerAngles(const RotationBase&): the same CalcEulerAngles call (EulerAngles.h:256)"},
      {"Eigen::EulerAngles::toRotationMatrix",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:269", "",
       "static_cast<QuaternionType>(*this).toRotationMatrix() (EulerAngles.h:272): the to_quat path followed by to_matrix"},
      {"Eigen::EulerAngles::inverse / operator- (2 functions)",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerAngles.h:215", "",
       "negates the three angles (EulerAngles.h:217-219), documented as 'the Euler angles rotation inverse': no capability of the contract inverts Euler angles (the negated triple of an intrinsic a-b-c rotation is in general NOT its inverse, which is c-b-a with negated angles)"},
      {"Eigen::EulerSystem::CalcEulerAngles",
       "eigen3/unsupported/Eigen/src/EulerAngles/EulerSystem.h:257", "euler.from_quat[intrinsic * #2]",
       ""},
      {"Eigen::Transform::fromPositionOrientationScale",
       "eigen3/Eigen/src/Geometry/Transform.h:611", "transform_compose",
       ""},
      {"Eigen::Transform::operator*(EigenBase) (point)",
       "eigen3/Eigen/src/Geometry/Transform.h:435", "transform_apply",
       ""},
      {"Eigen::Transform::operator*(Transform)",
       "eigen3/Eigen/src/Geometry/Transform.h:487", "transform_compose",
       ""},
      {"Eigen::Transform::inverse(TransformTraits)",
       "eigen3/Eigen/src/Geometry/Transform.h:615", "transform_inverse",
       ""},
      {"Eigen::Transform::computeRotationScaling",
       "eigen3/Eigen/src/Geometry/Transform.h:604", "transform_compose",
       ""},
      {"Eigen::Transform::rotation",
       "eigen3/Eigen/src/Geometry/Transform.h:600", "",
       "not wrapped as nearest_rotation: for a matrix with a NaN entry its JacobiSVD returns uninitialized memory "
       "(the survey's results changed from run to run, in float even NaN vs finite), which would make the report "
       "irreproducible; its polar factor of finite matrices is also reached by transform_compose"},
      {"Eigen::Transform::computeScalingRotation",
       "eigen3/Eigen/src/Geometry/Transform.h:607", "",
       "the scaling x rotation order of computeRotationScaling's SVD (Transform.h:1128-1142): no capability splits a matrix as scaling times rotation"},
      {"Eigen::Transform::rotate / prerotate / operator*(RotationBase) / operator*=(RotationBase) (4 functions)",
       "eigen3/Eigen/src/Geometry/Transform.h:559", "",
       "compose the linear part with toRotationMatrix() of a rotation by a dense product (Transform.h:938-960): to_matrix followed by matrix_multiply, no code of their own"},
      {"Eigen::Transform(const RotationBase&)",
       "eigen3/Eigen/src/Geometry/Transform.h:276", "",
       "a transform set to toRotationMatrix() of the rotation (Transform.h:1026): the to_matrix code"},
      {"Eigen::RotationBase::operator*(Translation) / operator*(UniformScaling) / operator*(Transform) (3 overloads)",
       "eigen3/Eigen/src/Geometry/RotationBase.h:56", "",
       "build a Transform from toRotationMatrix() and a dense product: to_matrix and matrix_multiply code"},
      {"Eigen::Translation::operator*(RotationBase)",
       "eigen3/Eigen/src/Geometry/Translation.h:106", "",
       "builds an Isometry from toRotationMatrix(): the to_matrix code"},
      {"Eigen::Rotation2D (class: angle, toRotationMatrix, fromRotationMatrix, slerp, inverse, operator*)",
       "eigen3/Eigen/src/Geometry/Rotation2D.h:41", "",
       "a 2D rotation (one angle in the plane): the catalogue's laws are on 3D rotations"},
      {"Eigen::umeyama(src, dst, with_scaling)",
       "eigen3/Eigen/src/Geometry/Umeyama.h:95", "",
       "least-squares similarity between two point sets (Umeyama 1991): no capability of the contract registers point sets"},
      {"Eigen::MatrixBase::operator*(MatrixBase) (Matrix3 * Matrix3)",
       "eigen3/Eigen/src/Core/MatrixBase.h:166", "matrix_multiply",
       ""},
      {"Eigen::MatrixBase::operator*(MatrixBase) (Matrix3 * Vector3)",
       "eigen3/Eigen/src/Core/MatrixBase.h:166", "matrix_apply",
       ""}
  };
}

}  // namespace orientcheck::backends
