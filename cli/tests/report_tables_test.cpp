// cli/report_tables_test.cpp — write_report (cli/report_tables.cpp) on small synthetic inputs:
// the files it promises exist, the same inputs give the same bytes, every markdown table has one
// column count, and missing data (a NaN maximum, a method without a benchmark row, no drift, no
// findings) is written as such instead of crashing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../report.hpp"

namespace {

using json = nlohmann::ordered_json;
using orientcheck::cli::Plot;
using orientcheck::cli::ReportInputs;

json result(const std::string& method, const std::string& precision, const std::string& study, const std::string& range,
            const json& max, int nan_results = 0) {
  const std::string bound = study == "approximation" ? "grid-refined"
                            : study == "search"      ? "targeted search (lower bound)"
                                                     : "sampled (lower bound)";
  json r = {{"method", method},
            {"precision", precision},
            {"study", study},
            {"range", range},
            {"bound", bound},
            {"how", study + " how"},
            {"samples", 1000},
            {"angle_error_max", max},
            {"angle_error_mean", 1e-8},
            {"angle_error_rms", 2e-8},
            {"angle_error_p99", 3e-8},
            {"angle_error_p999", 4e-8},
            {"nan_results", nan_results},
            {"ulp_max", study == "rounding" ? json(2.5) : json(nullptr)},
            {"norm_error_max", 1e-7},
            {"velocity_error_max", 1e-9},
            {"endpoint_error_max", 0.0},
            {"worst_input",
             study == "approximation" ? "alpha = 0x1.921fb54442d18p+1, t = 0x1p-1" : "p = (...), q = (...), t = 0x1p-1"}};
  if (max.is_number())
    r["angle_error_max_certified"] = {
        {"lower", max.get<double>()}, {"upper", max.get<double>()}, {"width", 1e-39}, {"how", "MPFI"}};
  return r;
}

ReportInputs inputs(const std::string& out_dir) {
  ReportInputs in;
  json results = json::array();
  for (const std::string range : {"full", "le90"}) {
    results.push_back(result("nlerp", "exact", "approximation", range, range == "full" ? 0.1422 : 0.016));
    results.push_back(result("slerp", "exact", "approximation", range, 1e-40));
    results.push_back(result("blow_code", "exact", "approximation", range, 0.04265));
    for (const std::string prec : {"float", "double"}) {
      results.push_back(result("nlerp", prec, "rounding", range, range == "full" ? 0.1422 : 0.016));
      results.push_back(result("slerp", prec, "rounding", range, prec == "float" ? 3.6e-7 : 6e-16));
      results.push_back(result("blow_code", prec, "rounding", range, "NaN", 3));
      results.push_back(result("eigen.slerp", prec, "rounding", range, prec == "float" ? 3e-7 : 6e-16));
    }
  }
  for (const std::string prec : {"float", "double"})
    results.push_back(result("slerp", prec, "search", "full", prec == "float" ? 7e-7 : 1.3e-15));
  in.accuracy = {{"schema", "orientcheck-accuracy/1"},
                 {"provenance",
                  {{"command", "build/bin/orientcheck accuracy --samples 1000"},
                   {"compiler", "g++ 12.2.0"},
                   {"flags", " -O2 -DNDEBUG"},
                   {"fma_contraction", {{"float", false}, {"double", false}}},
                   {"cpu", "test cpu"},
                   {"libraries", {{"boost", "1_74"}, {"mpfr", "4.2.0"}}},
                   {"seed", 1},
                   {"samples", 1000},
                   {"date", "2026-01-01"}}},
                 {"results", results},
                 {"drift", json::array()}};
  json rows = json::array();
  for (const auto& [name, ns] : std::vector<std::pair<std::string, double>>{
           {"nlerp/float", 4.0}, {"slerp/float", 60.0}, {"nlerp/double", 4.5}, {"eigen.slerp/float", 25.0}})
    rows.push_back({{"name", name + "_min"},
                    {"run_name", name},
                    {"run_type", "aggregate"},
                    {"aggregate_name", "min"},
                    {"repetitions", 3},
                    {"ns_per_interp", ns}});
  in.bench = {{"context", {{"orientcheck_cpu", "test cpu"}, {"num_cpus", 2}, {"library_build_type", "debug"}}},
              {"benchmarks", rows}};
  in.conformance = {{"schema", "orientcheck-conformance/3"},
                    {"provenance", {{"command", "build/bin/orientcheck conformance"}, {"seed", 1}, {"cases", 10}}},
                    {"libraries", json::array({{{"library", "eigen"}, {"library_version", "3.4.0"}, {"precision", "float"}}})},
                    {"results", json::array({{{"library", "eigen"}, {"precision", "float"}, {"status", "pass"}},
                                             {{"library", "eigen"}, {"precision", "float"}, {"status", "fail"}}})},
                    {"findings", json::array()}};
  in.fits = {{"schema", "orientcheck-fits/1"},
             {"command", "build/bin/orientcheck-fit --json f.json"},
             {"settings", "test"},
             {"published", json::array({{{"range", "full"},
                                         {"method", "blow_code"},
                                         {"form", "blow"},
                                         {"published_coefficients", {"0.8", "0.5"}},
                                         {"published_max", 0.04265},
                                         {"published_at", {{"rotation_deg", 180.0}, {"t", 0.3}}},
                                         {"refit_coefficients", {"0.84", "0.47"}},
                                         {"refit_max", 0.007856},
                                         {"refit_at", {{"rotation_deg", 135.5}, {"t", 0.17}}},
                                         {"improvement", 5.43},
                                         {"converged", true}}})},
             {"polyslerp", json::array()}};
  in.accuracy_command = "build/bin/orientcheck accuracy --samples 1000";
  in.conformance_command = "build/bin/orientcheck conformance";
  in.bench_command = "build/bin/orientcheck-bench";
  in.fits_command = "build/bin/orientcheck-fit --json f.json";
  in.report_command = "build/bin/orientcheck report";
  in.out_dir = out_dir;
  return in;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The number of unescaped '|' in a markdown table line.
int pipes(const std::string& line) {
  int n = 0;
  for (std::size_t i = 0; i < line.size(); ++i)
    if (line[i] == '|' && (i == 0 || line[i - 1] != '\\')) ++n;
  return n;
}

class ReportTables : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One directory per process: CTest runs each test of this suite as its own process, in
    // parallel, and each one writes the suite's fixture.
    dir_ = std::filesystem::temp_directory_path() / ("orientcheck_report_tables_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const std::vector<Plot> plots = {{"heatmap_nlerp", "heatmap", "nlerp", "exact arithmetic", "gnuplot plots/heatmap_nlerp.gp"},
                                     {"heatmap_slerp", "heatmap", "slerp", "exact arithmetic", "gnuplot plots/heatmap_slerp.gp"}};
    for (const char* run : {"a", "b"}) orientcheck::cli::write_report(inputs((dir_ / run).string()), plots);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  static std::filesystem::path dir_;
};
std::filesystem::path ReportTables::dir_;

TEST_F(ReportTables, WritesTheReportTheLatexAndOneCsvPerTable) {
  const auto a = dir_ / "a";
  EXPECT_TRUE(std::filesystem::exists(a / "study.md"));
  EXPECT_TRUE(std::filesystem::exists(a / "study.tex"));
  for (const char* csv : {"accuracy_float", "accuracy_double", "metrics_float", "recommendation_float", "recommendation_double",
                          "sparse_keys", "conformance_matrix", "refits", "versions"})
    EXPECT_TRUE(std::filesystem::exists(a / "tables" / (std::string(csv) + ".csv"))) << csv;
  const std::string tex = read(a / "study.tex");
  EXPECT_NE(tex.find("booktabs"), std::string::npos);
  EXPECT_NE(tex.find("\\toprule"), std::string::npos);
  EXPECT_NE(tex.find("blow\\_code"), std::string::npos);  // LaTeX-escaped names
}

TEST_F(ReportTables, SameInputsSameBytes) {
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir_ / "a")) {
    if (!entry.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(entry.path(), dir_ / "a");
    std::string x = read(entry.path()), y = read(dir_ / "b" / rel);
    // The output directory is named in the report command only (same here), so the files must match.
    EXPECT_EQ(x, y) << rel;
  }
}

TEST_F(ReportTables, EveryMarkdownTableHasOneColumnCount) {
  std::istringstream md(read(dir_ / "a" / "study.md"));
  std::string line;
  int columns = -1, tables = 0;
  while (std::getline(md, line)) {
    if (line.empty() || line[0] != '|') {
      columns = -1;
      continue;
    }
    if (columns < 0) {
      columns = pipes(line);
      ++tables;
    } else {
      EXPECT_EQ(pipes(line), columns) << line;
    }
  }
  EXPECT_GE(tables, 10);
}

TEST_F(ReportTables, MissingDataIsWrittenAsSuch) {
  const std::string md = read(dir_ / "a" / "study.md");
  EXPECT_NE(md.find("NaN (3 results)"), std::string::npos);           // blow_code's NaN maximum
  EXPECT_NE(md.find("no drift study"), std::string::npos);            // empty drift array
  EXPECT_NE(md.find("No defects found"), std::string::npos);          // no conformance findings
  EXPECT_NE(md.find("no polyslerp results"), std::string::npos);      // fits without polyslerp
  EXPECT_NE(md.find("| slerp | 3.600e-7 | ✓ |"), std::string::npos);  // 4 significant digits, certified
  EXPECT_NE(md.find("[![nlerp](plots/heatmap_nlerp.png)](plots/heatmap_nlerp.svg)"), std::string::npos);
  EXPECT_NE(md.find("[slerp](plots/heatmap_slerp.svg)"), std::string::npos);  // not featured: linked
  EXPECT_NE(md.find("CSV: [tables/accuracy_float.csv](tables/accuracy_float.csv)"), std::string::npos);
}

}  // namespace
