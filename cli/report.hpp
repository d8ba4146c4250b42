// cli/report.hpp — `orientcheck report`: the study report (reports/study.md) from the results of
// the other commands. The driver (cli/report.cpp) loads and checks the inputs; the plots
// (cli/report_plots.cpp: data files and gnuplot scripts) and the text (cli/report_tables.cpp:
// study.md, study.tex, tables/*.csv) are written from them. scripts/study renders the gnuplot
// scripts and moves the whole directory into place.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "output_files.hpp"

namespace CLI {
class App;
}

namespace orientcheck::cli {

/// Register `report` on `app` (exit code 0 success, 2 usage, malformed input or I/O error).
void add_report_command(CLI::App& app, int& exit_code);

/// Everything the report is made from. Each json is the parsed file; each *_command is the
/// command line that produced it (what the report prints under the numbers taken from it).
struct ReportInputs {
  nlohmann::ordered_json accuracy;     // orientcheck-accuracy/1 (accuracy/README.md)
  nlohmann::ordered_json conformance;  // orientcheck-conformance/3 (reports/README.md)
  nlohmann::ordered_json bench;        // Google Benchmark JSON of orientcheck-bench (accuracy/bench/README.md)
  nlohmann::ordered_json fits;         // orientcheck-fits/1 (orientcheck-fit --json; accuracy/README.md)
  std::string accuracy_command, conformance_command, bench_command, fits_command;
  std::string report_command;  // `build/bin/orientcheck report ...` that regenerates it in final_dir
  std::string study_command;   // the scripts/study invocation that ran everything ("" if run by hand)
  std::string out_dir;         // where study.md, study.tex, tables/, data/, plots/ go
  std::string final_dir;       // where they will be read from (scripts/study writes to a staging
                               // directory, then moves it there): the directory in printed commands
  /// Where every file of the report is staged, to be committed together once all of it is made
  /// (run_report; output_files.hpp). Null: each file is written at once (the unit tests).
  OutputSet* outputs = nullptr;

  /// Stage (or, without an OutputSet, write) one file of the report; throws std::runtime_error.
  void write(const std::string& path, const std::string& content) const {
    if (outputs != nullptr) outputs->add(path, content);
    else if (!write_atomically(path, content, "orientcheck report")) throw std::runtime_error("cannot write " + path);
  }
};

/// One plot: plots/<id>.gp, run by gnuplot from out_dir, writes plots/<id>.svg and plots/<id>.png
/// from data/<id>*.dat.
struct Plot {
  std::string id;       // file stem, e.g. "error_vs_angle", "heatmap_blow_article"
  std::string section;  // "error_vs_angle", "heatmap", "histogram", "pareto", "drift", "velocity"
  std::string title;
  std::string caption;  // what it shows and how its data were obtained (bound kind), 1-3 sentences
  std::string command;  // the command that regenerates it (data, then gnuplot)
};

/// Writes data/*.dat and plots/*.gp under in.out_dir; throws std::runtime_error on failure.
std::vector<Plot> write_plots(const ReportInputs& in);

/// Writes study.md, study.tex and tables/*.csv under in.out_dir; throws std::runtime_error.
void write_report(const ReportInputs& in, const std::vector<Plot>& plots);

}  // namespace orientcheck::cli
