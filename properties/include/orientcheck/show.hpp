// orientcheck/show.hpp — exact text for scalars and orient types, for counterexamples.
//
// RapidCheck prints doubles with 6 significant digits by default; a counterexample must instead
// reproduce bit for bit. Built-in floats print as hex floats (%a); multiprecision values print
// in decimal with max_digits10 digits (which round-trips exactly). The showValue overloads are
// found by RapidCheck through argument-dependent lookup in namespace orient.
#pragma once

#include <cstdio>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec3.hpp>

namespace orientcheck {

/// Exact text of a scalar: "0x1.8p+1" for built-in types, all digits for multiprecision.
template <class T>
std::string exact(const T& v) {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%a", static_cast<double>(v));
    return buf;
  } else if constexpr (std::is_same_v<T, long double>) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%La", v);
    return buf;
  } else {
    std::ostringstream s;
    s << std::setprecision(std::numeric_limits<T>::max_digits10) << v;
    return s.str();
  }
}

template <class T>
std::string exact(const orient::Vec3<T>& v) {
  return "(" + exact(v.x) + ", " + exact(v.y) + ", " + exact(v.z) + ")";
}
template <class T>
std::string exact(const orient::Quat<T>& q) {
  return "(w=" + exact(q.w) + ", x=" + exact(q.x) + ", y=" + exact(q.y) + ", z=" + exact(q.z) + ")";
}
template <class T>
std::string exact(const orient::Mat3<T>& m) {
  return "[" + exact(m.row(0)) + ", " + exact(m.row(1)) + ", " + exact(m.row(2)) + "]";
}

/// A scalar of T printed exactly, for use as a generated value in counterexamples.
template <class T>
struct Exact {
  T value;
  operator const T&() const { return value; }  // NOLINT: transparent wrapper
};

}  // namespace orientcheck

namespace orient {
template <class T>
void showValue(const Vec3<T>& v, std::ostream& os) {
  os << orientcheck::exact(v);
}
template <class T>
void showValue(const Quat<T>& q, std::ostream& os) {
  os << orientcheck::exact(q);
}
template <class T>
void showValue(const Mat3<T>& m, std::ostream& os) {
  os << orientcheck::exact(m);
}
}  // namespace orient

namespace orientcheck {
template <class T>
void showValue(const Exact<T>& v, std::ostream& os) {
  os << exact(v.value);
}
}  // namespace orientcheck
