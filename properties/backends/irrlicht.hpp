// properties/backends/irrlicht.hpp — Irrlicht 1.8.5 core math (libirrlicht-dev, /usr/include/irrlicht)
// as a backend of the catalogue.
//
// The rotation code is header-only: core::quaternion (irrlicht/quaternion.h), core::CMatrix4<T>
// (irrlicht/matrix4.h, `typedef CMatrix4<f32> matrix4`, matrix4.h:2235) and core::vector3d<T>
// (irrlicht/vector3d.h). Nothing is linked. Paths below are relative to /usr/include; every
// statement was also pinned numerically by properties/tests/irrlicht_adapter_test.cpp.
//
// Precision. core::quaternion is f32 only (quaternion.h:179-182 `f32 X; ... f32 W;`), and so is
// every function taking a quaternion (getMatrix fills a matrix4 = CMatrix4<f32>). CMatrix4<f64>
// compiles, but its rotation API is not double: rotateVect / inverseRotateVect / buildRotateFromTo
// take core::vector3df (float), interpolate takes `f32 time` (matrix4.h:311), getScale (used by
// getRotationDegrees) calls sqrtf (matrix4.h:807), and there is no double quaternion to convert
// it to or from. A double backend could only hold matrix products, so the backend exists for
// float only (IrrlichtBackend<float>).
//
// Conventions of Irrlicht, and how they are mapped onto orient's (lib/README.md):
//  * Quaternion argument and storage order: `quaternion(f32 x, f32 y, f32 z, f32 w)`
//    (irrlicht/quaternion.h:34), members X, Y, Z ("vectorial (imaginary) part") and W ("real
//    part") (quaternion.h:179-182): real part LAST. The adapter uses only that constructor and
//    the named members.
//  * Product: quaternion.h:294-304 `operator*(other)` with this = a, other = b computes
//      W = b.W a.W − b.X a.X − b.Y a.Y − b.Z a.Z,  X = b.W a.X + b.X a.W + b.Y a.Z − b.Z a.Y, ...
//    which is, term for term, the Hamilton product b·a. So Irrlicht's `a * b` means "a, then b"
//    (irr i*j = −k, pinned), and the contract's Hamilton a·b (b applied first) is Irrlicht's
//    `b * a`: multiply(a, b) calls `to_irr(b) * to_irr(a)`. Note that quaternion.h:325-328
//    `operator*=(other)` is `*this = other * (*this)`, i.e. `a *= b` is Hamilton a·b — the
//    OPPOSITE order of `a * b` (pinned in the unit test; listed in api_functions()).
//  * Vector rotation: quaternion.h:634-646 `operator*(const vector3df&)` is v + 2W(u × v) +
//    2u × (u × v) ("nVidia SDK implementation"): the ACTIVE rotation of v, as orient::rotate.
//  * Matrices: CMatrix4 is "a D3D style matrix, row major with translations in the 4th row"
//    (matrix4.h:43), `operator()(row, col)` is M[row * 4 + col] (matrix4.h:69-78), and vectors are
//    ROW vectors: rotateVect (matrix4.h:1111-1116) is out.X = in.X M[0] + in.Y M[4] + in.Z M[8].
//    quaternion::getMatrix (quaternion.h:349-373) stores M[1] = 2XY + 2ZW, which is orient's
//    m(1, 0). Hence orient's column-vector m(r, c) = Irrlicht M[4c + r] (= M(c, r)); with it,
//    rotateVect(getMatrix(q)) = q * v = orient::rotate(q, v) (pinned). The matrix product
//    `a * b` (matrix4.h:705-739, documented "Calculate other*this", matrix4.h:136) stores S_b·S_a
//    in Irrlicht's row layout, which is orient's A·B: matrix `a * b` applies b FIRST — the
//    opposite of the quaternion product's order, so getMatrix(p * q) = getMatrix(q) * getMatrix(p)
//    (pinned).
//  * Inverse: quaternion.h:437-442 makeInverse() negates X, Y, Z: the CONJUGATE, although it is
//    documented "Inverts this quaternion" (quaternion.h:131), so a true inverse only of a unit
//    quaternion. It is mapped as `inverse` (its name; the inverse laws for non-unit q show the
//    difference) and, since it is exactly the conjugate, also as `conjugate` (Irrlicht has no
//    function of that name).
//  * normalize() (quaternion.h:510-519): returns *this when X²+Y²+Z²+W² == 1, else multiplies by
//    reciprocal_squareroot(n) = 1/sqrtf(n) (irrMath.h:503, IRRLICHT_FAST_MATH is not defined,
//    IrrCompileConfig.h:659); no zero guard.
//  * Axis–angle: fromAngleAxis(angle, axis) (quaternion.h:563-572, "Axis must be unit length",
//    quaternion.h:159) is (cos θ/2, sin θ/2 · axis); toAngleAxis (quaternion.h:575-594) returns
//    angle = 2 acosf(W) ∈ [0, 2π] with axis v/|v| (not flipped for W < 0), and angle 0 with axis
//    (0, 1, 0) when |v| <= ROUNDING_ERROR_f32 = 1e-6 (irrMath.h:49, 276) or |W| > 1.
//  * Matrix → quaternion: quaternion(const matrix4&) → operator=(matrix4) (quaternion.h:234-289):
//    branches on m[0] + m[5] + m[10] + 1 > 0 (trace > −1, not on the largest of trace and
//    diagonal), then normalize().
//  * Two vectors: rotationFromTo(from, to) (quaternion.h:658-689, "Based on Stan Melax's article"):
//    normalizes copies of both, the half-way formula; d >= 1 gives the identity, d <= −1 a half
//    turn about x × v0 (or y × v0).
//  * Euler: see euler_conventions(). Angles are radians except where a name says Degrees.
//  * Interpolation: see interpolators().
// Capabilities Irrlicht lacks are not defined (n/a): rotation vectors (no exp/log), nearest
// rotation and orthonormalization of a matrix, transforms (orient::Transform's uniform scale and
// quaternion have no counterpart; matrix4 is a general 4×4), matrix interpolation by axis–angle,
// keyframe sign alignment, rotate_sandwich (no second vector-rotation path in the library: the
// catalogue's sandwich law builds it from multiply and conjugate), and orient's bad-input behaviour.
#pragma once

#include <irrlicht/IrrCompileConfig.h>
#include <irrlicht/irrMath.h>
#include <irrlicht/matrix4.h>
#include <irrlicht/quaternion.h>
#include <irrlicht/vector3d.h>

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <orient/interpolate.hpp>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace irrlicht_detail {

/// orient (w, x, y, z) → quaternion(x, y, z, w) (quaternion.h:34: the real part last).
inline irr::core::quaternion to_irr(const Quat<float>& q) { return irr::core::quaternion(q.x, q.y, q.z, q.w); }
/// quaternion → orient through the named members (quaternion.h:179-182).
inline Quat<float> from_irr(const irr::core::quaternion& q) { return Quat<float>{q.W, q.X, q.Y, q.Z}; }
inline irr::core::vector3df to_irr(const Vec3<float>& v) { return irr::core::vector3df(v.x, v.y, v.z); }
inline Vec3<float> from_irr(const irr::core::vector3df& v) { return Vec3<float>{v.X, v.Y, v.Z}; }

/// orient's column-vector m(r, c) → Irrlicht's row-vector M[4c + r] (the same linear map written
/// for rotateVect); the 4th row and column are the identity's.
inline irr::core::matrix4 to_irr(const Mat3<float>& m) {
  irr::core::matrix4 o;  // EM4CONST_IDENTITY (matrix4.h:62, the default)
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) o[static_cast<irr::u32>(4 * c + r)] = m.m[r][c];
  return o;
}
/// The rotation block of an Irrlicht matrix, back in orient's layout.
inline Mat3<float> from_irr(const irr::core::matrix4& o) {
  Mat3<float> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = o[static_cast<irr::u32>(4 * c + r)];
  return m;
}

/// Degrees (getRotationDegrees) → radians with Irrlicht's own double constant DEGTORAD64
/// (irrMath.h:80), rounded once to float: a unit conversion, no rotation arithmetic.
inline float radians(float degrees) { return static_cast<float>(static_cast<double>(degrees) * irr::core::DEGTORAD64); }

}  // namespace irrlicht_detail

/// Irrlicht's quaternion is f32 only (see the header comment): only IrrlichtBackend<float> exists.
template <class T>
struct IrrlichtBackend {
  static_assert(std::is_same_v<T, irr::f32>, "Irrlicht's quaternion computes in f32 only (quaternion.h:179-182)");
  using scalar = T;
  static constexpr std::string_view name = "irrlicht";
  /// IrrCompileConfig.h:9-11 IRRLICHT_VERSION_MAJOR / MINOR / REVISION ("1.8.5").
  static std::string version() {
    return std::to_string(IRRLICHT_VERSION_MAJOR) + "." + std::to_string(IRRLICHT_VERSION_MINOR) + "." +
           std::to_string(IRRLICHT_VERSION_REVISION);
  }

  // quaternion.h:294 operator*: Irrlicht `b * a` is, term for term, Hamilton a·b (header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return irrlicht_detail::from_irr(irrlicht_detail::to_irr(b) * irrlicht_detail::to_irr(a));
  }
  // quaternion.h:438 makeInverse(): negates X, Y, Z — the conjugate (header comment).
  static Quat<T> conjugate(const Quat<T>& q) {
    irr::core::quaternion i = irrlicht_detail::to_irr(q);
    return irrlicht_detail::from_irr(i.makeInverse());
  }
  static Quat<T> inverse(const Quat<T>& q) {
    irr::core::quaternion i = irrlicht_detail::to_irr(q);
    return irrlicht_detail::from_irr(i.makeInverse());
  }
  // quaternion.h:510 normalize(): *this * 1/sqrtf(|q|²), unchanged when |q|² == 1.
  static Quat<T> normalize(const Quat<T>& q) {
    irr::core::quaternion n = irrlicht_detail::to_irr(q);
    return irrlicht_detail::from_irr(n.normalize());
  }
  // quaternion.h:634 operator*(vector3df): the active rotation (closed form), assumes a unit q.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return irrlicht_detail::from_irr(irrlicht_detail::to_irr(q) * irrlicht_detail::to_irr(p));
  }
  // quaternion.h:338 getMatrix() (row-vector layout, converted: header comment).
  static Mat3<T> to_matrix(const Quat<T>& q) { return irrlicht_detail::from_irr(irrlicht_detail::to_irr(q).getMatrix()); }
  // quaternion.h:201 quaternion(const matrix4&) = operator=(matrix4) (quaternion.h:234).
  static Quat<T> from_matrix(const Mat3<T>& m) {
    return irrlicht_detail::from_irr(irr::core::quaternion(irrlicht_detail::to_irr(m)));
  }
  // matrix4.h:705 operator*(CMatrix4): Irrlicht a * b is orient's A·B (b applied first).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return irrlicht_detail::from_irr(irrlicht_detail::to_irr(a) * irrlicht_detail::to_irr(b));
  }
  // matrix4.h:1111 rotateVect(out, in): the row vector in·M, orient's m·v.
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    irr::core::vector3df out;
    irrlicht_detail::to_irr(a).rotateVect(out, irrlicht_detail::to_irr(v));
    return irrlicht_detail::from_irr(out);
  }
  // quaternion.h:563 fromAngleAxis(angle, axis): (cos θ/2, sin θ/2 · axis), axis assumed unit.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    irr::core::quaternion q;
    return irrlicht_detail::from_irr(q.fromAngleAxis(angle, irrlicht_detail::to_irr(axis)));
  }
  // quaternion.h:575 toAngleAxis(angle, axis): 2 acosf(W) ∈ [0, 2π], v/|v|; (0, (0, 1, 0)) for |v| <= 1e-6.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    T angle = 0;
    irr::core::vector3df axis;
    irrlicht_detail::to_irr(q).toAngleAxis(angle, axis);
    return AxisAngle<T>{irrlicht_detail::from_irr(axis), angle};
  }
  // quaternion.h:658 rotationFromTo(from, to): normalizes its copies itself (no pre-processing here).
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    irr::core::quaternion q;
    return irrlicht_detail::from_irr(q.rotationFromTo(irrlicht_detail::to_irr(a), irrlicht_detail::to_irr(b)));
  }
  // matrix4.h:1859 interpolate(b, time): M + (b.M − M)·time entry by entry (slide 13's lerp).
  static Mat3<T> lerp_matrices(const Mat3<T>& a, const Mat3<T>& b, const T& t) {
    return irrlicht_detail::from_irr(irrlicht_detail::to_irr(a).interpolate(irrlicht_detail::to_irr(b), t));
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The Irrlicht function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "irr::core::quaternion::operator*(quaternion) called as b * a (Irrlicht's a * b = Hamilton b·a)"},
            {"conjugate", "irr::core::quaternion::makeInverse() (negates X, Y, Z)"},
            {"inverse", "irr::core::quaternion::makeInverse() (returns the conjugate)"},
            {"normalize", "irr::core::quaternion::normalize()"},
            {"rotate", "irr::core::quaternion::operator*(vector3df)"},
            {"to_matrix", "irr::core::quaternion::getMatrix() (row-vector layout, converted)"},
            {"from_matrix", "irr::core::quaternion(const matrix4&) (operator=(matrix4))"},
            {"matrix_multiply", "irr::core::matrix4::operator*(matrix4) (\"other*this\" in row layout = A·B)"},
            {"matrix_apply", "irr::core::matrix4::rotateVect(out, in) (row vector)"},
            {"from_axis_angle", "irr::core::quaternion::fromAngleAxis(angle, axis)"},
            {"to_axis_angle", "irr::core::quaternion::toAngleAxis(angle, axis)"},
            {"rotation_between", "irr::core::quaternion::rotationFromTo(from, to)"},
            {"lerp_matrices", "irr::core::matrix4::interpolate(b, time)"}};
  }

  /// The conventions Irrlicht documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Considered (paths relative to /usr/include/irrlicht) and not declared: toAngleAxis
  /// ("Fills an angle (radians) around an axis (unit vector)", quaternion.h:166: its [0, 2π] angle
  /// and the (0, 1, 0) axis of the identity are not documented); makeInverse ("Inverts this
  /// quaternion", quaternion.h:131: the conjugate is not documented); getRotationDegrees ("it does
  /// not necessarily return the *same* Euler angles as those set by setRotationDegrees(), but the
  /// rotation will be equivalent", matrix4.h:856-858: documented, but its convention is listed with
  /// canonical_ranges = false, so no range law applies to it, and a key "euler.ranges[extrinsic xyz]"
  /// would also cover quaternion::toEuler, which has the same orient name and documents nothing);
  /// setRotationAxisRadians ("assuming left handed rotation", matrix4.h:188: not wrapped; measured
  /// to be the same matrix as getMatrix(fromAngleAxis), pinned in the unit test).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
};

// Euler conventions. Each mapping was established numerically (throwaway program: 30 random angle
// triples in (−1.4, 1.4)³, against all 24 orient sequences × 6 angle permutations; the only matches,
// to 2.3e-7 in float, are the one listed and its twin intrinsic z-y-x with the angles reversed) and
// is pinned by the unit test on a known rotation:
//  * quaternion::set(x, y, z) (quaternion.h:457-484, "Sets new quaternion based on euler angles
//    (radians)"; also the constructors quaternion(x, y, z) and quaternion(vector3df)) computes in
//    f64 and normalizes: R = Rz(z)·Ry(y)·Rx(x), orient's EXTRINSIC x-y-z with (x, y, z). Its
//    inverse quaternion::toEuler(vector3df&) (quaternion.h:596-631) uses atan2 for X and Z and
//    asin(clamp(2(YW − XZ))) for Y (orient's ranges), but within 1e-6 of |2(YW − XZ)| = 1 it sets
//    Y = ±π/2, X = 0, Z = ∓2 atan2(X, W) (which can leave (−π, π]); canonical_ranges is claimed so
//    that the laws show it. No lock flag.
//  * matrix4::setRotationRadians(vector3d) (matrix4.h:825-852) is the same R = Rz(z)·Ry(y)·Rx(x)
//    (its rows in Irrlicht's layout are orient's columns): EXTRINSIC x-y-z with (X, Y, Z); the
//    quaternion is taken by quaternion(const matrix4&), the library's own conversion (from_matrix).
//    Its getter matrix4::getRotationDegrees() (matrix4.h:860-912) divides by getScale(), takes Y =
//    −asin(m[2]) and atan2 for X and Z (X = 0 when cos Y is within 1e-6 of 0), and returns DEGREES
//    shifted into [0, 360) ("fix values that get below zero"): converted to radians by the adapter
//    (irrlicht_detail::radians), in [0, 2π) — canonical_ranges = false (documented, matrix4.h:856-858).
//    The quaternion goes to a matrix by quaternion::getMatrix (to_matrix).
// Not conventions: setInverseRotationRadians (matrix4.h:917-944) is the TRANSPOSE of
// setRotationRadians, i.e. the rotation (Rz Ry Rx)⁻¹ = Rx(−x) Ry(−y) Rz(−z) — no orient sequence
// with the angles as given (listed in api_functions(), pinned in the unit test); the Degrees
// variants are degrees wrappers (matrix4.h:813-822).
template <class T>
std::vector<EulerConvention<T>> IrrlichtBackend<T>::euler_conventions() {
  namespace id = irrlicht_detail;
  using orient::Axis;
  std::vector<EulerConvention<T>> out;
  {
    EulerConvention<T> c;
    c.sequence = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
    c.functions = "irr::core::quaternion::set(x, y, z), irr::core::quaternion::toEuler(vector3df&)";
    c.to_quat = [](const EulerAngles<T>& a) {
      irr::core::quaternion q;
      return id::from_irr(q.set(a[0], a[1], a[2]));
    };
    c.from_quat = [](const Quat<T>& q) {
      irr::core::vector3df e;
      id::to_irr(q).toEuler(e);
      return EulerAngles<T>{{e.X, e.Y, e.Z}};
    };
    c.canonical_ranges = true;
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  {
    EulerConvention<T> c;
    c.sequence = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
    c.functions =
        "irr::core::matrix4::setRotationRadians(vector3df) + quaternion(const matrix4&), "
        "quaternion::getMatrix() + matrix4::getRotationDegrees() (degrees in [0, 360), converted to radians)";
    c.to_quat = [](const EulerAngles<T>& a) {
      irr::core::matrix4 m;
      m.setRotationRadians(irr::core::vector3df(a[0], a[1], a[2]));
      return id::from_irr(irr::core::quaternion(m));
    };
    c.from_quat = [](const Quat<T>& q) {
      const irr::core::vector3df d = id::to_irr(q).getMatrix().getRotationDegrees();
      return EulerAngles<T>{{id::radians(d.X), id::radians(d.Y), id::radians(d.Z)}};
    };
    c.canonical_ranges = false;  // [0, 2π) by design (matrix4.h:906-909), documented at matrix4.h:856-858
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// Interpolators (quaternion.h):
//  * slerp(q1, q2, time, threshold = .05f) (quaternion.h:531-552; doc quaternion.h:143-156: "Set
//    this quaternion to the result of the spherical interpolation between two quaternions", the
//    threshold "To avoid inaccuracies at the end (time=1) the interpolation switches to linear
//    interpolation at some point ... Everything from 1-threshold up will be linear
//    interpolation"). The code negates q1 (not q2) when q1·q2 < 0 (shortest path), and compares
//    the threshold with the DOT PRODUCT, not with time: for |q1·q2| > 0.95 (rotations closer than
//    2 acos 0.95 ≈ 36°) it returns lerp(q1, q2, time), NOT normalized, for every time; otherwise
//    the slerp weights sin((1 − t)θ)/sin θ, sin(tθ)/sin θ. Wrapped with the default threshold
//    (what scene-node animation calls) and held to what its name and doc promise: exact slerp and
//    unit norm, shortest path. The lerp branch shows in those laws. (threshold 0 would divide
//    0 by sin 0 = 0 for q1 = q2: NaN; pinned in the unit test, not wrapped: same function.)
//  * lerp(q1, q2, time) (quaternion.h:523-527): q1 (1 − time) + q2 time, not normalized, no sign
//    flip. Its exact-arithmetic counterpart is orient::lerp with Path::as_given (the same formula).
template <class T>
std::vector<Interpolator<T>> IrrlichtBackend<T>::interpolators() {
  namespace id = irrlicht_detail;
  std::vector<Interpolator<T>> v;
  {
    Interpolator<T> m;
    m.name = "slerp";
    m.functions = "irr::core::quaternion::slerp(q1, q2, time, threshold = .05f)";
    m.traits = InterpolatorTraits{};
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      irr::core::quaternion r;
      return id::from_irr(r.slerp(id::to_irr(p), id::to_irr(q), t));
    };
    v.push_back(std::move(m));
  }
  {
    Interpolator<T> m;
    m.name = "lerp";
    m.functions = "irr::core::quaternion::lerp(q1, q2, time)";
    m.traits = InterpolatorTraits{};
    m.traits.normalizes = false;
    m.traits.shortest_path = false;
    m.traits.linear_blend = true;
    m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
      irr::core::quaternion r;
      return id::from_irr(r.lerp(id::to_irr(p), id::to_irr(q), t));
    };
    m.exact = [](const Quat<ReferenceFor<T>>& p, const Quat<ReferenceFor<T>>& q, const ReferenceFor<T>& t) {
      return orient::lerp(p, q, t, orient::Path::as_given);
    };
    v.push_back(std::move(m));
  }
  return v;
}

// Every public function of Irrlicht that takes or returns a rotation, read from the installed
// headers (paths under /usr/include, Irrlicht 1.8.5): wrapped by a capability, or listed with the
// reason no law can check it (backend.hpp, ApiFunction).
template <class T>
std::vector<ApiFunction> IrrlichtBackend<T>::api_functions() {
  const std::string q = "irrlicht/quaternion.h:", m = "irrlicht/matrix4.h:", v = "irrlicht/vector3d.h:";
  return {
      // ---- core::quaternion ----
      {"irr::core::quaternion()", q + "31", "", "the identity constant (0, 0, 0, 1): no input to check a law on"},
      {"irr::core::quaternion(x, y, z, w) / set(x, y, z, w) (2 functions)", q + "34", "",
       "the (x, y, z, w) constructor and setter: the adapter's conversion into Irrlicht, exercised by every capability"},
      {"irr::core::quaternion(x, y, z) / quaternion(const vector3df&) / set(const vector3df&) (3 functions)", q + "37",
       "", "Euler constructors and setter that call set(x, y, z) (quaternion.h:189, 196, 489): the same code as "
           "euler.to_quat[extrinsic xyz]"},
      {"irr::core::quaternion::set(x, y, z)", q + "86", "euler.to_quat[extrinsic xyz]", ""},
      {"irr::core::quaternion::toEuler", q + "170", "euler.from_quat[extrinsic xyz]", ""},
      {"irr::core::quaternion(const matrix4&)", q + "44", "from_matrix", ""},
      {"irr::core::quaternion::operator=(const matrix4&)", q + "58", "",
       "the assignment the matrix constructor calls (quaternion.h:203 is (*this) = mat): the same code as from_matrix"},
      {"irr::core::quaternion::operator== / operator!= / equals (3 functions)", q + "48", "",
       "comparisons of components, no rotation arithmetic"},
      {"irr::core::quaternion::operator=(const quaternion&) / set(const quaternion&) (2 functions)", q + "54", "",
       "copies, no rotation arithmetic"},
      {"irr::core::quaternion::operator+", q + "62", "",
       "component-wise sum (used by lerp and slerp): no capability of the contract"},
      {"irr::core::quaternion::operator*(const quaternion&)", q + "65", "multiply", ""},
      {"irr::core::quaternion::operator*(f32) / operator*=(f32) (2 functions)", q + "68", "",
       "scaling by a scalar: no capability of the contract"},
      {"irr::core::quaternion::operator*(const vector3df&)", q + "74", "rotate", ""},
      {"irr::core::quaternion::operator*=(const quaternion&)", q + "77", "",
       "*this = other * (*this) (quaternion.h:327): the same formula as operator*, with the factors swapped, so "
       "a *= b is Hamilton a·b while a * b is Hamilton b·a (pinned in the unit test)"},
      {"irr::core::quaternion::dotProduct", q + "80", "", "the 4-vector dot product: no capability of the contract"},
      {"irr::core::quaternion::normalize", q + "99", "normalize", ""},
      {"irr::core::quaternion::getMatrix()", q + "103", "to_matrix", ""},
      {"irr::core::quaternion::getMatrix(matrix4&, const vector3df& translation)", q + "107", "",
       "the overload getMatrix() calls (quaternion.h:341), with a translation row: the same code as to_matrix"},
      {"irr::core::quaternion::getMatrixCenter", q + "126", "",
       "getMatrix's rotation block followed by setRotationCenter (a pivot translation): no capability (orient's "
       "Transform has no pivot)"},
      {"irr::core::quaternion::getMatrix_transposed", q + "129", "",
       "the transpose of getMatrix (quaternion.h:411-434): the matrix of the inverse rotation in Irrlicht's row "
       "layout (pinned in the unit test); the contract has one to_matrix"},
      {"irr::core::quaternion::makeInverse", q + "132", "inverse", ""},
      {"irr::core::quaternion::lerp", q + "141", "interpolate[lerp]", ""},
      {"irr::core::quaternion::slerp (threshold argument)", q + "155", "interpolate[slerp]", ""},
      {"irr::core::quaternion::fromAngleAxis", q + "164", "from_axis_angle", ""},
      {"irr::core::quaternion::toAngleAxis", q + "167", "to_axis_angle", ""},
      {"irr::core::quaternion::makeIdentity", q + "173", "", "sets the identity constant: no input to check a law on"},
      {"irr::core::quaternion::rotationFromTo", q + "176", "rotation_between", ""},
      // ---- core::CMatrix4<T> (matrix4 = CMatrix4<f32>) ----
      {"irr::core::CMatrix4::operator*(const CMatrix4&)", m + "137", "matrix_multiply", ""},
      {"irr::core::CMatrix4::operator*=(const CMatrix4&) / setbyproduct / setbyproduct_nocheck (3 functions)",
       m + "141", "",
       "operator*= is setbyproduct_nocheck(copy of *this, other) (matrix4.h:644-645): the same products, in the "
       "same order, as operator* (matrix_multiply)"},
      {"irr::core::CMatrix4::setRotationRadians", m + "171", "euler.to_quat[extrinsic xyz #2]", ""},
      {"irr::core::CMatrix4::setRotationDegrees", m + "174", "",
       "degrees wrapper of setRotationRadians (matrix4.h:815: rotation * DEGTORAD)"},
      {"irr::core::CMatrix4::getRotationDegrees", m + "178", "euler.from_quat[extrinsic xyz #2]", ""},
      {"irr::core::CMatrix4::setInverseRotationRadians", m + "182", "",
       "the transpose of setRotationRadians (matrix4.h:917-944): Rx(-x) Ry(-y) Rz(-z), no orient Euler sequence "
       "with the angles as given (pinned in the unit test against the transpose)"},
      {"irr::core::CMatrix4::setInverseRotationDegrees", m + "186", "",
       "degrees wrapper of setInverseRotationRadians (matrix4.h:821)"},
      {"irr::core::CMatrix4::setRotationAxisRadians", m + "190", "",
       "axis-angle to matrix, a second from_axis_angle (quaternion::fromAngleAxis is wrapped): pinned in the "
       "unit test to equal getMatrix(fromAngleAxis) despite its \"left handed\" comment"},
      {"irr::core::CMatrix4::getScale", m + "199", "",
       "the column norms (used by getRotationDegrees to divide out a scale): no capability of the contract"},
      {"irr::core::CMatrix4::isOrthogonal", m + "156", "",
       "a tolerance predicate on the 4x4 (matrix4.h:1038): no capability of the contract"},
      {"irr::core::CMatrix4::inverseRotateVect", m + "205", "",
       "the transposed 3x3 applied to a vector (matrix4.h:1128-1134): the inverse rotation for an orthonormal "
       "matrix; no capability (pinned in the unit test)"},
      {"irr::core::CMatrix4::rotateVect(out, in)", m + "211", "matrix_apply", ""},
      {"irr::core::CMatrix4::rotateVect(vect) / rotateVect(T* out, in) (2 overloads)", m + "208", "",
       "in-place and array twins of rotateVect(out, in) (matrix4.h:1101-1125): the same three dot products"},
      {"irr::core::CMatrix4::transformVect (3 overloads) / transformVec3", m + "217", "",
       "rotateVect's products plus the translation row M[12..14] (matrix4.h:1137-1175): for a rotation matrix "
       "(zero translation) the same code path as matrix_apply"},
      {"irr::core::CMatrix4::makeInverse / getInverse (2 functions)", m + "252", "",
       "the general 4x4 inverse by cofactors (matrix4.h:1309-1437): no capability of the contract (orient's "
       "Transform inverse needs a uniform scale and quaternion, which matrix4 does not carry)"},
      {"irr::core::CMatrix4::getInversePrimitive", m + "257", "",
       "inverse of a rotation + translation matrix by transposing (matrix4.h:1395): no capability of the contract"},
      {"irr::core::CMatrix4(other, EM4CONST_TRANSPOSED / EM4CONST_INVERSE / EM4CONST_INVERSE_TRANSPOSED)", m + "66",
       "", "constructors that call getTransposed / getInverse (matrix4.h:455-470): no capability of the contract"},
      {"irr::core::CMatrix4::getTransposed (2 overloads)", m + "314", "",
       "the transpose: no capability of the contract"},
      {"irr::core::CMatrix4::buildCameraLookAtMatrixLH / buildCameraLookAtMatrixRH (2 functions)", m + "286", "",
       "view (look-at) matrices with a position, LH or RH: no capability of the contract"},
      {"irr::core::CMatrix4::interpolate", m + "311", "lerp_matrices", ""},
      {"irr::core::CMatrix4::buildRotateFromTo", m + "323", "",
       "a second two-vector rotation, as a matrix (quaternion::rotationFromTo is wrapped); pinned in the unit test "
       "for x to y and for an antiparallel pair"},
      {"irr::core::CMatrix4::setRotationCenter", m + "329", "",
       "sets the translation row for a rotation about a pivot: no capability (orient's Transform has no pivot)"},
      {"irr::core::CMatrix4::buildAxisAlignedBillboard", m + "338", "",
       "a billboard rotation toward a camera position about a fixed axis: no capability of the contract"},
      {"irr::core::CMatrix4::buildTextureTransform / setTextureRotationCenter (2 functions)", m + "349", "",
       "2D texture-coordinate rotations: no 3D rotation"},
      // ---- core::vector3d<T> ----
      {"irr::core::vector3d::rotateXZBy / rotateXYBy / rotateYZBy (3 functions)", v + "200", "",
       "rotate this vector by degrees about one coordinate axis through a centre: no capability of the contract"},
      {"irr::core::vector3d::getHorizontalAngle", v + "301", "",
       "the pitch and yaw (degrees, roll 0) that turn +z to this direction: a direction-to-angles look-at, no "
       "capability of the contract"},
      {"irr::core::vector3d::getSphericalCoordinateAngles", v + "330", "",
       "spherical angles (degrees) of a direction: no rotation capability"},
      {"irr::core::vector3d::rotationToDirection", v + "357", "",
       "applies Euler angles in degrees to one vector (\"the same calculations as using a matrix\", vector3d.h:351): "
       "a vector, not a rotation, is returned; no capability"},
      // ---- scene graph and attributes (need an IrrlichtDevice) ----
      {"irr::scene::ISceneNode::setRotation / getRotation (2 functions)", "irrlicht/ISceneNode.h:488", "",
       "a scene node's Euler angles in degrees, turned into a matrix by setRotationDegrees (ISceneNode.h:207): needs "
       "a scene graph"},
      {"irr::io::IAttributes::addQuaternion / setAttribute(quaternion) / getAttributeAsQuaternion (5 functions)",
       "irrlicht/IAttributes.h:542", "", "serialization of a quaternion attribute: needs a device's attribute store"},
  };
}

}  // namespace orientcheck::backends
