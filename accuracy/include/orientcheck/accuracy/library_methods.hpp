// orientcheck/accuracy/library_methods.hpp — the one bridge from the library adapters'
// interpolators (properties/backends/, BackendCatalogue) to the accuracy engine's methods.
//
// Each interpolator of a backend becomes the Method "<library>.<name>" in the library's own
// precision(s): a method that a library has in float and in double is one Method with both
// in_float and in_double. It is measured by the rounding and search studies and timed by the
// benchmark; it has no exact-arithmetic twin (the approximation study is lib/'s methods only)
// and no float+fma twin (a library is compiled by its own rules). Used by `orientcheck accuracy`,
// the gate and orientcheck-bench.
#pragma once

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "methods.hpp"
#include "orientcheck/backend_catalogue.hpp"

namespace orientcheck::accuracy {

/// Which interpolators join the registry.
enum class LibraryPaths {
  /// Only those that interpolate along the short arc: the studies compare with the short-arc
  /// reference, against which an as-given method (OGRE's default Slerp, glm::mix) is "wrong" by
  /// design on half the pairs.
  shortest_only,
  /// Every one (the benchmark: an as-given method's speed is as real).
  all,
};

/// Appends the backends' interpolators to registry() as "<library>.<name>", each name once
/// (calling it again changes nothing).
inline void add_library_methods(const std::vector<BackendCatalogue>& backends, LibraryPaths paths) {
  auto& reg = registry();
  const auto add_all = [&](const BackendCatalogue& b, const auto& interpolators) {
    for (const auto& in : interpolators) {
      if (paths == LibraryPaths::shortest_only && !in.traits.shortest_path) continue;
      const std::string name = b.library + "." + in.name;
      auto it = std::find_if(reg.begin(), reg.end(), [&](const Method& m) { return m.name == name; });
      if (it == reg.end()) {
        Method m;
        m.name = name;
        m.functions = in.functions + " (" + b.library + " " + b.version + ")";
        m.normalizes = in.traits.normalizes;
        m.exact_slerp = in.traits.exact_slerp;
        m.shortest_path = in.traits.shortest_path;
        m.library = true;
        reg.push_back(std::move(m));
        it = reg.end() - 1;
      }
      using Fn = std::decay_t<decltype(in.fn)>;
      if constexpr (std::is_same_v<Fn, Interp<float>>) it->in_float = in.fn;
      else it->in_double = in.fn;
    }
  };
  for (const BackendCatalogue& b : backends) {
    if (b.float_interpolators) add_all(b, b.float_interpolators());
    if (b.double_interpolators) add_all(b, b.double_interpolators());
  }
}

}  // namespace orientcheck::accuracy
