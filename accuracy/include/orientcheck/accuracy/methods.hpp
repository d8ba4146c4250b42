// orientcheck/accuracy/methods.hpp — the registry of interpolation methods the engine measures.
//
// A Method is one interpolation formula f(p, q, t), instantiated in float and double (the
// precisions under study), in float once more with FMA contraction (in_float_fma, "float+fma":
// src/fma_methods.cpp), in long double (the cheap exact-arithmetic proxy of the grid scan:
// ε = 5.4e-20, far below every approximation error studied), in MPFR (Mp, 134 bits by default,
// precision.hpp: the refinement and final value of every grid maximum) and in MPFI (MpInterval:
// the certified enclosure of each refined maximum). The methods of lib/ come from the method
// catalogue (methods/include/orientcheck/methods/catalogue.hpp: one entry per method, with its
// metadata); add(registry, name, functions, normalizes, exact_slerp, generic lambda) instantiates
// one.
#pragma once

#include <boost/multiprecision/mpfr.hpp>

#include "certify.hpp"
#include "precision.hpp"

#include <functional>
#include <span>
#include <string>
#include <vector>

#include <orient/quat.hpp>
#include <orientcheck/methods/method_info.hpp>

namespace orientcheck::accuracy {

/// The MPFR type of refinements and references: reference_digits decimal digits (precision.hpp:
/// 40 = 134 bits by default, >= the 113 of binary128), expression templates off (docs/references/pitfalls.md).
using Mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<reference_digits>,
                                         boost::multiprecision::et_off>;
/// The MPFI interval of the same precision (certify.hpp's Mpi<reference_digits>).
using MpInterval = Mpi<reference_digits>;

template <class T>
using Interp = std::function<orient::Quat<T>(const orient::Quat<T>&, const orient::Quat<T>&, const T&)>;

/// The same method over a batch: out[i] = f(p[i], q[i], t[i]) for i < out.size(), with the
/// formula inlined into the loop (no indirect call per element): what a throughput benchmark
/// times (an Interp costs one std::function call per interpolation, ~1-2 ns, comparable to nlerp).
template <class T>
using Batch = std::function<void(std::span<const orient::Quat<T>>, std::span<const orient::Quat<T>>, std::span<const T>,
                                 std::span<orient::Quat<T>>)>;

struct Method {
  std::string name;       // "nlerp", "blow_article", "eberly_8", ...
  std::string functions;  // the function(s) it calls
  bool normalizes = true;   // returns unit quaternions (else the angle error is taken after normalization)
  bool exact_slerp = false; // claims exact slerp: no approximation error in exact arithmetic
  bool shortest_path = true;
  bool library = false;     // a third-party library's method (only in the precision(s) it has; no twins)
  /// The catalogue's entry (family, degree, formula, source, constants, traits) of one of lib/'s
  /// methods; nullptr for a library's method.
  const methods::MethodInfo* info = nullptr;
  Interp<float> in_float;   // empty when the method does not exist in float
  Interp<float> in_float_fma;  // the same formula compiled with FMA contraction ("float+fma"), if the CPU has FMA
  Interp<double> in_double;
  Interp<long double> in_long_double;
  Interp<Mp> in_mp;
  Interp<MpInterval> in_mpi;  // empty for the library methods
  Batch<float> batch_float;  // empty for the library methods (they only have an Interp)
  Batch<double> batch_double;

  /// The function measured for a precision label: "float", "float+fma", "double".
  const Interp<float>& in_float_variant(bool fma) const { return fma ? in_float_fma : in_float; }

  template <class T>
  const Interp<T>& in() const {
    if constexpr (std::is_same_v<T, float>) return in_float;
    else if constexpr (std::is_same_v<T, double>) return in_double;
    else if constexpr (std::is_same_v<T, long double>) return in_long_double;
    else if constexpr (std::is_same_v<T, MpInterval>) return in_mpi;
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
  m.in_mpi = [f](const orient::Quat<MpInterval>& p, const orient::Quat<MpInterval>& q, const MpInterval& t) {
    return f(p, q, t);
  };
  const auto batch = [f](auto p, auto q, auto t, auto out) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = f(p[i], q[i], t[i]);
  };
  m.batch_float = batch;
  m.batch_double = batch;
  registry.push_back(std::move(m));
}

/// True if this CPU executes FMA instructions: only then do the methods have in_float_fma twins
/// (compiled with -mfma -ffp-contract=fast, src/fma_methods.cpp) and is "float+fma" measured.
bool fma_supported();
/// The flags the twins were compiled with ("-mfma -ffp-contract=fast"; empty if not built).
const char* fma_flags();

/// Every interpolation method of lib/ (src/methods.cpp), then whatever was appended with
/// registry() (the command line appends the library adapters' slerps before it selects).
const std::vector<Method>& methods();
std::vector<Method>& registry();

/// The methods whose names match the comma-separated list (exact names, or a prefix ending in
/// '*'); "all" or empty selects every method. Unknown names are returned in `unknown`.
std::vector<const Method*> select_methods(const std::vector<std::string>& names, std::vector<std::string>& unknown);

}  // namespace orientcheck::accuracy
