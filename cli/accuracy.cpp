// cli/accuracy.cpp — `orientcheck accuracy` and `orientcheck accuracy merge` (accuracy/README.md
// documents the metrics and the JSON schema).
#include "accuracy.hpp"
#include "output_files.hpp"
#include "numeric_options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <mpfr.h>
#include <unistd.h>

#include <boost/version.hpp>

#include <algorithm>
#include <set>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "orientcheck/accuracy/drift.hpp"
#include "orientcheck/accuracy/library_methods.hpp"
#include "orientcheck/accuracy/methods.hpp"
#include "orientcheck/accuracy/reference.hpp"
#include "orientcheck/accuracy/stats.hpp"
#include "orientcheck/accuracy/study.hpp"
#include "orientcheck/backend_list.hpp"
#include "orientcheck/show.hpp"

namespace orientcheck::cli {
namespace {

using json = nlohmann::ordered_json;
namespace acc = orientcheck::accuracy;

constexpr const char* schema_id = "orientcheck-accuracy/1";

struct AccuracyOptions {
  std::vector<std::string> methods;  // empty: all
  std::vector<std::string> precisions{"float", "float+fma", "double"};  // float+fma dropped if the CPU has no FMA
  bool precisions_given = false;
  std::vector<std::string> studies{"approximation", "rounding", "search", "drift"};
  int drift_steps = 1000000;
  bool benchmark = false;
  std::uint64_t samples = 100000;
  std::uint64_t seed = 20261213;
  int threads = 0;  // 0: every core
  std::string shard = "0/1";
  int grid_alphas = 256, grid_ts = 128;
  std::string json_path, csv_path;
};

/// Hex float text (orientcheck::exact, show.hpp: the one printer of exact scalars).
std::string hex(double v) { return orientcheck::exact(v); }
/// A hex float of the state, all of it ("garbage" is an error, not 0).
double from_hex(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) throw std::runtime_error("'" + s + "' is not a number");
  return v;
}

/// A count of the state: a JSON unsigned integer (-5 is an error, not 2^64 - 5).
std::uint64_t count_at(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number_unsigned()) throw std::runtime_error(std::string("\"") + key + "\" is not a count: " + v.dump());
  return v.get<std::uint64_t>();
}

/// The exact state of a Statistic (merge input) and its derived values.
json stat_state(const acc::Statistic& s) {
  json h = json::array();
  for (int i = 0; i < acc::Histogram::bins; ++i)
    if (s.histogram.count[static_cast<std::size_t>(i)] != 0) h.push_back({i, s.histogram.count[static_cast<std::size_t>(i)]});
  return {{"count", s.count},
          {"nan_count", s.nan_count},
          {"max", hex(s.max)},
          {"worst_index", s.worst_index},
          {"worst_input", s.worst_input},
          {"sum", s.sum.to_hex()},
          {"sum_squares", s.sum_squares.to_hex()},
          {"histogram", h}};
}
acc::Statistic stat_from(const json& j) {
  acc::Statistic s;
  s.count = count_at(j, "count");
  s.nan_count = count_at(j, "nan_count");
  s.max = from_hex(j.at("max").get<std::string>());
  s.worst_index = count_at(j, "worst_index");
  s.worst_input = j.at("worst_input").get<std::string>();
  s.sum = acc::ExactSum::from_hex(j.at("sum").get<std::string>());
  s.sum_squares = acc::ExactSum::from_hex(j.at("sum_squares").get<std::string>());
  for (const auto& b : j.at("histogram")) {
    const int i = b.at(0).get<int>();
    if (i < 0 || i >= acc::Histogram::bins) throw std::runtime_error("histogram bin out of range");
    if (!b.at(1).is_number_unsigned()) throw std::runtime_error("a histogram count is not a count: " + b.at(1).dump());
    s.histogram.count[static_cast<std::size_t>(i)] = b.at(1).get<std::uint64_t>();
  }
  return s;
}

json number_or_null(double v, bool present) { return present && std::isfinite(v) ? json(v) : json(nullptr); }

const char* const metric_names[5] = {"angle", "ulp", "norm", "velocity", "endpoint"};
acc::Statistic& metric(acc::Metrics& m, int i) {
  switch (i) {
    case 0: return m.angle;
    case 1: return m.ulp;
    case 2: return m.norm;
    case 3: return m.velocity;
    default: return m.endpoint;
  }
}

json result_json(const acc::StudyResult& r) {
  acc::Metrics m = r.metrics;
  const bool rounding = r.study == "rounding";
  const double angle_max = r.study == "approximation" ? r.refined_angle_max : m.angle.max;
  json j;
  j["method"] = r.method;
  j["precision"] = r.precision;
  j["study"] = r.study;
  j["range"] = r.range;
  j["bound"] = r.bound;
  j["how"] = r.how;
  j["samples"] = r.samples;
  j["angle_error_max"] = m.angle.nan_count > 0 ? json("NaN") : json(angle_max);
  j["angle_error_mean"] = m.angle.mean();
  j["angle_error_rms"] = m.angle.rms();
  j["angle_error_p99"] = m.angle.percentile(0.99);
  j["angle_error_p999"] = m.angle.percentile(0.999);
  j["nan_results"] = m.angle.nan_count;
  j["ulp_max"] = number_or_null(m.ulp.max, rounding && m.ulp.count > 0);
  j["norm_error_max"] = number_or_null(m.norm.max, m.norm.count > 0);
  j["velocity_error_max"] = number_or_null(m.velocity.max, m.velocity.count > 0);
  j["endpoint_error_max"] = number_or_null(m.endpoint.max, m.endpoint.count > 0);
  j["worst_input"] = r.study != "approximation" ? m.angle.worst_input
                                             : "alpha = " + hex(r.refined_alpha) + ", t = " + hex(r.refined_t);
  if (r.study == "approximation") j["grid_angle_error_max"] = m.angle.max;
  if (r.certified) {
    const std::string bits = std::to_string(acc::mpfr_bits<acc::reference_digits>());
    j["angle_error_max_certified"] = {
        {"lower", r.certified_lower},
        {"upper", r.certified_upper},
        {"width", r.certified_width},
        {"how", r.study == "approximation" ? "MPFI enclosure (" + bits + " bits) of the formula's exact-arithmetic error at the refined (alpha, t)"
                : r.study == "search"      ? "MPFI enclosure (" + bits + " bits) of the angle error at the worst input found; angle_error_max is its midpoint"
                                           : "MPFI enclosure (" + bits + " bits) of the worst sample's angle error; angle_error_max is its midpoint"}};
    // The value the engine's cheap reference gave before certification (study.hpp says why it differs).
    if (r.engine_angle_max >= 0) j["angle_error_max_certified"]["engine_reference_value"] = r.engine_angle_max;
  }
  json state;
  for (int i = 0; i < 5; ++i) state[metric_names[i]] = stat_state(metric(m, i));
  if (r.study == "approximation") state["refined"] = {{"max", hex(r.refined_angle_max)}, {"alpha", hex(r.refined_alpha)}, {"t", hex(r.refined_t)}};
  if (r.certified) {
    state["certified"] = {{"lower", hex(r.certified_lower)}, {"upper", hex(r.certified_upper)}, {"width", hex(r.certified_width)}};
    if (r.engine_angle_max >= 0) state["certified"]["engine"] = hex(r.engine_angle_max);
  }
  j["state"] = state;  // exact accumulators: what `orientcheck accuracy merge` adds up
  return j;
}

acc::StudyResult result_from(const json& j) {
  acc::StudyResult r;
  r.method = j.at("method");
  r.precision = j.at("precision");
  r.study = j.at("study");
  r.range = j.at("range");
  r.bound = j.at("bound");
  r.how = j.at("how");
  for (int i = 0; i < 5; ++i) metric(r.metrics, i) = stat_from(j.at("state").at(metric_names[i]));
  r.samples = r.metrics.angle.count + r.metrics.angle.nan_count;
  if (j.at("state").contains("refined")) {
    const json& f = j.at("state").at("refined");
    r.refined_angle_max = from_hex(f.at("max"));
    r.refined_alpha = from_hex(f.at("alpha"));
    r.refined_t = from_hex(f.at("t"));
  }
  if (j.at("state").contains("certified")) {
    r.certified = true;
    r.certified_lower = from_hex(j.at("state").at("certified").at("lower"));
    r.certified_upper = from_hex(j.at("state").at("certified").at("upper"));
    r.certified_width = from_hex(j.at("state").at("certified").at("width"));
    if (j.at("state").at("certified").contains("engine")) r.engine_angle_max = from_hex(j.at("state").at("certified").at("engine"));
    // The reported maximum is the certified value: a file where it lies outside its enclosure
    // is not one this version wrote.
    const double reported = r.metrics.angle.max;
    if (r.study != "approximation" && !(r.certified_lower <= reported && reported <= r.certified_upper))
      throw std::runtime_error(r.method + " " + r.precision + " " + r.study + " " + r.range +
                               ": the maximum lies outside its certified enclosure (a file from before the maximum was the "
                               "certified value: regenerate it)");
  }
  return r;
}

std::string today() {
  // SOURCE_DATE_EPOCH (reproducible-builds convention) pins the date; otherwise today's, to the
  // day, so that two runs of the same day are byte-identical.
  std::time_t now = std::time(nullptr);
  if (const char* e = std::getenv("SOURCE_DATE_EPOCH")) now = static_cast<std::time_t>(std::strtoll(e, nullptr, 10));
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d", std::gmtime(&now));
  return b;
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

/// The command that regenerates these results: every option that changes them, and none that
/// does not (threads, output paths), so that the JSON is the same whatever those are.
std::string canonical_command(const AccuracyOptions& o) {
  const auto join = [](const std::vector<std::string>& v) {
    std::string j;
    for (const auto& x : v) j += (j.empty() ? "" : ",") + x;
    return j;
  };
  return fmt::format("build/bin/orientcheck accuracy --methods '{}' --precision {} --study {} --samples {} --seed {} "
                     "--grid {} --grid-t {} --drift-steps {}{}",
                     o.methods.empty() ? std::string("all") : join(o.methods), join(o.precisions), join(o.studies),
                     o.samples, o.seed, o.grid_alphas, o.grid_ts, o.drift_steps, o.shard == "0/1" ? "" : " --shard " + o.shard);
}

json provenance(const AccuracyOptions& o) {
  return {{"command", canonical_command(o)},
          {"compiler", std::string("g++ ") + __VERSION__},
          {"flags", ORIENTCHECK_CXX_FLAGS},
          {"fma_contraction", {{"float", false}, {"double", false},
                               {"float+fma", acc::fma_supported() ? json(std::string("lib/'s methods compiled again with ") + acc::fma_flags())
                                                                  : json("not measured: no FMA twins on this build or CPU")}}},
          {"reference_digits", acc::reference_digits},
          {"reference_bits", acc::mpfr_bits<acc::reference_digits>()},
          {"cpu", cpu_model()},
          {"libraries", {{"boost", BOOST_LIB_VERSION}, {"mpfr", MPFR_VERSION_STRING}}},
          {"reference", "rounding and search: exact slerp of the normalized inputs, in double for float inputs "
                        "(componentwise error <= (19 + 16t) 2^-53 proven) and in long double for double inputs "
                        "(<= (24 + 23t) 2^-64 proven); "
                        "approximation: long double scan, maxima refined in MPFR (" +
                            std::to_string(acc::mpfr_bits<acc::reference_digits>()) + " bits) and enclosed in MPFI; every reported "
                        "maximum certified by an MPFI enclosure"},
          {"seed", o.seed},
          {"samples", o.samples},
          {"shard", o.shard},
          {"date", today()}};
}


std::string csv_of(const json& results) {
  std::string s =
      "method,precision,study,range,bound,samples,angle_error_max,angle_error_mean,angle_error_rms,angle_error_p999,"
      "ulp_max,norm_error_max,velocity_error_max,endpoint_error_max\n";
  const auto cell = [](const json& v) {
    if (v.is_null()) return std::string();
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
    return fmt::format("{:.6g}", v.get<double>());
  };
  for (const json& r : results) {
    s += fmt::format("{},{},{},{},\"{}\",{},{},{},{},{},{},{},{},{}\n", cell(r["method"]), cell(r["precision"]),
                     cell(r["study"]), cell(r["range"]), cell(r["bound"]), cell(r["samples"]), cell(r["angle_error_max"]),
                     cell(r["angle_error_mean"]), cell(r["angle_error_rms"]), cell(r["angle_error_p999"]),
                     cell(r["ulp_max"]), cell(r["norm_error_max"]), cell(r["velocity_error_max"]),
                     cell(r["endpoint_error_max"]));
  }
  return s;
}

int emit(const AccuracyOptions& o, const json& doc) {
  // Compact: the exact state (histograms of every metric) makes an indented file ~3x larger
  // (16 MB for the default run); the CSV and the study report are the human-readable forms.
  // The JSON and the CSV are committed together (output_files.hpp): a run that cannot write one
  // of them replaces neither, and prints nothing to stdout.
  const std::string text = doc.dump() + "\n";
  const bool to_stdout = o.json_path.empty() || o.json_path == "-";
  OutputSet out("orientcheck accuracy");
  if (!to_stdout) out.add(o.json_path, text);
  if (!o.csv_path.empty()) out.add(o.csv_path, csv_of(doc["results"]));
  if (!out.commit()) return 2;
  if (to_stdout) std::cout << text;
  return 0;
}

/// Study 4: repeated composition of the same small rotation (0.01 rad about (1, 2, 3)) and of a
/// random sequence of them, quaternion versus matrix, renormalized never / every 1, 10, 100
/// steps, in float and double; each curve against the exact MPFR product (drift.hpp).
json run_drift_configs(const AccuracyOptions& o) {
  json out = json::array();
  for (const std::string& prec : o.precisions) {
    if (prec == "float+fma") continue;  // the drift study composes in orient's plain builds only
    for (const bool same : {true, false}) {
      for (const auto rep : {acc::Representation::quaternion, acc::Representation::matrix}) {
        for (const int k : {0, 1, 10, 100}) {
          acc::DriftConfig c;
          // The random sequence's reference is an O(N) MPFR product (1.3 µs per step): capped at 10^5 steps.
          c.max_steps = same ? o.drift_steps : std::min(o.drift_steps, 100000);
          c.renormalize_every = k;
          c.rep = rep;
          c.same_step = same;
          c.seed = o.seed;
          const acc::DriftResult r = prec == "float" ? acc::run_drift_study<float>(c) : acc::run_drift_study<double>(c);
          json pts = json::array();
          for (const auto& p : r.points)
            pts.push_back({{"steps", p.steps},
                           {"norm_or_orthogonality_error", p.norm_or_orthogonality_error},
                           {"determinant_error", std::isfinite(p.determinant_error) ? json(p.determinant_error) : json(nullptr)},
                           {"angle_error", p.angle_error_rad}});
          out.push_back({{"precision", prec},
                         {"representation", rep == acc::Representation::quaternion ? "quaternion" : "matrix"},
                         {"steps", same ? "same rotation 0.01 rad about (1, 2, 3)" : "random axes, 0.01 rad each"},
                         {"renormalize_every", k},
                         {"label", acc::describe(c)},
                         {"reference", r.reference},
                         {"points", pts}});
        }
      }
    }
  }
  return out;
}

/// The error of one sample against a given reference quaternion, as the rounding study does it.
template <class R, class T>
double angle_error_against(const orient::Quat<R>& ref, const orient::Quat<T>& r) {
  const orient::Quat<R> lr{R(r.w), R(r.x), R(r.y), R(r.z)};
  const R n = orient::norm(lr);
  if (!(n > 0)) return std::numeric_limits<double>::infinity();
  return static_cast<double>(orient::angle_between(orient::normalized(ref), orient::Quat<R>(lr / n)));
}

/// --benchmark: the rounding study's core loop (method + reference + angle error) both ways at
/// equal sample count, one thread each: with the cheap reference the engine uses (double for
/// float inputs, long double for double inputs: reference.hpp, with proven bounds),
/// and with an all-MPFR reference (reference.hpp's slerp_reference_mpfr, 134 bits). Prints
/// checked samples per second, the ratio, and both maxima (they must agree to 3 digits).
template <class T>
void benchmark_one(const acc::Method& m, const acc::Interp<T>& f, const std::string& label, std::uint64_t samples,
                   std::uint64_t seed) {
  double max_cheap = 0, max_mpfr = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t i = 0; i < samples; ++i) {
    const auto s = acc::make_sample<T>(seed, i);
    max_cheap = std::max(max_cheap, acc::angle_error_at<T>(f, s.p, s.q, s.t));
  }
  const auto t1 = std::chrono::steady_clock::now();
  for (std::uint64_t i = 0; i < samples; ++i) {
    const auto s = acc::make_sample<T>(seed, i);
    const auto r = f(s.p, s.q, s.t);
    const auto ps = acc::slerp_reference_mpfr<acc::reference_digits>(s.p, s.q, s.t, orient::Path::shortest);
    double e = angle_error_against(ps.value, r);
    // The engine's tie zone (study.hpp, in_tie_zone): either arc counts there.
    const long double d = static_cast<long double>(orient::dot(s.p, s.q)) /
                          (static_cast<long double>(orient::norm(s.p)) * static_cast<long double>(orient::norm(s.q)));
    if (acc::in_tie_zone<T>(d)) {
      const orient::Quat<T> far_end = ps.flipped ? s.q : orient::Quat<T>(-s.q);
      e = std::min(e, angle_error_against(acc::slerp_reference_mpfr<acc::reference_digits>(s.p, far_end, s.t, orient::Path::as_given).value, r));
    }
    max_mpfr = std::max(max_mpfr, e);
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double cheap = static_cast<double>(samples) / std::chrono::duration<double>(t1 - t0).count();
  const double mpfr = static_cast<double>(samples) / std::chrono::duration<double>(t2 - t1).count();
  std::cout << fmt::format("{:<16} {:<9} {:>12.0f} {:>12.0f} {:>8.0f}x   {:.3e}  {:.3e}\n", m.name, label, cheap, mpfr,
                           cheap / mpfr, max_cheap, max_mpfr);
}

int run_benchmark(const AccuracyOptions& o, const std::vector<const acc::Method*>& chosen) {
  std::cout << "benchmark: " << o.samples << " samples per method and precision, seed " << o.seed
            << ", one thread each; samples/s with the engine's reference (double for float, long double for double) and with an all-MPFR "
               "(" << acc::mpfr_bits<acc::reference_digits>() << "-bit) reference\n";
  std::cout << fmt::format("{:<16} {:<9} {:>12} {:>12} {:>9}   {:<10}  {:<10}\n", "method", "type", "engine/s", "mpfr/s",
                           "ratio", "max (eng)", "max (mpfr)");
  for (const acc::Method* m : chosen)
    for (const auto& p : o.precisions) {
      if (p == "float" && m->in_float) benchmark_one<float>(*m, m->in_float, p, o.samples, o.seed);
      if (p == "float+fma" && m->in_float_fma) benchmark_one<float>(*m, m->in_float_fma, p, o.samples, o.seed);
      if (p == "double" && m->in_double) benchmark_one<double>(*m, m->in_double, p, o.samples, o.seed);
    }
  return 0;
}

/// The progress bar on stderr (only when stderr is a terminal): a bar, the step, what runs and
/// the time left, extrapolated from the steps done (steps differ in cost: a rough guide).
class Progress {
 public:
  Progress(std::size_t steps, bool tty) : steps_(std::max<std::size_t>(steps, 1)), tty_(tty), start_(std::chrono::steady_clock::now()) {}
  void next(const std::string& what) {
    if (!tty_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double frac = static_cast<double>(done_) / static_cast<double>(steps_);
    constexpr int width = 24;
    const int filled = static_cast<int>(frac * width);
    const std::string eta = done_ == 0 ? "" : fmt::format(" ~{:.0f}s left", elapsed / frac - elapsed);
    std::cerr << fmt::format("\r[{}{}] {:>3}/{} {:<36.36}{:<14}", std::string(static_cast<std::size_t>(filled), '#'),
                             std::string(static_cast<std::size_t>(width - filled), '.'), done_ + 1, steps_, what, eta)
              << std::flush;
    ++done_;
  }
  ~Progress() {
    if (tty_) std::cerr << "\r" << std::string(90, ' ') << "\r" << std::flush;
  }

 private:
  std::size_t steps_, done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

/// "i/N" exactly (digits, one slash, 0 <= i < N, N < 2^31), or false.
bool parse_shard(const std::string& s, int& i, int& n) {
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == s.size()) return false;
  const auto digits = [](const std::string& d) {
    return !d.empty() && d.size() <= 10 && std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
  if (!digits(a) || !digits(b)) return false;
  const long long li = std::stoll(a), ln = std::stoll(b);
  if (ln < 1 || ln > 2147483647LL || li >= ln) return false;
  i = static_cast<int>(li);
  n = static_cast<int>(ln);
  return true;
}

/// The "methods" section of the accuracy JSON: the method catalogue's metadata of every method
/// measured (accuracy/README.md, "The JSON"), and the name and functions of a library's method.
json methods_json(const std::vector<const acc::Method*>& chosen) {
  json out = json::array();
  for (const acc::Method* m : chosen) {
    json j;
    j["name"] = m->name;
    if (const orientcheck::methods::MethodInfo* info = m->info) {
      j["family"] = std::string(orientcheck::methods::family_info(info->family).id);
      j["degree"] = info->degree;
      j["variant"] = info->variant;
      j["functions"] = info->functions;
      j["formula"] = info->formula;
      j["source"] = info->source;
      j["constants"] = info->constants;
      const auto& t = info->traits;
      j["traits"] = {{"normalizes", t.normalizes}, {"shortest_path", t.shortest_path}, {"exact_slerp", t.exact_slerp},
                     {"symmetric", t.symmetric},   {"monotone", t.monotone},           {"endpoints", t.endpoints},
                     {"linear_blend", t.linear_blend}, {"known_defective", t.known_defective}};
    } else {
      j["family"] = "library";
      j["functions"] = m->functions;
      j["traits"] = {{"normalizes", m->normalizes}, {"shortest_path", m->shortest_path}, {"exact_slerp", m->exact_slerp}};
    }
    out.push_back(std::move(j));
  }
  return out;
}

int run_accuracy(AccuracyOptions o) {
  std::vector<std::string> unknown;
  const auto chosen = acc::select_methods(o.methods, unknown);
  if (!unknown.empty()) {
    std::cerr << "orientcheck accuracy: unknown method '" << unknown[0] << "' (see --list-methods)\n";
    return 2;
  }
  if (!acc::fma_supported()) {
    const auto fma = std::find(o.precisions.begin(), o.precisions.end(), "float+fma");
    if (fma != o.precisions.end() && o.precisions_given) {
      std::cerr << "orientcheck accuracy: float+fma needs the FMA twins, which this build or CPU does not have\n";
      return 2;
    }
    if (fma != o.precisions.end()) o.precisions.erase(fma);
  }
  // The approximation grid keeps three doubles per cell (24 bytes): bounded at 5e7 cells (1.2 GB),
  // 100x the --full grid (1064 x 513 cells), so a typo cannot ask for tens of GB.
  if (std::find(o.studies.begin(), o.studies.end(), "approximation") != o.studies.end()) {
    const std::uint64_t cells = static_cast<std::uint64_t>(o.grid_alphas + 40) * static_cast<std::uint64_t>(o.grid_ts + 1);
    if (cells > 50'000'000u) {
      std::cerr << fmt::format("orientcheck accuracy: --grid {} --grid-t {} is a grid of {} cells ({:.1f} GB); at most 5e7 "
                               "cells (1.2 GB)\n",
                               o.grid_alphas, o.grid_ts, cells, static_cast<double>(cells) * 24 / 1e9);
      return 2;
    }
  }
  int shard = 0, shards = 1;
  if (!parse_shard(o.shard, shard, shards)) {
    std::cerr << "orientcheck accuracy: --shard must be i/N with 0 <= i < N, got '" << o.shard << "'\n";
    return 2;
  }
  if (o.benchmark) return run_benchmark(o, chosen);
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  json results = json::array();
  Progress progress(chosen.size() * o.studies.size(), isatty(2) != 0);
  // The function a precision label measures (empty: the method does not exist there).
  const auto has = [](const acc::Method& m, const std::string& p) {
    return p == "float" ? static_cast<bool>(m.in_float) : p == "float+fma" ? static_cast<bool>(m.in_float_fma) : static_cast<bool>(m.in_double);
  };
  json drift = json::array();
  for (const std::string& study : o.studies) {
    if (study == "drift") {
      progress.next("drift");
      if (shard == 0) drift = run_drift_configs(o);
      continue;
    }
    for (const acc::Method* m : chosen) {
      progress.next(study + " " + m->name);
      if (study == "approximation" && !m->in_long_double) continue;  // a library method: no exact twin
      if (study == "approximation") {
        if (shard != 0) continue;  // the grid study is not sharded: shard 0 computes it
        acc::GridConfig g;
        g.alphas = o.grid_alphas;
        g.ts = o.grid_ts;
        g.threads = threads;
        for (const auto& r : acc::run_approximation(*m, g)) results.push_back(result_json(r));
      } else if (study == "search") {
        if (shard != 0) continue;  // the search starts from the whole sample set: shard 0 runs it
        acc::RoundingConfig c;
        c.samples = std::min<std::uint64_t>(o.samples, 20000);  // the starts come from the first 20000 samples
        c.seed = o.seed;
        acc::SearchConfig sc;
        for (const auto& p : o.precisions) {
          if (!has(*m, p)) continue;
          c.fma = p == "float+fma";
          results.push_back(result_json(p == "double" ? acc::run_search<double>(*m, c, sc) : acc::run_search<float>(*m, c, sc)));
        }
      } else {
        acc::RoundingConfig c;
        c.samples = o.samples;
        c.seed = o.seed;
        c.threads = threads;
        c.shard = shard;
        c.shards = shards;
        for (const auto& p : o.precisions) {
          if (!has(*m, p)) continue;
          c.fma = p == "float+fma";
          const auto rs = p == "double" ? acc::run_rounding<double>(*m, c) : acc::run_rounding<float>(*m, c);
          for (const auto& r : rs) results.push_back(result_json(r));
        }
      }
    }
  }
  json doc;
  doc["schema"] = schema_id;
  doc["provenance"] = provenance(o);
  doc["methods"] = methods_json(chosen);
  doc["results"] = results;
  if (!drift.empty()) doc["drift"] = drift;
  return emit(o, doc);
}

/// A provenance without what differs between the shards of one run (shard, command, date), as an
/// unordered object: two files of one run are equal whatever order their keys were written in.
nlohmann::json run_parameters(json prov) {
  for (const char* k : {"shard", "command", "date"}) prov.erase(k);
  return nlohmann::json::parse(prov.dump());
}

/// The command of a shard without its --shard: the command of the whole run.
std::string without_shard(std::string command) {
  const std::size_t at = command.find(" --shard ");
  if (at == std::string::npos) return command;
  const std::size_t end = command.find(' ', at + 9);
  return command.erase(at, end == std::string::npos ? std::string::npos : end - at);
}

int run_merge(const std::vector<std::string>& files, const AccuracyOptions& o) {
  std::map<std::string, acc::StudyResult> merged;
  std::vector<std::string> order;
  json prov, drift, methods;
  nlohmann::json parameters, method_set;  // unordered: key order is not part of a file's meaning
  std::uint64_t seed = 0;
  // The inputs must be the N distinct shards of one run: same parameters, same N, each i once.
  int shards = 0;
  std::vector<std::string> shard_file;
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::ifstream in(files[k]);
    if (!in) {
      std::cerr << "orientcheck accuracy merge: cannot read " << files[k] << "\n";
      return 2;
    }
    json doc;
    try {
      doc = json::parse(in);
      if (doc.at("schema") != schema_id) throw std::runtime_error("schema is not " + std::string(schema_id));
      const std::uint64_t s = doc.at("provenance").at("seed").get<std::uint64_t>();
      int i = 0, n = 0;
      const std::string shard = doc.at("provenance").at("shard").get<std::string>();
      if (!parse_shard(shard, i, n) || n < 2)
        throw std::runtime_error("is not a shard (its provenance says shard '" + shard + "'; merge takes the i/N outputs of "
                                 "'orientcheck accuracy --shard i/N' with N >= 2)");
      if (k == 0) {
        seed = s;
        prov = doc.at("provenance");
        parameters = run_parameters(prov);
        shards = n;
        shard_file.assign(static_cast<std::size_t>(n), "");
      } else if (s != seed) {
        throw std::runtime_error("seed " + std::to_string(s) + " differs from the first file's " + std::to_string(seed));
      } else if (n != shards) {
        throw std::runtime_error("is shard " + shard + ", but " + files[0] + " is of " + std::to_string(shards) + " shards");
      } else if (run_parameters(doc.at("provenance")) != parameters) {
        throw std::runtime_error("is of another run than " + files[0] + " (its provenance differs beyond shard, command and date)");
      }
      if (!shard_file[static_cast<std::size_t>(i)].empty())
        throw std::runtime_error("is shard " + shard + " again (already given as " + shard_file[static_cast<std::size_t>(i)] + ")");
      shard_file[static_cast<std::size_t>(i)] = files[k];
      if (k == 0) methods = doc.at("methods"), method_set = nlohmann::json::parse(methods.dump());
      else if (nlohmann::json::parse(doc.at("methods").dump()) != method_set) throw std::runtime_error("measured other methods than " + files[0] + " (its \"methods\" differ)");
      if (doc.contains("drift")) {
        if (!drift.is_null()) throw std::runtime_error("has a drift study, and so has an earlier shard (only shard 0 computes it)");
        drift = doc.at("drift");
      }
      std::set<std::string> in_this_file;
      for (const json& r : doc.at("results")) {
        acc::StudyResult x = result_from(r);
        const std::string key = x.method + "|" + x.precision + "|" + x.study + "|" + x.range;
        if (!in_this_file.insert(key).second) throw std::runtime_error("has two results for " + key);
        auto it = merged.find(key);
        if (it == merged.end()) {
          order.push_back(key);
          merged.emplace(key, std::move(x));
        } else {
          it->second.metrics.merge(x.metrics);
          it->second.samples = it->second.metrics.angle.count + it->second.metrics.angle.nan_count;
          // The certificate belongs to the maximum: keep the one of the file the maximum came from
          // (none if that file's maximum was not certified).
          if (it->second.metrics.angle.worst_index == x.metrics.angle.worst_index) {
            it->second.certified = x.certified;
            it->second.certified_lower = x.certified_lower;
            it->second.certified_upper = x.certified_upper;
            it->second.certified_width = x.certified_width;
            it->second.engine_angle_max = x.engine_angle_max;
          }
          if (x.refined_angle_max > it->second.refined_angle_max) {
            it->second.refined_angle_max = x.refined_angle_max;
            it->second.refined_alpha = x.refined_alpha;
            it->second.refined_t = x.refined_t;
          }
        }
      }
    } catch (const std::exception& e) {
      std::cerr << "orientcheck accuracy merge: " << files[k] << ": " << e.what() << "\n";
      return 2;
    }
  }
  std::string missing;
  for (int i = 0; i < shards; ++i)
    if (shard_file[static_cast<std::size_t>(i)].empty()) missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(shards);
  if (!missing.empty()) {
    std::cerr << "orientcheck accuracy merge: shards " << missing << " are missing: the merge of a run takes all of its shards\n";
    return 2;
  }
  json results = json::array();
  for (const auto& key : order) results.push_back(result_json(merged.at(key)));
  json doc;
  doc["schema"] = schema_id;
  // The merge is the whole run: its command is the run's, without --shard (what regenerates it in one go).
  prov["shard"] = "0/1";
  prov["command"] = without_shard(prov.at("command").get<std::string>());
  prov["merged_from"] = std::to_string(shards) + " shards";
  doc["provenance"] = prov;
  doc["methods"] = methods;
  doc["results"] = results;
  if (!drift.is_null()) doc["drift"] = drift;
  return emit(o, doc);
}

}  // namespace

void add_accuracy_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<AccuracyOptions>();
  CLI::App* sub = app.add_subcommand("accuracy", "Measure interpolation methods against high-precision references");
  sub->add_option("--methods", o->methods, "Methods (comma-separated; 'prefix*'; default all)")->delimiter(',');
  sub->add_option("--precision", o->precisions, "float, float+fma (lib/'s methods compiled with FMA contraction), double")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember({"float", "float+fma", "double"}))
      ->each([o](const std::string&) { o->precisions_given = true; });
  sub->add_option("--study", o->studies, "approximation, rounding, search, drift")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember({"approximation", "rounding", "search", "drift"}));
  sub->add_option("--samples", o->samples, "Samples per method and precision (rounding study)")
      ->capture_default_str()
      ->check(whole_number(1, max_samples));
  sub->add_option("--seed", o->seed, "Seed of the samples")->capture_default_str()->check(whole_number(0, UINT64_MAX));
  // At most 1024 threads: each holds its own accumulators (allocated up front), and more threads
  // than that only cost memory on any machine this runs on.
  sub->add_option("--threads", o->threads, "Threads (0: every core, at most 1024); results do not depend on it")
      ->capture_default_str()
      ->check(whole_number(0, 1024));
  sub->add_option("--shard", o->shard, "i/N: compute the i-th of N interleaved parts (merge them with 'merge')")
      ->capture_default_str();
  sub->add_option("--grid", o->grid_alphas, "Uniform angles of the approximation grid")->capture_default_str()->check(whole_number(4, 100000));
  sub->add_option("--grid-t", o->grid_ts, "Steps in t of the approximation grid")->capture_default_str()->check(whole_number(2, 100000));
  sub->add_option("--drift-steps", o->drift_steps, "Largest N of the drift study")->capture_default_str()->check(whole_number(1, 100000000));
  sub->add_option("--json", o->json_path, "JSON output file (default: stdout)");
  sub->add_option("--csv", o->csv_path, "CSV output file");
  sub->add_flag("--benchmark", o->benchmark,
                "Time the rounding study's loop with the engine's cheap reference and with an all-MPFR one");
  auto list = std::make_shared<bool>(false);
  sub->add_flag("--list-methods", *list, "List the methods and exit");
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* merge = sub->add_subcommand("merge", "Merge shard outputs exactly (counts, maxima, sums, histograms)");
  merge->add_option("files", *files, "JSON files from 'orientcheck accuracy --shard i/N'")->required()->check(CLI::ExistingFile);
  merge->add_option("--json", o->json_path, "JSON output file (default: stdout)");
  merge->add_option("--csv", o->csv_path, "CSV output file");
  merge->callback([o, files, &exit_code] { exit_code = run_merge(*files, *o); });
  sub->callback([o, &exit_code, list, sub] {
    acc::add_library_methods(third_party_catalogues(), acc::LibraryPaths::shortest_only);
    if (sub->got_subcommand("merge")) return;
    if (*list) {
      for (const auto& m : orientcheck::accuracy::methods()) std::cout << m.name << "  " << m.functions << "\n";
      exit_code = 0;
      return;
    }
    exit_code = run_accuracy(*o);
  });
}

}  // namespace orientcheck::cli
