// The conformance report sorts each kind of defect into its section with the right severity:
// a backend with one planted defect per category (planted_backend.hpp) is run through
// `orientcheck conformance` and the JSON findings are checked.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <fstream>
#include <string>

#include <orient/quat.hpp>

#include "conformance.hpp"
#include "orientcheck/instantiate_backend.hpp"
#include "planted_backend.hpp"

namespace {

using json = nlohmann::json;

class PlantedDefects : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    orientcheck::cli::ConformanceOptions o;
    o.libraries = {"planted"};
    o.cases = 300;
    o.search_cases = 600;
    const auto dir = std::filesystem::temp_directory_path() / ("planted-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    o.json_path = (dir / "conformance.json").string();
    o.markdown_path = (dir / "conformance.md").string();
    o.repro_dir = (dir / "repro").string();  // the planted library has no repro templates: "no standalone program"
    o.extra_backends.push_back(orientcheck::make_backend_catalogue<orientcheck::planted::PlantedBackend<float>>());
    ASSERT_EQ(orientcheck::cli::run_conformance(o), 0);
    std::ifstream in(o.json_path);
    report = json::parse(in);
    std::ifstream md(o.markdown_path);
    markdown.assign(std::istreambuf_iterator<char>(md), {});
    std::filesystem::remove_all(dir);
  }
  /// The findings whose function mentions `function`.
  static std::vector<json> findings(const std::string& function) {
    std::vector<json> out;
    for (const json& f : report["findings"])
      if (f["function"].get<std::string>().find(function) != std::string::npos) out.push_back(f);
    return out;
  }
  static json report;
  static std::string markdown;
};
json PlantedDefects::report;
std::string PlantedDefects::markdown;

TEST_F(PlantedDefects, DocumentedConventionIsANoteNotAFinding) {
  const auto fs = findings("planted::to_axis_angle");
  ASSERT_FALSE(fs.empty()) << markdown;
  bool note = false;
  for (const json& f : fs) {
    if (f["section"] == "convention note") {
      note = true;
      EXPECT_EQ(f["convention"]["key"], "axis_angle.angle_range");
      EXPECT_TRUE(f["rank"].is_null());
    } else {
      ADD_FAILURE() << "to_axis_angle is correct up to its documented range, but: " << f.dump(1);
    }
  }
  EXPECT_TRUE(note);
}

TEST_F(PlantedDefects, EachDefectiveEulerConventionIsItsOwnFinding) {
  const auto xyz = findings("planted::euler_xyz");
  const auto zyx = findings("planted::euler_zyx");
  ASSERT_FALSE(xyz.empty()) << markdown;
  ASSERT_FALSE(zyx.empty()) << "the second defective convention is masked:\n" << markdown;
  for (const auto* fs : {&xyz, &zyx}) {
    bool defect = false;
    for (const json& f : *fs)
      if (f["section"] == "defect" && f["kind"] == "wrong rotation") defect = true;
    EXPECT_TRUE(defect) << (*fs)[0].dump(1);
  }
  // The lock defect is found near lock, and says so.
  bool near_lock = false;
  for (const json& f : zyx)
    if (f["section"] == "defect" && f["where"].get<std::string>().find("gimbal lock") != std::string::npos) near_lock = true;
  EXPECT_TRUE(near_lock) << zyx[0].dump(1);
}

TEST_F(PlantedDefects, ZeroQuaternionIsGarbageNotTheIdentity) {
  const auto fs = findings("planted::rotation_between");
  ASSERT_FALSE(fs.empty()) << "a zero quaternion result passed as the identity:\n" << markdown;
  bool garbage = false;
  for (const json& f : fs)
    if (f["section"] == "defect" && f["kind"] == "garbage") garbage = true;
  EXPECT_TRUE(garbage) << fs[0].dump(1);
}

TEST_F(PlantedDefects, SeverityComesFromTheWorstErrorNotTheShrunkInput) {
  const auto fs = findings("planted::from_axis_angle");
  ASSERT_FALSE(fs.empty()) << markdown;
  bool checked = false;
  for (const json& f : fs) {
    if (f["section"] != "defect") continue;
    checked = true;
    // angle (1 + 1e-3 angle) turns up to 1e-3 pi^2 ~ 0.0099 rad too far near pi: a wrong rotation.
    EXPECT_EQ(f["kind"], "wrong rotation") << f.dump(1);
    EXPECT_GT(f["worst"]["error"].get<double>(), 5e-3) << f.dump(1);
    if (!f["shrunk"].is_null()) {
      const double shrunk = f["shrunk"]["error"].get<double>();
      EXPECT_GT(f["worst"]["error"].get<double>(), 10 * shrunk) << f.dump(1);
    }
  }
  EXPECT_TRUE(checked) << fs[0].dump(1);
}

TEST_F(PlantedDefects, ExtremeMagnitudeOnlyDefectIsApartAndNotRanked) {
  const auto fs = findings("planted::inverse");
  ASSERT_FALSE(fs.empty()) << markdown;
  for (const json& f : fs) {
    EXPECT_EQ(f["section"], "extreme magnitude") << f.dump(1);
    EXPECT_EQ(f["input_class"], "extreme magnitude") << f.dump(1);
  }
  // Ranked defects come first: every extreme finding ranks after every ordinary/near-singular one.
  int last_defect = 0, first_extreme = 1 << 30;
  for (const json& f : report["findings"]) {
    if (f["rank"].is_null()) continue;
    if (f["section"] == "defect") last_defect = std::max(last_defect, f["rank"].get<int>());
    if (f["section"] == "extreme magnitude") first_extreme = std::min(first_extreme, f["rank"].get<int>());
  }
  EXPECT_LT(last_defect, first_extreme);
}

/// The bad-input survey's lines for one function and input class.
std::vector<json> survey(const json& report, const std::string& function, const std::string& input) {
  std::vector<json> out;
  for (const json& l : report["bad_input"])
    if (l["function"] == function && l["input"] == input) out.push_back(l);
  return out;
}

TEST_F(PlantedDefects, BrokenDocumentedBadInputResultIsADefect) {
  const auto fs = findings("planted::normalize");
  ASSERT_FALSE(fs.empty()) << "normalize breaks its documented zero-quaternion result unreported:\n" << markdown;
  for (const json& f : fs) {
    EXPECT_EQ(f["section"], "defect") << f.dump(1);
    EXPECT_EQ(f["kind"], "garbage") << f.dump(1);
    EXPECT_FALSE(f["rank"].is_null()) << f.dump(1);
  }
  const auto lines = survey(report, "normalize", "zero_quaternion");
  ASSERT_EQ(lines.size(), 1u) << report["bad_input"].dump(1);
  EXPECT_EQ(lines[0]["status"], "breaks its documentation");
  EXPECT_EQ(lines[0]["documented"]["outcome"], "identity");
  EXPECT_EQ(lines[0]["outcomes"]["zero"], lines[0]["variants"]);
}

TEST_F(PlantedDefects, UndocumentedSilentBadInputIsANoteNotAFinding) {
  EXPECT_TRUE(findings("planted::to_matrix").empty()) << markdown;
  const auto lines = survey(report, "to_matrix", "non_finite_quaternion");
  ASSERT_EQ(lines.size(), 1u) << report["bad_input"].dump(1);
  EXPECT_EQ(lines[0]["status"], "undocumented, silent");
  EXPECT_EQ(lines[0]["outcomes"]["identity"], lines[0]["variants"]);
  EXPECT_FALSE(lines[0].contains("documented"));
  EXPECT_NE(markdown.find("Undocumented, silent"), std::string::npos);
}

TEST_F(PlantedDefects, ACrashOnBadInputIsReportedAndTheRunGoesOn) {
  const auto lines = survey(report, "conjugate", "non_finite_quaternion");
  ASSERT_EQ(lines.size(), 1u) << report["bad_input"].dump(1);
  EXPECT_EQ(lines[0]["status"], "crashed or hung");
  EXPECT_NE(lines[0]["failure"].get<std::string>().find("signal 11"), std::string::npos) << lines[0].dump(1);
  // The probes after it ran: the survey has lines for functions probed later (from_axis_angle).
  EXPECT_FALSE(survey(report, "from_axis_angle", "non_finite_scalar").empty());
}

TEST_F(PlantedDefects, CorrectFunctionsProduceNoFinding) {
  for (const char* fn : {"planted::multiply", "planted::rotate", "planted::to_matrix", "planted::from_matrix"})
    EXPECT_TRUE(findings(fn).empty()) << fn << " is orient's own code:\n" << markdown;
}

}  // namespace

// A library that kills the process (an assertion, abort()) must be reported, not end the run:
// each third-party law runs in a child process (conformance.cpp, run_isolated).
namespace crashing {
struct AbortingProduct {
  using scalar = float;
  static constexpr std::string_view name = "aborting";
  static std::string version() { return "1"; }
  /// Aborts for a left factor with x < 0 (about half the generated rotations): a law of the
  /// product crashes within its first cases; rotate does not (it is correct).
  static orientcheck::Quat<float> multiply(const orientcheck::Quat<float>& a, const orientcheck::Quat<float>& b) {
    if (a.x < 0) std::abort();
    return a * b;
  }
  static orientcheck::Vec3<float> rotate(const orientcheck::Quat<float>& q, const orientcheck::Vec3<float>& p) {
    return orient::rotate(q, p);
  }
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "aborting::multiply"}, {"rotate", "aborting::rotate"}};
  }
};
}  // namespace crashing

TEST(CrashIsolation, ALawThatAbortsIsAnErrorWithItsSignalAndTheRunGoesOn) {
  orientcheck::cli::ConformanceOptions o;
  o.libraries = {"aborting"};
  o.cases = 100;
  o.search_cases = 0;
  const auto dir = std::filesystem::temp_directory_path() / ("crashing-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  o.json_path = (dir / "conformance.json").string();
  o.markdown_path = (dir / "conformance.md").string();
  o.repro_dir = "-";
  o.extra_backends.push_back(orientcheck::make_backend_catalogue<crashing::AbortingProduct>());
  ASSERT_EQ(orientcheck::cli::run_conformance(o), 0);
  std::ifstream in(o.json_path);
  const json report = json::parse(in);
  std::ifstream md_in(o.markdown_path);
  const std::string md((std::istreambuf_iterator<char>(md_in)), {});
  std::filesystem::remove_all(dir);
  int crashed = 0, passed_rotate = 0;
  for (const json& r : report["results"]) {
    if (r["library"] != "aborting") continue;
    const std::string id = r["property"];
    if (r.contains("crashed")) {
      ++crashed;
      EXPECT_EQ(r["status"], "error") << id;
      EXPECT_NE(r["crashed"].get<std::string>().find("signal 6"), std::string::npos) << r.dump(1);
      EXPECT_TRUE(id.rfind("concat.", 0) == 0 || id == "robust.multiply") << id;  // only the product's laws
    }
    if (id == "rotate.preserves_length" && r["status"] == "pass") ++passed_rotate;
  }
  EXPECT_GE(crashed, 3) << "concat.associative, .identity, .commutator all use the aborting product";
  EXPECT_EQ(passed_rotate, 1) << "the run went on after the crashes";
  EXPECT_NE(md.find("## Crashes"), std::string::npos);
}
