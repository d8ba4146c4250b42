// orientcheck/erased_backend.hpp — a backend as a table of functions, so that the catalogue is
// compiled once per scalar type instead of once per library and type.
//
// Instantiating the whole catalogue costs ~30 s of compile per instantiation (RapidCheck
// generators and some 250 law bodies). It is instantiated for ErasedBackend<T> only, once per
// scalar type (src/catalogue_<type>.cpp: float, double, long double, mpfr100). A library's
// adapter B enters through erase_backend<B>(), which fills a BackendTable<T> — one
// std::function per capability of capabilities.hpp, empty for the capabilities B lacks — and
// costs only B's own code (and Traced<B>'s, traced.hpp) to compile.
//
// Capabilities are therefore known at run time: a law whose capabilities the table lacks is
// registered as n/a with "backend has no <needs>" (catalogue/law.hpp), exactly as the
// compile-time detection did, and an ErasedBackend member called without its capability throws
// (a catalogue bug, reported by the runner as an error, never a pass).
#pragma once

#include <initializer_list>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "backend.hpp"
#include "bad_input_probes.hpp"
#include "capabilities.hpp"

namespace orientcheck {

struct Trace;

/// The untraced library behind B: B itself, or Traced<X>::untraced (the bad-input probes call
/// the library directly, traced.hpp).
template <class B>
struct untraced_of {
  using type = B;
};
template <class B>
  requires requires { typename B::untraced; }
struct untraced_of<B> {
  using type = typename B::untraced;
};

/// One backend at scalar type T: what it declares and a function per capability, each taking
/// the recorder its calls go to (nullptr: none) before the capability's own parameters.
template <class T>
struct BackendTable {
  std::string name;     // B::name
  std::string version;  // B::version()
  bool has_library_functions = false;
  std::map<std::string, std::string> library_functions;  // B::library_functions(), if any
  bool has_declared_conventions = false;
  std::vector<DeclaredConvention> declared_conventions;  // B::declared_conventions(), if any
  bool has_declared_bad_input = false;
  std::vector<DeclaredBadInput> declared_bad_input;      // B::declared_bad_input(), if any
  bool has_api_functions = false;
  std::vector<ApiFunction> api_functions;                // B::api_functions(), if any
  bool checks_bad_input = false;                          // B::checks_bad_input
  /// bad_input_probes<untraced B>() (bad_input_probes.hpp).
  std::function<std::vector<BadInputProbe<T>>()> bad_input_probes;

#define ORIENTCHECK_TABLE_FIELD(name, Concept, R, ...) std::function<R(Trace* __VA_OPT__(, ) __VA_ARGS__)> name;
  ORIENTCHECK_CAPABILITIES(ORIENTCHECK_TABLE_FIELD)
#undef ORIENTCHECK_TABLE_FIELD
  /// Interpolation method i alone (set with `interpolators`): a law's body fetches its method per
  /// case, and building every method of the backend each time would dominate the law's cost.
  std::function<Interpolator<T>(Trace*, std::size_t)> interpolator;

  bool has(Capability c) const {
    switch (c) {
#define ORIENTCHECK_TABLE_HAS(name, ...) \
  case Capability::name: return static_cast<bool>(name);
      ORIENTCHECK_CAPABILITIES(ORIENTCHECK_TABLE_HAS)
#undef ORIENTCHECK_TABLE_HAS
      case Capability::checks_bad_input: return checks_bad_input;
    }
    return false;
  }
  bool has_all(std::initializer_list<Capability> cs) const {
    for (Capability c : cs)
      if (!has(c)) return false;
    return true;
  }
  /// The names of the capabilities present, in the order of capabilities.hpp.
  std::vector<std::string> capability_list() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < capability_count; ++i)
      if (has(static_cast<Capability>(i))) out.emplace_back(capability_names[i]);
    return out;
  }
};

/// The backend the catalogue is compiled for: every capability a member that calls the table
/// (with the recorder it was made with).
template <class T>
class ErasedBackend {
 public:
  using scalar = T;
  ErasedBackend(const BackendTable<T>* table, Trace* recorder) : table_(table), rec_(recorder) {}

#define ORIENTCHECK_ERASED_MEMBER(name, Concept, R, ...)                    \
  template <class... A>                                                     \
  R name(A&&... a) const {                                                  \
    if (!table_->name) missing(#name);                                      \
    return table_->name(rec_, std::forward<A>(a)...);                       \
  }
  ORIENTCHECK_CAPABILITIES(ORIENTCHECK_ERASED_MEMBER)
#undef ORIENTCHECK_ERASED_MEMBER

  /// Interpolation method i of interpolators(), recording like it.
  Interpolator<T> interpolator(std::size_t i) const {
    if (!table_->interpolator) missing("interpolators");
    return table_->interpolator(rec_, i);
  }

  const BackendTable<T>& table() const { return *table_; }
  Trace* recorder() const { return rec_; }

 private:
  [[noreturn]] void missing(const char* capability) const {
    throw std::logic_error("catalogue bug: a law called " + std::string(capability) + " of backend '" +
                           table_->name + "', which does not have it");
  }
  const BackendTable<T>* table_;
  Trace* rec_;
};

namespace erase_detail {
/// B made with the recorder when B records (Traced<X>), else a plain B (static members only).
template <class B>
B make(Trace* recorder) {
  if constexpr (std::is_constructible_v<B, Trace*>) {
    return B(recorder);
  } else {
    (void)recorder;
    return B{};
  }
}
}  // namespace erase_detail

/// The table of backend B (a static adapter, or Traced<X> of one): its declarations, and a
/// function for each capability it has.
template <class B>
std::shared_ptr<const BackendTable<typename B::scalar>> erase_backend() {
  using T = typename B::scalar;
  auto t = std::make_shared<BackendTable<T>>();
  t->name = std::string(B::name);
  t->version = B::version();
  if constexpr (HasLibraryFunctions<B>) {
    t->has_library_functions = true;
    t->library_functions = B::library_functions();
  }
  if constexpr (HasDeclaredConventions<B>) {
    t->has_declared_conventions = true;
    t->declared_conventions = B::declared_conventions();
  }
  if constexpr (HasDeclaredBadInput<B>) {
    t->has_declared_bad_input = true;
    t->declared_bad_input = B::declared_bad_input();
  }
  if constexpr (HasApiFunctions<B>) {
    t->has_api_functions = true;
    t->api_functions = B::api_functions();
  }
  t->checks_bad_input = ChecksBadInput<B>;
  t->bad_input_probes = [] { return orientcheck::bad_input_probes<typename untraced_of<B>::type>(); };
#define ORIENTCHECK_ERASE(name, Concept, R, ...)                                    \
  if constexpr (Has##Concept<B>)                                                    \
    t->name = [](Trace* rec, auto&&... a) -> R {                                    \
      return erase_detail::make<B>(rec).name(std::forward<decltype(a)>(a)...);      \
    };
  ORIENTCHECK_CAPABILITIES(ORIENTCHECK_ERASE)
#undef ORIENTCHECK_ERASE
  if constexpr (HasInterpolators<B>)
    t->interpolator = [](Trace* rec, std::size_t i) -> Interpolator<T> {
      const B b = erase_detail::make<B>(rec);
      if constexpr (requires { b.interpolator(i); }) return b.interpolator(i);
      else return Interpolator<T>(b.interpolators().at(i));
    };
  return t;
}

}  // namespace orientcheck
