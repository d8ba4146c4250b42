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
#include "bad_input_survey.hpp"
#include "rapidcheck_configuration.hpp"
#include "repro.hpp"
#include "output_files.hpp"
#include "numeric_options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <thread>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "orientcheck/backend_list.hpp"
#include "orientcheck/core_catalogues.hpp"
#include "orientcheck/registry.hpp"
#include "orientcheck/traced.hpp"
#include "orientcheck/worst_case.hpp"

namespace orientcheck::cli {
namespace {

using json = nlohmann::ordered_json;

constexpr const char* schema_id = "orientcheck-conformance/3";

struct Backend {
  std::string library, version, precision;
  std::map<std::string, std::string> library_functions;
  std::function<Registry()> make;
  bool baseline = false;  // orient's own core
  std::vector<DeclaredConvention> declared;  // the conventions the library documents (backend.hpp)
  std::vector<DeclaredBadInput> declared_bad_input;  // its documented results for bad input
  std::function<std::size_t()> bad_input_probe_count;  // the bad-input survey (bad_input_survey.hpp)
  std::function<BadInputSurveyRow(std::size_t)> bad_input_probe;
  std::function<BadInputSurveyRow(std::size_t)> bad_input_probe_header;
  std::vector<std::string> capabilities;  // the capabilities the adapter has (capabilities.hpp)
  bool has_api_functions = false;         // the adapter inventories the library's rotation functions
  std::vector<ApiFunction> api_functions;
};

Backend backend_of(const BackendCatalogue& c, bool baseline) {
  return {c.library, c.version, c.precision, c.library_functions, c.make, baseline, c.declared_conventions,
          c.declared_bad_input, c.bad_input_probe_count, c.bad_input_probe, c.bad_input_probe_header,
          c.capabilities, c.has_api_functions, c.api_functions};
}

/// An adapter's inventory: how many public rotation functions it lists and how many it wraps.
struct Coverage {
  std::size_t listed = 0, wrapped = 0;
};
Coverage coverage_of(const Backend& b) {
  Coverage c;
  for (const ApiFunction& f : b.api_functions) {
    ++c.listed;
    if (!f.wrapped_by.empty()) ++c.wrapped;
  }
  return c;
}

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
  int worst = -1;                      // index into evidence: the call the shrunk case is blamed on
  bool expected_to_fail = false;
  WorstCaseSearch search;              // the failed property searched again (worst_case.hpp)
  std::string crashed;                 // the law's run killed the process: "signal 6 (Aborted)"

  const TraceEntry* worst_entry() const { return worst < 0 ? nullptr : &evidence[static_cast<std::size_t>(worst)]; }
  ErrorKind kind() const { return worst_entry() ? worst_entry()->kind : ErrorKind::agrees; }
  bool attributed() const { return kind() != ErrorKind::agrees || !search.by_function.empty(); }
};

/// A law's Result as bytes, for the crash isolation below: the child process that ran the law
/// sends its Result back whole, so the parent does not run the law a second time. The encoding is
/// exact (doubles as their 8 bytes, NaN and ±0 included; strings length-prefixed) and private to
/// one process and its fork, so it needs no version or byte-order mark. The backend pointer and
/// the entries' `retry` closures are not sent: the parent knows the backend, and `retry` is used
/// only by the worst-case search, which has finished inside run_one.
class ResultWriter {
 public:
  std::string bytes;
  void put(std::uint64_t v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(double v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes += s;
  }
  void put_int(long long v) { put(static_cast<std::uint64_t>(v)); }
  void put(const TraceEntry& e) {
    for (const std::string* s : {&e.capability, &e.functions, &e.inputs, &e.observed, &e.expected, &e.measure}) put(*s);
    put(e.error);
    put(e.error_eps);
    put_int(static_cast<int>(e.kind));
    put(e.note);
    put(e.convention);
    put_int(e.representation ? 1 : 0);
    put_int(static_cast<int>(e.input_class));
    put(e.input_reason);
  }
  void put(const Result& r) {
    put(r.property);
    put(r.law);
    put(r.tolerance);
    put_int(static_cast<int>(r.status));
    put_int(r.cases);
    put(r.message);
    put(static_cast<std::uint64_t>(r.counterexample.size()));
    for (const auto& [type, value] : r.counterexample) {
      put(type);
      put(value);
    }
    put(r.reproduce);
    put(static_cast<std::uint64_t>(r.functions.size()));
    for (const std::string& f : r.functions) put(f);
    put(static_cast<std::uint64_t>(r.evidence.size()));
    for (const TraceEntry& e : r.evidence) put(e);
    put_int(r.worst);
    put_int(r.expected_to_fail ? 1 : 0);
    put_int(r.search.cases_run);
    put_int(r.search.failing_cases);
    put_int(r.search.not_attributed);
    put(static_cast<std::uint64_t>(r.search.by_function.size()));
    for (const auto& [key, fw] : r.search.by_function) {
      put(std::get<0>(key));
      put_int(std::get<1>(key));
      put_int(std::get<2>(key));
      put(fw.worst);
      put(fw.worst_random);
      put_int(fw.failing_cases);
      put_int(fw.climb_evaluations);
      put_int(fw.climb_improvements);
    }
    put(static_cast<std::uint64_t>(r.search.reasons.size()));
    for (const auto& [key, reasons] : r.search.reasons) {
      put(std::get<0>(key));
      put_int(std::get<1>(key) ? 1 : 0);
      put_int(std::get<2>(key));
      put(static_cast<std::uint64_t>(reasons.size()));
      for (const auto& [reason, n] : reasons) {
        put(reason);
        put_int(n);
      }
    }
    put(r.crashed);
  }
};

/// Reads what ResultWriter wrote; any shortfall or trailing byte is an error (ok() false), never a
/// partly filled Result taken for a whole one.
class ResultReader {
 public:
  explicit ResultReader(std::string_view bytes) : in_(bytes) {}
  bool ok() const { return ok_ && pos_ == in_.size(); }

  Result result(const Backend& b) {
    Result r;
    r.backend = &b;
    r.property = str();
    r.law = str();
    r.tolerance = str();
    r.status = static_cast<Status>(integer());
    r.cases = static_cast<int>(integer());
    r.message = str();
    for (std::uint64_t n = count(); n > 0 && ok_; --n) {
      std::string type = str();
      r.counterexample.emplace_back(std::move(type), str());
    }
    r.reproduce = str();
    for (std::uint64_t n = count(); n > 0 && ok_; --n) r.functions.push_back(str());
    for (std::uint64_t n = count(); n > 0 && ok_; --n) r.evidence.push_back(entry());
    r.worst = static_cast<int>(integer());
    if (r.worst >= static_cast<long long>(r.evidence.size())) ok_ = false;
    r.expected_to_fail = integer() != 0;
    r.search.cases_run = static_cast<int>(integer());
    r.search.failing_cases = static_cast<int>(integer());
    r.search.not_attributed = static_cast<int>(integer());
    for (std::uint64_t n = count(); n > 0 && ok_; --n) {
      std::string capability = str();
      const int input_class = static_cast<int>(integer());
      const int category = static_cast<int>(integer());
      FunctionWorst fw;
      fw.worst = entry();
      fw.worst_random = entry();
      fw.failing_cases = static_cast<int>(integer());
      fw.climb_evaluations = static_cast<int>(integer());
      fw.climb_improvements = static_cast<int>(integer());
      r.search.by_function.emplace(std::make_tuple(std::move(capability), input_class, category), std::move(fw));
    }
    for (std::uint64_t n = count(); n > 0 && ok_; --n) {
      std::string capability = str();
      const bool extreme = integer() != 0;
      const int category = static_cast<int>(integer());
      std::map<std::string, int> reasons;
      for (std::uint64_t m = count(); m > 0 && ok_; --m) {
        std::string reason = str();
        reasons.emplace(std::move(reason), static_cast<int>(integer()));
      }
      r.search.reasons.emplace(std::make_tuple(std::move(capability), extreme, category), std::move(reasons));
    }
    r.crashed = str();
    return r;
  }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
  bool ok_ = true;

  std::uint64_t word() {
    std::uint64_t v = 0;
    if (!ok_ || in_.size() - pos_ < sizeof v) {
      ok_ = false;
      return 0;
    }
    std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  long long integer() { return static_cast<long long>(word()); }
  double real() {
    const std::uint64_t w = word();
    double v;
    std::memcpy(&v, &w, sizeof v);
    return v;
  }
  /// A length or element count; one larger than the bytes left cannot be right.
  std::uint64_t count() {
    const std::uint64_t n = word();
    if (n > in_.size() - pos_) ok_ = false;
    return ok_ ? n : 0;
  }
  std::string str() {
    const std::uint64_t n = count();
    if (!ok_) return {};
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  TraceEntry entry() {
    TraceEntry e;
    e.capability = str();
    e.functions = str();
    e.inputs = str();
    e.observed = str();
    e.expected = str();
    e.measure = str();
    e.error = real();
    e.error_eps = real();
    e.kind = static_cast<ErrorKind>(integer());
    e.note = str();
    e.convention = str();
    e.representation = integer() != 0;
    e.input_class = static_cast<InputClass>(integer());
    e.input_reason = str();
    return e;
  }
};

std::vector<Backend> all_backends(const ConformanceOptions& o) {
  std::vector<Backend> out;
  out.push_back(backend_of(orient_core_backend_float(), true));
  out.push_back(backend_of(orient_core_backend_double(), true));
  for (const BackendCatalogue& c : third_party_catalogues()) out.push_back(backend_of(c, false));
  for (const BackendCatalogue& c : o.extra_backends) out.push_back(backend_of(c, false));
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
  params.maxSize = 100;  // docs/references/pitfalls.md: larger sizes hit an undefined shift in this RapidCheck
  return params;
}

std::string test_id(const Backend& b, const Property& p) { return b.library + "/" + b.precision + "/" + p.id; }

/// FNV-1a: a hash that is the same on every platform and run (std::hash is not specified to be).
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

/// A seed of its own for each property's worst-case search: the test id's hash mixed with the
/// run's seed.
std::uint64_t search_seed(std::uint64_t seed, const std::string& id) { return fnv1a(id) ^ (seed * 0x9E3779B97F4A7C15ull); }

Result run_one(const Backend& b, const Property& p, const rc::detail::TestParams& params, const ConformanceOptions& o) {
  Result r;
  r.backend = &b;
  r.property = p.id;
  r.law = p.law;
  r.tolerance = p.tolerance;
  r.expected_to_fail = p.expected_to_fail;
  r.functions = library_functions_of(p, b);
  const Outcome out = run(p, test_id(b, p), params);
  r.status = out.status;
  r.cases = out.cases;
  r.message = relative_paths(out.message);
  r.counterexample = out.counterexample;
  r.reproduce = out.reproduce;
  if (out.status == Status::fail && out.shrunk_case) {
    Trace recorder;  // the replay's evidence: the failing evaluation's library calls
    replay(p, test_id(b, p), *out.shrunk_case, recorder, params);
    r.evidence = std::move(recorder.entries);
    if (const TraceEntry* w = blamed_call(r.evidence, b.declared)) r.worst = static_cast<int>(w - r.evidence.data());
    if (!b.baseline && o.search_cases > 0 && !p.expected_to_fail) {
      WorstCaseOptions wo;
      wo.seed = search_seed(o.seed, test_id(b, p));
      wo.cases = o.search_cases;
      wo.climb_evaluations = o.climb_evaluations;
      r.search = search_worst_case(p, test_id(b, p), b.declared, wo);
    }
  }
  return r;
}

/// A law run can take the process down with it: a library built with assertions aborts on a
/// precondition (OMPL's SO3StateSpace::interpolate asserts |q| = 1 to 1e-9), another may
/// segfault. Each third-party property is therefore run in a child process, exactly as run_one
/// runs it (same seed and parameters, replay and worst-case search included), and the child sends
/// its Result back through a pipe (ResultWriter); the law runs once. A child that dies gives the
/// crash instead ("signal 6 (Aborted)", "hung ..."), and the run goes on.
constexpr unsigned crash_isolation_timeout_seconds = 1800;  // far above any one law's run with its search (observed < 60 s at 1000 cases)

struct IsolatedRun {
  std::optional<Result> result;  // the law's Result, when the child finished
  std::string crash;             // else how the child ended
};

Result crashed_result(const Backend& b, const Property& p, const std::string& crash) {
  Result r;
  r.backend = &b;
  r.property = p.id;
  r.law = p.law;
  r.tolerance = p.tolerance;
  r.expected_to_fail = p.expected_to_fail;
  r.functions = library_functions_of(p, b);
  r.status = Status::error;
  r.crashed = crash;
  r.message = "the library killed the process while this law ran: " + crash +
              " (the law ran in a child process, so the run went on; its reproduce command shows the library's own message)";
  return r;
}

/// A law running in its child process: the pipe its Result comes back through.
struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::size_t slot = 0;  // where its result goes
  const Property* property = nullptr;
  std::string bytes;
};

/// Forks the child that runs `p` and sends its Result back (false: no pipe or no fork).
bool start_child(Child& c, const Backend& b, const Property& p, const rc::detail::TestParams& params, const ConformanceOptions& o) {
  std::cout.flush();
  std::cerr.flush();
  int fds[2];
  if (::pipe(fds) != 0) return false;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return false;
  }
  if (pid == 0) {
    ::close(fds[0]);
    const rlimit no_core{0, 0};  // a library that aborts here should not leave a core file behind
    ::setrlimit(RLIMIT_CORE, &no_core);
    ::alarm(crash_isolation_timeout_seconds);
    ResultWriter w;
    w.put(run_one(b, p, params, o));
    const bool sent = output_detail::write_all(fds[1], w.bytes);  // output_files.hpp
    ::close(fds[1]);
    ::_exit(sent ? 0 : 3);  // no atexit handlers, no flushing of the parent's buffers
  }
  ::close(fds[1]);
  c.pid = pid;
  c.fd = fds[0];
  c.property = &p;
  return true;
}

/// The child has closed its pipe: how it ended, and its Result when it finished.
IsolatedRun finish_child(Child& c, const Backend& b, const rc::detail::TestParams& params, const ConformanceOptions& o) {
  ::close(c.fd);
  int status = 0;
  while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (sig == SIGALRM) return {std::nullopt, fmt::format("hung (no result within {} s)", crash_isolation_timeout_seconds)};
    return {std::nullopt, fmt::format("signal {} ({})", sig, ::strsignal(sig))};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return {std::nullopt, fmt::format("exited with status {}", WIFEXITED(status) ? WEXITSTATUS(status) : -1)};
  ResultReader reader(c.bytes);
  Result r = reader.result(b);
  if (reader.ok()) return {std::move(r), ""};
  // Our own fault, not the library's: said, and the law run again here (the run is deterministic).
  std::cerr << "orientcheck conformance: internal: the result of " << test_id(b, *c.property)
            << " did not come back whole from its child process (" << c.bytes.size() << " bytes); running the law again in this process\n";
  return {run_one(b, *c.property, params, o), ""};
}

/// Runs the laws `tasks` (slot, property) of one third-party backend, at most `jobs` child
/// processes at a time, and puts each outcome in its slot. The parent only forks and reads: each
/// child starts from the same state of the parent, whatever the order in which the others end.
void run_isolated(const std::vector<std::pair<std::size_t, const Property*>>& tasks, std::vector<IsolatedRun>& slots, unsigned jobs,
                  const Backend& b, const rc::detail::TestParams& params, const ConformanceOptions& o) {
  std::vector<Child> running;
  std::size_t next = 0;
  char buf[1 << 16];
  while (next < tasks.size() || !running.empty()) {
    while (running.size() < jobs && next < tasks.size()) {
      const auto [slot, p] = tasks[next++];
      Child c;
      c.slot = slot;
      if (start_child(c, b, *p, params, o))
        running.push_back(std::move(c));
      else
        slots[slot] = {run_one(b, *p, params, o), ""};  // no isolation possible: run here
    }
    if (running.empty()) continue;
    std::vector<pollfd> fds;
    for (const Child& c : running) fds.push_back({c.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("poll failed: {}", std::strerror(errno)));
    }
    for (std::size_t i = running.size(); i-- > 0;) {
      if (fds[i].revents == 0) continue;
      Child& c = running[i];
      const ssize_t n = ::read(c.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        c.bytes.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      slots[c.slot] = finish_child(c, b, params, o);  // end of file (or a read error): the child is done
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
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
  if (o.search_cases != ConformanceOptions{}.search_cases) s += fmt::format(" --search-cases {}", o.search_cases);
  if (o.climb_evaluations != ConformanceOptions{}.climb_evaluations) s += fmt::format(" --climb {}", o.climb_evaluations);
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

/// Where a finding belongs in the report.
enum class Section { defect, extreme, note, difference };

const char* section_name(Section s) {
  switch (s) {
    case Section::defect: return "defect";
    case Section::extreme: return "extreme magnitude";
    case Section::note: return "convention note";
    case Section::difference: return "convention difference";
  }
  return "?";
}

Section section_of(BlameCategory c, InputClass cls) {
  if (c == BlameCategory::convention_note) return Section::note;
  if (c == BlameCategory::convention_difference) return Section::difference;
  return cls == InputClass::extreme ? Section::extreme : Section::defect;
}

/// A finding: the failures of one library blamed on one function, in one section (a defect for
/// ordinary or near-singular inputs, a defect for extreme magnitudes only, a declared convention,
/// an undeclared representation difference), over precisions and laws. Its severity is its
/// worst call's, from the worst-case search (worst_case.hpp), not the shrunk counterexample's.
struct Finding {
  std::string id, library, version, function;
  Section section = Section::defect;
  TraceEntry worst;             // the worst call found (random search, then the climb)
  const Result* worst_result = nullptr;
  TraceEntry worst_ordinary;    // the worst for an ordinary input, when there is one
  const Result* worst_ordinary_result = nullptr;
  TraceEntry shrunk;            // the shrunk counterexample's blamed call, when it is this finding's
  const Result* shrunk_result = nullptr;
  std::vector<const Result*> failures;
  const DeclaredConvention* convention = nullptr;  // for a convention note
  int failing_cases = 0;        // failing random cases blamed on the function (all its laws)
  int cases_searched = 0;       // random cases run by the searches of its laws
  int climb_improvements = 0;
  std::map<std::string, int> reasons;  // input reason → failing cases
  std::set<std::string> precisions;
  // The standalone reproduction (cli/repro.hpp), when one was written.
  std::string repro_path, repro_status;  // status: "reproduces", "does not reproduce", "no template", ...
  bool doubtful = false;        // the repro ran and did not reproduce: not ranked
};

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.substr(0, 48);
}

std::string finding_id(const std::string& library, const std::string& capability, const std::string& function, Section s) {
  const std::uint64_t h = fnv1a(library + "|" + function + "|" + section_name(s));
  return fmt::format("{}-{}{}-{:06x}", library, slug(capability), s == Section::extreme ? "-extreme" : "", h & 0xffffff);
}

std::vector<Finding> findings_of(const std::vector<Result>& results) {
  std::map<std::tuple<std::string, std::string, int>, Finding> groups;
  const auto group = [&](const Result& r, const TraceEntry& e, BlameCategory c) -> Finding& {
    const Section sec = section_of(c, e.input_class);
    const std::string fn = function_of(e, r);
    Finding& f = groups[{r.backend->library, fn, static_cast<int>(sec)}];
    if (f.id.empty()) {
      f.id = finding_id(r.backend->library, e.capability, fn, sec);
      f.library = r.backend->library;
      f.version = r.backend->version;
      f.function = fn;
      f.section = sec;
      f.worst = e;
      f.worst_result = &r;
      if (sec == Section::note) f.convention = explaining(e, r.backend->declared);
    }
    if (std::find(f.failures.begin(), f.failures.end(), &r) == f.failures.end()) {
      f.failures.push_back(&r);
      f.cases_searched += r.search.cases_run;
    }
    f.precisions.insert(r.backend->precision);
    if (worse_call(e, f.worst)) {
      f.worst = e;
      f.worst_result = &r;
    }
    if (e.input_class == InputClass::ordinary && (f.worst_ordinary_result == nullptr || worse_call(e, f.worst_ordinary))) {
      f.worst_ordinary = e;
      f.worst_ordinary_result = &r;
    }
    return f;
  };
  for (const Result& r : results) {
    if (r.status != Status::fail || r.backend->baseline || r.expected_to_fail) continue;
    if (const TraceEntry* w = r.worst_entry()) {
      Finding& f = group(r, *w, category_of(*w, r.backend->declared));
      if (f.shrunk_result == nullptr) {
        f.shrunk = *w;
        f.shrunk_result = &r;
      }
    }
    for (const auto& [key, fw] : r.search.by_function) {
      const auto cat = static_cast<BlameCategory>(std::get<2>(key));
      Finding& f = group(r, fw.worst, cat);
      f.failing_cases += fw.failing_cases;
      f.climb_improvements += fw.climb_improvements;
      const auto rs = r.search.reasons.find({std::get<0>(key), fw.worst.input_class == InputClass::extreme, std::get<2>(key)});
      if (rs != r.search.reasons.end() && static_cast<InputClass>(std::get<1>(key)) == fw.worst.input_class)
        for (const auto& [reason, n] : rs->second) f.reasons[reason] += n;
    }
  }
  std::vector<Finding> out;
  for (auto& [key, f] : groups) {
    f.worst.retry = nullptr;  // the search is over
    f.shrunk.retry = nullptr;
    f.worst_ordinary.retry = nullptr;
    out.push_back(std::move(f));
  }
  std::stable_sort(out.begin(), out.end(), [](const Finding& a, const Finding& b) {
    if (a.section != b.section) return a.section < b.section;
    if (a.section == Section::defect || a.section == Section::extreme) {
      if (a.worst.kind != b.worst.kind) return a.worst.kind > b.worst.kind;
      if (error_score(a.worst) != error_score(b.worst)) return error_score(a.worst) > error_score(b.worst);
    }
    if (a.library != b.library) return a.library < b.library;
    return a.function < b.function;
  });
  return out;
}

std::string join_set(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

/// A broken documented bad-input result (traced.hpp, record_documented_bad_input): no error to
/// measure, the library's own documentation is the yardstick.
bool documented_bad_input(const TraceEntry& e) { return e.measure == "documented bad-input result"; }

/// What the call should have returned: orient's answer in MPFR, or the library's documented result.
std::string expected_text(const TraceEntry& e) {
  if (documented_bad_input(e)) {
    const std::string prefix = "documented: ";  // record_documented_bad_input's wording
    return "the library documents " + (e.expected.rfind(prefix, 0) == 0 ? e.expected.substr(prefix.size()) : e.expected);
  }
  return "orient in MPFR " + (e.expected.empty() ? std::string("(none)") : e.expected);
}

std::string error_text(const TraceEntry& e, const std::string& precision) {
  if (documented_bad_input(e)) return "not the documented result for bad input";
  if (!(e.error == e.error)) return "NaN/Inf";
  return fmt::format("{:.3g} ({}; {:.3g} ε of {})", e.error, e.measure, e.error_eps, precision);
}

/// Where the function fails, in words, from the worst-case search.
std::string where_text(const Finding& f) {
  if (f.failing_cases == 0)
    return fmt::format("only in the shrunk counterexample: the search's {} random cases of its laws did not fail on it again",
                       f.cases_searched);
  std::vector<std::pair<int, std::string>> rs;
  for (const auto& [reason, n] : f.reasons) rs.push_back({n, reason});
  std::sort(rs.begin(), rs.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  std::string list;
  for (std::size_t i = 0; i < rs.size() && i < 4; ++i) list += (list.empty() ? "" : ", ") + fmt::format("{} ({})", rs[i].second, rs[i].first);
  if (rs.size() > 4) list += ", …";
  const bool only_ordinary = rs.size() == 1 && rs[0].second == "ordinary input";
  return fmt::format("{} of {} random cases of its laws fail on it{}: {}", f.failing_cases, f.cases_searched,
                     only_ordinary ? ", all for ordinary inputs" : "", list);
}

std::string finding_sentence(const Finding& f) {
  const std::string prec = join_set(f.precisions);
  const std::string precision = f.worst_result ? f.worst_result->backend->precision : prec;
  std::string s = fmt::format("{} {} ({}): `{}` — {}: worst error {} for {} input {}; observed {}, {}{}", f.library,
                              f.version, prec, f.function, to_string(f.worst.kind), error_text(f.worst, precision),
                              to_string(f.worst.input_class), f.worst.inputs, f.worst.observed,
                              expected_text(f.worst),
                              f.worst.note.empty() ? "" : " [" + f.worst.note + "]");
  return s;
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

json worst_json(const TraceEntry& e) {
  json j = entry_json(e);
  j["input_class"] = to_string(e.input_class);
  j["input_reason"] = e.input_reason.empty() ? "ordinary input" : e.input_reason;
  if (!e.convention.empty()) j["convention"] = e.convention;
  if (e.representation) j["representation_difference"] = true;
  return j;
}

json make_json(const ConformanceOptions& o, const std::vector<Backend>& backends, const std::vector<Result>& results,
               const std::vector<Finding>& findings, const std::vector<SurveyLine>& survey) {
  json j;
  j["schema"] = schema_id;
  j["provenance"] = {{"command", canonical_command(o)},
                     {"seed", o.seed},
                     {"cases", o.cases},
                     {"search_cases", o.search_cases},
                     {"climb_evaluations", o.climb_evaluations},
                     {"max_size", 100},
                     {"compiler", std::string("g++ ") + __VERSION__},
                     {"reference", "orient evaluated in Boost.Multiprecision mpfr_float_backend<40> (134 bits)"}};
  if (const char* env = std::getenv("RC_PARAMS")) j["provenance"]["rc_params_not_used"] = env;
  json libs = json::array();
  for (const Backend& b : backends) {
    json conv = json::array();
    for (const DeclaredConvention& d : b.declared)
      conv.push_back({{"key", d.key}, {"statement", d.statement}, {"evidence", d.evidence}});
    json bad = json::array();
    for (const DeclaredBadInput& d : b.declared_bad_input)
      bad.push_back({{"function", d.function}, {"input", to_string(d.input)}, {"outcome", to_string(d.outcome)},
                     {"evidence", d.evidence}});
    libs.push_back({{"library", b.library},
                    {"library_version", b.version},
                    {"precision", b.precision},
                    {"baseline", b.baseline},
                    {"functions", b.library_functions},
                    {"declared_conventions", conv},
                    {"declared_bad_input", bad}});
    libs.back()["capabilities"] = b.capabilities;
    if (b.has_api_functions) {
      json api = json::array();
      for (const ApiFunction& f : b.api_functions) {
        json x{{"function", f.function}, {"header", f.header}};
        if (!f.wrapped_by.empty()) x["wrapped_by"] = f.wrapped_by;
        else x["not_wrapped_because"] = f.reason;
        api.push_back(std::move(x));
      }
      const Coverage c = coverage_of(b);
      libs.back()["api_functions"] = std::move(api);
      libs.back()["coverage"] = {{"listed", c.listed}, {"wrapped", c.wrapped}};
    } else {
      libs.back()["api_functions"] = nullptr;  // the adapter has no inventory
    }
  }
  j["libraries"] = libs;
  json skipped = json::array();
  for (const auto& [lib, why] : skipped_backends()) skipped.push_back({{"library", lib}, {"reason", why}});
  j["skipped_libraries"] = skipped;
  json rs = json::array();
  for (const Result& r : results) {
    json x;
    x["library"] = r.backend->library;
    x["library_version"] = r.backend->version;
    x["precision"] = r.backend->precision;
    x["property"] = r.property;
    x["status"] = status_name(r);
    if (!r.crashed.empty()) x["crashed"] = r.crashed;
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
                      {"expected", w->expected},
                      {"category", to_string(category_of(*w, r.backend->declared))},
                      {"input_class", to_string(w->input_class)}};
      } else {
        x["error"] = {{"kind", "unknown"}, {"severity", 0}};
      }
      x["attributed"] = r.attributed();
      json ev = json::array();
      for (const TraceEntry& e : r.evidence) ev.push_back(entry_json(e));
      x["evidence"] = ev;
      if (!r.backend->baseline)
        x["search"] = {{"cases", r.search.cases_run},
                       {"failing_cases", r.search.failing_cases},
                       {"not_attributed", r.search.not_attributed}};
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
    json reasons = json::object();
    for (const auto& [reason, n] : f.reasons) reasons[reason] = n;
    const bool ranked = (f.section == Section::defect || f.section == Section::extreme) && !f.doubtful;
    json x = {{"id", f.id},
              {"rank", ranked ? json(++rank) : json(nullptr)},
              {"section", section_name(f.section)},
              {"library", f.library},
              {"library_version", f.version},
              {"precisions", f.precisions},
              {"function", f.function},
              {"kind", to_string(f.worst.kind)},
              {"severity", severity(f.worst.kind)},
              {"input_class", to_string(f.worst.input_class)},
              {"summary", finding_sentence(f)},
              {"where", where_text(f)},
              {"worst", worst_json(f.worst)},
              {"worst_precision", f.worst_result ? f.worst_result->backend->precision : ""},
              {"worst_ordinary", f.worst_ordinary_result ? worst_json(f.worst_ordinary) : json(nullptr)},
              {"shrunk", f.shrunk_result ? worst_json(f.shrunk) : json(nullptr)},
              {"failing_cases", f.failing_cases},
              {"cases_searched", f.cases_searched},
              {"climb_improvements", f.climb_improvements},
              {"reasons", reasons},
              {"failures", laws},
              {"reproduce", reproduce_command(f.shrunk_result ? *f.shrunk_result : *f.worst_result, o)}};
    if (f.convention != nullptr)
      x["convention"] = {{"key", f.convention->key}, {"statement", f.convention->statement}, {"evidence", f.convention->evidence}};
    if (!f.repro_path.empty() || !f.repro_status.empty())
      x["repro"] = {{"path", f.repro_path}, {"outcome", f.repro_status}};
    if (f.doubtful) x["doubtful"] = true;
    fs.push_back(x);
  }
  j["findings"] = fs;
  j["bad_input"] = survey_json(survey);
  return j;
}

void finding_markdown(std::ostringstream& s, const Finding& f, const ConformanceOptions& o, int rank) {
  const std::string precision = f.worst_result ? f.worst_result->backend->precision : "";
  s << (rank > 0 ? std::to_string(rank) + ". " : "- ") << "**" << to_string(f.worst.kind) << "** — " << f.library << " "
    << f.version << " (" << join_set(f.precisions) << "): `" << md_escape(f.function) << "` — worst error "
    << md_escape(error_text(f.worst, precision)) << ", " << to_string(f.worst.input_class) << " input";
  if (!f.worst.input_reason.empty()) s << " (" << md_escape(f.worst.input_reason) << ")";
  s << "  \n   id `" << f.id << "`  \n";
  s << "   - where: " << md_escape(where_text(f)) << "\n";
  s << "   - worst input: " << md_escape(f.worst.inputs) << "; observed " << md_escape(f.worst.observed) << "; "
    << md_escape(expected_text(f.worst)) << (f.worst.note.empty() ? "" : " [" + md_escape(f.worst.note) + "]")
    << (f.climb_improvements > 0 ? fmt::format(" (after {} climbing steps)", f.climb_improvements) : std::string()) << "\n";
  if (f.worst_ordinary_result != nullptr && f.worst.input_class != InputClass::ordinary)
    s << "   - worst for an ordinary input: " << md_escape(error_text(f.worst_ordinary, f.worst_ordinary_result->backend->precision))
      << ", " << to_string(f.worst_ordinary.kind) << ", at " << md_escape(f.worst_ordinary.inputs) << "\n";
  if (f.shrunk_result != nullptr)
    s << "   - shrunk counterexample (" << f.shrunk_result->backend->precision << " `" << f.shrunk_result->property
      << "`): " << md_escape(f.shrunk.inputs) << " → " << md_escape(error_text(f.shrunk, f.shrunk_result->backend->precision))
      << ", " << to_string(f.shrunk.kind) << "\n";
  if (f.convention != nullptr)
    s << "   - documented: " << md_escape(f.convention->statement) << " — `" << md_escape(f.convention->evidence) << "`\n";
  if (documented_bad_input(f.worst) && f.worst_result != nullptr)
    for (const DeclaredBadInput& d : f.worst_result->backend->declared_bad_input)
      if (d.function == f.worst.capability && f.worst.input_reason == std::string("bad input: ") + describe(d.input))
        s << "   - documented: " << md_escape(d.function) << " of a " << describe(d.input) << " returns "
          << to_string(d.outcome) << " — `" << md_escape(d.evidence) << "`\n";
  s << "   - laws: ";
  for (std::size_t i = 0; i < f.failures.size(); ++i)
    s << (i ? ", " : "") << "`" << f.failures[i]->property << "` (" << f.failures[i]->backend->precision << ")";
  s << "\n   - reproduce: `" << reproduce_command(f.shrunk_result ? *f.shrunk_result : *f.worst_result, o) << "`";
  if (!f.repro_path.empty()) s << "; standalone: [" << f.repro_path << "](" << f.repro_path << ") (" << f.repro_status << ")";
  else if (!f.repro_status.empty()) s << "; standalone: " << f.repro_status;
  s << "\n";
}

std::string make_markdown(const ConformanceOptions& o, const std::vector<Backend>& backends,
                          const std::vector<Result>& results, const std::vector<Finding>& findings,
                          const std::vector<SurveyLine>& survey) {
  std::ostringstream s;
  s << "# Conformance report\n\n"
    << "The property catalogue (properties/README.md) run unchanged against orient's core and every third-party "
       "library adapter (properties/backends/), at a fixed seed. Every failure's shrunk counterexample was replayed "
       "with each library call recorded beside orient's answer for the same inputs in MPFR (134 bits), and every "
       "failed property was searched again for its worst error: "
    << o.search_cases << " more random cases of its own generators, then a hill climb of " << o.climb_evaluations
    << " re-evaluations from the worst call (properties/include/orientcheck/worst_case.hpp). A finding's severity is "
       "that worst error, proven against MPFR at that input; the shrunk counterexample is kept for the reproduction. "
       "Generated by:\n\n"
    << "    " << canonical_command(o) << "\n\n"
    << "Seed " << o.seed << ", " << o.cases << " cases per property (RapidCheck max_size 100). Nothing in the "
    << "catalogue is loosened per library. A failure is *attributed* to the library when a call in a failing case "
    << "is more than " << agrees_ulps << " ε from the MPFR reference; kinds, by severity: NaN/Inf > garbage "
    << "(non-unit by > 1e-3, or a wrong algebraic value) > wrong rotation (> 1e-3 rad) > wrong branch > lost precision "
    << "(> " << agrees_ulps << " ε). Input classes (properties/include/orientcheck/trace_inputs.hpp): *ordinary*, "
    << "*near-singular* (within 1e-3 of gimbal lock, of the identity or a half turn, keys or vectors within 1e-3 rad of "
    << "each other or of opposite directions, magnitudes outside [1e-3, 1e3]) and *extreme magnitude* (subnormal or "
    << "non-finite components, squared norms that under- or overflow). Defects for ordinary and near-singular inputs "
    << "are ranked by their worst error; extreme-magnitude ones follow apart. A failure explained by a convention the "
    << "library documents (each adapter declares them with the quoted header line) is a *convention note*; the right "
    << "rotation in another representation that the library does not document is a *convention difference*. Neither "
    << "is ranked as a defect.\n\n";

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
  // ---- coverage: per library, the public rotation functions its adapter lists and wraps ----
  s << "\n## Coverage\n\nFor each library, every public function of its installed headers that takes or returns a rotation "
       "(quaternion, matrix, Euler or fixed angles, axis–angle, rotation vector, two-vector rotation, interpolation, look-at, "
       "transform decomposition), as its adapter lists it (`api_functions()` in `properties/backends/<library>.hpp`): "
       "*wrapped* functions are called by the laws through a capability; the others are listed with the reason no law "
       "checks them (in `conformance.json`, `libraries[].api_functions`).\n\n"
       "| library | precisions | wrapped / listed | capabilities |\n|---|---|---:|---:|\n";
  std::vector<std::string> seen;
  for (const Backend& b : backends) {
    if (std::find(seen.begin(), seen.end(), b.library) != seen.end()) continue;
    seen.push_back(b.library);
    std::string precisions;
    for (const Backend& o2 : backends)
      if (o2.library == b.library) precisions += (precisions.empty() ? "" : ", ") + o2.precision;
    s << "| " << b.library << (b.baseline ? " (baseline)" : "") << " | " << precisions << " | ";
    if (!b.has_api_functions) {
      s << "not inventoried | " << b.capabilities.size() << " |\n";
      continue;
    }
    const Coverage c = coverage_of(b);
    s << c.wrapped << " / " << c.listed << " | " << b.capabilities.size() << " |\n";
  }
  // The functions not wrapped, with their reasons, per library (folded: they are long lists).
  seen.clear();
  for (const Backend& b : backends) {
    if (!b.has_api_functions || std::find(seen.begin(), seen.end(), b.library) != seen.end()) continue;
    seen.push_back(b.library);
    const Coverage c = coverage_of(b);
    s << "\n<details><summary>" << b.library << ": " << (c.listed - c.wrapped) << " of " << c.listed
      << " functions not wrapped, and why</summary>\n\n";
    for (const ApiFunction& f : b.api_functions)
      if (f.wrapped_by.empty()) s << "- `" << md_escape(f.function) << "` (" << f.header << "): " << md_escape(f.reason) << "\n";
    s << "\n</details>\n";
  }
  if (const auto skipped = skipped_backends(); !skipped.empty()) {
    s << "\nNot built (their library was not found when this binary was configured; `scripts/setup` installs them):";
    for (const auto& [lib, why] : skipped) s << " " << lib << " (" << md_escape(why) << ");";
    s << "\n";
  }

  // ---- crashes: laws whose run killed the process (run in a child process: run_isolated) ----
  if (std::any_of(results.begin(), results.end(), [](const Result& r) { return !r.crashed.empty(); })) {
    s << "\n## Crashes\n\nLaws whose run killed the process: each third-party law runs first in a child process, so a "
         "library that aborts (an assertion) or faults is reported here, with the status *error*, and the run goes on. "
         "A crash is a defect of the library for the law's inputs (the law's generators, named in its text); the "
         "reproduce command runs the law alone and shows the library's own message.\n\n"
         "| library | precision | property | library functions | crash | reproduce |\n|---|---|---|---|---|---|\n";
    for (const Result& r : results) {
      if (r.crashed.empty()) continue;
      std::string fns;
      for (const std::string& f : r.functions) fns += (fns.empty() ? "" : ", ") + ("`" + f + "`");
      s << "| " << r.backend->library << " | " << r.backend->precision << " | `" << r.property << "` | " << fns << " | "
        << md_escape(r.crashed) << " | `" << md_escape(reproduce_command(r, o)) << "` |\n";
    }
  }

  s << "\nFindings per library and section (a finding is one library function in one section, over its laws and "
       "precisions; defects split by the class of their worst input):\n\n"
       "| library | defects, ordinary | defects, near-singular | extreme magnitude | convention notes | convention "
       "differences | doubtful |\n|---|---:|---:|---:|---:|---:|---:|\n";
  std::map<std::string, std::array<int, 6>> counts;
  for (const Finding& f : findings) {
    auto& c = counts[f.library];
    if (f.doubtful) ++c[5];
    else if (f.section == Section::defect) ++c[f.worst.input_class == InputClass::ordinary ? 0 : 1];
    else if (f.section == Section::extreme) ++c[2];
    else if (f.section == Section::note) ++c[3];
    else ++c[4];
  }
  std::array<int, 6> total{};
  for (const auto& [lib, c] : counts) {
    s << "| " << lib;
    for (std::size_t i = 0; i < c.size(); ++i) {
      s << " | " << c[i];
      total[i] += c[i];
    }
    s << " |\n";
  }
  s << "| **all**";
  for (int t : total) s << " | **" << t << "**";
  s << " |\n";

  const auto section = [&](Section sec, const char* title, const char* intro, bool ranked) {
    s << "\n## " << title << "\n\n" << intro << "\n\n";
    int rank = 0, n = 0;
    for (const Finding& f : findings) {
      if (f.section != sec || f.doubtful) continue;
      ++n;
      finding_markdown(s, f, o, ranked ? ++rank : 0);
    }
    if (n == 0) s << "None.\n";
  };
  section(Section::defect, "Findings: defects for ordinary and near-singular inputs, worst first",
          "Ranked by the kind of the worst error found, then its size in ε.", true);
  section(Section::extreme, "Findings for extreme magnitudes only",
          "Defects whose failing inputs all have subnormal or non-finite components or squared norms outside the normal "
          "range: real, but rarely worth a maintainer's time. Ranked the same way.",
          true);
  section(Section::note, "Convention notes (documented, not defects)",
          "Failures that a convention the library documents explains; the adapter declares it with the quoted line.", false);
  section(Section::difference, "Convention differences (undocumented, not ranked as defects)",
          "The right rotation in another representation (an angle range, a branch, a lock threshold) that the library "
          "does not document: worth a line in its documentation, not a bug report.",
          false);
  bool any_doubtful = false;
  for (const Finding& f : findings)
    if (f.doubtful) any_doubtful = true;
  if (any_doubtful) {
    s << "\n## Doubtful (the standalone reproduction did not reproduce)\n\n";
    for (const Finding& f : findings)
      if (f.doubtful) finding_markdown(s, f, o, 0);
  }
  int unattributed = 0;
  for (const Result& r : results)
    if (r.status == Status::fail && !r.backend->baseline && !r.attributed() && !r.expected_to_fail) ++unattributed;
  if (unattributed > 0) {
    s << "\n## Failures not attributed to the library\n\nEvery call within " << agrees_ulps
      << " ε of the MPFR reference — the law, not the library, would be at fault; see details:\n\n";
    for (const Result& r : results)
      if (r.status == Status::fail && !r.backend->baseline && !r.attributed() && !r.expected_to_fail)
        s << "- " << r.backend->library << " " << r.backend->precision << " `" << r.property << "`\n";
  }

  s << survey_markdown(survey, canonical_command(o));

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

/// The standalone reproduction of every defect finding (cli/repro.hpp): written into a staging
/// directory beside the repro directory, compiled against the library alone and run (compile
/// failures and programs that do not reproduce are outcomes, not errors). The staging directory
/// joins `outputs`, which swaps it in with the JSON and the Markdown once all of them are ready.
/// A finding whose program ran and did not reproduce is doubtful: it is listed apart and not
/// ranked. `summary` gets the line to print once committed.
bool write_repros(const ConformanceOptions& o, std::vector<Finding>& findings, OutputSet& outputs, std::string& summary) {
  namespace fs = std::filesystem;
  if (o.repro_dir == "-") {
    for (Finding& f : findings)
      if (f.section == Section::defect || f.section == Section::extreme) f.repro_status = "not generated (--repro-dir -)";
    return true;
  }
  const fs::path dir = o.repro_dir.empty() ? fs::path(o.out_dir) / "repro" : fs::path(o.repro_dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    std::cerr << "orientcheck conformance: " << dir.string() << " exists and is not a directory\n";
    return false;
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  const fs::path staging = parent / fmt::format(".{}.staging-{}", dir.filename().string(), ::getpid());
  const fs::path scratch = fs::temp_directory_path(ec) / fmt::format("orientcheck-repro-{}", ::getpid());
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec) {
    std::cerr << "orientcheck conformance: cannot create " << staging.string() << ": " << ec.message() << "\n";
    return false;
  }
  int written = 0, reproduced = 0;
  for (Finding& f : findings) {
    if (f.section != Section::defect && f.section != Section::extreme) continue;
    ReproRequest q;
    q.library = f.library;
    q.version = f.version;
    q.precision = f.worst_result->backend->precision;
    q.capability = f.worst.capability;
    q.functions = f.worst.functions;
    q.inputs = f.worst.inputs;
    q.observed = f.worst.observed;
    q.expected = f.worst.expected;
    q.measure = f.worst.measure;
    q.error = f.worst.error;
    q.kind = static_cast<int>(f.worst.kind);
    q.finding_id = f.id;
    std::string why;
    if (!repro_source(q, why)) {
      f.repro_status = "no standalone program: " + why;
      continue;
    }
    const ReproOutcome out = write_compile_run(q, staging.string(), scratch.string());
    if (!out.generated) {
      f.repro_status = "not written: " + out.log.substr(0, 200);
      continue;
    }
    ++written;
    const fs::path rel = fs::relative(fs::path(out.path), staging, ec);
    f.repro_path = (fs::path(o.repro_dir.empty() ? "repro" : dir.filename().string()) / rel).generic_string();
    if (!out.compiled) {
      f.repro_status = "did not compile (see the program's comment for the command)";
    } else if (out.reproduced) {
      f.repro_status = "compiled and run: reproduces";
      ++reproduced;
    } else if (out.exit_code == 0) {
      f.repro_status = "compiled and run: does NOT reproduce";
      f.doubtful = true;
    } else {
      f.repro_status = fmt::format("compiled, but the program failed (exit {})", out.exit_code);
    }
  }
  fs::remove_all(scratch, ec);
  outputs.add_directory(dir.string(), staging.string());
  summary = fmt::format("{} standalone reproductions in {} ({} reproduce)\n", written, dir.string(), reproduced);
  return true;
}

}  // namespace

int run_conformance(const ConformanceOptions& o) {
  if (o.cases < 1) {
    std::cerr << "orientcheck conformance: --cases must be at least 1\n";
    return 2;
  }
  const std::vector<Backend> every = all_backends(o);
  if (o.list) {
    for (const Backend& b : every) std::cout << b.library << " " << b.version << " " << b.precision << "\n";
    for (const auto& [lib, why] : skipped_backends()) std::cerr << lib << ": not built (" << why << ")\n";
    return 0;
  }
  for (const std::string& l : o.libraries) {
    if (std::none_of(every.begin(), every.end(), [&](const Backend& b) { return b.library == l; })) {
      for (const auto& [lib, why] : skipped_backends())
        if (lib == l) {
          std::cerr << "orientcheck conformance: library '" << l << "' was not built: " << why << "\n";
          return 2;
        }
      std::cerr << "orientcheck conformance: unknown library '" << l << "' (see --list)\n";
      return 2;
    }
  }
  if (o.libraries.empty())
    for (const auto& [lib, why] : skipped_backends())
      std::cerr << "orientcheck conformance: " << lib << " is not in this run: not built (" << why << ")\n";
  std::vector<Backend> backends;
  for (const Backend& b : every)
    if (selected(o.libraries, b.library) && selected(o.precisions, b.precision)) backends.push_back(b);
  if (backends.empty()) {
    std::cerr << "orientcheck conformance: no backend has that library at that precision (see --list)\n";
    return 2;
  }

  // RapidCheck's global configuration, loaded with its (unused) seed line swallowed: every
  // property runs at --seed.
  if (const std::string err = load_rapidcheck_configuration_quietly(); !err.empty()) {
    std::cerr << "orientcheck conformance: " << err << "\n";
    return 2;
  }
  // Of RC_PARAMS, conformance uses nothing: --seed and --cases say what runs. A reproduce= left in
  // the environment (the line a gate violation prints) would make every property it does not
  // name run no case, so it is refused; any other key is not used, said so here and recorded in
  // the report's provenance (rc_params_not_used).
  if (const char* env = std::getenv("RC_PARAMS")) {
    if (!rc::detail::configuration().reproduce.empty()) {
      std::cerr << "orientcheck conformance: RC_PARAMS has reproduce=: conformance runs the whole catalogue at --seed and "
                   "--cases and does not replay; unset RC_PARAMS (a finding is replayed by its reproduce command or repro "
                   "program)\n";
      return 2;
    }
    std::cerr << "orientcheck conformance: RC_PARAMS=\"" << env << "\" not used (properties run at --seed " << o.seed
              << ", --cases " << o.cases << ")\n";
  }
  const rc::detail::TestParams params = params_for(o);
  const unsigned jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  // A --properties that matches nothing is a usage error, said before anything runs.
  if (!o.properties.empty()) {
    bool any = false;
    for (const Backend& b : backends) {
      const Registry reg = b.make();
      for (const Property& p : reg.properties()) any = any || selected(o.properties, p.id);
      if (any) break;
    }
    if (!any) {
      std::cerr << "orientcheck conformance: no property matches --properties (orientcheck-properties lists them)\n";
      return 2;
    }
  }
  std::vector<Result> results;
  results.reserve(backends.size() * 300);
  bool core_failed = false;
  std::vector<SurveyLine> survey;
  for (const Backend& b : backends) {
    const auto start = std::chrono::steady_clock::now();
    const Registry reg = b.make();
    int pass = 0, fail = 0, na = 0;
    // orient's own laws and the n/a ones run here, the third-party laws in child processes
    // (run_isolated), `jobs` at a time; the results are then taken in the catalogue's order.
    std::vector<const Property*> chosen;
    for (const Property& p : reg.properties())
      if (selected(o.properties, p.id)) chosen.push_back(&p);
    std::vector<IsolatedRun> outcomes(chosen.size());
    std::vector<std::pair<std::size_t, const Property*>> isolated_tasks;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (b.baseline || !chosen[i]->applicable())
        outcomes[i] = {run_one(b, *chosen[i], params, o), ""};
      else
        isolated_tasks.emplace_back(i, chosen[i]);
    }
    run_isolated(isolated_tasks, outcomes, jobs, b, params, o);
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      const Property& p = *chosen[i];
      const std::string& crash = outcomes[i].crash;
      Result r = outcomes[i].result ? std::move(*outcomes[i].result) : crashed_result(b, p, crash);
      if (!crash.empty()) std::cerr << "CRASH " << test_id(b, p) << ": " << crash << "\n";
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
    // The bad-input survey: every probe in a child process (a crash is a result, not the end of the run).
    const std::vector<BadInputSurveyRow> rows = run_bad_input_survey(b.bad_input_probe_count, b.bad_input_probe, b.bad_input_probe_header);
    for (SurveyLine& l : survey_lines(b.library, b.precision, b.library_functions, b.declared_bad_input, rows))
      survey.push_back(std::move(l));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << fmt::format("{:<8} {:<10} {:<6}: {:3} pass, {:3} fail, {:3} n/a, {} bad-input probes  ({:.0f} s)\n",
                             b.library, b.version, b.precision, pass, fail, na, rows.size(), secs);
  }
  std::vector<Finding> findings = findings_of(results);
  survey = merge_precisions(std::move(survey));
  // --out-dir - : no files, unless --json / --markdown / --repro-dir name one.
  const bool no_dir = o.out_dir == "-";
  const std::string json_path = o.json_path.empty() ? (no_dir ? "-" : o.out_dir + "/conformance.json") : o.json_path;
  const std::string md_path = o.markdown_path.empty() ? (no_dir ? "-" : o.out_dir + "/conformance.md") : o.markdown_path;
  ConformanceOptions ro = o;
  if (no_dir && ro.repro_dir.empty()) ro.repro_dir = "-";
  // The repro directory, the JSON and the Markdown are committed together (output_files.hpp):
  // none is replaced unless all can be written.
  OutputSet out("orientcheck conformance");
  std::string repro_summary;
  if (!write_repros(ro, findings, out, repro_summary)) return 2;
  if (json_path != "-") out.add(json_path, make_json(o, backends, results, findings, survey).dump(1) + "\n");
  if (md_path != "-") out.add(md_path, make_markdown(o, backends, results, findings, survey));
  if (!out.commit()) return 2;
  std::cerr << repro_summary << findings.size() << " findings in third-party libraries";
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
  sub->add_option("--seed", options->seed, "RapidCheck seed of every property")->capture_default_str()->check(whole_number(0, UINT64_MAX));
  sub->add_option("--cases", options->cases, "Successful cases per property")->capture_default_str()->check(whole_number(1, 1000000));
  sub->add_option("--search-cases", options->search_cases,
                  "Random cases of each failed property's worst-case search (0: report the shrunk case only)")
      ->capture_default_str()
      ->check(whole_number(0, 1000000));
  sub->add_option("--climb", options->climb_evaluations, "Hill-climb re-evaluations per blamed function and input class")
      ->capture_default_str()
      ->check(whole_number(0, 1000000));
  sub->add_option("--libraries", options->libraries, "Only these libraries (comma-separated; orient is the core)")
      ->delimiter(',');
  sub->add_option("--precisions", options->precisions, "Only these precisions: float, double")
      ->delimiter(',')
      ->check(CLI::IsMember({"float", "double"}));
  sub->add_option("--properties", options->properties, "Only these property ids (comma-separated; 'prefix*' matches a prefix)")
      ->delimiter(',');
  sub->add_option("--out-dir", options->out_dir, "Directory for conformance.json, conformance.md and repro/ ('-': none)")->capture_default_str();
  sub->add_option("--json", options->json_path, "JSON output file ('-': none)");
  sub->add_option("--repro-dir", options->repro_dir,
                  "Directory for the findings' standalone reproduction programs (default <out-dir>/repro; '-': none)");
  sub->add_option("--markdown", options->markdown_path, "Markdown output file ('-': none)");
  sub->add_option("--jobs", options->jobs, "Third-party laws run at once, each in a child process (0: one per CPU)")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  sub->add_flag("--list", options->list, "List the backends and exit");
  sub->add_flag("-v,--verbose", options->verbose, "Print each failure with its replayed library calls on stderr");
  sub->callback([options, &exit_code] { exit_code = run_conformance(*options); });
}

}  // namespace orientcheck::cli
