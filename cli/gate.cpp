// cli/gate.cpp — the CI correctness gate (gate.hpp): budgets file → property runs and a CI-sized
// accuracy sweep → human summary, JUnit XML, exit code.
#include "gate.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <toml.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "orientcheck/accuracy/library_methods.hpp"
#include "orientcheck/accuracy/methods.hpp"
#include "orientcheck/accuracy/study.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/registry.hpp"
#include "rapidcheck_configuration.hpp"
#include "output_files.hpp"
#include "numeric_options.hpp"

namespace orientcheck::gate {
namespace {

namespace acc = orientcheck::accuracy;
constexpr const char* budgets_schema = "orientcheck-budgets/1";

const std::vector<std::string> precisions{"float", "float+fma", "double", "exact"};
const std::vector<std::string> ranges{"full", "le90"};
const std::vector<std::string> metrics{"angle_error_max", "angle_error_rms", "ulp_max",
                                       "norm_error_max", "velocity_error_max", "endpoint_error_max"};

/// A configuration error: the message already names the file, line and key.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AccuracyBudget {
  std::string method, precision, range, metric;
  double max = 0;
  int line = 0;
};
struct BackendExpectation {
  std::string library, precision;
  std::set<std::string> expected_failures;
  std::vector<std::pair<std::string, toml::value>> failure_entries;  // each id with its place in the file
  int line = 0;  // of its [[conformance.backend]] table
};
struct Budgets {
  std::uint64_t samples = 20000, seed = 20261213;
  int cases = 200;
  std::uint64_t conformance_seed = 20261213;
  std::vector<AccuracyBudget> accuracy;
  std::vector<BackendExpectation> backends;
};

/// One checked item: a property on a backend, or a budget. pass, violated, improved and
/// known_failure ran; not_applicable (the backend lacks a capability the law needs) and
/// nothing_checked (it ran, but no case had anything to check) did not check anything, and are
/// never counted as passes (JUnit <skipped/>).
struct Check {
  std::string suite, name;  // JUnit testsuite and testcase
  enum class Verdict { pass, violated, improved, known_failure, not_applicable, nothing_checked } verdict = Verdict::pass;
  std::string message;  // why (for a violation: the counterexample or the measured value)
  bool partly = false;  // a pass some of whose cases had nothing to check (message: how many were checked)
};

bool ran(const Check& c) {
  return c.verdict != Check::Verdict::not_applicable && c.verdict != Check::Verdict::nothing_checked;
}

/// The RC_TAG texts by which a law says that a case had nothing to check (the catalogue's
/// convention: "backend lists no ...: nothing to check"; the lock-choice law's "not flagged: no
/// choice to check").
bool nothing_to_check(const std::string& tag) {
  return tag.find("nothing to check") != std::string::npos || tag.find("no choice to check") != std::string::npos;
}

/// How many of a passed property's cases checked something, from its tag distribution.
struct CheckedCases {
  int cases = 0, checked = 0;
  std::set<std::string> reasons;  // the nothing-to-check tags seen
};
CheckedCases checked_cases(const Outcome& o) {
  CheckedCases k;
  k.cases = o.cases;
  int nothing = 0;
  for (const auto& [tags, count] : o.tags) {
    const auto it = std::find_if(tags.begin(), tags.end(), nothing_to_check);
    if (it == tags.end()) continue;
    nothing += count;
    // RC_TAG shows a string tag quoted ("\"backend lists no ...\""): the text itself is the reason.
    const std::string& t = *it;
    k.reasons.insert(t.size() >= 2 && t.front() == '"' && t.back() == '"' ? t.substr(1, t.size() - 2) : t);
  }
  k.checked = std::max(0, o.cases - nothing);
  return k;
}

std::string joined(const std::set<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

template <class T>
T get(const toml::value& table, const std::string& key) {
  return toml::find<T>(table, key);  // throws with file:line and the key on a missing key or wrong type
}

std::string one_of(const toml::value& table, const std::string& key, const std::vector<std::string>& allowed) {
  const std::string v = get<std::string>(table, key);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ConfigError(toml::format_error("[error] " + key + " = \"" + v + "\" is not one of " + list, table.as_table().at(key),
                                         "here"));
  }
  return v;
}

/// Every key of `table` is one of `known`. A key the gate does not read is an error naming its
/// line, never ignored: a typo'd table (`[[accuracy.budgets]]`) made a gate that checked nothing
/// and passed, a typo'd key (`sample = 2000`) silently fell back to the default.
void only_known_keys(const toml::value& table, const std::string& where, const std::vector<std::string>& known) {
  for (const auto& [key, value] : table.as_table()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(toml::format_error("[error] unknown key \"" + key + "\" in " + where, value, "the keys of " + where + " are: " + list));
  }
}

/// A whole number in [lo, hi] (a TOML integer; 1e4 is a float and is refused by name).
std::uint64_t whole_number(const toml::value& table, const std::string& key, std::uint64_t lo, std::uint64_t hi) {
  const toml::value& v = table.as_table().at(key);
  const bool ok = v.is_integer() && v.as_integer() >= 0 && static_cast<std::uint64_t>(v.as_integer()) >= lo &&
                  static_cast<std::uint64_t>(v.as_integer()) <= hi;
  if (!ok)
    throw ConfigError(toml::format_error(fmt::format("[error] {} must be a whole number from {} to {}", key, cli::readable_count(lo),
                                                     cli::readable_count(hi)),
                                         v, v.is_floating() ? "a float: write the digits (20000, not 2e4)" : "here"));
  return static_cast<std::uint64_t>(v.as_integer());
}

/// A finite number >= 0: a TOML float or integer (`max = 1` failed with "bad_cast"; `max = inf`
/// was a budget no measurement can exceed; `max = nan` one that every measurement exceeds).
double finite_non_negative(const toml::value& table, const std::string& key) {
  const toml::value& v = table.as_table().at(key);
  double x = std::numeric_limits<double>::quiet_NaN();
  if (v.is_floating()) x = v.as_floating();
  else if (v.is_integer()) x = static_cast<double>(v.as_integer());
  if (!(x >= 0) || !std::isfinite(x))
    throw ConfigError(toml::format_error("[error] " + key + " must be a finite number >= 0", v,
                                         v.is_floating() || v.is_integer() ? "a budget must be exceedable: no inf, nan or negative value"
                                                                           : "not a number"));
  return x;
}

Budgets parse_budgets(const std::string& path) {
  Budgets b;
  toml::value root;
  {
    // toml11 reads a directory as a file of unbounded size (std::bad_alloc): say what it is.
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
      throw ConfigError(path + (std::filesystem::is_directory(st) ? " is a directory" : " is not a regular file") +
                        ", not a budgets file (TOML)");
  }
  try {
    root = toml::parse(path);
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  }
  try {
    only_known_keys(root, "the budgets file", {"schema", "accuracy", "conformance"});
    const std::string schema = get<std::string>(root, "schema");
    if (schema != budgets_schema)
      throw ConfigError(toml::format_error("[error] schema \"" + schema + "\" is not " + budgets_schema,
                                           root.as_table().at("schema"), "this gate reads " + std::string(budgets_schema)));
    if (root.contains("accuracy")) {
      const toml::value& a = toml::find(root, "accuracy");
      only_known_keys(a, "[accuracy]", {"samples", "seed", "budget"});
      if (a.contains("samples")) b.samples = whole_number(a, "samples", 1, cli::max_samples);
      if (a.contains("seed")) b.seed = whole_number(a, "seed", 0, INT64_MAX);
      if (a.contains("budget")) {
        for (const toml::value& e : toml::find(a, "budget").as_array()) {
          only_known_keys(e, "[[accuracy.budget]]", {"method", "precision", "range", "metric", "max"});
          AccuracyBudget x;
          x.method = get<std::string>(e, "method");
          x.precision = one_of(e, "precision", precisions);
          x.range = one_of(e, "range", ranges);
          x.metric = one_of(e, "metric", metrics);
          x.max = finite_non_negative(e, "max");
          x.line = static_cast<int>(e.as_table().at("max").location().line());  // a violation points at its max
          std::vector<std::string> unknown;
          if (acc::select_methods({x.method}, unknown).empty() || !unknown.empty())
            throw ConfigError(toml::format_error("[error] method \"" + x.method + "\" is not a method of this gate",
                                                 e.as_table().at("method"),
                                                 "orient's methods (orientcheck accuracy --list-methods) or <library>.<name> of a backend"));
          b.accuracy.push_back(x);
        }
      }
    }
    if (root.contains("conformance")) {
      const toml::value& c = toml::find(root, "conformance");
      only_known_keys(c, "[conformance]", {"cases", "seed", "backend"});
      if (c.contains("cases")) b.cases = static_cast<int>(whole_number(c, "cases", 1, 1000000));
      if (c.contains("seed")) b.conformance_seed = whole_number(c, "seed", 0, INT64_MAX);
      if (c.contains("backend")) {
        for (const toml::value& e : toml::find(c, "backend").as_array()) {
          only_known_keys(e, "[[conformance.backend]]", {"library", "precision", "expected_failures"});
          BackendExpectation x;
          x.library = get<std::string>(e, "library");
          x.precision = one_of(e, "precision", {"float", "double", "long double"});
          x.line = static_cast<int>(e.location().line());
          if (e.contains("expected_failures"))
            for (const toml::value& v : toml::find(e, "expected_failures").as_array()) {
              const std::string id = toml::get<std::string>(v);  // throws with file:line on a non-string
              x.expected_failures.insert(id);
              x.failure_entries.emplace_back(id, v);
            }
          b.backends.push_back(std::move(x));
        }
      }
    }
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  }
  if (b.accuracy.empty() && b.backends.empty())
    throw ConfigError("[error] " + path + " has no [[accuracy.budget]] and no [[conformance.backend]]: a gate with nothing to check "
                      "would pass whatever the code does");
  return b;
}


const BackendCatalogue* find_backend(const std::vector<BackendCatalogue>& all, const std::string& lib, const std::string& prec) {
  for (const BackendCatalogue& b : all)
    if (b.library == lib && b.precision == prec) return &b;
  return nullptr;
}

std::string counterexample_text(const Outcome& o) {
  std::string s = o.message;
  for (const auto& [type, value] : o.counterexample) s += "\n  " + type + " = " + value;
  if (!o.reproduce.empty()) s += "\n  reproduce: RC_PARAMS=\"reproduce=" + o.reproduce + "\"";
  return s;
}

/// Every id in `want`'s expected_failures is a property of `b`: an unknown id is a malformed
/// budgets file (a typo, or a law renamed or split), named by its file, line and key. Returns the
/// errors, one per unknown id ("" : none).
std::string check_expected_ids(const BackendCatalogue& b, const BackendExpectation& want) {
  std::string errors;
  if (want.failure_entries.empty()) return errors;
  std::set<std::string> ids;
  const Registry reg = b.make();  // (kept: a range-for over b.make().properties() would dangle)
  for (const Property& p : reg.properties()) ids.insert(p.id);
  for (const auto& [id, value] : want.failure_entries) {
    if (ids.count(id)) continue;
    // A law registered once per variant ("euler.angles_roundtrip[intrinsic z-y-x]"), or the other way round.
    const std::string base = id.substr(0, id.find('['));
    std::vector<std::string> near;
    for (const std::string& k : ids)
      if (k == base || k.rfind(base + "[", 0) == 0) near.push_back(k);
    std::string hint = "no such property (properties/README.md lists the ids)";
    if (!near.empty()) {
      hint = "did you mean";
      for (std::size_t i = 0; i < near.size() && i < 4; ++i) hint += (i ? ", \"" : " \"") + near[i] + "\"";
      if (near.size() > 4) hint += fmt::format(" (+{} more)", near.size() - 4);
      hint += "?";
    }
    errors += (errors.empty() ? "" : "\n") + toml::format_error("[error] expected_failures: \"" + id + "\" is not a property of " +
                                                                  b.library + " " + b.precision,
                                                              value, hint);
  }
  return errors;
}

/// Every property of one backend; failures not listed as expected are violations, laws that
/// are n/a or checked nothing are reported as such (never as passes).
void check_backend(const BackendCatalogue& b, const BackendExpectation& want, const Budgets& budgets, std::vector<Check>& out,
                   std::vector<std::string>* failures_found) {
  rc::detail::TestParams params;
  params.seed = budgets.conformance_seed;
  params.maxSuccess = budgets.cases;
  params.maxSize = 100;  // docs/references/pitfalls.md: larger sizes hit an undefined shift in this RapidCheck
  const bool replaying = !rc::detail::configuration().reproduce.empty();
  const Registry reg = b.make();
  const std::string suite = "conformance." + b.library + "." + b.precision;
  for (const Property& p : reg.properties()) {
    const Outcome o = run(p, b.library + "/" + b.precision + "/" + p.id, params);
    Check c{suite, p.id, Check::Verdict::pass, "", false};
    const bool expected = want.expected_failures.count(p.id) > 0;
    const std::string listed = expected ? " (listed in expected_failures; not checked, so not known to be fixed)" : "";
    if (o.status == Status::not_applicable) {
      c.verdict = Check::Verdict::not_applicable;
      c.message = "n/a: " + o.message + listed;
      out.push_back(std::move(c));
      continue;
    }
    bool failed = o.status == Status::fail || o.status == Status::gave_up || o.status == Status::error;
    if (p.expected_to_fail) failed = o.status != Status::fail;  // a known-defective method must fail its laws
    if (failed && failures_found) failures_found->push_back(p.id);
    // Only a property that passed has a tag distribution, and only it can have checked nothing.
    const CheckedCases k = o.status == Status::pass ? checked_cases(o) : CheckedCases{o.cases, o.cases, {}};
    if (failed && !expected) {
      c.verdict = Check::Verdict::violated;
      c.message = (p.expected_to_fail ? "new failure: a known-defective method no longer fails this law (" +
                                            std::string(to_string(o.status)) + "): " + p.law
                                      : "new failure: " + p.law) +
                  "\n  tolerance: " + (p.tolerance.empty() ? "(none given)" : p.tolerance) + "\n" + counterexample_text(o);
    } else if (failed) {
      c.verdict = Check::Verdict::known_failure;
      c.message = "known failure (listed in expected_failures)";
    } else if (k.checked == 0 && !p.expected_to_fail) {
      c.verdict = Check::Verdict::nothing_checked;
      if (o.cases == 0 && replaying)
        c.message = "nothing checked: not run (RC_PARAMS reproduce= replays only the properties it names)";
      else if (o.cases == 0)
        c.message = "nothing checked: no case ran";
      else
        c.message = fmt::format("nothing checked: all {} cases had nothing to check ({})", o.cases, joined(k.reasons, "; "));
      c.message += listed;
    } else if (expected) {
      c.verdict = Check::Verdict::improved;
      c.message = "listed as an expected failure but " + std::string(to_string(o.status)) +
                  fmt::format(" ({} cases checked)", k.checked) + ": fixed? remove it from expected_failures to accept the improvement";
    } else if (k.checked < k.cases) {
      c.partly = true;
      c.message = fmt::format("checked {} of {} cases; {} had nothing to check ({})", k.checked, k.cases, k.cases - k.checked,
                              joined(k.reasons, "; "));
    }
    out.push_back(std::move(c));
  }
}

/// The value of one metric from a study result (NaN if the method produced NaN).
double metric_value(const acc::StudyResult& r, const std::string& metric) {
  const acc::Metrics& m = r.metrics;
  if (m.angle.nan_count > 0) return std::numeric_limits<double>::quiet_NaN();
  if (metric == "angle_error_max") return r.study == "approximation" ? r.refined_angle_max : m.angle.max;
  if (metric == "angle_error_rms") return m.angle.rms();
  if (metric == "ulp_max") return m.ulp.max;
  if (metric == "norm_error_max") return m.norm.max;
  if (metric == "velocity_error_max") return m.velocity.max;
  return m.endpoint.max;
}

/// The CI-sized sweep: each (method, precision) needed is run once; results keyed by range.
class Sweep {
 public:
  explicit Sweep(const Budgets& b) : budgets_(b) {}
  const acc::StudyResult& result(const acc::Method& m, const std::string& precision, const std::string& range) {
    const std::string key = m.name + "|" + precision;
    auto it = cache_.find(key);
    if (it == cache_.end()) it = cache_.emplace(key, compute(m, precision)).first;
    for (const acc::StudyResult& r : it->second)
      if (r.range == range) return r;
    throw std::runtime_error("no " + range + " result for " + key);
  }

 private:
  std::vector<acc::StudyResult> compute(const acc::Method& m, const std::string& precision) {
    if (precision == "exact") {
      if (!m.in_long_double) throw std::runtime_error(m.name + " has no exact-arithmetic twin (a library method)");
      acc::GridConfig g;
      g.alphas = 128;  // the refined maximum is grid-independent to its 4 digits once the grid finds the peak
      g.ts = 64;
      g.threads = threads();
      return acc::run_approximation(m, g);
    }
    acc::RoundingConfig c;
    c.samples = budgets_.samples;
    c.seed = budgets_.seed;
    c.threads = threads();
    c.fma = precision == "float+fma";
    if (precision == "double") {
      if (!m.in_double) throw std::runtime_error(m.name + " has no double version");
      return acc::run_rounding<double>(m, c);
    }
    if (!(c.fma ? m.in_float_fma : m.in_float)) throw std::runtime_error(m.name + " has no " + precision + " version");
    return acc::run_rounding<float>(m, c);
  }
  static int threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }
  const Budgets& budgets_;
  std::map<std::string, std::vector<acc::StudyResult>> cache_;
};

const acc::Method& method_named(const std::string& name) {
  for (const acc::Method& m : acc::methods())
    if (m.name == name) return m;
  throw std::runtime_error("no method " + name);
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (const char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters; keep tab, newline, carriage return.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') o += ' ';
        else o += ch;
    }
  }
  return o;
}

std::string junit_xml(const std::vector<Check>& checks, double seconds) {
  std::map<std::string, std::vector<const Check*>> suites;
  std::vector<std::string> order;
  for (const Check& c : checks) {
    if (!suites.count(c.suite)) order.push_back(c.suite);
    suites[c.suite].push_back(&c);
  }
  const auto violated = [](const Check* c) { return c->verdict == Check::Verdict::violated; };
  const auto skipped = [](const Check* c) { return !ran(*c); };
  std::size_t failures = 0, skips = 0;
  for (const Check& c : checks) {
    failures += violated(&c);
    skips += skipped(&c);
  }
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += fmt::format("<testsuites name=\"orientcheck gate\" tests=\"{}\" failures=\"{}\" skipped=\"{}\" time=\"{:.3f}\">\n",
                   checks.size(), failures, skips, seconds);
  for (const std::string& name : order) {
    const auto& cs = suites[name];
    s += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" skipped=\"{}\">\n", xml_escape(name), cs.size(),
                     std::count_if(cs.begin(), cs.end(), violated), std::count_if(cs.begin(), cs.end(), skipped));
    for (const Check* c : cs) {
      s += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", xml_escape(name), xml_escape(c->name));
      const std::string first_line = c->message.substr(0, c->message.find('\n'));
      if (c->verdict == Check::Verdict::violated) {
        s += fmt::format(">\n      <failure message=\"{}\">{}</failure>\n    </testcase>\n", xml_escape(first_line),
                         xml_escape(c->message));
      } else if (!ran(*c)) {
        // n/a or nothing checked: not a pass (JUnit's skipped), with the reason.
        s += fmt::format(">\n      <skipped message=\"{}\"/>\n    </testcase>\n", xml_escape(c->message));
      } else if (!c->message.empty()) {
        s += fmt::format(">\n      <system-out>{}</system-out>\n    </testcase>\n", xml_escape(c->message));
      } else {
        s += "/>\n";
      }
    }
    s += "  </testsuite>\n";
  }
  s += "</testsuites>\n";
  return s;
}

/// Rounds v up to 3 significant digits (a budget must not be below what it was derived from).
double round_up_3(double v) {
  if (!(v > 0) || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, std::floor(std::log10(v)) - 2);
  return std::ceil(v / scale - 1e-9) * scale;
}

/// One argument as a POSIX shell reads it back (for the command line in a file's header).
std::string shell_quote(std::string a) {
  for (char& ch : a)
    if (static_cast<unsigned char>(ch) < 0x20) ch = '?';  // keep the header one comment line
  if (!a.empty() && a.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-./=:,+@%") == std::string::npos)
    return a;
  std::string q = "'";
  for (const char ch : a) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string shell_join(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += (s.empty() ? "" : " ") + shell_quote(a);
  return s;
}

/// This process's command line (Linux: /proc/self/cmdline), "" when unreadable.
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::string cur;
  for (const char ch : all) {
    if (ch == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) args.push_back(cur);
  return shell_join(args);
}

/// The command a --write-budgets file says it was derived by: the one actually run.
std::string budgets_command(const GateOptions& o) {
  if (!o.command.empty()) return o.command;
  const std::string own = own_command_line();
  if (!own.empty()) return own;
  std::vector<std::string> args{"orientcheck", "gate", "--write-budgets", o.write_budgets};
  std::string libs;
  for (const auto& l : o.libraries) libs += (libs.empty() ? "" : ",") + l;
  if (!libs.empty()) args.insert(args.end(), {"--libraries", libs});
  return shell_join(args);
}

int write_budgets(const GateOptions& o, const std::vector<BackendCatalogue>& backends) {
  if (!(o.margin >= 1)) {
    std::cerr << "orientcheck gate: --margin must be >= 1\n";
    return 2;
  }
  const bool user = o.scope == GateOptions::Scope::user;
  const auto included = [&](const BackendCatalogue& bc) {
    return o.libraries.empty() || std::find(o.libraries.begin(), o.libraries.end(), bc.library) != o.libraries.end();
  };
  std::set<std::string> libraries, have;
  for (const BackendCatalogue& bc : backends) {
    have.insert(bc.library);
    if (included(bc)) libraries.insert(bc.library);
  }
  // A library the gate does not have is a typo, not an empty budgets file that exits 0.
  for (const std::string& l : o.libraries)
    if (!have.count(l)) {
      std::cerr << "orientcheck gate: --libraries: no backend is called '" << l << "' (this gate has: " << joined(have, ", ")
                << "); nothing was written\n";
      return 2;
    }
  Budgets b;
  b.samples = o.samples;
  b.cases = o.cases;
  std::ostringstream t;
  t << (user ? "# The gate budgets of " + joined(libraries, ", ") + ", derived from a measured run by\n"
             : std::string("# orientcheck's gate budgets, derived from a measured run by\n"))
    << "#   " << budgets_command(o) << "\n"
    << fmt::format("# (margin {}, {} property cases, {} samples)\n", o.margin, o.cases, o.samples)
    << (user ? "# Accuracy: each backend's own interpolation methods (<library>.<name>) in the backend's precision\n"
               "# (rounding study, range full): budget = measured angle_error_max x margin + 8 eps of the precision,\n"
               "# rounded up to 3 digits. The sweep is deterministic for a seed, so the budgets absorb only what\n"
               "# changes with the build (compiler, flags, FMA contraction, libm).\n"
             : "# Accuracy: every lib/ method in float and double (rounding study, range full) and in exact arithmetic\n"
               "# (approximation study): budget = measured angle_error_max x margin + 8 eps of the precision, rounded\n"
               "# up to 3 digits. The sweep is deterministic for a seed, so the budgets absorb only what changes with\n"
               "# the build (compiler, flags, FMA contraction, libm): a relative margin and a few roundings.\n")
    << "# Conformance: each backend's failures at these cases and seed are its known findings.\n"
    << "schema = \"" << budgets_schema << "\"\n\n[accuracy]\n"
    << "samples = " << b.samples << "\nseed = " << b.seed << "\n";
  Sweep sweep(b);
  // The sweep is deterministic for a seed: what a budget must absorb is what changes with the
  // build (compiler, flags, FMA contraction, libm), i.e. a few roundings. So: the measured
  // value times the relative margin, plus 8 eps of the precision absolute (the few-ulp
  // changes of a correctly rounded-ish method's worst case). Exact arithmetic: the margin
  // only, and a floor of 1e-30 (an exact slerp's "error" is MPFR noise, ~1e-39).
  const auto budget_for = [&](const acc::Method& m, const std::string& p) {
    const acc::StudyResult& r = sweep.result(m, p, "full");
    const double v = metric_value(r, "angle_error_max");
    if (!std::isfinite(v)) {
      t << fmt::format("\n# {} {}: angle_error_max measured {} (NaN or infinite): no budget written\n", m.name, p, v);
      return;
    }
    const double eps = p == "float" ? 0x1p-23 : p == "double" ? 0x1p-52 : 0.0;
    const double budget = std::max(round_up_3(v * o.margin + 8 * eps), 1e-30);
    t << fmt::format("\n[[accuracy.budget]]\nmethod = \"{}\"\nprecision = \"{}\"\nrange = \"full\"\nmetric = "
                     "\"angle_error_max\"\nmax = {:.3e}  # measured {:.4e}\n",
                     m.name, p, budget, v);
  };
  if (!user) {
    for (const acc::Method& m : acc::methods()) {
      if (m.library) continue;
      for (const std::string p : {"float", "double", "exact"}) budget_for(m, p);
    }
  } else {
    // The user's own methods, as add_library_methods registered them (short-arc ones only).
    const auto own = [&](const BackendCatalogue& bc, const auto& interpolators) {
      for (const auto& in : interpolators)
        if (in.traits.shortest_path) budget_for(method_named(bc.library + "." + in.name), bc.precision);
    };
    for (const BackendCatalogue& bc : backends) {
      if (!included(bc)) continue;
      if (bc.precision == "float" && bc.float_interpolators) own(bc, bc.float_interpolators());
      if (bc.precision == "double" && bc.double_interpolators) own(bc, bc.double_interpolators());
    }
  }
  t << "\n[conformance]\ncases = " << b.cases << "\nseed = " << b.conformance_seed << "\n";
  for (const BackendCatalogue& bc : backends) {
    if (!included(bc)) continue;
    std::vector<Check> scratch;
    std::vector<std::string> failures;
    check_backend(bc, BackendExpectation{bc.library, bc.precision, {}, {}, 0}, b, scratch, &failures);
    const auto count = [&](Check::Verdict v) {
      return std::count_if(scratch.begin(), scratch.end(), [v](const Check& c) { return c.verdict == v; });
    };
    const auto na = count(Check::Verdict::not_applicable), nothing = count(Check::Verdict::nothing_checked);
    const std::string counts = fmt::format("{} properties: {} ran ({} failed), {} n/a, {} nothing checked", scratch.size(),
                                           static_cast<long>(scratch.size()) - na - nothing, failures.size(), na, nothing);
    std::cerr << fmt::format("{:<18} {:<6}: {}\n", bc.library, bc.precision, counts);
    t << fmt::format("\n[[conformance.backend]]\n# {} at these cases and seed\nlibrary = \"{}\"\nprecision = \"{}\"\n"
                     "expected_failures = [",
                     counts, bc.library, bc.precision);
    for (std::size_t i = 0; i < failures.size(); ++i) t << (i ? ",\n  " : "\n  ") << "\"" << failures[i] << "\"";
    t << (failures.empty() ? "]\n" : ",\n]\n");
  }
  if (!cli::write_atomically(o.write_budgets, t.str(), "orientcheck gate")) return 2;
  std::cerr << "wrote " << o.write_budgets << "\n";
  return 0;
}

/// RapidCheck's global configuration (RC_PARAMS), loaded once before any property runs, its seed
/// line swallowed (cli/rapidcheck_configuration.hpp): the gate runs every property at the
/// budgets file's [conformance] cases and seed and uses only reproduce= of RC_PARAMS, so any
/// other key given there gets a note. Returns the error message, "" when RC_PARAMS is fine.
std::string load_rapidcheck_configuration(bool quiet) {
  if (std::string err = orientcheck::cli::load_rapidcheck_configuration_quietly(); !err.empty()) return err;
  const char* env = std::getenv("RC_PARAMS");
  std::vector<std::string> unused;
  if (env != nullptr) {
    std::istringstream words(env);
    for (std::string w; words >> w;) {
      const std::string key = w.substr(0, w.find('='));
      if (key != "reproduce" && w.find('=') != std::string::npos) unused.push_back(key);
    }
  }
  if (!unused.empty() && !quiet) {
    std::string keys;
    for (const auto& k : unused) keys += (keys.empty() ? "" : ", ") + k;
    std::cerr << "orientcheck gate: RC_PARAMS " << keys
              << " not used: the gate runs every property at the budgets file's [conformance] cases and seed "
                 "(of RC_PARAMS it uses reproduce= only)\n";
  }
  return "";
}

std::string plural(std::size_t n, const std::string& one, const std::string& many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

}  // namespace

std::vector<BackendCatalogue> with_orient_core(std::vector<BackendCatalogue> extra) {
  std::vector<BackendCatalogue> all;
  all.push_back(orient_core_backend_float());
  all.push_back(orient_core_backend_double());
  for (BackendCatalogue& b : extra) all.push_back(std::move(b));
  return all;
}

int run_gate(const GateOptions& o, const std::vector<BackendCatalogue>& backends) {
  // The backends' interpolators join the accuracy registry (short-arc ones only, as in `orientcheck accuracy`).
  acc::add_library_methods(backends, acc::LibraryPaths::shortest_only);
  if (const std::string err = load_rapidcheck_configuration(o.quiet); !err.empty()) {
    std::cerr << "orientcheck gate: " << err << "\n";
    return 2;
  }
  if (!o.write_budgets.empty()) return write_budgets(o, backends);
  if (o.budgets.empty()) {
    std::cerr << "orientcheck gate: --budgets FILE is required (or --write-budgets FILE)\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  Budgets b;
  try {
    b = parse_budgets(o.budgets);
    std::string unknown_ids;  // every unknown expected_failures id at once, not one per run
    for (const BackendExpectation& e : b.backends) {
      const BackendCatalogue* bc = find_backend(backends, e.library, e.precision);
      if (!bc) {
        std::string have;
        for (const BackendCatalogue& x : backends) have += (have.empty() ? "" : ", ") + x.library + " " + x.precision;
        throw ConfigError("[error] " + o.budgets + ":" + std::to_string(e.line) + ": [[conformance.backend]] library = \"" +
                          e.library + "\", precision = \"" + e.precision + "\" is not a backend of this gate (it has: " + have + ")");
      }
      const std::string err = check_expected_ids(*bc, e);
      unknown_ids += (unknown_ids.empty() || err.empty() ? "" : "\n") + err;
    }
    if (!unknown_ids.empty()) throw ConfigError(unknown_ids);
  } catch (const std::exception& e) {
    std::cerr << "orientcheck gate: malformed budgets file " << o.budgets << ":\n" << e.what() << "\n";
    return 2;
  }
  std::vector<Check> checks;
  try {
    for (const BackendExpectation& e : b.backends) {
      const auto t0 = std::chrono::steady_clock::now();
      check_backend(*find_backend(backends, e.library, e.precision), e, b, checks, nullptr);
      if (!o.quiet)
        std::cerr << fmt::format("conformance {} {}: {:.0f} s\n", e.library, e.precision,
                                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    Sweep sweep(b);
    for (const AccuracyBudget& a : b.accuracy) {
      const acc::StudyResult& r = sweep.result(method_named(a.method), a.precision, a.range);
      const acc::Statistic& measured = a.metric == "ulp_max"              ? r.metrics.ulp
                                       : a.metric == "norm_error_max"     ? r.metrics.norm
                                       : a.metric == "velocity_error_max" ? r.metrics.velocity
                                       : a.metric == "endpoint_error_max" ? r.metrics.endpoint
                                                                          : r.metrics.angle;
      if (measured.count == 0 && measured.nan_count == 0)
        throw std::runtime_error(fmt::format("{}:{}: {} is not measured for {} {} (e.g. no angular velocity without an "
                                             "exact-arithmetic twin, no ulps in exact arithmetic): remove the budget",
                                             o.budgets, a.line, a.metric, a.method, a.precision));
      const double v = metric_value(r, a.metric);
      Check c{"accuracy", fmt::format("{} {} {} {}", a.method, a.precision, a.range, a.metric), Check::Verdict::pass, ""};
      if (!(v <= a.max)) {
        c.verdict = Check::Verdict::violated;
        c.message = fmt::format("{} = {:.4e} exceeds the budget {:.4e} ({}:{}); {} over {} samples, worst input: {}", a.metric, v,
                                a.max, o.budgets, a.line, r.bound, r.samples, r.metrics.angle.worst_input);
      } else {
        c.message = fmt::format("{} = {:.4e} <= {:.4e}", a.metric, v, a.max);
      }
      checks.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    std::cerr << "orientcheck gate: " << e.what() << "\n";
    return 2;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  using V = Check::Verdict;
  const auto count = [&](V v) {
    return static_cast<std::size_t>(std::count_if(checks.begin(), checks.end(), [v](const Check& c) { return c.verdict == v; }));
  };
  const std::size_t passed = count(V::pass), violated = count(V::violated), improved = count(V::improved),
                    known = count(V::known_failure), na = count(V::not_applicable), nothing = count(V::nothing_checked);
  // The listing: violations first, then the improvements to accept, then (unless --quiet) what
  // was not checked or only partly, then the counts.
  for (const Check& c : checks)
    if (c.verdict == V::violated) std::cout << "VIOLATED " << c.suite << " " << c.name << "\n  " << c.message << "\n";
  for (const Check& c : checks)
    if (c.verdict == V::improved) std::cout << "IMPROVED " << c.suite << " " << c.name << ": " << c.message << "\n";
  if (!o.quiet) {
    // n/a: one line per backend and reason (a backend without Euler angles has a dozen such laws).
    std::vector<std::pair<std::string, std::string>> order;
    std::map<std::pair<std::string, std::string>, std::vector<std::string>> by_reason;
    for (const Check& c : checks) {
      if (c.verdict != V::not_applicable) continue;
      const auto key = std::make_pair(c.suite, c.message.substr(c.message.rfind("n/a: ", 0) == 0 ? 5 : 0));
      if (!by_reason.count(key)) order.push_back(key);
      by_reason[key].push_back(c.name);
    }
    for (const auto& key : order) {
      std::string names;
      for (const auto& n : by_reason[key]) names += (names.empty() ? "" : ", ") + n;
      std::cout << fmt::format("N/A      {} ({}): {}: {}\n", key.first, by_reason[key].size(), key.second, names);
    }
    for (const Check& c : checks)
      if (c.verdict == V::nothing_checked) std::cout << "NOTHING CHECKED " << c.suite << " " << c.name << ": " << c.message << "\n";
    for (const Check& c : checks)
      if (c.partly) std::cout << "PARTLY CHECKED " << c.suite << " " << c.name << ": " << c.message << "\n";
  }
  std::cout << fmt::format("orientcheck gate: {}: {} ran ({} passed, {} violated, {}, {} improved), {} n/a, {} nothing checked "
                           "({} on {} at {} cases, {} at {} samples; {:.0f} s)\n",
                           plural(checks.size(), "check", "checks"), passed + violated + known + improved, passed, violated,
                           plural(known, "known failure", "known failures"), improved, na, nothing,
                           plural(checks.size() - b.accuracy.size(), "property", "properties"),
                           plural(b.backends.size(), "backend", "backends"), b.cases,
                           plural(b.accuracy.size(), "accuracy budget", "accuracy budgets"), b.samples, secs);
  const bool replaying = !rc::detail::configuration().reproduce.empty();
  if (replaying)
    std::cout << "orientcheck gate: replaying RC_PARAMS reproduce=: only the properties it names ran (the others are "
                 "'nothing checked'); unset RC_PARAMS for a gate run\n";
  if (!o.junit.empty() && !cli::write_atomically(o.junit, junit_xml(checks, secs), "orientcheck gate")) return 2;
  if (passed + violated + known + improved == 0) {
    std::cerr << "orientcheck gate: no check ran (every one n/a or nothing checked): a gate that checked nothing does not pass\n";
    return 2;
  }
  return violated > 0 ? 1 : 0;
}

namespace {
void add_options(CLI::App& app, GateOptions& o) {
  app.add_option("--budgets", o.budgets, "Budgets file (TOML, orientcheck-budgets/1)");
  app.add_option("--junit", o.junit, "Write JUnit XML (one testcase per property and budget)");
  app.add_option("--write-budgets", o.write_budgets, "Derive a budgets file from a measured run instead of checking one");
  app.add_option("--margin", o.margin, "--write-budgets: budget = measured x margin")->capture_default_str()->check(cli::finite_at_least(1));
  app.add_option("--cases", o.cases, "--write-budgets: property cases")->capture_default_str()->check(cli::whole_number(1, 1000000));
  app.add_option("--samples", o.samples, "--write-budgets: rounding samples")->capture_default_str()->check(cli::whole_number(1, cli::max_samples));
  app.add_option("--libraries", o.libraries, "--write-budgets: backends to include (default all)")->delimiter(',');
  app.add_flag("-q,--quiet", o.quiet, "Only the summary and the violations");
}
}  // namespace

void add_gate_command(CLI::App& app, int& exit_code, std::vector<BackendCatalogue> backends) {
  auto o = std::make_shared<GateOptions>();
  auto all = std::make_shared<std::vector<BackendCatalogue>>(with_orient_core(std::move(backends)));
  CLI::App* sub = app.add_subcommand("gate", "Check the properties and accuracy budgets of a budgets file (exit 0 pass, 1 violated, 2 error)");
  add_options(*sub, *o);
  sub->callback([o, all, &exit_code] { exit_code = run_gate(*o, *all); });
}

int gate_main(int argc, char** argv, std::vector<BackendCatalogue> backends) {
  CLI::App app{"orientcheck gate: properties and accuracy budgets (exit 0 pass, 1 violated, 2 error)"};
  GateOptions o;
  add_options(app, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  // --write-budgets of a user's gate: the user's backends and their own methods (not orient's core,
  // which is in every gate), and the header names this very command.
  o.scope = GateOptions::Scope::user;
  o.command = shell_join(std::vector<std::string>(argv, argv + argc));
  if (o.libraries.empty())
    for (const BackendCatalogue& b : backends)
      if (std::find(o.libraries.begin(), o.libraries.end(), b.library) == o.libraries.end()) o.libraries.push_back(b.library);
  return run_gate(o, with_orient_core(std::move(backends)));
}

}  // namespace orientcheck::gate
