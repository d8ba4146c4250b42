// orientcheck-fit — runs the minimax fits of accuracy/include/orientcheck/accuracy/fit.hpp, prints
// the tables (published constants vs refit, polyslerp per degree), and writes the generated
// header of orient::slerp_polyslerp.
//
//   orientcheck-fit [--write PATH] [--json PATH] [--max-degree N] [--no-published] [--explore-terms]
//
//   --write PATH      write lib/include/orient/polyslerp_coefficients.hpp (the text of
//                     fit::polyslerp_header) to PATH; the command line is recorded in it
//   --json PATH       also write every table as JSON, schema orientcheck-fits/1 (accuracy/README.md),
//                     for the study report; written to PATH.tmp, then renamed
//   --max-degree N    polyslerp degrees 1..N (default 5); a degree is kept only while its fit
//                     converged and its verified maximum is within 1 % of the stage-1 lower
//                     bound (beyond that the fit grid no longer resolves the error: degree 6
//                     reaches 6 %), otherwise the tool stops there and says so
//   --no-published    skip the published-vs-refit tables
//   --explore-terms   print the measurements behind polyslerp_terms() (stage-1 minimax only)
//
// Every number printed is a 3D rotation-angle error (rad) in exact arithmetic, MPFR-verified
// (fit::verify_max_error) unless labelled "lower bound" (the fit's first-order bound) or "fit".
// Runtime on the 2-core machine: about 30 s (45 s with --explore-terms).
#include <orientcheck/accuracy/fit.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fit = orientcheck::accuracy::fit;
using fit::L;
using json = nlohmann::ordered_json;

namespace {

double deg(L alpha) { return static_cast<double>(alpha * 360 / orient::pi<L>()); }

/// Where a verified maximum is: the rotation angle (degrees; 2 alpha) and t.
json at(const fit::Verification& v) { return {{"rotation_deg", deg(v.alpha)}, {"t", static_cast<double>(v.t)}}; }

json comparisons_json(const std::vector<fit::Comparison>& rows) {
  json out = json::array();
  for (const fit::Comparison& c : rows)
    out.push_back({{"range", fit::range_name(c.range)},
                   {"method", c.method},
                   {"form", c.model.name()},
                   {"published_coefficients", c.published},
                   {"published_max", static_cast<double>(c.published_error.max_error)},
                   {"published_at", at(c.published_error)},
                   {"refit_coefficients", c.refit.coefficients},
                   {"refit_max", static_cast<double>(c.refit_error.max_error)},
                   {"refit_at", at(c.refit_error)},
                   {"refit_lower", static_cast<double>(c.refit.minimax_lower)},
                   {"improvement", static_cast<double>(c.improvement())},
                   {"converged", c.refit.converged}});
  return out;
}

void print_published(const fit::FitSettings& fs, const fit::VerifySettings& vs, json& published_json) {
  std::printf("== Published constants vs minimax refit of the same form ==\n");
  std::printf("3D angle error against slerp in exact arithmetic (rad), MPFR-verified maxima; 'at' = (rotation angle,\n"
              "t) of the maximum (also at 1 - t); lower = the refit's stage-1 lower bound; x = published / refit;\n"
              "rel = max error / nlerp's at the same rotation angle (grid).\n");
  for (const fit::Range range : {fit::Range::full, fit::Range::le90}) {
    std::printf("\nrange %s (%s)\n", fit::range_name(range),
                range == fit::Range::full ? "rotations 0..180 deg" : "rotations 0..90 deg");
    std::printf("  %-24s %-12s %-18s %-9s | %-12s %-18s %-12s %-8s %-9s\n", "method", "published", "at (deg, t)", "rel",
                "refit", "at (deg, t)", "lower", "x", "rel");
    const std::vector<fit::Comparison> rows = fit::compare_published(range, fs, vs);
    for (json& row : comparisons_json(rows)) published_json.push_back(std::move(row));
    for (const fit::Comparison& c : rows) {
      std::printf("  %-24s %.6Le (%6.2f, %.4Lf) %.3Le | %.6Le (%6.2f, %.4Lf) %.6Le %7.3Lf %.3Le%s\n", c.method.c_str(),
                  c.published_error.max_error, deg(c.published_error.alpha), c.published_error.t,
                  c.published_error.relative, c.refit_error.max_error, deg(c.refit_error.alpha), c.refit_error.t,
                  c.refit.minimax_lower, c.improvement(), c.refit_error.relative, c.refit.converged ? "" : "  (fit NOT converged)");
    }
    std::printf("  refit coefficients (%s):\n", fit::range_name(range));
    std::vector<fit::Form> shown;
    for (const fit::Comparison& c : rows) {
      if (std::find(shown.begin(), shown.end(), c.model.form) != shown.end()) continue;
      shown.push_back(c.model.form);
      std::printf("    %-15s", c.model.name().c_str());
      for (const std::string& v : c.refit.coefficients) std::printf(" %s", v.c_str());
      std::printf("\n");
    }
  }
  std::printf("\n");
}

void explore_terms(const fit::FitSettings& base) {
  fit::FitSettings fs = base;
  fs.tie_break = false;  // the achievable maximum is a stage-1 question
  std::printf("== polyslerp term sets: stage-1 minimax (fit, long double refined), full range ==\n");
  std::printf("triangle(N, e): u-powers 0..N-1, y-powers k <= N + 1 - i + e (e = 0 is polyslerp_terms(N));\n"
              "tensor(N): k <= N + 1 for every u-power.\n");
  for (int n = 1; n <= 5; ++n) {
    for (int variant = 0; variant < 4; ++variant) {
      std::vector<fit::Term> terms;
      const int extra = variant == 0 ? -1 : variant == 1 ? 0 : 1;
      for (int i = 0; i <= n - 1; ++i)
        for (int k = 0; k <= n + 1 - (variant == 3 ? 0 : i) + (variant == 3 ? 0 : extra); ++k) terms.push_back({i, k});
      if (variant == 0 && n == 1) continue;
      const fit::FitResult r = fit::fit_minimax(fit::Model::polyslerp_custom(terms), fit::Range::full, {}, fs);
      std::printf("  N=%d %-14s terms %2zu  max %.5Le  lower %.5Le  %.1fs%s\n", n,
                  variant == 3 ? "tensor" : (std::string("triangle e=") + std::to_string(extra)).c_str(), terms.size(),
                  r.refined_max, r.minimax_lower, r.seconds, r.converged ? "" : " (not converged)");
      std::fflush(stdout);
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string write_path, json_path;
  int max_degree = 5;
  bool published = true, explore = false;
  std::string command = "orientcheck-fit";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    command += " " + a;
    if (a == "--write" && i + 1 < argc) {
      write_path = argv[++i];
      command += " " + write_path;
    } else if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
      // The output's file name only: the command printed in a report regenerates it in place.
      command += " " + std::filesystem::path(json_path).filename().string();
    } else if (a == "--max-degree" && i + 1 < argc) {
      max_degree = std::atoi(argv[++i]);
      command += " " + std::to_string(max_degree);
    } else if (a == "--no-published") {
      published = false;
    } else if (a == "--explore-terms") {
      explore = true;
    } else {
      std::fprintf(stderr, "usage: orientcheck-fit [--write PATH] [--json PATH] [--max-degree N] [--no-published] [--explore-terms]\n");
      return 2;
    }
  }
  if (max_degree < 1 || max_degree > 8) {
    std::fprintf(stderr, "orientcheck-fit: --max-degree must be 1..8\n");
    return 2;
  }
  const fit::FitSettings fs;
  const fit::VerifySettings vs;
  std::printf("orientcheck-fit: %s\n\n", fit::describe(fs, vs).c_str());
  if (explore) explore_terms(fs);
  json published_json = json::array(), polyslerp_json = json::array();
  if (published) print_published(fs, vs, published_json);

  std::printf("== polyslerp (orientcheck's fit; t' = t + g y (2/3 + y R(u, y))) ==\n");
  std::printf("full-range fit (these coefficients go into the header), verified on full and le90; and the\n"
              "le90-fitted coefficients of the same degree on le90 (not in the header).\n");
  std::printf("  %-6s %-5s %-13s %-19s %-13s %-13s %-9s %-9s | %-13s %-6s\n", "degree", "terms", "full max",
              "at (deg, t)", "le90 max", "lower", "gap", "rel", "le90-fit max", "time");
  std::vector<fit::PolyslerpResult> kept;
  for (int n = 1; n <= max_degree; ++n) {
    const fit::PolyslerpResult r = fit::fit_polyslerp(n, fit::Range::full, fs, vs);
    const fit::FitResult r90 = fit::fit_minimax(fit::Model::polyslerp(n), fit::Range::le90, {}, fs);
    const fit::Verification v90 = fit::verify_max_error(r90.model, r90.coefficients, fit::Range::le90, vs);
    const L gap = r.full.max_error / r.fit.minimax_lower - 1;
    std::printf("  %-6d %-5zu %.6Le (%6.2f, %.4Lf) %.6Le %.6Le %.2Le %.2Le | %.6Le %5.1fs\n", n, r.fit.model.size(),
                r.full.max_error, deg(r.full.alpha), r.full.t, r.le90.max_error, r.fit.minimax_lower, gap,
                r.full.relative, v90.max_error, r.fit.seconds + r.full.seconds + r.le90.seconds + r90.seconds + v90.seconds);
    std::fflush(stdout);
    // 1 %: the fit's own resolution (grid + refinement) is ~0.3 % through degree 5; a larger gap
    // means the grid no longer resolves the error surface and the coefficients are not the
    // minimax of the form, so they are not published.
    if (!r.fit.converged || gap > 0.01L) {
      std::printf("  degree %d stops the series: %s\n", n,
                  r.fit.converged ? "verified maximum more than 1 % above the lower bound" : "fit not converged");
      break;
    }
    kept.push_back(r);
    polyslerp_json.push_back({{"degree", n},
                              {"terms", r.fit.model.size()},
                              {"full_max", static_cast<double>(r.full.max_error)},
                              {"full_at", at(r.full)},
                              {"le90_max", static_cast<double>(r.le90.max_error)},
                              {"lower", static_cast<double>(r.fit.minimax_lower)},
                              {"le90_fit_max", static_cast<double>(v90.max_error)},
                              {"coefficients", r.fit.coefficients}});
  }
  std::printf("  coefficients (full-range fit), R = sum c_ik u^i y^k in (i, k) order:\n");
  for (const fit::PolyslerpResult& r : kept) {
    std::printf("    degree %d:", r.degree);
    for (const std::string& c : r.fit.coefficients) std::printf(" %s", c.c_str());
    std::printf("\n");
  }
  if (!json_path.empty()) {
    const json doc = {{"schema", "orientcheck-fits/1"},
                      {"command", "build/bin/" + command},
                      {"settings", fit::describe(fs, vs)},
                      {"published", published_json},
                      {"polyslerp", polyslerp_json}};
    const std::string tmp = json_path + ".tmp";
    std::ofstream out(tmp);
    out << doc.dump(1) << "\n";
    out.close();
    std::error_code ec;
    if (!out || (std::filesystem::rename(tmp, json_path, ec), ec)) {
      std::fprintf(stderr, "orientcheck-fit: cannot write %s\n", json_path.c_str());
      return 1;
    }
  }
  if (!write_path.empty()) {
    if (kept.empty()) {
      std::fprintf(stderr, "orientcheck-fit: no degree passed, nothing written\n");
      return 1;
    }
    std::ofstream out(write_path);
    out << fit::polyslerp_header(kept, command, fs, vs);
    if (!out) {
      std::fprintf(stderr, "orientcheck-fit: cannot write %s\n", write_path.c_str());
      return 1;
    }
    std::printf("\nwrote %s (degrees 1..%d)\n", write_path.c_str(), kept.back().degree);
  }
  return 0;
}
