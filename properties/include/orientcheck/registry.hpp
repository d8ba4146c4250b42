// orientcheck/registry.hpp — named properties and how they are run.
//
// A Property is one law of the catalogue instantiated for one backend: an id
// ("inverse.product_right"), the law in words, its tolerance and why, and a RapidCheck body —
// or, when the backend lacks a capability the law needs, no body and the reason it is n/a.
#pragma once

#include <rapidcheck.h>

#include <cstdlib>
#include <any>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace rc::detail {
// Defined in librapidcheck (used by its own reproduce listener) but not declared in an
// installed header of this RapidCheck version.
std::string reproduceMapToString(const std::unordered_map<std::string, Reproduce>& reproduceMap);
}  // namespace rc::detail

namespace orientcheck {

struct Trace;  // traced.hpp: where a property's backend records its calls (nullptr: nowhere)

struct Property {
  std::string id;         // "<group>.<law>[<method>]", unique within a backend
  std::string law;        // the law in words
  std::string tolerance;  // the tolerance and its reason
  /// The RapidCheck body, given the recorder its backend records into (nullptr: none). Empty
  /// when not applicable.
  std::function<void(Trace*)> body;
  std::string not_applicable;  // why, when body is empty ("backend has no rotation_between")
  std::string functions;       // the backend functions the law exercises (for reports)
  bool expected_to_fail = false;  // a known-defective method kept to show the suite catches it

  bool applicable() const { return static_cast<bool>(body); }
};

class Registry {
 public:
  /// Add a law. Id must be unique.
  void add(std::string id, std::string law, std::string tolerance, std::string functions,
           std::function<void(Trace*)> body, bool expected_to_fail = false) {
    properties_.push_back(
        {std::move(id), std::move(law), std::move(tolerance), std::move(body), {}, std::move(functions), expected_to_fail});
  }
  /// Add a law whose body records nothing (a backend without tracing).
  void add(std::string id, std::string law, std::string tolerance, std::string functions, std::function<void()> body,
           bool expected_to_fail = false) {
    add(std::move(id), std::move(law), std::move(tolerance), std::move(functions),
        std::function<void(Trace*)>([body = std::move(body)](Trace*) { body(); }), expected_to_fail);
  }
  /// Add a law the backend cannot run, with the reason (reported as n/a).
  void not_applicable(std::string id, std::string law, std::string tolerance, std::string why) {
    properties_.push_back({std::move(id), std::move(law), std::move(tolerance), {}, std::move(why), {}, false});
  }
  const std::vector<Property>& properties() const { return properties_; }

  /// The backend the laws are being registered for (a std::shared_ptr<const BackendTable<T>>,
  /// erased_backend.hpp): the catalogue's registration reads its capabilities from here.
  void set_backend(std::any backend) { backend_ = std::move(backend); }
  const std::any& backend() const { return backend_; }

 private:
  std::vector<Property> properties_;
  std::any backend_;
};

enum class Status { pass, fail, not_applicable, gave_up, error };

inline const char* to_string(Status s) {
  switch (s) {
    case Status::pass: return "pass";
    case Status::fail: return "fail";
    case Status::not_applicable: return "n/a";
    case Status::gave_up: return "gave up";
    case Status::error: return "error";
  }
  return "?";
}

/// The outcome of running one property.
struct Outcome {
  Status status = Status::pass;
  int cases = 0;                                              // successful cases run
  std::string message;                                        // failure description or n/a reason
  std::vector<std::pair<std::string, std::string>> counterexample;  // (type, exact value) per input
  std::string reproduce;                                      // RC_PARAMS="reproduce=..." value
  std::optional<rc::detail::Reproduce> shrunk_case;           // the failing case, for replay()
  std::map<std::vector<std::string>, int> tags;               // RC_TAG/RC_CLASSIFY distribution
};

/// Run parameters: RapidCheck's configuration (RC_PARAMS) with orientcheck's default of 1000
/// cases per property when RC_PARAMS does not set max_success, and max_size capped at 100
/// (beyond it this RapidCheck version performs an undefined 65-bit shift; docs/references/pitfalls.md).
inline rc::detail::TestParams run_params() {
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (env == nullptr || std::string(env).find("max_success") == std::string::npos) params.maxSuccess = 1000;
  if (params.maxSize > 100) params.maxSize = 100;
  return params;
}

/// A RapidCheck listener that prints nothing: orientcheck reports failures itself (describe()),
/// including the reproduce line, so RapidCheck's end-of-run summary (which would also list the
/// expected failures of known-defective methods as if they were problems) is not wanted.
class QuietListener : public rc::detail::TestListener {
 public:
  void onTestCaseFinished(const rc::detail::CaseDescription&) override {}
  void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
  void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}
};

/// Run one property under `test_id` (the id RapidCheck's reproduce map uses).
inline Outcome run(const Property& p, const std::string& test_id, const rc::detail::TestParams& params = run_params()) {
  Outcome out;
  if (!p.applicable()) {
    out.status = Status::not_applicable;
    out.message = p.not_applicable;
    return out;
  }
  rc::detail::TestMetadata meta;
  meta.id = test_id;
  meta.description = p.id;
  QuietListener quiet;
  const auto body = p.body;
  const std::function<void()> untraced = [body] { body(nullptr); };
  const rc::detail::TestResult result = rc::detail::checkProperty(rc::detail::toProperty(untraced), meta, params, quiet,
                                                                  rc::detail::configuration().reproduce);
  if (result.is<rc::detail::SuccessResult>()) {
    const auto& s = result.get<rc::detail::SuccessResult>();
    out.status = Status::pass;
    out.cases = s.numSuccess;
    out.tags = s.distribution;
  } else if (result.is<rc::detail::FailureResult>()) {
    const auto& f = result.get<rc::detail::FailureResult>();
    out.status = Status::fail;
    out.cases = f.numSuccess;
    out.message = f.description;
    out.counterexample = f.counterExample;
    out.reproduce = rc::detail::reproduceMapToString({{test_id, f.reproduce}});
    out.shrunk_case = f.reproduce;
  } else if (result.is<rc::detail::GaveUpResult>()) {
    const auto& g = result.get<rc::detail::GaveUpResult>();
    out.status = Status::gave_up;
    out.cases = g.numSuccess;
    out.message = g.description;
  } else {
    out.status = Status::error;
    out.message = result.get<rc::detail::Error>().description;
  }
  return out;
}

/// Run a failed property's shrunk case once more (and only it), its backend recording every call
/// into `recorder` (enabled for the replay; cleared before every evaluation of the body, since
/// RapidCheck may evaluate it more than once while it replays the shrink path, so that what is
/// left is the failing evaluation's calls).
/// (traced.hpp has the overload that takes the recorder and does this.)
inline Outcome replay_with(const Property& p, const std::string& test_id, const rc::detail::Reproduce& shrunk_case,
                           const std::function<void()>& before_case, Trace* recorder,
                           const rc::detail::TestParams& params = run_params()) {
  Outcome out;
  if (!p.applicable()) return out;
  rc::detail::TestMetadata meta;
  meta.id = test_id;
  meta.description = p.id;
  QuietListener quiet;
  const auto body = p.body;
  const std::function<void()> wrapped = [body, before_case, recorder] {
    before_case();
    body(recorder);
  };
  const rc::detail::TestResult result = rc::detail::checkProperty(rc::detail::toProperty(wrapped), meta, params, quiet,
                                                                  {{test_id, shrunk_case}});
  if (result.is<rc::detail::FailureResult>()) {
    const auto& f = result.get<rc::detail::FailureResult>();
    out.status = Status::fail;
    out.message = f.description;
    out.counterexample = f.counterExample;
  } else if (result.is<rc::detail::SuccessResult>()) {
    out.status = Status::pass;
  } else {
    out.status = Status::error;
  }
  return out;
}

/// A human-readable account of a failure: the description, every input exactly, and the line
/// that reproduces it.
inline std::string describe(const Outcome& o) {
  std::ostringstream s;
  s << o.message << "\n";
  if (!o.counterexample.empty()) {
    s << "counterexample (after " << o.cases << " passing cases, shrunk):\n";
    for (const auto& [type, value] : o.counterexample) s << "  " << type << " = " << value << "\n";
  }
  if (!o.reproduce.empty()) s << "reproduce with: RC_PARAMS=\"reproduce=" << o.reproduce << "\"\n";
  return s.str();
}

}  // namespace orientcheck
