// Tests of cli/bad_input_survey: probes in child processes (a crash or a hang is a result),
// the grading against documented results, and the merging of precisions.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "bad_input_survey.hpp"

namespace {

using namespace orientcheck;
using namespace orientcheck::cli;

BadInputSurveyRow header(std::size_t i) {
  BadInputSurveyRow r;
  r.function = i == 0 ? "normalize" : i == 1 ? "conjugate" : "inverse";
  r.input = BadInput::non_finite_quaternion;
  return r;
}

// Probe 0 answers, probe 1 crashes, probe 2 hangs.
BadInputSurveyRow probe(std::size_t i) {
  if (i == 1) std::raise(SIGSEGV);
  if (i == 2) std::this_thread::sleep_for(std::chrono::seconds(30));
  BadInputSurveyRow r = header(i);
  r.observations = {{"(w=nan, ...)", BadInputOutcome::non_finite, "(w=nan, ...)"},
                    {"(w=inf, ...)", BadInputOutcome::identity, "(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0)"}};
  return r;
}

TEST(BadInputSurvey, ACrashAndAHangAreResultsNotTheEndOfTheRun) {
  const auto start = std::chrono::steady_clock::now();
  const auto rows = run_bad_input_survey([] { return std::size_t{3}; }, probe, header, 1.0);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].failure, "");
  EXPECT_EQ(rows[0].observations.size(), 2u);
  EXPECT_EQ(rows[0].observations[1].result, "(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0)");
  EXPECT_EQ(rows[1].function, "conjugate");  // named by its header although it died
  EXPECT_NE(rows[1].failure.find("crashed (signal 11"), std::string::npos) << rows[1].failure;
  EXPECT_NE(rows[2].failure.find("hung"), std::string::npos) << rows[2].failure;
  // The hang was cut at the time limit, not waited out.
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST(BadInputSurvey, GradesAgainstWhatTheLibraryDocuments) {
  BadInputSurveyRow r = header(0);
  r.observations = {{"a", BadInputOutcome::non_finite, "x"}, {"b", BadInputOutcome::identity, "y"}};
  const DeclaredBadInput nan_documented{"normalize", BadInput::non_finite_quaternion, BadInputOutcome::non_finite,
                                        "x.hpp:1: NaN in, NaN out"};
  // Documented and broken by one variant: the example is the broken one.
  auto lines = survey_lines("lib", "float", {{"normalize", "lib::normalize"}}, {nan_documented}, {r});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].status, SurveyStatus::breaks_documentation);
  EXPECT_EQ(lines[0].example.input, "b");
  EXPECT_EQ(lines[0].library_functions, "lib::normalize");
  // Undocumented: a finite answer to a NaN/Inf input is flagged silent, the example shows it.
  lines = survey_lines("lib", "float", {}, {}, {r});
  EXPECT_EQ(lines[0].status, SurveyStatus::silent);
  EXPECT_EQ(lines[0].example.input, "b");
  // Undocumented and NaN throughout: a plain note.
  r.observations[1].outcome = BadInputOutcome::non_finite;
  lines = survey_lines("lib", "float", {}, {}, {r});
  EXPECT_EQ(lines[0].status, SurveyStatus::undocumented);
  // Documented and kept.
  lines = survey_lines("lib", "float", {}, {nan_documented}, {r});
  EXPECT_EQ(lines[0].status, SurveyStatus::as_documented);
  // A zero quaternion answered by a finite value is not "silent": the input was finite.
  r.input = BadInput::zero_quaternion;
  r.observations = {{"0", BadInputOutcome::identity, "1"}};
  lines = survey_lines("lib", "float", {}, {}, {r});
  EXPECT_EQ(lines[0].status, SurveyStatus::undocumented);
}

TEST(BadInputSurvey, IdenticalLinesOfOneLibraryMergeTheirPrecisions) {
  BadInputSurveyRow r = header(0);
  r.observations = {{"a", BadInputOutcome::non_finite, "x"}};
  std::vector<SurveyLine> lines = survey_lines("lib", "float", {}, {}, {r});
  for (SurveyLine& l : survey_lines("lib", "double", {}, {}, {r})) lines.push_back(l);
  r.observations[0].outcome = BadInputOutcome::finite;
  for (SurveyLine& l : survey_lines("other", "double", {}, {}, {r})) lines.push_back(l);
  const auto merged = merge_precisions(lines);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].precisions, (std::set<std::string>{"double", "float"}));
  const std::string md = survey_markdown(merged, "orientcheck conformance");
  EXPECT_NE(md.find("| lib | double, float | `normalize`"), std::string::npos) << md;
  EXPECT_EQ(survey_json(merged).size(), 2u);
}

}  // namespace
