// Tests of accuracy/include/orientcheck/accuracy/fast_angle.hpp: rotation_angle_between_units
// against the MPFR angle 4·atan2(|a − b'|, |a + b'|) (134 bits) on unit pairs whose angles span
// 1e-20 to π, in double and long double, within the proven relative bound; exact and
// degenerate cases. (Its speed is measured by `orientcheck accuracy --benchmark`, not here.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <orient/quat.hpp>
#include <orientcheck/accuracy/fast_angle.hpp>
#include <orientcheck/accuracy/reference.hpp>

namespace {

using namespace orientcheck::accuracy;
using orient::Quat;
using LD = long double;
using M = Mpfr<40>;  // 134 bits: its rounding (2^-134) is 2^-70 of long double's u

template <class R>
std::string show(const Quat<R>& a, const Quat<R>& b) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "a=(%La, %La, %La, %La) b=(%La, %La, %La, %La)", static_cast<LD>(a.w), static_cast<LD>(a.x),
                static_cast<LD>(a.y), static_cast<LD>(a.z), static_cast<LD>(b.w), static_cast<LD>(b.x), static_cast<LD>(b.y),
                static_cast<LD>(b.z));
  return buf;
}

/// The definition on the given (exact) inputs: 4·atan2(min, max) of |a − b|, |a + b|, in MPFR.
template <class R>
M truth_angle(const Quat<R>& a, const Quat<R>& b) {
  const M A[4] = {M(a.w), M(a.x), M(a.y), M(a.z)}, B[4] = {M(b.w), M(b.x), M(b.y), M(b.z)};
  M dd(0), ee(0);
  for (int i = 0; i < 4; ++i) {
    const M d = A[i] - B[i], e = A[i] + B[i];  // exact at 134 bits (inputs have ≤ 64 bits)
    dd += d * d;
    ee += e * e;
  }
  const M lo = dd < ee ? dd : ee, hi = dd < ee ? ee : dd;
  return M(4 * atan2(sqrt(lo), sqrt(hi)));
}

/// Unit pairs (a, b) with the 3D angle between them log-uniform in [1e-20, π], in five kinds:
///   0 generic: a uniform, b = a·r(θ), θ log-uniform in [1e-20, π] (rounding makes the actual
///     angle ≥ ~ulp for tiny θ; the truth is taken on the rounded inputs);
///   1 sparse: a with two zero components, b = a plus a tiny (1e-20 .. 1e-3) value in one of
///     them: genuinely tiny angles in every type;
///   2 near π: θ = π − log-uniform in [1e-20, 0.1] (|a − b'| ≈ |a + b'|: the sign choice);
///   3 uniform: θ uniform in [0, π];
///   4 around the series threshold x = 1/16: θ within ±2% of 4·asin(1/16).
/// b's sign is random (the nearer sign must be found), and b is rounded from long double.
template <class R>
struct PairGen {
  std::mt19937_64 rng;
  explicit PairGen(std::uint64_t seed) : rng(seed) {}
  double uni() { return std::ldexp(static_cast<double>(rng() >> 11), -53); }
  double log_uniform(double lo, double hi) { return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uni()); }
  Quat<LD> unit_ld() {
    std::normal_distribution<double> n;
    return orient::normalized(Quat<LD>{static_cast<LD>(n(rng)), static_cast<LD>(n(rng)), static_cast<LD>(n(rng)), static_cast<LD>(n(rng))});
  }
  static Quat<R> round(const Quat<LD>& q) { return {static_cast<R>(q.w), static_cast<R>(q.x), static_cast<R>(q.y), static_cast<R>(q.z)}; }
  std::pair<Quat<R>, Quat<R>> next(int kind) {
    const Quat<LD> a = unit_ld();
    Quat<LD> b;
    const double pi = 3.141592653589793;
    if (kind == 1) {
      const LD c = std::cos(static_cast<LD>(uni()) * 3), s = std::sin(static_cast<LD>(uni()) * 3);
      const Quat<R> ar = round(Quat<LD>{c, s, 0, 0});
      Quat<R> br = ar;
      const R tiny = static_cast<R>(log_uniform(1e-20, 1e-3) * (rng() % 2 ? 1 : -1));
      if (rng() % 2) br.y = tiny;
      else br.z = tiny;
      if (rng() % 2) br = -br;
      return {ar, br};
    }
    const double theta = kind == 0   ? log_uniform(1e-20, pi)
                         : kind == 2 ? pi - log_uniform(1e-20, 0.1)
                         : kind == 3 ? pi * uni()
                                     : 4 * std::asin(0.0625) * (0.98 + 0.04 * uni());
    const Quat<LD> axis = unit_ld();
    const LD n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    const LD h = static_cast<LD>(theta) / 2;
    b = a * Quat<LD>{std::cos(h), std::sin(h) * axis.x / n, std::sin(h) * axis.y / n, std::sin(h) * axis.z / n};
    if (rng() % 2) b = -b;
    return {round(a), round(b)};
  }
};

template <class R>
void check_against_mpfr(std::uint64_t seed, const char* type) {
  PairGen<R> gen(seed);
  const R bound = rotation_angle_relative_bound<R>;
  const R u = std::is_same_v<R, double> ? R(0x1p-53) : R(0x1p-64L);
  double worst = 0, worst_series = 0, worst_atan2 = 0, smallest = 1;
  int series = 0, zero = 0;
  std::string worst_case;
  const int count = 30000;
  for (int i = 0; i < count; ++i) {
    const auto [a, b] = gen.next(i % 5);
    const R got = rotation_angle_between_units(a, b);
    const M truth = truth_angle(a, b);
    if (truth == 0) {
      ASSERT_EQ(got, R(0)) << show(a, b);
      ++zero;
      continue;
    }
    const double rel = static_cast<double>(abs(M(M(got) - truth)) / truth);
    ASSERT_LE(rel, static_cast<double>(bound) * (1 + 1e-6)) << show(a, b) << " got " << static_cast<double>(got);
    const double in_u = rel / static_cast<double>(u);
    const bool on_series = truth <= M(4) * asin(M(1) / 16);
    (on_series ? worst_series : worst_atan2) = std::max(on_series ? worst_series : worst_atan2, in_u);
    series += on_series;
    smallest = std::min(smallest, static_cast<double>(truth));
    if (in_u > worst) worst = in_u, worst_case = show(a, b);
  }
  std::printf("[%s] fast angle vs MPFR-134 4*atan2 over %d pairs (angles %.2e .. pi, %d on the series path, %d exactly 0): "
              "max relative error %.3f u (series path %.3f u, atan2 path %.3f u; bound %.0f u = %.3e); worst at %s\n",
              type, count, smallest, series, zero, worst, worst_series, worst_atan2, static_cast<double>(bound / u),
              static_cast<double>(bound), worst_case.c_str());
  ::testing::Test::RecordProperty(std::string(type) + "_fast_angle_max_relative_u", std::to_string(worst));
  EXPECT_LE(smallest, 1e-19);       // the tiny angles were really tested
  EXPECT_GE(series, count / 4);     // both paths are exercised
  EXPECT_GE(count - series, count / 4);
  EXPECT_GE(worst / static_cast<double>(bound / u), 1e-3);  // the bound is not absurdly loose
}

TEST(FastAngle, DoubleWithinTheProvenRelativeBound) { check_against_mpfr<double>(31, "double"); }
TEST(FastAngle, LongDoubleWithinTheProvenRelativeBound) { check_against_mpfr<LD>(32, "long double"); }

TEST(FastAngle, ExactAndDegenerateCases) {
  // q and −q are the same rotation: angle 0 exactly; the nearer sign of b is used.
  const Quat<double> a{0.5, 0.5, 0.5, 0.5};
  EXPECT_EQ(rotation_angle_between_units(a, a), 0.0);
  EXPECT_EQ(rotation_angle_between_units(a, -a), 0.0);
  // 90° about z: a = 1, b = (cos π/4, 0, 0, sin π/4) rounded; the truth on the rounded input.
  const Quat<double> one{1, 0, 0, 0}, b{0.7071067811865476, 0, 0, 0.7071067811865476};
  const M t90 = truth_angle(one, b);
  EXPECT_LE(abs(M(M(rotation_angle_between_units(one, b)) - t90)), M(rotation_angle_relative_bound<double>) * t90);
  EXPECT_LE(abs(M(M(rotation_angle_between_units(one, Quat<double>(-b))) - t90)), M(rotation_angle_relative_bound<double>) * t90);
  // 180°: a = 1, b = i: D = E, θ = π (to the bound), either sign.
  const double pi_got = rotation_angle_between_units(one, Quat<double>{0, 1, 0, 0});
  EXPECT_NEAR(pi_got, 3.141592653589793, 4 * rotation_angle_relative_bound<double>);
  // Tiny: b = (1, 1e-20, 0, 0), θ = 4·atan2(1e-20, 2 + …) ≈ 2e-20, to relative 10u.
  const Quat<double> tiny{1, 1e-20, 0, 0};
  const M tt = truth_angle(one, tiny);
  EXPECT_LE(abs(M(M(rotation_angle_between_units(one, tiny)) - tt)), M(rotation_angle_relative_bound<double>) * tt);
  // NaN in, NaN out.
  EXPECT_TRUE(std::isnan(rotation_angle_between_units(one, Quat<double>{std::nan(""), 0, 0, 0})));
  EXPECT_TRUE(std::isnan(rotation_angle_between_units(Quat<LD>{1, 0, 0, 0}, Quat<LD>{INFINITY, 0, 0, 0})));
}

TEST(FastAngle, AgreesWithOrientAngleBetween) {
  // The same definition as orient::angle_between (long double): on unit double pairs the two
  // agree to within both evaluation errors (orient's: a few ulps of long double).
  PairGen<double> gen(41);
  for (int i = 0; i < 5000; ++i) {
    const auto [a, b] = gen.next(i % 5);
    const Quat<LD> la{a.w, a.x, a.y, a.z}, lb{b.w, b.x, b.y, b.z};
    const LD o = orient::angle_between(la, lb);
    const double f = rotation_angle_between_units(a, b);
    ASSERT_LE(std::fabs(static_cast<LD>(f) - o), static_cast<LD>(rotation_angle_relative_bound<double>) * o + 64 * 0x1p-64L * o)
        << show(a, b);
  }
}

}  // namespace
