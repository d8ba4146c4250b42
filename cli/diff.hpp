// cli/diff.hpp — `orientcheck diff OLD.json NEW.json [--threshold R]`: the regressions and
// improvements between two accuracy results, per method × precision × study × range and metric
// (a metric counts as changed when it moves by more than R relative; NaN results appearing is a
// regression). Exit 0 none, 1 a regression, 2 usage or malformed input.
#pragma once

namespace CLI {
class App;
}

namespace orientcheck::cli {

void add_diff_command(CLI::App& app, int& exit_code);

}  // namespace orientcheck::cli
