// orientcheck/instantiate_backend.hpp — make_backend_catalogue<B>(): the whole catalogue for a
// backend B, packaged for the conformance command. Include it only from the file that
// registers B (the one orientcheck_add_backend generates, cmake/AddBackend.cmake): it
// instantiates Traced<B> and B's bad-input probes, not the laws, which are compiled once per
// scalar type against B's table (erased_backend.hpp, erased_catalogue.hpp).
#pragma once

#include "backend_catalogue.hpp"
#include "erased_backend.hpp"
#include "erased_catalogue.hpp"
#include "traced.hpp"

namespace orientcheck {

template <class B>
BackendCatalogue make_backend_catalogue() {
  static_assert(HasLibraryFunctions<B>, "a backend lists the library functions it calls (backend.hpp)");
  static_assert(traces_every_capability<B>(), "Traced<B> must record every capability B has (traced.hpp)");
  BackendCatalogue c;
  c.library = std::string(B::name);
  c.version = B::version();
  c.precision = precision_name<typename B::scalar>();
  c.library_functions = B::library_functions();
  // Traced<B>: B's calls, recorded with orient's Reference-precision answers when a failed
  // case is replayed (traced.hpp); untraced, exactly B.
  const auto table = erase_backend<Traced<B>>();
  c.capabilities = table->capability_list();
  c.make = [table] { return erased_catalogue(table); };
  if constexpr (HasDeclaredConventions<B>) c.declared_conventions = B::declared_conventions();
  if constexpr (HasDeclaredBadInput<B>) c.declared_bad_input = B::declared_bad_input();
  if constexpr (HasApiFunctions<B>) {
    c.has_api_functions = true;
    c.api_functions = B::api_functions();
  }
  c.bad_input_probe_count = [] { return bad_input_probes<B>().size(); };
  c.bad_input_probe = [](std::size_t i) { return survey_probe<B>(i); };
  c.bad_input_probe_header = [](std::size_t i) { return survey_probe_header<B>(i); };
  if constexpr (HasInterpolators<B>) {
    using T = typename B::scalar;
    if constexpr (std::is_same_v<T, float>) c.float_interpolators = [] { return B::interpolators(); };
    if constexpr (std::is_same_v<T, double>) c.double_interpolators = [] { return B::interpolators(); };
  }
  return c;
}

}  // namespace orientcheck
