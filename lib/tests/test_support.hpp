// Shared helpers for the core unit tests: the scalar types every test is instantiated for, the
// tolerance unit, and comparisons that print hex floats so a failure reproduces bit for bit.
#pragma once

#include <gtest/gtest.h>

#include <boost/multiprecision/mpfr.hpp>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <string>

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

namespace orient::test {

/// MPFR with 100 decimal digits (about 333 bits), expression templates off (orient is also correct with et_on, but et_off
/// catches accidental `auto` captures at compile time instead of at run time).
using mpfr100 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<100>,
                                              boost::multiprecision::et_off>;

using ScalarTypes = ::testing::Types<float, double, long double, mpfr100>;

/// Name the scalar in test names: QuatTest/float, QuatTest/mpfr100, ...
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<T, float>) return "float";
    if constexpr (std::is_same_v<T, double>) return "double";
    if constexpr (std::is_same_v<T, long double>) return "long_double";
    return "mpfr100";
  }
};

/// A tolerance of `factor` machine epsilons of T. Each use states why that factor.
template <class T>
T ulps(double factor) {
  return T(factor) * eps<T>();
}

/// Hex-float text of a scalar (exact); MPFR values print with all their digits.
template <class T>
std::string hex(const T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%La", static_cast<long double>(v));
    return buf;
  } else {
    std::ostringstream s;
    s << std::setprecision(std::numeric_limits<T>::max_digits10) << v;
    return s.str();
  }
}
template <class T>
std::string hex(const Vec3<T>& v) {
  return "(" + hex(v.x) + ", " + hex(v.y) + ", " + hex(v.z) + ")";
}
template <class T>
std::string hex(const Quat<T>& q) {
  return "(" + hex(q.w) + ", " + hex(q.x) + ", " + hex(q.y) + ", " + hex(q.z) + ")";
}
template <class T>
std::string hex(const Mat3<T>& m) {
  return "[" + hex(m.row(0)) + ", " + hex(m.row(1)) + ", " + hex(m.row(2)) + "]";
}

template <class T>
::testing::AssertionResult near(const T& got, const T& want, const T& tol) {
  using std::abs;
  const T err = math::abs(T(got - want));
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << hex(got) << " want " << hex(want) << " |err| " << hex(err)
                                       << " > tol " << hex(tol);
}

/// Vectors equal component-wise within tol (absolute).
template <class T>
::testing::AssertionResult near(const Vec3<T>& got, const Vec3<T>& want, const T& tol) {
  const T err = norm(got - want);
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << hex(got) << " want " << hex(want) << " |err| " << hex(err)
                                       << " > tol " << hex(tol);
}

/// Quaternions equal as 4-vectors (sign matters) within tol.
template <class T>
::testing::AssertionResult near(const Quat<T>& got, const Quat<T>& want, const T& tol) {
  const T err = norm(got - want);
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << hex(got) << " want " << hex(want) << " |err| " << hex(err)
                                       << " > tol " << hex(tol);
}

/// Quaternions equal as rotations (q ≡ −q): the angle between them is within tol radians.
template <class T>
::testing::AssertionResult same_rotation(const Quat<T>& got, const Quat<T>& want, const T& tol) {
  const T err = angle_between(normalized(got), normalized(want));
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << hex(got) << " want " << hex(want) << " angle " << hex(err)
                                       << " > tol " << hex(tol);
}

/// Matrices equal entry-wise within tol (absolute).
template <class T>
::testing::AssertionResult near(const Mat3<T>& got, const Mat3<T>& want, const T& tol) {
  T err(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) err = math::max(err, math::abs(T(got(i, j) - want(i, j))));
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << hex(got) << " want " << hex(want) << " max|err| " << hex(err)
                                       << " > tol " << hex(tol);
}

/// Degrees to radians in T.
template <class T>
T deg(double d) {
  return T(T(d) * pi<T>() / T(180));
}

}  // namespace orient::test
