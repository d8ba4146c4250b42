// cli/conformance.cpp — `orientcheck conformance` (see conformance.hpp and reports/README.md for
// the JSON schema).
//
// For every backend (orient's core first, as the baseline that must pass everything, then every
// third-party library at every precision it has) and every property of the catalogue: run the
// property with the fixed seed and case count. A failed property's shrunk case is replayed once
// with tracing on (orientcheck/traced.hpp), which lists every library call in that case with
// orient's answer computed in MPFR; the worst call is the failure's error. Failures are then
// grouped into findings (library × function × kind of error) and ranked by severity.
#include "conformance.hpp"
#include "write_file.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "orientcheck/backend_list.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/registry.hpp"
#include "orientcheck/traced.hpp"

namespace orientcheck::cli {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* schema_id = "orientcheck-conformance/1";

struct Backend {
  std::string library, version, precision;
  std::map<std::string, std::string> library_functions;
  std::function<Registry()> make;
  bool baseline = false;  // orient's own core
};

struct Result {
  const Backend* backend = nullptr;
  std::string property, law, tolerance;
  Status status = Status::pass;
  int cases = 0;
  std::string message;  // failure description, or why n/a
  std::vector<std::pair<std::string, std::string>> counterexample;
  std::string reproduce;
  std::vector<std::string> functions;  // library functions involved
  std::vector<TraceEntry> evidence;    // the replayed case's library calls
  int worst = -1;                      // index into evidence
  bool expected_to_fail = false;

  const TraceEntry* worst_entry() const { return worst < 0 ? nullptr : &evidence[static_cast<std::size_t>(worst)]; }
  ErrorKind kind() const { return worst_entry() ? worst_entry()->kind : ErrorKind::agrees; }
  bool attributed() const { return kind() != ErrorKind::agrees; }
};

std::vector<Backend> all_backends() {
  std::vector<Backend> out;
  out.push_back({"orient", "0.1.0", "float", {}, [] { return orient_core_catalogue_float(); }, true});
  out.push_back({"orient", "0.1.0", "double", {}, [] { return orient_core_catalogue_double(); }, true});
  for (BackendCatalogue& c : third_party_catalogues())
    out.push_back({c.library, c.version, c.precision, c.library_functions, c.make, false});
  // float before double within a library, libraries in alphabetical order after orient.
  std::stable_sort(out.begin(), out.end(), [](const Backend& a, const Backend& b) {
    if (a.baseline != b.baseline) return a.baseline;
    if (a.library != b.library) return a.library < b.library;
    return a.precision > b.precision;  // "float" > "double": float first
  });
  return out;
}

bool selected(const std::vector<std::string>& wanted, const std::string& value) {
  if (wanted.empty()) return true;
  for (const std::string& w : wanted) {
    if (!w.empty() && w.back() == '*') {
      if (value.compare(0, w.size() - 1, w, 0, w.size() - 1) == 0) return true;
    } else if (w == value) {
      return true;
    }
  }
  return false;
}

/// Split "a, f(x, y), b" at the top-level commas.
std::vector<std::string> split_functions(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '(' || c == '[' || c == '<') ++depth;
    if (c == ')' || c == ']' || c == '>') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    if (!(cur.empty() && c == ' ')) cur += c;
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

/// The property's capabilities named by the library's own functions.
std::vector<std::string> library_functions_of(const Property& p, const Backend& b) {
  std::vector<std::string> out;
  for (const std::string& f : split_functions(p.functions)) {
    const auto it = b.library_functions.find(f);
    const std::string name = it == b.library_functions.end() ? f : it->second;
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

/// The library function behind one traced call: "rotate" → the adapter's library function;
/// "euler.from_quat[...]", "interpolate[...]" carry the convention/method, whose library
/// functions are the property's.
std::string function_of(const TraceEntry& e, const Result& r) {
  if (!e.functions.empty()) {
    const std::size_t b = e.capability.find('[');
    return e.functions + (b == std::string::npos ? "" : " " + e.capability.substr(b));
  }
  const auto it = r.backend->library_functions.find(e.capability);
  if (it != r.backend->library_functions.end()) return it->second;
  std::string joined;
  for (const std::string& f : r.functions) joined += (joined.empty() ? "" : ", ") + f;
  return e.capability + (joined.empty() ? "" : " (" + joined + ")");
}

/// RC_FAIL messages start with __FILE__: keep the path from the source tree's top, so that the
/// report does not depend on where the tree was cloned.
std::string relative_paths(std::string s) {
  for (const char* top : {"properties/", "lib/"}) {
    for (std::size_t at = s.find(top); at != std::string::npos; at = s.find(top, at + 1)) {
      std::size_t begin = at;
      while (begin > 0 && s[begin - 1] != ' ' && s[begin - 1] != '\n') --begin;
      if (begin < at && s[begin] == '/') {
        s.erase(begin, at - begin);
        at = begin;
      }
    }
  }
  return s;
}

rc::detail::TestParams params_for(const ConformanceOptions& o) {
  rc::detail::TestParams params;
  params.seed = o.seed;
  params.maxSuccess = o.cases;
  params.maxSize = 100;  // pitfalls.md: larger sizes hit an undefined shift in this RapidCheck
  return params;
}

std::string test_id(const Backend& b, const Property& p) { return b.library + "/" + b.precision + "/" + p.id; }

Result run_one(const Backend& b, const Property& p, const rc::detail::TestParams& params) {
  Result r;
  r.backend = &b;
  r.property = p.id;
  r.law = p.law;
  r.tolerance = p.tolerance;
  r.expected_to_fail = p.expected_to_fail;
  r.functions = library_functions_of(p, b);
  const Outcome o = run(p, test_id(b, p), params);
  r.status = o.status;
  r.cases = o.cases;
  r.message = relative_paths(o.message);
  r.counterexample = o.counterexample;
  r.reproduce = o.reproduce;
  if (o.status == Status::fail && o.shrunk_case) {
    Trace& t = current_trace();
    t.enabled = true;
    replay(p, test_id(b, p), *o.shrunk_case, [] { current_trace().entries.clear(); }, params);
    t.enabled = false;
    r.evidence = std::move(t.entries);
    t.entries.clear();
    for (std::size_t i = 0; i < r.evidence.size(); ++i) {
      const TraceEntry& e = r.evidence[i];
      const TraceEntry* w = r.worst_entry();
      const double ee = e.error_eps == e.error_eps ? e.error_eps : 1e300;
      const double we = w == nullptr ? -1 : (w->error_eps == w->error_eps ? w->error_eps : 1e300);
      if (w == nullptr || e.kind > w->kind || (e.kind == w->kind && ee > we)) r.worst = static_cast<int>(i);
    }
  }
  return r;
}

std::string status_name(const Result& r) {
  switch (r.status) {
    case Status::pass: return "pass";
    case Status::fail: return "fail";
    case Status::not_applicable: return "n/a";
    case Status::gave_up: return "error";  // the generator gave up: a catalogue problem, not a verdict
    case Status::error: return "error";
  }
  return "error";
}

int severity(ErrorKind k) { return static_cast<int>(k); }

std::string reproduce_command(const Result& r, const ConformanceOptions& o) {
  return fmt::format("build/bin/orientcheck conformance --libraries {} --precisions {} --properties '{}' --seed {} --cases {} -v",
                     r.backend->library, r.backend->precision, r.property, o.seed, o.cases);
}

std::string canonical_command(const ConformanceOptions& o) {
  std::string s = fmt::format("build/bin/orientcheck conformance --seed {} --cases {}", o.seed, o.cases);
  auto list = [](const std::vector<std::string>& v) {
    std::string j;
    for (const auto& x : v) j += (j.empty() ? "" : ",") + x;
    return j;
  };
  if (!o.libraries.empty()) s += " --libraries " + list(o.libraries);
  if (!o.precisions.empty()) s += " --precisions " + list(o.precisions);
  if (!o.properties.empty()) s += " --properties '" + list(o.properties) + "'";
  return s;
}

json entry_json(const TraceEntry& e) {
  json j;
  j["call"] = e.capability;
  if (!e.functions.empty()) j["functions"] = e.functions;
  j["inputs"] = e.inputs;
  j["observed"] = e.observed;
  j["expected"] = e.expected;
  j["measure"] = e.measure;
  j["error"] = e.error;  // NaN is written as null
  j["error_eps"] = e.error_eps;
  j["kind"] = to_string(e.kind);
  if (!e.note.empty()) j["note"] = e.note;
  return j;
}

/// A finding: the failures of one library whose worst call is the same function with the same
/// kind of error, over precisions and laws.
struct Finding {
  std::string library, version, function;
  ErrorKind kind = ErrorKind::agrees;
  std::vector<const Result*> failures;
  const Result* representative = nullptr;  // the largest error
};

std::vector<Finding> findings_of(const std::vector<Result>& results) {
  std::map<std::tuple<std::string, std::string, int>, Finding> groups;
  for (const Result& r : results) {
    if (r.status != Status::fail || r.backend->baseline || !r.attributed()) continue;
    const TraceEntry& w = *r.worst_entry();
    const std::string fn = function_of(w, r);
    Finding& f = groups[{r.backend->library, fn, severity(w.kind)}];
    f.library = r.backend->library;
    f.version = r.backend->version;
    f.function = fn;
    f.kind = w.kind;
    f.failures.push_back(&r);
    const auto err = [](const Result* x) {
      const TraceEntry* e = x->worst_entry();
      if (e == nullptr) return 0.0;
      return e->error_eps == e->error_eps ? e->error_eps : 1e300;
    };
    if (f.representative == nullptr || err(&r) > err(f.representative)) f.representative = &r;
  }
  std::vector<Finding> out;
  for (auto& [key, f] : groups) out.push_back(std::move(f));
  std::stable_sort(out.begin(), out.end(), [](const Finding& a, const Finding& b) {
    if (a.kind != b.kind) return a.kind > b.kind;
    if (a.library != b.library) return a.library < b.library;
    return a.function < b.function;
  });
  return out;
}

std::string finding_sentence(const Finding& f) {
  const Result& r = *f.representative;
  const TraceEntry& w = *r.worst_entry();
  std::set<std::string> precisions;
  for (const Result* x : f.failures) precisions.insert(x->backend->precision);
  std::string prec;
  for (const auto& p : precisions) prec += (prec.empty() ? "" : ", ") + p;
  std::string err = w.error == w.error ? fmt::format("{:.3g} ({}; {:.3g} ε of {})", w.error, w.measure, w.error_eps,
                                                     r.backend->precision)
                                       : std::string("NaN/Inf");
  return fmt::format("{} {} ({}): `{}` — {}: error {} at input {}; observed {}, orient in MPFR: {}{}", f.library, f.version,
                     prec, f.function, to_string(f.kind), err, w.inputs, w.observed,
                     w.expected.empty() ? "(none)" : w.expected, w.note.empty() ? "" : " [" + w.note + "]");
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += "<br>";
    else out += c;
  }
  return out;
}


json make_json(const ConformanceOptions& o, const std::vector<Backend>& backends, const std::vector<Result>& results,
               const std::vector<Finding>& findings) {
  json j;
  j["schema"] = schema_id;
  j["provenance"] = {{"command", canonical_command(o)},
                     {"seed", o.seed},
                     {"cases", o.cases},
                     {"max_size", 100},
                     {"compiler", std::string("g++ ") + __VERSION__},
                     {"reference", "orient evaluated in Boost.Multiprecision mpfr_float_backend<40> (134 bits)"}};
  json libs = json::array();
  for (const Backend& b : backends)
    libs.push_back({{"library", b.library},
                    {"library_version", b.version},
                    {"precision", b.precision},
                    {"baseline", b.baseline},
                    {"functions", b.library_functions}});
  j["libraries"] = libs;
  json rs = json::array();
  for (const Result& r : results) {
    json x;
    x["library"] = r.backend->library;
    x["library_version"] = r.backend->version;
    x["precision"] = r.backend->precision;
    x["property"] = r.property;
    x["status"] = status_name(r);
    x["cases"] = r.cases;
    if (r.status == Status::not_applicable) x["reason"] = r.message;
    if (r.status == Status::fail || r.status == Status::error || r.status == Status::gave_up) {
      x["law"] = r.law;
      x["tolerance"] = r.tolerance;
      x["functions"] = r.functions;
      json ce = json::array();
      for (const auto& [type, value] : r.counterexample) ce.push_back({{"type", type}, {"value", value}});
      x["counterexample"] = ce;
      x["message"] = r.message;
      if (r.expected_to_fail) x["expected_to_fail"] = true;
      if (const TraceEntry* w = r.worst_entry()) {
        x["error"] = {{"kind", to_string(w->kind)},
                      {"severity", severity(w->kind)},
                      {"call", w->capability},
                      {"measure", w->measure},
                      {"value", w->error},
                      {"eps", w->error_eps},
                      {"observed", w->observed},
                      {"expected", w->expected}};
      } else {
        x["error"] = {{"kind", "unknown"}, {"severity", 0}};
      }
      x["attributed"] = r.attributed();
      json ev = json::array();
      for (const TraceEntry& e : r.evidence) ev.push_back(entry_json(e));
      x["evidence"] = ev;
      x["reproduce"] = {{"command", reproduce_command(r, o)}, {"rc_params", "reproduce=" + r.reproduce}};
    }
    rs.push_back(x);
  }
  j["results"] = rs;
  json fs = json::array();
  int rank = 0;
  for (const Finding& f : findings) {
    json laws = json::array();
    for (const Result* r : f.failures) laws.push_back(r->backend->precision + " " + r->property);
    fs.push_back({{"rank", ++rank},
                  {"library", f.library},
                  {"library_version", f.version},
                  {"function", f.function},
                  {"kind", to_string(f.kind)},
                  {"severity", severity(f.kind)},
                  {"summary", finding_sentence(f)},
                  {"failures", laws},
                  {"reproduce", reproduce_command(*f.representative, o)}});
  }
  j["findings"] = fs;
  return j;
}

std::string make_markdown(const ConformanceOptions& o, const std::vector<Backend>& backends,
                          const std::vector<Result>& results, const std::vector<Finding>& findings) {
  std::ostringstream s;
  s << "# Conformance report\n\n"
    << "The property catalogue (properties/README.md) run unchanged against orient's core and every third-party "
       "library adapter (properties/backends/), at a fixed seed. Every failure's shrunk counterexample was replayed "
       "with each library call recorded beside orient's answer for the same inputs in MPFR (134 bits); the error of "
       "a failure is its worst call. Generated by:\n\n"
    << "    " << canonical_command(o) << "\n\n"
    << "Seed " << o.seed << ", " << o.cases << " cases per property (RapidCheck max_size 100). Nothing in the "
    << "catalogue is loosened per library. A failure is *attributed* to the library when a call in the replayed case "
    << "is more than " << agrees_ulps << " ε from the MPFR reference; kinds, by severity: NaN/Inf > garbage "
    << "(non-unit by > 1e-3, or a wrong algebraic value) > wrong rotation (> 1e-3 rad) > wrong branch (right "
    << "rotation, angles outside the promised ranges) > lost precision (> " << agrees_ulps << " ε).\n\n";

  // ---- summary ----
  s << "## Summary\n\n| library | version | precision | pass | fail | n/a | error |\n|---|---|---|---:|---:|---:|---:|\n";
  for (const Backend& b : backends) {
    int pass = 0, fail = 0, na = 0, err = 0;
    for (const Result& r : results) {
      if (r.backend != &b) continue;
      const std::string st = status_name(r);
      (st == "pass" ? pass : st == "fail" ? fail : st == "n/a" ? na : err)++;
    }
    s << "| " << b.library << (b.baseline ? " (baseline)" : "") << " | " << b.version << " | " << b.precision << " | "
      << pass << " | " << fail << " | " << na << " | " << err << " |\n";
  }

  // ---- findings ----
  s << "\n## Findings, most severe first\n\n";
  if (findings.empty()) s << "None.\n";
  int rank = 0;
  for (const Finding& f : findings) {
    s << ++rank << ". **" << to_string(f.kind) << "** — " << md_escape(finding_sentence(f)) << "  \n   Laws: ";
    for (std::size_t i = 0; i < f.failures.size(); ++i)
      s << (i ? ", " : "") << "`" << f.failures[i]->property << "` (" << f.failures[i]->backend->precision << ")";
    s << "  \n   Reproduce: `" << reproduce_command(*f.representative, o) << "`\n";
  }
  int unattributed = 0;
  for (const Result& r : results)
    if (r.status == Status::fail && !r.backend->baseline && !r.attributed()) ++unattributed;
  if (unattributed > 0) {
    s << "\nFailures not attributed to the library (every call within " << agrees_ulps
      << " ε of the MPFR reference — the law, not the library, would be at fault; see details):\n\n";
    for (const Result& r : results)
      if (r.status == Status::fail && !r.backend->baseline && !r.attributed())
        s << "- " << r.backend->library << " " << r.backend->precision << " `" << r.property << "`\n";
  }

  // ---- matrix ----
  s << "\n## Matrix\n\n✓ pass, ✗ fail, · n/a (the library lacks the capability), E error.\n\n| property |";
  for (const Backend& b : backends) s << " " << b.library << " " << (b.precision == "float" ? "f" : "d") << " |";
  s << "\n|---|";
  for (std::size_t i = 0; i < backends.size(); ++i) s << ":-:|";
  s << "\n";
  std::vector<std::string> order;
  std::map<std::pair<std::string, const Backend*>, const Result*> cell;
  for (const Result& r : results) {
    if (std::find(order.begin(), order.end(), r.property) == order.end()) order.push_back(r.property);
    cell[{r.property, r.backend}] = &r;
  }
  for (const std::string& prop : order) {
    s << "| `" << md_escape(prop) << "` |";
    for (const Backend& b : backends) {
      const auto it = cell.find({prop, &b});
      if (it == cell.end()) {
        s << "  |";
        continue;
      }
      const std::string st = status_name(*it->second);
      s << " " << (st == "pass" ? "✓" : st == "fail" ? "✗" : st == "n/a" ? "·" : "E") << " |";
    }
    s << "\n";
  }

  // ---- details ----
  s << "\n## Failures in detail\n";
  for (const Result& r : results) {
    if (r.status != Status::fail && r.status != Status::error && r.status != Status::gave_up) continue;
    s << "\n### " << r.backend->library << " " << r.backend->version << " " << r.backend->precision << ": `"
      << r.property << "`\n\n";
    s << "- law: " << md_escape(r.law) << "\n- tolerance: " << md_escape(r.tolerance) << "\n- library functions: ";
    for (std::size_t i = 0; i < r.functions.size(); ++i) s << (i ? ", " : "") << "`" << r.functions[i] << "`";
    s << "\n- after " << r.cases << " passing cases; shrunk counterexample:\n";
    for (const auto& [type, value] : r.counterexample) s << "  - `" << md_escape(type) << " = " << md_escape(value) << "`\n";
    s << "- law's verdict: " << md_escape(r.message) << "\n";
    if (const TraceEntry* w = r.worst_entry()) {
      s << "- error: **" << to_string(w->kind) << "**, " << w->measure << " = " << fmt::format("{:.6g}", w->error) << " ("
        << fmt::format("{:.4g}", w->error_eps) << " ε) in `" << w->capability << "`"
        << (r.attributed() ? "" : " — not attributed: every call agrees with the MPFR reference") << "\n";
      s << "\n| call | inputs | observed | orient in MPFR | error | kind |\n|---|---|---|---|---|---|\n";
      for (const TraceEntry& e : r.evidence) {
        s << "| `" << md_escape(e.capability) << "` | " << md_escape(e.inputs) << " | " << md_escape(e.observed) << " | "
          << md_escape(e.expected.empty() ? "—" : e.expected) << " | "
          << (e.error == e.error ? fmt::format("{:.3g} ({:.3g} ε)", e.error, e.error_eps) : std::string("NaN")) << " | "
          << to_string(e.kind) << (e.note.empty() ? "" : "; " + md_escape(e.note)) << " |\n";
      }
    } else {
      s << "- error: no library call recorded in the replayed case\n";
    }
    s << "\nReproduce: `" << reproduce_command(r, o) << "`\n";
  }
  return s.str();
}

}  // namespace

int run_conformance(const ConformanceOptions& o) {
  if (o.cases < 1) {
    std::cerr << "orientcheck conformance: --cases must be at least 1\n";
    return 2;
  }
  const std::vector<Backend> every = all_backends();
  if (o.list) {
    for (const Backend& b : every) std::cout << b.library << " " << b.version << " " << b.precision << "\n";
    return 0;
  }
  for (const std::string& l : o.libraries) {
    if (std::none_of(every.begin(), every.end(), [&](const Backend& b) { return b.library == l; })) {
      std::cerr << "orientcheck conformance: unknown library '" << l << "' (see --list)\n";
      return 2;
    }
  }
  for (const std::string& p : o.precisions) {
    if (p != "float" && p != "double") {
      std::cerr << "orientcheck conformance: unknown precision '" << p << "' (float, double)\n";
      return 2;
    }
  }
  std::vector<Backend> backends;
  for (const Backend& b : every)
    if (selected(o.libraries, b.library) && selected(o.precisions, b.precision)) backends.push_back(b);
  if (backends.empty()) {
    std::cerr << "orientcheck conformance: no backend has that library at that precision (see --list)\n";
    return 2;
  }

  const rc::detail::TestParams params = params_for(o);
  std::vector<Result> results;
  results.reserve(backends.size() * 300);
  bool core_failed = false;
  std::size_t matched = 0;
  for (const Backend& b : backends) {
    const auto start = std::chrono::steady_clock::now();
    const Registry reg = b.make();
    int pass = 0, fail = 0, na = 0;
    for (const Property& p : reg.properties()) {
      if (!selected(o.properties, p.id)) continue;
      ++matched;
      Result r = run_one(b, p, params);
      // A known-defective method (orient's slide-46 literal) must fail its known laws.
      if (r.expected_to_fail) r.status = r.status == Status::fail ? Status::pass : Status::fail;
      (r.status == Status::pass ? pass : r.status == Status::not_applicable ? na : fail)++;
      if (b.baseline && r.status != Status::pass && r.status != Status::not_applicable) core_failed = true;
      if (o.verbose && r.status == Status::fail) {
        std::cerr << "FAIL " << test_id(b, p) << "\n  " << r.law << "\n" << r.message << "\n";
        for (const auto& [type, value] : r.counterexample) std::cerr << "  " << type << " = " << value << "\n";
        for (const TraceEntry& e : r.evidence)
          std::cerr << "  call " << e.capability << "(" << e.inputs << ")\n    observed " << e.observed
                    << "\n    orient in MPFR " << e.expected << "\n    " << e.measure << " = " << e.error << " ("
                    << e.error_eps << " eps): " << to_string(e.kind) << (e.note.empty() ? "" : "; " + e.note) << "\n";
      }
      results.push_back(std::move(r));
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << fmt::format("{:<8} {:<10} {:<6}: {:3} pass, {:3} fail, {:3} n/a  ({:.0f} s)\n", b.library, b.version,
                             b.precision, pass, fail, na, secs);
  }
  if (matched == 0) {
    std::cerr << "orientcheck conformance: no property matches --properties\n";
    return 2;
  }
  const std::vector<Finding> findings = findings_of(results);
  const std::string json_path = o.json_path.empty() ? o.out_dir + "/conformance.json" : o.json_path;
  const std::string md_path = o.markdown_path.empty() ? o.out_dir + "/conformance.md" : o.markdown_path;
  if (json_path != "-" && !write_atomically(json_path, make_json(o, backends, results, findings).dump(1) + "\n", "orientcheck conformance"))
    return 2;
  if (md_path != "-" && !write_atomically(md_path, make_markdown(o, backends, results, findings), "orientcheck conformance")) return 2;
  std::cerr << findings.size() << " findings in third-party libraries";
  if (json_path != "-") std::cerr << "; wrote " << json_path;
  if (md_path != "-") std::cerr << " and " << md_path;
  std::cerr << "\n";
  if (core_failed) {
    std::cerr << "orientcheck conformance: orient's own core failed a law (a bug in lib/)\n";
    return 1;
  }
  return 0;
}

void add_conformance_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ConformanceOptions>();
  CLI::App* sub = app.add_subcommand(
      "conformance", "Run the property catalogue on orient's core and every library backend; write a report");
  sub->add_option("--seed", options->seed, "RapidCheck seed of every property")->capture_default_str();
  sub->add_option("--cases", options->cases, "Successful cases per property")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--libraries", options->libraries, "Only these libraries (comma-separated; orient is the core)")
      ->delimiter(',');
  sub->add_option("--precisions", options->precisions, "Only these precisions: float, double")->delimiter(',');
  sub->add_option("--properties", options->properties, "Only these property ids (comma-separated; 'prefix*' matches a prefix)")
      ->delimiter(',');
  sub->add_option("--out-dir", options->out_dir, "Directory for conformance.json and conformance.md")->capture_default_str();
  sub->add_option("--json", options->json_path, "JSON output file ('-': none)");
  sub->add_option("--markdown", options->markdown_path, "Markdown output file ('-': none)");
  sub->add_flag("--list", options->list, "List the backends and exit");
  sub->add_flag("-v,--verbose", options->verbose, "Print each failure with its replayed library calls on stderr");
  sub->callback([options, &exit_code] { exit_code = run_conformance(*options); });
}

}  // namespace orientcheck::cli
