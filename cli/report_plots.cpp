// cli/report_plots.cpp — the study report's plots (report.hpp): for every plot a data file
// data/<id>.dat and a gnuplot script plots/<id>.gp which, run by `gnuplot plots/<id>.gp` from the
// report directory, writes plots/<id>.svg (900 x 560, or larger for the multi-panel plots) and
// plots/<id>.png (4/3 of that). Each script runs its body twice, once per terminal, so that it
// stands alone (no absolute paths, no include files).
//
// Where the numbers come from:
//   error_vs_angle*, heatmap_*, velocity_*: computed here, in exact arithmetic — each method's
//     long double twin with p = identity and q = the rotation by alpha about z
//     (accuracy::approximation_angle_error and velocity_ratio, study.hpp): a grid scan, not the
//     grid-refined maxima of the approximation study (those are in the tables);
//   histogram_*, drift_*, the error axis of pareto_*: the accuracy JSON (the rounding study's
//     sampled histograms and maxima: lower bounds; the drift study's curves);
//   the speed axis of pareto_*: the benchmark JSON's "_min" rows (accuracy/bench/README.md).
// Every data file is formatted with a fixed number of significant digits, and the methods, rows
// and curves are written in a fixed order, so the same inputs give byte-identical files.
#include "report.hpp"
#include "output_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "orientcheck/accuracy/methods.hpp"
#include "orientcheck/accuracy/stats.hpp"
#include "orientcheck/accuracy/study.hpp"
#include "orientcheck/methods/catalogue.hpp"

namespace orientcheck::cli {
namespace {

using json = nlohmann::ordered_json;
namespace acc = orientcheck::accuracy;

constexpr long double pi_ld = 3.141592653589793238462643383279502884L;
constexpr double pi_d = 3.141592653589793238462643383279502884;
constexpr double nan_d = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------------------------
// Formatting and files

/// A number in a data file or script: 6 significant digits, "NaN" for NaN or infinity (gnuplot
/// reads "NaN" as an undefined value: the point is skipped and a line through it is broken).
std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("NaN"); }

/// A number in a caption: 3 significant digits (an exponent below 1e-3: "2.68e-04", not "0.000268").
std::string num3(double v) {
  if (!std::isfinite(v)) return "NaN";
  return v != 0 && std::abs(v) < 1e-3 ? fmt::format("{:.2e}", v) : fmt::format("{:.3g}", v);
}

/// A power of ten in a caption: "1e-08", "0.01", "1", "10".
std::string decade(double v) { return v < 1e-3 ? fmt::format("{:.0e}", v) : fmt::format("{:g}", v); }

/// A count (a sample count read as a double) as an integer.
std::string count_str(double v) { return std::isfinite(v) ? fmt::format("{:.0f}", v) : std::string("NaN"); }

/// A gnuplot double-quoted string (backslash and double quote escaped).
std::string gp_str(std::string_view s) {
  std::string r = "\"";
  for (const char c : s) {
    if (c == '\\' || c == '"') r += '\\';
    r += c;
  }
  return r + "\"";
}


/// A number from the accuracy JSON: a JSON number, or a string ("NaN", "inf": a method that
/// produced NaN) or null, both NaN here.
double number(const json& j) {
  if (j.is_number()) return j.get<double>();
  return nan_d;
}

double member(const json& j, const char* key) { return j.is_object() && j.contains(key) ? number(j[key]) : nan_d; }

/// A Google Benchmark row's numeric field (nan if missing).
double bench_field(const json& row, const char* key) { return member(row, key); }

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string r;
  for (std::size_t i = 0; i < v.size(); ++i) r += (i > 0 ? sep : "") + v[i];
  return r;
}

// ---------------------------------------------------------------------------------------------
// The inputs, indexed

/// The accuracy JSON's results by (method, precision, study, range), and the methods in the
/// order of their first result.
struct AccuracyIndex {
  std::map<std::string, const json*> by_key;
  std::vector<std::string> methods;  // every method with a result, in the JSON's order
  static std::string key(const std::string& m, const std::string& p, const std::string& s, const std::string& r) {
    return m + "|" + p + "|" + s + "|" + r;
  }
  explicit AccuracyIndex(const json& accuracy) {
    std::set<std::string> seen;
    if (!accuracy.contains("results") || !accuracy["results"].is_array()) return;
    for (const json& r : accuracy["results"]) {
      if (!r.is_object()) continue;
      const auto str = [&](const char* k) { return r.contains(k) && r[k].is_string() ? r[k].get<std::string>() : std::string(); };
      const std::string m = str("method");
      by_key.emplace(key(m, str("precision"), str("study"), str("range")), &r);
      if (seen.insert(m).second) methods.push_back(m);
    }
  }
  const json* find(const std::string& m, const std::string& p, const std::string& s, const std::string& r) const {
    const auto it = by_key.find(key(m, p, s, r));
    return it == by_key.end() ? nullptr : it->second;
  }
  /// The rounding study's angle_error_max (range full), NaN if absent or "NaN".
  double rounding_max(const std::string& m, const std::string& p) const {
    const json* r = find(m, p, "rounding", "full");
    return r != nullptr ? member(*r, "angle_error_max") : nan_d;
  }
};

/// ns per interpolation by benchmark name ("nlerp/float"): the "_min" aggregate when there is one,
/// else the smallest plain row (the same thing for a run without aggregates), with the row's
/// repetition count and label.
struct BenchRow {
  double ns = nan_d;
  int repetitions = 1;
  std::string label;
  bool from_min = false;
};
std::map<std::string, BenchRow> bench_rows(const json& bench) {
  std::map<std::string, BenchRow> rows;
  if (!bench.contains("benchmarks") || !bench["benchmarks"].is_array()) return rows;
  for (const json& b : bench["benchmarks"]) {
    if (!b.is_object() || !b.contains("name") || !b["name"].is_string()) continue;
    const double ns = bench_field(b, "ns_per_interp");
    if (!std::isfinite(ns)) continue;
    const std::string run_type = b.contains("run_type") && b["run_type"].is_string() ? b["run_type"].get<std::string>() : "iteration";
    BenchRow row;
    row.ns = ns;
    row.label = b.contains("label") && b["label"].is_string() ? b["label"].get<std::string>() : "";
    if (b.contains("repetitions") && b["repetitions"].is_number_integer()) row.repetitions = b["repetitions"].get<int>();
    if (run_type == "aggregate") {
      if (!b.contains("aggregate_name") || b["aggregate_name"] != "min" || !b.contains("run_name") || !b["run_name"].is_string())
        continue;
      row.from_min = true;
      rows[b["run_name"].get<std::string>()] = row;
    } else {
      const std::string name = b.contains("run_name") && b["run_name"].is_string() ? b["run_name"].get<std::string>()
                                                                                    : b["name"].get<std::string>();
      auto it = rows.find(name);
      if (it == rows.end()) rows.emplace(name, row);
      else if (!it->second.from_min && ns < it->second.ns) it->second.ns = ns;
    }
  }
  return rows;
}

// ---------------------------------------------------------------------------------------------
// One style per method, the same in every plot, from the method catalogue (methods/): a hue per
// family (greens: Eberly 2011, blues: Eberly 2023 revised, magentas: Eberly restricted, purples:
// polyslerp, oranges: Kapoulkine), light to dark with the catalogue's degree; in the families
// without degrees a colour for the main member and one for its variant; variants dashed.

struct Style {
  std::string colour;
  int dash = 1;
};

struct Rgb {
  int r, g, b;
};
Rgb parse_rgb(std::string_view hex) {
  const auto h = [&](std::size_t i) {
    int v = 0;
    std::from_chars(hex.data() + i, hex.data() + i + 2, v, 16);
    return v;
  };
  return {h(1), h(3), h(5)};
}
std::string gradient(std::string_view light, std::string_view dark, double f) {
  const Rgb a = parse_rgb(light), b = parse_rgb(dark);
  const auto mixc = [f](int x, int y) { return static_cast<int>(std::lround(x + (y - x) * f)); };
  return fmt::format("#{:02x}{:02x}{:02x}", mixc(a.r, b.r), mixc(a.g, b.g), mixc(a.b, b.b));
}

/// A family's colours: a ramp light → dark over its degrees, or (ramp empty) the main member's
/// colour and dash and the variant's colour.
struct Palette {
  std::string_view light, dark;
  std::string_view main, variant;
  int main_dash = 1;
};
Palette palette(methods::Family f) {
  using F = methods::Family;
  switch (f) {
    case F::linear: return {"", "", "#b8860b", "#b8860b"};
    case F::exact_slerp: return {"", "", "#000000", "#737373"};
    case F::blow: return {"", "", "#e31a1c", "#a50f15"};
    case F::kapoulkine: return {"#fd8d3c", "#7f2704", "", ""};
    case F::polyslerp: return {"#9e9ac8", "#3f007d", "", ""};
    case F::eberly_2011: return {"#74c476", "#00441b", "", ""};
    case F::eberly_revised: return {"#6baed6", "#08306b", "", ""};
    case F::eberly_restricted: return {"#f768a1", "#49006a", "", ""};
    case F::defective: return {"", "", "#969696", "#969696", 4};
  }
  return {"", "", "#7f7f7f", "#7f7f7f"};
}

/// The smallest and largest degree among the catalogue's members of a family.
std::pair<int, int> degree_range(methods::Family f) {
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  for (const methods::MethodInfo& m : methods::catalogue())
    if (m.family == f) lo = std::min(lo, m.degree), hi = std::max(hi, m.degree);
  return {lo, hi};
}

Style style_of(const std::string& m) {
  if (const methods::MethodInfo* info = methods::find(m)) {
    const Palette pal = palette(info->family);
    if (pal.light.empty()) return {std::string(info->variant ? pal.variant : pal.main), info->variant ? 2 : pal.main_dash};
    const auto [lo, hi] = degree_range(info->family);
    const double f = hi > lo ? std::clamp(static_cast<double>(info->degree - lo) / (hi - lo), 0.0, 1.0) : 1.0;
    return {gradient(pal.light, pal.dark, f), info->variant ? 2 : 1};
  }
  // The libraries' methods drawn beside lib/'s in the comparison plots; the others grey.
  static const std::map<std::string, Style> libraries = {{"eigen.slerp", {"#17becf", 1}}, {"glm.slerp", {"#ff1493", 2}}};
  if (const auto it = libraries.find(m); it != libraries.end()) return it->second;
  return {"#7f7f7f", 1};
}

/// "lc rgb '#xxxxxx' dt n lw w" for a method.
std::string line_style(const std::string& m, double width = 2) {
  const Style s = style_of(m);
  return fmt::format("lc rgb {} dt {} lw {}", gp_str(s.colour), s.dash, width);
}

/// The style's colour as the integer gnuplot's "lc rgb variable" reads from a data column.
long colour_value(const std::string& m) { return std::strtol(style_of(m).colour.c_str() + 1, nullptr, 16); }

/// The catalogue's families, for the legend of plots that colour points by method: the title and
/// the method whose colour stands for the family (its main member in the middle of the degrees).
struct Family {
  methods::Family family;
  std::string title, member;
  bool contains(const std::string& m) const {
    const methods::MethodInfo* info = methods::find(m);
    return info != nullptr && info->family == family;
  }
};
const std::vector<Family>& families() {
  static const std::vector<Family> f = [] {
    std::vector<Family> v;
    for (const methods::FamilyInfo& fi : methods::families()) {
      const auto [lo, hi] = degree_range(fi.family);
      std::string member;
      for (const methods::MethodInfo& m : methods::catalogue())
        if (m.family == fi.family && !m.variant && m.degree == (lo + hi) / 2 && member.empty()) member = m.name;
      v.push_back({fi.family, std::string(fi.title), member});
    }
    return v;
  }();
  return f;
}

/// The key column of a method in error_vs_angle_all: 0 for the families without many members,
/// then one column for each of Eberly's three families.
int key_column(const std::string& m) {
  const methods::MethodInfo* info = methods::find(m);
  if (info == nullptr) return 0;
  switch (info->family) {
    case methods::Family::eberly_2011: return 1;
    case methods::Family::eberly_revised: return 2;
    case methods::Family::eberly_restricted: return 3;
    default: return 0;
  }
}

// ---------------------------------------------------------------------------------------------
// Scripts

struct Script {
  std::string id, title;
  std::vector<std::string> notes;  // comment lines at the top (what, from where, how to regenerate)
  std::string body;                // gnuplot commands, run once per terminal
  int width = 900, height = 560;   // the SVG's size; the PNG is 4/3 of it
};

std::string render(const Script& s) {
  std::string out = fmt::format("# plots/{}.gp — {}\n", s.id, s.title);
  for (const std::string& n : s.notes) out += "# " + n + "\n";
  out += fmt::format(
      "# Run from the report directory: gnuplot plots/{0}.gp  (writes plots/{0}.svg and plots/{0}.png)\n"
      "set encoding utf8\n"
      "do for [format in \"svg png\"] {{\n"
      "  reset\n"
      "  if (format eq \"svg\") {{\n"
      "    set terminal svg size {1},{2} font \"sans,12\" enhanced background rgb \"white\"\n"
      "  }} else {{\n"
      "    set terminal pngcairo size {3},{4} font \"sans,11\" enhanced background rgb \"white\"\n"
      "  }}\n"
      "  set output \"plots/{0}.\".format\n",
      s.id, s.width, s.height, (s.width * 4 + 1) / 3, (s.height * 4 + 1) / 3);
  std::size_t start = 0;
  while (start < s.body.size()) {
    std::size_t end = s.body.find('\n', start);
    if (end == std::string::npos) end = s.body.size();
    const std::string line = s.body.substr(start, end - start);
    out += line.empty() ? "\n" : "  " + line + "\n";
    start = end + 1;
  }
  out += "  unset output\n}\n";
  return out;
}

struct Writer {
  const ReportInputs& in;
  std::vector<Plot> plots;

  std::string data_path(const std::string& name) const { return in.out_dir + "/data/" + name; }

  void add(const Script& s, const std::string& section, const std::string& caption) {
    in.write(in.out_dir + "/plots/" + s.id + ".gp", render(s));
    plots.push_back({s.id, section, s.title, caption, in.report_command + " && (cd " + in.final_dir + " && gnuplot plots/" + s.id + ".gp)"});
  }
};

/// The regenerate notes of a script: the data's source command(s), then the report's.
std::vector<std::string> notes(const std::string& what, const std::vector<std::string>& sources, const ReportInputs& in) {
  std::vector<std::string> n{what};
  for (const std::string& s : sources) n.push_back("Data from: " + s);
  n.push_back("Data and script written by: " + in.report_command);
  return n;
}

// Common pieces of the scripts.
const char* const log_format_y = "set format y \"10^{%L}\"\n";
const char* const log_format_x = "set format x \"10^{%L}\"\n";
const char* const grid = "set grid xtics ytics mxtics mytics lc rgb \"#e0e0e0\" lw 1, lc rgb \"#f0f0f0\" lw 1\n";
const char* const angle_axis =
    "set xlabel \"rotation angle between the keys (°)\"\n"
    "set xrange [0:180]\n"
    "set xtics 0,30,180\n"
    "set mxtics 3\n";

// ---------------------------------------------------------------------------------------------
// The methods with an exact-arithmetic profile: lib/'s approximations (every registry method with
// a long double twin that is not an exact slerp; lerp included: its error after normalization is
// nlerp's, drawn anyway so that every method has its heatmap).

std::vector<const acc::Method*> approximations() {
  std::vector<const acc::Method*> r;
  for (const acc::Method& m : acc::methods())
    if (!m.library && m.in_long_double && !m.exact_slerp) r.push_back(&m);
  return r;
}

const acc::Method* find_method(const std::string& name) {
  for (const acc::Method& m : acc::methods())
    if (m.name == name && m.in_long_double) return &m;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// 1. error_vs_angle, error_vs_angle_all

constexpr int angle_steps = 180;  // alpha = 1°, 2°, ..., 180°
constexpr int angle_ts = 65;      // t = j / 64

/// max over t of the exact-arithmetic error, per alpha (NaN if the method gives NaN at some t).
std::vector<double> max_over_t(const acc::Method& m) {
  std::vector<double> r;
  r.reserve(angle_steps);
  for (int i = 1; i <= angle_steps; ++i) {
    const long double a = pi_ld * i / angle_steps;
    double w = 0;
    for (int j = 0; j < angle_ts; ++j) {
      const double e = acc::approximation_angle_error(m, a, static_cast<long double>(j) / (angle_ts - 1));
      if (std::isnan(e)) {
        w = nan_d;
        break;
      }
      w = std::max(w, e);
    }
    r.push_back(w);
  }
  return r;
}

void error_vs_angle(Writer& w, const AccuracyIndex& acc_index) {
  const ReportInputs& in = w.in;
  const std::vector<const acc::Method*> all = approximations();
  if (all.empty()) return;
  std::vector<std::vector<double>> profile;
  profile.reserve(all.size());
  for (const acc::Method* m : all) profile.push_back(max_over_t(*m));

  const double float_floor = acc_index.rounding_max("slerp", "float");
  const double double_floor = acc_index.rounding_max("slerp", "double");
  const auto floors_samples = [&] {
    const json* r = acc_index.find("slerp", "float", "rounding", "full");
    return r != nullptr ? member(*r, "samples") : nan_d;
  }();

  const auto write_table = [&](const std::string& file, const std::vector<std::size_t>& cols) {
    std::string d = "# max over t of the exact-arithmetic angle error (rad) against slerp, per rotation angle alpha between\n"
                    "# the keys: approximation_angle_error(m, alpha, t) (study.hpp: the method's long double twin, p = identity,\n"
                    "# q = rotation by alpha about z), t = j/64, j = 0..64. NaN: the method returned NaN for some t.\n# alpha_deg";
    for (const std::size_t c : cols) d += fmt::format(" {}", all[c]->name);
    d += "\n";
    for (int i = 0; i < angle_steps; ++i) {
      d += std::to_string(i + 1);
      for (const std::size_t c : cols) d += fmt::format(" {}", num(profile[c][static_cast<std::size_t>(i)]));
      d += "\n";
    }
    w.in.write(w.data_path(file), d);
  };

  // The 0.01°, 0.1° and 1° thresholds (grey dashed, labelled at the left) and the float and
  // double rounding floors (dark, labelled at the right), as lines across the graph with their
  // labels on an opaque box so that the curves crossing them do not hide the text.
  const auto reference_lines = [&] {
    std::string b = "set style textbox opaque noborder margins 1,1\n";
    for (const double deg : {0.01, 0.1, 1.0}) {
      const double rad = deg * pi_d / 180;
      b += fmt::format("set arrow from graph 0, first {0} to graph 1, first {0} nohead dt 2 lw 1 lc rgb \"#808080\" back\n", num(rad));
      b += fmt::format("set label {} at graph 0.008, first {} left offset 0,0.6 font \",9\" tc rgb \"#505050\" boxed front noenhanced\n",
                       gp_str(fmt::format("{}° = {} rad", deg, num3(rad))), num(rad));
    }
    const auto floor_line = [&](double v, int dash, const char* text) {
      if (!std::isfinite(v) || !(v > 0)) return;
      b += fmt::format("set arrow from graph 0, first {0} to graph 1, first {0} nohead dt {1} lw 2 lc rgb \"#303030\" back\n", num(v), dash);
      b += fmt::format("set label {} at graph 0.992, first {} right offset 0,0.65 font \",9\" tc rgb \"#303030\" boxed front noenhanced\n",
                       gp_str(fmt::format("{} ({} rad)", text, num3(v))), num(v));
    };
    floor_line(float_floor, 3, "float rounding floor (slerp, sampled)");
    floor_line(double_floor, 5, "double rounding floor (slerp, sampled)");
    return b;
  };

  const std::string sources_note = fmt::format("rounding floors from {}", in.accuracy_command);
  const std::string floor_text =
      std::isfinite(float_floor)
          ? fmt::format(" Dark dotted and dash-dotted: orient's slerp evaluated in float ({} rad) and double ({} rad), the rounding study's maxima "
                        "({} samples, range full: sampled, a lower bound) — the error exact slerp itself has in those precisions.",
                        num3(float_floor), num3(double_floor), count_str(floors_samples))
          : std::string();

  // The selection.
  {
    const std::vector<std::string> wanted = {"nlerp",         "blow_article",  "blow_code",          "kapoulkine_k0",
                                             "kapoulkine_k1", "kapoulkine_k2", "eberly_2",           "eberly_4",
                                             "eberly_8",      "eberly_restricted_4", "polyslerp_1", "polyslerp_2",
                                             "polyslerp_3",   "polyslerp_4",   "polyslerp_5"};
    std::vector<std::size_t> cols;
    for (const std::string& n : wanted)
      for (std::size_t c = 0; c < all.size(); ++c)
        if (all[c]->name == n) cols.push_back(c);
    write_table("error_vs_angle.dat", cols);
    const std::string refs = reference_lines();
    Script s;
    s.id = "error_vs_angle";
    s.title = "Approximation error against rotation angle";
    s.notes = notes("Max over t of each method's exact-arithmetic angle error against slerp, per rotation angle.",
                    {sources_note}, in);
    s.body = std::string(angle_axis) + "set ylabel \"max over t of the angle error (rad)\"\n" + "set logscale y\n" +
             "set yrange [1e-17:1]\n" + log_format_y + grid + "set key outside right top vertical Left reverse font \",10\" samplen 2.5 spacing 1.05\n" +
             "set title " + gp_str(s.title) + " noenhanced\n" + refs + "plot ";
    for (std::size_t k = 0; k < cols.size(); ++k)
      s.body += fmt::format("{}\"data/error_vs_angle.dat\" using 1:{} with lines {} title {} noenhanced", k > 0 ? ", \\\n     " : "",
                            k + 2, line_style(all[cols[k]]->name), gp_str(all[cols[k]]->name));
    s.body += "\n";
    w.add(s, "error_vs_angle",
          "The largest exact-arithmetic angle error of each approximation over t (65 values in [0, 1]) for rotations of "
          "1° to 180° between the keys, from its long double twin (`approximation_angle_error`: exact arithmetic, a grid "
          "scan; the grid-refined maxima are in the tables). Dashed: the 0.01°, 0.1° and 1° thresholds." +
              floor_text +
              " slide46_literal (the seed's slide 46 as transcribed, a defect with errors of order π rad) is left out, and so "
              "are Eberly's other degrees and variants: every method is in error_vs_angle_all. Values below 1e-17 rad (the long "
              "double evaluation reaches ~1e-19) are cut off. Floors from `" +
              in.accuracy_command + "`.");
  }

  // Everything.
  {
    // In the key, one column per family: the others (lerp, nlerp, Blow, Kapoulkine, polyslerp,
    // slide46_literal), then Eberly 2011, Eberly 2023 revised, Eberly restricted (key_column).
    const auto group = key_column;
    std::vector<std::size_t> cols;
    for (std::size_t c = 0; c < all.size(); ++c) cols.push_back(c);
    std::stable_sort(cols.begin(), cols.end(), [&](std::size_t a, std::size_t b) { return group(all[a]->name) < group(all[b]->name); });
    std::array<int, 4> group_size{};
    for (const acc::Method* m : all) ++group_size[static_cast<std::size_t>(group(m->name))];
    const int maxrows = std::max(8, *std::max_element(group_size.begin(), group_size.end()));
    write_table("error_vs_angle_all.dat", cols);
    const std::string refs = reference_lines();
    Script s;
    s.id = "error_vs_angle_all";
    s.title = "Approximation error against rotation angle: every method";
    s.width = 1000;
    s.height = 900;
    s.notes = notes("Max over t of every approximation's exact-arithmetic angle error against slerp, per rotation angle.",
                    {sources_note}, in);
    s.body = std::string(angle_axis) + "set ylabel \"max over t of the angle error (rad)\"\n" + "set logscale y\n" +
             "set yrange [1e-17:10]\n" + log_format_y + grid +
             // The key under the graph, in screen coordinates (gnuplot's own "below" layout lets the
             // key overlap the x label).
             "set lmargin at screen 0.08\nset rmargin at screen 0.97\nset tmargin at screen 0.95\nset bmargin at screen 0.27\n" +
             fmt::format("set key at screen 0.5,0.005 center bottom vertical Left reverse maxrows {} font \",9\" samplen 2 spacing 0.9\n",
                         maxrows) +
             "set title " + gp_str(s.title) + " noenhanced\n" + refs + "plot ";
    for (std::size_t k = 0; k < cols.size(); ++k) {
      s.body += fmt::format("{}\"data/error_vs_angle_all.dat\" using 1:{} with lines {} title {} noenhanced",
                            k > 0 ? ", \\\n     " : "", k + 2, line_style(all[cols[k]]->name, 1.2), gp_str(all[cols[k]]->name));
      // gnuplot balances the key's columns (rows = ceil(entries / columns)): blank entries pad
      // each family, the last one included, to a full column.
      const int g = group(all[cols[k]]->name);
      if (k + 1 == cols.size() || group(all[cols[k + 1]]->name) != g)
        for (int pad = group_size[static_cast<std::size_t>(g)] % maxrows; pad > 0 && pad < maxrows; ++pad)
          s.body += ", \\\n     keyentry title \" \"";
    }
    s.body += "\n";
    w.add(s, "error_vs_angle",
          fmt::format("Every approximation of lib/ ({} methods; the exact slerps are not drawn), as in error_vs_angle: the "
                      "largest exact-arithmetic angle error over t for rotations of 1° to 180°, from each method's long double "
                      "twin (exact arithmetic, a grid scan of 65 values of t). Colours by family, darker for higher degree: "
                      "Eberly 2011 green, Eberly 2023 revised blue, Eberly restricted magenta, polyslerp purple, Kapoulkine "
                      "orange (notebook coefficients dashed), Blow red.",
                      all.size()) +
              floor_text + " Floors from `" + in.accuracy_command + "`.");
  }
}

// ---------------------------------------------------------------------------------------------
// 2. heatmap_<method>

constexpr int heat_alphas = 90;  // alpha = 1°, 3°, ..., 179° (the centres of 2° cells covering [0, 180])
constexpr int heat_ts = 41;      // t = j / 40

/// alpha and t of the approximation study's reported maximum ("alpha = 0x..., t = 0x...").
std::optional<std::pair<double, double>> worst_point(const json* r) {
  if (r == nullptr || !r->contains("worst_input") || !(*r)["worst_input"].is_string()) return std::nullopt;
  const std::string s = (*r)["worst_input"].get<std::string>();
  const std::size_t a = s.find("alpha = "), t = s.find("t = ");
  if (a == std::string::npos || t == std::string::npos) return std::nullopt;
  const double alpha = std::strtod(s.c_str() + a + 8, nullptr), tv = std::strtod(s.c_str() + t + 4, nullptr);
  if (!std::isfinite(alpha) || !std::isfinite(tv)) return std::nullopt;
  return std::make_pair(alpha, tv);
}

void heatmaps(Writer& w, const AccuracyIndex& acc_index) {
  const ReportInputs& in = w.in;
  for (const acc::Method* m : approximations()) {
    const std::string id = "heatmap_" + m->name;
    std::string d = fmt::format(
        "# {}: exact-arithmetic angle error (rad) against slerp over (alpha, t): approximation_angle_error(m, alpha, t)\n"
        "# (study.hpp: the long double twin, p = identity, q = rotation by alpha about z); alpha = 1, 3, ..., 179 deg,\n"
        "# t = j/40. Block 0 (index 0): the grid, one scan per alpha; block 1: the approximation study's grid-refined\n"
        "# maximum (range full), if there is one.\n# alpha_deg t angle_error\n",
        m->name);
    double grid_max = 0;
    for (int i = 1; i <= heat_alphas; ++i) {
      const long double a = pi_ld * (2 * i - 1) / 180;
      for (int j = 0; j < heat_ts; ++j) {
        const long double t = static_cast<long double>(j) / (heat_ts - 1);
        const double e = acc::approximation_angle_error(*m, a, t);
        if (std::isfinite(e)) grid_max = std::max(grid_max, e);
        d += fmt::format("{} {} {}\n", 2 * i - 1, num(static_cast<double>(t)), num(e));
      }
      d += "\n";
    }
    const json* approx = acc_index.find(m->name, "exact", "approximation", "full");
    const auto worst = worst_point(approx);
    const double worst_value = approx != nullptr ? member(*approx, "angle_error_max") : nan_d;
    if (worst) d += fmt::format("\n\n{} {} {}\n", num(worst->first * 180 / pi_d), num(worst->second), num(worst_value));
    w.in.write(w.data_path(id + ".dat"), d);

    // Colour scale: 8 decades ending at the decade above the grid's maximum (values below are drawn
    // in the lowest colour).
    const double hi = grid_max > 0 ? std::pow(10.0, std::ceil(std::log10(grid_max))) : 1.0;
    const double lo = hi * 1e-8;
    Script s;
    s.id = id;
    s.title = m->name + ": exact-arithmetic angle error";
    s.notes = notes(fmt::format("The exact-arithmetic angle error of {} against slerp over (rotation angle, t).", m->name),
                    {}, in);
    s.body = "set xlabel \"rotation angle between the keys (°)\"\nset ylabel \"t\"\n"
             "set xrange [0:180]\nset yrange [-0.0125:1.0125]\nset xtics 0,30,180\nset ytics 0,0.1,1\n"
             "set logscale cb\n" +
             fmt::format("set cbrange [{}:{}]\n", num(lo), num(hi)) +
             "set format cb \"10^{%L}\"\nset cblabel \"angle error (rad)\"\n"
             "set palette defined (0 \"#440154\", 1 \"#3b528b\", 2 \"#21918c\", 3 \"#5ec962\", 4 \"#fde725\")\n"
             "set tics out\nunset key\n" +
             "set title " + gp_str(s.title) + " noenhanced\n" +
             fmt::format("lo = {}\n", num(lo)) + "plot \"data/" + id + ".dat\" index 0 using 1:2:($3 > lo ? $3 : lo) with image";
    if (worst)
      s.body += ", \\\n     \"\" index 1 using 1:2 with points pt 7 ps 2.2 lc rgb \"white\""
                ", \\\n     \"\" index 1 using 1:2 with points pt 2 ps 1.8 lw 2.5 lc rgb \"black\"";
    s.body += "\n";
    const std::string marker =
        worst ? fmt::format(" ×: the approximation study's grid-refined maximum, {} rad at {}°, t = {} (MPFR-refined; the tables "
                            "give its certified enclosure).",
                            num3(worst_value), num3(worst->first * 180 / pi_d), num3(worst->second))
              : std::string();
    const std::string lerp_note = m->name == "lerp" ? " lerp's error after normalization is nlerp's." : "";
    w.add(s, "heatmap",
          fmt::format("The exact-arithmetic angle error of {} against slerp on a 90 × 41 grid of rotation angles (1° to 179°) and "
                      "t (0 to 1), from its long double twin (`approximation_angle_error`: exact arithmetic, a grid scan). Log "
                      "colour scale over 8 decades, {} to {} rad; smaller errors in the darkest colour.",
                      m->name, decade(lo), decade(hi)) +
              marker + lerp_note +
              (worst ? " Maximum from `" + in.accuracy_command + "`." : std::string()));
  }
}

// ---------------------------------------------------------------------------------------------
// 3. histogram_float, histogram_double

void histograms(Writer& w, const AccuracyIndex& acc_index) {
  const ReportInputs& in = w.in;
  const std::vector<std::string> wanted = {"slerp",    "slerp_textbook", "nlerp",       "kapoulkine_k1",
                                           "eberly_8", "polyslerp_4",    "eigen.slerp", "glm.slerp"};
  constexpr int merge = 4;  // the JSON's 20 bins per decade, drawn as 5
  static_assert(acc::Histogram::per_decade % merge == 0);
  for (const std::string precision : {"float", "double"}) {
    const std::string id = "histogram_" + precision;
    std::string d = fmt::format(
        "# {}: the rounding study's angle-error histograms (accuracy JSON, state.angle.histogram, precision {}, range\n"
        "# full): sampled distributions. The JSON's bins (20 per decade, bin i >= 1 covering\n"
        "# [1e-40*10^((i-1)/20), 1e-40*10^(i/20))) merged by 4: 5 bins per decade, bin k covering\n"
        "# [1e-40*10^(k/5), 1e-40*10^((k+1)/5)). Bin 0 (error exactly 0) and the overflow bin are not drawn. One block\n"
        "# per method (gnuplot index k): the outline of the histogram as a step line, x = angle error (rad), y = fraction\n"
        "# of the samples in the bin; empty bins drop to y = floor.\n",
        id, precision);
    struct Series {
      std::string method;
      std::vector<std::pair<int, double>> bins;  // merged bin k (5 per decade from 1e-40), fraction
      double samples = 0, zero = 0, nan = 0;
    };
    std::vector<Series> series;
    double max_samples = 0;
    int lo_bin = std::numeric_limits<int>::max(), hi_bin = -1;
    for (const std::string& m : wanted) {
      const json* r = acc_index.find(m, precision, "rounding", "full");
      if (r == nullptr || !r->contains("state") || !(*r)["state"].contains("angle")) continue;
      const json& st = (*r)["state"]["angle"];
      if (!st.contains("histogram") || !st["histogram"].is_array()) continue;
      Series s;
      s.method = m;
      s.samples = member(*r, "samples");
      s.nan = member(st, "nan_count");
      if (!(s.samples > 0)) continue;
      std::map<int, double> merged;
      for (const json& b : st["histogram"]) {
        if (!b.is_array() || b.size() != 2 || !b[0].is_number_integer()) continue;
        const int bin = b[0].get<int>();
        const double count = number(b[1]);
        if (bin == 0) s.zero = count;
        else if (bin < acc::Histogram::bins - 1 && count > 0) merged[(bin - 1) / merge] += count / s.samples;
      }
      for (const auto& [k, f] : merged) {
        s.bins.emplace_back(k, f);
        lo_bin = std::min(lo_bin, k);
        hi_bin = std::max(hi_bin, k);
      }
      max_samples = std::max(max_samples, s.samples);
      series.push_back(std::move(s));
    }
    if (series.empty() || hi_bin < 0) continue;
    const auto edge = [](int k) {  // lower edge of merged bin k
      return std::pow(10.0, acc::Histogram::lowest_decade + static_cast<double>(k * merge) / acc::Histogram::per_decade);
    };
    const double floor = 0.3 / max_samples;
    for (std::size_t k = 0; k < series.size(); ++k) {
      const Series& s = series[k];
      d += fmt::format("{}# {}: {} samples, {} with error 0, {} NaN\n# angle_error_rad fraction\n", k > 0 ? "\n\n" : "", s.method,
                       count_str(s.samples), count_str(s.zero), count_str(std::isfinite(s.nan) ? s.nan : 0));
      for (std::size_t i = 0; i < s.bins.size(); ++i) {
        const auto [bin, f] = s.bins[i];
        if (i == 0 || s.bins[i - 1].first != bin - 1) d += fmt::format("{} {}\n", num(edge(bin)), num(floor));
        d += fmt::format("{} {}\n{} {}\n", num(edge(bin)), num(f), num(edge(bin + 1)), num(f));
        if (i + 1 == s.bins.size() || s.bins[i + 1].first != bin + 1) d += fmt::format("{} {}\n", num(edge(bin + 1)), num(floor));
      }
    }
    w.in.write(w.data_path(id + ".dat"), d);

    Script s;
    s.id = id;
    s.title = "Rounding error distribution, " + precision;
    s.notes = notes(fmt::format("Angle-error histograms of the rounding study in {} (sampled).", precision), {in.accuracy_command}, in);
    const double xlo = std::pow(10.0, std::floor(std::log10(edge(lo_bin)) - 0.5));
    const double xhi = std::pow(10.0, std::ceil(std::log10(edge(hi_bin + 1)) + 0.3));
    s.body = "set xlabel \"angle error against exact slerp (rad)\"\nset ylabel \"fraction of the samples per 1/5 decade\"\n"
             "set logscale xy\n" +
             fmt::format("set xrange [{}:{}]\nset yrange [{}:1]\n", num(xlo), num(xhi), num(floor)) + log_format_x +
             log_format_y + grid + "set key outside right top Left reverse font \",10\" samplen 2.5\n" + "set title " + gp_str(s.title) +
             " noenhanced\nplot ";
    for (std::size_t k = 0; k < series.size(); ++k)
      s.body += fmt::format("{}\"data/{}.dat\" index {} using 1:2 with lines {} title {} noenhanced", k > 0 ? ", \\\n     " : "", id, k,
                            line_style(series[k].method), gp_str(series[k].method));
    s.body += "\n";
    std::vector<std::string> zeros;
    for (const Series& x : series)
      if (x.zero > 0) zeros.push_back(fmt::format("{} {}%", x.method, num3(100 * x.zero / x.samples)));
    std::vector<std::string> names;
    for (const Series& x : series) names.push_back(x.method);
    const bool same_count =
        std::all_of(series.begin(), series.end(), [&](const Series& x) { return x.samples == series.front().samples; });
    w.add(s, "histogram",
          fmt::format("Sampled distributions of the angle error against exact slerp in {} (the rounding study, range full: "
                      "{} random pairs per method, uniform on SO(3) plus strata near 0°, near 180° and near 4D antipodes; the "
                      "maxima are lower bounds): the fraction of the samples in each bin of 1/5 decade (the JSON's 1/20-decade bins merged by 4), for {}.",
                      precision, same_count ? count_str(series.front().samples) : std::string("up to ") + count_str(max_samples),
                      join(names, ", ")) +
              (zeros.empty() ? std::string() : " Samples with error exactly 0 are not drawn (" + join(zeros, ", ") + ").") +
              " Data from `" + in.accuracy_command + "`.");
  }
}

// ---------------------------------------------------------------------------------------------
// 4. pareto_float, pareto_double

// Labels that do not overlap: a greedy placement in the SVG's pixel coordinates (the script fixes
// the plot area's margins, so the mapping from data to pixels is known here). Each label tries
// positions around its point — right, left, above, below, then further out — and takes the
// first that overlaps no point, no label placed before it, no reserved box (the key) and stays
// inside the plot area; a label that finds no place is dropped unless it is required, in which
// case it takes the position with the least overlap.
struct Box {
  double x0, y0, x1, y1;
  double overlap(const Box& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0;
  }
};

struct LogFrame {
  double width, height;               // canvas (SVG pixels)
  double left, right, bottom, top;    // plot area, screen fractions (the script's margins)
  double xmin, xmax, ymin, ymax;      // log axes
  double px(double x) const { return width * (left + (right - left) * std::log(x / xmin) / std::log(xmax / xmin)); }
  double py(double y) const { return height * (bottom + (top - bottom) * std::log(y / ymin) / std::log(ymax / ymin)); }
  double x_of(double p) const { return xmin * std::exp((p / width - left) / (right - left) * std::log(xmax / xmin)); }
  double y_of(double p) const { return ymin * std::exp((p / height - bottom) / (top - bottom) * std::log(ymax / ymin)); }
  std::string margins() const {
    return fmt::format("set lmargin at screen {}\nset rmargin at screen {}\nset bmargin at screen {}\nset tmargin at screen {}\n",
                       left, right, bottom, top);
  }
};

struct LabelPlacer {
  LogFrame frame;
  double char_width = 4.9, text_height = 10;  // sans at 8 pt in the SVG: ~0.6 em per character
  std::vector<Box> obstacles;
  std::string commands;
  int next = 1;

  void add_point(double x, double y) {
    const double px = frame.px(x), py = frame.py(y);
    obstacles.push_back({px - 4, py - 4, px + 4, py + 4});
  }
  void place(const std::string& text, double x, double y, const std::string& colour, bool required) {
    const double px = frame.px(x), py = frame.py(y);
    const double w = char_width * static_cast<double>(text.size()), h = text_height;
    const Box area{frame.width * frame.left, frame.height * frame.bottom, frame.width * frame.right, frame.height * frame.top};
    struct Candidate {
      double dx, dy;
      const char* align;  // gnuplot's: the anchor is the text's left end, right end or centre
    };
    static const Candidate candidates[] = {
        {6, 0, "left"},    {6, 8, "left"},     {6, -8, "left"},     {-6, 0, "right"},   {-6, 8, "right"},    {-6, -8, "right"},
        {0, 11, "center"}, {0, -11, "center"}, {6, 17, "left"},     {6, -17, "left"},   {-6, 17, "right"},   {-6, -17, "right"},
        {0, 22, "center"}, {0, -22, "center"}, {14, 26, "left"},    {14, -26, "left"},  {-14, 26, "right"},  {-14, -26, "right"},
    };
    double best_overlap = std::numeric_limits<double>::infinity();
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates) {
      const double ax = px + c.dx, ay = py + c.dy;
      const double x0 = std::string_view(c.align) == "left" ? ax : std::string_view(c.align) == "right" ? ax - w : ax - w / 2;
      const Box b{x0, ay - h / 2, x0 + w, ay + h / 2};
      double o = 0;
      if (b.x0 < area.x0 || b.x1 > area.x1 || b.y0 < area.y0 || b.y1 > area.y1) o += 1e6;
      for (const Box& ob : obstacles) {
        // Its own point does not count (the offsets keep the text clear of it).
        if (std::abs((ob.x0 + ob.x1) / 2 - px) < 1e-9 && std::abs((ob.y0 + ob.y1) / 2 - py) < 1e-9) continue;
        o += ob.overlap(b);
      }
      if (o < best_overlap) {
        best_overlap = o;
        best = &c;
      }
      if (o == 0) break;
    }
    if (best == nullptr || (best_overlap > 0 && !required)) return;
    const double ax = px + best->dx, ay = py + best->dy;
    const double x0 = std::string_view(best->align) == "left" ? ax : std::string_view(best->align) == "right" ? ax - w : ax - w / 2;
    obstacles.push_back({x0, ay - h / 2, x0 + w, ay + h / 2});
    commands += fmt::format("set label {} {} at {},{} {} font \",8\" tc rgb {} noenhanced front\n", next++, gp_str(text),
                            num(frame.x_of(ax)), num(frame.y_of(ay)), best->align, gp_str(colour));
  }
};

void paretos(Writer& w, const AccuracyIndex& acc_index) {
  const ReportInputs& in = w.in;
  const std::map<std::string, BenchRow> bench = bench_rows(in.bench);
  const std::set<std::string> well_known = {"lerp",          "nlerp",    "slerp",       "slerp_textbook", "blow_article",
                                            "kapoulkine_k1", "eberly_8", "polyslerp_4", "eigen.slerp",    "glm.slerp"};
  for (const std::string precision : {"float", "double"}) {
    const std::string id = "pareto_" + precision;
    struct Point {
      std::string method;
      double ns, err;
      bool library;
      bool front = false;
    };
    std::vector<Point> points;
    std::vector<std::string> no_bench, nan_max;
    int repetitions = 0;
    bool all_min = true;
    for (const std::string& m : acc_index.methods) {
      const json* r = acc_index.find(m, precision, "rounding", "full");
      if (r == nullptr) continue;
      const double err = member(*r, "angle_error_max");
      if (!(err > 0) || !std::isfinite(err)) {
        nan_max.push_back(m);
        continue;
      }
      const auto b = bench.find(m + "/" + precision);
      if (b == bench.end()) {
        no_bench.push_back(m);
        continue;
      }
      repetitions = std::max(repetitions, b->second.repetitions);
      all_min = all_min && b->second.from_min;
      points.push_back({m, b->second.ns, err, m.find('.') != std::string::npos});
    }
    if (points.empty()) continue;
    // Sorted by (ns, error, name), the front is every point more accurate than all before it.
    std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
      return std::tie(a.ns, a.err, a.method) < std::tie(b.ns, b.err, b.method);
    });
    double best = std::numeric_limits<double>::infinity();
    std::vector<const Point*> front;
    for (Point& p : points)
      if (p.err < best) {
        best = p.err;
        p.front = true;
        front.push_back(&p);
      }
    std::string d = fmt::format(
        "# {}: speed against accuracy in {}. ns = the benchmark's ns per interpolation ({} rows), max_angle_error = the\n"
        "# rounding study's angle_error_max (range full, sampled: a lower bound; approximation and rounding error together).\n"
        "# index 0: lib/'s methods (colour: the method's, as 0xRRGGBB in decimal); index 1: the libraries' (per-call\n"
        "# rows); index 2: the Pareto front (no other method is both faster and more accurate).\n",
        id, precision, all_min ? "\"_min\" aggregate" : "plain");
    for (const bool lib : {false, true}) {
      d += lib ? "\n\n# libraries\n" : "# lib/\n";
      d += "# ns_per_interp max_angle_error colour method pareto_optimal\n";
      for (const Point& p : points)
        if (p.library == lib)
          d += fmt::format("{} {} {} {} {}\n", num(p.ns), num(p.err), colour_value(p.method), p.method, p.front ? 1 : 0);
    }
    d += "\n\n# Pareto front\n# ns_per_interp max_angle_error method\n";
    for (const Point* p : front) d += fmt::format("{} {} {}\n", num(p->ns), num(p->err), p->method);
    w.in.write(w.data_path(id + ".dat"), d);

    double ns_min = points.front().ns, ns_max = points.front().ns, e_min = points.front().err, e_max = points.front().err;
    for (const Point& p : points) {
      ns_min = std::min(ns_min, p.ns);
      ns_max = std::max(ns_max, p.ns);
      e_min = std::min(e_min, p.err);
      e_max = std::max(e_max, p.err);
    }
    LogFrame frame{900, 560, 0.095, 0.975, 0.105, 0.925, ns_min / 1.25, ns_max * 1.7,
                   std::pow(10.0, std::floor(std::log10(e_min) - 0.3)), std::pow(10.0, std::ceil(std::log10(e_max) + 0.3))};
    LabelPlacer labels{frame, 4.9, 10, {}, {}, 1};
    for (const Point& p : points) labels.add_point(p.ns, p.err);

    // The key (bottom left: the fast methods are the inaccurate ones), one entry per family present.
    std::vector<const Family*> present;
    for (const Family& f : families())
      if (std::any_of(points.begin(), points.end(), [&](const Point& p) { return !p.library && f.contains(p.method); }))
        present.push_back(&f);
    const bool any_library = std::any_of(points.begin(), points.end(), [](const Point& p) { return p.library; });
    const std::size_t key_rows = present.size() + 1 + (any_library ? 1 : 0);
    labels.obstacles.push_back({frame.width * frame.left, frame.height * frame.bottom, frame.width * frame.left + 215,
                                frame.height * frame.bottom + 14.5 * static_cast<double>(key_rows) + 10});
    // Labels: the front first, then the well-known methods, then the libraries (dropped if no room).
    for (const Point* p : front) labels.place(p->method, p->ns, p->err, p->library ? "#505050" : "#000000", true);
    for (const Point& p : points)
      if (!p.front && well_known.count(p.method) > 0) labels.place(p.method, p.ns, p.err, p.library ? "#505050" : "#000000", true);
    for (const Point& p : points)
      if (!p.front && well_known.count(p.method) == 0 && p.library) labels.place(p.method, p.ns, p.err, "#505050", false);

    Script s;
    s.id = id;
    s.title = "Speed against accuracy, " + precision;
    s.notes = notes(fmt::format("Speed (benchmark) against the sampled maximum angle error (rounding study) in {}.", precision),
                    {in.bench_command, in.accuracy_command}, in);
    s.body = frame.margins() +
             "set xlabel \"time per interpolation (ns, fastest repetition)\"\n"
             "set ylabel \"max angle error against exact slerp (rad, sampled)\"\n"
             "set logscale xy\n" +
             fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", num(frame.xmin), num(frame.xmax), num(frame.ymin), num(frame.ymax)) +
             "set xtics (1, 2, 3, 5, 10, 20, 30, 50, 100, 200, 300, 500, 1000)\n" + log_format_y + grid +
             "set key bottom left Left reverse font \",9\" samplen 1.5 spacing 0.95 box opaque\n" + "set title " + gp_str(s.title) +
             " noenhanced\n" + labels.commands;
    s.body += "plot \"data/" + id + ".dat\" index 2 using 1:2 with steps lw 1.5 dt 2 lc rgb \"#d62728\" title \"Pareto front\"";
    s.body += ", \\\n     \"\" index 0 using 1:2:3 with points pt 7 ps 0.9 lc rgb variable notitle";
    if (any_library)
      s.body += ", \\\n     \"\" index 1 using 1:2 with points pt 6 ps 1.1 lw 1.5 lc rgb \"#606060\" title \"libraries (per-call rows)\"";
    for (const Family* f : present)
      s.body += fmt::format(", \\\n     keyentry with points pt 7 ps 0.9 lc rgb {} title {} noenhanced", gp_str(style_of(f->member).colour),
                            gp_str(f->title));
    s.body += "\n";

    // The per-call overhead of the library rows, from the same run.
    const auto nlerp = bench.find("nlerp/" + precision), nlerp_call = bench.find("nlerp [per-call]/" + precision);
    const std::string overhead =
        nlerp != bench.end() && nlerp_call != bench.end()
            ? fmt::format("about {} ns (\"nlerp [per-call]\" {} ns minus \"nlerp\" {} ns in the same run)",
                          num3(nlerp_call->second.ns - nlerp->second.ns), num3(nlerp_call->second.ns), num3(nlerp->second.ns))
            : std::string("not measured in this run (no \"nlerp [per-call]\" row)");
    std::vector<std::string> front_names;
    for (const Point* p : front) front_names.push_back(p->method);
    std::string caption = fmt::format(
        "Speed against accuracy in {}: x is the benchmark's time per interpolation ({}, batch of 4096 pairs), y the "
        "rounding study's largest angle error against exact slerp (range full, sampled: a lower bound, approximation and "
        "rounding error together). The dashed staircase is the Pareto front ({}); labelled: the front, a few well-known "
        "methods and the libraries where there is room. The library rows (open circles) call the interpolator once per "
        "element through a std::function and include the adapter's conversions: a per-call overhead of {} that orient's "
        "batch rows do not pay.",
        precision,
        all_min ? fmt::format("fastest of {} interleaved repetitions, the \"_min\" rows", repetitions) : std::string("one run"),
        join(front_names, ", "), overhead);
    if (!no_bench.empty()) caption += " No benchmark row, left out: " + join(no_bench, ", ") + ".";
    if (!nan_max.empty()) caption += " Maximum NaN (the method returned NaN), left out: " + join(nan_max, ", ") + ".";
    caption += " Data from `" + in.bench_command + "` and `" + in.accuracy_command + "`.";
    w.add(s, "pareto", caption);
  }
}

// ---------------------------------------------------------------------------------------------
// 5. drift_float, drift_double

void drifts(Writer& w) {
  const ReportInputs& in = w.in;
  if (!in.accuracy.contains("drift") || !in.accuracy["drift"].is_array() || in.accuracy["drift"].empty()) return;
  const auto str = [](const json& j, const char* k) { return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string(); };
  for (const std::string precision : {"float", "double"}) {
    const std::string id = "drift_" + precision;
    struct Curve {
      const json* j;
      std::string representation, steps, title;
      int every;
    };
    std::vector<Curve> curves;
    std::vector<std::string> sequences;  // the step sequences, in order of first appearance
    for (const json& c : in.accuracy["drift"]) {
      if (!c.is_object() || str(c, "precision") != precision || !c.contains("points") || !c["points"].is_array()) continue;
      Curve cu{&c, str(c, "representation"), str(c, "steps"), "", 0};
      cu.every = c.contains("renormalize_every") && c["renormalize_every"].is_number_integer() ? c["renormalize_every"].get<int>() : 0;
      cu.title = cu.representation + ", " +
                 (cu.every == 0 ? std::string("never") : cu.every == 1 ? std::string("every step") : fmt::format("every {} steps", cu.every));
      if (std::find(sequences.begin(), sequences.end(), cu.steps) == sequences.end()) sequences.push_back(cu.steps);
      curves.push_back(cu);
    }
    if (curves.empty()) continue;
    if (sequences.size() > 2) sequences.resize(2);  // two columns of panels (the study has two sequences)
    std::string d = fmt::format(
        "# {}: the drift study (accuracy JSON \"drift\", precision {}): N-fold composition, quaternion versus matrix,\n"
        "# renormalized never or every 1, 10, 100 steps. One block per curve (gnuplot index k). determinant_error: NaN for\n"
        "# quaternions (not measured).\n",
        id, precision);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      d += fmt::format("{}# {}\n# steps norm_or_orthogonality_error determinant_error angle_error\n", k > 0 ? "\n\n" : "",
                       str(*curves[k].j, "label"));
      for (const json& p : (*curves[k].j)["points"])
        d += fmt::format("{} {} {} {}\n", num(member(p, "steps")), num(member(p, "norm_or_orthogonality_error")),
                         num(member(p, "determinant_error")), num(member(p, "angle_error")));
    }
    w.in.write(w.data_path(id + ".dat"), d);

    // Each panel's y range: from a decade below its 10th percentile of the positive values (angle
    // errors of 1e-40 after one step, exact up to the reference's precision, must not stretch the
    // axis over 20 decades: they run off the bottom) to the decade above its largest.
    const auto panel_range = [&](const std::string& seq, const char* field) {
      std::vector<double> v;
      for (const Curve& c : curves)
        if (c.steps == seq)
          for (const json& p : (*c.j)["points"]) {
            const double x = member(p, field);
            if (std::isfinite(x) && x > 0) v.push_back(x);
          }
      if (v.empty()) return std::string("set autoscale y\n");
      std::sort(v.begin(), v.end());
      const double lo = v[v.size() / 10];
      return fmt::format("set yrange [{}:{}]\n", num(std::pow(10.0, std::floor(std::log10(lo)) - 1)),
                         num(std::pow(10.0, std::ceil(std::log10(v.back())))));
    };
    const auto curve_style = [](const Curve& c) {
      const std::string colour = c.representation == "matrix" ? "#d62728" : "#1f4e9a";
      const int dash = c.every == 0 ? 1 : c.every == 1 ? 2 : c.every == 10 ? 4 : 5;
      const int point = c.every == 0 ? 7 : c.every == 1 ? 5 : c.every == 10 ? 9 : 13;
      return fmt::format("with linespoints lc rgb {} dt {} lw {} pt {} ps 0.55", gp_str(colour), dash, c.every == 0 ? 2.2 : 1.4, point);
    };
    Script s;
    s.id = id;
    s.title = "Drift under repeated composition, " + precision;
    s.width = 900;
    s.height = 700;
    s.notes = notes(fmt::format("The drift study in {}: angle error and norm / orthogonality error after N steps.", precision),
                    {in.accuracy_command}, in);
    const std::size_t ncols = sequences.size();
    s.body = fmt::format("set multiplot layout 2,{} title {} noenhanced margins 0.09,{},0.085,0.9 spacing 0.085,0.1\n", ncols,
                         gp_str(s.title), ncols == 2 ? "0.77" : "0.6") +
             "set logscale xy\n" + log_format_x + log_format_y + "set grid xtics ytics lc rgb \"#e0e0e0\" lw 1\nset mxtics 10\n";
    for (int row = 0; row < 2; ++row)
      for (std::size_t col = 0; col < ncols; ++col) {
        const std::string& seq = sequences[col];
        s.body += fmt::format("set title {} font \",10\" noenhanced\n", gp_str(row == 0 ? seq : ""));
        s.body += row == 0 ? "set ylabel \"angle error (rad)\"\nset xlabel \"\"\n"
                           : "set ylabel \"norm or orthogonality error\"\nset xlabel \"steps N\"\n";
        s.body += panel_range(seq, row == 0 ? "angle_error" : "norm_or_orthogonality_error");
        if (row == 0 && col == 0)
          s.body += "set key at screen 0.99,0.5 right center Left reverse font \",10\" samplen 3.5 spacing 1.15 title \"renormalized\"\n";
        else s.body += "unset key\n";
        const int column = row == 0 ? 4 : 2;
        s.body += "plot ";
        bool first = true;
        for (std::size_t k = 0; k < curves.size(); ++k) {
          if (curves[k].steps != seq) continue;
          s.body += fmt::format("{}\"data/{}.dat\" index {} using 1:(${} > 0 ? ${} : 1/0) {} title {} noenhanced", first ? "" : ", \\\n     ",
                                id, k, column, column, curve_style(curves[k]), gp_str(curves[k].title));
          first = false;
        }
        s.body += "\n";
      }
    s.body += "unset multiplot\n";

    // The seed's "normalizing avoids f.p. drift", in numbers: the last point of the first sequence,
    // never renormalized against renormalized every step, for the norm and for the angle.
    std::vector<std::string> facts;
    double last_steps = nan_d;
    bool angle_not_better = false;
    for (const std::string rep : {"quaternion", "matrix"}) {
      const json* never = nullptr;
      const json* every = nullptr;
      for (const Curve& c : curves)
        if (c.steps == sequences.front() && c.representation == rep) {
          if (c.every == 0) never = c.j;
          if (c.every == 1) every = c.j;
        }
      if (never == nullptr || every == nullptr || (*never)["points"].empty() || (*every)["points"].empty()) continue;
      const json& pn = (*never)["points"].back();
      const json& pe = (*every)["points"].back();
      last_steps = member(pn, "steps");
      const double an = member(pn, "angle_error"), ae = member(pe, "angle_error");
      angle_not_better = angle_not_better || ae >= an;
      facts.push_back(fmt::format("{} {} error {} never renormalized against {} every step (angle error {} against {})", rep,
                                  rep == "matrix" ? "orthogonality" : "norm", num3(member(pn, "norm_or_orthogonality_error")),
                                  num3(member(pe, "norm_or_orthogonality_error")), num3(an), num3(ae)));
    }
    std::string numbers;
    if (!facts.empty()) {
      numbers = fmt::format(" After {} steps of the {}: {}.", count_str(last_steps), sequences.front(), join(facts, "; "));
      if (angle_not_better)
        numbers += " Renormalizing keeps the norm at 1 (the drift the seed means) but does not reduce the angle error here.";
    }
    w.add(s, "drift",
          fmt::format("The drift study in {}: a rotation by 0.01 rad composed N times — the same step (left) or steps about random "
                      "axes (right) — as a quaternion (blue) or a matrix (red), renormalized never (solid) or every 1, 10 or 100 "
                      "steps (normalization, Gram-Schmidt for matrices). Top: the angle error against the exact product (MPFR); "
                      "bottom: |‖q‖ − 1| for quaternions, max |MᵀM − I| for matrices. One sequence each, measured at log-spaced N "
                      "(not a sampled maximum).",
                      precision) +
              numbers + " Data from `" + in.accuracy_command + "`.");
  }
}

// ---------------------------------------------------------------------------------------------
// 6. velocity_90, velocity_170

void velocities(Writer& w) {
  const ReportInputs& in = w.in;
  const std::vector<std::string> wanted = {"lerp", "nlerp", "slerp", "blow_article", "kapoulkine_k1", "eberly_8", "polyslerp_4"};
  std::vector<const acc::Method*> methods;
  for (const std::string& n : wanted)
    if (const acc::Method* m = find_method(n)) methods.push_back(m);
  if (methods.empty()) return;
  constexpr int steps = 200;  // t = i / 200
  for (const int degrees : {90, 170}) {
    const std::string id = fmt::format("velocity_{}", degrees);
    const long double alpha = pi_ld * degrees / 180;
    std::string d = fmt::format(
        "# {}: angular velocity over t relative to slerp's, at a rotation of {} degrees between the keys:\n"
        "# velocity_ratio(m, alpha, t) = (d phi / dt) / alpha (study.hpp: the long double twin, central difference\n"
        "# h = 2^-20, one-sided at t = 0 and 1); 1 = constant speed.\n# t",
        id, degrees);
    for (const acc::Method* m : methods) d += fmt::format(" {}", m->name);
    d += "\n";
    std::vector<double> lo(methods.size(), std::numeric_limits<double>::infinity()), hi(methods.size(), -std::numeric_limits<double>::infinity());
    for (int i = 0; i <= steps; ++i) {
      const long double t = static_cast<long double>(i) / steps;
      d += num(static_cast<double>(t));
      for (std::size_t k = 0; k < methods.size(); ++k) {
        const double v = acc::velocity_ratio(*methods[k], alpha, t);
        if (std::isfinite(v)) {
          lo[k] = std::min(lo[k], v);
          hi[k] = std::max(hi[k], v);
        }
        d += std::isfinite(v) ? fmt::format(" {:.12g}", v) : std::string(" NaN");  // 12 digits: the lower panel plots |v - 1|
      }
      d += "\n";
    }
    w.in.write(w.data_path(id + ".dat"), d);

    // The lower panel, |ratio - 1| on a log scale, for the methods that are not exact slerp (and
    // not lerp, whose curve is nlerp's): from 1e-3 of the smallest of their largest deviations.
    double smallest_dev = std::numeric_limits<double>::infinity(), largest_dev = 0;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const std::string& n = methods[k]->name;
      if (n == "lerp" || n == "slerp" || !std::isfinite(hi[k])) continue;
      const double dev = std::max(hi[k] - 1, 1 - lo[k]);
      if (dev > 0) {
        smallest_dev = std::min(smallest_dev, dev);
        largest_dev = std::max(largest_dev, dev);
      }
    }
    Script s;
    s.id = id;
    s.title = fmt::format("Angular velocity over t at {}°", degrees);
    s.width = 900;
    s.height = 700;
    s.notes = notes(fmt::format("Angular velocity relative to slerp over t at a rotation of {} degrees (exact arithmetic).", degrees),
                    {}, in);
    s.body = fmt::format("set multiplot title {} noenhanced\n", gp_str(s.title)) +
             "set lmargin at screen 0.1\nset rmargin at screen 0.8\n"
             "set xrange [0:1]\nset xtics 0,0.1,1\n" +
             std::string(grid) +
             "set tmargin at screen 0.92\nset bmargin at screen 0.44\nset format x \"\"\n"
             "set ylabel \"angular velocity / slerp's\"\n"
             "set key at screen 0.99,0.68 right center Left reverse font \",10\" samplen 3 spacing 1.1\nplot ";
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const std::string& n = methods[k]->name;
      const std::string title = n == "lerp" ? "lerp (= nlerp)" : n;
      s.body += fmt::format("{}\"data/{}.dat\" using 1:{} with lines {} title {} noenhanced", k > 0 ? ", \\\n     " : "", id, k + 2,
                            line_style(n, n == "lerp" ? 4 : 2), gp_str(title));
    }
    s.body += "\n";
    if (largest_dev > 0) {
      s.body += "set tmargin at screen 0.41\nset bmargin at screen 0.09\nset format x \"%g\"\nset xlabel \"t\"\n"
                "set ylabel \"|velocity ratio − 1|\"\nset logscale y\n" +
                fmt::format("set yrange [{}:{}]\n", num(std::pow(10.0, std::floor(std::log10(smallest_dev)) - 3)),
                            num(std::pow(10.0, std::ceil(std::log10(largest_dev))))) +
                log_format_y + "unset key\nplot ";
      bool first = true;
      for (std::size_t k = 0; k < methods.size(); ++k) {
        const std::string& n = methods[k]->name;
        if (n == "lerp" || n == "slerp") continue;
        s.body += fmt::format("{}\"data/{}.dat\" using 1:(abs(${} - 1) > 0 ? abs(${} - 1) : 1/0) with lines {} notitle", first ? "" : ", \\\n     ",
                              id, k + 2, k + 2, line_style(n, 1.6));
        first = false;
      }
      s.body += "\n";
    }
    s.body += "unset multiplot\n";
    std::string numbers;
    for (std::size_t k = 0; k < methods.size(); ++k)
      if (methods[k]->name == "nlerp" && std::isfinite(hi[k]))
        numbers = fmt::format(" nlerp (and lerp, the same direction) moves {}× as fast as slerp in the middle and {}× at the ends: "
                              "the seed's \"moves faster in the middle\".",
                              num3(hi[k]), num3(lo[k]));
    std::vector<std::string> spread;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const std::string& n = methods[k]->name;
      if (n == "lerp" || n == "nlerp" || n == "slerp" || !std::isfinite(hi[k])) continue;
      spread.push_back(fmt::format("{} {:.2e}", n, std::max(hi[k] - 1, 1 - lo[k])));
    }
    w.add(s, "velocity",
          fmt::format("The angular velocity of the interpolated rotation relative to slerp's (dφ/dt divided by the rotation angle, "
                      "1 = constant speed) over t for a rotation of {}° between the keys, in exact arithmetic (each method's long "
                      "double twin, `velocity_ratio`: 201 values of t, central difference); below, its distance from 1 on a log "
                      "scale.",
                      degrees) +
              numbers + (spread.empty() ? std::string() : " Largest deviation from constant speed: " + join(spread, ", ") + "."));
  }
}

}  // namespace

std::vector<Plot> write_plots(const ReportInputs& in) {
  Writer w{in, {}};
  const AccuracyIndex acc_index(in.accuracy);
  error_vs_angle(w, acc_index);
  heatmaps(w, acc_index);
  histograms(w, acc_index);
  paretos(w, acc_index);
  drifts(w);
  velocities(w);
  return std::move(w.plots);
}

}  // namespace orientcheck::cli
