// cli/bad_input_survey.hpp — the conformance report's bad-input section: what every library
// function does with NaN, Inf and zero input, beside what the library documents.
//
// Each probe of a backend (properties/include/orientcheck/bad_input_probes.hpp) runs in a child
// process (fork), so that a library that crashes or hangs on bad input is reported as such
// instead of taking the conformance run down. The probes' outcomes are then graded:
//   as documented          the library documents the result (DeclaredBadInput) and every variant
//                          of the input class gives it;
//   breaks documentation   it documents a result and some variant gives another (the law
//                          bad_input.documented.<input>[<function>] fails too, and is a ranked finding);
//   undocumented           no declaration: a note, with the outcomes observed. Flagged
//                          "silent" when a NaN/Inf input gives a finite result for some variant
//                          (a caller cannot detect it), "crashed" or "hung" when the child died.
// Undocumented behaviour is never judged against orient's own choices: it is listed, not ranked.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "orientcheck/backend.hpp"
#include "orientcheck/bad_input_probes.hpp"

namespace orientcheck::cli {

/// Run probe 0 … count()−1 each in a child process with a time limit; `header` names a probe
/// (function and input class) without running it, for a child that dies.
std::vector<BadInputSurveyRow> run_bad_input_survey(const std::function<std::size_t()>& count,
                                                    const std::function<BadInputSurveyRow(std::size_t)>& probe,
                                                    const std::function<BadInputSurveyRow(std::size_t)>& header,
                                                    double timeout_seconds = 20);

enum class SurveyStatus { as_documented, breaks_documentation, undocumented, silent, crashed };
const char* to_string(SurveyStatus s);

/// One line of the section: one function, one input class, one library, over its precisions.
struct SurveyLine {
  std::string library, function, library_functions;
  BadInput input = BadInput::zero_quaternion;
  std::map<std::string, int> outcomes;  // outcome name → variants giving it
  int variants = 0;
  std::string failure;                  // the child's death, if it died
  std::optional<DeclaredBadInput> documented;
  SurveyStatus status = SurveyStatus::undocumented;
  BadInputObservation example;          // the variant that shows the status (a broken or silent one), else the first
  std::set<std::string> precisions;
};

/// The lines of one backend's survey (rows from run_bad_input_survey).
std::vector<SurveyLine> survey_lines(const std::string& library, const std::string& precision,
                                     const std::map<std::string, std::string>& library_functions,
                                     const std::vector<DeclaredBadInput>& declared,
                                     const std::vector<BadInputSurveyRow>& rows);

/// Lines of several backends, with identical lines of one library's precisions merged.
std::vector<SurveyLine> merge_precisions(std::vector<SurveyLine> lines);

/// The Markdown section and its JSON ("bad_input" in conformance.json).
std::string survey_markdown(const std::vector<SurveyLine>& lines, const std::string& command);
nlohmann::ordered_json survey_json(const std::vector<SurveyLine>& lines);

}  // namespace orientcheck::cli
