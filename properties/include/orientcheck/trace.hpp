// orientcheck/trace.hpp — the recorder of traced library calls: one TraceEntry per call (inputs,
// the library's answer, orient's answer, the error and its kind: grading.hpp), the Trace that
// collects them, and the replay of a failed property's shrunk case with its backend recording
// (traced.hpp's Traced<B> fills the entries).
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "grading.hpp"
#include "registry.hpp"
#include "trace_inputs.hpp"

namespace orientcheck {

/// One library call in a replayed case.
struct TraceEntry {
  std::string capability;  // "rotate", "euler.from_quat[intrinsic x-y-z]", "interpolate[slerp]"
  std::string functions;   // the library functions of an Euler convention / interpolator ("" otherwise)
  std::string inputs;      // exact, as passed
  std::string observed;    // the library's result, exact
  std::string expected;    // orient in Reference precision, rounded to T ("" if orient has no twin)
  std::string measure;     // what error is: "rotation angle (rad)", "relative error", ...
  double error = 0;        // in that measure (NaN when observed is not finite)
  double error_eps = 0;    // error / ε of T
  ErrorKind kind = ErrorKind::agrees;
  std::string note;        // e.g. "|q| - 1 = 3.1e-02", "angles differ from orient's by 6.28"
  /// The key of the convention the deviation is about (backend.hpp, DeclaredConvention), or "":
  /// an angle outside [0, π], Euler angles outside orient's ranges, inverse() = conjugate, ...
  std::string convention;
  /// The library's answer is the right rotation in another representation (another branch or
  /// range of the angles, a rotation vector of length > π, a lock flag with another threshold):
  /// a representation difference, never graded as a wrong rotation.
  bool representation = false;
  InputClass input_class = InputClass::ordinary;
  std::string input_reason;  // where the input is, in words ("near gimbal lock (D = 3e-06)")
  /// The same call re-evaluated at inputs perturbed by a relative `scale` (drawn from the
  /// generator), graded the same way: the worst-case search climbs along it. Empty for calls
  /// that are not re-evaluable.
  std::function<TraceEntry(std::mt19937_64&, double)> retry;
};

/// The recorder of traced calls. The runner that wants evidence (the conformance replay, the
/// worst-case search) owns one and passes it explicitly: Registry's run and replay hand it to the
/// property body (registry.hpp), the law hands it to its backend (catalogue/law.hpp,
/// OC_BACKEND: `bk` is Traced<B>{recorder}), and every traced call of that backend records into
/// it. A backend made without a recorder (nullptr: the gtest run, the gate) records nothing.
struct Trace {
  bool enabled = false;
  std::vector<TraceEntry> entries;
};

/// Replay a failed property's shrunk case (registry.hpp, replay_with) with its backend recording
/// into `recorder`: enabled for the replay, cleared before every evaluation of the body, so that
/// what is left is the failing evaluation's calls.
inline Outcome replay(const Property& p, const std::string& test_id, const rc::detail::Reproduce& shrunk_case,
                      Trace& recorder, const rc::detail::TestParams& params = run_params()) {
  recorder.enabled = true;
  Outcome out = replay_with(p, test_id, shrunk_case, [&recorder] { recorder.entries.clear(); }, &recorder, params);
  recorder.enabled = false;
  return out;
}

/// Record a bad-input call that broke the library's documented result (bad_input_laws.hpp):
/// graded NaN/Inf when the library returned NaN or Inf where it documents a finite result, else
/// garbage. There is no MPFR yardstick for bad input: the library's documentation is the answer.
inline void record_documented_bad_input(Trace* recorder, std::string function, std::string library_functions, std::string inputs,
                                        std::string observed, std::string documented, std::string input_words,
                                        bool observed_non_finite) {
  if (recorder == nullptr || !recorder->enabled || recorder->entries.size() >= 256) return;
  Trace& t = *recorder;
  TraceEntry e;
  e.capability = std::move(function);
  e.functions = std::move(library_functions);
  e.inputs = std::move(inputs);
  e.observed = std::move(observed);
  e.expected = std::move(documented);
  e.measure = "documented bad-input result";
  e.kind = observed_non_finite ? ErrorKind::not_finite : ErrorKind::garbage;
  e.error = observed_non_finite ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  e.error_eps = e.error;
  e.input_class = InputClass::ordinary;
  e.input_reason = "bad input: " + std::move(input_words);
  t.entries.push_back(std::move(e));
}

namespace trace_detail {

inline void record(Trace& t, TraceEntry e) {
  // A law evaluates at most a few dozen calls per case (the monotonicity law samples t); keep
  // the first 256 of a case so that a pathological loop cannot exhaust memory.
  if (t.entries.size() < 256) t.entries.push_back(std::move(e));
}

}  // namespace trace_detail

}  // namespace orientcheck
