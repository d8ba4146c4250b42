// orientcheck/worst_case.hpp — after a property failed: how bad the blamed library function
// really is, and where it fails.
//
// RapidCheck's shrinking minimizes the *input* of a failure, not its error: a function that is
// 0.5 rad wrong for ordinary inputs may shrink to a counterexample where it is 1e-6 off. So a
// failed property is searched again, in two steps, with tracing on (traced.hpp):
//  1. random search: the property's own generators run `cases` more cases (another seed), the
//     body's verdict is caught instead of stopping the run, and every failing case is blamed on
//     its worst library call (a defect before a convention or representation difference, then
//     by kind and error). Per blamed function, input class and category the worst call is kept,
//     and every failing case's input class and reasons are counted ("where it fails").
//  2. hill climb: from each function's worst defect call, the same call is re-evaluated at
//     perturbed inputs (TraceEntry::retry; perturbations keep unit inputs unit and rotation
//     matrices orthogonal, magnitudes as they were: trace_inputs.hpp) over relative scales
//     from 1e-1 down to 1e-14, keeping a move when the error grows and the input stays in its
//     input class (so each class gets its own worst: the finding can say how bad it is for
//     ordinary inputs and how bad near a singularity). Every error of the result is measured
//     against orient's answer in MPFR at that very input, so the worst error is proven there.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "backend.hpp"
#include "registry.hpp"
#include "traced.hpp"

namespace orientcheck {

/// What a blamed call is: a defect, a convention the library declares (backend.hpp), or the
/// right rotation in another representation that the library does not declare.
enum class BlameCategory { defect = 0, convention_difference = 1, convention_note = 2 };

inline const char* to_string(BlameCategory c) {
  switch (c) {
    case BlameCategory::defect: return "defect";
    case BlameCategory::convention_difference: return "convention difference";
    case BlameCategory::convention_note: return "convention note";
  }
  return "?";
}

/// The declared convention that explains an entry, or nullptr. A declared key covers itself and
/// every "<key>[...]" (euler.ranges declares the ranges of all of a library's conventions).
inline const DeclaredConvention* explaining(const TraceEntry& e, const std::vector<DeclaredConvention>& declared) {
  if (e.convention.empty()) return nullptr;
  for (const DeclaredConvention& d : declared) {
    if (d.key == e.convention) return &d;
    if (e.convention.size() > d.key.size() && e.convention.compare(0, d.key.size(), d.key) == 0 &&
        e.convention[d.key.size()] == '[')
      return &d;
  }
  return nullptr;
}

inline BlameCategory category_of(const TraceEntry& e, const std::vector<DeclaredConvention>& declared) {
  if (explaining(e, declared) != nullptr) return BlameCategory::convention_note;
  if (e.representation) return BlameCategory::convention_difference;
  return BlameCategory::defect;
}

/// An error as a number to maximize: NaN (a non-finite result) above everything.
inline double error_score(const TraceEntry& e) { return e.error == e.error ? e.error_eps : 1e300; }

/// a is a worse call than b: a more severe kind, or the same kind and a larger error.
inline bool worse_call(const TraceEntry& a, const TraceEntry& b) {
  if (a.kind != b.kind) return a.kind > b.kind;
  return error_score(a) > error_score(b);
}

/// The call a failing case is blamed on: the worst kind; among calls of that kind a defect
/// before an undeclared representation difference before a declared convention; then the
/// largest error. (A lost-precision call beside a wrong-branch one in the same case is not the
/// reason the case failed; the random search blames it in the cases where it is alone.)
/// nullptr when every call agrees with the reference (the failure is not attributed).
inline const TraceEntry* blamed_call(const std::vector<TraceEntry>& entries, const std::vector<DeclaredConvention>& declared) {
  const TraceEntry* best = nullptr;
  auto key = [&](const TraceEntry& e) {
    return std::make_tuple(static_cast<int>(e.kind), -static_cast<int>(category_of(e, declared)), error_score(e));
  };
  for (const TraceEntry& e : entries) {
    if (e.kind == ErrorKind::agrees) continue;
    if (best == nullptr || key(e) > key(*best)) best = &e;
  }
  return best;
}

/// The worst calls of one blamed function in one input class and category.
struct FunctionWorst {
  TraceEntry worst;            // after the climb (defects) or as found (conventions)
  TraceEntry worst_random;     // the worst of the random search, before the climb
  int failing_cases = 0;       // failing cases blamed on it (random search)
  int climb_evaluations = 0;   // re-evaluations of the climb
  int climb_improvements = 0;  // accepted moves
};

/// The search of one failed property.
struct WorstCaseSearch {
  int cases_run = 0;
  int failing_cases = 0;
  int not_attributed = 0;  // failing cases in which every call agreed with the reference
  /// (capability, input class, category) → worst calls.
  std::map<std::tuple<std::string, int, int>, FunctionWorst> by_function;
  /// (capability, extreme magnitude?, category) → reason → failing cases: where it fails.
  std::map<std::tuple<std::string, bool, int>, std::map<std::string, int>> reasons;
};

struct WorstCaseOptions {
  std::uint64_t seed = 0;
  int cases = 1000;             // random cases of the property's own generators
  int climb_evaluations = 400;  // per function, class and category (defects only)
};

namespace worst_case_detail {

inline void climb(FunctionWorst& f, const std::vector<DeclaredConvention>& declared, int budget, std::uint64_t seed) {
  if (!f.worst.retry || f.worst.kind == ErrorKind::not_finite) return;
  std::mt19937_64 g(seed);
  static constexpr double scales[] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14};
  const int per_scale = std::max(1, budget / (2 * static_cast<int>(std::size(scales))));
  for (int round = 0; round < 2; ++round) {
    for (double scale : scales) {
      for (int k = 0; k < per_scale; ++k) {
        TraceEntry candidate = f.worst.retry(g, scale);
        ++f.climb_evaluations;
        if (category_of(candidate, declared) != BlameCategory::defect) continue;
        if (candidate.input_class != f.worst.input_class) continue;  // the worst of its own input class
        if (!worse_call(candidate, f.worst)) continue;
        f.worst = std::move(candidate);
        ++f.climb_improvements;
        if (f.worst.kind == ErrorKind::not_finite) return;
      }
    }
  }
}

/// The reasons of an input, one by one, without their numbers (so that they can be counted:
/// "within 1e-3 of gimbal lock (D = 3e-06)" counts as "within 1e-3 of gimbal lock");
/// "ordinary input" when there are none.
inline std::vector<std::string> reasons_of(const TraceEntry& e) {
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 0; i < e.input_reason.size(); ++i) {
    if (e.input_reason.compare(i, 2, "; ") == 0) {
      out.push_back(cur);
      cur.clear();
      ++i;
      continue;
    }
    cur += e.input_reason[i];
  }
  if (!cur.empty()) out.push_back(cur);
  for (std::string& r : out) r = r.substr(0, r.find(" ("));
  if (out.empty()) out.push_back("ordinary input");
  return out;
}

}  // namespace worst_case_detail

/// Search a failed property p (of a Traced backend) for its worst errors. The property is run
/// under `test_id` with RapidCheck (so its generators work as in the real run) but never stops
/// at a failure.
inline WorstCaseSearch search_worst_case(const Property& p, const std::string& test_id,
                                         const std::vector<DeclaredConvention>& declared, const WorstCaseOptions& o) {
  WorstCaseSearch s;
  if (!p.applicable()) return s;
  Trace trace;  // the search's own recorder, handed to every evaluation of the body
  const auto body = p.body;
  const std::function<void()> explore = [&] {
    trace.entries.clear();
    bool failed = false;
    try {
      body(&trace);
    } catch (const rc::detail::CaseResult& r) {
      if (r.type == rc::detail::CaseResult::Type::Discard) throw;  // RapidCheck discards it, as in the real run
      failed = r.type == rc::detail::CaseResult::Type::Failure;
    } catch (...) {
      failed = true;  // an exception escaping the library is a failure, as RapidCheck counts it
    }
    ++s.cases_run;
    if (!failed) return;
    ++s.failing_cases;
    const TraceEntry* b = blamed_call(trace.entries, declared);
    if (b == nullptr) {
      ++s.not_attributed;
      return;
    }
    const int cat = static_cast<int>(category_of(*b, declared));
    FunctionWorst& f = s.by_function[{b->capability, static_cast<int>(b->input_class), cat}];
    ++f.failing_cases;
    if (f.failing_cases == 1 || worse_call(*b, f.worst)) f.worst = *b;
    for (const std::string& r : worst_case_detail::reasons_of(*b))
      ++s.reasons[{b->capability, b->input_class == InputClass::extreme, cat}][r];
  };
  rc::detail::TestMetadata meta;
  meta.id = test_id + "/worst-case";
  meta.description = p.id;
  rc::detail::TestParams params;
  params.seed = o.seed;
  params.maxSuccess = o.cases;
  params.maxSize = 100;  // docs/references/pitfalls.md: larger sizes hit an undefined shift in this RapidCheck
  params.maxDiscardRatio = 100;
  QuietListener quiet;
  trace.enabled = true;
  rc::detail::checkProperty(rc::detail::toProperty(explore), meta, params, quiet, {});
  trace.enabled = false;
  trace.entries.clear();
  std::uint64_t climb_seed = o.seed;
  for (auto& [key, f] : s.by_function) {
    f.worst_random = f.worst;
    if (std::get<2>(key) == static_cast<int>(BlameCategory::defect))
      worst_case_detail::climb(f, declared, o.climb_evaluations, ++climb_seed);
  }
  return s;
}

}  // namespace orientcheck
