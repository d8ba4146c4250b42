// cli/diff.cpp — `orientcheck diff OLD.json NEW.json`: the regressions and improvements between two
// accuracy results (orientcheck-accuracy/1). Exit 0 no regression, 1 a regression, 2 usage or a
// malformed file.
#include "diff.hpp"
#include "numeric_options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace orientcheck::cli {
namespace {

using json = nlohmann::ordered_json;

struct DiffOptions {
  std::string old_path, new_path;
  double threshold = 0.1;  // relative change that counts
};

/// The metrics compared: larger is worse for each.
const char* const compared[] = {"angle_error_max", "angle_error_rms", "ulp_max", "norm_error_max", "velocity_error_max",
                                "endpoint_error_max"};

/// method|precision|study|range -> the result object.
std::map<std::string, json> load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  json doc;
  try {
    doc = json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + " is not valid JSON: " + e.what());
  }
  if (!doc.is_object() || doc.value("schema", "") != "orientcheck-accuracy/1" || !doc.contains("results") || !doc["results"].is_array())
    throw std::runtime_error(path + " is not an orientcheck-accuracy/1 file (schema and results)");
  std::map<std::string, json> out;
  for (const json& r : doc["results"]) {
    if (!r.is_object() || !r.contains("method") || !r.contains("precision") || !r.contains("study") || !r.contains("range"))
      throw std::runtime_error(path + ": a result lacks method, precision, study or range");
    out[r["method"].get<std::string>() + "|" + r["precision"].get<std::string>() + "|" + r["study"].get<std::string>() + "|" +
        r["range"].get<std::string>()] = r;
  }
  return out;
}

/// A metric's value: a number, NaN (the string "NaN": the method produced NaN), or absent (null).
std::optional<double> value_of(const json& r, const char* key) {
  if (!r.contains(key) || r[key].is_null()) return std::nullopt;
  if (r[key].is_string()) return std::numeric_limits<double>::quiet_NaN();
  if (!r[key].is_number()) throw std::runtime_error(std::string("field ") + key + " is neither a number, \"NaN\" nor null");
  return r[key].get<double>();
}

int run_diff(const DiffOptions& o) {
  std::map<std::string, json> a, b;
  try {
    a = load(o.old_path);
    b = load(o.new_path);
  } catch (const std::exception& e) {
    std::cerr << "orientcheck diff: " << e.what() << "\n";
    return 2;
  }
  if (!(o.threshold >= 0)) {
    std::cerr << "orientcheck diff: --threshold must be >= 0\n";
    return 2;
  }
  std::vector<std::string> regressions, improvements, notes;
  try {
    for (const auto& [key, ra] : a) {
      const auto it = b.find(key);
      if (it == b.end()) {
        notes.push_back(key + ": only in " + o.old_path);
        continue;
      }
      for (const char* m : compared) {
        const auto va = value_of(ra, m), vb = value_of(it->second, m);
        if (!va || !vb) continue;
        const std::string what = fmt::format("{} {}: {:.4e} -> {:.4e}", key, m, *va, *vb);
        if (std::isnan(*vb) && !std::isnan(*va)) regressions.push_back(what + " (NaN results)");
        else if (std::isnan(*va) && !std::isnan(*vb)) improvements.push_back(what + " (no more NaN)");
        else if (*vb > *va * (1 + o.threshold) && *vb > *va) regressions.push_back(fmt::format("{} (x{:.3g})", what, *va > 0 ? *vb / *va : std::numeric_limits<double>::infinity()));
        else if (*vb < *va * (1 - o.threshold)) improvements.push_back(fmt::format("{} (x{:.3g})", what, *vb / *va));
      }
    }
    for (const auto& [key, rb] : b)
      if (!a.count(key)) notes.push_back(key + ": only in " + o.new_path);
  } catch (const std::exception& e) {
    std::cerr << "orientcheck diff: " << e.what() << "\n";
    return 2;
  }
  for (const auto& s : regressions) std::cout << "REGRESSION  " << s << "\n";
  for (const auto& s : improvements) std::cout << "improvement " << s << "\n";
  for (const auto& s : notes) std::cout << "note        " << s << "\n";
  std::cout << fmt::format("orientcheck diff: {} regressions, {} improvements (threshold {:g} relative) over {} common results\n",
                           regressions.size(), improvements.size(), o.threshold, a.size());
  return regressions.empty() ? 0 : 1;
}

}  // namespace

void add_diff_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<DiffOptions>();
  CLI::App* sub = app.add_subcommand("diff", "Regressions and improvements between two accuracy results (exit 1 on a regression)");
  sub->add_option("old", o->old_path, "The baseline (orientcheck accuracy --json)")->required();
  sub->add_option("new", o->new_path, "The candidate")->required();
  sub->add_option("--threshold", o->threshold, "Relative change that counts (0.1 = 10 %)")->capture_default_str()->check(finite_at_least(0));
  sub->callback([o, &exit_code] { exit_code = run_diff(*o); });
}

}  // namespace orientcheck::cli
