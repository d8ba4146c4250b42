// orientcheck/catalogue/law.hpp — how a law is added for a backend.
#pragma once

#include <string>
#include <type_traits>
#include <utility>

#include "../backend.hpp"
#include "../registry.hpp"

namespace orientcheck {

/// Carries the backend type into a law's body, and the recorder its calls go to (the runner's,
/// registry.hpp; nullptr when nobody records). The body is a generic lambda taking a BackendTag,
/// so it is instantiated only for backends that have the capabilities it needs.
template <class B>
struct BackendTag {
  using type = B;
  Trace* recorder = nullptr;
};

/// The backend object a law calls: B made with the recorder when B records (Traced<B>,
/// traced.hpp), else a plain B (a backend of static functions only).
template <class B>
B backend_with(Trace* recorder) {
  if constexpr (std::is_constructible_v<B, Trace*>) {
    return B(recorder);
  } else {
    (void)recorder;
    return B{};
  }
}

/// Interpolation method i of the backend made with `recorder` (its calls recorded there).
template <class B>
auto method_fn(Trace* recorder, std::size_t i) {
  return backend_with<B>(recorder).interpolators()[i].fn;
}

/// Add the law `id` for backend B when `Applicable` (its capabilities are present), otherwise
/// record it as n/a with "backend has no <needs>".
template <bool Applicable, class B, class Body>
void law(Registry& r, std::string id, std::string text, std::string tolerance, std::string functions,
         std::string needs, Body body, bool expected_to_fail = false) {
  if constexpr (Applicable) {
    r.add(std::move(id), std::move(text), std::move(tolerance), std::move(functions),
          std::function<void(Trace*)>([body](Trace* rec) { body(BackendTag<B>{rec}); }), expected_to_fail);
  } else {
    (void)body;
    (void)functions;
    r.not_applicable(std::move(id), std::move(text), std::move(tolerance), "backend has no " + needs);
  }
}

}  // namespace orientcheck

/// The first lines of a law body: BK is the backend type, T its scalar, bk the backend the law
/// calls (bk.multiply(a, b)), recording into the runner's recorder.
#define OC_BACKEND(tag)                                                   \
  using BK = typename decltype(tag)::type;                                \
  using T = typename BK::scalar;                                          \
  [[maybe_unused]] const BK bk = ::orientcheck::backend_with<BK>((tag).recorder); \
  (void)sizeof(T)
