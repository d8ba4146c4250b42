// orientcheck/catalogue/law.hpp — how a law is added for a backend.
#pragma once

#include <string>
#include <utility>

#include "../registry.hpp"

namespace orientcheck {

/// Carries the backend type into a law's body. The body is a generic lambda taking a BackendTag,
/// so it is instantiated only for backends that have the capabilities it needs.
template <class B>
struct BackendTag {
  using type = B;
};

/// Add the law `id` for backend B when `Applicable` (its capabilities are present), otherwise
/// record it as n/a with "backend has no <needs>".
template <bool Applicable, class B, class Body>
void law(Registry& r, std::string id, std::string text, std::string tolerance, std::string functions,
         std::string needs, Body body, bool expected_to_fail = false) {
  if constexpr (Applicable) {
    r.add(std::move(id), std::move(text), std::move(tolerance), std::move(functions), [body] { body(BackendTag<B>{}); },
          expected_to_fail);
  } else {
    (void)body;
    (void)functions;
    r.not_applicable(std::move(id), std::move(text), std::move(tolerance), "backend has no " + needs);
  }
}

}  // namespace orientcheck

/// The first lines of a law body: BK is the backend, T its scalar.
#define OC_BACKEND(tag)                                  \
  using BK = typename decltype(tag)::type;               \
  using T = typename BK::scalar;                         \
  (void)sizeof(T)
