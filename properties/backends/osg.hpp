// properties/backends/osg.hpp — OpenSceneGraph 3.6.5 (libopenscenegraph-dev, /usr/include/osg,
// libosg) as a backend of the catalogue.
//
// OSG's math is partly inline in its headers (cited as osg/Quat:line, osg/Matrixd:line, Debian
// 3.6.5+dfsg1-8) and partly compiled into libosg (Quat.cpp, Matrix_implementation.cpp, whose
// source Debian does not install). For the compiled functions the behaviour stated here was
// established by probing libosg.so with known inputs (a throwaway program, and the adapter test
// properties/tests/osg_adapter_test.cpp, which pins every one of these statements).
//
// OSG's conventions, and how they are mapped onto orient's (lib/README.md):
//  * scalar: osg::Quat::value_type is double (osg/Quat:35-39; OSG_USE_FLOAT_QUAT is NOT defined
//    in osg/Config:30). OSG has no float quaternion, so the backend exists for double only
//    (osg::Matrixf exists, but every quaternion function computes in double).
//  * argument and storage order: the constructor is Quat(x, y, z, w) (osg/Quat:48-54, `_v[0]=x
//    ... _v[3]=w`): real part LAST. The adapter uses only that constructor and the named accessors
//    x() y() z() w() (osg/Quat:169-172), so the order cannot leak.
//  * product: osg/Quat:202-208 `operator*(rhs)` with this = a, rhs = b computes
//      x = b.w a.x + b.x a.w + b.y a.z − b.z a.y,  y = b.w a.y − b.x a.z + b.y a.w + b.z a.x,
//      z = b.w a.z + b.x a.y − b.y a.x + b.z a.w,  w = b.w a.w − b.x a.x − b.y a.y − b.z a.z,
//    which is, term for term, the Hamilton product b·a (Hamilton (b·a).x = b.w a.x + b.x a.w +
//    b.y a.z − b.z a.y, and so on). So OSG's `a * b` means "a, then b" — the row-vector order
//    of OSG's matrices (v' = v·M1·M2) — and the Hamilton product a·b of the contract (b applied
//    first) is OSG's `b * a`: multiply(a, b) calls osg `to_osg(b) * to_osg(a)`. OSG's units are
//    Hamilton: osg i*j = Hamilton j·i = −k, i.e. Hamilton i·j = k is osg j*i.
//  * vector rotation: osg/Quat:385-395 `q * Vec3d` is v + 2w(u × v) + 2u × (u × v) ("nVidia SDK
//    implementation"), the ACTIVE rotation of v by q (the closed form of the Hamilton q·(0,v)·q⁻¹
//    for unit q) — the same as orient::rotate, despite OSG's reversed product.
//  * matrices: osg::Matrixd is 4×4, `operator()(row, col)` is `_mat[row][col]` (osg/Matrixd:53-54),
//    and OSG multiplies ROW vectors: `v * M` (osg/Matrixd:798, preMult, osg/Matrixd:626-632) is
//    v'_c = Σ_r v_r M(r, c). Matrixd::makeRotate(Quat) fills the upper 3×3 with the TRANSPOSE of
//    orient's matrix_from_quat (probed: M(0, 1) = 2(xy + wz) = orient m(1, 0); M(c, r) agrees with
//    orient m(r, c) to 6e-17 on an asymmetric rotation, M(r, c) differs by 1.1). Hence the
//    conversion below: orient m(r, c) ↔ osg M(c, r), the last row and column (0, 0, 0, 1). With
//    it, orient's column-vector m·v is OSG's v * M, and orient's product a·b (b first) is OSG's
//    M_b * M_a (Matrixd::operator*, osg/Matrixd:399-404, mult() is the plain row-by-column
//    product of the stored arrays, probed).
//  * axis-angle: Quat::makeRotate(angle, Vec3d) (Quat.cpp) is (cos θ/2, sin θ/2 · axis/|axis|):
//    it NORMALIZES the axis (and gives the identity for |axis| < 1e-7). getRotate(angle, Vec3d)
//    returns angle = 2·atan2(|v|, w) ∈ [0, 2π] and axis v/|v| WITHOUT flipping for w < 0 (probed:
//    −(90° about z) gives 270° about −z), and (0, (0, 0, 1)) for the identity.
//  * Euler: Quat::makeRotate(θ1, axis1, θ2, axis2, θ3, axis3) (osg/Quat:339-341, Quat.cpp) is
//    orient's EXTRINSIC axis1-axis2-axis3 with the angles in that order (see euler_conventions()
//    for how this was established). OSG has no Euler decomposition (no from_quat).
//  * slerp: Quat::slerp(t, from, to) (osg/Quat:367-369: "As t goes from 0 to 1, the Quat object
//    goes from 'from' to 'to'") negates `to` when the dot product is negative (shortest path), and
//    for 1 − |p·q| ≤ 1e-5 (rotations closer than ~9e-3 rad) blends (1 − t)p + t q WITHOUT
//    normalizing (probed: at 0.0089 rad the midpoint has norm 1 − 2.5e-6).
//  * rotation between vectors: Quat::makeRotate(Vec3d, Vec3d) (osg/Quat:343-354) is the half-way
//    formula; probed: it normalizes an input only when its squared length differs from 1 by more
//    than about 1e-7, it divides the second vector by the FIRST one's length when the two squared
//    lengths agree to about 1e-7 (absolute: any two vectors shorter than ~3e-4 — (1e-4, 0, 0) to
//    (0, 1e-5, 0) gives an 11° turn instead of 90°), and for 1 + cos < 1e-7 returns a half turn
//    about an axis orthogonal to the first vector.
//  * nearest rotation: Matrixd::decompose(translation, rotation, scale, so) (osg/Matrixd:133-137,
//    "decompose the matrix into translation, rotation, scale and scale orientation", Matrix_
//    implementation.cpp with Shoemake's polar decomposition, MatrixDecomposition.cpp, in double)
//    returns the rotation of the polar decomposition, which for det > 0 is the nearest rotation in
//    the Frobenius norm (probed: 3e-16 from orient::nearest_rotation for R·(I + S), 2e-16 on a
//    general matrix of det 13); mapped as nearest_rotation, its quaternion turned back into a
//    matrix by Matrixd::makeRotate(Quat) (the library's to_matrix). The translation, scale and
//    scale orientation are dropped.
// Capabilities OSG lacks are not defined, so their properties are n/a: normalize (osg::Quat has
// length() but no normalization), rotation vectors (no log/exp), transforms
// (orient::Transform has no counterpart in OSG's math; PositionAttitudeTransform is a scene-graph
// node), and orient's bad-input behaviour.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <osg/Matrixd>
#include <osg/Quat>
#include <osg/Vec3d>
#include <osg/Version>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace osg_detail {

/// orient (w, x, y, z) → osg::Quat(x, y, z, w) (osg/Quat:48: the real part last).
inline osg::Quat to_osg(const Quat<double>& q) { return osg::Quat(q.x, q.y, q.z, q.w); }
/// osg → orient through the named accessors (osg/Quat:169-172), never _v[] or operator[].
inline Quat<double> from_osg(const osg::Quat& q) { return Quat<double>{q.w(), q.x(), q.y(), q.z()}; }
inline osg::Vec3d to_osg(const Vec3<double>& v) { return osg::Vec3d(v.x, v.y, v.z); }
inline Vec3<double> from_osg(const osg::Vec3d& v) { return Vec3<double>{v.x(), v.y(), v.z()}; }

/// orient's m(r, c) (column vectors) → osg M(c, r) (row vectors): the same linear map written
/// for v * M. The fourth row and column are those of the identity.
inline osg::Matrixd to_osg(const Mat3<double>& m) {
  osg::Matrixd o;  // identity (osg/Matrixd: the default constructor calls makeIdentity)
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) o(c, r) = m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return o;
}
/// The upper 3×3 of an osg matrix, transposed back to orient's column-vector layout.
inline Mat3<double> from_osg(const osg::Matrixd& o) {
  Mat3<double> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = o(c, r);
  return m;
}

/// The unit vector of orient's axis.
inline osg::Vec3d unit(orient::Axis a) {
  return osg::Vec3d(a == orient::Axis::x ? 1.0 : 0.0, a == orient::Axis::y ? 1.0 : 0.0, a == orient::Axis::z ? 1.0 : 0.0);
}

}  // namespace osg_detail

/// OSG has double quaternions only (osg/Quat:35-39): the backend is a template, like the others,
/// but only OsgBackend<double> exists.
template <class T>
struct OsgBackend {
  static_assert(std::is_same_v<T, osg::Quat::value_type>, "OSG computes quaternions in double only");
  using scalar = T;
  static constexpr std::string_view name = "osg";
  /// osgGetVersion() (osg/Version:54): the version of the libosg actually linked, "3.6.5".
  static std::string version() { return std::string(osgGetVersion()); }

  // osg/Quat:202-208: osg `b * a` is, term for term, the Hamilton product a·b (header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return osg_detail::from_osg(osg_detail::to_osg(b) * osg_detail::to_osg(a));
  }
  // osg/Quat:310-313 conj(): (−x, −y, −z, w).
  static Quat<T> conjugate(const Quat<T>& q) { return osg_detail::from_osg(osg_detail::to_osg(q).conj()); }
  // osg/Quat:316-319 inverse(): conj() / length2(), for any nonzero q (Inf/NaN for zero).
  static Quat<T> inverse(const Quat<T>& q) { return osg_detail::from_osg(osg_detail::to_osg(q).inverse()); }
  // osg/Quat:385-395 operator*(Vec3d): active rotation (closed form), assumes a unit q.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    return osg_detail::from_osg(osg::Vec3d(osg_detail::to_osg(q) * osg_detail::to_osg(p)));
  }
  // The Hamilton sandwich q·(0, p)·q⁻¹ with OSG's own product and inverse(): by the product rule
  // above, Hamilton x·y is osg y * x, so q·P·q⁻¹ = osg q.inverse() * (P * q).
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    const osg::Quat o = osg_detail::to_osg(q);
    const osg::Quat pure(p.x, p.y, p.z, 0.0);
    const osg::Quat r = o.inverse() * (pure * o);
    return Vec3<T>{r.x(), r.y(), r.z()};
  }
  // Matrixd::makeRotate(const Quat&) (osg/Matrixd:118, Matrix_implementation.cpp): the transpose
  // of orient's matrix in osg's storage (header comment); probed: it divides by |q|² (q = (2, 0,
  // 0, 0) gives the identity) and gives a zero 3×3 for the zero quaternion.
  static Mat3<T> to_matrix(const Quat<T>& q) {
    osg::Matrixd m;
    m.makeRotate(osg_detail::to_osg(q));
    return osg_detail::from_osg(m);
  }
  // Matrixd::getRotate() (osg/Matrixd:340, Matrix_implementation.cpp): Shepperd-style branch on
  // the largest of trace and diagonal of the upper 3×3 (it does not remove a scale: probed).
  static Quat<T> from_matrix(const Mat3<T>& m) { return osg_detail::from_osg(osg_detail::to_osg(m).getRotate()); }
  // Matrixd::operator*(Matrixd) (osg/Matrixd:399-404): osg M_b * M_a is orient's a·b (b first).
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return osg_detail::from_osg(osg::Matrixd(osg_detail::to_osg(b) * osg_detail::to_osg(a)));
  }
  // operator*(Vec3d, Matrixd) (osg/Matrixd:798-800) = preMult (osg/Matrixd:626-632): the row vector
  // v * M, which is orient's m·v; its homogeneous divisor is exactly 1 for our matrices.
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    return osg_detail::from_osg(osg::Vec3d(osg_detail::to_osg(v) * osg_detail::to_osg(a)));
  }
  // Quat::makeRotate(angle, const Vec3d&) (osg/Quat:334, Quat.cpp): (cos θ/2, sin θ/2 · axis/|axis|).
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    osg::Quat q;
    q.makeRotate(angle, osg_detail::to_osg(axis));
    return osg_detail::from_osg(q);
  }
  // Quat::getRotate(angle, Vec3d&) (osg/Quat:365, Quat.cpp): angle 2·atan2(|v|, w) ∈ [0, 2π], axis
  // v/|v| (not flipped for w < 0), (0, 0, 1) for the identity.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    T angle = 0;
    osg::Vec3d axis;
    osg_detail::to_osg(q).getRotate(angle, axis);
    return AxisAngle<T>{osg_detail::from_osg(axis), angle};
  }
  // Quat::makeRotate(const Vec3d& vec1, const Vec3d& vec2) (osg/Quat:349-354, Quat.cpp): the
  // rotation taking the direction of vec1 to that of vec2; it normalizes its inputs itself
  // (when |v|² is not within 1e-7 of 1). makeRotate_original (osg/Quat:356, the older
  // acos/cross-product version) is not mapped: the catalogue has one rotation_between slot and
  // makeRotate is the one OSG's own code and users call.
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    osg::Quat q;
    q.makeRotate(osg_detail::to_osg(a), osg_detail::to_osg(b));
    return osg_detail::from_osg(q);
  }
  // Matrixd::orthoNormalize(const Matrixd&) (osg/Matrixd:251-252, "ortho-normalize the 3x3
  // rotation & scale matrix"). Probed: it rescales each column of osg's stored 3×3 (a ROW of
  // orient's matrix) to unit length and does not orthogonalize; mapped as the library's only
  // orthonormalization, so that what it does shows in the Gram-Schmidt laws.
  static Mat3<T> orthonormalize(const Mat3<T>& m) {
    osg::Matrixd o;
    o.orthoNormalize(osg_detail::to_osg(m));
    return osg_detail::from_osg(o);
  }

  // Matrixd::decompose(Vec3d& translation, Quat& rotation, Vec3d& scale, Quat& so) (osg/Matrixd:134,
  // polar decomposition: see the header comment), then Matrixd::makeRotate(rotation).
  static Mat3<T> nearest_rotation(const Mat3<T>& m) {
    osg::Vec3d translation, scale;
    osg::Quat rotation, scale_orientation;
    osg_detail::to_osg(m).decompose(translation, rotation, scale, scale_orientation);
    osg::Matrixd r;
    r.makeRotate(rotation);
    return osg_detail::from_osg(r);
  }

  static std::vector<EulerConvention<T>> euler_conventions();
  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The OSG function behind each capability (Euler conventions and interpolators carry their own).
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "osg::Quat::operator*(Quat) called as b * a (OSG's product is reversed: a * b = Hamilton b·a)"},
            {"conjugate", "osg::Quat::conj()"},
            {"inverse", "osg::Quat::inverse()"},
            {"rotate", "osg::Quat::operator*(Vec3d)"},
            {"rotate_sandwich", "osg::Quat::operator*(Quat), osg::Quat::inverse() (q^-1 * (p * q))"},
            {"to_matrix", "osg::Matrixd::makeRotate(Quat) (upper 3x3, transposed: row vectors)"},
            {"from_matrix", "osg::Matrixd::getRotate() (of the transposed matrix)"},
            {"matrix_multiply", "osg::Matrixd::operator*(Matrixd) called as Mb * Ma (row vectors)"},
            {"matrix_apply", "osg::operator*(Vec3d, Matrixd) (preMult, row vector)"},
            {"from_axis_angle", "osg::Quat::makeRotate(angle, Vec3d)"},
            {"to_axis_angle", "osg::Quat::getRotate(angle, Vec3d)"},
            {"rotation_between", "osg::Quat::makeRotate(Vec3d, Vec3d)"},
            {"orthonormalize", "osg::Matrixd::orthoNormalize(Matrixd) (of the transposed matrix)"},
            {"nearest_rotation",
             "osg::Matrixd::decompose(translation, rotation, scale, so) (of the transposed matrix), "
             "osg::Matrixd::makeRotate(rotation)"}};
  }

  /// The conventions OSG documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Considered (paths relative to /usr/include/osg) and not declared: getRotate(angle,
  /// Vec3d) ("Return the angle and vector represented by the quaternion.", Quat:364: its angle in
  /// [0, 2pi] and the (0, 0, 1) axis of the identity were probed, not documented); inverse()
  /// ("Multiplicative inverse method: q^(-1) = q^*/(q.q^*)", Quat:315: a true inverse);
  /// makeRotate(Vec3d, Vec3d) ("Watch out for the two special cases of when the vectors are
  /// co-incident or opposite in direction.", Quat:352-353: the result for them is not stated).
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
};

// Euler conventions: Quat::makeRotate(θ1, axis1, θ2, axis2, θ3, axis3) for the 12 valid axis
// orderings (consecutive axes distinct). Established numerically (50 random angle triples in
// [−3, 3] for each ordering, compared with orient::quat_from_euler for all 24 orient sequences and
// all 6 angle permutations; agreement to 1e-12 in angle_between): for every ordering a1-a2-a3
// exactly two (sequence, permutation) pairs match, orient's EXTRINSIC a1-a2-a3 with the angles in
// the given order, and (by construction the same rotation) intrinsic a3-a2-a1 with the angles
// reversed. This matches the product rule above: makeRotate composes osg q1*q2*q3 (Quat.cpp), which
// is Hamilton q3·q2·q1 — q1 applied first, about the fixed axes. The axes are passed as the unit
// vectors of orient's axes. OSG has no decomposition back into angles, so from_quat is empty and
// no range or lock flag is claimed.
template <class T>
std::vector<EulerConvention<T>> OsgBackend<T>::euler_conventions() {
  std::vector<EulerConvention<T>> out;
  for (const EulerSequence& s : orient::all_euler_sequences) {
    if (s.frame != orient::Frame::extrinsic) continue;
    EulerConvention<T> c;
    c.sequence = s;
    c.functions = "osg::Quat::makeRotate(angle1, axis1, angle2, axis2, angle3, axis3)";
    c.to_quat = [s](const EulerAngles<T>& e) {
      osg::Quat q;
      q.makeRotate(e[0], osg_detail::unit(s.first), e[1], osg_detail::unit(s.second), e[2], osg_detail::unit(s.third));
      return osg_detail::from_osg(q);
    };
    c.canonical_ranges = false;  // no from_quat: nothing to be in range
    c.reports_gimbal_lock = false;
    out.push_back(std::move(c));
  }
  return out;
}

// The one interpolator: Quat::slerp(t, from, to) (osg/Quat:367-369, Quat.cpp). Probed: it flips
// `to` when from·to < 0 (shortest path: toward −(90° about z) the midpoint is +45° about z) and
// blends without normalizing when 1 − |from·to| <= 1e-5. It is documented as "Spherical Linear
// Interpolation", so it is held to exact slerp (rounding only) and unit norm: the near-parallel
// branch shows in those laws.
template <class T>
std::vector<Interpolator<T>> OsgBackend<T>::interpolators() {
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = "osg::Quat::slerp(t, from, to)";
  m.traits = InterpolatorTraits{};  // unit, shortest path, symmetric, monotone, endpoints
  m.traits.exact_slerp = true;
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    osg::Quat r;
    r.slerp(t, osg_detail::to_osg(p), osg_detail::to_osg(q));
    return osg_detail::from_osg(r);
  };
  return {m};
}

// Every public function of OSG's math (osg/Quat, osg/Matrixd, osg/Matrixf) that takes or returns a
// rotation (backend.hpp, ApiFunction), read from the installed headers (paths under /usr/include),
// plus the scene-graph and animation classes that carry a rotation. Several Matrixd functions are
// compiled into libosg (source not installed) and documented nowhere as calling the Quat ones; their
// "same code" reasons were checked bit for bit (osg_adapter_test, MatrixFormsAreTheQuatFunctions).
template <class T>
std::vector<ApiFunction> OsgBackend<T>::api_functions() {
  const std::string q = "osg/Quat:";
  const std::string m = "osg/Matrixd:";
  const std::string float_vec =
      "the Vec3f overload of the Vec3d one: the same double quaternion code with float vectors in and out; the "
      "backend is double (osg::Quat is double only)";
  std::vector<ApiFunction> v{
      {"osg::Quat::Quat(value_type x, y, z, w)", q + "48", "",
       "the component constructor: the adapter's conversion into OSG, used by every capability"},
      {"osg::Quat::Quat(value_type angle, const Vec3d& axis)", q + "76", "",
       "calls makeRotate(angle, axis) (osg/Quat:78): same code as from_axis_angle"},
      {"osg::Quat::Quat(angle1, const Vec3d& axis1, angle2, axis2, angle3, axis3)", q + "88", "",
       "calls makeRotate(angle1, axis1, ...) (osg/Quat:91-92): same code as the Euler conventions"},
      {"osg::Quat::Quat(value_type angle, const Vec3f& axis), Quat(angle1, const Vec3f& axis1, ...)", q + "72", "",
       float_vec},
      {"osg::Quat::set(const Matrixd& matrix)", q + "154", "",
       "Quat.cpp: *this = matrix.getRotate() (checked bit for bit in the adapter test): same code as from_matrix"},
      {"osg::Quat::set(const Matrixf& matrix)", q + "152", "", "the Matrixf twin of set(const Matrixd&)"},
      {"osg::Quat::get(Matrixd& matrix)", q + "158", "",
       "Quat.cpp: matrix.makeRotate(*this) (checked bit for bit in the adapter test): same code as to_matrix"},
      {"osg::Quat::get(Matrixf& matrix)", q + "156", "", "the Matrixf twin of get(Matrixd&)"},
      {"osg::Quat::zeroRotation()", q + "175", "",
       "an exact comparison with (0, 0, 0, 1) (osg/Quat:175): no capability"},
      {"osg::Quat::operator*(value_type), operator*=(value_type), operator/(value_type), operator+, operator-",
       q + "186", "", "linear quaternion arithmetic, not a rotation operation: no capability"},
      {"osg::Quat::operator*(const Quat& rhs)", q + "202", "multiply", ""},
      {"osg::Quat::operator*=(const Quat& rhs)", q + "211", "",
       "in-place twin of operator*(rhs), the same formula (osg/Quat:213-216)"},
      {"osg::Quat::operator/(const Quat& denom)", q + "244", "",
       "(*this) * denom.inverse() (osg/Quat:246): multiply and inverse, both mapped"},
      {"osg::Quat::operator/=(const Quat& denom)", q + "250", "", "in-place twin of operator/(denom)"},
      {"osg::Quat::operator-()", q + "292", "", "negation, the same rotation: no capability"},
      {"osg::Quat::length(), length2()", q + "298", "",
       "the norm; no capability (OSG has no normalization, so normalize is n/a)"},
      {"osg::Quat::conj()", q + "310", "conjugate", ""},
      {"osg::Quat::inverse()", q + "316", "inverse", ""},
      {"osg::Quat::makeRotate(value_type angle, value_type x, value_type y, value_type z)", q + "331", "",
       "the scalar-axis overload of makeRotate(angle, const Vec3d&) (Quat.cpp), same formula"},
      {"osg::Quat::makeRotate(value_type angle, const Vec3f& vec)", q + "333", "", float_vec},
      {"osg::Quat::makeRotate(value_type angle, const Vec3d& vec)", q + "334", "from_axis_angle", ""},
      {"osg::Quat::makeRotate(angle1, const Vec3f& axis1, angle2, axis2, angle3, axis3)", q + "336", "", float_vec},
      {"osg::Quat::makeRotate(const Vec3f& vec1, const Vec3f& vec2)", q + "348", "", float_vec},
      {"osg::Quat::makeRotate(const Vec3d& vec1, const Vec3d& vec2)", q + "354", "rotation_between", ""},
      {"osg::Quat::makeRotate_original(const Vec3d& vec1, const Vec3d& vec2)", q + "356", "",
       "the older acos/cross-product version of makeRotate(vec1, vec2): a second function for rotation_between, "
       "whose primary is makeRotate (the one OSG's own code calls)"},
      {"osg::Quat::getRotate(value_type& angle, value_type& x, value_type& y, value_type& z)", q + "359", "",
       "the scalar-axis overload of getRotate(angle, Vec3d&) (Quat.cpp), same formula"},
      {"osg::Quat::getRotate(value_type& angle, Vec3f& vec)", q + "362", "", float_vec},
      {"osg::Quat::getRotate(value_type& angle, Vec3d& vec)", q + "365", "to_axis_angle", ""},
      {"osg::Quat::slerp(value_type t, const Quat& from, const Quat& to)", q + "369", "interpolate[slerp]", ""},
      {"osg::Quat::operator*(const Vec3f& v)", q + "372", "",
       "the float twin of operator*(const Vec3d&), computed in float (Vec3f arithmetic, osg/Quat:372-382); the "
       "backend is double (osg::Quat is double only)"},
      {"osg::Quat::operator*(const Vec3d& v)", q + "385", "rotate", ""},
      {"osg::Matrixd::Matrixd(const Quat& quat)", m + "38", "",
       "calls makeRotate(quat) (osg/Matrixd:38): same code as to_matrix"},
      {"osg::Matrixd::makeRotate(const Vec3d& from, const Vec3d& to), makeRotate(const Vec3f&, const Vec3f&)",
       m + "114", "",
       "Quat::makeRotate(from, to), then makeRotate(Quat) (checked bit for bit in the adapter test): "
       "rotation_between and to_matrix, both mapped"},
      {"osg::Matrixd::makeRotate(value_type angle, const Vec3d& axis), (angle, const Vec3f&), (angle, x, y, z)",
       m + "116", "",
       "Quat::makeRotate(angle, axis), then makeRotate(Quat) (checked bit for bit in the adapter test): "
       "from_axis_angle and to_matrix, both mapped"},
      {"osg::Matrixd::makeRotate(const Quat&)", m + "118", "to_matrix", ""},
      {"osg::Matrixd::makeRotate(angle1, const Vec3d& axis1, angle2, axis2, angle3, axis3) (and Vec3f)", m + "122",
       "",
       "Quat::makeRotate(angle1, axis1, ...), then makeRotate(Quat) (checked bit for bit in the adapter test): "
       "the Euler conventions and to_matrix, all mapped"},
      {"osg::Matrixd::decompose(Vec3f& translation, Quat& rotation, Vec3f& scale, Quat& so)", m + "128", "",
       "the Vec3f overload of decompose(Vec3d&, ...); same polar decomposition"},
      {"osg::Matrixd::decompose(Vec3d& translation, Quat& rotation, Vec3d& scale, Quat& so)", m + "134",
       "nearest_rotation", ""},
      {"osg::Matrixd::makeLookAt(const Vec3d& eye, const Vec3d& center, const Vec3d& up)", m + "218", "",
       "a gluLookAt view matrix (osg/Matrixd:215-217): no look-at capability in backend.hpp"},
      {"osg::Matrixd::getLookAt(Vec3d& eye, Vec3d& center, Vec3d& up, lookDistance) (and Vec3f)", m + "229", "",
       "the inverse of makeLookAt: no look-at capability in backend.hpp"},
      {"osg::Matrixd::invert(const Matrixd&), invert_4x3, invert_4x4, inverse(const Matrixd&)", m + "233", "",
       "a general 4x4 (or affine 4x3) inverse: no capability inverts a matrix"},
      {"osg::Matrixd::orthoNormalize(const Matrixd& rhs)", m + "252", "orthonormalize", ""},
      {"osg::Matrixd::rotate(...) (static, 7 overloads: from/to, angle/axis, three angles, Quat)", m + "262", "",
       "static wrappers that construct a Matrixd and call the matching makeRotate (osg/Matrixd:485-533)"},
      {"osg::Matrixd::orthoNormal(const Matrixd& matrix)", m + "275", "",
       "static wrapper of orthoNormalize (osg/Matrixd:543-547)"},
      {"osg::Matrixd::lookAt(const Vec3d& eye, const Vec3d& center, const Vec3d& up) (static, and Vec3f)", m + "313",
       "", "static wrapper of makeLookAt (osg/Matrixd:593-599)"},
      {"osg::Matrixd::preMult(const Vec3d& v), preMult(const Vec3f&)", m + "318", "",
       "the row-vector product v * M that operator*(Vec3d, Matrixd) calls (osg/Matrixd:798-800): same code as "
       "matrix_apply"},
      {"osg::Matrixd::postMult(const Vec3d& v), postMult(const Vec3f&), operator*(const Vec3d&) (and Vec3f)",
       m + "320", "",
       "the column-vector product M * v, which with OSG's row-vector layout applies the INVERSE rotation; the "
       "primary apply is v * M (matrix_apply)"},
      {"osg::Matrixd::set(const Quat& q) (deprecated)", m + "331", "", "calls makeRotate(q) (osg/Matrixd:331)"},
      {"osg::Matrixd::get(Quat& q) (deprecated)", m + "332", "", "calls getRotate() (osg/Matrixd:332)"},
      {"osg::Matrixd::setRotate(const Quat& q)", m + "335", "",
       "sets the upper 3x3 and keeps the translation; makeRotate(Quat) is makeIdentity + setRotate "
       "(Matrix_implementation.cpp), so same code as to_matrix"},
      {"osg::Matrixd::getRotate()", m + "340", "from_matrix", ""},
      {"osg::Matrixd::transform3x3(const Vec3d& v, const Matrixd& m) (static, and the Vec3f/(m, v) overloads)",
       m + "359", "",
       "the upper 3x3 of preMult (v * M) or postMult (M * v) without the homogeneous divide (osg/Matrixd:665-689): "
       "same sums as matrix_apply"},
      {"osg::Matrixd::mult(const Matrixd&, const Matrixd&), preMult(const Matrixd&), postMult(const Matrixd&)",
       m + "368", "",
       "what operator*(Matrixd) calls (osg/Matrixd:399-404: r.mult(*this, m)): same code as matrix_multiply"},
      {"osg::Matrixd::preMultRotate(const Quat& q), postMultRotate(const Quat& q)", m + "387", "",
       "setRotate(q) then preMult/postMult (osg/Matrixd:775-791): to_matrix and matrix_multiply code"},
      {"osg::Matrixd::operator*=(const Matrixd&)", m + "391", "", "in-place postMult: same code as matrix_multiply"},
      {"osg::Matrixd::operator*(const Matrixd& m)", m + "399", "matrix_multiply", ""},
      {"osg::operator*(const Vec3d& v, const Matrixd& m)", m + "798", "matrix_apply", ""},
      {"osg::operator*(const Vec3f& v, const Matrixd& m)", m + "793", "",
       "the Vec3f overload of operator*(Vec3d, Matrixd): preMult(Vec3f), the same products in float"},
      {"osg::Matrixf (every rotation function of Matrixd, in float storage)", "osg/Matrixf:26", "",
       "the float-storage twin of Matrixd with the same member functions (rotations still go through the double "
       "osg::Quat); the backend is double"},
      {"osg::PositionAttitudeTransform::setAttitude(const Quat&), getAttitude()",
       "osg/PositionAttitudeTransform:50", "", "stores the quaternion in a scene-graph node: needs a scene graph"},
      {"osg::AutoTransform::setRotation(const Quat&), getRotation()", "osg/AutoTransform:47", "",
       "stores the quaternion in a scene-graph node: needs a scene graph"},
      {"osgAnimation::TemplateSphericalLinearInterpolator::getValue(keyframes, time, result)",
       "osgAnimation/Interpolator:123", "",
       "keyframe interpolation of an animation channel by Quat::slerp (osgAnimation/Interpolator:140): same code "
       "as interpolate[slerp], and needs a keyframe container"},
  };
  // One function, twelve conventions (one per valid axis triple): one entry each, so that every
  // convention of euler_conventions() is claimed.
  for (const EulerSequence& s : orient::all_euler_sequences) {
    if (s.frame != orient::Frame::extrinsic) continue;
    const std::string n(orient::name(s));
    v.push_back({"osg::Quat::makeRotate(angle1, const Vec3d& axis1, angle2, axis2, angle3, axis3) with axes " +
                     n.substr(n.size() - 3),
                 q + "339", "euler.to_quat[" + n + "]", ""});
  }
  return v;
}

}  // namespace orientcheck::backends
