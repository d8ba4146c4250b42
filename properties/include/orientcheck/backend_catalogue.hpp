// orientcheck/backend_catalogue.hpp — one third-party backend at one precision, as the
// conformance command sees it: the library's name and version, the library functions behind
// each capability, and the whole catalogue instantiated for it.
//
// Each backend is registered by orientcheck_add_backend (cmake/AddBackend.cmake), which generates
// the file calling make_backend_catalogue<Backend<T>>() (instantiate_backend.hpp) once per scalar
// type the library has. The laws themselves are compiled once per scalar type, for every
// backend (erased_catalogue.hpp).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "backend.hpp"
#include "bad_input_probes.hpp"
#include "registry.hpp"

namespace orientcheck {

struct BackendCatalogue {
  std::string library;    // B::name: "eigen", "glm", ...
  std::string version;    // B::version(): the library's own version macros
  std::string precision;  // "float", "double", "long double"
  std::map<std::string, std::string> library_functions;  // capability → library function(s)
  std::vector<std::string> capabilities;  // the capabilities it has (capabilities.hpp names)
  std::function<Registry()> make;  // the whole catalogue for this backend
  bool has_api_functions = false;       // the adapter inventories its library (B::api_functions())
  std::vector<ApiFunction> api_functions;
  std::vector<DeclaredConvention> declared_conventions;  // B::declared_conventions(), if any
  std::vector<DeclaredBadInput> declared_bad_input;      // B::declared_bad_input(), if any
  /// The bad-input survey (bad_input_probes.hpp): how many probes the backend has, and probe
  /// i's row. The conformance command runs each probe in a child process, so that a library
  /// that crashes or hangs on bad input is reported instead of taking the run down.
  std::function<std::size_t()> bad_input_probe_count;
  std::function<BadInputSurveyRow(std::size_t)> bad_input_probe;
  std::function<BadInputSurveyRow(std::size_t)> bad_input_probe_header;  // the probe's function and input only
  /// The library's interpolation methods in its scalar type (one of the two is set when the
  /// library has interpolators): the accuracy engine measures them like orient's own.
  std::function<std::vector<Interpolator<float>>()> float_interpolators;
  std::function<std::vector<Interpolator<double>>()> double_interpolators;
};

template <class T>
constexpr const char* precision_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, long double>) return "long double";
  else return "multiprecision";
}

}  // namespace orientcheck
