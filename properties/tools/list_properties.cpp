// orientcheck-properties: lists the property catalogue (as instantiated for orient's core in
// double) — for properties/README.md, which embeds its --markdown output.
//   build/bin/orientcheck-properties [--markdown]
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "orientcheck/core_catalogues.hpp"

namespace {
std::string escape(std::string s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}
/// "interp.accuracy[slerp]" -> "interp.accuracy"
std::string law_of(const std::string& id) {
  const auto b = id.find('[');
  return b == std::string::npos ? id : id.substr(0, b);
}
}  // namespace

int main(int argc, char** argv) {
  bool markdown = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--markdown") == 0) {
      markdown = true;
    } else {
      std::cerr << "usage: " << argv[0] << " [--markdown]\n";
      return 2;
    }
  }
  const orientcheck::Registry reg = orientcheck::orient_core_catalogue_double();
  // One row per law; per-method instances are collapsed into their law with the method list.
  std::map<std::string, std::pair<const orientcheck::Property*, std::string>> laws;
  std::vector<std::string> order;
  for (const auto& p : reg.properties()) {
    const std::string law = law_of(p.id);
    auto it = laws.find(law);
    const auto b = p.id.find('[');
    const std::string method = b == std::string::npos ? "" : p.id.substr(b + 1, p.id.size() - b - 2);
    if (it == laws.end()) {
      laws[law] = {&p, method};
      order.push_back(law);
    } else if (!method.empty()) {
      it->second.second += ", " + method;
    }
  }
  if (markdown) {
    std::cout << "| # | property | law | tolerance and why |\n|---|---|---|---|\n";
    int n = 0;
    for (const auto& law : order) {
      const auto& [p, methods] = laws[law];
      std::cout << "| " << ++n << " | `" << law << "`" << (methods.empty() ? "" : "<br>for: " + methods) << " | "
                << escape(p->law) << " | " << escape(p->tolerance) << " |\n";
    }
    std::cout << "\n" << order.size() << " laws, " << reg.properties().size()
              << " properties once instantiated per interpolation method (orient core, double).\n";
  } else {
    for (const auto& p : reg.properties()) std::cout << p.id << "\n";
  }
  return 0;
}
