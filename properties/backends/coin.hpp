// properties/backends/coin.hpp — Coin3D 4.0.0 (libcoin-dev, /usr/include/Inventor, libCoin) as a
// backend of the catalogue: the Open Inventor linear-algebra classes SbRotation / SbMatrix /
// SbVec3f (float) and SbDPRotation / SbDPMatrix / SbVec3d (double; SbDPRotation.h:81 `typedef
// SbDPRotation SbRotationd`).
//
// Every function is compiled into libCoin.so (the headers declare, they do not define, and Debian
// installs neither the sources nor the Doxygen documentation, which lives in the .cpp files). The
// behaviour stated here was therefore established by probing libCoin with known inputs (a throwaway
// program, then the adapter test properties/tests/coin_adapter_test.cpp, which pins every one of
// these statements); header lines (paths under /usr/include) are cited for the declarations. The two
// precisions are separate classes with separate symbols, so both backends live in one program.
//
// Coin's conventions, and how they are mapped onto orient's (lib/README.md):
//  * argument and storage order: SbRotation(q0, q1, q2, q3) (Inventor/SbRotation.h:49) and
//    getValue(q0, q1, q2, q3) (SbRotation.h:53) are (x, y, z, w): real part LAST (probed: 90° about
//    z stores (0, 0, 0.7071, 0.7071)). The adapter uses only that constructor and that getter.
//    The constructor NORMALIZES (probed: (0, 0, 0, 2) is stored as (0, 0, 0, 1); the zero
//    quaternion stays zero), so a Coin rotation cannot hold a non-unit quaternion: every capability
//    sees the normalized input (library behaviour, left visible to the laws).
//  * product: operator*(q1, q2) (SbRotation.h:71/90) is "q1, then q2" — Open Inventor's order (row
//    vectors): probed, Coin's i * j is −k (Hamilton j·i), and (x90 * z90) maps x to y (x90 first).
//    The contract's Hamilton a·b (b applied first) is Coin's `b * a`: multiply(a, b) calls
//    `to_coin(b) * to_coin(a)`. operator*= has the same order (probed: i *= j is −k too).
//  * vector rotation: multVec(src, dst) (SbRotation.h:72) is the ACTIVE rotation (probed: 90° about
//    z maps x to y), as orient::rotate.
//  * matrices: SbMatrix is 4×4, `operator[](i)` is row i (SbMatrix.h:109-110), and Coin multiplies
//    ROW vectors: multVecMatrix(src, dst) (SbMatrix.h:99) is src·M. getValue(SbMatrix&) (SbRotation.h:57)
//    stores the TRANSPOSE of orient's matrix_from_quat (probed: 90° about z has row 0 = (0, 1, 0),
//    the image of x). Hence orient's m(r, c) = Coin M[c][r], the fourth row and column the
//    identity's; with it orient's m·v is multVecMatrix, and orient's A·B (B first) is Coin's
//    M_B * M_A (operator*(m1, m2), SbMatrix.h:117: probed, Mx * Mz applies Mx first).
//  * axis–angle: SbRotation(axis, radians) (SbRotation.h:47) normalizes the axis (probed: axis (0, 0,
//    2) gives the unit result; a zero axis gives the NON-unit (0, 0, 0, cos θ/2)); getValue(axis,
//    radians) (SbRotation.h:56) returns the angle in [0, 2π] without flipping the axis for w < 0
//    (probed: −(90° about z) gives 270° about −z) and (0, 0, 1) for the identity.
//  * inverse(): SbRotation.h:59, the conjugate of the stored (unit) quaternion.
//  * rotation between vectors: SbRotation(rotateFrom, rotateTo) (SbRotation.h:51) normalizes both
//    (probed with (3, 0, 0) → (0, 5, 0)); antiparallel x → −x gives a half turn about z.
//  * transforms: SbMatrix::setTransform(t, r, s) (SbMatrix.h:80) builds "scale, then rotate, then
//    translate" for row vectors (probed: p ↦ s R p + t), multVecMatrix applies it to a point, the
//    product M_b * M_a composes (b first), inverse() (SbMatrix.h:66) inverts, and getTransform(t, r,
//    s, so) (SbMatrix.h:86-87) decomposes (s is a vector; for orient's uniform scale the adapter
//    keeps s[0]; so, the scale orientation, is dropped: any rotation is one for a uniform scale).
//  * nearest rotation: getTransform's r is the polar factor of the 3×3 part (probed: 2.2e-16 from
//    orient::nearest_rotation in double for a perturbation of 0.03), so nearest_rotation is getTransform
//    followed by getValue(SbMatrix&). SbMatrix::factor (SbMatrix.h:91), the documented-looking
//    polar decomposition, is a stub in this libCoin: it returns FALSE for a rotation matrix and
//    leaves its outputs unwritten (pinned in the unit test; listed in api_functions()).
// Coin has no Euler-angle functions in its Sb classes, no rotation vectors (exp/log), no normalize
// function (the constructor is mapped as `normalize`, being the one place Coin normalizes), no
// conjugate, no orthonormalization and no matrix interpolation: those are n/a.
#pragma once

#include <Inventor/C/basic.h>
#include <Inventor/SbDPMatrix.h>
#include <Inventor/SbDPRotation.h>
#include <Inventor/SbMatrix.h>
#include <Inventor/SbRotation.h>
#include <Inventor/SbVec3d.h>
#include <Inventor/SbVec3f.h>

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace coin_detail {

/// Coin's classes for one precision: SbRotation / SbMatrix / SbVec3f (float) or SbDPRotation /
/// SbDPMatrix / SbVec3d (double).
template <class T>
struct Types;
template <>
struct Types<float> {
  using Rot = SbRotation;
  using Mat = SbMatrix;
  using Vec = SbVec3f;
  static constexpr const char* rot = "SbRotation";
  static constexpr const char* mat = "SbMatrix";
};
template <>
struct Types<double> {
  using Rot = SbDPRotation;
  using Mat = SbDPMatrix;
  using Vec = SbVec3d;
  static constexpr const char* rot = "SbDPRotation";
  static constexpr const char* mat = "SbDPMatrix";
};

/// orient (w, x, y, z) → SbRotation(q0, q1, q2, q3) = (x, y, z, w) (SbRotation.h:49; it normalizes).
template <class T>
typename Types<T>::Rot to_coin(const Quat<T>& q) {
  return typename Types<T>::Rot(q.x, q.y, q.z, q.w);
}
/// getValue(q0, q1, q2, q3) (SbRotation.h:53) → orient (w, x, y, z).
template <class T>
Quat<T> from_coin(const typename Types<T>::Rot& r) {
  T x = 0, y = 0, z = 0, w = 0;
  r.getValue(x, y, z, w);
  return Quat<T>{w, x, y, z};
}
template <class T>
typename Types<T>::Vec to_coin(const Vec3<T>& v) {
  return typename Types<T>::Vec(v.x, v.y, v.z);
}
template <class T>
Vec3<T> from_coin_vec(const typename Types<T>::Vec& v) {
  return Vec3<T>{v[0], v[1], v[2]};
}
/// orient's column-vector m(r, c) → Coin's row-vector M[c][r]; the 4th row and column the identity's.
template <class T>
typename Types<T>::Mat to_coin(const Mat3<T>& m) {
  typename Types<T>::Mat o = Types<T>::Mat::identity();
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) o[static_cast<int>(c)][r] = m.m[r][c];
  return o;
}
/// The upper 3×3 of a Coin matrix, transposed back to orient's layout.
template <class T>
Mat3<T> from_coin_mat(const typename Types<T>::Mat& o) {
  Mat3<T> m;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m.m[r][c] = o[static_cast<int>(c)][r];
  return m;
}
/// setTransform(t, r, (s, s, s)) (SbMatrix.h:80): orient's s·R·p + t for row vectors.
template <class T>
typename Types<T>::Mat matrix_of(const Transform<T>& a) {
  typename Types<T>::Mat m;
  m.setTransform(to_coin(a.translation), to_coin(a.rotation), typename Types<T>::Vec(a.scale, a.scale, a.scale));
  return m;
}
/// getTransform(t, r, s, so) (SbMatrix.h:86): translation, rotation, and s[0] as the uniform scale.
template <class T>
Transform<T> decomposed(const typename Types<T>::Mat& m) {
  typename Types<T>::Vec t, s;
  typename Types<T>::Rot r, so;
  m.getTransform(t, r, s, so);
  Transform<T> out;
  out.translation = from_coin_vec<T>(t);
  out.rotation = from_coin<T>(r);
  out.scale = s[0];
  return out;
}

}  // namespace coin_detail

template <class T>
struct CoinBackend {
  static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                "Coin computes in float (SbRotation) or double (SbDPRotation) only");
  using scalar = T;
  using Rot = typename coin_detail::Types<T>::Rot;
  using Mat = typename coin_detail::Types<T>::Mat;
  using Vec = typename coin_detail::Types<T>::Vec;
  static constexpr std::string_view name = "coin";
  /// COIN_VERSION (Inventor/C/basic.h:217), "4.0.0".
  static std::string version() { return COIN_VERSION; }

  // operator*(q1, q2): Coin's b * a is Hamilton a·b (header comment).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    return coin_detail::from_coin<T>(coin_detail::to_coin(b) * coin_detail::to_coin(a));
  }
  // SbRotation::inverse() (SbRotation.h:59).
  static Quat<T> inverse(const Quat<T>& q) { return coin_detail::from_coin<T>(coin_detail::to_coin(q).inverse()); }
  // SbRotation(q0, q1, q2, q3) (SbRotation.h:49): the constructor normalizes (probed).
  static Quat<T> normalize(const Quat<T>& q) { return coin_detail::from_coin<T>(coin_detail::to_coin(q)); }
  // SbRotation::multVec (SbRotation.h:72): active rotation.
  static Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& p) {
    Vec dst;
    coin_detail::to_coin(q).multVec(coin_detail::to_coin(p), dst);
    return coin_detail::from_coin_vec<T>(dst);
  }
  // SbRotation::getValue(SbMatrix&) (SbRotation.h:57), transposed storage (header comment).
  static Mat3<T> to_matrix(const Quat<T>& q) {
    Mat m;
    coin_detail::to_coin(q).getValue(m);
    return coin_detail::from_coin_mat<T>(m);
  }
  // SbRotation(const SbMatrix&) (SbRotation.h:50).
  static Quat<T> from_matrix(const Mat3<T>& m) { return coin_detail::from_coin<T>(Rot(coin_detail::to_coin(m))); }
  // operator*(m1, m2) (SbMatrix.h:117) called as M_b * M_a: orient's A·B.
  static Mat3<T> matrix_multiply(const Mat3<T>& a, const Mat3<T>& b) {
    return coin_detail::from_coin_mat<T>(Mat(coin_detail::to_coin(b) * coin_detail::to_coin(a)));
  }
  // SbMatrix::multVecMatrix(src, dst) (SbMatrix.h:99): the row vector src·M, orient's m·v.
  static Vec3<T> matrix_apply(const Mat3<T>& a, const Vec3<T>& v) {
    Vec dst;
    coin_detail::to_coin(a).multVecMatrix(coin_detail::to_coin(v), dst);
    return coin_detail::from_coin_vec<T>(dst);
  }
  // SbRotation(axis, radians) (SbRotation.h:47): normalizes the axis.
  static Quat<T> from_axis_angle(const Vec3<T>& axis, const T& angle) {
    return coin_detail::from_coin<T>(Rot(coin_detail::to_coin(axis), angle));
  }
  // SbRotation::getValue(axis, radians) (SbRotation.h:56): angle in [0, 2π], (0, 0, 1) for the identity.
  static AxisAngle<T> to_axis_angle(const Quat<T>& q) {
    Vec axis;
    T angle = 0;
    coin_detail::to_coin(q).getValue(axis, angle);
    return AxisAngle<T>{coin_detail::from_coin_vec<T>(axis), angle};
  }
  // SbRotation(rotateFrom, rotateTo) (SbRotation.h:51): normalizes its inputs itself.
  static Quat<T> rotation_between(const Vec3<T>& a, const Vec3<T>& b) {
    return coin_detail::from_coin<T>(Rot(coin_detail::to_coin(a), coin_detail::to_coin(b)));
  }
  // SbMatrix::getTransform(t, r, s, so) (SbMatrix.h:86): r is the polar factor; back to a matrix by
  // SbRotation::getValue(SbMatrix&).
  static Mat3<T> nearest_rotation(const Mat3<T>& m) {
    Vec t, s;
    Rot r, so;
    coin_detail::to_coin(m).getTransform(t, r, s, so);
    Mat out;
    r.getValue(out);
    return coin_detail::from_coin_mat<T>(out);
  }
  // setTransform(t, r, s) + multVecMatrix (SbMatrix.h:80, 99).
  static Vec3<T> transform_apply(const Transform<T>& a, const Vec3<T>& p) {
    Vec dst;
    coin_detail::matrix_of(a).multVecMatrix(coin_detail::to_coin(p), dst);
    return coin_detail::from_coin_vec<T>(dst);
  }
  // M_b * M_a (row vectors: b applied first), then getTransform.
  static Transform<T> transform_compose(const Transform<T>& a, const Transform<T>& b) {
    return coin_detail::decomposed<T>(Mat(coin_detail::matrix_of(b) * coin_detail::matrix_of(a)));
  }
  // SbMatrix::inverse() (SbMatrix.h:66), then getTransform.
  static Transform<T> transform_inverse(const Transform<T>& a) {
    return coin_detail::decomposed<T>(coin_detail::matrix_of(a).inverse());
  }

  static std::vector<Interpolator<T>> interpolators();
  static std::vector<ApiFunction> api_functions();

  /// The Coin function behind each capability (the interpolator carries its own).
  static std::map<std::string, std::string> library_functions() {
    const std::string r = coin_detail::Types<T>::rot, m = coin_detail::Types<T>::mat;
    return {{"multiply", "operator*(const " + r + "&, const " + r + "&) called as b * a (Coin's a * b = Hamilton b·a)"},
            {"inverse", r + "::inverse()"},
            {"normalize", r + "(q0, q1, q2, q3) (the constructor normalizes)"},
            {"rotate", r + "::multVec(src, dst)"},
            {"to_matrix", r + "::getValue(" + m + "&) (row-vector layout, converted)"},
            {"from_matrix", r + "(const " + m + "&)"},
            {"matrix_multiply", "operator*(const " + m + "&, const " + m + "&) called as Mb * Ma (row vectors)"},
            {"matrix_apply", m + "::multVecMatrix(src, dst) (row vector)"},
            {"from_axis_angle", r + "(axis, radians)"},
            {"to_axis_angle", r + "::getValue(axis, radians)"},
            {"rotation_between", r + "(rotateFrom, rotateTo)"},
            {"nearest_rotation", m + "::getTransform(t, r, s, so) (r), " + r + "::getValue(" + m + "&)"},
            {"transform_apply", m + "::setTransform(t, r, s), " + m + "::multVecMatrix"},
            {"transform_compose", m + "::setTransform, operator*(Mb, Ma), " + m + "::getTransform (s[0])"},
            {"transform_inverse", m + "::setTransform, " + m + "::inverse(), " + m + "::getTransform (s[0])"}};
  }

  /// The conventions Coin documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none can be quoted. Coin's installed headers carry no documentation (its Doxygen comments are in
  /// the library's .cpp sources, which Debian does not install, and no libcoin-doc is installed), so
  /// the [0, 2π] angle of getValue(axis, radians), the (0, 0, 1) axis of the identity and the
  /// normalizing constructor are probed behaviour, not documented conventions: a difference they
  /// cause is left to the report.
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }
};

// The one interpolator: the static SbRotation::slerp(rot0, rot1, t) (SbRotation.h:75). Probed: it
// takes the short way (toward −(90° about z) the midpoint is +45° about z) and returns a unit
// quaternion (its inputs are unit by construction). It is "slerp", so it is held to exact slerp
// (rounding only) and to every law of a unit, shortest-path, symmetric, monotone method.
template <class T>
std::vector<Interpolator<T>> CoinBackend<T>::interpolators() {
  Interpolator<T> m;
  m.name = "slerp";
  m.functions = std::string(coin_detail::Types<T>::rot) + "::slerp(rot0, rot1, t)";
  m.traits = InterpolatorTraits{};
  m.traits.exact_slerp = true;
  m.fn = [](const Quat<T>& p, const Quat<T>& q, const T& t) {
    return coin_detail::from_coin<T>(Rot::slerp(coin_detail::to_coin(p), coin_detail::to_coin(q), t));
  };
  return {m};
}

// Every public function of Coin's Sb rotation and matrix classes (and the scene-graph functions that
// take or return a rotation), read from the installed headers (paths under /usr/include): wrapped by
// a capability, or listed with the reason no law can check it (backend.hpp, ApiFunction). The float
// backend lists SbRotation/SbMatrix, the double one SbDPRotation/SbDPMatrix, with their own lines.
template <class T>
std::vector<ApiFunction> CoinBackend<T>::api_functions() {
  constexpr bool f = std::is_same_v<T, float>;
  const std::string R = coin_detail::Types<T>::rot, M = coin_detail::Types<T>::mat;
  const std::string rh = f ? "Inventor/SbRotation.h:" : "Inventor/SbDPRotation.h:";
  const std::string mh = f ? "Inventor/SbMatrix.h:" : "Inventor/SbDPMatrix.h:";
  const auto rl = [&](int float_line, int double_line) { return rh + std::to_string(f ? float_line : double_line); };
  const auto ml = [&](int float_line, int double_line) { return mh + std::to_string(f ? float_line : double_line); };
  std::vector<ApiFunction> v = {
      // ---- SbRotation / SbDPRotation ----
      {R + "() / " + R + "::identity() (2 functions)", rl(46, 44), "",
       "the identity constant: no input to check a law on"},
      {R + "(axis, radians)", rl(47, 45), "from_axis_angle", ""},
      {R + "(const T q[4]) / setValue(const T q[4]) (2 functions)", rl(48, 46), "",
       "array forms of the (q0, q1, q2, q3) constructor: the same normalizing assignment"},
      {R + "(q0, q1, q2, q3)", rl(49, 47), "normalize", ""},
      {R + "::setValue(q0, q1, q2, q3)", rl(54, 52), "",
       "the assignment the (q0, q1, q2, q3) constructor performs (same normalization, pinned in the unit test)"},
      {R + "(const " + M + "&)", rl(50, 48), "from_matrix", ""},
      {R + "::setValue(const " + M + "&)", rl(61, 59), "", "the assignment behind the matrix constructor: same code as from_matrix"},
      {R + "(rotateFrom, rotateTo)", rl(51, 49), "rotation_between", ""},
      {R + "::setValue(rotateFrom, rotateTo)", rl(63, 61), "",
       "the assignment behind the two-vector constructor: same code as rotation_between"},
      {R + "::setValue(axis, radians)", rl(62, 60), "",
       "the assignment behind the axis-angle constructor: same code as from_axis_angle"},
      {R + "::getValue() (const T*)", rl(52, 50), "", "the stored (x, y, z, w) array: a storage accessor"},
      {R + "::getValue(q0, q1, q2, q3)", rl(53, 51), "",
       "the (x, y, z, w) getter: the adapter's conversion out of Coin, exercised by every capability"},
      {R + "::getValue(axis, radians)", rl(56, 54), "to_axis_angle", ""},
      {R + "::getValue(" + M + "&)", rl(57, 55), "to_matrix", ""},
      {R + "::invert", rl(58, 56), "", "in-place twin of inverse() (pinned equal in the unit test)"},
      {R + "::inverse", rl(59, 57), "inverse", ""},
      {"operator*(const " + R + "&, const " + R + "&)", rl(71, 76), "multiply", ""},
      {R + "::operator*=(const " + R + "&)", rl(64, 72), "",
       "operator*= of multiply: the same order as operator* (pinned in the unit test)"},
      {R + "::operator*=(scalar)", rl(65, 73), "", "scales the stored components: no capability of the contract"},
      {"operator== / operator!= / " + R + "::equals (3 functions)", rl(66, 74), "",
       "comparisons of components, no rotation arithmetic"},
      {R + "::multVec", rl(72, 63), "rotate", ""},
      {R + "::scaleAngle", rl(74, 65), "",
       "q^s of one rotation (the angle times s about the same axis, pinned in the unit test): a power, not an "
       "interpolator of (p, q, t)"},
      {R + "::slerp (static)", rl(75, 66), "interpolate[slerp]", ""},
      {R + "::print", rl(82, 70), "", "text output, no rotation arithmetic"},
      // ---- SbMatrix / SbDPMatrix ----
      {M + "::setRotate", ml(65, 65), "",
       "the matrix of a rotation, the same matrix as " + R + "::getValue(" + M + "&) (pinned equal in the unit test)"},
      {M + "::operator=(const " + R + "&)", ml(114, 113), "", "assignment form of setRotate: the same matrix"},
      {M + "::inverse", ml(66, 66), "transform_inverse", ""},
      {M + "::det3 (2 overloads) / det4", ml(67, 67), "", "determinants: no capability of the contract"},
      {M + "::setTransform(t, r, s)", ml(80, 80), "transform_apply", ""},
      {M + "::setTransform(t, r, s, so) / setTransform(t, r, s, so, center) (2 overloads)", ml(81, 81), "",
       "with a scale orientation and a centre: orient's Transform has a uniform scale and no pivot"},
      {M + "::getTransform(t, r, s, so)", ml(86, 86), "transform_compose", ""},
      {M + "::getTransform(t, r, s, so, center)", ml(88, 88), "",
       "the decomposition about a centre: orient's Transform has no pivot (the 4-argument form is wrapped)"},
      {M + "::factor", ml(91, 91), "",
       "a stub in libCoin 4.0.0: returns FALSE for a rotation matrix and leaves its outputs unwritten (pinned in "
       "the unit test); getTransform's polar factor is mapped as nearest_rotation"},
      {M + "::transpose", ml(95, 95), "", "the transpose: no capability of the contract"},
      {"operator*(const " + M + "&, const " + M + "&)", ml(117, 116), "matrix_multiply", ""},
      {M + "::multRight / multLeft / operator*= (3 functions)", ml(96, 96), "",
       "in-place products: multRight(m) and *= are this * m, multLeft(m) is m * this, the operator* code"},
      {M + "::multVecMatrix(src, dst)", ml(99, 99), "matrix_apply", ""},
      {M + "::multMatrixVec", ml(98, 98), "",
       "the column-vector product with the stored matrix, i.e. the inverse rotation in Coin's row layout (pinned in "
       "the unit test); the contract has one matrix_apply"},
      {M + "::multDirMatrix", ml(100, 100), "",
       "multVecMatrix without translation (for directions): the same products for a rotation matrix"},
      {M + "::multVecMatrix(SbVec4, SbVec4) / multLineMatrix (2 functions)", ml(102, 102), "",
       "homogeneous and line forms of multVecMatrix: no further capability"},
      {M + "::setScale / setTranslate (3 functions)", ml(77, 77), "", "scale and translation only: no rotation"},
      {M + "::makeIdentity / identity (2 functions)", ml(64, 64), "", "the identity constant"},
      {M + "::LUDecomposition / LUBackSubstitution (2 functions)", ml(93, 93), "",
       "linear solves used by inverse(): no capability of the contract"},
      {M + "::getValue / setValue / operator[] / operator= / equals (element access, 10 functions)", ml(62, 62), "",
       "element access and copies: the adapter's conversions"},
      // ---- view volume and scene graph (need a scene, a camera or SoDB::init) ----
      {std::string(f ? "SbViewVolume" : "SbDPViewVolume") + "::getAlignRotation / rotateCamera (2 functions)",
       f ? "Inventor/SbViewVolume.h:68" : "Inventor/SbDPViewVolume.h:67", "",
       "a camera's view volume alignment and rotation: needs a view volume, no capability of the contract"},
  };
  if (f) {
    v.push_back({"SbRotation::operator[]", rl(68, 0), "", "component accessor (the stored (x, y, z, w))"});
    v.push_back({"SbRotation::toString / fromString (2 functions)", rl(79, 0), "", "text (de)serialization"});
    v.push_back({"SbMatrix::setValue(const SbDPMatrix&) / SbDPMatrix(const SbMatrix&)", ml(60, 0), "",
                 "precision conversions between the float and double classes"});
    v.push_back({"SoTransform::pointAt / getRotationSpaceMatrix / multLeft / multRight / combineLeft / "
                 "combineRight / setMatrix / recenter (8 functions)",
                 "Inventor/nodes/SoTransform.h:58", "", "a scene-graph node's fields: needs SoDB::init and a scene graph"});
    v.push_back({"SoCamera::pointAt (2 overloads) and its orientation field", "Inventor/nodes/SoCamera.h:92", "",
                 "a camera node: needs SoDB::init and a scene graph"});
    v.push_back({"SoRotationXYZ::getRotation", "Inventor/nodes/SoRotationXYZ.h:60", "",
                 "a node's axis + angle fields as an SbRotation: needs SoDB::init (the SbRotation(axis, radians) "
                 "constructor is wrapped)"});
    v.push_back({"SbSphereProjector / SbCylinderProjector (and their subclasses)::getRotation, projectAndGetRotation",
                 "Inventor/projectors/SbSphereProjector.h:40", "",
                 "virtual-trackball rotations from 2D mouse positions: need a view volume and working space"});
  }
  return v;
}

}  // namespace orientcheck::backends
