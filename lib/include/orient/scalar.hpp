// orient/scalar.hpp — the scalar layer every other header is written against.
//
// Every type and function in orient is a template on the scalar type T. This header is the only
// place that knows how to reach T's math functions: each wrapper below brings the std:: overload
// into scope and then calls the function unqualified, so argument-dependent lookup picks the
// scalar's own overload (boost::multiprecision::sin for an MPFR number, std::sin for double).
// Calling std::sin directly would silently convert a multiprecision value to double.
//
// Multiprecision note: orient never stores a scalar expression in `auto`; every intermediate is
// a named T. With Boost.Multiprecision's expression templates (et_on) `auto` would capture a
// dangling expression object (see docs/references/pitfalls.md). The wrappers return T, so an
// expression template never leaves this header.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

namespace orient {

/// Machine epsilon of T: the distance from 1 to the next larger representable value.
/// Every tolerance in orient is a documented multiple of this value.
template <class T>
inline T eps() {
  return std::numeric_limits<T>::epsilon();
}

/// The constant pi, correctly rounded to T. Built-in types use a literal of their own width
/// (no double rounding through a wider type); other scalars use acos(-1), which MPFR rounds
/// correctly at its working precision.
template <class T>
inline T pi() {
  if constexpr (std::is_same_v<T, float>) {
    return 3.14159265358979323846264338327950288f;
  } else if constexpr (std::is_same_v<T, double>) {
    return 3.14159265358979323846264338327950288;
  } else if constexpr (std::is_same_v<T, long double>) {
    return 3.14159265358979323846264338327950288L;
  } else {
    using std::acos;
    return T(acos(T(-1)));
  }
}

/// A decimal constant in T's own precision. ORIENT_CONSTANT(0.7878088) gives the float literal
/// 0.7878088f for float, the double literal for double, the long double literal for long double,
/// and the exact decimal string parsed at full precision for a multiprecision T. So a published
/// coefficient is the nearest T to its decimal value in every type, with no hidden conversion to
/// double at run time (the fast-slerp methods rely on this).
#define ORIENT_CONSTANT(T, literal) (::orient::detail::decimal_constant<T>(literal##f, literal, literal##L, #literal))

namespace detail {
template <class T>
inline T decimal_constant(float f, double d, long double ld, const char* text) {
  if constexpr (std::is_same_v<T, float>) {
    (void)d, (void)ld, (void)text;
    return f;
  } else if constexpr (std::is_same_v<T, double>) {
    (void)f, (void)ld, (void)text;
    return d;
  } else if constexpr (std::is_same_v<T, long double>) {
    (void)f, (void)d, (void)text;
    return ld;
  } else {
    (void)f, (void)d, (void)ld;
    return T(text);
  }
}
}  // namespace detail

/// Math functions for any scalar: see the header comment for why these wrappers exist.
namespace math {
// clang-format off
template <class T> inline T sqrt(const T& x) { using std::sqrt; return T(sqrt(x)); }
template <class T> inline T sin(const T& x) { using std::sin; return T(sin(x)); }
template <class T> inline T cos(const T& x) { using std::cos; return T(cos(x)); }
template <class T> inline T tan(const T& x) { using std::tan; return T(tan(x)); }
template <class T> inline T asin(const T& x) { using std::asin; return T(asin(x)); }
template <class T> inline T acos(const T& x) { using std::acos; return T(acos(x)); }
template <class T> inline T atan(const T& x) { using std::atan; return T(atan(x)); }
template <class T> inline T atan2(const T& y, const T& x) { using std::atan2; return T(atan2(y, x)); }
template <class T> inline T abs(const T& x) { using std::abs; return T(abs(x)); }
template <class T> inline T fmod(const T& x, const T& y) { using std::fmod; return T(fmod(x, y)); }
template <class T> inline T remainder(const T& x, const T& y) { using std::remainder; return T(remainder(x, y)); }
template <class T> inline T ldexp(const T& x, int e) { using std::ldexp; return T(ldexp(x, e)); }
template <class T> inline T floor(const T& x) { using std::floor; return T(floor(x)); }
template <class T> inline bool isfinite(const T& x) { using std::isfinite; return isfinite(x); }
template <class T> inline bool isnan(const T& x) { using std::isnan; return isnan(x); }
template <class T> inline T copysign(const T& x, const T& s) { using std::signbit; return signbit(x) == signbit(s) ? x : T(-x); }
/// max and min do not propagate NaN (like std::max); orient checks finiteness where it matters.
template <class T> inline const T& max(const T& a, const T& b) { return a < b ? b : a; }
/// The larger of |a| and |b|, or NaN if either is NaN (unlike max, never hides a NaN).
template <class T> inline T max_abs(const T& a, const T& b) {
  using std::isnan;
  if (isnan(a) || isnan(b)) return std::numeric_limits<T>::quiet_NaN();
  using std::abs;
  const T x = T(abs(a)), y = T(abs(b));
  return x < y ? y : x;
}
template <class T> inline const T& min(const T& a, const T& b) { return b < a ? b : a; }
template <class T> inline T square(const T& x) { return T(x * x); }
// clang-format on

/// sin(x)/x, accurate for every finite x including 0.
/// sinc(x) = 1 − x²/6 + x⁴/120 − …; for |x| < ε^(1/4) the omitted x⁴/120 is below ε/120, so the
/// two-term series is exact to rounding. Above that threshold sin(x)/x has no cancellation
/// (sin is computed to relative accuracy), so the direct quotient is as accurate as sin itself.
template <class T>
inline T sinc(const T& x) {
  static const T threshold = sqrt(sqrt(std::numeric_limits<T>::epsilon()));  // computed once per T
  if (abs(x) < threshold) return T(T(1) - x * x / T(6));
  return T(sin(x) / x);
}
}  // namespace math

/// Wrap an angle into (−π, π]. Exact for |x| ≤ 2π up to the rounding of 2π itself.
template <class T>
inline T wrap_angle(const T& x) {
  const T two_pi = T(2) * pi<T>();
  T r = math::remainder(x, two_pi);  // in [−π, π]
  if (r <= -pi<T>()) r += two_pi;
  return r;
}

}  // namespace orient
