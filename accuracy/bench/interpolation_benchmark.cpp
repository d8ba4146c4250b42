// build/bin/orientcheck-bench — throughput of every interpolation method, in ns per interpolation
// (Google Benchmark; what is timed, how, and the JSON fields: accuracy/bench/README.md).
//
// One benchmark per (method, precision), named "<method>/<precision>":
//   - orient's methods (the accuracy registry, accuracy::methods()): the method's Batch<T> over a
//     fixed batch of N = 4096 inputs per iteration: one std::function call per batch, the formula
//     inlined in the loop (methods.hpp);
//   - the third-party libraries' interpolators ("<library>.<name>", as the adapters expose them,
//     properties/backends/<lib>.hpp): their Interp<T> called once per element (they have no batch
//     form), which adds one std::function call and the adapter's conversions per interpolation;
//   - "nlerp [per-call]" and "slerp [per-call]": orient's nlerp and slerp timed the same per-call
//     way as the libraries, so the per-call overhead is measured in the same run.
// ns_per_interp = CPU time per iteration / N (Google Benchmark's rates use CPU time).
//
// Options of our own, taken out of argv before benchmark::Initialize sees the rest:
//   --methods=a,b,c*   the methods (exact names or prefix*, as accuracy::select_methods; default all)
//   --short-arc        flip q to -q where p·q < 0 before timing (default: pairs as generated)
//   --list-methods     print the method names and exit
// and a default --benchmark_min_time of 0.05 s per benchmark unless the command line gives one.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <orient/quat.hpp>

#include "orientcheck/accuracy/methods.hpp"

#if ORIENTCHECK_BENCH_HAVE_BACKENDS
#include "orientcheck/backend_list.hpp"
#include "orientcheck/accuracy/library_methods.hpp"
#endif

#ifndef ORIENTCHECK_BENCH_COMPILER
#define ORIENTCHECK_BENCH_COMPILER "unknown"
#endif
#ifndef ORIENTCHECK_BENCH_CXX_FLAGS
#define ORIENTCHECK_BENCH_CXX_FLAGS "unknown"
#endif
#ifndef ORIENTCHECK_BENCH_BUILD_TYPE
#define ORIENTCHECK_BENCH_BUILD_TYPE "unknown"
#endif
#ifndef ORIENTCHECK_BENCH_BENCHMARK_VERSION
#define ORIENTCHECK_BENCH_BENCHMARK_VERSION "unknown"
#endif

namespace {

namespace acc = orientcheck::accuracy;
using orient::Quat;

/// The batch: N input triples per benchmark iteration. 4096 triples are 208 KiB in float and
/// 416 KiB in double (p, q, t, out), beyond L1 and within L2 of common x86 cores.
constexpr std::size_t batch_size = 4096;
/// The seed of the inputs' std::mt19937_64 (the inputs are generated once, before any timing).
constexpr std::uint64_t input_seed = 20240611;
/// The default --benchmark_min_time (seconds per benchmark) when the command line sets none.
constexpr const char* default_min_time = "0.05";

template <class T>
struct Inputs {
  std::vector<Quat<T>> p, q;
  std::vector<T> t;
};

struct AllInputs {
  Inputs<float> f;
  Inputs<double> d;
  std::size_t negative_dots = 0;  // pairs with p·q < 0 (in double) as generated
};

/// p and q uniform on S^3 (four independent standard normals, normalized: uniform unit
/// quaternions, i.e. uniform rotations), t uniform in [0, 1); generated in double from one
/// mt19937_64, the float batch rounded from the same values. With short_arc, q is negated where
/// p·q < 0, so every pair is already on the short arc.
AllInputs make_inputs(bool short_arc) {
  std::mt19937_64 rng(input_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const auto random_unit = [&] {
    for (;;) {
      const Quat<double> r{normal(rng), normal(rng), normal(rng), normal(rng)};
      const double n = norm(r);
      if (n > 1e-6) return Quat<double>{r.w / n, r.x / n, r.y / n, r.z / n};
    }
  };
  AllInputs in;
  for (std::size_t i = 0; i < batch_size; ++i) {
    const Quat<double> p = random_unit();
    Quat<double> q = random_unit();
    const double t = uniform(rng);
    if (dot(p, q) < 0) {
      ++in.negative_dots;
      if (short_arc) q = -q;
    }
    in.d.p.push_back(p);
    in.d.q.push_back(q);
    in.d.t.push_back(t);
    in.f.p.push_back(Quat<float>{static_cast<float>(p.w), static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
    in.f.q.push_back(Quat<float>{static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)});
    in.f.t.push_back(static_cast<float>(t));
  }
  return in;
}

/// The counters every benchmark reports. Google Benchmark's Finish() turns a counter with
/// kIsIterationInvariantRate | kInvert into 1 / (value · iterations / cpu_seconds), so the value
/// N · 1e-9 gives cpu_seconds · 1e9 / (N · iterations): nanoseconds per interpolation.
void set_counters(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(batch_size));
  state.counters["ns_per_interp"] = benchmark::Counter(static_cast<double>(batch_size) * 1e-9,
                                                       benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// orient's method through its batch form: one std::function call per iteration.
template <class T>
void time_batch(benchmark::State& state, const acc::Batch<T>& batch, const Inputs<T>& in) {
  std::vector<Quat<T>> out(batch_size);
  const std::span<const Quat<T>> p(in.p), q(in.q);
  const std::span<const T> t(in.t);
  const std::span<Quat<T>> o(out);
  for (auto _ : state) {
    batch(p, q, t, o);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}

/// A method through its Interp<T>: one std::function call per interpolation.
template <class T>
void time_per_call(benchmark::State& state, const acc::Interp<T>& interp, const Inputs<T>& in) {
  std::vector<Quat<T>> out(batch_size);
  for (auto _ : state) {
    for (std::size_t i = 0; i < batch_size; ++i) out[i] = interp(in.p[i], in.q[i], in.t[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  set_counters(state);
}


/// The CPU's model name (/proc/cpuinfo), for the JSON context: Google Benchmark 1.7 records the
/// number of CPUs and their clock, not the model.
std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) return line.substr(line.find(':') + 2);
  return "unknown";
}

/// The data cache sizes as glibc reports them (sysconf, from CPUID): Google Benchmark reads
/// them from /sys/devices/system/cpu/cpu0/cache, which some virtual machines do not have (its
/// "caches" is then empty).
std::string cache_sizes() {
  std::ostringstream s;
  const std::pair<const char*, int> levels[] = {
      {"L1d", _SC_LEVEL1_DCACHE_SIZE}, {"L2", _SC_LEVEL2_CACHE_SIZE}, {"L3", _SC_LEVEL3_CACHE_SIZE}};
  for (const auto& [level, name] : levels) {
    const long bytes = sysconf(name);
    if (bytes > 0) s << (s.tellp() > 0 ? ", " : "") << level << " " << bytes / 1024 << " KiB";
  }
  return s.tellp() > 0 ? s.str() : "unknown";
}

std::vector<std::string> split_commas(std::string_view s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? s.size() : comma;
    if (end > start) out.emplace_back(s.substr(start, end - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

/// With --benchmark_repetitions=K, Google Benchmark adds _mean, _median, _stddev and _cv rows;
/// add _min: on a shared machine a burst of load only ever slows a repetition down, so the
/// fastest repetition is the best estimate of the method's own cost.
void add_min_statistic(benchmark::internal::Benchmark* b) {
  b->ComputeStatistics("min", [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); });
}

template <class T>
void register_method(const acc::Method& m, const char* precision, const Inputs<T>& in) {
  const acc::Interp<T>& interp = m.in<T>();
  const acc::Batch<T>& batch = [&]() -> const acc::Batch<T>& {
    if constexpr (std::is_same_v<T, float>) return m.batch_float;
    else return m.batch_double;
  }();
  if (batch) {
    add_min_statistic(benchmark::RegisterBenchmark((m.name + "/" + precision).c_str(),
                                                   [&batch, &in](benchmark::State& s) { time_batch<T>(s, batch, in); }));
  } else if (interp) {
    // A library method: per call. Its label says so, and which path it takes.
    add_min_statistic(benchmark::RegisterBenchmark((m.name + "/" + precision).c_str(),
                                                   [&interp, &in, as_given = !m.shortest_path](benchmark::State& s) {
                                                     time_per_call<T>(s, interp, in);
                                                     s.SetLabel(as_given ? "per-call, as-given path" : "per-call");
                                                   }));
  }
  // orient's nlerp and slerp again through their Interp<T>: the per-call overhead, same run.
  if (batch && interp && !m.library && (m.name == "nlerp" || m.name == "slerp")) {
    add_min_statistic(benchmark::RegisterBenchmark((m.name + " [per-call]/" + precision).c_str(),
                                                   [&interp, &in](benchmark::State& s) {
                                                     time_per_call<T>(s, interp, in);
                                                     s.SetLabel("per-call");
                                                   }));
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Our own options first; everything else goes to Google Benchmark.
  std::vector<std::string> names;
  bool short_arc = false, list = false, min_time_given = false, methods_given = false;
  std::vector<char*> args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (starts_with(a, "--methods=")) {
      methods_given = true;
      for (std::string& n : split_commas(a.substr(10))) names.push_back(std::move(n));
    } else if (a == "--methods") {
      if (i + 1 >= argc) {
        std::cerr << "orientcheck-bench: --methods needs a value (--methods=a,b,c*)\n";
        return 2;
      }
      methods_given = true;
      for (std::string& n : split_commas(argv[++i])) names.push_back(std::move(n));
    } else if (a == "--short-arc") {
      short_arc = true;
    } else if (a == "--list-methods") {
      list = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << "orientcheck-bench: ns per interpolation of every method (accuracy/bench/README.md)\n"
                   "  --methods=a,b,c*   methods to time: exact names or prefix* (default all; --list-methods)\n"
                   "  --short-arc        negate q where p.q < 0 before timing (default: pairs as generated)\n"
                   "  --list-methods     print the method names and exit\n"
                   "  default --benchmark_min_time="
                << default_min_time << " (seconds per benchmark); Google Benchmark's own flags:\n";
      args.push_back(argv[i]);
    } else {
      if (starts_with(a, "--benchmark_min_time")) min_time_given = true;
      args.push_back(argv[i]);
    }
  }
  std::string min_time_flag = std::string("--benchmark_min_time=") + default_min_time;
  if (methods_given && names.empty()) {
    std::cerr << "orientcheck-bench: --methods needs at least one name (--methods=a,b,c*)\n";
    return 2;
  }
  if (!min_time_given) args.push_back(min_time_flag.data());

#if ORIENTCHECK_BENCH_HAVE_BACKENDS
  // The libraries' interpolators, the as-given ones too: their speed is as real.
  acc::add_library_methods(orientcheck::third_party_catalogues(), acc::LibraryPaths::all);
#endif
  if (list) {
    for (const acc::Method& m : acc::methods()) std::cout << m.name << "  " << m.functions << "\n";
    return 0;
  }
  std::vector<std::string> unknown;
  const std::vector<const acc::Method*> chosen = acc::select_methods(names, unknown);
  if (!unknown.empty()) {
    std::cerr << "orientcheck-bench: unknown method '" << unknown[0] << "' (see --list-methods)\n";
    return 2;
  }

  // Generated once, before anything is timed; the benchmarks refer to them.
  static const AllInputs inputs = make_inputs(short_arc);
  for (const acc::Method* m : chosen) {
    register_method<float>(*m, "float", inputs.f);
    register_method<double>(*m, "double", inputs.d);
  }

  int bench_argc = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&bench_argc, args.data());
  if (benchmark::ReportUnrecognizedArguments(bench_argc, args.data())) return 2;

  std::ostringstream inputs_note;
  inputs_note << "p, q: 4 std::normal_distribution<double> draws from std::mt19937_64(seed), normalized (uniform "
                 "rotations); t: std::uniform_real_distribution<double>(0, 1); float inputs rounded from the "
                 "doubles; "
              << inputs.negative_dots << " of " << batch_size << " pairs have p.q < 0 as generated";
  // The command that regenerates this output, with the output file's name only (a report that
  // prints it sits beside the file).
  std::string command = "build/bin/orientcheck-bench";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    const std::string out_flag = "--benchmark_out=";
    if (a.rfind(out_flag, 0) == 0) a = out_flag + std::filesystem::path(a.substr(out_flag.size())).filename().string();
    command += " " + a;
  }
  benchmark::AddCustomContext("orientcheck_command", command);
  benchmark::AddCustomContext("orientcheck_cpu", cpu_model());
  benchmark::AddCustomContext("orientcheck_caches", cache_sizes() + " (glibc sysconf)");
  benchmark::AddCustomContext("orientcheck_compiler", ORIENTCHECK_BENCH_COMPILER);
  benchmark::AddCustomContext("orientcheck_cxx_flags", ORIENTCHECK_BENCH_CXX_FLAGS);
  benchmark::AddCustomContext("orientcheck_build_type", ORIENTCHECK_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext("orientcheck_benchmark_version", ORIENTCHECK_BENCH_BENCHMARK_VERSION);
  benchmark::AddCustomContext("orientcheck_batch_size", std::to_string(batch_size));
  benchmark::AddCustomContext("orientcheck_seed", std::to_string(input_seed));
  benchmark::AddCustomContext("orientcheck_inputs", inputs_note.str());
  benchmark::AddCustomContext("orientcheck_arc", short_arc ? "short (q negated where p.q < 0)" : "as generated");
  benchmark::AddCustomContext("orientcheck_ns_per_interp", "cpu_time per iteration / batch size, in ns");

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
