// cli/report.cpp — `orientcheck report`: load and check the inputs, then write the plots' data and
// scripts (report_plots.cpp) and the report's text and tables (report_tables.cpp).
#include "report.hpp"

#include "output_files.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace orientcheck::cli {
namespace {

struct ReportOptions {
  std::string accuracy, conformance, bench, fits, out_dir = "reports";
  std::string final_dir;  // default: out_dir
  std::string study_command;
};

nlohmann::ordered_json load(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the " + what + " file " + path);
  try {
    return nlohmann::ordered_json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + " is not valid JSON (" + what + "): " + e.what());
  }
}

void expect_schema(const nlohmann::ordered_json& j, const std::string& path, const std::string& schema) {
  if (!j.is_object() || !j.contains("schema") || j["schema"] != schema)
    throw std::runtime_error(path + ": not a " + schema + " file (its \"schema\" field)");
}

int run_report(const ReportOptions& o) {
  ReportInputs in;
  try {
    in.accuracy = load(o.accuracy, "accuracy");
    expect_schema(in.accuracy, o.accuracy, "orientcheck-accuracy/1");
    in.conformance = load(o.conformance, "conformance");
    expect_schema(in.conformance, o.conformance, "orientcheck-conformance/3");
    in.bench = load(o.bench, "benchmark");
    if (!in.bench.is_object() || !in.bench.contains("benchmarks") || !in.bench["benchmarks"].is_array())
      throw std::runtime_error(o.bench + ": not a Google Benchmark JSON file (no \"benchmarks\" array)");
    in.fits = load(o.fits, "fits");
    expect_schema(in.fits, o.fits, "orientcheck-fits/1");
    in.accuracy_command = in.accuracy.at("provenance").at("command").get<std::string>();
    in.conformance_command = in.conformance.at("provenance").at("command").get<std::string>();
    in.bench_command = in.bench.contains("context") && in.bench["context"].contains("orientcheck_command")
                           ? in.bench["context"]["orientcheck_command"].get<std::string>()
                           : std::string("build/bin/orientcheck-bench --benchmark_out=bench.json --benchmark_out_format=json");
    in.fits_command = in.fits.at("command").get<std::string>();
  } catch (const std::exception& e) {
    std::cerr << "orientcheck report: " << e.what() << "\n";
    return 2;
  }
  in.study_command = o.study_command;
  in.out_dir = o.out_dir;
  in.final_dir = o.final_dir.empty() ? o.out_dir : o.final_dir;
  // The inputs' commands record no output location (or only a file name): printed in the report
  // they must write where the report reads, so the location is added here.
  {
    const std::string& f = in.final_dir;
    const auto replace = [](std::string& s, const std::string& from, const std::string& to) {
      const auto at = s.find(from);
      if (at != std::string::npos) s.replace(at, from.size(), to);
    };
    in.accuracy_command += " --json " + f + "/accuracy.json --csv " + f + "/accuracy.csv";
    if (f != "reports") in.conformance_command += " --out-dir " + f;
    replace(in.bench_command, "--benchmark_out=bench.json", "--benchmark_out=" + f + "/bench.json");
    replace(in.fits_command, "--json fits.json", "--json " + f + "/fits.json");
  }
  // The command that regenerates the report where it will be read: its inputs sit beside it
  // (scripts/study puts them there).
  const std::string& f = in.final_dir;
  in.report_command = "build/bin/orientcheck report --accuracy " + f + "/accuracy.json --conformance " + f +
                      "/conformance.json --bench " + f + "/bench.json --fits " + f + "/fits.json --out-dir " + f;
  try {
    std::filesystem::create_directories(std::filesystem::path(o.out_dir) / "plots");
    std::filesystem::create_directories(std::filesystem::path(o.out_dir) / "data");
    std::filesystem::create_directories(std::filesystem::path(o.out_dir) / "tables");
    // Every file is staged and committed at the end, all together (output_files.hpp): an error or
    // an interruption while the report is made leaves the previous report's files as they were.
    OutputSet outputs("orientcheck report");
    in.outputs = &outputs;
    const std::vector<Plot> plots = write_plots(in);
    write_report(in, plots);
    if (!outputs.commit()) return 2;
  } catch (const std::exception& e) {
    std::cerr << "orientcheck report: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = app.add_subcommand("report", "Write the study report (study.md, plots' data and gnuplot scripts, CSV, LaTeX)");
  sub->add_option("--accuracy", o->accuracy, "orientcheck accuracy --json output")->required()->check(CLI::ExistingFile);
  sub->add_option("--conformance", o->conformance, "orientcheck conformance --json output")->required()->check(CLI::ExistingFile);
  sub->add_option("--bench", o->bench, "orientcheck-bench --benchmark_out JSON")->required()->check(CLI::ExistingFile);
  sub->add_option("--fits", o->fits, "orientcheck-fit --json output")->required()->check(CLI::ExistingFile);
  sub->add_option("--out-dir", o->out_dir, "Directory of study.md, tables/, data/, plots/")->capture_default_str();
  sub->add_option("--final-dir", o->final_dir,
                  "The directory the report will be read from, for the printed commands (default: --out-dir)");
  sub->add_option("--study-command", o->study_command, "The scripts/study command line that ran everything (for the provenance)");
  sub->callback([o, &exit_code] { exit_code = run_report(*o); });
}

}  // namespace orientcheck::cli
