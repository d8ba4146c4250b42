// The search study (study.hpp, run_search): a hill climb in ulp steps from the worst rounding samples.
#include "sample_reference.hpp"

namespace orientcheck::accuracy {

using namespace study_detail;

template <class T>
double angle_error_at(const Interp<T>& f, const Q<T>& p, const Q<T>& q, const T& t) {
  const Q<T> r = f(p, q, t);
  if (!finite(r)) return std::numeric_limits<double>::infinity();
  const Q<LD> lr = lift(r);
  if (!(orient::norm(lr) > 0)) return std::numeric_limits<double>::infinity();
  return static_cast<double>(angle_to_unit<RefScalar<T>>(nearer_reference(p, q, t, r).value, r));
}

template <class T>
T step_ulps(T v, int k) {
  const T dir = k > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
  for (int i = 0; i < (k > 0 ? k : -k); ++i) v = std::nextafter(v, dir);
  return v;
}

template <class T>
StudyResult run_search(const Method& m, const RoundingConfig& c, const SearchConfig& sc) {
  const Interp<T>& f = measured<T>(m, c);
  // The worst starting samples: rank the rounding study's samples by angle error.
  std::vector<std::pair<double, std::uint64_t>> ranked;
  for (std::uint64_t i = static_cast<std::uint64_t>(c.shard); i < c.samples; i += static_cast<std::uint64_t>(c.shards)) {
    const Sample<T> s = make_sample<T>(c.seed, i);
    ranked.push_back({angle_error_at<T>(f, s.p, s.q, s.t), i});
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  if (ranked.size() > static_cast<std::size_t>(sc.starts)) ranked.resize(static_cast<std::size_t>(sc.starts));
  StudyResult out;
  out.method = m.name;
  out.precision = precision_label<T>(c);
  out.study = "search";
  out.range = "full";
  out.bound = "targeted search (lower bound)";
  const double start_max = ranked.empty() ? 0 : ranked.front().first;
  std::uint64_t evaluations = 0;
  std::array<T, 9> overall_best{};
  double overall = -1;
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    const Sample<T> s0 = make_sample<T>(c.seed, ranked[k].second);
    std::array<T, 9> x{s0.p.w, s0.p.x, s0.p.y, s0.p.z, s0.q.w, s0.q.x, s0.q.y, s0.q.z, s0.t};
    // Neighbouring floats of a rounded unit quaternion stay rounded unit quaternions only if
    // their norm stays within rounding of 1: steps that take |p| or |q| more than 2 eps from 1
    // (a correctly rounded unit quaternion is within eps of it) are not taken.
    const auto unit_enough = [](const std::array<T, 9>& v, std::size_t o) {
      const LD n = std::sqrt(static_cast<LD>(v[o]) * v[o] + static_cast<LD>(v[o + 1]) * v[o + 1] +
                             static_cast<LD>(v[o + 2]) * v[o + 2] + static_cast<LD>(v[o + 3]) * v[o + 3]);
      return std::fabs(n - 1) <= 2 * static_cast<LD>(std::numeric_limits<T>::epsilon());
    };
    const auto eval = [&](const std::array<T, 9>& v) {
      ++evaluations;
      if (!(v[8] >= T(0) && v[8] <= T(1)) || !unit_enough(v, 0) || !unit_enough(v, 4)) return -1.0;
      return angle_error_at<T>(f, Q<T>{v[0], v[1], v[2], v[3]}, Q<T>{v[4], v[5], v[6], v[7]}, v[8]);
    };
    double best = eval(x);
    int used = 1;
    bool improved = true;
    while (improved && used < sc.evaluations) {
      improved = false;
      for (int coord = 0; coord < 9 && used < sc.evaluations; ++coord) {
        for (int step : {1, -1, 4, -4, 16, -16, 64, -64, 256, -256}) {
          std::array<T, 9> y = x;
          y[static_cast<std::size_t>(coord)] = step_ulps(y[static_cast<std::size_t>(coord)], step);
          const double e = eval(y);
          ++used;
          if (e > best) {
            best = e;
            x = y;
            improved = true;
            break;
          }
        }
      }
    }
    const auto describe = [&] {
      return "p = " + hex(Q<T>{x[0], x[1], x[2], x[3]}) + ", q = " + hex(Q<T>{x[4], x[5], x[6], x[7]}) + ", t = " + hex(x[8]);
    };
    out.metrics.angle.add(best, k, describe);
    if (best > overall) {
      overall = best;
      overall_best = x;
    }
  }
  if (overall >= 0 && std::isfinite(overall)) {
    const auto& x = overall_best;
    certify_at<T>(f, Q<T>{x[0], x[1], x[2], x[3]}, Q<T>{x[4], x[5], x[6], x[7]}, x[8], out);
  }
  out.samples = out.metrics.angle.count + out.metrics.angle.nan_count;  // the starts (evaluations are in `how`)
  // The growth compares like with like: the search's and the rounding study's maxima by the same
  // (engine) reference, before certification.
  const double found = out.engine_angle_max >= 0 ? out.engine_angle_max : out.metrics.angle.max;
  out.how = std::to_string(evaluations) + " evaluations: hill-climb in ulp steps (1..256) of the 9 inputs from the " + std::to_string(ranked.size()) +
            " worst of " + std::to_string(c.samples) + " rounding samples, " + std::to_string(sc.evaluations) +
            " evaluations each, inputs kept unit to 2 eps; the rounding study's maximum was " + hex(start_max) +
            (start_max > 0 && found > 0 ? ", grown by a factor " + std::to_string(found / start_max) : "");
  return out;
}

template double angle_error_at<float>(const Interp<float>&, const Q<float>&, const Q<float>&, const float&);
template double angle_error_at<double>(const Interp<double>&, const Q<double>&, const Q<double>&, const double&);
template StudyResult run_search<float>(const Method&, const RoundingConfig&, const SearchConfig&);
template StudyResult run_search<double>(const Method&, const RoundingConfig&, const SearchConfig&);

}  // namespace orientcheck::accuracy
