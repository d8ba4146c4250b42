// orientcheck/instantiate_backend.hpp — make_backend_catalogue<B>(): the whole catalogue for a
// third-party backend B, packaged for the conformance command. Include it only from the
// src/catalogue_<lib>.cpp file that instantiates it (it pulls in every law).
#pragma once

#include "backend_catalogue.hpp"
#include "catalogue.hpp"
#include "traced.hpp"

namespace orientcheck {

template <class B>
BackendCatalogue make_backend_catalogue() {
  static_assert(HasLibraryFunctions<B>, "a third-party backend lists the library functions it calls (backend.hpp)");
  BackendCatalogue c;
  c.library = std::string(B::name);
  c.version = B::version();
  c.precision = precision_name<typename B::scalar>();
  c.library_functions = B::library_functions();
  // Traced<B>: B's calls, recorded with orient's Reference-precision answers when a failed
  // case is replayed (traced.hpp); untraced, exactly B.
  c.make = [] { return catalogue<Traced<B>>(); };
  if constexpr (HasDeclaredConventions<B>) c.declared_conventions = B::declared_conventions();
  if constexpr (HasDeclaredBadInput<B>) c.declared_bad_input = B::declared_bad_input();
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
