// cli/gate.hpp — the CI correctness gate: the property catalogue and a CI-sized accuracy sweep for
// the backends and methods a budgets file names, compared with the budgets (docs in
// reports/README.md, "The gate"; the budgets format orientcheck-budgets/1 there too).
//
// Exit codes (the gate's stable contract):
//   0  every property and budget holds (fixed known failures are reported as improvements)
//   1  a budget exceeded, or a property failed that the budgets file does not list as known
//   2  usage or configuration error: bad option, unreadable or malformed budgets file (the
//      message names the file, line and key; an expected_failures id that is not a property of
//      its backend is one), a backend or method the file names that the gate does not have, an
//      invalid RC_PARAMS, an unwritable output
//
// What it ran, it says: every check is one of ran (passed, improved, known failure, violated),
// n/a (the backend lacks a capability the law needs) or nothing checked (every case of the law
// had nothing to check, RC_TAG "... nothing to check"; or none ran) — in the summary line, in the
// listing and as JUnit <skipped/> (reports/README.md, "The gate").
//
// Used by `orientcheck gate` (cli/main.cpp, every backend this build has) and by a user's own
// gate executable (orientcheck_add_conformance in the installed CMake package), which passes the
// catalogue of the user's adapter.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orientcheck/backend_catalogue.hpp"

namespace CLI {
class App;
}

namespace orientcheck::gate {

struct GateOptions {
  std::string budgets;        // the budgets file (TOML, orientcheck-budgets/1)
  std::string junit;          // JUnit XML output ("" : none)
  std::string write_budgets;  // derive a budgets file from this run instead of checking one
  double margin = 1.01;       // --write-budgets: budget = measured × margin + 8 eps (gate.cpp says why)
  std::vector<std::string> libraries;  // --write-budgets: the backends to include (empty: all)
  int cases = 200;                     // --write-budgets: property cases per backend
  std::uint64_t samples = 20000;       // --write-budgets: rounding samples per method and precision
  bool quiet = false;                  // only the summary line and the violations
  /// --write-budgets: what the file covers. orientcheck (`orientcheck gate`): orient's own lib/
  /// methods and every backend's (or --libraries') failures, as reports/budgets.toml. user (a
  /// user's gate, gate_main): the user's backends only (default --libraries: the backends passed
  /// to gate_main) with budgets for their own <library>.<name> methods, not orient's.
  enum class Scope { orientcheck, user } scope = Scope::orientcheck;
  /// --write-budgets: the command line named in the file's header ("": this process's own,
  /// /proc/self/cmdline, or `orientcheck gate` and the options when that is unreadable).
  std::string command;
};

/// The backends a gate can check: orient's own core (float, double) first, then `extra`.
std::vector<BackendCatalogue> with_orient_core(std::vector<BackendCatalogue> extra);

/// Run the gate on `backends` (see the exit codes above).
int run_gate(const GateOptions& options, const std::vector<BackendCatalogue>& backends);

/// Register `gate` on `app`, checking `backends`.
void add_gate_command(CLI::App& app, int& exit_code, std::vector<BackendCatalogue> backends);

/// main() of a standalone gate executable: `<program> --budgets FILE [--junit FILE] ...` with
/// orient's core and `backends`; its --write-budgets writes `backends` and their methods only
/// (Scope::user). Returns the exit code.
int gate_main(int argc, char** argv, std::vector<BackendCatalogue> backends);

}  // namespace orientcheck::gate
