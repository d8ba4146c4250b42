// cli/conformance.hpp — `orientcheck conformance`: the property catalogue on every backend at a
// fixed seed and case count, with every failure replayed against orient in MPFR precision,
// written as reports/conformance.json and reports/conformance.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orientcheck/backend_catalogue.hpp"

namespace CLI {
class App;
}

namespace orientcheck::cli {

struct ConformanceOptions {
  std::uint64_t seed = 20261213;   // RapidCheck seed of every property
  int cases = 1000;                // successful cases per property
  int search_cases = 1000;         // random cases of a failed property's worst-case search (0: none)
  int climb_evaluations = 400;     // hill-climb re-evaluations per blamed function and class
  std::vector<std::string> libraries;   // empty: all (and orient's core)
  std::vector<std::string> precisions;  // "float", "double" (the command line rejects others); empty: all
  std::vector<std::string> properties;  // empty: all; an entry ending in '*' is a prefix
  std::string out_dir = "reports";      // conformance.json and conformance.md go here
  std::string json_path;                // overrides out_dir/conformance.json ("-": none)
  std::string markdown_path;            // overrides out_dir/conformance.md ("-": none)
  std::string repro_dir;                // standalone repro programs; default out_dir/repro ("-": none)
  bool list = false;                    // list the backends and exit
  bool verbose = false;                 // print each failure's account on stderr
  /// Third-party laws run at once, each in its own child process (0: one per CPU). The results,
  /// and so the reports, are the same for every value: each law runs alone at its own seed.
  unsigned jobs = 0;
  /// Backends besides the built-in ones (not a command-line option: for tests, e.g. a backend
  /// with planted defects, cli/tests/conformance_planted_test.cpp).
  std::vector<BackendCatalogue> extra_backends;
};

/// Register the subcommand on `app`; the callback runs it and stores the exit code.
void add_conformance_command(CLI::App& app, int& exit_code);

/// Run with the given options; returns the process exit code (0: the run completed, whatever
/// the third-party findings; 1: orient's own core failed a law; 2: bad options / unwritable output).
int run_conformance(const ConformanceOptions& options);

}  // namespace orientcheck::cli
