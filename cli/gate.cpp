// cli/gate.cpp — the CI correctness gate (gate.hpp): budgets file → property runs and a CI-sized
// accuracy sweep → human summary, JUnit XML, exit code.
#include "gate.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <toml.hpp>

#include <algorithm>
#include <chrono>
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

#include "orientcheck/accuracy/methods.hpp"
#include "orientcheck/accuracy/study.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/registry.hpp"
#include "write_file.hpp"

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
  int line = 0;  // of its [[conformance.backend]] table
};
struct Budgets {
  std::uint64_t samples = 20000, seed = 20261213;
  int cases = 200;
  std::uint64_t conformance_seed = 20261213;
  std::vector<AccuracyBudget> accuracy;
  std::vector<BackendExpectation> backends;
};

/// One checked item: a property on a backend, or a budget.
struct Check {
  std::string suite, name;  // JUnit testsuite and testcase
  enum class Verdict { pass, violated, improved, known_failure } verdict = Verdict::pass;
  std::string message;  // why (for a violation: the counterexample or the measured value)
};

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

Budgets parse_budgets(const std::string& path) {
  Budgets b;
  toml::value root;
  try {
    root = toml::parse(path);
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  }
  try {
    const std::string schema = get<std::string>(root, "schema");
    if (schema != budgets_schema)
      throw ConfigError(toml::format_error("[error] schema \"" + schema + "\" is not " + budgets_schema,
                                           root.as_table().at("schema"), "this gate reads " + std::string(budgets_schema)));
    if (root.contains("accuracy")) {
      const toml::value& a = toml::find(root, "accuracy");
      if (a.contains("samples")) {
        const auto s = get<std::int64_t>(a, "samples");
        if (s < 1) throw ConfigError(toml::format_error("[error] samples must be >= 1", a.as_table().at("samples"), "here"));
        b.samples = static_cast<std::uint64_t>(s);
      }
      if (a.contains("seed")) b.seed = static_cast<std::uint64_t>(get<std::int64_t>(a, "seed"));
      if (a.contains("budget")) {
        for (const toml::value& e : toml::find(a, "budget").as_array()) {
          AccuracyBudget x;
          x.method = get<std::string>(e, "method");
          x.precision = one_of(e, "precision", precisions);
          x.range = one_of(e, "range", ranges);
          x.metric = one_of(e, "metric", metrics);
          x.max = toml::find<double>(e, "max");
          x.line = static_cast<int>(e.location().line());
          if (!(x.max >= 0))
            throw ConfigError(toml::format_error("[error] max must be a number >= 0", e.as_table().at("max"), "here"));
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
      if (c.contains("cases")) {
        const auto n = get<std::int64_t>(c, "cases");
        if (n < 1 || n > 1000000)
          throw ConfigError(toml::format_error("[error] cases must be in 1..1000000", c.as_table().at("cases"), "here"));
        b.cases = static_cast<int>(n);
      }
      if (c.contains("seed")) b.conformance_seed = static_cast<std::uint64_t>(get<std::int64_t>(c, "seed"));
      if (c.contains("backend")) {
        for (const toml::value& e : toml::find(c, "backend").as_array()) {
          BackendExpectation x;
          x.library = get<std::string>(e, "library");
          x.precision = one_of(e, "precision", {"float", "double", "long double"});
          x.line = static_cast<int>(e.location().line());
          if (e.contains("expected_failures"))
            for (const std::string& id : toml::find<std::vector<std::string>>(e, "expected_failures")) x.expected_failures.insert(id);
          b.backends.push_back(std::move(x));
        }
      }
    }
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(e.what());
  }
  return b;
}

/// The backends' interpolators join the accuracy registry as "<library>.<name>" (short-arc ones
/// only, as in `orientcheck accuracy`), once.
void add_backend_methods(const std::vector<BackendCatalogue>& backends) {
  auto& reg = acc::registry();
  const auto add_all = [&](const BackendCatalogue& b, const auto& interpolators) {
    for (const auto& in : interpolators) {
      if (!in.traits.shortest_path) continue;
      const std::string name = b.library + "." + in.name;
      auto it = std::find_if(reg.begin(), reg.end(), [&](const acc::Method& m) { return m.name == name; });
      if (it == reg.end()) {
        acc::Method m;
        m.name = name;
        m.functions = in.functions + " (" + b.library + " " + b.version + ")";
        m.normalizes = in.traits.normalizes;
        m.exact_slerp = in.traits.exact_slerp;
        m.shortest_path = true;
        m.library = true;
        reg.push_back(std::move(m));
        it = reg.end() - 1;
      }
      using Fn = std::decay_t<decltype(in.fn)>;
      if constexpr (std::is_same_v<Fn, acc::Interp<float>>) it->in_float = in.fn;
      else it->in_double = in.fn;
    }
  };
  for (const BackendCatalogue& b : backends) {
    if (b.float_interpolators) add_all(b, b.float_interpolators());
    if (b.double_interpolators) add_all(b, b.double_interpolators());
  }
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

/// Every property of one backend; failures not listed as expected are violations.
void check_backend(const BackendCatalogue& b, const BackendExpectation& want, const Budgets& budgets, std::vector<Check>& out,
                   std::vector<std::string>* failures_found) {
  rc::detail::TestParams params;
  params.seed = budgets.conformance_seed;
  params.maxSuccess = budgets.cases;
  params.maxSize = 100;  // pitfalls.md: larger sizes hit an undefined shift in this RapidCheck
  const Registry reg = b.make();
  const std::string suite = "conformance." + b.library + "." + b.precision;
  std::set<std::string> seen;
  for (const Property& p : reg.properties()) {
    seen.insert(p.id);
    const Outcome o = run(p, b.library + "/" + b.precision + "/" + p.id, params);
    bool failed = o.status == Status::fail || o.status == Status::gave_up || o.status == Status::error;
    if (p.expected_to_fail) failed = o.status != Status::fail;  // a known-defective method must fail its laws
    if (failed && failures_found) failures_found->push_back(p.id);
    Check c{suite, p.id, Check::Verdict::pass, ""};
    const bool expected = want.expected_failures.count(p.id) > 0;
    if (failed && !expected) {
      c.verdict = Check::Verdict::violated;
      c.message = "new failure: " + p.law + "\n" + counterexample_text(o);
    } else if (failed) {
      c.verdict = Check::Verdict::known_failure;
      c.message = "known failure (listed in expected_failures)";
    } else if (expected) {
      c.verdict = Check::Verdict::improved;
      c.message = "listed as an expected failure but " + std::string(to_string(o.status)) +
                  ": fixed? remove it from expected_failures to accept the improvement";
    }
    out.push_back(std::move(c));
  }
  for (const std::string& id : want.expected_failures)
    if (!seen.count(id))
      out.push_back({suite, id, Check::Verdict::improved, "listed as an expected failure but the catalogue has no such property"});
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
  std::size_t failures = 0;
  for (const Check& c : checks) failures += c.verdict == Check::Verdict::violated;
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += fmt::format("<testsuites name=\"orientcheck gate\" tests=\"{}\" failures=\"{}\" time=\"{:.3f}\">\n", checks.size(),
                   failures, seconds);
  for (const std::string& name : order) {
    const auto& cs = suites[name];
    const auto f = std::count_if(cs.begin(), cs.end(), [](const Check* c) { return c->verdict == Check::Verdict::violated; });
    s += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\">\n", xml_escape(name), cs.size(), f);
    for (const Check* c : cs) {
      s += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", xml_escape(name), xml_escape(c->name));
      if (c->verdict == Check::Verdict::violated) {
        const std::string first_line = c->message.substr(0, c->message.find('\n'));
        s += fmt::format(">\n      <failure message=\"{}\">{}</failure>\n    </testcase>\n", xml_escape(first_line),
                         xml_escape(c->message));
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

int write_budgets(const GateOptions& o, const std::vector<BackendCatalogue>& backends) {
  if (!(o.margin >= 1)) {
    std::cerr << "orientcheck gate: --margin must be >= 1\n";
    return 2;
  }
  Budgets b;
  b.samples = o.samples;
  b.cases = o.cases;
  std::ostringstream t;
  t << "# orientcheck's gate budgets, derived from a measured run by\n"
    << fmt::format("#   build/bin/orientcheck gate --write-budgets FILE --margin {} --cases {} --samples {}{}\n", o.margin, o.cases,
                   o.samples, o.libraries.empty() ? "" : " --libraries ...")
    << "# Accuracy: every lib/ method in float and double (rounding study, range full) and in exact arithmetic\n"
    << "# (approximation study): budget = measured angle_error_max x margin + 8 eps of the precision, rounded\n"
    << "# up to 3 digits. The sweep is deterministic for a seed, so the budgets absorb only what changes with\n"
    << "# the build (compiler, flags, FMA contraction, libm): a relative margin and a few roundings.\n"
    << "# Conformance: each backend's failures at these cases and seed are its known findings.\n"
    << "schema = \"" << budgets_schema << "\"\n\n[accuracy]\n"
    << "samples = " << b.samples << "\nseed = " << b.seed << "\n";
  Sweep sweep(b);
  for (const acc::Method& m : acc::methods()) {
    if (m.library) continue;
    for (const std::string p : {"float", "double", "exact"}) {
      const acc::StudyResult& r = sweep.result(m, p, "full");
      const double v = metric_value(r, "angle_error_max");
      if (!std::isfinite(v)) continue;
      // The sweep is deterministic for a seed: what a budget must absorb is what changes with the
      // build (compiler, flags, FMA contraction, libm), i.e. a few roundings. So: the measured
      // value times the relative margin, plus 8 eps of the precision absolute (the few-ulp
      // changes of a correctly rounded-ish method's worst case). Exact arithmetic: the margin
      // only, and a floor of 1e-30 (an exact slerp's "error" is MPFR noise, ~1e-39).
      const double eps = p == std::string("float") ? 0x1p-23 : p == std::string("double") ? 0x1p-52 : 0.0;
      const double budget = std::max(round_up_3(v * o.margin + 8 * eps), 1e-30);
      t << fmt::format("\n[[accuracy.budget]]\nmethod = \"{}\"\nprecision = \"{}\"\nrange = \"full\"\nmetric = "
                       "\"angle_error_max\"\nmax = {:.3e}  # measured {:.4e}\n",
                       m.name, p, budget, v);
    }
  }
  t << "\n[conformance]\ncases = " << b.cases << "\nseed = " << b.conformance_seed << "\n";
  for (const BackendCatalogue& bc : backends) {
    if (!o.libraries.empty() && std::find(o.libraries.begin(), o.libraries.end(), bc.library) == o.libraries.end()) continue;
    std::vector<Check> scratch;
    std::vector<std::string> failures;
    check_backend(bc, BackendExpectation{bc.library, bc.precision, {}}, b, scratch, &failures);
    std::cerr << fmt::format("{:<18} {:<6}: {} failures\n", bc.library, bc.precision, failures.size());
    t << fmt::format("\n[[conformance.backend]]\nlibrary = \"{}\"\nprecision = \"{}\"\nexpected_failures = [", bc.library,
                     bc.precision);
    for (std::size_t i = 0; i < failures.size(); ++i) t << (i ? ",\n  " : "\n  ") << "\"" << failures[i] << "\"";
    t << (failures.empty() ? "]\n" : ",\n]\n");
  }
  if (!cli::write_atomically(o.write_budgets, t.str(), "orientcheck gate")) return 2;
  std::cerr << "wrote " << o.write_budgets << "\n";
  return 0;
}

}  // namespace

std::vector<BackendCatalogue> with_orient_core(std::vector<BackendCatalogue> extra) {
  std::vector<BackendCatalogue> all;
  BackendCatalogue f;
  f.library = "orient";
  f.version = "0.1.0";
  f.precision = "float";
  f.make = [] { return orient_core_catalogue_float(); };
  BackendCatalogue d = f;
  d.precision = "double";
  d.make = [] { return orient_core_catalogue_double(); };
  all.push_back(std::move(f));
  all.push_back(std::move(d));
  for (BackendCatalogue& b : extra) all.push_back(std::move(b));
  return all;
}

int run_gate(const GateOptions& o, const std::vector<BackendCatalogue>& backends) {
  add_backend_methods(backends);
  if (!o.write_budgets.empty()) return write_budgets(o, backends);
  if (o.budgets.empty()) {
    std::cerr << "orientcheck gate: --budgets FILE is required (or --write-budgets FILE)\n";
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  Budgets b;
  try {
    b = parse_budgets(o.budgets);
    for (const BackendExpectation& e : b.backends)
      if (!find_backend(backends, e.library, e.precision))
      {
        std::string have;
        for (const BackendCatalogue& bc : backends) have += (have.empty() ? "" : ", ") + bc.library + " " + bc.precision;
        throw ConfigError("[error] " + o.budgets + ":" + std::to_string(e.line) + ": [[conformance.backend]] library = \"" +
                          e.library + "\", precision = \"" + e.precision + "\" is not a backend of this gate (it has: " + have + ")");
      }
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
  std::size_t violated = 0, improved = 0, known = 0;
  for (const Check& c : checks) {
    violated += c.verdict == Check::Verdict::violated;
    improved += c.verdict == Check::Verdict::improved;
    known += c.verdict == Check::Verdict::known_failure;
  }
  // The summary: violations first, then the improvements to accept, then the counts.
  for (const Check& c : checks)
    if (c.verdict == Check::Verdict::violated) std::cout << "VIOLATED " << c.suite << " " << c.name << "\n  " << c.message << "\n";
  for (const Check& c : checks)
    if (c.verdict == Check::Verdict::improved) std::cout << "IMPROVED " << c.suite << " " << c.name << ": " << c.message << "\n";
  std::cout << fmt::format("orientcheck gate: {} checks, {} violated, {} improved, {} known failures ({} properties on {} "
                           "backends at {} cases, {} accuracy budgets at {} samples; {:.0f} s)\n",
                           checks.size(), violated, improved, known, checks.size() - b.accuracy.size(), b.backends.size(), b.cases,
                           b.accuracy.size(), b.samples, secs);
  if (!o.junit.empty() && !cli::write_atomically(o.junit, junit_xml(checks, secs), "orientcheck gate")) return 2;
  return violated > 0 ? 1 : 0;
}

namespace {
void add_options(CLI::App& app, GateOptions& o) {
  app.add_option("--budgets", o.budgets, "Budgets file (TOML, orientcheck-budgets/1)");
  app.add_option("--junit", o.junit, "Write JUnit XML (one testcase per property and budget)");
  app.add_option("--write-budgets", o.write_budgets, "Derive a budgets file from a measured run instead of checking one");
  app.add_option("--margin", o.margin, "--write-budgets: budget = measured x margin")->capture_default_str();
  app.add_option("--cases", o.cases, "--write-budgets: property cases")->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("--samples", o.samples, "--write-budgets: rounding samples")->capture_default_str()->check(CLI::PositiveNumber);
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
  return run_gate(o, with_orient_core(std::move(backends)));
}

}  // namespace orientcheck::gate
