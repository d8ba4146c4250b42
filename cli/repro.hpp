// cli/repro.hpp — a standalone reproduction program per conformance finding.
//
// For a finding's worst call (a TraceEntry of properties/include/orientcheck/traced.hpp, turned
// into a ReproRequest by the caller), repro_source writes a small C++ program that includes ONLY
// the library's headers and the standard library, calls the library function on the exact
// inputs (hex-float literals), prints the library's result and orient's MPFR answer (written in
// as constants), measures the error in the finding's measure and exits
//   1  the defect reproduces (error >= max(recorded / 2, the kind's threshold), or a non-finite
//      result for a NaN/Inf finding, or the range / lock-flag defect for a wrong-branch one),
//   0  it does not (the library agrees here, or less badly than recorded),
//   2  internal error (the repro could not measure).
// It is meant to be pasted into an upstream bug report. The call for each (library,
// capability) is a table of templates in cli/repro/templates.cpp that mirrors the adapters in
// properties/backends/<lib>.hpp (argument order, storage order, Euler angle order).
//
// write_compile_run writes the program to <out_dir>/<library>/<finding_id>.cpp (atomically),
// compiles it with the C++ compiler and the library flags CMake found (cli/repro/flags.cmake),
// runs it, and reports what happened; a compile failure or a timeout is reported, never thrown.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace orientcheck::cli {

/// One finding's worst call, as recorded (the fields of traced.hpp's TraceEntry, plus the
/// library, its version and precision, and the finding's id).
struct ReproRequest {
  std::string library;     // backend name: "glm", "bullet", "boost_quaternion", ...
  std::string version;     // "0.9.9.8"
  std::string precision;   // "float" | "double"
  std::string capability;  // "inverse", "euler.from_quat[intrinsic zyx]", "interpolate[slerp]", ...
  std::string functions;   // TraceEntry::functions (Euler conventions and interpolators; "" otherwise)
  std::string inputs;      // TraceEntry::inputs: the inputs' hex floats in order
  std::string observed;    // TraceEntry::observed
  std::string expected;    // TraceEntry::expected (orient in MPFR, rounded to the precision)
  std::string measure;     // TraceEntry::measure
  double error = 0;        // TraceEntry::error (NaN when the result was not finite)
  int kind = 0;            // the ErrorKind value of traced.hpp (0 agrees ... 5 NaN/Inf)
  std::string finding_id;  // file stem of the repro: "04-glm-inverse" (sanitized to [A-Za-z0-9._-])
};

/// The program's source, or nullopt when there is no template for that library and capability
/// (or the request cannot be turned into one: wrong number of inputs, a measure the generator
/// does not know, no expected value where the measure needs one). `why_not` says which.
std::optional<std::string> repro_source(const ReproRequest& request, std::string& why_not);
std::optional<std::string> repro_source(const ReproRequest& request);

/// Whether a template exists for (library, capability[, functions], precision), without
/// looking at inputs or measure; for listing coverage.
bool has_repro_template(const std::string& library, const std::string& capability, const std::string& functions,
                        const std::string& precision);

struct ReproOutcome {
  std::string path;  // the .cpp written ("" when none was generated)
  bool generated = false, compiled = false, reproduced = false;
  int exit_code = -1;  // the program's exit status (0, 1, 2; 128 + signal if it died; -1 not run)
  std::string log;     // why not generated, the compile command and its output, the program's output
};

/// Time limits of write_compile_run (seconds).
struct ReproLimits {
  double compile_seconds = 600;
  double run_seconds = 60;
};

/// Generate <out_dir>/<library>/<finding_id>.cpp, compile it into <build_dir>/<library>/ and run it.
ReproOutcome write_compile_run(const ReproRequest& request, const std::string& out_dir, const std::string& build_dir,
                               const ReproLimits& limits = {});

/// traced.hpp's thresholds (agrees_ulps, wrong_threshold), which the generated programs use;
/// repeated here so that the generator needs no MPFR headers (cli/tests/repro_test.cpp checks them).
inline constexpr double repro_agrees_ulps = 4;
inline constexpr double repro_wrong_threshold = 1e-3;

/// The hex floats (and inf / nan) of a TraceEntry string, in order, as written.
std::vector<std::string> hex_float_tokens(const std::string& text);

/// The command that compiles `source` into `binary` against `library` at `precision` (empty when
/// CMake found no flags for that library, e.g. its backend is not enabled).
std::vector<std::string> repro_compile_command(const std::string& library, const std::string& precision,
                                               const std::string& source, const std::string& binary);

}  // namespace orientcheck::cli
