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
// Capabilities Eigen lacks (rotation vectors, nearest rotation / orthonormalization as a function,
// orient's bad-input behaviour) are not defined, so their properties are n/a.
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
            {"rotation_between", "Eigen::Quaternion::FromTwoVectors(a, b)"}};
  }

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

}  // namespace orientcheck::backends
