// Tests of the study report's plots (cli/report_plots.cpp) on small hand-made inputs: every plot
// has its script and data, a script refers only to files that exist (relative paths), missing
// data are handled (no drift array: no drift plots; no benchmark row or a NaN maximum: left out
// of the Pareto plot and said so), the output is byte-identical from run to run, and — where
// gnuplot is installed — one script of each kind renders its SVG and PNG.
// CTest label: report.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../report.hpp"
#include "orientcheck/accuracy/methods.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using orientcheck::cli::Plot;
using orientcheck::cli::ReportInputs;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A rounding result (range full) with a small histogram: `count` samples in bin `bin`.
json rounding(const std::string& method, const std::string& precision, const json& max, int bin) {
  return {{"method", method},
          {"precision", precision},
          {"study", "rounding"},
          {"range", "full"},
          {"bound", "sampled (lower bound)"},
          {"samples", 1000},
          {"angle_error_max", max},
          {"state", {{"angle", {{"count", 1000}, {"nan_count", 0}, {"histogram", json::array({json::array({0, 10}), json::array({bin, 600}), json::array({bin + 1, 390})})}}}}}};
}

ReportInputs sample_inputs(const fs::path& out, bool with_drift) {
  ReportInputs in;
  json results = json::array();
  results.push_back(rounding("slerp", "float", 3.6e-7, 660));
  results.push_back(rounding("slerp", "double", 6.3e-16, 490));
  results.push_back(rounding("nlerp", "float", 0.142, 780));
  results.push_back(rounding("nlerp", "double", 0.142, 780));
  results.push_back(rounding("eberly_8", "float", 1.7e-5, 700));
  results.push_back(rounding("eigen.slerp", "float", 3.0e-7, 660));
  results.push_back(rounding("broken", "float", "NaN", 700));       // a method that returned NaN
  results.push_back(rounding("unbenched", "float", 1e-3, 700));     // no benchmark row
  results.push_back({{"method", "nlerp"},
                     {"precision", "exact"},
                     {"study", "approximation"},
                     {"range", "full"},
                     {"angle_error_max", 0.14222927520490072},
                     {"worst_input", "alpha = 0x1.921fb54442d15p+1, t = 0x1.85d1300ca09f2p-1"}});
  in.accuracy = {{"schema", "orientcheck-accuracy/1"}, {"provenance", {{"command", "build/bin/orientcheck accuracy"}}}, {"results", results}};
  if (with_drift) {
    json drift = json::array();
    for (const std::string precision : {"float", "double"})
      for (const std::string rep : {"quaternion", "matrix"})
        for (const int every : {0, 1}) {
          json points = json::array();
          for (const int n : {1, 10, 100})
            points.push_back({{"steps", n}, {"norm_or_orthogonality_error", 1e-8 * n}, {"determinant_error", nullptr}, {"angle_error", n == 1 ? 0.0 : 1e-9 * n}});
          drift.push_back({{"precision", precision}, {"representation", rep}, {"steps", "same rotation 0.01 rad about (1, 2, 3)"},
                           {"renormalize_every", every}, {"label", rep + ", never renormalized, same step"}, {"points", points}});
        }
    in.accuracy["drift"] = drift;
  } else {
    in.accuracy["drift"] = json::array();
  }
  const auto row = [](const std::string& name, double ns, const char* label) {
    json r = {{"name", name + "_min"}, {"run_name", name}, {"run_type", "aggregate"}, {"repetitions", 3}, {"aggregate_name", "min"}, {"ns_per_interp", ns}};
    if (label != nullptr) r["label"] = label;
    return r;
  };
  in.bench = {{"benchmarks", json::array({row("nlerp/float", 3.8, nullptr), row("nlerp [per-call]/float", 7.9, "per-call"),
                                          row("slerp/float", 60.0, nullptr), row("eberly_8/float", 15.0, nullptr),
                                          row("eigen.slerp/float", 25.0, "per-call"), row("broken/float", 5.0, nullptr),
                                          row("nlerp/double", 4.4, nullptr), row("slerp/double", 80.0, nullptr)})}};
  in.accuracy_command = "build/bin/orientcheck accuracy";
  in.bench_command = "build/bin/orientcheck-bench";
  in.conformance_command = "build/bin/orientcheck conformance";
  in.fits_command = "build/bin/orientcheck-fit --json";
  in.report_command = "build/bin/orientcheck report --out-dir " + out.string();
  in.out_dir = out.string();
  in.final_dir = "reports";  // where the report will be read from: the directory of the printed commands
  fs::remove_all(out);
  fs::create_directories(out / "plots");
  fs::create_directories(out / "data");
  return in;
}

const Plot* find(const std::vector<Plot>& plots, const std::string& id) {
  for (const Plot& p : plots)
    if (p.id == id) return &p;
  return nullptr;
}

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("orientcheck_report_plots_test_" + name); }

TEST(ReportPlots, EveryPlotHasAScriptReferringToExistingRelativeFiles) {
  const fs::path out = temp("scripts");
  const std::vector<Plot> plots = orientcheck::cli::write_plots(sample_inputs(out, true));
  ASSERT_FALSE(plots.empty());
  const std::set<std::string> sections = {"error_vs_angle", "heatmap", "histogram", "pareto", "drift", "velocity"};
  std::set<std::string> ids;
  const std::regex data_ref("\"(data/[^\"]+)\"");
  for (const Plot& p : plots) {
    SCOPED_TRACE(p.id);
    EXPECT_TRUE(ids.insert(p.id).second) << "duplicate id";
    EXPECT_EQ(sections.count(p.section), 1u) << p.section;
    EXPECT_FALSE(p.title.empty());
    EXPECT_FALSE(p.caption.empty());
    EXPECT_EQ(p.command, "build/bin/orientcheck report --out-dir " + out.string() + " && (cd reports && gnuplot plots/" + p.id + ".gp)");
    const std::string script = read(out / "plots" / (p.id + ".gp"));
    ASSERT_FALSE(script.empty());
    EXPECT_NE(script.find("set output \"plots/" + p.id + ".\".format"), std::string::npos);
    EXPECT_NE(script.find("set terminal svg size"), std::string::npos);
    EXPECT_NE(script.find("set terminal pngcairo size"), std::string::npos);
    EXPECT_EQ(script.find(out.string() + "/"), std::string::npos) << "an absolute path in the script";
    int refs = 0;
    for (std::sregex_iterator it(script.begin(), script.end(), data_ref), end; it != end; ++it, ++refs)
      EXPECT_TRUE(fs::exists(out / (*it)[1].str())) << (*it)[1].str();
    EXPECT_GT(refs, 0);
  }
  for (const char* id : {"error_vs_angle", "error_vs_angle_all", "heatmap_nlerp", "histogram_float", "histogram_double",
                         "pareto_float", "pareto_double", "drift_float", "drift_double", "velocity_90", "velocity_170"})
    EXPECT_NE(find(plots, id), nullptr) << id;
}

TEST(ReportPlots, OneHeatmapPerApproximationOfLib) {
  const fs::path out = temp("heatmaps");
  const std::vector<Plot> plots = orientcheck::cli::write_plots(sample_inputs(out, false));
  std::size_t expected = 0;
  for (const auto& m : orientcheck::accuracy::methods())
    if (!m.library && m.in_long_double && !m.exact_slerp) {
      ++expected;
      EXPECT_NE(find(plots, "heatmap_" + m.name), nullptr) << m.name;
    }
  EXPECT_EQ(find(plots, "heatmap_slerp"), nullptr);
  EXPECT_EQ(find(plots, "heatmap_slerp_textbook"), nullptr);
  std::size_t heatmaps = 0;
  for (const Plot& p : plots) heatmaps += p.section == "heatmap" ? 1 : 0;
  EXPECT_EQ(heatmaps, expected);
  // The grid-refined maximum of nlerp (given in the inputs) is marked: block 1 of its data.
  EXPECT_NE(read(out / "data" / "heatmap_nlerp.dat").find("\n\n\n180 0.761"), std::string::npos);
}

TEST(ReportPlots, NoDriftArrayMeansNoDriftPlot) {
  const fs::path out = temp("nodrift");
  const std::vector<Plot> plots = orientcheck::cli::write_plots(sample_inputs(out, false));
  for (const Plot& p : plots) EXPECT_NE(p.section, "drift") << p.id;
  EXPECT_FALSE(fs::exists(out / "data" / "drift_float.dat"));
}

TEST(ReportPlots, ParetoLeavesOutMissingBenchmarksAndNaNMaxima) {
  const fs::path out = temp("pareto");
  const std::vector<Plot> plots = orientcheck::cli::write_plots(sample_inputs(out, false));
  const Plot* p = find(plots, "pareto_float");
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->caption.find("No benchmark row, left out: unbenched"), std::string::npos) << p->caption;
  EXPECT_NE(p->caption.find("Maximum NaN (the method returned NaN), left out: broken"), std::string::npos) << p->caption;
  EXPECT_NE(p->caption.find("about 4.1 ns"), std::string::npos) << p->caption;  // nlerp [per-call] 7.9 - nlerp 3.8
  const std::string data = read(out / "data" / "pareto_float.dat");
  EXPECT_EQ(data.find(" broken "), std::string::npos);
  EXPECT_EQ(data.find(" unbenched "), std::string::npos);
  EXPECT_NE(data.find(" eigen.slerp "), std::string::npos);
  // The front: nlerp (the fastest), eberly_8 (more accurate than nlerp), eigen.slerp (more
  // accurate than both); slerp (slower and less accurate than eigen.slerp) is dominated.
  const std::string front = data.substr(data.find("# Pareto front"));
  EXPECT_NE(front.find("nlerp"), std::string::npos);
  EXPECT_NE(front.find("eigen.slerp"), std::string::npos);
  EXPECT_NE(front.find("eberly_8"), std::string::npos);
  EXPECT_EQ(front.find("\n60 "), std::string::npos) << front;  // slerp (60 ns, 3.6e-7) is dominated by eigen.slerp
  // double: no library row, no per-call row: said so.
  const Plot* d = find(plots, "pareto_double");
  ASSERT_NE(d, nullptr);
  EXPECT_NE(d->caption.find("not measured in this run"), std::string::npos) << d->caption;
}

TEST(ReportPlots, SameInputsGiveIdenticalFiles) {
  const fs::path a = temp("det_a"), b = temp("det_b");
  ReportInputs ia = sample_inputs(a, true), ib = sample_inputs(b, true);
  ib.report_command = ia.report_command;  // the command is part of the scripts' comments
  const std::vector<Plot> pa = orientcheck::cli::write_plots(ia), pb = orientcheck::cli::write_plots(ib);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].id, pb[i].id);
    EXPECT_EQ(pa[i].caption, pb[i].caption);
  }
  std::size_t files = 0;
  for (const char* dir : {"data", "plots"})
    for (const auto& e : fs::directory_iterator(a / dir)) {
      ++files;
      EXPECT_EQ(read(e.path()), read(b / dir / e.path().filename())) << e.path();
    }
  EXPECT_GT(files, 2 * pa.size() - 1);
}

TEST(ReportPlots, ScriptsRenderWithGnuplot) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path out = temp("render");
  const std::vector<Plot> plots = orientcheck::cli::write_plots(sample_inputs(out, true));
  std::set<std::string> done;
  for (const Plot& p : plots) {
    if (!done.insert(p.section).second && p.id != "error_vs_angle_all") continue;  // one per kind
    SCOPED_TRACE(p.id);
    const std::string command = "cd '" + out.string() + "' && gnuplot plots/" + p.id + ".gp 2> plots/" + p.id + ".log";
    EXPECT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(read(out / "plots" / (p.id + ".log")), "") << "gnuplot warned";
    EXPECT_GT(fs::file_size(out / "plots" / (p.id + ".svg")), 1000u);
    EXPECT_GT(fs::file_size(out / "plots" / (p.id + ".png")), 1000u);
  }
}

}  // namespace
