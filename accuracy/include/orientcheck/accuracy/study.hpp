// orientcheck/accuracy/study.hpp — the studies of the accuracy engine (accuracy/README.md defines
// every metric precisely).
//
// Study "approximation" (grid-refined): a method's error in exact arithmetic depends only on
//   (α, t) — α the rotation angle between p and q — because the method and slerp are both
//   equivariant; the formula is scanned on a dense (α, t) grid in long double (ε = 5.4e-20, far
//   below every error studied), and the largest local maxima are refined by golden-section
//   search in MPFR (134 bits) to 4 significant digits.
// Study "rounding" (sampled, a lower bound): random pairs in float or double — uniform on SO(3)
//   and stratified by α, with adversarial strata near 0 and near 180° and 4D antipodes — each
//   against the reference: exact slerp of the normalized inputs in long double (reference.hpp,
//   componentwise error <= 2.6e-18 proven, ~2e-19 measured: below 0.02 ulp of double); the
//   maximum of each range is then certified: re-evaluated in MPFI, reported as an enclosure.
// Every sample is generated from (seed, sample index) alone and statistics merge exactly
// (stats.hpp), so results do not depend on the thread count or on how the samples are sharded.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <string>
#include <vector>

#include "methods.hpp"
#include "stats.hpp"

namespace orientcheck::accuracy {

/// The tie zone of the short-arc rule, in units of ε_T: where |p·q| ≤ tie_zone_eps·ε_T (unit p,
/// q; rotations within a few ulps of 180°) the inputs do not determine which arc is the short
/// one, so a method may take either and the rounding and search studies (and their certificates)
/// measure it against the nearer of the two. Derivation: the inputs' own rounding, ε_T/2 per
/// component relative, moves p·q by at most ε_T (|δp·q| + |p·δq| ≤ 2·ε_T/2, Cauchy–Schwarz), and
/// the method's own dot product in T (4 products, 3 sums) rounds by at most γ_4 ≈ 2ε_T: the
/// computed sign can be wrong only for |p·q| ≤ 3ε_T, which 4ε_T covers. Used by every tie test
/// (src/sample_reference.hpp's reference and certificate, the all-MPFR path of `orientcheck accuracy --benchmark`).
inline constexpr int tie_zone_eps = 4;

/// True if unit quaternions with dot product `unit_dot` (computed in long double or better from
/// the T inputs) are in the tie zone of T.
template <class T>
inline bool in_tie_zone(long double unit_dot) {
  return std::fabs(unit_dot) <= tie_zone_eps * static_cast<long double>(std::numeric_limits<T>::epsilon());
}

/// The metrics of one method × precision × study × range.
struct Metrics {
  Statistic angle;     // 3D rotation-angle error against exact slerp (rad), after normalization
  Statistic ulp;       // largest component error in ulps of the target format (rounding study)
  Statistic norm;      // | |f| - 1 |
  Statistic velocity;  // | (d angle / dt) / alpha - 1 |, in exact arithmetic (long double twin)
  Statistic endpoint;  // max(angle(f(0), p), angle(f(1), q')) (rad)
  void merge(const Metrics& o) {
    angle.merge(o.angle);
    ulp.merge(o.ulp);
    norm.merge(o.norm);
    velocity.merge(o.velocity);
    endpoint.merge(o.endpoint);
  }
};

struct StudyResult {
  std::string method, precision, study, range;
  std::string bound;     // how the maxima were obtained: "grid-refined", "sampled (lower bound)"
  std::string how;       // the details of that (grid size, refinement, reference)
  std::uint64_t samples = 0;
  Metrics metrics;
  // Grid-refined study only: the refined maximum of the angle error and where it is (alpha and
  // t are doubles: the point reported is exactly the point certified).
  double refined_angle_max = -1;
  double refined_alpha = 0, refined_t = 0;
  // ... and the formula's exact-arithmetic error at that point enclosed in MPFI (certified_*
  // below; certified is false if some branch of the formula could not be decided in intervals).
  // Rounding and search studies: the maximum's angle error re-evaluated in MPFI (certify.hpp):
  // an enclosure. Approximation study: the enclosure of the refined maximum (above).
  // Where a rounding or search maximum is certified, the reported maximum (metrics.angle.max) IS
  // the certified value — the enclosure's midpoint, rounded to double — so no number reported
  // lies outside its own enclosure. The engine's cheap reference (long double for float and
  // double results) agrees with it only to ~1e-3 relative for double results (an angle error
  // of 1e-16 against a reference of 1e-19), which put 538 of 727 committed maxima outside their
  // enclosures; that value is kept in engine_angle_max for the record (-1: none).
  bool certified = false;
  double certified_lower = 0, certified_upper = 0;
  double certified_width = 0;  // the MPFI interval's own width (upper - lower adds the rounding to double)
  double engine_angle_max = -1;
};

/// The two ranges: "full" (rotations up to 180°) and "le90" (rotations <= 90°, |p·q| >= cos 45°).
inline const char* const range_names[2] = {"full", "le90"};

struct RoundingConfig {
  std::uint64_t samples = 100000;  // per method and precision, before sharding
  std::uint64_t seed = 20261213;
  int threads = 1;
  int shard = 0, shards = 1;  // this process computes samples i with i % shards == shard
  bool fma = false;           // T = float only: measure the method's FMA twin ("float+fma")
};

/// The precision label of a run: "float", "float+fma" or "double".
template <class T>
std::string precision_label(const RoundingConfig& c) {
  return std::is_same_v<T, float> ? (c.fma ? "float+fma" : "float") : "double";
}

/// The function a rounding or search run measures (m.in_float_fma when c.fma).
template <class T>
const Interp<T>& measured(const Method& m, const RoundingConfig& c) {
  if constexpr (std::is_same_v<T, float>) return m.in_float_variant(c.fma);
  else return m.in<T>();
}

/// Rounding study of one method in T (float or double): results for "full" and "le90".
template <class T>
std::vector<StudyResult> run_rounding(const Method& m, const RoundingConfig& c);

struct GridConfig {
  int alphas = 256;  // uniform grid in (0, π], plus 40 log-spaced angles in [1e-6, 0.1]
  int ts = 128;      // uniform grid in [0, 1]
  int refine = 6;    // local maxima refined per range
  int threads = 1;
};

/// Approximation-error study of one method (exact arithmetic): results for "full" and "le90".
std::vector<StudyResult> run_approximation(const Method& m, const GridConfig& c);

struct SearchConfig {
  int starts = 8;          // the worst samples of the rounding study to start from
  int evaluations = 4000;  // budget per start
};

/// Targeted search (study 3): from the `starts` worst samples of a rounding run (their indices
/// are recomputed from the seed), hill-climb over neighbouring floats — steps of 1, 4, 16, ...
/// ulps of each of the 9 input components (p, q, t) — to maximize the angle error. Results for
/// "full" (the le90 restriction is not kept during the climb): the largest error found, with
/// its input, and in `how` the rounding study's maximum it grew from.
template <class T>
StudyResult run_search(const Method& m, const RoundingConfig& c, const SearchConfig& s);

/// The angle error of f at (p, q, t) against the rounding study's reference (the long double
/// short-arc slerp, either arc in the tie zone |p.q| <= 4 eps_T); +inf for a NaN or zero result.
template <class T>
double angle_error_at(const Interp<T>& f, const orient::Quat<T>& p, const orient::Quat<T>& q, const T& t);

/// The exact-arithmetic profile of a method (what the study report plots), from its long double
/// twin with p = identity and q = the rotation by alpha about z (the error depends only on
/// (alpha, t): see the approximation study):
///   approximation_angle_error: the 3D angle between f(p, q, t), normalized, and exact slerp;
///   velocity_ratio: (d phi / dt) / alpha, phi the rotation angle from p to f (1 for slerp), by
///     the same central difference as the studies (h = 2^-20; alpha >= 1e-3 rad, else NaN).
/// Both need m.in_long_double (NaN otherwise).
double approximation_angle_error(const Method& m, long double alpha, long double t);
double velocity_ratio(const Method& m, long double alpha, long double t);

/// The largest rotation angle alpha_max in (0, pi] (rad) such that the method's exact-arithmetic
/// angle error stays <= threshold for every alpha <= alpha_max and t in [0, 1], scanned on a
/// grid of `alphas` angles (log-spaced below 0.01 rad, then uniform) by `ts` values of t, each
/// crossing then bisected in alpha to 1e-6 relative (the max over the t grid). 0 if even the
/// smallest angle exceeds it; pi if it never does. A grid scan: a lower-resolution estimate
/// than the grid-refined maxima (reported as such).
double largest_angle_within(const Method& m, double threshold, int alphas = 2048, int ts = 129);

/// The sample of the rounding study with index i: p, q, t in T (exactly what the method gets).
template <class T>
struct Sample {
  orient::Quat<T> p, q;
  T t;
  int stratum;
};
template <class T>
Sample<T> make_sample(std::uint64_t seed, std::uint64_t index);

inline constexpr int strata = 5;
inline const char* const stratum_names[strata] = {"uniform on SO(3)", "alpha near 0 (1e-9 .. 0.1 rad)",
                                                   "alpha near 180 deg (pi - 1e-9 .. pi - 0.1)",
                                                   "4D antipode: q near -p (alpha 1e-9 .. 0.1)", "alpha uniform in (0, pi]"};

}  // namespace orientcheck::accuracy
