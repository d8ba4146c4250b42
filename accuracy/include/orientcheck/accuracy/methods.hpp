// orientcheck/accuracy/methods.hpp — the registry of interpolation methods the engine measures.
//
// A Method is one interpolation formula f(p, q, t), instantiated in float and double (the
// precisions under study), in long double (the cheap exact-arithmetic proxy of the grid scan:
// ε = 5.4e-20, far below every approximation error studied) and in MPFR (Mp, 133 bits: the
// refinement and final value of every grid maximum). Adding a method is one line in
// src/methods.cpp: add(registry, name, functions, normalizes, exact_slerp, generic lambda).
#pragma once

#include <boost/multiprecision/mpfr.hpp>

#include <functional>
#include <string>
#include <vector>

#include <orient/quat.hpp>

namespace orientcheck::accuracy {

/// The MPFR type of refinements and references: 40 decimal digits = 133 bits (>= the 113 of
/// binary128), expression templates off (pitfalls.md).
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<40>, boost::multiprecision::et_off>;

template <class T>
using Interp = std::function<orient::Quat<T>(const orient::Quat<T>&, const orient::Quat<T>&, const T&)>;

struct Method {
  std::string name;       // "nlerp", "blow_article", "eberly_8", ...
  std::string functions;  // the function(s) it calls
  bool normalizes = true;   // returns unit quaternions (else the angle error is taken after normalization)
  bool exact_slerp = false; // claims exact slerp: no approximation error in exact arithmetic
  bool shortest_path = true;
  bool library = false;     // a third-party library's method (only in the precision(s) it has; no twins)
  Interp<float> in_float;   // empty when the method does not exist in float
  Interp<double> in_double;
  Interp<long double> in_long_double;
  Interp<Mp> in_mp;

  template <class T>
  const Interp<T>& in() const {
    if constexpr (std::is_same_v<T, float>) return in_float;
    else if constexpr (std::is_same_v<T, double>) return in_double;
    else if constexpr (std::is_same_v<T, long double>) return in_long_double;
    else return in_mp;
  }
};

/// One line per method: the generic lambda is instantiated for every type.
template <class F>
void add(std::vector<Method>& registry, std::string name, std::string functions, bool normalizes, bool exact_slerp,
         F f) {
  Method m;
  m.name = std::move(name);
  m.functions = std::move(functions);
  m.normalizes = normalizes;
  m.exact_slerp = exact_slerp;
  m.in_float = [f](const orient::Quat<float>& p, const orient::Quat<float>& q, const float& t) { return f(p, q, t); };
  m.in_double = [f](const orient::Quat<double>& p, const orient::Quat<double>& q, const double& t) { return f(p, q, t); };
  m.in_long_double = [f](const orient::Quat<long double>& p, const orient::Quat<long double>& q, const long double& t) {
    return f(p, q, t);
  };
  m.in_mp = [f](const orient::Quat<Mp>& p, const orient::Quat<Mp>& q, const Mp& t) { return f(p, q, t); };
  registry.push_back(std::move(m));
}

/// Every interpolation method of lib/ (src/methods.cpp), then whatever was appended with
/// registry() (the command line appends the library adapters' slerps before it selects).
const std::vector<Method>& methods();
std::vector<Method>& registry();

/// The methods whose names match the comma-separated list (exact names, or a prefix ending in
/// '*'); "all" or empty selects every method. Unknown names are returned in `unknown`.
std::vector<const Method*> select_methods(const std::vector<std::string>& names, std::vector<std::string>& unknown);

}  // namespace orientcheck::accuracy
