// orientcheck/catalogue/law.hpp — how a law is added for a backend.
//
// The catalogue is compiled for B = ErasedBackend<T> only (erased_backend.hpp); the table of
// the backend being registered travels in the Registry (Registry::backend()), and each law
// states the capabilities it needs. A law whose capabilities the table lacks is registered as
// n/a with "backend has no <needs>", never run and never counted as passed.
#pragma once

#include <any>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

#include "../backend.hpp"
#include "../erased_backend.hpp"
#include "../registry.hpp"

namespace orientcheck {

template <class B>
using TableOf = BackendTable<typename B::scalar>;

/// Carries the backend type into a law's body, with the recorder its calls go to (the runner's,
/// registry.hpp; nullptr when nobody records) and the backend's table.
template <class B>
struct BackendTag {
  using type = B;
  Trace* recorder = nullptr;
  const TableOf<B>* table = nullptr;
};

/// The backend object a law body calls (bk.multiply(a, b)): the table, recording into the tag's recorder.
template <class B>
B backend_with(const BackendTag<B>& tag) {
  return B(tag.table, tag.recorder);
}

/// The table of the backend `r` is registering laws for.
template <class B>
std::shared_ptr<const TableOf<B>> table_ptr(const Registry& r) {
  return std::any_cast<std::shared_ptr<const TableOf<B>>>(r.backend());
}

/// The backend at registration time (its Euler conventions and interpolators are listed then), recording nowhere.
template <class B>
B backend_at(const Registry& r) {
  return B(table_ptr<B>(r).get(), nullptr);
}

/// Whether the registered backend has capability c.
template <class B>
bool has(const Registry& r, Capability c) {
  return table_ptr<B>(r)->has(c);
}

/// Interpolation method i of the backend, its calls recorded into `recorder`.
template <class B>
auto method_fn(const std::shared_ptr<const TableOf<B>>& table, Trace* recorder, std::size_t i) {
  return B(table.get(), recorder).interpolator(i).fn;
}

using Needs = std::initializer_list<Capability>;

/// Add the law `id` when the backend has every capability in `needs`, otherwise record it as
/// n/a with "backend has no <needs_text>".
template <class B, class Body>
void law(Registry& r, Needs needs, std::string id, std::string text, std::string tolerance, std::string functions,
         std::string needs_text, Body body, bool expected_to_fail = false) {
  std::shared_ptr<const TableOf<B>> table = table_ptr<B>(r);
  if (table->has_all(needs)) {
    r.add(std::move(id), std::move(text), std::move(tolerance), std::move(functions),
          std::function<void(Trace*)>([body, table](Trace* rec) { body(BackendTag<B>{rec, table.get()}); }),
          expected_to_fail);
  } else {
    r.not_applicable(std::move(id), std::move(text), std::move(tolerance), "backend has no " + needs_text);
  }
}

}  // namespace orientcheck

/// The first lines of a law body: BK is the backend type, T its scalar, bk the backend the law
/// calls (bk.multiply(a, b)), recording into the runner's recorder.
#define OC_BACKEND(tag)                                                   \
  using BK = typename decltype(tag)::type;                                \
  using T = typename BK::scalar;                                          \
  [[maybe_unused]] const BK bk = ::orientcheck::backend_with<BK>(tag);    \
  (void)sizeof(T)
