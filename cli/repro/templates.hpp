// cli/repro/templates.hpp — the library calls of the reproduction programs (cli/repro.hpp).
//
// One template per (library, capability): the lines that call the library exactly as its adapter
// in properties/backends/<lib>.hpp does (same functions, argument order, storage order, Euler
// angle order), written against the variables the generator declares:
//   inputs   q, p (T[4], orient's order w, x, y, z), t (T), v, a, b (T[3]),
//            m (T[3][3], and a, b for two matrices: row-major m[row][column], column vectors);
//   results  r (T[4] quaternion w, x, y, z | T[3] vector or Euler angles in orient's sequence
//            order | T[3][3] matrix), axis (T[3]) and angle (T), locked (bool).
// T is the finding's precision (a `using T = float;` in the program).
#pragma once

#include <optional>
#include <string>

namespace orientcheck::cli::repro {

struct Call {
  std::string preamble;  // #define / #include lines (the library's headers only)
  std::string function;  // the library function(s), for the comment and the printout
  std::string code;      // the call, indented by two spaces, ending in '\n'
  std::string why;       // one or two comment lines: what is expected and why ("" = the capability's)
  /// The adapter passes orient::normalized(a), orient::normalized(b) (the library assumes unit
  /// vectors): the generator writes those, rounded as the adapter computed them, as a and b.
  bool normalized_vectors = false;
};

/// The template for a library's capability. capability is the TraceEntry's ("inverse",
/// "euler.from_quat[intrinsic zyx]", "interpolate[slerp]", ...), functions its functions field
/// (which picks the Euler convention among several with the same sequence). nullopt, with the
/// reason in why_not, when there is none.
std::optional<Call> call_for(const std::string& library, const std::string& capability, const std::string& functions,
                             const std::string& precision, std::string& why_not);

}  // namespace orientcheck::cli::repro
