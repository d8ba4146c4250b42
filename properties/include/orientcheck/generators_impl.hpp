// orientcheck/generators_impl.hpp — the definitions of the generators declared in
// generators.hpp. Included only by src/generators.cpp, which instantiates them for every scalar
// type the catalogue runs in (RapidCheck generator templates are expensive to compile: doing it
// once per type instead of once per test file keeps the build fast).
//
// Design (see docs/references/pitfalls.md on RapidCheck's double generator):
// - Every real number comes from integer generators mapped to T (bit patterns for float and
//   double, so every float is reachable; sign/exponent/mantissa integers for other types), so
//   shrinking works: integers shrink towards 0, which maps to simple values (0, 1, identity).
// - "Uniform" generators are resized to RapidCheck's nominal size, so they cover their whole
//   range from the first case on (gen::inRange otherwise scales its range with the test size).
// - Adversarial cases (near identity down to subnormal angles, near π, exact axes, q and −q, dot
//   within a few ulp of ±1, nearly (anti)parallel vectors, extreme norms) are mixed into the
//   general generators with gen::weightedOneOf. The properties classify what they received
//   (RC_TAG) from the value itself, so the report proves the edge cases were hit.
#pragma once

#include <rapidcheck.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include <orient/axis_angle.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/vec3.hpp>

#include "generators.hpp"
#include "show.hpp"

namespace orientcheck::gen {

using orient::Mat3;
using orient::Quat;
using orient::Vec3;
namespace math = orient::math;

/// Number of random mantissa bits used for T: all of them for built-in types (up to 63), and 62
/// for multiprecision types (their remaining low bits are zero: a generated MPFR value is exact
/// in at most 62 + 1 bits, which is enough to exercise every code path).
template <class T>
constexpr int mantissa_bits() {
  return std::numeric_limits<T>::digits - 1 < 62 ? std::numeric_limits<T>::digits - 1 : 62;
}

// ---- scalars ---------------------------------------------------------------------------------

/// Any finite T, every value reachable for float and double (uniform over bit patterns, which
/// makes tiny, huge and subnormal values as common as ordinary ones). Shrinks towards +0.
template <class T>
rc::Gen<T> any_finite() {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    using U = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;
    return rc::gen::map(rc::gen::suchThat(rc::gen::resize(kFullSize, rc::gen::arbitrary<U>()),
                                          [](U bits) {
                                            T v;
                                            std::memcpy(&v, &bits, sizeof v);
                                            return std::isfinite(v);
                                          }),
                        [](U bits) {
                          T v;
                          std::memcpy(&v, &bits, sizeof v);
                          return v;
                        });
  } else {
    // sign · (1 + m/2^p) · 2^e over the whole exponent range, including subnormal exponents
    // (ldexp rounds them) where T has subnormals.
    constexpr int p = mantissa_bits<T>();
    const int emin = std::numeric_limits<T>::min_exponent - 1 -
                     (std::numeric_limits<T>::has_denorm == std::denorm_present ? std::numeric_limits<T>::digits - 1 : 0);
    const int emax = std::numeric_limits<T>::max_exponent - 1;
    return rc::gen::apply(
        [](bool negative, std::uint64_t m, int e) {
          const T frac = T(T(1) + math::ldexp(T(m), -p));
          const T v = math::ldexp(frac, e);
          return negative ? T(-v) : v;
        },
        rc::gen::arbitrary<bool>(), uniform_int<std::uint64_t>(0, (std::uint64_t(1) << p) - 1),
        uniform_int<int>(emin, emax));
  }
}

/// A real in [0, 1]: k/2^p for an integer k in [0, 2^p] (so both endpoints occur), p the
/// mantissa bits of T. Shrinks towards 0.
template <class T>
rc::Gen<T> unit_real() {
  constexpr int p = mantissa_bits<T>() < 53 ? mantissa_bits<T>() : 53;
  return rc::gen::weightedOneOf<T>({
      {8, rc::gen::map(uniform_int<std::uint64_t>(0, std::uint64_t(1) << p),
                       [](std::uint64_t k) { return math::ldexp(T(k), -p); })},
      {1, rc::gen::element(T(0), T(1), T(0.5))},
  });
}

/// A real in [lo, hi] (lo + (hi − lo)·u, u from unit_real).
template <class T>
rc::Gen<T> real_in(T lo, T hi) {
  return rc::gen::map(unit_real<T>(), [lo, hi](T u) { return T(lo + (hi - lo) * u); });
}

/// A positive magnitude 2^e·(1 + f) with e uniform in [emin, emax): a log-uniform spread.
template <class T>
rc::Gen<T> log_uniform(int emin, int emax) {
  return rc::gen::apply([](int e, T f) { return math::ldexp(T(T(1) + f), e); }, uniform_int<int>(emin, emax - 1),
                        unit_real<T>());
}

/// The smallest exponent e with 2^e representable (a subnormal where T has them).
template <class T>
constexpr int smallest_exponent() {
  return std::numeric_limits<T>::min_exponent - 1 -
         (std::numeric_limits<T>::has_denorm == std::denorm_present ? std::numeric_limits<T>::digits - 1 : 0);
}

/// A tiny positive angle, log-uniform from 2^-1 down to T's smallest subnormal, so the range
/// where (1 − cos θ) rounds to 0, where θ² underflows and where θ itself is subnormal are all
/// covered.
template <class T>
rc::Gen<T> tiny_angle() {
  return log_uniform<T>(smallest_exponent<T>() + 1, -1);
}

/// Non-finite values: NaN, +Inf, −Inf.
template <class T>
rc::Gen<T> non_finite() {
  return rc::gen::element(std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                          T(-std::numeric_limits<T>::infinity()));
}

// ---- directions and vectors ------------------------------------------------------------------

/// A unit vector uniform on the sphere (z = 2u − 1, φ = 2πv; Archimedes).
template <class T>
rc::Gen<Vec3<T>> uniform_direction() {
  return rc::gen::apply(
      [](T u, T v) {
        const T z = T(T(2) * u - T(1));
        const T r = math::sqrt(math::max(T(0), T(T(1) - z * z)));
        const T phi = T(T(2) * orient::pi<T>() * v);
        return orient::normalized(Vec3<T>{T(r * math::cos(phi)), T(r * math::sin(phi)), z});
      },
      unit_real<T>(), unit_real<T>());
}

/// ±x, ±y or ±z exactly.
template <class T>
rc::Gen<Vec3<T>> exact_axis() {
  return rc::gen::element(Vec3<T>{T(1), T(0), T(0)}, Vec3<T>{T(0), T(1), T(0)}, Vec3<T>{T(0), T(0), T(1)},
                          Vec3<T>{T(-1), T(0), T(0)}, Vec3<T>{T(0), T(-1), T(0)}, Vec3<T>{T(0), T(0), T(-1)});
}

/// A unit axis: uniform (weight 6), exact coordinate axis (2), or a coordinate axis tilted by a
/// tiny angle (1).
template <class T>
rc::Gen<Vec3<T>> axis() {
  return rc::gen::weightedOneOf<Vec3<T>>({
      {6, uniform_direction<T>()},
      {2, exact_axis<T>()},
      {1, rc::gen::apply(
              [](Vec3<T> a, T tilt) {
                return orient::normalized(a + tilt * orient::any_orthogonal(a));
              },
              exact_axis<T>(), tiny_angle<T>())},
  });
}

/// A finite vector: a direction times a length log-uniform in [2^-20, 2^20) (weight 6), a unit
/// vector (2), an exact axis times an integer (1), or the zero vector is NOT included (vectors
/// with no direction are bad input, see zero_or_non_finite_vector).
template <class T>
rc::Gen<Vec3<T>> vector() {
  return rc::gen::weightedOneOf<Vec3<T>>({
      {6, rc::gen::apply([](Vec3<T> d, T len) { return len * d; }, uniform_direction<T>(), log_uniform<T>(-20, 20))},
      {2, uniform_direction<T>()},
      {1, rc::gen::apply([](Vec3<T> a, int k) { return T(k) * a; }, exact_axis<T>(), uniform_int<int>(1, 16))},
  });
}

/// Bad vectors: the zero vector, or one with a NaN or infinite component.
template <class T>
rc::Gen<Vec3<T>> zero_or_non_finite_vector() {
  return rc::gen::weightedOneOf<Vec3<T>>({
      {1, rc::gen::just(Vec3<T>{T(0), T(0), T(0)})},
      {3, rc::gen::apply(
              [](Vec3<T> v, int i, T bad) {
                v[i] = bad;
                return v;
              },
              vector<T>(), uniform_int<int>(0, 2), non_finite<T>())},
  });
}

// ---- rotations -------------------------------------------------------------------------------

/// A rotation uniform on SO(3) (Shoemake, Graphics Gems III: uniform on the unit 3-sphere), with
/// the components ordered so that u = 0 gives the identity: shrinking goes towards it.
template <class T>
rc::Gen<Quat<T>> uniform_rotation() {
  return rc::gen::apply(
      [](T u1, T u2, T u3) {
        const T a = math::sqrt(T(T(1) - u1)), b = math::sqrt(u1);
        const T t2 = T(T(2) * orient::pi<T>() * u2), t3 = T(T(2) * orient::pi<T>() * u3);
        return orient::normalized(Quat<T>{T(a * math::cos(t2)), T(a * math::sin(t2)), T(b * math::sin(t3)),
                                          T(b * math::cos(t3))});
      },
      unit_real<T>(), unit_real<T>(), unit_real<T>());
}

/// A rotation by a tiny angle (down to subnormal) about any axis.
template <class T>
rc::Gen<Quat<T>> near_identity_rotation() {
  return rc::gen::apply([](Vec3<T> a, T angle) { return orient::quat_from_axis_angle(a, angle); }, axis<T>(),
                        tiny_angle<T>());
}

/// A rotation by π − tiny, or exactly by (the nearest T to) π.
template <class T>
rc::Gen<Quat<T>> near_pi_rotation() {
  return rc::gen::apply(
      [](Vec3<T> a, T d, bool exact) {
        const T angle = exact ? orient::pi<T>() : T(orient::pi<T>() - d);
        return orient::quat_from_axis_angle(a, angle);
      },
      axis<T>(), tiny_angle<T>(), rc::gen::arbitrary<bool>());
}

/// A rotation about an exact coordinate axis by a multiple of π/2 or a generic angle.
template <class T>
rc::Gen<Quat<T>> exact_axis_rotation() {
  return rc::gen::apply(
      [](Vec3<T> a, int k, T generic, bool use_k) {
        const T angle = use_k ? T(T(k) * orient::pi<T>() / T(2)) : generic;
        return orient::quat_from_axis_angle(a, angle);
      },
      exact_axis<T>(), uniform_int<int>(-4, 4), real_in<T>(T(-4), T(4)), rc::gen::arbitrary<bool>());
}

/// The general rotation generator: uniform (weight 8) with the adversarial classes mixed in:
/// near identity (2), near π (2), exact axes (1); each possibly negated (w < 0 as often as not).
template <class T>
rc::Gen<Quat<T>> rotation() {
  return rc::gen::apply([](Quat<T> q, bool negate) { return negate ? -q : q; },
                        rc::gen::weightedOneOf<Quat<T>>({
                            {8, uniform_rotation<T>()},
                            {2, near_identity_rotation<T>()},
                            {2, near_pi_rotation<T>()},
                            {1, exact_axis_rotation<T>()},
                        }),
                        rc::gen::arbitrary<bool>());
}

/// Two rotations (p, q) for binary laws and interpolation: independent (weight 4); q = −p (1);
/// q = p (1); q = p·δ with δ a tiny rotation, so p·q is within a few ulp of 1 (2); the same
/// negated, p·q near −1 (1); q = p with every component nudged by a few ulps (1); q near p
/// rotated by nearly π, the far end of shortest-path interpolation (1).
template <class T>
rc::Gen<std::pair<Quat<T>, Quat<T>>> rotation_pair() {
  using P = std::pair<Quat<T>, Quat<T>>;
  return rc::gen::weightedOneOf<P>({
      {4, rc::gen::pair(rotation<T>(), rotation<T>())},
      {1, rc::gen::map(rotation<T>(), [](Quat<T> p) { return P{p, -p}; })},
      {1, rc::gen::map(rotation<T>(), [](Quat<T> p) { return P{p, p}; })},
      {2, rc::gen::apply([](Quat<T> p, Quat<T> d) { return P{p, orient::normalized(p * d)}; }, rotation<T>(),
                         near_identity_rotation<T>())},
      {1, rc::gen::apply([](Quat<T> p, Quat<T> d) { return P{p, -orient::normalized(p * d)}; }, rotation<T>(),
                         near_identity_rotation<T>())},
      {1, rc::gen::apply(
              [](Quat<T> p, int k0, int k1, int k2, int k3) {
                return P{p, orient::normalized(Quat<T>{advance_ulps(p.w, k0), advance_ulps(p.x, k1),
                                                       advance_ulps(p.y, k2), advance_ulps(p.z, k3)})};
              },
              rotation<T>(), uniform_int<int>(-4, 4), uniform_int<int>(-4, 4), uniform_int<int>(-4, 4),
              uniform_int<int>(-4, 4))},
      {1, rc::gen::apply([](Quat<T> p, Quat<T> d) { return P{p, orient::normalized(p * d)}; }, rotation<T>(),
                         near_pi_rotation<T>())},
  });
}

/// Non-unit quaternions: a rotation scaled by 2^e with e spanning T's whole exponent range
/// (keeping |q|² and 1/|q| finite is NOT assumed: extremes are the point), or four independent
/// moderate components.
template <class T>
rc::Gen<Quat<T>> non_unit_quaternion() {
  const int lo = std::numeric_limits<T>::min_exponent + 2;
  const int hi = std::numeric_limits<T>::max_exponent - 3;
  return rc::gen::weightedOneOf<Quat<T>>({
      {3, rc::gen::apply([](Quat<T> q, int e) { return math::ldexp(T(1), e) * q; }, uniform_rotation<T>(),
                         uniform_int<int>(lo, hi))},
      {2, rc::gen::apply([](Quat<T> q, T s) { return s * q; }, uniform_rotation<T>(), log_uniform<T>(-8, 8))},
      {1, rc::gen::apply([](T a, T b, T c, T d) { return Quat<T>{a, b, c, d}; }, real_in<T>(T(-4), T(4)),
                         real_in<T>(T(-4), T(4)), real_in<T>(T(-4), T(4)), real_in<T>(T(-4), T(4)))},
  });
}

/// A rotation matrix perturbed entry-wise by relative amounts log-uniform in [2^-40, 2^-4):
/// slightly non-orthogonal, as after accumulated rounding or an element-wise interpolation.
template <class T>
rc::Gen<Mat3<T>> near_rotation_matrix() {
  return rc::gen::apply(
      [](Quat<T> q, int e, std::uint64_t pattern) {
        Mat3<T> m = orient::matrix_from_quat(q);
        const T size = math::ldexp(T(1), e);
        for (int i = 0; i < 9; ++i) {
          const int bits = static_cast<int>((pattern >> (3 * i)) & 7u);  // 0..7 → −1..+0.75
          m(i / 3, i % 3) += size * T(T(bits - 4) / T(4));
        }
        return m;
      },
      rotation<T>(), uniform_int<int>(-40, -4), rc::gen::arbitrary<std::uint64_t>());
}

/// A pair of nonzero vectors: independent (weight 3), nearly parallel (2), nearly antiparallel
/// (2), exactly parallel or antiparallel (1), each with independent lengths.
template <class T>
rc::Gen<std::pair<Vec3<T>, Vec3<T>>> vector_pair() {
  using P = std::pair<Vec3<T>, Vec3<T>>;
  const auto near = [](Vec3<T> v, T tilt, T len, bool flip) {
    const Vec3<T> d = orient::normalized(v);
    Vec3<T> w = orient::normalized(d + tilt * orient::any_orthogonal(d));
    if (flip) w = -w;
    return P{v, len * w};
  };
  return rc::gen::weightedOneOf<P>({
      {3, rc::gen::pair(vector<T>(), vector<T>())},
      {2, rc::gen::apply([near](Vec3<T> v, T tilt, T len) { return near(v, tilt, len, false); }, vector<T>(),
                         tiny_angle<T>(), log_uniform<T>(-10, 10))},
      {2, rc::gen::apply([near](Vec3<T> v, T tilt, T len) { return near(v, tilt, len, true); }, vector<T>(),
                         tiny_angle<T>(), log_uniform<T>(-10, 10))},
      {1, rc::gen::apply([](Vec3<T> v, T len, bool flip) { return P{v, (flip ? T(-len) : len) * v}; }, vector<T>(),
                         log_uniform<T>(-10, 10), rc::gen::arbitrary<bool>())},
  });
}

}  // namespace orientcheck::gen
