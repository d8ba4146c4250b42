// The method registry (methods.hpp): every interpolation method of the method catalogue
// (methods/include/orientcheck/methods/catalogue.hpp), instantiated in every precision.
#include "orientcheck/accuracy/methods.hpp"

#include <algorithm>
#include <utility>

#include "fma_methods.hpp"
#if defined(ORIENTCHECK_HAVE_FMA_TWINS)
#include "fma_twins.hpp"
#endif
#include <orientcheck/methods/catalogue.hpp>

namespace orientcheck::accuracy {

#if defined(ORIENTCHECK_HAVE_FMA_TWINS)
bool fma_supported() { return __builtin_cpu_supports("fma") != 0; }
const char* fma_flags() { return ORIENTCHECK_FMA_FLAGS; }

void attach_fma_twins(std::vector<Method>& registry) {
  if (!fma_supported()) return;
  for (auto& [name, fn] : fma_float_methods())
    for (Method& m : registry)
      if (m.name == name) m.in_float_fma = std::move(fn);
}
#else
bool fma_supported() { return false; }
const char* fma_flags() { return ""; }
void attach_fma_twins(std::vector<Method>&) {}
#endif

namespace {

std::vector<Method> make_registry() {
  std::vector<Method> r;
  methods::for_each_method([&r](const methods::MethodInfo& info, auto f) {
    add(r, info.name, info.functions, info.traits.normalizes, info.traits.exact_slerp, f);
    r.back().info = methods::find(info.name);
  });
  attach_fma_twins(r);
  return r;
}

}  // namespace

std::vector<Method>& registry() {
  static std::vector<Method> all = make_registry();
  return all;
}
const std::vector<Method>& methods() { return registry(); }

std::vector<const Method*> select_methods(const std::vector<std::string>& names, std::vector<std::string>& unknown) {
  std::vector<const Method*> out;
  const auto& all = methods();
  if (names.empty() || (names.size() == 1 && names[0] == "all")) {
    for (const Method& m : all) out.push_back(&m);
    return out;
  }
  for (const std::string& n : names) {
    bool found = false;
    for (const Method& m : all) {
      const bool match = (!n.empty() && n.back() == '*') ? m.name.compare(0, n.size() - 1, n, 0, n.size() - 1) == 0 : m.name == n;
      if (match && std::find(out.begin(), out.end(), &m) == out.end()) {
        out.push_back(&m);
        found = true;
      } else if (match) {
        found = true;
      }
    }
    if (!found) unknown.push_back(n);
  }
  return out;
}

}  // namespace orientcheck::accuracy
