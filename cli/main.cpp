// orientcheck — the command line of the suite (build/bin/orientcheck).
//   orientcheck conformance [options]   the property catalogue on every library (cli/conformance.cpp)
//   orientcheck accuracy [options]      the accuracy engine (cli/accuracy.cpp); accuracy merge FILES...
//   orientcheck report [options]        the study report from their results (cli/report.cpp)
//   orientcheck gate --budgets FILE     the CI gate (cli/gate.cpp): exit 0 pass, 1 violated, 2 error
//   orientcheck diff OLD NEW            regressions between two accuracy results (cli/diff.cpp)
// Exit codes: 0 success, 1 orient's own core failed, 2 usage or I/O error.
#include <CLI/CLI.hpp>

#include <iostream>

#include "accuracy.hpp"
#include "conformance.hpp"
#include "diff.hpp"
#include "gate.hpp"
#include "orientcheck/backend_list.hpp"
#include "report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"orientcheck: property-based verification and accuracy study of 3D orientation code"};
  app.require_subcommand(1);
  int exit_code = 0;
  orientcheck::cli::add_conformance_command(app, exit_code);
  orientcheck::cli::add_accuracy_command(app, exit_code);
  orientcheck::cli::add_report_command(app, exit_code);
  orientcheck::gate::add_gate_command(app, exit_code, orientcheck::third_party_catalogues());
  orientcheck::cli::add_diff_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and usage
    return 2;
  }
  return exit_code;
}
