// properties/backends/boost_quaternion.hpp — Boost.Math's quaternion (Boost 1.74, libboost-dev,
// <boost/math/quaternion.hpp>, header-only) as a backend of the catalogue.
//
// boost::math::quaternion<T> is a template on any real type; the catalogue is instantiated for
// float and double (src/catalogue_boost_quaternion_<type>.cpp). Boost's quaternion is an
// algebra type, not a rotation type: it has the product, conjugate, division, norms and the
// transcendental functions, and no vector rotation, matrices, axis-angle, Euler angles, log or
// slerp. Line numbers are those of /usr/include/boost/math/quaternion.hpp in Boost 1.74.
//
// Boost's conventions, mapped onto orient's (lib/README.md):
//   * components: the constructor quaternion(requested_a, requested_b, requested_c,
//     requested_d) (quaternion.hpp:89-98) stores a, b, c, d; a is the real part — real() returns
//     a (:155-158), unreal() is (0, b, c, d) (:160-163), and R_component_1..4 return a, b, c, d
//     (:165-183). So (a, b, c, d) = orient's (w, x, y, z), real part first; the adapter
//     constructs with (w, x, y, z) and reads R_component_1..4 by name.
//   * product: operator*(quaternion, quaternion) (:538) is operator*= (:401-411), which computes
//     (a ar − b br − c cr − d dr, a br + b ar + c dr − d cr, a cr − b dr + c ar + d br,
//     a dr + b cr − c br + d ar): the Hamilton product, i·j = k; `a * b` is a·b in the usual
//     order, so multiply(a, b) = a * b applies b first when used as a rotation, as orient.
//   * division: operator/(quaternion, quaternion) (:577) is operator/= (:426-437), the RIGHT
//     quotient a·b⁻¹ = a·conj(b)/(ar² + br² + cr² + dr²) (expanded: its components are those of
//     a·conj(b), divided by the unscaled sum of squares); 1/q (:554) is quaternion(1)/q = q⁻¹.
//     The sum of squares is not scaled, so it overflows for |q| above about sqrt(max) and
//     underflows below sqrt(min): Boost's behaviour, not worked around.
//   * norms: abs(q) (:976-1005) is the Euclidean length |q|, computed with overflow protection
//     (scaled by mixam = 1/sup(q), the largest component); for a nonzero q whose largest
//     component is below 1/max (subnormal: < 2^-128 in float, < 2^-1024 in double) 1/sup(q)
//     overflows to Inf and abs returns 0·Inf = NaN — Boost's behaviour, not worked around (it
//     reaches normalize and exp); norm(q) (:1008-1014, "This is the Cayley norm, not the
//     Euclidean norm") is real(q·conj(q)) = |q|², the SQUARED length. The adapter normalizes with
//     abs, never with norm.
//   * exp (:1134-1150): exp(q) = e^a·(cos|v|, sinc_pi(|v|)·v) with |v| = abs(unreal(q)) and
//     boost::math::sinc_pi (special_functions/sinc.hpp:42-55: sin(x)/x, or 1 − x²/6 below
//     3.3·ε^(1/4)), so exp(0, r/2) = (cos|r/2|, sin|r/2|·r/|r|) is the unit quaternion of the
//     rotation vector r, accurate for tiny normal vectors (exp(0, (0, 0, 1e-30)) = (1, 0, 0,
//     1e-30) in float and double) and exact at r = 0 (exp(0, 0) = (1, 0, 0, 0)); but NaN when r/2
//     is subnormal, through abs above (exp(0, (0, 0, 1e-310)) = (NaN, NaN, NaN, NaN) in double).
// Capabilities Boost lacks: rotate (the closed form), to_matrix/from_matrix, matrix products,
// axis-angle, to_rotation_vector (no log), rotation_between, Euler angles, interpolation
// (no slerp), transforms. They are not defined, so their properties are n/a. rotate_sandwich is
// defined (Boost's own product and division make an independent q·(0, p)·q⁻¹).
#pragma once

#include <boost/math/quaternion.hpp>
#include <boost/version.hpp>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "orientcheck/backend.hpp"

namespace orientcheck::backends {

namespace boost_quaternion_detail {

template <class T>
using BQuat = boost::math::quaternion<T>;

/// orient (w, x, y, z) → boost quaternion(a, b, c, d), a the real part (quaternion.hpp:89).
template <class T>
BQuat<T> to_boost(const Quat<T>& q) {
  return BQuat<T>(q.w, q.x, q.y, q.z);
}
/// boost → orient by R_component_1..4 (quaternion.hpp:165-183): (a, b, c, d) = (w, x, y, z).
template <class T>
Quat<T> from_boost(const BQuat<T>& q) {
  return Quat<T>{q.R_component_1(), q.R_component_2(), q.R_component_3(), q.R_component_4()};
}
/// The pure quaternion (0, p) of a vector.
template <class T>
BQuat<T> pure(const Vec3<T>& p) {
  return BQuat<T>(T(0), p.x, p.y, p.z);
}

}  // namespace boost_quaternion_detail

template <class T>
struct BoostQuaternionBackend {
  using scalar = T;
  static constexpr std::string_view name = "boost_quaternion";
  // boost/version.hpp:22 BOOST_VERSION = major·100000 + minor·100 + patch (:18-20).
  static std::string version() {
    return std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." +
           std::to_string(BOOST_VERSION % 100);
  }

  // operator*(quaternion, quaternion), quaternion.hpp:538 → operator*= :401-411 (Hamilton).
  static Quat<T> multiply(const Quat<T>& a, const Quat<T>& b) {
    namespace bd = boost_quaternion_detail;
    return bd::from_boost<T>(bd::to_boost(a) * bd::to_boost(b));
  }
  // conj(q), quaternion.hpp:1018-1024: (a, −b, −c, −d).
  static Quat<T> conjugate(const Quat<T>& q) {
    namespace bd = boost_quaternion_detail;
    return bd::from_boost<T>(boost::math::conj(bd::to_boost(q)));
  }
  // T(1) / q, quaternion.hpp:554 → operator/= :426-437: conj(q)/(sum of squares), unscaled.
  static Quat<T> inverse(const Quat<T>& q) {
    namespace bd = boost_quaternion_detail;
    return bd::from_boost<T>(T(1) / bd::to_boost(q));
  }
  // q / abs(q): abs (quaternion.hpp:976, the Euclidean length), operator/(quaternion, T) :548.
  // Zero gives 0/0 = NaN (Boost's behaviour; orient's normalized returns the identity).
  static Quat<T> normalize(const Quat<T>& q) {
    namespace bd = boost_quaternion_detail;
    const bd::BQuat<T> b = bd::to_boost(q);
    return bd::from_boost<T>(b / boost::math::abs(b));
  }
  // q * (0, p) / q: Boost's product (:538) and right division (:577, = · q⁻¹): an independent
  // q·(0, p)·q⁻¹, valid for any nonzero q. The vector part of the result.
  static Vec3<T> rotate_sandwich(const Quat<T>& q, const Vec3<T>& p) {
    namespace bd = boost_quaternion_detail;
    const bd::BQuat<T> b = bd::to_boost(q);
    const bd::BQuat<T> r = b * bd::pure(p) / b;
    return Vec3<T>{r.R_component_2(), r.R_component_3(), r.R_component_4()};
  }
  // exp(0, r/2), quaternion.hpp:1134: (cos|r/2|, sinc_pi(|r/2|)·r/2). Halving is exact.
  static Quat<T> from_rotation_vector(const Vec3<T>& r) {
    namespace bd = boost_quaternion_detail;
    return bd::from_boost<T>(boost::math::exp(bd::BQuat<T>(T(0), T(r.x / T(2)), T(r.y / T(2)), T(r.z / T(2)))));
  }

  /// The Boost function behind each capability.
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "boost::math::operator*(quaternion, quaternion)"},
            {"conjugate", "boost::math::conj(quaternion)"},
            {"inverse", "boost::math::operator/(T, quaternion) (1 / q)"},
            {"normalize", "boost::math::abs(quaternion), operator/(quaternion, T)"},
            {"rotate_sandwich", "boost::math::operator*(quaternion, quaternion), operator/(quaternion, quaternion)"},
            {"from_rotation_vector", "boost::math::exp(quaternion) of (0, r/2)"}};
  }

  /// The conventions Boost documents that differ from orient's (backend.hpp, DeclaredConvention):
  /// none. Boost's quaternion has no axis-angle, Euler angles, log or rotation between vectors,
  /// and its inverse 1 / q is a true division (quaternion.hpp:426-437), so no key of backend.hpp
  /// applies.
  static std::vector<DeclaredConvention> declared_conventions() { return {}; }

  static std::vector<ApiFunction> api_functions();
};

// Every public function of boost/math/quaternion.hpp (Boost 1.74), read from the installed header
// (path under /usr/include): wrapped by a capability, or listed with the reason no law can check it
// (backend.hpp, ApiFunction). Boost's quaternion is an algebra type, so most of its functions take a
// quaternion without being rotation functions; they are listed so that the inventory is complete.
template <class T>
std::vector<ApiFunction> BoostQuaternionBackend<T>::api_functions() {
  return {
      {"boost::math::quaternion(a, b, c, d)",
       "boost/math/quaternion.hpp:89", "",
       "the (a, b, c, d) = (w, x, y, z) constructor: the adapter's conversion into Boost, exercised by every capability"},
      {"boost::math::quaternion(complex z0, complex z1) / quaternion(const quaternion<X>&) (3 constructors)",
       "boost/math/quaternion.hpp:104", "",
       "construction from two complex numbers or another scalar type: no rotation arithmetic"},
      {"boost::math::quaternion::real / unreal / R_component_1..4 / C_component_1..2 (8 accessors)",
       "boost/math/quaternion.hpp:155", "",
       "component accessors: the adapter's conversion out of Boost (R_component_1..4)"},
      {"boost::math::quaternion::operator*=(quaternion<X>)",
       "boost/math/quaternion.hpp:401", "",
       "the Hamilton product that operator*(quaternion, quaternion) calls (quaternion.hpp:538-542): the same code as multiply"},
      {"boost::math::quaternion::operator/=(quaternion<X>)",
       "boost/math/quaternion.hpp:426", "",
       "the right quotient that operator/ calls (quaternion.hpp:577-581): the same code as inverse and rotate_sandwich"},
      {"boost::math::quaternion::operator*= / operator/=(T or complex) (4 overloads)",
       "boost/math/quaternion.hpp:389", "",
       "scaling by a real or complex number: no rotation (operator/(quaternion, T) is part of normalize)"},
      {"boost::math::quaternion::operator+= / operator-= / operator= (9 overloads)",
       "boost/math/quaternion.hpp:381", "",
       "4-vector sums and assignments, no rotation"},
      {"boost::math::operator*(quaternion, quaternion)",
       "boost/math/quaternion.hpp:538", "multiply",
       ""},
      {"boost::math::operator*(quaternion, T) / operator*(T, quaternion) / complex overloads (4 overloads)",
       "boost/math/quaternion.hpp:511", "",
       "scaling by a real or complex number: no rotation"},
      {"boost::math::operator/(T, quaternion)",
       "boost/math/quaternion.hpp:554", "inverse",
       ""},
      {"boost::math::operator/(quaternion, quaternion)",
       "boost/math/quaternion.hpp:577", "rotate_sandwich",
       ""},
      {"boost::math::operator/(quaternion, T)",
       "boost/math/quaternion.hpp:548", "normalize",
       ""},
      {"boost::math::operator/(quaternion, complex) / operator/(complex, quaternion) (2 overloads)",
       "boost/math/quaternion.hpp:562", "",
       "division by or of a complex number: the same operator/= code as inverse, no rotation of its own"},
      {"boost::math::operator+ / operator- (binary and unary, 12 overloads)",
       "boost/math/quaternion.hpp:473", "",
       "4-vector sums and negation, no rotation"},
      {"boost::math::operator== / operator!= (10 overloads)",
       "boost/math/quaternion.hpp:638", "",
       "exact comparison of components, no rotation arithmetic"},
      {"boost::math::operator>> / operator<< (2 functions)",
       "boost/math/quaternion.hpp:660", "",
       "stream input and output, no arithmetic"},
      {"boost::math::real(q) / unreal(q) (2 functions)",
       "boost/math/quaternion.hpp:947", "",
       "the real part and the pure quaternion (0, b, c, d): component access"},
      {"boost::math::sup(q) / l1(q) (2 functions)",
       "boost/math/quaternion.hpp:960", "",
       "the max and l1 norms of the components: no capability of the contract"},
      {"boost::math::abs(q)",
       "boost/math/quaternion.hpp:976", "normalize",
       ""},
      {"boost::math::norm(q)",
       "boost/math/quaternion.hpp:1011", "",
       "the Cayley norm |q|^2 ('not the Euclidean norm', quaternion.hpp:1008-1014): no capability of the contract; normalize uses abs"},
      {"boost::math::conj(q)",
       "boost/math/quaternion.hpp:1018", "conjugate",
       ""},
      {"boost::math::spherical / semipolar / multipolar / cylindrospherical / cylindrical (5 functions)",
       "boost/math/quaternion.hpp:1028", "",
       "a quaternion from 4D polar coordinates (a point of R^4, not a rotation's axis and angle): no capability of the contract"},
      {"boost::math::exp(q)",
       "boost/math/quaternion.hpp:1134", "from_rotation_vector",
       ""},
      {"boost::math::cos / sin / tan / cosh / sinh / tanh(q) (6 functions)",
       "boost/math/quaternion.hpp:1154", "",
       "transcendental functions of a quaternion (not rotations): no capability of the contract"},
      {"boost::math::pow(q, int n)",
       "boost/math/quaternion.hpp:1220", "",
       "the integer power q^n by repeated squaring (the rotation by n times the angle for a unit q): no capability of the contract"}
  };
}

}  // namespace orientcheck::backends
