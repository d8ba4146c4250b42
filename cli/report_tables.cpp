// cli/report_tables.cpp — the study report's text and tables: study.md (the report a person reads),
// study.tex (booktabs tables of the main results, for a paper) and tables/<table>.csv (every data
// table of study.md, full precision), made from the inputs the driver loaded (cli/report.cpp) and
// the plots cli/report_plots.cpp wrote.
//
// Every number comes from the inputs, or from the accuracy engine for the recommendation table
// (accuracy::largest_angle_within, exact arithmetic); no number is written by hand. Nothing
// depends on the clock or on the thread count: the same inputs give byte-identical files.
// Under every table: the commands that regenerate it and the CSV it is exported to.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <orientcheck/accuracy/methods.hpp>
#include <orientcheck/accuracy/study.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "report.hpp"
#include "output_files.hpp"

namespace orientcheck::cli {
namespace {
/// The conformance findings the study ranks: defects for ordinary and near-singular inputs
/// (schema orientcheck-conformance/3: "section" == "defect", with a rank), worst first.
nlohmann::ordered_json ranked_defects(const nlohmann::ordered_json& findings) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  if (!findings.is_array()) return out;
  for (const auto& f : findings)
    if (f.is_object() && f.value("section", std::string()) == "defect" && f.contains("rank") && !f["rank"].is_null())
      out.push_back(f);
  return out;
}
}  // namespace

namespace {

using json = nlohmann::ordered_json;
namespace acc = orientcheck::accuracy;
using opt = std::optional<double>;

constexpr double pi = 3.141592653589793238462643383279502884;
const std::string dash = "—";

// The recommendation table's thresholds (degrees) and its scan resolution (study.hpp:
// largest_angle_within; 1024 x 65 takes ~5 s for lib/'s 62 methods on one core).
constexpr std::array<double, 3> threshold_deg = {0.01, 0.1, 1.0};
constexpr int scan_alphas = 1024, scan_ts = 65;

// The heatmaps shown in the text (the others are linked).
const std::vector<std::string> featured_heatmaps = {"nlerp", "blow_article", "kapoulkine_k1", "eberly_8", "polyslerp_4"};

// ------------------------------------------------------------------------------------------
// Values from the JSON inputs (missing or null fields are std::nullopt; "NaN" strings are NaN).

const json& member(const json& obj, const std::string& key) {
  static const json null_json;
  if (!obj.is_object()) return null_json;
  const auto it = obj.find(key);
  return it == obj.end() ? null_json : *it;
}

opt as_number(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "NaN" || s == "nan" || s == "-nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf" || s == "Infinity" || s == "+inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf" || s == "-Infinity") return -std::numeric_limits<double>::infinity();
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (end != s.c_str() && *end == '\0') return d;
  }
  return std::nullopt;
}

opt number(const json& obj, const std::string& key) { return as_number(member(obj, key)); }

std::string text(const json& obj, const std::string& key, const std::string& otherwise = "") {
  const json& v = member(obj, key);
  if (v.is_null()) return otherwise;
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

bool finite(opt v) { return v && std::isfinite(*v); }

// ------------------------------------------------------------------------------------------
// Number formatting: 4 significant digits, scientific, short exponent (1.422e-1), everywhere in
// study.md; %.6g in the CSV; $1.422\times10^{-1}$ in study.tex.

std::string sci(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  if (v == 0) return "0";
  const std::string s = fmt::format("{:.3e}", v);
  const std::size_t e = s.find('e');
  return fmt::format("{}e{}", s.substr(0, e), std::atoi(s.c_str() + e + 1));
}
std::string sci(opt v) { return v ? sci(*v) : dash; }

std::string tex_sci(opt v) {
  if (!v) return "--";
  if (std::isnan(*v)) return "NaN";
  if (std::isinf(*v)) return *v > 0 ? "$\\infty$" : "$-\\infty$";
  if (*v == 0) return "$0$";
  const std::string s = fmt::format("{:.3e}", *v);
  const std::size_t e = s.find('e');
  const int exponent = std::atoi(s.c_str() + e + 1);
  if (exponent == 0) return fmt::format("${}$", s.substr(0, e));
  return fmt::format("${}\\times10^{{{}}}$", s.substr(0, e), exponent);
}

/// "$\le 7.352\times10^{-39}$": a math prefix inside the number's math.
std::string tex_prefixed(const std::string& prefix, opt v) {
  const std::string n = tex_sci(v);
  if (n.size() < 2 || n.front() != '$') return n;
  return "$" + prefix + " " + n.substr(1);
}

std::string csv_num(opt v) {
  if (!v) return "";
  if (std::isnan(*v)) return "nan";
  if (std::isinf(*v)) return *v > 0 ? "inf" : "-inf";
  return fmt::format("{:.6g}", *v);
}

/// 3 significant digits, trailing zeros kept: 1.99, 8.80, 62.8, 179.
std::string ns_text(opt ns) {
  if (!finite(ns)) return dash;
  const int decimals = *ns >= 100 ? 0 : *ns >= 10 ? 1 : 2;
  return fmt::format("{:.{}f}", *ns, decimals);
}
std::string ratio_text(opt r) { return finite(r) ? fmt::format("{:.2f}×", *r) : dash; }
std::string tex_ratio(opt r) { return finite(r) ? fmt::format("${:.2f}\\times$", *r) : "--"; }
double to_deg(double rad) { return rad * 180 / pi; }
bool whole_range(double rad) { return rad >= pi * (1 - 1e-12); }

/// A rotation in degrees: 0.00977, 4.58, 43.3, 179.96 (never rounded up to 180 unless it is).
std::string deg_text(double rad) {
  const double d = to_deg(rad);
  if (whole_range(rad)) return "180";
  if (d < 1) return fmt::format("{:.3g}", d);
  std::string v = fmt::format("{:.1f}", d);
  if (v == "180.0") v = fmt::format("{:.2f}", d);
  return v;
}

std::string tex_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '_':
        out += "\\_";
        break;
      case '&':
        out += "\\&";
        break;
      case '%':
        out += "\\%";
        break;
      case '#':
        out += "\\#";
        break;
      case '$':
        out += "\\$";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '\\':
        out += "\\textbackslash{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// ------------------------------------------------------------------------------------------
// Tables: rendered to markdown (with '|' escaped and the column count checked) and to CSV.

struct Table {
  std::string name;  // tables/<name>.csv
  std::vector<std::string> head;
  std::string align;                           // per column: 'l' or 'r'
  std::vector<std::vector<std::string>> rows;  // a row of one cell is a group label
  std::vector<std::string> csv_head;
  std::vector<std::vector<std::string>> csv_rows;
};

std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : one_line(s)) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

std::string render_md(const Table& t) {
  if (t.head.size() != t.align.size())
    throw std::logic_error(std::string("report table ") + t.name + ": header and alignment differ");
  std::string s = "|";
  for (const std::string& h : t.head) {
    s += ' ';
    s += md_cell(h);
    s += " |";
  }
  s += "\n|";
  for (const char a : t.align) s += a == 'r' ? "---:|" : "---|";
  s += "\n";
  for (const auto& row : t.rows) {
    if (row.size() == 1) {  // a group label spanning the table
      s += std::string("| **") + md_cell(row[0]) + "** |";
      for (std::size_t i = 1; i < t.head.size(); ++i) s += " |";
      s += "\n";
      continue;
    }
    if (row.size() != t.head.size())
      throw std::logic_error(
          fmt::format("report table {}: a row has {} cells, the header {}", t.name, row.size(), t.head.size()));
    s += "|";
    for (const std::string& c : row) {
      s += ' ';
      s += md_cell(c);
      s += " |";
    }
    s += "\n";
  }
  return s;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"')
      out += "\"\"";
    else
      out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::string render_csv(const Table& t) {
  std::string s;
  const auto line = [&s](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) s += std::string(i ? "," : "") + csv_field(cells[i]);
    s += "\n";
  };
  line(t.csv_head);
  for (const auto& row : t.csv_rows) {
    if (row.size() != t.csv_head.size())
      throw std::logic_error(
          fmt::format("report table {}: a CSV row has {} fields, the header {}", t.name, row.size(), t.csv_head.size()));
    line(row);
  }
  return s;
}

// A LaTeX booktabs table.
struct TexTable {
  std::string caption, label, columns;  // columns: e.g. "lrrr"
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;  // a row of one cell is a group label (\midrule + italic)
};

std::string render_tex(const TexTable& t) {
  std::string s = std::string("\\begin{table}[tbp]\n\\centering\n\\small\n\\begin{tabular}{") + t.columns + "}\n\\toprule\n";
  for (std::size_t i = 0; i < t.head.size(); ++i) s += std::string(i ? " & " : "") + t.head[i];
  s += " \\\\\n\\midrule\n";
  bool first = true;
  for (const auto& row : t.rows) {
    if (row.size() == 1) {
      if (!first) s += "\\midrule\n";
      s += fmt::format("\\multicolumn{{{}}}{{l}}{{\\emph{{{}}}}} \\\\\n", t.columns.size(), row[0]);
    } else {
      for (std::size_t i = 0; i < row.size(); ++i) s += std::string(i ? " & " : "") + row[i];
      s += " \\\\\n";
    }
    first = false;
  }
  s += std::string("\\bottomrule\n\\end{tabular}\n\\caption{") + t.caption + "}\n\\label{" + t.label + "}\n\\end{table}\n\n";
  return s;
}

// ------------------------------------------------------------------------------------------
// The inputs, indexed.

struct Accuracy {
  std::map<std::string, const json*> by_key;  // method|precision|study|range
  std::vector<std::string> methods;           // in the JSON's order (lib/'s, then the libraries')
  const json* find(const std::string& m, const std::string& prec, const std::string& study, const std::string& range) const {
    const auto it = by_key.find(m + "|" + prec + "|" + study + "|" + range);
    return it == by_key.end() ? nullptr : it->second;
  }
  const json* rounding(const std::string& m, const std::string& prec, const std::string& range = "full") const {
    return find(m, prec, "rounding", range);
  }
  const json* exact(const std::string& m, const std::string& range = "full") const {
    return find(m, "exact", "approximation", range);
  }
  const json* search(const std::string& m, const std::string& prec) const { return find(m, prec, "search", "full"); }
  bool has_precision(const std::string& m, const std::string& prec) const {
    return rounding(m, prec) || rounding(m, prec, "le90") || search(m, prec);
  }
};

bool is_library(const std::string& method) { return method.find('.') != std::string::npos; }

Accuracy index_accuracy(const json& a) {
  Accuracy x;
  std::set<std::string> seen;
  for (const json& r : member(a, "results")) {
    const std::string m = text(r, "method");
    x.by_key[m + "|" + text(r, "precision") + "|" + text(r, "study") + "|" + text(r, "range")] = &r;
    if (seen.insert(m).second) x.methods.push_back(m);
  }
  // lib/'s methods first, then the libraries' (each group in the JSON's order).
  std::stable_partition(x.methods.begin(), x.methods.end(), [](const std::string& m) { return !is_library(m); });
  return x;
}

struct Bench {
  std::map<std::string, double> ns;          // "<method>/<precision>" -> ns per interpolation (_min, else the fastest plain row)
  std::map<std::string, std::string> label;  // the row's label ("per-call", ...)
  std::vector<std::string> names;            // in the JSON's order
  int repetitions = 0;
  bool from_min = false;
  opt at(const std::string& method, const std::string& prec) const {
    const auto it = ns.find(method + "/" + prec);
    return it == ns.end() ? std::nullopt : opt(it->second);
  }
  opt ratio(const std::string& method, const std::string& prec, const std::string& base = "nlerp") const {
    const opt a = at(method, prec), b = at(base, prec);
    return finite(a) && finite(b) && *b > 0 ? opt(*a / *b) : std::nullopt;
  }
};

Bench index_bench(const json& b) {
  Bench x;
  std::map<std::string, double> mins, plain;
  std::set<std::string> seen;
  for (const json& r : member(b, "benchmarks")) {
    const opt ns = number(r, "ns_per_interp");
    if (!finite(ns)) continue;
    const std::string aggregate = text(r, "aggregate_name");
    const std::string run = text(r, "run_name", text(r, "name"));
    if (text(r, "run_type") == "aggregate") {
      if (const opt reps = number(r, "repetitions")) x.repetitions = std::max(x.repetitions, static_cast<int>(*reps));
      if (aggregate != "min") continue;
      mins[run] = *ns;
    } else {
      const std::string name = text(r, "name");
      const auto it = plain.find(name);
      plain[name] = it == plain.end() ? *ns : std::min(it->second, *ns);
      if (const opt reps = number(r, "repetitions")) x.repetitions = std::max(x.repetitions, static_cast<int>(*reps));
    }
    if (!member(r, "label").is_null()) x.label[run] = text(r, "label");
    if (seen.insert(run).second) x.names.push_back(run);
  }
  x.from_min = !mins.empty();
  x.ns = plain;
  for (const auto& [k, v] : mins) x.ns[k] = v;
  return x;
}

// The exact-arithmetic scan of the recommendation table, for every lib/ method with a long double twin.
struct Scan {
  std::string method;
  bool normalizes = true;
  std::array<double, 3> angle{};  // rad, per threshold
};

std::vector<Scan> scan_methods() {
  std::vector<const acc::Method*> ms;
  for (const acc::Method& m : acc::methods())
    if (!m.library && m.in_long_double) ms.push_back(&m);
  std::vector<Scan> out(ms.size());
  const auto work = [&](std::size_t first, std::size_t step) {
    for (std::size_t i = first; i < ms.size(); i += step) {
      out[i].method = ms[i]->name;
      out[i].normalizes = ms[i]->normalizes;
      for (std::size_t k = 0; k < threshold_deg.size(); ++k)
        out[i].angle[k] = acc::largest_angle_within(*ms[i], threshold_deg[k] * pi / 180, scan_alphas, scan_ts);
    }
  };
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 4);
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < threads; ++k) pool.emplace_back(work, k, threads);
  work(0, threads);
  for (std::thread& t : pool) t.join();
  return out;
}

struct Ctx {
  const ReportInputs& in;
  Accuracy acc;
  Bench bench;
  std::vector<Scan> scans;
  std::map<std::string, const acc::Method*> registry;
};

// ------------------------------------------------------------------------------------------
// Cells.

/// A maximum: "NaN (n results)" when the method produced NaN, "—" when missing.
std::string max_cell(const json* r, const std::string& key = "angle_error_max") {
  if (!r) return dash;
  const opt v = number(*r, key);
  if (!v) return dash;
  if (!std::isfinite(*v)) return fmt::format("NaN ({} results)", static_cast<long long>(number(*r, "nan_results").value_or(0)));
  return sci(*v);
}

opt max_value(const json* r, const std::string& key = "angle_error_max") { return r ? number(*r, key) : std::nullopt; }

/// The certificate of a maximum: "✓" when the MPFI enclosure agrees with the maximum to the 4
/// digits shown, else the enclosure itself; "—" when not certified.
std::string cert_cell(const json* r) {
  if (!r) return dash;
  const json& c = member(*r, "angle_error_max_certified");
  const opt lo = number(c, "lower"), hi = number(c, "upper"), v = number(*r, "angle_error_max");
  if (!lo || !hi) return dash;
  if (finite(v) && sci(*lo) == sci(*v) && sci(*hi) == sci(*v)) return "✓";
  return fmt::format("[{}, {}]", sci(*lo), sci(*hi));
}

/// The grid-refined exact-arithmetic maximum with its certificate: "1.422e-1 ✓"; for an exact
/// slerp, whose enclosure is [0, tiny], "≤ 7.352e-39 ✓".
std::string exact_cell(const json* r) {
  if (!r) return dash;
  const std::string v = max_cell(r);
  const std::string c = cert_cell(r);
  if (c == "✓") return v + " ✓";
  const json& cert = member(*r, "angle_error_max_certified");
  const opt lo = number(cert, "lower"), hi = number(cert, "upper");
  if (lo && hi && *lo == 0) return std::string("≤ ") + sci(*hi) + " ✓";
  return c == dash ? v : v + " " + c;
}

/// The same without the mark (the ≤ 90° column): "≤ x" for an enclosure [0, x].
std::string exact_value_cell(const json* r) {
  if (!r) return dash;
  const json& cert = member(*r, "angle_error_max_certified");
  const opt lo = number(cert, "lower"), hi = number(cert, "upper"), v = number(*r, "angle_error_max");
  if (lo && hi && *lo == 0 && finite(v) && *v < *hi) return "≤ " + sci(*hi);
  return max_cell(r);
}

std::string cert_csv(const json* r, const std::string& field) {
  return r ? csv_num(number(member(*r, "angle_error_max_certified"), field)) : "";
}

/// Where a grid-refined maximum is, from worst_input "alpha = <hex>, t = <hex>": (degrees, t).
std::optional<std::pair<double, double>> exact_point(const json* r) {
  if (!r) return std::nullopt;
  const std::string w = text(*r, "worst_input");
  const std::size_t a = w.find("alpha = "), t = w.find("t = ");
  if (a == std::string::npos || t == std::string::npos) return std::nullopt;
  const double alpha = std::strtod(w.c_str() + a + 8, nullptr), tt = std::strtod(w.c_str() + t + 4, nullptr);
  return std::make_pair(to_deg(alpha), tt);
}

/// The rounding floor of a method in a precision: the largest excess of a sampled (rounding, full
/// or le90) or searched maximum over the exact-arithmetic maximum of the same range. A sampled
/// estimate (a lower bound of the worst rounding); 0 when no sample exceeded the exact maximum
/// (the rounding is then hidden under the approximation error); NaN when the method gave NaN.
opt rounding_floor(const Accuracy& a, const std::string& m, const std::string& prec) {
  const opt ef = max_value(a.exact(m)), el = max_value(a.exact(m, "le90"));
  const std::array<std::pair<opt, opt>, 3> pairs = {std::make_pair(max_value(a.rounding(m, prec)), ef),
                                                    std::make_pair(max_value(a.rounding(m, prec, "le90")), el),
                                                    std::make_pair(max_value(a.search(m, prec)), ef)};
  opt excess;
  for (const auto& [v, e] : pairs) {
    if (!v) continue;
    if (!std::isfinite(*v)) return std::numeric_limits<double>::quiet_NaN();
    if (!finite(e)) continue;
    excess = std::max(excess.value_or(0.0), std::max(0.0, *v - *e));
  }
  return excess;
}

std::string floor_cell(opt f) {
  if (!f) return dash;
  if (std::isnan(*f)) return "NaN";
  return *f == 0 ? "hidden" : sci(*f);
}

/// The largest rotation (degrees) within threshold k in a precision, or "—" when that
/// precision's rounding floor already exceeds the threshold.
std::string within_cell(const Scan& s, std::size_t k, opt floor, bool tex = false) {
  const double thr = threshold_deg[k] * pi / 180;
  if (floor && (std::isnan(*floor) || *floor >= thr)) return tex ? "--" : dash;
  const double a = s.angle[k];
  if (std::isnan(a)) return tex ? "--" : dash;
  const std::string v = deg_text(a);
  if (tex) return std::string("$") + v + "^\\circ$";
  return whole_range(a) ? v + "° (all)" : v + "°";
}

std::string regenerate(const std::vector<std::string>& commands, const std::string& report, const std::string& csv) {
  std::string s = "*Regenerate:* ";
  for (const std::string& c : commands) s += std::string("`") + one_line(c) + "`, then ";
  s += std::string("`") + one_line(report) + "`.";
  if (!csv.empty()) s += std::string(" CSV: [tables/") + csv + ".csv](tables/" + csv + ".csv).";
  return s + "\n";
}

// ------------------------------------------------------------------------------------------
// The report.

/// A series of lib/ methods: the name without a trailing "_<n>" (eberly_revised_7 -> eberly_revised).
std::string series_of(const std::string& m) {
  const std::size_t u = m.find_last_of('_');
  if (u == std::string::npos || u + 1 == m.size()) return m;
  for (std::size_t i = u + 1; i < m.size(); ++i)
    if (m[i] < '0' || m[i] > '9') return m;
  return m.substr(0, u);
}

// Series longer than this are folded into a collapsible table under the main one (the main
// tables then fit a screen; the CSV has every row).
constexpr std::size_t fold_series_longer_than = 6;

class Report {
 public:
  explicit Report(Ctx& c) : c_(c) {
    std::map<std::string, std::vector<std::string>> series;
    std::vector<std::string> order;
    for (const std::string& m : c_.acc.methods) {
      if (is_library(m) || series_of(m) == m) continue;
      if (series[series_of(m)].empty()) order.push_back(series_of(m));
      series[series_of(m)].push_back(m);
    }
    for (const std::string& k : order) {
      const auto& members = series[k];
      if (members.size() <= fold_series_longer_than) continue;
      folded_.insert(members.begin(), members.end());
      fold_summary_ += fmt::format("{}{}_{}..{}", fold_summary_.empty() ? "" : ", ", k, members.front().substr(k.size() + 1),
                                   members.back().substr(k.size() + 1));
    }
  }

  void run(const std::vector<Plot>& plots) {
    md_ += title_and_summary();
    md_ += provenance();
    md_ += how_to_read();
    md_ += accuracy_section();
    md_ += plots_section(plots);
    md_ += recommendation_section();
    md_ += conformance_section();
    md_ += fits_section();
    md_ += speed_section();
    tex_ = tex_header() + tex_;
    namespace fs = std::filesystem;
    const fs::path dir(c_.in.out_dir);
    for (const Table& t : tables_) c_.in.write((dir / "tables" / (t.name + ".csv")).string(), render_csv(t));
    c_.in.write((dir / "study.tex").string(), tex_);
    c_.in.write((dir / "study.md").string(), md_);
  }

 private:
  Ctx& c_;
  std::string md_, tex_;
  std::vector<Table> tables_;
  std::set<std::string> folded_;  // the methods of the long series
  std::string fold_summary_;      // "eberly_1..16, eberly_revised_1..16, ..."

  const json& prov() const { return member(c_.in.accuracy, "provenance"); }
  const json& context() const { return member(c_.in.bench, "context"); }

  /// Markdown of a table plus its regeneration line; the table is kept for its CSV. With `fold`,
  /// the rows of the long series (first cell a method of folded_) go to a collapsible table of
  /// their own below the main one.
  std::string emit(Table t, const std::vector<std::string>& commands, bool fold = false) {
    std::string s;
    Table main = t, series = t;
    main.rows.clear();
    series.rows.clear();
    for (const auto& row : t.rows) (fold && row.size() > 1 && folded_.count(row[0]) ? series : main).rows.push_back(row);
    s += render_md(main) + "\n";
    if (!series.rows.empty())
      s += fmt::format("<details><summary>The long series: {} ({} rows)</summary>\n\n{}\n</details>\n\n", fold_summary_,
                       series.rows.size(), render_md(series));
    s += regenerate(commands, c_.in.report_command, t.name) + "\n";
    tables_.push_back(std::move(t));
    return s;
  }

  const Scan* scan(const std::string& m) const {
    for (const Scan& s : c_.scans)
      if (s.method == m) return &s;
    return nullptr;
  }

  bool normalizes(const std::string& m) const {
    const auto it = c_.registry.find(m);
    return it == c_.registry.end() || it->second->normalizes;
  }

  /// The largest norm error of a method that does not normalize (exact arithmetic).
  opt norm_error(const std::string& m) const { return max_value(c_.acc.exact(m), "norm_error_max"); }

  /// "; not unit: |q| off by up to 1.178e-2" for a method that does not normalize, else "".
  std::string unit_note(const std::string& m) const {
    if (normalizes(m)) return "";
    return "; not unit: |q| off by up to " + sci(norm_error(m));
  }

  // ---------------------------------------------------------------- 0. title and summary
  std::string title_and_summary() {
    std::string s = "# Slerp, its fast approximations and the libraries' interpolators: accuracy and speed\n\n";
    s +=
        "Generated by `orientcheck report` from the accuracy study, the conformance run, the benchmark and the fits "
        "(commands under [Provenance](#provenance) and under every table). Every number below comes from those "
        "results; maxima are labelled with how they were obtained (see [How to read this report](#how-to-read-this-report)).\n\n";
    std::vector<std::string> lines;

    // nlerp's exact-arithmetic maximum and where, and its le90 maximum.
    if (const json* e = c_.acc.exact("nlerp")) {
      std::string l = fmt::format("**nlerp** errs by up to {} rad ({:.3g}°)", max_cell(e), to_deg(max_value(e).value_or(0)));
      if (const auto p = exact_point(e)) l += fmt::format(" at a {:.4g}° rotation, t = {:.3f}", p->first, p->second);
      l += " (exact arithmetic, grid-refined, MPFI-certified)";
      if (const json* e90 = c_.acc.exact("nlerp", "le90"))
        l += fmt::format("; {} rad ({:.3g}°) for rotations ≤ 90°", max_cell(e90), to_deg(max_value(e90).value_or(0)));
      if (const Scan* sc = scan("nlerp"))
        l += fmt::format("; it stays below {}° for keys up to {:.3g}° apart", threshold_deg[1], to_deg(sc->angle[1]));
      lines.push_back(l + ".");
    }

    // The most accurate lib/ method per cost class (float, sampled full-range max; non-unit results noted).
    const opt nlerp_ns = c_.bench.at("nlerp", "float");
    if (finite(nlerp_ns)) {
      std::string l = "Most accurate in float per cost (sampled maximum over all rotations; cost relative to nlerp, same run): ";
      std::set<std::string> used;
      std::vector<std::string> parts;
      for (const double limit : {1.25, 2.5, 5.0}) {
        std::string best;
        double best_err = 0, best_ratio = 0;
        for (const std::string& m : c_.acc.methods) {
          if (is_library(m)) continue;
          const opt r = c_.bench.ratio(m, "float"), v = max_value(c_.acc.rounding(m, "float"));
          if (!finite(r) || !finite(v) || *r > limit) continue;
          if (best.empty() || *v < best_err || (*v == best_err && *r < best_ratio)) {
            best = m;
            best_err = *v;
            best_ratio = *r;
          }
        }
        if (best.empty() || !used.insert(best).second) continue;
        parts.push_back(
            fmt::format("≤ {}×: **{}** {} rad ({}{})", limit, best, sci(best_err), ratio_text(best_ratio), unit_note(best)));
      }
      if (const json* sl = c_.acc.rounding("slerp", "float"))
        parts.push_back(fmt::format("exact slerp: {} rad at {}", max_cell(sl), ratio_text(c_.bench.ratio("slerp", "float"))));
      for (std::size_t i = 0; i < parts.size(); ++i) l += std::string(i ? "; " : "") + parts[i];
      if (!parts.empty()) lines.push_back(l + ".");
    }

    // The library interpolators that are not nlerps (approximations by design), worst first.
    std::vector<std::tuple<double, std::string, std::string>> libs;
    for (const std::string& m : c_.acc.methods) {
      if (!is_library(m) || m.find("nlerp") != std::string::npos) continue;
      for (const std::string prec : {"float", "double"})
        if (const opt v = max_value(c_.acc.rounding(m, prec)))
          libs.emplace_back(std::isfinite(*v) ? *v : std::numeric_limits<double>::infinity(), m, prec);
    }
    std::sort(libs.begin(), libs.end(), [](const auto& x, const auto& y) {
      return std::get<0>(x) != std::get<0>(y) ? std::get<0>(x) > std::get<0>(y)
                                              : std::get<1>(x) + std::get<2>(x) < std::get<1>(y) + std::get<2>(y);
    });
    if (!libs.empty()) {
      std::string l =
          "Library slerps off by more than 1e-3 rad (the conformance report's \"wrong rotation\"; sampled, lower bounds): ";
      std::size_t n = 0;
      for (const auto& [v, m, prec] : libs) {
        if (!(v > 1e-3)) break;
        l += fmt::format("{}**{}** ({}) {} rad", n++ ? ", " : "", m, prec, max_cell(c_.acc.rounding(m, prec)));
      }
      if (n == 0) l += "none";
      if (n < libs.size()) l += fmt::format("; the others reach at most {} rad", sci(std::get<0>(libs[n])));
      lines.push_back(l + " (library nlerps excluded: approximations by design).");
    }
    const json findings = ranked_defects(member(c_.in.conformance, "findings"));
    if (findings.is_array() && !findings.empty()) {
      const json& f = findings[0];
      std::set<std::string> found_in;
      for (const json& g : findings) found_in.insert(text(g, "library"));
      lines.push_back(
          fmt::format("Worst conformance finding (of {} in {} libraries): {} {} `{}` — {} (severity {}); "
                      "see [Conformance](#conformance).",
                      findings.size(), found_in.size(), text(f, "library"), text(f, "library_version"), text(f, "function"),
                      text(f, "kind"), text(f, "severity")));
    }
    // The largest improvement of a refit over the published constants.
    const json* best_fit = nullptr;
    for (const json& p : member(c_.in.fits, "published"))
      if (finite(number(p, "improvement")) && (!best_fit || *number(p, "improvement") > *number(*best_fit, "improvement")))
        best_fit = &p;
    if (best_fit)
      lines.push_back(fmt::format(
          "Refitting the published constants helps most for {} on rotations {}: {} → {} rad ({:.3g}× smaller).",
          text(*best_fit, "method"), text(*best_fit, "range") == "le90" ? "≤ 90°" : "up to 180°",
          sci(number(*best_fit, "published_max")), sci(number(*best_fit, "refit_max")), *number(*best_fit, "improvement")));
    for (const std::string& l : lines) s += std::string("- ") + l + "\n";
    s += "\nContents: [Provenance](#provenance) · [How to read](#how-to-read-this-report) · [Accuracy](#accuracy) · "
         "[Plots](#plots) · [Recommendation](#recommendation) · [Conformance](#conformance) · [Fits](#fits) · "
         "[Speed measurements](#speed-measurements)\n\n";
    return s;
  }

  // ---------------------------------------------------------------- 1. provenance
  std::string flags_description(const std::string& flags) const {
    std::string olevel, march;
    bool fast_math = false;
    std::size_t pos = 0;
    while (pos < flags.size()) {
      const std::size_t end = std::min(flags.find(' ', pos), flags.size());
      const std::string tok = flags.substr(pos, end - pos);
      if (tok.rfind("-O", 0) == 0) olevel = tok;
      if (tok == "-ffast-math" || tok == "-Ofast" || tok == "-funsafe-math-optimizations") fast_math = true;
      if (tok.rfind("-march=", 0) == 0 || tok == "-mfma" || tok.rfind("-ffp-contract", 0) == 0)
        march += std::string(march.empty() ? "" : " ") + tok;
      pos = end + 1;
    }
    return fmt::format("optimization {}, {}, {}", olevel.empty() ? "none given" : olevel,
                       fast_math ? "**fast-math**" : "no fast-math", march.empty() ? "no -march/-mfma" : march);
  }

  std::string provenance() {
    const json& p = prov();
    const json& ctx = context();
    const json& cprov = member(c_.in.conformance, "provenance");
    std::string s = "## Provenance\n\n";
    s += fmt::format("- **Dates:** accuracy run {}; benchmark {}.\n", text(p, "date", dash), text(ctx, "date", dash));
    std::string flags = text(p, "flags");
    flags.erase(0, flags.find_first_not_of(' '));
    s += fmt::format(
        "- **Compiler:** {} with `{}` ({}) for the accuracy run; {} for the conformance run; {} with `{}` ({}; build type {}) "
        "for the benchmark.\n",
        text(p, "compiler", dash), one_line(flags), flags_description(flags), text(cprov, "compiler", dash),
        text(ctx, "orientcheck_compiler", dash), text(ctx, "orientcheck_cxx_flags"),
        flags_description(text(ctx, "orientcheck_cxx_flags")), text(ctx, "orientcheck_build_type", dash));
    const json& fma = member(p, "fma_contraction");
    if (fma.is_object()) {
      std::string f;
      for (auto it = fma.begin(); it != fma.end(); ++it) {
        const std::string v =
            it->is_boolean() ? (it->get<bool>() ? "yes" : "no") : one_line(it->is_string() ? it->get<std::string>() : it->dump());
        f += std::string(f.empty() ? "" : "; ") + it.key() + ": " + v;
      }
      s += std::string("- **FMA contraction** (accuracy run): ") + f + ".\n";
    }
    s += fmt::format("- **CPU:** {} (accuracy run); {} ({} CPUs at {} MHz) for the benchmark.\n", text(p, "cpu", dash),
                     text(ctx, "orientcheck_cpu", dash), text(ctx, "num_cpus", dash), text(ctx, "mhz_per_cpu", dash));
    s += fmt::format("- **References:** accuracy: {} ({} decimal digits = {} bits); conformance: {}.\n",
                     text(p, "reference", dash), text(p, "reference_digits", dash), text(p, "reference_bits", dash),
                     text(cprov, "reference", dash));
    s += fmt::format(
        "- **Seeds and samples:** accuracy seed {}, {} rounding samples per method and precision (shard {}); "
        "conformance seed {}, {} cases per property (max_size {}); benchmark batch {} triples from seed {}, {} repetitions{}.\n",
        text(p, "seed", dash), text(p, "samples", dash), text(p, "shard", dash), text(cprov, "seed", dash),
        text(cprov, "cases", dash), text(cprov, "max_size", dash), text(ctx, "orientcheck_batch_size", dash),
        text(ctx, "orientcheck_seed", dash), c_.bench.repetitions > 0 ? std::to_string(c_.bench.repetitions) : dash,
        c_.bench.from_min ? " (the `_min` rows)" : " (plain rows)");
    if (const std::string settings = text(c_.in.fits, "settings"); !settings.empty())
      s += std::string("- **Fits:** ") + one_line(settings) + ".\n";
    s += "\n";

    // Versions of everything measured or used.
    Table t{"versions", {"component", "version", "where it is recorded"}, "lll", {}, {"component", "version", "source"}, {}};
    const auto add = [&t](const std::string& comp, const std::string& ver, const std::string& src) {
      t.rows.push_back({comp, ver.empty() ? dash : ver, src});
      t.csv_rows.push_back({comp, ver, src});
    };
    add("compiler (accuracy)", text(p, "compiler"), "accuracy provenance.compiler");
    const json& libs = member(p, "libraries");
    if (libs.is_object())
      for (auto it = libs.begin(); it != libs.end(); ++it)
        add(it.key(), it->is_string() ? it->get<std::string>() : it->dump(), "accuracy provenance.libraries");
    std::vector<std::string> seen;
    for (const json& l : member(c_.in.conformance, "libraries")) {
      const std::string name = text(l, "library"), ver = text(l, "library_version");
      if (std::find(seen.begin(), seen.end(), name + " " + ver) != seen.end()) continue;
      seen.push_back(name + " " + ver);
      std::string precs;
      for (const json& m : member(c_.in.conformance, "libraries"))
        if (text(m, "library") == name && text(m, "library_version") == ver)
          precs += std::string(precs.empty() ? "" : ", ") + text(m, "precision");
      add(name + (member(l, "baseline").is_boolean() && member(l, "baseline").get<bool>() ? " (baseline)" : ""), ver,
          std::string("conformance libraries[] (") + precs + ")");
    }
    add("Google Benchmark", text(ctx, "orientcheck_benchmark_version"),
        std::string("benchmark context (library_build_type ") + text(ctx, "library_build_type", dash) + ")");
    add("compiler (benchmark)", text(ctx, "orientcheck_compiler"), "benchmark context orientcheck_compiler");
    s += emit(std::move(t), {c_.in.accuracy_command, c_.in.conformance_command, c_.in.bench_command});

    s += "The commands that produced the inputs, and this report:\n\n```sh\n";
    if (!c_.in.study_command.empty()) s += std::string("# everything:\n") + one_line(c_.in.study_command) + "\n";
    s += std::string("# accuracy (") + std::to_string(c_.acc.by_key.size()) + " results):\n" + one_line(c_.in.accuracy_command) +
         "\n";
    s += std::string("# conformance:\n") + one_line(c_.in.conformance_command) + "\n";
    s += std::string("# speed:\n") + one_line(c_.in.bench_command) + "\n";
    s += std::string("# fits:\n") + one_line(c_.in.fits_command) + "\n";
    s += std::string("# this report:\n") + one_line(c_.in.report_command) + "\n```\n\n";
    return s;
  }

  // ---------------------------------------------------------------- 2. how to read
  std::string how_to_read() const {
    return fmt::format(
        "## How to read this report\n\n"
        "**Error measures.** The *angle error* is the 3D rotation angle (rad) between a method's result, normalized, "
        "and exact slerp of the same inputs; *ulps* are the largest component error in units of the target format at "
        "the reference's largest component; the *norm error* is |‖q‖ − 1| of the unnormalized result (lerp's shortfall); "
        "the *angular-velocity error* is |(dφ/dt)/α − 1|, how far the rotation speed departs from slerp's constant speed "
        "(\"moves faster in the middle\").\n\n"
        "**Three kinds of maxima.** *Grid-refined* (precision \"exact\"): the approximation error in exact arithmetic, "
        "scanned on an (α, t) grid, the largest local maxima refined in MPFR, and the value at the point found certified "
        "in MPFI. *Sampled (lower bound)*: the largest error over random inputs in float or double — approximation plus "
        "rounding; the true maximum can only be larger. *Targeted search (lower bound)*: a hill-climb over neighbouring "
        "floats from the worst samples; often larger than the sampled maximum, still a lower bound. A certified enclosure "
        "(✓ or [lo, hi]) encloses the error *at the reported input*: it proves that value, not that no larger error "
        "exists elsewhere. **Every float and double maximum in this report is a lower bound**; only the exact-arithmetic "
        "column is a refined maximum of the formula itself (on the scanned domain). Percentiles come from histograms "
        "with {} bins per decade and are upper bounds within a factor {:.3g}.\n\n",
        acc::Histogram::per_decade, std::pow(10.0, 1.0 / acc::Histogram::per_decade));
  }

  // ---------------------------------------------------------------- 3. accuracy tables
  std::string how_of(const std::string& prec, const std::string& study) const {
    for (const std::string& m : c_.acc.methods)
      if (const json* r = c_.acc.find(m, prec, study, "full")) return one_line(text(*r, "how"));
    return "";
  }

  /// The search study's description without its per-method part (evaluation count, growth).
  std::string search_how(const std::string& prec) const {
    std::string h = how_of(prec, "search");
    if (const std::size_t colon = h.find(" evaluations: "); colon != std::string::npos && colon < 12) h = h.substr(colon + 14);
    if (const std::size_t cut = h.find("; the rounding study's maximum"); cut != std::string::npos) h = h.substr(0, cut);
    return h;
  }

  std::vector<std::string> rows_in(const std::string& prec) const {
    std::vector<std::string> out;
    for (const std::string& m : c_.acc.methods)
      if (c_.acc.has_precision(m, prec)) out.push_back(m);
    return out;
  }

  std::string accuracy_section() {
    std::string s = "## Accuracy\n\n";
    s += "One row per method: lib/'s methods (orient), then the third-party libraries' interpolators (`<library>.<name>`, "
         "measured through their adapters, only in the precisions they have). The main column is the rounding study over "
         "all rotations (approximation + rounding error); beside it the same method's exact-arithmetic maximum, the "
         "targeted search, and rotations ≤ 90°.\n\n";
    for (const std::string prec : {"float", "double"}) {
      s += std::string("### ") + prec + "\n\n";
      s += accuracy_table(prec);
      s += metrics_table(prec);
    }
    s += "### float vs float+fma\n\n";
    s += fma_table();
    return s;
  }

  std::string accuracy_table(const std::string& prec) {
    const std::string sampled_how = how_of(prec, "rounding");
    Table t{std::string("accuracy_") + prec,
            {"method", "max angle error (rad), sampled (lower bound)", "MPFI", "exact-arithmetic max, grid-refined",
             "search, lower bound", "≤ 90°: max, sampled", "≤ 90°: exact max", "mean", "RMS", "p99.9 (≤)"},
            "lrlrrrrrrr",
            {},
            {"group",
             "method",
             "precision",
             "samples",
             "angle_error_max",
             "nan_results",
             "certified_lower",
             "certified_upper",
             "certified_width",
             "exact_max_grid_refined",
             "exact_certified_lower",
             "exact_certified_upper",
             "search_max",
             "search_certified_lower",
             "search_certified_upper",
             "le90_max",
             "le90_samples",
             "le90_exact_max",
             "mean",
             "rms",
             "p99",
             "p999",
             "worst_input",
             "search_worst_input",
             "exact_worst_input"},
            {}};
    double widest = 0;
    bool library_group = false;
    // Where each maximum is: the worst input (hex floats, as the accuracy JSON has it) of the
    // sampled, searched and exact-arithmetic maxima, listed under the table.
    std::string where;
    const auto worst = [](const json* r) { return r ? text(*r, "worst_input") : std::string(); };
    t.rows.push_back({"orient (lib/)"});
    for (const std::string& m : rows_in(prec)) {
      if (is_library(m) && !library_group) {
        t.rows.push_back({"third-party libraries"});
        library_group = true;
      }
      const json* r = c_.acc.rounding(m, prec);
      const json* r90 = c_.acc.rounding(m, prec, "le90");
      const json* e = c_.acc.exact(m);
      const json* e90 = c_.acc.exact(m, "le90");
      const json* sr = c_.acc.search(m, prec);
      if (r) widest = std::max(widest, number(member(*r, "angle_error_max_certified"), "width").value_or(0));
      t.rows.push_back({m, max_cell(r), cert_cell(r), is_library(m) ? "no exact twin" : exact_cell(e), max_cell(sr),
                        max_cell(r90), is_library(m) ? dash : exact_value_cell(e90), sci(max_value(r, "angle_error_mean")),
                        sci(max_value(r, "angle_error_rms")), sci(max_value(r, "angle_error_p999"))});
      t.csv_rows.push_back({is_library(m) ? "library" : "orient",
                            m,
                            prec,
                            r ? csv_num(number(*r, "samples")) : "",
                            csv_num(max_value(r)),
                            r ? csv_num(number(*r, "nan_results")) : "",
                            cert_csv(r, "lower"),
                            cert_csv(r, "upper"),
                            cert_csv(r, "width"),
                            csv_num(max_value(e)),
                            cert_csv(e, "lower"),
                            cert_csv(e, "upper"),
                            csv_num(max_value(sr)),
                            cert_csv(sr, "lower"),
                            cert_csv(sr, "upper"),
                            csv_num(max_value(r90)),
                            r90 ? csv_num(number(*r90, "samples")) : "",
                            csv_num(max_value(e90)),
                            csv_num(max_value(r, "angle_error_mean")),
                            csv_num(max_value(r, "angle_error_rms")),
                            csv_num(max_value(r, "angle_error_p99")),
                            csv_num(max_value(r, "angle_error_p999")),
                            worst(r),
                            worst(sr),
                            is_library(m) ? "" : worst(e)});
      where += fmt::format("| {} | {} | {} | {} |\n", m, worst(r).empty() ? dash : "`" + worst(r) + "`",
                           worst(sr).empty() ? dash : "`" + worst(sr) + "`",
                           is_library(m) || worst(e).empty() ? dash : "`" + worst(e) + "`");
    }
    std::string s = std::string("**Angle error, ") + prec + "** (rad).\n\n";
    s += emit(std::move(t), {c_.in.accuracy_command}, true);
    s += "<details><summary>Where each maximum is: its worst input (hex floats; also in the table's CSV)</summary>\n\n"
         "| method | sampled maximum at | search maximum at | exact-arithmetic maximum at |\n|---|---|---|---|\n" +
         where + "\n</details>\n\n";
    std::string samples;
    if (const json* any = c_.acc.rounding("nlerp", prec)) samples = text(*any, "samples");
    s += fmt::format(
        "How the maxima were obtained. *Sampled (lower bound)*: {}{}. *MPFI*: the worst sample re-evaluated in "
        "intervals — ✓ when the enclosure agrees with the maximum to the digits shown (widths ≤ {} rad), else "
        "the enclosure. *Exact-arithmetic, grid-refined*: {}; ✓ = certified in MPFI at the reported (α, t), "
        "≤ x = enclosure [0, x] (exact slerp). *Search (lower bound)*: {}. The ≤ 90° columns restrict the same "
        "runs to rotations ≤ 90°.\n\n",
        sampled_how.empty() ? "the rounding study" : sampled_how,
        samples.empty() ? "" : std::string("; ") + samples + " samples per method", sci(widest), how_of("exact", "approximation"),
        search_how(prec));
    return s;
  }

  std::string metrics_table(const std::string& prec) {
    Table t{std::string("metrics_") + prec,
            {"method", "max ulp", "max norm error", "max angular-velocity error", "ns / interp.", "× nlerp", "× nlerp per call"},
            "lrrrrrr",
            {},
            {"group", "method", "precision", "ulp_max", "norm_error_max", "velocity_error_max", "endpoint_error_max",
             "ns_per_interp", "ratio_to_nlerp", "ratio_to_nlerp_per_call", "bench_label"},
            {}};
    const auto bench_cells = [&](const std::string& m, bool library) {
      return std::array<std::string, 3>{ns_text(c_.bench.at(m, prec)), ratio_text(c_.bench.ratio(m, prec)),
                                        library ? ratio_text(c_.bench.ratio(m, prec, "nlerp [per-call]")) : dash};
    };
    const auto csv_bench = [&](std::vector<std::string>& row, const std::string& m) {
      row.push_back(csv_num(c_.bench.at(m, prec)));
      row.push_back(csv_num(c_.bench.ratio(m, prec)));
      row.push_back(csv_num(c_.bench.ratio(m, prec, "nlerp [per-call]")));
      const auto it = c_.bench.label.find(m + "/" + prec);
      row.push_back(it == c_.bench.label.end() ? "" : it->second);
    };
    t.rows.push_back({"orient (lib/)"});
    bool library_group = false;
    const auto start_libraries = [&] {
      if (library_group) return;
      t.rows.push_back({"third-party libraries (one call per interpolation: compare with × nlerp per call)"});
      library_group = true;
      // The per-call reference rows of the same run.
      for (const std::string ref : {"nlerp [per-call]", "slerp [per-call]"}) {
        if (!c_.bench.at(ref, prec)) continue;
        const auto b = bench_cells(ref, true);
        t.rows.push_back({ref + " (orient, per call)", dash, dash, dash, b[0], b[1], b[2]});
        std::vector<std::string> row = {"reference", ref, prec, "", "", "", ""};
        csv_bench(row, ref);
        t.csv_rows.push_back(row);
      }
    };
    for (const std::string& m : rows_in(prec)) {
      if (is_library(m)) start_libraries();
      const json* r = c_.acc.rounding(m, prec);
      const auto b = bench_cells(m, is_library(m));
      t.rows.push_back(
          {m, max_cell(r, "ulp_max"), max_cell(r, "norm_error_max"), max_cell(r, "velocity_error_max"), b[0], b[1], b[2]});
      std::vector<std::string> row = {is_library(m) ? "library" : "orient",
                                      m,
                                      prec,
                                      csv_num(max_value(r, "ulp_max")),
                                      csv_num(max_value(r, "norm_error_max")),
                                      csv_num(max_value(r, "velocity_error_max")),
                                      csv_num(max_value(r, "endpoint_error_max"))};
      csv_bench(row, m);
      t.csv_rows.push_back(row);
    }
    // Library interpolators the benchmark times but the accuracy study does not (the as-given paths).
    std::vector<std::string> speed_only = c_.bench.names;
    std::sort(speed_only.begin(), speed_only.end());
    for (const std::string& name : speed_only) {
      const std::string suffix = std::string("/") + prec;
      if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
      const std::string m = name.substr(0, name.size() - suffix.size());
      if (!is_library(m) || c_.acc.has_precision(m, prec)) continue;
      start_libraries();
      const auto b = bench_cells(m, true);
      const auto it = c_.bench.label.find(name);
      t.rows.push_back({m + " (speed only" + (it != c_.bench.label.end() ? std::string(": ") + it->second : std::string()) + ")",
                        dash, dash, dash, b[0], b[1], b[2]});
      std::vector<std::string> row = {"library", m, prec, "", "", "", ""};
      csv_bench(row, m);
      t.csv_rows.push_back(row);
    }
    std::string s = std::string("**Other errors and cost, ") + prec + ".**\n\n";
    s += emit(std::move(t), {c_.in.accuracy_command, c_.in.bench_command}, true);
    s += fmt::format(
        "Errors: rounding study over all rotations (sampled, lower bounds); the angular-velocity error is that of "
        "the method's long double twin at the sampled inputs (none for the libraries). Speed: the benchmark's "
        "{} rows, ns per interpolation; × nlerp is the ratio to nlerp/{} of the same run. Library rows pay one "
        "std::function call per interpolation: read them against nlerp [per-call] (see [Speed "
        "measurements](#speed-measurements)).\n\n",
        c_.bench.from_min ? "`_min`" : "plain", prec);
    return s;
  }

  std::string fma_table() {
    Table t{"float_vs_fma",
            {"method", "float: max", "float+fma: max", "fma / plain", "float: search", "float+fma: search", "≤ 90°: float",
             "≤ 90°: float+fma"},
            "lrrrrrrr",
            {},
            {"method", "float_max", "float_fma_max", "ratio", "float_search_max", "float_fma_search_max", "float_le90_max",
             "float_fma_le90_max"},
            {}};
    for (const std::string& m : c_.acc.methods) {
      if (!c_.acc.has_precision(m, "float+fma")) continue;
      const opt a = max_value(c_.acc.rounding(m, "float")), b = max_value(c_.acc.rounding(m, "float+fma"));
      const opt ratio = finite(a) && finite(b) && *a > 0 ? opt(*b / *a) : std::nullopt;
      t.rows.push_back({m, max_cell(c_.acc.rounding(m, "float")), max_cell(c_.acc.rounding(m, "float+fma")),
                        finite(ratio) ? fmt::format("{:.3f}", *ratio) : dash, max_cell(c_.acc.search(m, "float")),
                        max_cell(c_.acc.search(m, "float+fma")), max_cell(c_.acc.rounding(m, "float", "le90")),
                        max_cell(c_.acc.rounding(m, "float+fma", "le90"))});
      t.csv_rows.push_back({m, csv_num(a), csv_num(b), csv_num(ratio), csv_num(max_value(c_.acc.search(m, "float"))),
                            csv_num(max_value(c_.acc.search(m, "float+fma"))),
                            csv_num(max_value(c_.acc.rounding(m, "float", "le90"))),
                            csv_num(max_value(c_.acc.rounding(m, "float+fma", "le90")))});
    }
    if (t.rows.empty())
      return "The accuracy run has no float+fma results (the CPU lacks FMA, or the precision was not selected).\n\n";
    const json& fma = member(prov(), "fma_contraction");
    std::string s = fmt::format(
        "float+fma: {}; the same samples, seed and search as float. Library interpolators have no FMA "
        "build; the benchmark times the plain builds only.\n\n",
        one_line(text(fma, "float+fma", "lib/'s methods compiled with FMA contraction")));
    s += emit(std::move(t), {c_.in.accuracy_command}, true);
    s += "All maxima sampled or searched (lower bounds), rad. fma / plain < 1: contraction lowered the sampled maximum.\n\n";
    return s;
  }

  // ---------------------------------------------------------------- 4. plots
  std::string embed(const Plot& p) const {
    std::string alt = p.title;
    std::replace(alt.begin(), alt.end(), '[', '(');
    std::replace(alt.begin(), alt.end(), ']', ')');
    std::string s = std::string("**") + one_line(p.title) + "**\n\n";
    s += std::string("[![") + one_line(alt) + "](plots/" + p.id + ".png)](plots/" + p.id + ".svg)\n\n";
    if (!p.caption.empty()) s += one_line(p.caption) + "\n\n";
    s += std::string("*Regenerate:* `") + one_line(p.command) + "` (from the report directory).\n\n";
    return s;
  }

  std::string plots_section(const std::vector<Plot>& plots) {
    static const std::vector<std::pair<std::string, std::string>> sections = {
        {"error_vs_angle", "Error vs rotation angle"},     {"heatmap", "Error over rotation angle and t (heatmaps)"},
        {"histogram", "Error distributions (histograms)"}, {"pareto", "Speed vs accuracy (Pareto)"},
        {"drift", "Drift under repeated composition"},     {"velocity", "Angular velocity"}};
    std::string s =
        "## Plots\n\nClick a plot for its SVG. Each states how its data were obtained and the command that regenerates it.\n\n";
    std::set<std::string> known;
    for (const auto& [id, heading] : sections) {
      known.insert(id);
      std::vector<const Plot*> in_section;
      for (const Plot& p : plots)
        if (p.section == id) in_section.push_back(&p);
      s += std::string("### ") + heading + "\n\n";
      if (id == "drift") s += drift_text();
      if (in_section.empty()) {
        s += "No plot of this kind in this run.\n\n";
        continue;
      }
      if (id == "heatmap" || in_section.size() > 8) {
        // A few in the text, the rest as links.
        std::vector<const Plot*> shown, linked;
        if (id == "heatmap")
          for (const std::string& f : featured_heatmaps)
            for (const Plot* p : in_section)
              if (p->id == std::string("heatmap_") + f) shown.push_back(p);
        if (shown.empty())
          for (std::size_t i = 0; i < in_section.size() && i < 5; ++i) shown.push_back(in_section[i]);
        for (const Plot* p : in_section)
          if (std::find(shown.begin(), shown.end(), p) == shown.end()) linked.push_back(p);
        for (const Plot* p : shown) s += embed(*p);
        if (!linked.empty()) {
          s += fmt::format("The other {} (SVG; PNG beside each): ", linked.size());
          for (std::size_t i = 0; i < linked.size(); ++i) {
            std::string name = linked[i]->id;
            if (name.rfind(id + "_", 0) == 0) name = name.substr(id.size() + 1);
            s += std::string(i ? " · " : "") + (std::string("[") + name + "](plots/" + linked[i]->id + ".svg)");
          }
          s += std::string("\n\n*Regenerate:* each as above, e.g. `") + one_line(linked.front()->command) + "`.\n\n";
        }
      } else {
        for (const Plot* p : in_section) s += embed(*p);
      }
    }
    bool other = false;
    for (const Plot& p : plots) {
      if (known.count(p.section)) continue;
      if (!other) s += "### Other plots\n\n";
      other = true;
      s += embed(p);
    }
    return s;
  }

  std::string drift_text() {
    const json& drift = member(c_.in.accuracy, "drift");
    if (!drift.is_array() || drift.empty()) return "The accuracy run has no drift study (its `drift` array is empty).\n\n";
    Table t{"drift",
            {"curve", "precision", "steps N", "norm / orthogonality error", "determinant error", "angle error (rad)"},
            "llrrrr",
            {},
            {"precision", "representation", "renormalize_every", "steps_kind", "label", "steps", "norm_or_orthogonality_error",
             "determinant_error", "angle_error"},
            {}};
    for (const json& d : drift) {
      const json& points = member(d, "points");
      const json& last = points.is_array() && !points.empty() ? points.back() : member(d, "none");
      t.rows.push_back({text(d, "label"), text(d, "precision"), text(last, "steps", dash),
                        sci(number(last, "norm_or_orthogonality_error")), sci(number(last, "determinant_error")),
                        sci(number(last, "angle_error"))});
      t.csv_rows.push_back({text(d, "precision"), text(d, "representation"), text(d, "renormalize_every"), text(d, "steps"),
                            text(d, "label"), text(last, "steps"), csv_num(number(last, "norm_or_orthogonality_error")),
                            csv_num(number(last, "determinant_error")), csv_num(number(last, "angle_error"))});
    }
    std::string s =
        fmt::format("<details><summary>The {} drift curves at their last checkpoint (table)</summary>\n\n", drift.size());
    s += emit(std::move(t), {c_.in.accuracy_command});
    s += "Each curve: N-fold composition against the exact product (MPFR); reference: " +
         one_line(text(drift[0], "reference", dash)) + " (first curve; each curve's own in the JSON).\n\n</details>\n\n";
    return s;
  }

  // ---------------------------------------------------------------- 5. recommendation
  /// The rows on the cost-accuracy front in a precision: no other row is at most as expensive
  /// and at least as good at every threshold (and better somewhere).
  std::vector<bool> front(const std::vector<const Scan*>& rows, const std::vector<std::array<double, 3>>& angles,
                          const std::vector<opt>& ns) const {
    std::vector<bool> on(rows.size(), false);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!finite(ns[i])) continue;
      bool dominated = false;
      for (std::size_t j = 0; j < rows.size() && !dominated; ++j) {
        if (j == i || !finite(ns[j]) || *ns[j] > *ns[i]) continue;
        bool ge = true, gt = *ns[j] < *ns[i];
        for (std::size_t k = 0; k < 3; ++k) {
          ge = ge && angles[j][k] >= angles[i][k];
          gt = gt || angles[j][k] > angles[i][k];
        }
        dominated = ge && (gt || j < i);  // equal rows: the first one stays
      }
      on[i] = !dominated;
    }
    return on;
  }

  std::string recommendation_section() {
    std::string s = "## Recommendation\n\n";
    if (c_.scans.empty()) return s + "No lib/ method with an exact-arithmetic twin is registered: nothing to scan.\n\n";
    s += advice();
    s += fmt::format(
        "For each threshold, the largest rotation between two keys for which the method's maximum error stays "
        "below it (thresholds {}° = {} rad, {}° = {} rad, {}° = {} rad): exact arithmetic, from a grid scan of "
        "{} rotation angles (log-spaced below 0.01 rad, then uniform) × {} values of t with each crossing "
        "bisected — a lower-resolution estimate than the grid-refined maxima. The rounding adds at most about the "
        "*rounding floor*: the largest excess of this precision's sampled or searched maximum over the "
        "exact-arithmetic one (a sampled estimate; \"hidden\" when sampling never exceeded the exact maximum); "
        "— marks a threshold below the floor. \"(all)\": every rotation up to 180°. Sorted by cost; shown: the "
        "methods on the cost–accuracy front (no cheaper method is as good at every threshold), plus nlerp and "
        "slerp; the full table is below each.\n\n",
        threshold_deg[0], sci(threshold_deg[0] * pi / 180), threshold_deg[1], sci(threshold_deg[1] * pi / 180), threshold_deg[2],
        sci(threshold_deg[2] * pi / 180), scan_alphas, scan_ts);
    for (const std::string prec : {"float", "double"}) s += recommendation_table(prec);
    return s;
  }

  std::string advice() {
    std::string s;
    const Scan* nl = scan("nlerp");
    const Scan* lp = scan("lerp");
    if (nl) {
      s += fmt::format(
          "**Dense keys.** {} stay below {}° for keys up to {:.3g}° apart and below {}° up to {:.3g}° — good enough "
          "for dense keys such as motion capture (the talk: \"lerp generally good enough for motion capture (lots of "
          "samples)\")",
          lp ? "lerp and nlerp" : "nlerp", threshold_deg[1], to_deg(nl->angle[1]), threshold_deg[2], to_deg(nl->angle[2]));
      if (lp && !lp->normalizes) {
        const opt norm = max_value(c_.acc.exact("lerp"), "norm_error_max");
        s += fmt::format("; lerp's result is not unit (norm error up to {}): normalize it before use", sci(norm));
      }
      s += ".\n\n";
    }
    s += "**Sparse keys (up to 180° apart).** The cheapest method that stays within each threshold for every rotation "
         "(exact arithmetic, with the rounding floor below the threshold), and the cheapest that also returns unit "
         "quaternions:\n\n";
    Table t{"sparse_keys",
            {"threshold", "float: cheapest", "float: cheapest, unit", "double: cheapest", "double: cheapest, unit"},
            "lllll",
            {},
            {"threshold_deg", "precision", "cheapest", "ns_per_interp", "ratio_to_nlerp", "norm_error_max_exact", "cheapest_unit",
             "unit_ns_per_interp", "unit_ratio_to_nlerp"},
            {}};
    for (std::size_t k = 0; k < threshold_deg.size(); ++k) {
      std::vector<std::string> row = {fmt::format("≤ {}°", threshold_deg[k])};
      for (const std::string prec : {"float", "double"}) {
        const auto cheapest = [&](bool unit_only) -> const Scan* {
          const Scan* best = nullptr;
          double best_ns = 0;
          for (const Scan& sc : c_.scans) {
            const opt ns = c_.bench.at(sc.method, prec);
            const opt floor = rounding_floor(c_.acc, sc.method, prec);
            const bool below_floor = floor && (std::isnan(*floor) || *floor >= threshold_deg[k] * pi / 180);
            if ((unit_only && !sc.normalizes) || !finite(ns) || !whole_range(sc.angle[k]) || below_floor) continue;
            if (!best || *ns < best_ns) {
              best = &sc;
              best_ns = *ns;
            }
          }
          return best;
        };
        const auto describe = [&](const Scan* b) -> std::string {
          if (!b) return "none";
          std::string d = fmt::format("**{}** {} ns, {}", b->method, ns_text(c_.bench.at(b->method, prec)),
                                      ratio_text(c_.bench.ratio(b->method, prec)));
          if (!b->normalizes) d += " (norm ±" + sci(norm_error(b->method)) + ")";
          return d;
        };
        const Scan* any = cheapest(false);
        const Scan* unit = cheapest(true);
        row.push_back(describe(any));
        row.push_back(unit && unit == any ? "the same" : describe(unit));
        t.csv_rows.push_back(
            {csv_num(threshold_deg[k]), prec, any ? any->method : "", any ? csv_num(c_.bench.at(any->method, prec)) : "",
             any ? csv_num(c_.bench.ratio(any->method, prec)) : "",
             any && !any->normalizes ? csv_num(norm_error(any->method)) : "", unit ? unit->method : "",
             unit ? csv_num(c_.bench.at(unit->method, prec)) : "", unit ? csv_num(c_.bench.ratio(unit->method, prec)) : ""});
      }
      t.rows.push_back(row);
    }
    s += emit(std::move(t), {c_.in.accuracy_command, c_.in.bench_command});
    const opt sl = c_.bench.ratio("slerp", "float"), sld = c_.bench.ratio("slerp", "double");
    s += fmt::format("Exact slerp costs {} nlerp in float, {} in double.\n\n", ratio_text(sl), ratio_text(sld));
    return s;
  }

  std::string recommendation_table(const std::string& prec) {
    std::vector<const Scan*> rows;
    for (const Scan& sc : c_.scans) rows.push_back(&sc);
    std::stable_sort(rows.begin(), rows.end(), [&](const Scan* a, const Scan* b) {
      const opt x = c_.bench.at(a->method, prec), y = c_.bench.at(b->method, prec);
      if (finite(x) != finite(y)) return finite(x);
      return finite(x) && *x < *y;
    });
    std::vector<std::array<double, 3>> angles;
    std::vector<opt> ns, floors;
    for (const Scan* sc : rows) {
      const opt f = rounding_floor(c_.acc, sc->method, prec);
      std::array<double, 3> a{};
      for (std::size_t k = 0; k < 3; ++k) {
        const bool never = f && (std::isnan(*f) || *f >= threshold_deg[k] * pi / 180);
        a[k] = never || std::isnan(sc->angle[k]) ? -1 : sc->angle[k];
      }
      angles.push_back(a);
      ns.push_back(c_.bench.at(sc->method, prec));
      floors.push_back(f);
    }
    const std::vector<bool> on = front(rows, angles, ns);
    const std::vector<std::string> head = {"method",
                                           fmt::format("≤ {}°", threshold_deg[0]),
                                           fmt::format("≤ {}°", threshold_deg[1]),
                                           fmt::format("≤ {}°", threshold_deg[2]),
                                           "rounding floor (rad)",
                                           "result norm",
                                           "ns / interp.",
                                           "× nlerp"};
    Table full{std::string("recommendation_") + prec,
               head,
               "lrrrrrrr",
               {},
               {"method", "precision", "within_0.01deg_deg", "within_0.1deg_deg", "within_1deg_deg", "rounding_floor_rad",
                "ns_per_interp", "ratio_to_nlerp", "on_front", "normalizes", "norm_error_max_exact"},
               {}};
    Table shown = full;
    TexTable tex{
        fmt::format("Largest rotation between keys within each error threshold, {} (exact arithmetic, {}$\\times${} grid "
                    "scan; -- : below the rounding floor), and cost; the methods on the cost--accuracy front. "
                    "Full table: tables/recommendation\\_{}.csv.",
                    prec, scan_alphas, scan_ts, prec),
        std::string("tab:recommendation-") + prec,
        "lrrrrrrr",
        {"method", fmt::format("$\\le {}^\\circ$", threshold_deg[0]), fmt::format("$\\le {}^\\circ$", threshold_deg[1]),
         fmt::format("$\\le {}^\\circ$", threshold_deg[2]), "rounding floor", "norm", "ns", "$\\times$ nlerp"},
        {}};
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Scan& sc = *rows[i];
      std::vector<std::string> row = {sc.method};
      std::vector<std::string> trow = {tex_escape(sc.method)};
      for (std::size_t k = 0; k < 3; ++k) {
        row.push_back(within_cell(sc, k, floors[i]));
        trow.push_back(within_cell(sc, k, floors[i], true));
      }
      row.push_back(floor_cell(floors[i]));
      row.push_back(sc.normalizes ? "unit" : "±" + sci(norm_error(sc.method)));
      row.push_back(ns_text(ns[i]));
      row.push_back(ratio_text(c_.bench.ratio(sc.method, prec)));
      trow.push_back(floors[i] && *floors[i] == 0 ? "hidden" : tex_sci(floors[i]));
      trow.push_back(sc.normalizes ? "unit" : tex_prefixed("\\pm", norm_error(sc.method)));
      trow.push_back(finite(ns[i]) ? fmt::format("${}$", ns_text(ns[i])) : "--");
      trow.push_back(tex_ratio(c_.bench.ratio(sc.method, prec)));
      full.rows.push_back(row);
      const bool show = on[i] || sc.method == "nlerp" || sc.method == "slerp";
      if (show) {
        shown.rows.push_back(row);
        tex.rows.push_back(trow);
      }
      std::vector<std::string> csv = {sc.method, prec};
      for (std::size_t k = 0; k < 3; ++k) csv.push_back(angles[i][k] < 0 ? "" : csv_num(to_deg(angles[i][k])));
      csv.push_back(csv_num(floors[i]));
      csv.push_back(csv_num(ns[i]));
      csv.push_back(csv_num(c_.bench.ratio(sc.method, prec)));
      csv.push_back(on[i] ? "1" : "0");
      csv.push_back(sc.normalizes ? "1" : "0");
      csv.push_back(csv_num(norm_error(sc.method)));
      full.csv_rows.push_back(csv);
    }
    tex_ += render_tex(tex);
    const std::vector<std::string> commands = {c_.in.accuracy_command, c_.in.bench_command};
    std::string s = std::string("### ") + prec + "\n\n";
    s += render_md(shown) + "\n" + regenerate(commands, c_.in.report_command, full.name) + "\n";
    s += fmt::format("<details><summary>All {} methods, {}</summary>\n\n", rows.size(), prec);
    s += emit(std::move(full), commands);
    s += "</details>\n\n";
    return s;
  }

  // ---------------------------------------------------------------- 6. conformance
  std::string conformance_section() {
    const json& conf = c_.in.conformance;
    std::string s = "## Conformance\n\n";
    s += "The property catalogue run on orient's core (the baseline) and on every library adapter; the full report — every "
         "failure with its counterexample and the library's answer beside orient's in MPFR — is "
         "[conformance.md](conformance.md).\n\n";
    // The matrix summary: per library x precision, counts of each status.
    std::vector<std::pair<std::string, std::string>> order;
    std::map<std::pair<std::string, std::string>, std::map<std::string, int>> counts;
    std::map<std::pair<std::string, std::string>, std::string> version;
    for (const json& l : member(conf, "libraries")) {
      const auto key = std::make_pair(text(l, "library"), text(l, "precision"));
      if (std::find(order.begin(), order.end(), key) == order.end()) order.push_back(key);
      version[key] = text(l, "library_version");
    }
    for (const json& r : member(conf, "results")) {
      const auto key = std::make_pair(text(r, "library"), text(r, "precision"));
      if (std::find(order.begin(), order.end(), key) == order.end()) order.push_back(key);
      if (version[key].empty()) version[key] = text(r, "library_version");
      ++counts[key][text(r, "status")];
    }
    Table m{"conformance_matrix",
            {"library", "version", "precision", "pass", "fail", "n/a", "error"},
            "lllrrrr",
            {},
            {"library", "version", "precision", "pass", "fail", "n/a", "error"},
            {}};
    for (const auto& key : order) {
      auto& c = counts[key];
      std::vector<std::string> row = {key.first,
                                      version[key],
                                      key.second,
                                      std::to_string(c["pass"]),
                                      std::to_string(c["fail"]),
                                      std::to_string(c["n/a"]),
                                      std::to_string(c["error"])};
      m.csv_rows.push_back(row);
      if (c["fail"] > 0) row[4] = std::string("**") + row[4] + "**";
      m.rows.push_back(row);
    }
    s += emit(std::move(m), {c_.in.conformance_command});
    s += "pass / fail / n/a (the library lacks the capability) / error (the property could not run), counted over the "
         "catalogue's properties.\n\n";

    const json& all_findings = member(conf, "findings");
    const json findings = ranked_defects(all_findings);
    if (!findings.is_array() || findings.empty()) return s + "No defects found in third-party libraries.\n\n";
    const std::size_t top = std::min<std::size_t>(30, findings.size());
    Table f{"findings",
            {"#", "library", "function", "kind", "sev.", "what", "reproduce"},
            "rllllll",
            {},
            {"rank", "library", "library_version", "function", "kind", "severity", "summary", "failures", "reproduce"},
            {}};
    for (std::size_t i = 0; i < findings.size(); ++i) {
      const json& g = findings[i];
      std::string failures;
      for (const json& x : member(g, "failures"))
        failures += std::string(failures.empty() ? "" : "; ") + (x.is_string() ? x.get<std::string>() : x.dump());
      f.csv_rows.push_back({text(g, "rank"), text(g, "library"), text(g, "library_version"), text(g, "function"), text(g, "kind"),
                            text(g, "severity"), one_line(text(g, "summary")), failures, one_line(text(g, "reproduce"))});
      if (i >= top) continue;
      // The summary without its "<library> <version> (<precisions>): `<function>` — " prefix (in the columns).
      std::string what = one_line(text(g, "summary"));
      std::string precisions;
      if (const std::size_t open = what.find(" ("), close = what.find("): ");
          open != std::string::npos && close != std::string::npos && open < close)
        precisions = what.substr(open + 2, close - open - 2);
      if (const std::size_t sep = what.find(" — "); sep != std::string::npos) what = what.substr(sep + std::string(" — ").size());
      if (const std::string kind = text(g, "kind") + ": "; what.rfind(kind, 0) == 0) what = what.substr(kind.size());
      if (!precisions.empty()) what = std::string("(") + precisions + ") " + what;
      f.rows.push_back({text(g, "rank"), text(g, "library") + " " + text(g, "library_version"),
                        std::string("`") + text(g, "function") + "`", text(g, "kind"), text(g, "severity"), what,
                        std::string("`") + one_line(text(g, "reproduce")) + "`"});
    }
    std::map<std::string, int> sections;
    for (const json& g : all_findings) ++sections[text(g, "section")];
    s += fmt::format("### Defects in third-party libraries for ordinary and near-singular inputs, worst first (top {} of {})\n\n",
                     top, findings.size());
    s += fmt::format("Besides these, [conformance.md](conformance.md) lists {} defects for extreme magnitudes only, {} "
                     "convention notes (documented behaviour) and {} convention differences (undocumented, the right "
                     "rotation in another representation), none of them ranked here.\n\n",
                     sections["extreme magnitude"], sections["convention note"], sections["convention difference"]);
    s += emit(std::move(f), {c_.in.conformance_command});
    s += "Severity: 5 NaN/Inf, 4 garbage, 3 wrong rotation, 2 wrong branch, 1 lost precision (reports/README.md). Each "
         "reproduce command reruns the representative failure alone with the same seed and prints its evidence. "
         "The CSV has every finding with the laws it fails; details in [conformance.md](conformance.md).\n\n";
    return s;
  }

  // ---------------------------------------------------------------- 7. fits
  static std::string at_text(const json& at) {
    const opt d = number(at, "rotation_deg"), t = number(at, "t");
    if (!d || !t) return dash;
    return fmt::format("{:.4g}°, t = {:.3f}", *d, *t);
  }
  static std::string coefficients(const json& c) {
    std::string s;
    for (const json& x : c) s += std::string(s.empty() ? "" : ", ") + (x.is_string() ? x.get<std::string>() : x.dump());
    return s.empty() ? dash : s;
  }

  std::string fits_section() {
    const json& fits = c_.in.fits;
    std::string s = "## Fits\n\n";
    s += "`orientcheck-fit` fits, in high precision and for the smallest maximum angle error, the engine's polynomial slerp "
         "(polyslerp, the header lib/ uses) and refits the published Blow and Kapoulkine constants. Maxima are verified in MPFR "
         "on a grid with every peak refined (grid-refined); the lower bound is the fit's own stage-1 minimax lower bound "
         "(accuracy/README.md, Fits).\n\n";
    if (const std::string st = text(fits, "settings"); !st.empty()) s += std::string("Settings: ") + one_line(st) + ".\n\n";

    const json& poly = member(fits, "polyslerp");
    TexTable tex{
        "Polynomial slerp (polyslerp) by degree: maximum angle error (rad), grid-refined in MPFR; the fit's lower bound.",
        "tab:polyslerp",
        "rrrrrr",
        {"degree", "terms", "max, $\\le 180^\\circ$", "max, $\\le 90^\\circ$", "lower bound", "approximation study"},
        {}};
    if (poly.is_array() && !poly.empty()) {
      Table t{
          "polyslerp",
          {"degree", "terms", "max (≤ 180°)", "at", "max (≤ 90°)", "lower bound", "max of a ≤ 90° fit", "approximation study"},
          "rrrlrrrr",
          {},
          {"degree", "terms", "full_max", "full_at_rotation_deg", "full_at_t", "le90_max", "lower", "le90_fit_max",
           "approximation_study_max", "coefficients"},
          {}};
      std::string details;
      for (const json& p : poly) {
        const std::string deg = text(p, "degree");
        const json* e = c_.acc.exact(std::string("polyslerp_") + deg);
        t.rows.push_back({deg, text(p, "terms", dash), sci(number(p, "full_max")), at_text(member(p, "full_at")),
                          sci(number(p, "le90_max")), sci(number(p, "lower")), sci(number(p, "le90_fit_max")), max_cell(e)});
        t.csv_rows.push_back({deg, text(p, "terms"), csv_num(number(p, "full_max")),
                              csv_num(number(member(p, "full_at"), "rotation_deg")), csv_num(number(member(p, "full_at"), "t")),
                              csv_num(number(p, "le90_max")), csv_num(number(p, "lower")), csv_num(number(p, "le90_fit_max")),
                              csv_num(max_value(e)), coefficients(member(p, "coefficients"))});
        tex.rows.push_back({tex_escape(deg), tex_escape(text(p, "terms", "--")), tex_sci(number(p, "full_max")),
                            tex_sci(number(p, "le90_max")), tex_sci(number(p, "lower")), tex_sci(max_value(e))});
        details += std::string("- degree ") + deg + ": `" + coefficients(member(p, "coefficients")) + "`\n";
      }
      s += "### Polynomial slerp\n\n";
      s += emit(std::move(t), {c_.in.fits_command, c_.in.accuracy_command});
      s += "rad. The coefficients go into lib/include/orient/polyslerp_coefficients.hpp (full-range fit); \"max of a ≤ 90° fit\" "
           "is a separate fit to rotations ≤ 90° (not in the header), on that range. The last column is the accuracy study's "
           "independent grid-refined maximum of the same method (polyslerp_<degree>).\n\n";
      s += std::string("<details><summary>Coefficients (full-range fit, R = Σ c_ik u^i y^k in (i, k) order)</summary>\n\n") +
           details + "\n</details>\n\n";
      tex_ += render_tex(tex);
    } else {
      s += "The fits file has no polyslerp results.\n\n";
    }

    const json& pub = member(fits, "published");
    if (pub.is_array() && !pub.empty()) {
      Table t{"refits",
              {"method", "range", "published max", "at", "refit max", "at", "improvement", "converged"},
              "llrlrlrl",
              {},
              {"method", "range", "form", "published_max", "published_at_rotation_deg", "published_at_t", "refit_max",
               "refit_at_rotation_deg", "refit_at_t", "refit_lower", "improvement", "converged", "published_coefficients",
               "refit_coefficients"},
              {}};
      TexTable tt{"Published constants against refitted ones: maximum angle error (rad), grid-refined in MPFR.",
                  "tab:refits",
                  "llrrr",
                  {"method", "range", "published", "refit", "improvement"},
                  {}};
      std::string details;
      for (const json& p : pub) {
        const std::string range = text(p, "range") == "le90" ? "≤ 90°" : text(p, "range") == "full" ? "≤ 180°" : text(p, "range");
        const opt imp = number(p, "improvement");
        const json& conv = member(p, "converged");
        const std::string converged = conv.is_boolean() ? (conv.get<bool>() ? "yes" : "**no**") : dash;
        t.rows.push_back({text(p, "method"), range, sci(number(p, "published_max")), at_text(member(p, "published_at")),
                          sci(number(p, "refit_max")), at_text(member(p, "refit_at")),
                          finite(imp) ? fmt::format("{:.3g}×", *imp) : dash, converged});
        t.csv_rows.push_back({text(p, "method"), text(p, "range"), text(p, "form"), csv_num(number(p, "published_max")),
                              csv_num(number(member(p, "published_at"), "rotation_deg")),
                              csv_num(number(member(p, "published_at"), "t")), csv_num(number(p, "refit_max")),
                              csv_num(number(member(p, "refit_at"), "rotation_deg")), csv_num(number(member(p, "refit_at"), "t")),
                              csv_num(number(p, "refit_lower")), csv_num(imp),
                              conv.is_boolean() ? (conv.get<bool>() ? "1" : "0") : "",
                              coefficients(member(p, "published_coefficients")), coefficients(member(p, "refit_coefficients"))});
        tt.rows.push_back({tex_escape(text(p, "method")), text(p, "range") == "le90" ? "$\\le 90^\\circ$" : "$\\le 180^\\circ$",
                           tex_sci(number(p, "published_max")), tex_sci(number(p, "refit_max")),
                           finite(imp) ? fmt::format("${:.3g}\\times$", *imp) : "--"});
        details +=
            fmt::format("- {} ({}, form {}): published `{}` → refit `{}`\n", text(p, "method"), range, text(p, "form", dash),
                        coefficients(member(p, "published_coefficients")), coefficients(member(p, "refit_coefficients")));
      }
      s += "### Published constants vs refitted\n\n";
      s += emit(std::move(t), {c_.in.fits_command});
      s += "rad; improvement = published max / refit max. Both maxima are verified the same way, at the point (rotation, t) "
           "given (also at 1 − t by symmetry).\n\n";
      s += std::string("<details><summary>Coefficients, published and refitted</summary>\n\n") + details + "\n</details>\n\n";
      tex_ += render_tex(tt);
    } else {
      s += "The fits file has no published-vs-refit comparisons.\n\n";
    }
    return s;
  }

  // ---------------------------------------------------------------- 8. speed
  std::string speed_section() {
    const json& ctx = context();
    std::string s = "## Speed measurements\n\n";
    std::string caches;
    for (const json& c : member(ctx, "caches")) {
      caches +=
          std::string(caches.empty() ? "" : ", ") + fmt::format("L{} {} {} KiB", text(c, "level"), text(c, "type"),
                                                                static_cast<long long>(number(c, "size").value_or(0) / 1024));
    }
    if (caches.empty()) caches = text(ctx, "orientcheck_caches", dash) + " (Google Benchmark recorded none)";
    std::string load;
    for (const json& l : member(ctx, "load_avg"))
      load += std::string(load.empty() ? "" : ", ") + fmt::format("{:.2f}", as_number(l).value_or(0));
    const std::string cmd = c_.in.bench_command;
    const auto flag_value = [&cmd](const std::string& flag) -> std::string {
      const std::size_t p = cmd.find(flag + "=");
      if (p == std::string::npos) return "";
      const std::size_t b = p + flag.size() + 1;
      return cmd.substr(b, cmd.find(' ', b) - b);
    };
    const std::string min_time = flag_value("--benchmark_min_time"),
                      interleave = flag_value("--benchmark_enable_random_interleaving");
    s += fmt::format("- CPU: {}, {} CPUs at {} MHz; caches: {}; load average at the start: {}.\n",
                     text(ctx, "orientcheck_cpu", dash), text(ctx, "num_cpus", dash), text(ctx, "mhz_per_cpu", dash), caches,
                     load.empty() ? dash : load);
    s += fmt::format("- Repetitions: {}{}; rows used: {}; minimum time per benchmark: {}.\n",
                     c_.bench.repetitions > 0 ? std::to_string(c_.bench.repetitions) : "1",
                     interleave == "true" ? ", randomly interleaved" : "",
                     c_.bench.from_min ? "the `_min` aggregates (the fastest repetition: load only ever slows a run down)"
                                       : "the plain rows (the fastest, if repeated)",
                     min_time.empty() ? "orientcheck-bench's default (accuracy/bench/README.md)" : min_time + " s");
    s += fmt::format("- Batch: {} triples (p, q, t), seed {}; {}; arc: {}.\n", text(ctx, "orientcheck_batch_size", dash),
                     text(ctx, "orientcheck_seed", dash), text(ctx, "orientcheck_inputs", dash),
                     text(ctx, "orientcheck_arc", dash));
    s += fmt::format(
        "- Google Benchmark's `library_build_type` is \"{}\": that is the installed libbenchmark, not orientcheck; the "
        "timed loop is inline code compiled with orientcheck's flags (`{}`, build type {}).\n",
        text(ctx, "library_build_type", dash), text(ctx, "orientcheck_cxx_flags"), text(ctx, "orientcheck_build_type", dash));
    for (const std::string prec : {"float", "double"}) {
      const opt pc = c_.bench.at("nlerp [per-call]", prec), b = c_.bench.at("nlerp", prec);
      if (finite(pc) && finite(b))
        s += fmt::format(
            "- Per-call overhead in {} (nlerp [per-call] − nlerp, same run): {:.3g} ns — subtract it from a library row "
            "for the library's own cost.\n",
            prec, *pc - *b);
    }
    s += "\nRatios against nlerp are measured in the same run. The machine is shared and noisy: absolute times vary between "
         "runs, ratios and minima much less (accuracy/bench/README.md, Caveats).\n\n";
    Table t{"bench_context", {"key", "value"}, "ll", {}, {"key", "value"}, {}};
    if (ctx.is_object())
      for (auto it = ctx.begin(); it != ctx.end(); ++it) {
        if (it.key().rfind("orientcheck_", 0) != 0) continue;
        const std::string v = it->is_string() ? it->get<std::string>() : it->dump();
        t.rows.push_back({it.key(), v});
        t.csv_rows.push_back({it.key(), v});
      }
    s += "<details><summary>The benchmark's orientcheck_* context keys</summary>\n\n";
    s += emit(std::move(t), {c_.in.bench_command});
    s += "</details>\n";
    return s;
  }

  // ---------------------------------------------------------------- LaTeX
  std::string tex_header() {
    std::string s = "% study.tex -- booktabs tables of the study report (study.md beside it), generated by\n%   " +
                    one_line(c_.in.report_command) + "\n% from the results of\n";
    for (const std::string& c : {c_.in.accuracy_command, c_.in.bench_command, c_.in.fits_command})
      s += std::string("%   ") + one_line(c) + "\n";
    s += "% Do not edit: regenerate. Not a standalone document: \\input it in one that has \\usepackage{booktabs}.\n"
         "% Float maxima are sampled (lower bounds); exact-arithmetic maxima are grid-refined.\n\n";
    std::string body;
    for (const std::string prec : {"float", "double"}) {
      const std::string caption = fmt::format(
          "Angle error (rad) in {}: sampled maximum over all rotations (a lower bound, approximation plus rounding), "
          "exact-arithmetic maximum (grid-refined), targeted search (a lower bound), sampled maximum for rotations "
          "$\\le 90^\\circ$; speed in ns per interpolation and relative to nlerp (same run).",
          prec);
      TexTable t{caption,
                 std::string("tab:accuracy-") + prec,
                 "lrrrrrr",
                 {"method", "max", "exact max", "search", "max $\\le 90^\\circ$", "ns", "$\\times$ nlerp"},
                 {}};
      TexTable series{fmt::format("The long series ({}), as Table~\\ref{{tab:accuracy-{}}}.", tex_escape(fold_summary_), prec),
                      std::string("tab:accuracy-series-") + prec,
                      t.columns,
                      t.head,
                      {}};
      t.rows.push_back({"orient (lib/)"});
      bool lib = false;
      for (const std::string& m : rows_in(prec)) {
        if (is_library(m) && !lib) {
          t.rows.push_back({"third-party libraries"});
          lib = true;
        }
        const json* e = c_.acc.exact(m);
        const opt ev = max_value(e);
        std::string exact = is_library(m) ? "--" : tex_sci(ev);
        if (e && finite(ev)) {
          const opt lo = number(member(*e, "angle_error_max_certified"), "lower"),
                    hi = number(member(*e, "angle_error_max_certified"), "upper");
          if (lo && hi && *lo == 0) exact = tex_prefixed("\\le", hi);
        }
        (folded_.count(m) ? series : t)
            .rows.push_back({tex_escape(m), tex_sci(max_value(c_.acc.rounding(m, prec))), exact,
                             tex_sci(max_value(c_.acc.search(m, prec))), tex_sci(max_value(c_.acc.rounding(m, prec, "le90"))),
                             finite(c_.bench.at(m, prec)) ? fmt::format("${}$", ns_text(c_.bench.at(m, prec))) : "--",
                             tex_ratio(c_.bench.ratio(m, prec))});
      }
      body += render_tex(t);
      if (!series.rows.empty()) body += render_tex(series);
    }
    return s + body;
  }
};

}  // namespace

void write_report(const ReportInputs& in, const std::vector<Plot>& plots) {
  Ctx c{in, index_accuracy(in.accuracy), index_bench(in.bench), scan_methods(), {}};
  for (const acc::Method& m : acc::methods()) c.registry[m.name] = &m;
  Report(c).run(plots);
}

}  // namespace orientcheck::cli
