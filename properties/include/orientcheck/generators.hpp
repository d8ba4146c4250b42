// orientcheck/generators.hpp — RapidCheck generators for orient's types, aimed at where
// rotation code breaks.
//
// Design (see docs/references/pitfalls.md on RapidCheck's double generator):
// - Every real number comes from integer generators mapped to T (bit patterns for float and
//   double, so every float is reachable; sign/exponent/mantissa integers for other types), so
//   shrinking works: integers shrink towards 0, which maps to simple values (0, 1, identity).
// - "Uniform" generators are resized to RapidCheck's nominal size, so they cover their whole
//   range from the first case on (gen::inRange otherwise scales its range with the test size).
// - Adversarial cases (near identity down to subnormal angles, near pi, exact axes, q and -q, dot
//   within a few ulp of +-1, nearly (anti)parallel vectors, extreme norms, gimbal lock) are mixed
//   into the general generators with gen::weightedOneOf. The properties classify what they
//   received (RC_TAG) from the value itself, so the output proves the edge cases were hit.
//
// The generators are declared here and defined in generators_impl.hpp, instantiated in
// src/generators.cpp for float, double, long double and the MPFR types of scalars.hpp. To run
// the catalogue in another scalar type, add it there.
#pragma once

#include <rapidcheck.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

#include "show.hpp"

namespace orientcheck::gen {

using orient::Mat3;
using orient::Quat;
using orient::Vec3;

/// RapidCheck's nominal size: generators resized to it draw from their full range.
inline constexpr int kFullSize = 100;

/// Uniform integer in [lo, hi], shrinking towards lo.
template <class I>
rc::Gen<I> uniform_int(I lo, I hi) {
  return rc::gen::resize(kFullSize, rc::gen::inRange<I>(lo, static_cast<I>(hi + 1)));
}

/// Draw a scalar from g inside a property, so that a counterexample shows it exactly (a hex
/// float) instead of RapidCheck's 6 significant digits, under `name`: use
/// gen::draw(gen::unit_real<T>(), "t") where a bare *gen::unit_real<T>() would do. The name is
/// the counterexample entry's description; without it RapidCheck would print the type
/// ("orientcheck::Exact<float> = ..."), and the map loses any name g had. Every other draw in a
/// property is named with Gen::as (*gen::rotation<T>().as("q")) for the same reason.
template <class T>
T draw(const rc::Gen<T>& g, const std::string& name) {
  return (*rc::gen::map(g, [](T v) { return Exact<T>{v}; }).as(name)).value;
}

/// The value k ulps (of T at x) away from x: k > 0 up, k < 0 down. Exact for built-in types
/// (std::nextafter); for multiprecision types one ulp is 2^(exponent(x) - digits).
template <class T>
T advance_ulps(T x, int k) {
  if constexpr (std::is_floating_point_v<T>) {
    const T dir = k > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
    for (int i = 0; i < (k > 0 ? k : -k); ++i) x = std::nextafter(x, dir);
    return x;
  } else {
    int e = 0;
    using std::frexp;
    (void)T(frexp(x == T(0) ? T(1) : x, &e));
    const T ulp = orient::math::ldexp(T(1), e - std::numeric_limits<T>::digits);
    return T(x + T(k) * ulp);
  }
}

/// Any finite T, every value reachable for float and double (uniform over bit patterns, which
/// makes tiny, huge and subnormal values as common as ordinary ones). Shrinks towards +0.
template <class T>
rc::Gen<T> any_finite();

/// A real in [0, 1]: k/2^p for an integer k in [0, 2^p] (so both endpoints occur), p the
/// mantissa bits of T. Shrinks towards 0.
template <class T>
rc::Gen<T> unit_real();

/// A real in [lo, hi] (lo + (hi − lo)·u, u from unit_real).
template <class T>
rc::Gen<T> real_in(T lo, T hi);

/// A positive magnitude 2^e·(1 + f) with e uniform in [emin, emax): a log-uniform spread.
template <class T>
rc::Gen<T> log_uniform(int emin, int emax);

/// A tiny positive angle, log-uniform from 2^-1 down to T's smallest subnormal, so the range
/// where (1 − cos θ) rounds to 0, where θ² underflows and where θ itself is subnormal are all
/// covered.
template <class T>
rc::Gen<T> tiny_angle();

/// Non-finite values: NaN, +Inf, −Inf.
template <class T>
rc::Gen<T> non_finite();

/// A unit vector uniform on the sphere (z = 2u − 1, φ = 2πv; Archimedes).
template <class T>
rc::Gen<Vec3<T>> uniform_direction();

/// ±x, ±y or ±z exactly.
template <class T>
rc::Gen<Vec3<T>> exact_axis();

/// A unit axis: uniform (weight 6), exact coordinate axis (2), or a coordinate axis tilted by a
/// tiny angle (1).
template <class T>
rc::Gen<Vec3<T>> axis();

/// A finite vector: a direction times a length log-uniform in [2^-20, 2^20) (weight 6), a unit
/// vector (2), an exact axis times an integer (1), or the zero vector is NOT included (vectors
/// with no direction are bad input, see zero_or_non_finite_vector).
template <class T>
rc::Gen<Vec3<T>> vector();

/// Bad vectors: the zero vector, or one with a NaN or infinite component.
template <class T>
rc::Gen<Vec3<T>> zero_or_non_finite_vector();

/// A rotation uniform on SO(3) (Shoemake, Graphics Gems III: uniform on the unit 3-sphere), with
/// the components ordered so that u = 0 gives the identity: shrinking goes towards it.
template <class T>
rc::Gen<Quat<T>> uniform_rotation();

/// A rotation by a tiny angle (down to subnormal) about any axis.
template <class T>
rc::Gen<Quat<T>> near_identity_rotation();

/// A rotation by π − tiny, or exactly by (the nearest T to) π.
template <class T>
rc::Gen<Quat<T>> near_pi_rotation();

/// A rotation about an exact coordinate axis by a multiple of π/2 or a generic angle.
template <class T>
rc::Gen<Quat<T>> exact_axis_rotation();

/// The general rotation generator: uniform (weight 8) with the adversarial classes mixed in:
/// near identity (2), near π (2), exact axes (1); each possibly negated (w < 0 as often as not).
template <class T>
rc::Gen<Quat<T>> rotation();

/// Two rotations (p, q) for binary laws and interpolation: independent (weight 4); q = −p (1);
/// q = p (1); q = p·δ with δ a tiny rotation, so p·q is within a few ulp of 1 (2); the same
/// negated, p·q near −1 (1); q = p with every component nudged by a few ulps (1); q near p
/// rotated by nearly π, the far end of shortest-path interpolation (1).
template <class T>
rc::Gen<std::pair<Quat<T>, Quat<T>>> rotation_pair();

/// Non-unit quaternions: a rotation scaled by 2^e with e spanning T's whole exponent range
/// (keeping |q|² and 1/|q| finite is NOT assumed: extremes are the point), or four independent
/// moderate components.
template <class T>
rc::Gen<Quat<T>> non_unit_quaternion();

/// A rotation matrix perturbed entry-wise by relative amounts log-uniform in [2^-40, 2^-4):
/// slightly non-orthogonal, as after accumulated rounding or an element-wise interpolation.
template <class T>
rc::Gen<Mat3<T>> near_rotation_matrix();

/// A pair of nonzero vectors: independent (weight 3), nearly parallel (2), nearly antiparallel
/// (2), exactly parallel or antiparallel (1), each with independent lengths.
template <class T>
rc::Gen<std::pair<Vec3<T>, Vec3<T>>> vector_pair();

}  // namespace orientcheck::gen
