// cli/accuracy.hpp — `orientcheck accuracy`: the accuracy engine's command (accuracy/README.md).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace orientcheck::cli {

/// Register `accuracy` (and `accuracy merge`) on `app`; the callbacks store the exit code
/// (0 success, 2 usage or I/O error).
void add_accuracy_command(CLI::App& app, int& exit_code);

}  // namespace orientcheck::cli
