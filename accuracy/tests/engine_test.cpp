// Tests of the engine core: exact statistics, the metrics on hand-computed cases, the grid
// refinement against a closed form, and determinism across thread counts and shards.
// CTest label: accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <orient/axis_angle.hpp>

#include "orientcheck/accuracy/methods.hpp"
#include "orientcheck/accuracy/stats.hpp"
#include "orientcheck/accuracy/study.hpp"

namespace {

using namespace orientcheck::accuracy;

const Method& method(const std::string& name) {
  for (const Method& m : methods())
    if (m.name == name) return m;
  throw std::runtime_error("no method " + name);
}

TEST(ExactSum, IsIndependentOfOrderAndExact) {
  // 1 + 2^-80 + (-...) cannot be represented in a double, but the fixed-point sum keeps it:
  // adding 1e-300 a million times and then 1 gives the same bits as 1 then the tiny values.
  ExactSum a, b;
  a.add(1.0);
  for (int i = 0; i < 1000; ++i) a.add(std::ldexp(1.0, -80));
  for (int i = 0; i < 1000; ++i) b.add(std::ldexp(1.0, -80));
  b.add(1.0);
  EXPECT_TRUE(a == b);
  // 1000 · 2^-80 = 1000 · 8.27e-25: the sum is 1 + 8.27e-22, which rounds to 1 in double but is
  // kept exactly: subtracting is not possible, so check via a sum of only the tiny terms.
  ExactSum tiny;
  for (int i = 0; i < 1000; ++i) tiny.add(std::ldexp(1.0, -80));
  EXPECT_EQ(tiny.value(), 1000 * std::ldexp(1.0, -80));
  ExactSum sub;
  sub.add(std::numeric_limits<double>::denorm_min());
  sub.add(std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(sub.value(), 2 * std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(ExactSum::from_hex(a.to_hex()) == a);
}

TEST(Statistic, MergeEqualsSingleAndKeepsTheFirstWorstInput) {
  Statistic whole, left, right;
  for (int i = 0; i < 100; ++i) {
    const double v = (i % 7 == 3) ? 5.0 : 0.001 * i;  // the maximum 5 occurs at i = 3, 10, 17, ...
    const auto d = [i] { return std::to_string(i); };
    whole.add(v, static_cast<std::uint64_t>(i), d);
    (i % 2 ? left : right).add(v, static_cast<std::uint64_t>(i), d);
  }
  Statistic merged = left;
  merged.merge(right);
  EXPECT_EQ(merged.max, whole.max);
  EXPECT_EQ(merged.worst_input, "3");
  EXPECT_EQ(whole.worst_input, "3");
  EXPECT_TRUE(merged.sum == whole.sum);
  EXPECT_EQ(merged.histogram.count, whole.histogram.count);
  EXPECT_EQ(merged.mean(), whole.mean());
}

TEST(Statistic, NaNIsCountedAndIsTheWorst) {
  Statistic s;
  s.add(1e-3, 0, [] { return "a"; });
  s.add(std::numeric_limits<double>::quiet_NaN(), 1, [] { return "b"; });
  s.add(2e-3, 2, [] { return "c"; });
  EXPECT_EQ(s.nan_count, 1u);
  EXPECT_EQ(s.count, 2u);
  EXPECT_EQ(s.worst_input, "b");
  EXPECT_TRUE(std::isinf(s.max));
  EXPECT_DOUBLE_EQ(s.mean(), 1.5e-3);  // the NaN is not averaged
}

TEST(Statistic, PercentileIsAnUpperBoundWithinOneBin) {
  Statistic s;
  for (int i = 1; i <= 1000; ++i) s.add(i * 1e-6, static_cast<std::uint64_t>(i), [] { return ""; });
  const double p99 = s.percentile(0.99);  // true value 9.9e-4
  EXPECT_GE(p99, 9.9e-4);
  EXPECT_LE(p99, 9.9e-4 * std::pow(10.0, 1.0 / Histogram::per_decade));  // one bin: factor 1.122
}

// nlerp at the 180° rotation (4D angle 90°): angle from p is 2 atan2(t, 1 − t) against π t; the
// error is largest where 2/(t² + (1 − t)²) = π, t* = (1 − sqrt(4/π − 1))/2, value 0.142028...
TEST(Approximation, NlerpMaximumMatchesTheClosedForm) {
  GridConfig g;
  g.alphas = 64;
  g.ts = 64;
  g.refine = 3;
  const auto rs = run_approximation(method("nlerp"), g);
  const double pi = std::numbers::pi;
  const double ts = (1 - std::sqrt(4 / pi - 1)) / 2;
  const double want = pi * ts - 2 * std::atan2(ts, 1 - ts);
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[0].range, "full");
  // Golden section converges to ~1e-13 in t; the value is flat there: 1e-9 relative is generous.
  EXPECT_NEAR(rs[0].refined_angle_max, want, 1e-9 * want);
  // The error is symmetric in t <-> 1 - t: either maximum; the location is determined only to
  // about sqrt(the value's precision).
  EXPECT_NEAR(std::min(rs[0].refined_t, 1 - rs[0].refined_t), ts, 1e-5);
  EXPECT_NEAR(rs[0].refined_alpha, pi, 1e-6);
  EXPECT_GE(rs[0].refined_angle_max, rs[0].metrics.angle.max);  // refinement never lowers the grid max
  // The refined maximum is certified: an MPFI enclosure of the formula's exact error at the
  // reported point, containing the MPFR value; its width is the interval arithmetic's (~1e-39),
  // so the enclosure decides every digit of a double.
  ASSERT_TRUE(rs[0].certified);
  EXPECT_LE(rs[0].certified_lower, rs[0].refined_angle_max);
  EXPECT_GE(rs[0].certified_upper, rs[0].refined_angle_max);
  EXPECT_LT(rs[0].certified_width, 1e-30);
  EXPECT_NEAR(rs[0].certified_lower, want, 1e-9 * want);
  // le90: the largest error is at α = 90° (4D angle 45°): smaller than the full range's.
  EXPECT_LT(rs[1].refined_angle_max, want);
}

TEST(Approximation, ExactSlerpHasNoApproximationError) {
  GridConfig g;
  g.alphas = 32;
  g.ts = 16;
  const auto rs = run_approximation(method("slerp"), g);
  // Long double rounding only: a few ε_ld (5.4e-20) per evaluation on angles up to π.
  EXPECT_LT(rs[0].refined_angle_max, 1e-17);
}

TEST(Rounding, SameResultsForAnyThreadCountAndShards) {
  RoundingConfig one;
  one.samples = 2000;
  one.threads = 1;
  RoundingConfig two = one;
  two.threads = 2;
  const auto a = run_rounding<float>(method("kapoulkine_k1"), one);
  const auto b = run_rounding<float>(method("kapoulkine_k1"), two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].metrics.angle.max, b[k].metrics.angle.max);
    EXPECT_EQ(a[k].metrics.angle.worst_input, b[k].metrics.angle.worst_input);
    EXPECT_TRUE(a[k].metrics.angle.sum == b[k].metrics.angle.sum);
    EXPECT_EQ(a[k].metrics.ulp.histogram.count, b[k].metrics.ulp.histogram.count);
  }
  // Three shards merged = the single run.
  Metrics merged[2];
  for (int sh = 0; sh < 3; ++sh) {
    RoundingConfig c = one;
    c.shard = sh;
    c.shards = 3;
    const auto part = run_rounding<float>(method("kapoulkine_k1"), c);
    for (int k = 0; k < 2; ++k) merged[k].merge(part[static_cast<std::size_t>(k)].metrics);
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(merged[k].angle.max, a[static_cast<std::size_t>(k)].metrics.angle.max);
    EXPECT_TRUE(merged[k].angle.sum == a[static_cast<std::size_t>(k)].metrics.angle.sum);
    EXPECT_EQ(merged[k].angle.count, a[static_cast<std::size_t>(k)].metrics.angle.count);
  }
}

TEST(Rounding, SlerpInFloatIsWithinAFewUlps) {
  RoundingConfig c;
  c.samples = 5000;
  const auto rs = run_rounding<float>(method("slerp"), c);
  // orient's robust slerp: components to a few ulps at unit scale; 8 ulps is the core's own
  // unit-test bound for slerp.
  EXPECT_LE(rs[0].metrics.ulp.max, 8);
  EXPECT_GT(rs[0].metrics.ulp.max, 0.1);  // and it does round: the metric is not identically 0
  EXPECT_LE(rs[0].metrics.norm.max, 4 * std::numeric_limits<float>::epsilon());
  EXPECT_EQ(rs[0].metrics.angle.nan_count, 0u);
  // The sample count covers both ranges: le90 is a subset.
  EXPECT_EQ(rs[0].samples, 5000u);
  EXPECT_LT(rs[1].samples, 5000u);
}

TEST(Rounding, LerpNormErrorIsItsExactArithmeticShortfall) {
  // lerp at t = 1/2 of a rotation by α has norm cos(α/4); over random pairs the largest shortfall
  // is near α = 180°: 1 − cos(π/4) = 0.2929, reached within the sampled t and α (lower bound).
  RoundingConfig c;
  c.samples = 5000;
  const auto rs = run_rounding<double>(method("lerp"), c);
  EXPECT_LE(rs[0].metrics.norm.max, 1 - std::cos(std::numbers::pi / 4) + 1e-12);
  EXPECT_GT(rs[0].metrics.norm.max, 0.25);
}

TEST(Approximation, EveryMethodOfLibIsCertifiedAtItsRefinedMaximum) {
  // No formula of lib/ branches on a comparison MPFI cannot decide at its refined maximum (an
  // undecidable one would leave the maximum uncertified, not crash: certify_refined evaluates
  // in a child process).
  GridConfig g;
  g.alphas = 16;
  g.ts = 8;
  g.refine = 1;
  for (const Method& m : methods()) {
    if (m.library || !m.in_mpi) continue;
    const auto rs = run_approximation(m, g);
    for (const auto& r : rs) {
      if (r.refined_angle_max <= 0) continue;  // an exact slerp: no maximum to certify
      EXPECT_TRUE(r.certified) << m.name << " " << r.range;
      EXPECT_LE(r.certified_lower, r.refined_angle_max) << m.name;
      EXPECT_GE(r.certified_upper, r.refined_angle_max) << m.name;
    }
  }
}

TEST(Fma, TwinsAreContractedBuildsOfTheSameFormulas) {
  if (!fma_supported()) GTEST_SKIP() << "this CPU has no FMA: the float+fma twins are not used";
  // Every method of lib/ has a twin; on random inputs the twin agrees with the plain float build
  // to a few ulps (the same formula, fewer roundings) but not always to the bit: if it did on
  // every sample the contraction flags would not have reached the twins' code.
  int methods_with_differences = 0;
  for (const Method& m : methods()) {
    if (m.library) continue;
    ASSERT_TRUE(static_cast<bool>(m.in_float_fma)) << m.name;
    int differ = 0;
    for (std::uint64_t i = 0; i < 2000; ++i) {
      const Sample<float> s = make_sample<float>(1, i);
      const orient::Quat<float> a = m.in_float(s.p, s.q, s.t), b = m.in_float_fma(s.p, s.q, s.t);
      if (a.w != b.w || a.x != b.x || a.y != b.y || a.z != b.z) ++differ;
      // 64 ulps at unit scale: far above the few roundings a contraction removes, far below any
      // formula difference (the approximations differ from slerp by >= 1e-7 rad). Not in the tie
      // zone |p.q| <= 4 eps (rotations within ulps of 180 degrees): there the sign of the rounded
      // dot picks the arc, and a contraction may flip it (the engine accepts either arc there).
      const double d = orient::dot(orient::Quat<double>{s.p.w, s.p.x, s.p.y, s.p.z}, orient::Quat<double>{s.q.w, s.q.x, s.q.y, s.q.z});
      if (std::isfinite(a.w) && m.name != "slide46_literal" && std::fabs(d) > 4.0 * static_cast<double>(std::numeric_limits<float>::epsilon())) {
        EXPECT_LE(orient::norm(orient::Quat<float>(a - b)), 64 * std::numeric_limits<float>::epsilon()) << m.name << " sample " << i;
      }
    }
    if (differ > 0) ++methods_with_differences;
  }
  EXPECT_GT(methods_with_differences, 40);
  RoundingConfig c;
  c.samples = 500;
  c.fma = true;
  const auto rs = run_rounding<float>(method("nlerp"), c);
  EXPECT_EQ(rs[0].precision, "float+fma");
}

TEST(Search, TheLargestErrorFoundIsCertified) {
  RoundingConfig c;
  c.samples = 2000;
  SearchConfig sc;
  sc.starts = 2;
  sc.evaluations = 200;
  const StudyResult r = run_search<float>(method("slerp"), c, sc);
  ASSERT_TRUE(r.certified);
  EXPECT_LE(r.certified_lower, r.metrics.angle.max * (1 + 1e-6));  // the search's value is long double based
  EXPECT_GE(r.certified_upper * (1 + 1e-6), r.metrics.angle.max);
}

TEST(Profile, VelocityIsConstantForSlerpAndFasterInTheMiddleForNlerp) {
  // slerp sweeps the angle uniformly: ratio 1 to the central difference's noise (5e-11 at
  // alpha >= 1e-3, see run_rounding); nlerp at alpha = 180 deg moves fastest in the middle. By
  // hand: p = 1, q = k are 90 deg apart in 4D; the chord (1 - t) p + t q is at the 4D angle
  // psi = atan(t / (1 - t)) from p, psi' = 1 / ((1 - t)^2 + t^2) = 2 at t = 1/2, and the 3D angle
  // is phi = 2 psi: phi' = 4 against alpha = pi, a ratio 4/pi = 1.273 (central difference to 1e-9).
  for (const long double t : {0.1L, 0.5L, 0.9L}) EXPECT_NEAR(velocity_ratio(method("slerp"), 2.0L, t), 1.0, 1e-9);
  EXPECT_NEAR(velocity_ratio(method("nlerp"), 3.141592653589793238L, 0.5L), 4 / std::numbers::pi, 1e-9);
  EXPECT_LT(velocity_ratio(method("nlerp"), 3.141592653589793238L, 0.05L), 1.0);  // slower near the keys
  EXPECT_TRUE(std::isnan(velocity_ratio(method("nlerp"), 1e-4L, 0.5L)));       // below the measured range
}

TEST(Profile, LargestAngleWithinAThreshold) {
  // Exact slerp never exceeds any threshold: pi. nlerp's error is increasing in alpha with its
  // maximum 0.14223 rad at 180 deg (the closed form above): a threshold just above it gives pi,
  // one just below gives an angle a little under pi, and smaller thresholds smaller angles.
  EXPECT_EQ(largest_angle_within(method("slerp"), 1e-12, 256, 33), std::numbers::pi);
  EXPECT_EQ(largest_angle_within(method("nlerp"), 0.1423, 256, 65), std::numbers::pi);
  const double a1 = largest_angle_within(method("nlerp"), 0.14, 256, 65);
  const double a2 = largest_angle_within(method("nlerp"), 0.01, 256, 65);
  EXPECT_GT(a1, 2.9);
  EXPECT_LT(a1, std::numbers::pi);
  EXPECT_LT(a2, a1);
  // At the returned angle the error is within the threshold, a little beyond it is not.
  double worst = 0;
  for (int j = 0; j <= 64; ++j) worst = std::max(worst, approximation_angle_error(method("nlerp"), a2, j / 64.0L));
  EXPECT_LE(worst, 0.01);
  double beyond = 0;
  for (int j = 0; j <= 64; ++j) beyond = std::max(beyond, approximation_angle_error(method("nlerp"), a2 * 1.001, j / 64.0L));
  EXPECT_GT(beyond, 0.01);
}

TEST(Samples, AreReproducibleFromSeedAndIndexAlone) {
  const auto a = make_sample<double>(7, 12345), b = make_sample<double>(7, 12345), c = make_sample<double>(8, 12345);
  EXPECT_EQ(a.p.w, b.p.w);
  EXPECT_EQ(a.t, b.t);
  EXPECT_NE(a.p.w, c.p.w);
  EXPECT_EQ(a.stratum, static_cast<int>(12345 % strata));
}

}  // namespace
