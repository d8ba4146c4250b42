// Tests of accuracy/include/orientcheck/accuracy/reference.hpp: hand-computed cases, the
// proven bound of the cheap (long double) reference against MPFR on random and adversarial
// inputs, the assumptions of that bound (libm accuracy, exact minors), the MPFR reference
// against a higher precision and against orient::slerp, MPFI containment, the double
// reference for float inputs (slerp_reference_d) within its proven bound and the libm
// assumption of that bound, and why Boost 1.74's cpp_bin_float is not one of the reference
// backends.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <orient/interpolate.hpp>
#include <orientcheck/accuracy/certify.hpp>
#include <orientcheck/accuracy/reference.hpp>

namespace {

using namespace orientcheck::accuracy;
using orient::Path;
using orient::Quat;
using LD = long double;

/// The truth for comparisons: the MPFR reference at 336 bits. Its own proven error,
/// 47·2^-336 ≈ 3e-100, is 10^-82 of the long double bound being tested.
using Truth = Mpfr<100>;
constexpr LD u = ld_unit_roundoff;

Truth lift(LD x) { return Truth(x); }

template <class F>
std::string show(const Quat<F>& p, const Quat<F>& q, F t, Path path) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "p=(%a, %a, %a, %a) q=(%a, %a, %a, %a) t=%a %s", static_cast<double>(p.w),
                static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z), static_cast<double>(q.w),
                static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z), static_cast<double>(t),
                path == Path::shortest ? "shortest" : "as_given");
  return buf;
}

// ---- inputs: random and adversarial ------------------------------------------------------

template <class F>
struct Case {
  Quat<F> p, q;
  F t;
  Path path;
};

/// Deterministic input generator (fixed seed: a failure reproduces; the inputs print as hex).
template <class F>
class Inputs {
 public:
  explicit Inputs(std::uint64_t seed) : rng_(seed) {}

  double uniform() { return std::ldexp(static_cast<double>(rng_() >> 11), -53); }  // [0, 1)

  /// A uniformly distributed unit quaternion, rounded to F (so unit only to F's rounding).
  Quat<F> unit() {
    std::normal_distribution<double> n;
    const Quat<LD> g{static_cast<LD>(n(rng_)), static_cast<LD>(n(rng_)), static_cast<LD>(n(rng_)), static_cast<LD>(n(rng_))};
    const Quat<LD> h = orient::normalized(g);
    return {static_cast<F>(h.w), static_cast<F>(h.x), static_cast<F>(h.y), static_cast<F>(h.z)};
  }

  /// t: half uniform in [0, 1), half from values at and next to the endpoints.
  F t() {
    if (rng_() % 2 == 0) return static_cast<F>(uniform());
    const F one = F(1);
    const F special[] = {F(0), F(1), F(0.5), std::nextafter(one, F(0)), std::nextafter(F(0), one),
                         std::ldexp(one, -40), F(1) - std::ldexp(one, -20), std::ldexp(one, -10)};
    return special[rng_() % 8];
  }

  Path path() { return rng_() % 2 == 0 ? Path::shortest : Path::as_given; }

  /// One adversarial (p, q): the 12 kinds below, chosen by k.
  Case<F> adversarial(int k) {
    Quat<F> p = unit(), q;
    const int e = 5 + static_cast<int>(rng_() % 26);  // tiny offsets 10^-5 .. 10^-30
    const F tiny = static_cast<F>(std::pow(10.0, -e) * (rng_() % 2 ? 1 : -1));
    switch (k % 12) {
      case 0:  // Ω ≈ 10^-e: one component of p zeroed, the same component of q tiny
        p.z = F(0);
        q = p;
        q.z = tiny;
        break;
      case 1:  // Ω ~ ulp: components of q a few ulps from p's
        q = p;
        for (int i = 0; i < 1 + static_cast<int>(rng_() % 4); ++i) q.x = std::nextafter(q.x, F(2));
        q.w = std::nextafter(q.w, F(-2));
        break;
      case 2:  // q = p rescaled by 1 + 2^-20 and rounded: nearly parallel, Ω at rounding level
        q = {static_cast<F>(p.w * F(1.00000095367431640625)), static_cast<F>(p.x * F(1.00000095367431640625)),
             static_cast<F>(p.y * F(1.00000095367431640625)), static_cast<F>(p.z * F(1.00000095367431640625))};
        break;
      case 3:  // exactly parallel (S = 0 exactly, the defined Ω = 0 case) with another norm
        q = F(2) * p;
        break;
      case 4:  // exactly antipodal: Ω = π as given (the defined great circle through i·p̂)
        q = -p;
        break;
      case 5:  // near antipodal: −(case 0)
        p.z = F(0);
        q = -p;
        q.z = tiny;
        break;
      case 6:  // Ω = π/2 exactly: q = i·p, p·q = 0 in exact arithmetic
        q = {F(-p.x), p.w, F(-p.z), p.y};
        break;
      case 7:  // Ω = π/2 ± 10^-e: p·q of either sign far below rounding (the exact sign test)
        p = {F(1), F(0), F(0), F(0)};
        q = {tiny, F(1), F(0.25), F(0)};
        break;
      case 8:  // i·p plus a tiny multiple of p: |p·q| ~ 10^-e with a random sign
        q = {static_cast<F>(-p.x + tiny * p.w), static_cast<F>(p.w + tiny * p.x), static_cast<F>(-p.z + tiny * p.y),
             static_cast<F>(p.y + tiny * p.z)};
        break;
      case 9:  // not unit: p scaled by 3, q by 1e-5
        q = unit();
        p = F(3) * p;
        q = F(1e-5) * q;
        break;
      case 10:  // extreme scales: components near the ends of the exponent range
        q = unit();
        if constexpr (std::is_same_v<F, double>) {
          p = std::ldexp(1.0, -600) * p;  // products leave the FMA path's range: binary128 path
          q.y = 1e-310;                   // a subnormal component
        } else {
          p = std::ldexp(1.0f, -60) * p;
          q.y = 1e-40f;  // subnormal float
        }
        break;
      default:  // a random pair
        q = unit();
        break;
    }
    return {p, q, t(), path()};
  }

  Case<F> random() { return {unit(), unit(), t(), path()}; }

 private:
  std::mt19937_64 rng_;
};

template <class F>
std::vector<Case<F>> cases(std::uint64_t seed, int random_count, int adversarial_count) {
  Inputs<F> in(seed);
  std::vector<Case<F>> out;
  for (int i = 0; i < random_count; ++i) out.push_back(in.random());
  for (int i = 0; i < adversarial_count; ++i) out.push_back(in.adversarial(i));
  return out;
}

Truth max_dev(const Quat<LD>& a, const Quat<Truth>& b) {
  const Truth d[4] = {abs(Truth(lift(a.w) - b.w)), abs(Truth(lift(a.x) - b.x)), abs(Truth(lift(a.y) - b.y)),
                      abs(Truth(lift(a.z) - b.z))};
  Truth m = d[0];
  for (const Truth& x : d)
    if (x > m) m = x;
  return m;
}
template <unsigned D>
Truth max_dev(const Quat<Mpfr<D>>& a, const Quat<Truth>& b) {
  const Truth d[4] = {abs(Truth(Truth(a.w) - b.w)), abs(Truth(Truth(a.x) - b.x)), abs(Truth(Truth(a.y) - b.y)),
                      abs(Truth(Truth(a.z) - b.z))};
  Truth m = d[0];
  for (const Truth& x : d)
    if (x > m) m = x;
  return m;
}

// ---- hand-computed cases -----------------------------------------------------------------

// cos(π/8) = √(2+√2)/2, sin(π/8) = √(2−√2)/2: closed forms by square roots only, independent of
// any sine or cosine routine.
Truth cos_pi_8() { return Truth(sqrt(Truth(2) + sqrt(Truth(2))) / 2); }
Truth sin_pi_8() { return Truth(sqrt(Truth(2) - sqrt(Truth(2))) / 2); }
Truth truth_pi() { return boost::math::constants::pi<Truth>(); }

TEST(ReferenceHandComputed, NinetyDegreesAboutZAtOneHalfIsFortyFiveDegrees) {
  // q = (c, 0, 0, c) with c the double nearest 1/√2: not unit, but w = z exactly, so
  // q̂ = (1, 0, 0, 1)/√2 exactly, a 90° rotation about z, Ω = π/4. At t = ½ the exact slerp is
  // the 45° rotation (cos π/8, 0, 0, sin π/8).
  const Quat<double> p{1, 0, 0, 0}, q{0.7071067811865476, 0, 0, 0.7071067811865476};
  const auto s = slerp_reference(p, q, 0.5, Path::shortest);
  const LD bound = cheap_reference_bound(0.5L);  // 35.5u: the proven bound at t = ½
  EXPECT_LE(abs(Truth(lift(s.value.w) - cos_pi_8())), lift(bound));
  EXPECT_EQ(s.value.x, 0.0L);  // zero components stay exactly zero (0·anything + 0)
  EXPECT_EQ(s.value.y, 0.0L);
  EXPECT_LE(abs(Truth(lift(s.value.z) - sin_pi_8())), lift(bound));
  // Ω = π/4 to the proven relative 16u; the derived 3D quantities: speed π/2, 45° at t = ½.
  const Truth quarter_pi = truth_pi() / 4;
  EXPECT_LE(abs(Truth(lift(s.omega) - quarter_pi)), lift(cheap_omega_relative_bound) * quarter_pi);
  EXPECT_LE(abs(Truth(lift(s.rotation_speed()) - 2 * quarter_pi)), lift(cheap_omega_relative_bound) * 2 * quarter_pi);
  // traveled_angle adds one rounding (17u), rotation_angle_from_p the same here (tΩ ≤ π/2).
  EXPECT_LE(abs(Truth(lift(s.traveled_angle(0.5L)) - quarter_pi)), 17 * lift(u) * quarter_pi);
  EXPECT_LE(abs(Truth(lift(s.rotation_angle_from_p(0.5L)) - quarter_pi)), 17 * lift(u) * quarter_pi);
  EXPECT_FALSE(s.flipped);
  EXPECT_FALSE(s.antipodal);

  // The MPFR reference at 134 bits, to its own proven bound 35.5·2^-134.
  const auto h = slerp_reference_mpfr<40>(p, q, 0.5, Path::shortest);
  const Truth hb = Truth(mpfr_reference_bound<40>(Mpfr<40>(0.5)));
  EXPECT_LE(abs(Truth(Truth(h.value.w) - cos_pi_8())), hb);
  EXPECT_LE(abs(Truth(Truth(h.value.z) - sin_pi_8())), hb);
  EXPECT_EQ(h.value.x, 0);
  // Derived quantities in MPFR: Ω = π/4, 3D speed π/2, 45° at t = ½ (relative 17·2^-134).
  const Truth rel = 17 * ldexp(Truth(1), -134);
  EXPECT_LE(abs(Truth(Truth(h.rotation_speed()) - truth_pi() / 2)), rel * truth_pi() / 2);
  EXPECT_LE(abs(Truth(Truth(h.traveled_angle(Mpfr<40>(0.5))) - truth_pi() / 4)), rel * truth_pi() / 4);
  EXPECT_LE(abs(Truth(Truth(h.rotation_angle_from_p(Mpfr<40>(0.5))) - truth_pi() / 4)), rel * truth_pi() / 4);

  // The same case in float: (c, 0, 0, c) with c = 0.70710677f also has w = z exactly.
  const auto f = slerp_reference(Quat<float>{1, 0, 0, 0}, Quat<float>{0.70710677f, 0, 0, 0.70710677f}, 0.5f, Path::shortest);
  EXPECT_LE(abs(Truth(lift(f.value.w) - cos_pi_8())), lift(bound));
  EXPECT_LE(abs(Truth(lift(f.value.z) - sin_pi_8())), lift(bound));

  // Endpoints: t = 0 gives p̂ = p exactly (θ = 0: cos 0 = 1, sin 0 = 0); t = 1 gives q̂ = (1, 0, 0, 1)/√2.
  const auto s0 = slerp_reference(p, q, 0.0, Path::shortest);
  EXPECT_EQ(s0.value.w, 1.0L);
  EXPECT_EQ(s0.value.z, 0.0L);
  const auto s1 = slerp_reference(p, q, 1.0, Path::shortest);
  const Truth r2 = sqrt(Truth(2)) / 2;
  EXPECT_LE(abs(Truth(lift(s1.value.w) - r2)), lift(cheap_reference_bound(1)));
  EXPECT_LE(abs(Truth(lift(s1.value.z) - r2)), lift(cheap_reference_bound(1)));
}

TEST(ReferenceHandComputed, PathChoiceAndTheLongArc) {
  // q = −(c, 0, 0, c): the same rotation. Shortest path flips it back: the 45° result again.
  const Quat<double> p{1, 0, 0, 0}, q{-0.7071067811865476, 0, 0, -0.7071067811865476};
  const LD bound = cheap_reference_bound(0.5L);
  const auto s = slerp_reference(p, q, 0.5, Path::shortest);
  EXPECT_TRUE(s.flipped);
  EXPECT_LE(abs(Truth(lift(s.value.w) - cos_pi_8())), lift(bound));
  EXPECT_LE(abs(Truth(lift(s.value.z) - sin_pi_8())), lift(bound));
  // As given: Ω = 3π/4 (cos Ω = −1/√2), û = (0, 0, 0, −1), so s(½) = (cos 3π/8, 0, 0, −sin 3π/8)
  // = (sin π/8, 0, 0, −cos π/8).
  const auto g = slerp_reference(p, q, 0.5, Path::as_given);
  EXPECT_FALSE(g.flipped);
  EXPECT_LE(abs(Truth(lift(g.value.w) - sin_pi_8())), lift(bound));
  EXPECT_LE(abs(Truth(lift(g.value.z) + cos_pi_8())), lift(bound));
  EXPECT_LE(abs(Truth(lift(g.omega) - 3 * truth_pi() / 4)), lift(cheap_omega_relative_bound) * 3 * truth_pi() / 4);
  // 3D: 270° of travel; the rotation at t = ½ is 135° from p (2·min(3π/8, 5π/8)).
  EXPECT_LE(abs(Truth(lift(g.rotation_angle_from_p(0.5L)) - 3 * truth_pi() / 4)), 17 * lift(u) * 3);
}

TEST(ReferenceHandComputed, ExactAntipodeUsesTheDefinedCircleThroughIp) {
  // q = −p exactly, as given: no unique great circle; the defined one goes through i·p̂, so
  // s(½) = i·p̂ = (0, 1, 0, 0) for p = 1, as orient::slerp defines it.
  const Quat<double> p{1, 0, 0, 0}, q{-1, 0, 0, 0};
  const auto s = slerp_reference(p, q, 0.5, Path::as_given);
  EXPECT_TRUE(s.antipodal);
  // cos(π_ld/2) is not 0 but |π_ld − π|/2 ≤ 2^-63·... ≈ 1e-19; within the bound of 35.5u.
  EXPECT_LE(std::fabs(s.value.w), cheap_reference_bound(0.5L));
  EXPECT_LE(std::fabs(s.value.x - 1), cheap_reference_bound(0.5L));
  const Quat<LD> o = orient::slerp(Quat<LD>{1, 0, 0, 0}, Quat<LD>{-1, 0, 0, 0}, 0.5L, Path::as_given);
  EXPECT_LE(std::fabs(o.x - s.value.x) + std::fabs(o.w - s.value.w), 2 * cheap_reference_bound(0.5L));
  // Shortest path: q' = p, Ω = 0 exactly, s = p̂ for every t.
  const auto z = slerp_reference(p, q, 0.3, Path::shortest);
  EXPECT_TRUE(z.flipped);
  EXPECT_EQ(z.omega, 0.0L);
  EXPECT_EQ(z.value.w, 1.0L);
}

TEST(ReferenceHandComputed, SignOfADotProductFarBelowRoundingIsDecidedExactly) {
  // p·q = ±2^-70: long double's rounded dot cannot be trusted at this size relative to the
  // terms (its error bound is 2^-62·Σ|p_i q_i|), so the exact MPFR sum decides.
  const Quat<double> p{1, 0, 0, 0};
  const auto plus = slerp_reference(p, Quat<double>{std::ldexp(1.0, -70), 1, 0, 0}, 0.5, Path::shortest);
  const auto minus = slerp_reference(p, Quat<double>{-std::ldexp(1.0, -70), 1, 0, 0}, 0.5, Path::shortest);
  EXPECT_FALSE(plus.flipped);
  EXPECT_TRUE(minus.flipped);
  EXPECT_GT(plus.value.x, 0.7L);  // toward +i
  EXPECT_LT(minus.value.x, -0.7L);  // toward −i (q' = −q)

  // A dot product whose long double sum has the WRONG sign: the terms are
  // (1 + 2^-52)² = 1 + 2^-51 + 2^-104, −(1 + 2^-51) and −2^-105, so the exact p·q = +2^-105,
  // but long double rounds the first term to 1 + 2^-51 (losing 2^-104) and sums to −2^-105.
  const double e = 1 + std::ldexp(1.0, -52);
  const Quat<double> a{e, -1, -std::ldexp(1.0, -105), 0}, b{e, 1 + std::ldexp(1.0, -51), 1, 0};
  const LD naive = static_cast<LD>(a.w) * b.w + static_cast<LD>(a.x) * b.x + static_cast<LD>(a.y) * b.y;
  ASSERT_LT(naive, 0.0L);  // the case really discriminates
  const auto s = slerp_reference(a, b, 0.5, Path::shortest);
  EXPECT_FALSE(s.flipped);  // exact sign +: q' = q
  EXPECT_FALSE((slerp_reference_mpfr<40>(a, b, 0.5, Path::shortest).flipped));
  EXPECT_FALSE((slerp_enclosure<40>(a, b, 0.5, Path::shortest).flipped));
}

TEST(ReferenceHandComputed, InvalidInputGivesNaNAndTheFlag) {
  const auto z = slerp_reference(Quat<double>{0, 0, 0, 0}, Quat<double>{1, 0, 0, 0}, 0.5, Path::shortest);
  EXPECT_FALSE(z.valid);
  EXPECT_TRUE(std::isnan(z.value.w));
  const auto n = slerp_reference(Quat<float>{1, 0, 0, 0}, Quat<float>{1, 0, 0, 0}, std::nanf(""), Path::shortest);
  EXPECT_FALSE(n.valid);
  const auto m = slerp_reference_mpfr<40>(Quat<double>{1, 0, 0, 0}, Quat<double>{INFINITY, 0, 0, 0}, 0.5, Path::shortest);
  EXPECT_FALSE(m.valid);
}

// ---- the cheap reference within its proven bound ----------------------------------------

template <class F>
void check_cheap_against_mpfr(std::uint64_t seed, const char* type) {
  // 6000 random + 6000 adversarial cases per type (12 kinds × 500).
  const std::vector<Case<F>> all = cases<F>(seed, 6000, 6000);
  LD worst_ratio = 0, worst_omega = 0;
  std::string worst_case;
  for (const Case<F>& c : all) {
    const auto s = slerp_reference(c.p, c.q, c.t, c.path);
    const auto h = slerp_reference_mpfr<100>(c.p, c.q, c.t, c.path);
    ASSERT_TRUE(s.valid && h.valid) << show(c.p, c.q, c.t, c.path);
    ASSERT_EQ(s.flipped, h.flipped) << show(c.p, c.q, c.t, c.path);
    ASSERT_EQ(s.antipodal, h.antipodal) << show(c.p, c.q, c.t, c.path);
    const LD t = static_cast<LD>(c.t);
    const Truth dev = max_dev(s.value, h.value);
    // The proven bound, plus the truth's own (proven, 47·2^-336) error.
    ASSERT_LE(dev, lift(cheap_reference_bound(t)) + Truth(mpfr_reference_bound<100>(Truth(t))))
        << show(c.p, c.q, c.t, c.path);
    const LD ratio = static_cast<LD>(dev / lift(u));
    if (ratio > worst_ratio) worst_ratio = ratio, worst_case = show(c.p, c.q, c.t, c.path);
    // Ω to relative 16u (and Ω = 0 exactly when the truth's is 0).
    const Truth om_err = abs(Truth(lift(s.omega) - h.omega));
    ASSERT_LE(om_err, lift(cheap_omega_relative_bound) * h.omega + ldexp(Truth(1), -330)) << show(c.p, c.q, c.t, c.path);
    if (h.omega > 0) worst_omega = std::max(worst_omega, static_cast<LD>(om_err / h.omega / lift(u)));
  }
  // Measured (seed fixed): see the numbers printed; recorded in the report of this part.
  std::printf("[%s] cheap reference vs MPFR-336 over %zu cases: max componentwise deviation %.3Lf u (bound 24 + 23|t| u), "
              "max relative Ω error %.3Lf u (bound 16 u); worst at %s\n",
              type, all.size(), worst_ratio, worst_omega, worst_case.c_str());
  ::testing::Test::RecordProperty(std::string(type) + "_max_deviation_u", std::to_string(static_cast<double>(worst_ratio)));
}

TEST(CheapReference, DoubleInputsWithinTheProvenBound) { check_cheap_against_mpfr<double>(20240601, "double"); }
TEST(CheapReference, FloatInputsWithinTheProvenBound) { check_cheap_against_mpfr<float>(20240602, "float"); }

TEST(CheapReference, TheComparisonSeesLongDoubleRounding) {
  // The comparisons above are between two different computations: a generic case shows a
  // long double rounding error above u/20 in some component (were the "truth" the long double
  // value itself, the deviation would be exactly 0 and the bound checks would prove nothing).
  // The measured worst (printed above, ≈ 4u) is 6× to 12× below the proven 24u..47u.
  const Quat<double> p{0.5, 0.5, 0.5, 0.5}, q{0.1, 0.7, -0.3, 0.6};
  const auto s = slerp_reference(p, q, 0.3, Path::shortest);
  const auto h = slerp_reference_mpfr<100>(p, q, 0.3, Path::shortest);
  const Truth dev = max_dev(s.value, h.value);
  EXPECT_GT(dev, lift(u) / 20);
  EXPECT_LE(dev, lift(cheap_reference_bound(0.3L)));
}

// ---- the assumptions of the bound -----------------------------------------------------------

/// ulp of a long double value y (64-bit significand): 2^(floor(log2|y|) − 63).
Mpfr<40> ulp_ld(const Mpfr<40>& y) {
  const long e = mpfr_get_exp(y.backend().data());  // y = m·2^e, m ∈ [½, 1)
  return ldexp(Mpfr<40>(1), static_cast<int>(e - 64));
}

TEST(CheapReferenceAssumptions, LibmSinCosAtan2WithinTwoUlp) {
  // A1 of reference.hpp: sinl, cosl, atan2l within 2 ulp on the arguments the reference uses
  // (θ = tΩ ∈ [0, π], also tiny; atan2 of S ≥ 0 and C of either sign, any magnitudes).
  // Truth: MPFR at 134 bits (its rounding, 2^-134, is 2^-70 ulp of long double).
  std::mt19937_64 rng(7);
  const auto uni = [&] { return std::ldexp(static_cast<LD>(rng()), -64); };
  const LD pi = 3.141592653589793238462643383279502884L;
  double worst_sin = 0, worst_cos = 0, worst_atan2 = 0;
  for (int i = 0; i < 6000; ++i) {
    // θ uniform on [0, π], tiny, near π (sin tiny) and near π/2 (cos tiny).
    const int k = static_cast<int>(rng() % 60);
    const LD theta = i % 4 == 0   ? pi * uni()
                     : i % 4 == 1 ? std::ldexp(uni(), -k - 10)
                     : i % 4 == 2 ? pi - std::ldexp(uni(), -k)
                                  : pi / 2 + (rng() % 2 ? 1 : -1) * std::ldexp(uni(), -k);
    const Mpfr<40> x(theta);
    const Mpfr<40> sx = sin(x), cx = cos(x);
    worst_sin = std::max(worst_sin, static_cast<double>(abs(Mpfr<40>(Mpfr<40>(std::sin(theta)) - sx)) / ulp_ld(sx)));
    worst_cos = std::max(worst_cos, static_cast<double>(abs(Mpfr<40>(Mpfr<40>(std::cos(theta)) - cx)) / ulp_ld(cx)));
    const LD s = std::ldexp(uni(), -static_cast<int>(rng() % 100));
    const LD c = (rng() % 2 ? 1 : -1) * std::ldexp(uni(), -static_cast<int>(rng() % 100));
    const Mpfr<40> at = atan2(Mpfr<40>(s), Mpfr<40>(c));
    worst_atan2 = std::max(worst_atan2, static_cast<double>(abs(Mpfr<40>(Mpfr<40>(std::atan2(s, c)) - at)) / ulp_ld(at)));
  }
  std::printf("libm (long double) max errors: sinl %.3f ulp, cosl %.3f ulp, atan2l %.3f ulp (assumed <= 2)\n", worst_sin,
              worst_cos, worst_atan2);
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
  EXPECT_LE(worst_atan2, 2.0);
}

TEST(CheapReferenceAssumptions, MinorsOfDoublesToTwoUnitRoundoffs) {
  // Step 1 of the derivation: a·d − b·c to relative 2u(1 + 2^-49), also under total
  // cancellation and on the binary128 path. Truth: mpfr_fmms, correctly rounded at 256 bits.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  detail::MpfrVar fa(256), fb(256), fc(256), fd(256), exact(256), diff(256);
  double worst = 0;
  int cancelling = 0;
  for (int i = 0; i < 20000; ++i) {
    double a = U(rng), b = U(rng), c = U(rng), d = U(rng);
    switch (i % 5) {
      case 1:  // a·d ≈ b·c to the last bit, then nudged by a few ulps: total cancellation
        d = b * c / a;
        for (int k = 0; k < static_cast<int>(rng() % 3); ++k) d = std::nextafter(d, 2.0);
        ++cancelling;
        break;
      case 2:  // the same with unbalanced exponents (a·2^100, d·2^-100: ulp(a)ulp(d) unchanged)
        d = b * c / a;
        a = std::ldexp(a, 100), d = std::ldexp(d, -100);
        ++cancelling;
        break;
      case 3:  // tiny components: the binary128 path
        a = std::ldexp(a, -700), b = std::ldexp(b, -700);
        d = b * c / a;
        break;
      case 4:  // exactly equal products: the minor is exactly 0
        d = b, c = a;
        break;
      default:
        break;
    }
    const long double m = detail::minor_ld(a, d, b, c);
    mpfr_set_d(fa.v, a, MPFR_RNDN), mpfr_set_d(fb.v, b, MPFR_RNDN), mpfr_set_d(fc.v, c, MPFR_RNDN), mpfr_set_d(fd.v, d, MPFR_RNDN);
    mpfr_fmms(exact.v, fa.v, fd.v, fb.v, fc.v, MPFR_RNDN);
    if (mpfr_zero_p(exact.v)) {
      ASSERT_EQ(m, 0.0L) << std::hexfloat << a << " " << d << " " << b << " " << c;
      continue;
    }
    mpfr_set_ld(diff.v, m, MPFR_RNDN);
    mpfr_sub(diff.v, diff.v, exact.v, MPFR_RNDN);
    mpfr_div(diff.v, diff.v, exact.v, MPFR_RNDN);
    const double rel = std::fabs(mpfr_get_d(diff.v, MPFR_RNDN)) / static_cast<double>(u);
    ASSERT_LE(rel, 2.0 * (1 + std::ldexp(1.0, -49)) + 1e-9) << std::hexfloat << a << " " << d << " " << b << " " << c;
    worst = std::max(worst, rel);
  }
  EXPECT_GT(cancelling, 0);
  std::printf("minors of doubles: max relative error %.3f u (bound 2u)\n", worst);
}

// ---- the MPFR reference ------------------------------------------------------------------

TEST(MpfrReference, WithinItsBoundOfAHigherPrecisionAndAgreesWithOrientSlerp) {
  // (a) 134-bit reference vs the 336-bit one: within the proven 134-bit bound.
  // (b) The 336-bit reference vs orient::slerp (robust form: atan2 angle, sinc weights,
  //     orthogonal basis beyond π/2 — a different formula) on the normalized inputs in 336-bit
  //     MPFR, along the same q' (the exact flip is passed on as Path::as_given, so rounding of
  //     a near-zero dot cannot choose the other arc). orient's error there is ≲ 100·2^-336/sin Ω
  //     (its as-given conditioning); the adversarial sin Ω ≥ 1e-31 keeps that below 1e-68, far
  //     under the 2^-200 tolerance, while any formula error would be ≥ 1e-40 (134-bit noise).
  const std::vector<Case<double>> all = cases<double>(77, 1000, 1200);
  Truth worst_a(0), worst_b(0);
  for (const Case<double>& c : all) {
    const auto lo = slerp_reference_mpfr<40>(c.p, c.q, c.t, c.path);
    const auto hi = slerp_reference_mpfr<100>(c.p, c.q, c.t, c.path);
    const Truth t(c.t);
    const Truth da = max_dev(lo.value, hi.value);
    ASSERT_LE(da, Truth(mpfr_reference_bound<40>(Mpfr<40>(c.t))) + Truth(mpfr_reference_bound<100>(t)))
        << show(c.p, c.q, c.t, c.path);
    if (da > worst_a) worst_a = da;
    const Quat<Truth> P = orient::normalized(Quat<Truth>{Truth(c.p.w), Truth(c.p.x), Truth(c.p.y), Truth(c.p.z)});
    Quat<Truth> Q = orient::normalized(Quat<Truth>{Truth(c.q.w), Truth(c.q.x), Truth(c.q.y), Truth(c.q.z)});
    if (hi.flipped) Q = -Q;
    const Quat<Truth> o = orient::slerp(P, Q, t, Path::as_given);
    const Truth db = max_dev(o, hi.value);
    ASSERT_LE(db, ldexp(Truth(1), -200)) << show(c.p, c.q, c.t, c.path);
    if (db > worst_b) worst_b = db;
  }
  std::printf("MPFR-134 vs MPFR-336: max %.3e (= %.3f x 2^-134); MPFR-336 vs orient::slerp in MPFR-336: max %.3e\n",
              static_cast<double>(worst_a), static_cast<double>(worst_a * ldexp(Truth(1), 134)), static_cast<double>(worst_b));
}

TEST(MpfrReference, MpfiEnclosureContainsTheTruthAndTheCheapValueIsWithinItsBound) {
  // The backends against each other on the same inputs: MPFI (134 bits) encloses the 336-bit
  // MPFR value; the long double value lies within its proven bound of the enclosure.
  const std::vector<Case<double>> all = cases<double>(99, 400, 600);
  for (const Case<double>& c : all) {
    const auto e = slerp_enclosure<40>(c.p, c.q, c.t, c.path);
    const auto h = slerp_reference_mpfr<100>(c.p, c.q, c.t, c.path);
    const auto s = slerp_reference(c.p, c.q, c.t, c.path);
    ASSERT_EQ(e.flipped, h.flipped);
    ASSERT_TRUE(encloses(e.value.w, h.value.w) && encloses(e.value.x, h.value.x) && encloses(e.value.y, h.value.y) &&
                encloses(e.value.z, h.value.z))
        << show(c.p, c.q, c.t, c.path);
    ASSERT_TRUE(encloses(e.omega, h.omega)) << show(c.p, c.q, c.t, c.path);
    const LD b = cheap_reference_bound(static_cast<LD>(c.t));
    const auto near = [&](const Mpi<40>& iv, LD x) {  // x within b of the interval
      const Bounds bd = bounds(iv);
      return static_cast<LD>(bd.lower) - b <= x && x <= static_cast<LD>(bd.upper) + b;
    };
    ASSERT_TRUE(near(e.value.w, s.value.w) && near(e.value.x, s.value.x) && near(e.value.y, s.value.y) &&
                near(e.value.z, s.value.z))
        << show(c.p, c.q, c.t, c.path);
  }
}

// ---- the double reference for float inputs (slerp_reference_d) --------------------------------

constexpr double ud = d_unit_roundoff;

Truth max_dev(const Quat<double>& a, const Quat<Truth>& b) {
  const Truth d[4] = {abs(Truth(Truth(a.w) - b.w)), abs(Truth(Truth(a.x) - b.x)), abs(Truth(Truth(a.y) - b.y)),
                      abs(Truth(Truth(a.z) - b.z))};
  Truth m = d[0];
  for (const Truth& x : d)
    if (x > m) m = x;
  return m;
}

/// The rounding study's five strata (src/sampling.cpp's make_sample, here with a seeded mt19937_64):
/// 0 p, q uniform; 1 α log-uniform in [1e-9, 0.1]; 2 α = π − that; 3 4D antipodes q ≈ −p (α as
/// in 1); 4 α uniform in (0, π]. α is the 3D angle from p to q; the pair is rounded to float.
/// t: a quarter 0, a quarter 1, half Inputs::t (uniform or next to the ends).
std::vector<Case<float>> study_strata(std::uint64_t seed, int per_stratum) {
  Inputs<float> in(seed);
  std::mt19937_64 rng(seed ^ 0x5eedULL);
  const auto uni = [&] { return std::ldexp(static_cast<double>(rng() >> 11), -53); };
  const auto unit_d = [&] {
    std::normal_distribution<double> n;
    return orient::normalized(Quat<double>{n(rng), n(rng), n(rng), n(rng)});
  };
  const double pi = 3.141592653589793;
  const auto log_uniform = [&](double lo, double hi) { return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * uni()); };
  const auto to_float = [](const Quat<double>& x) {
    return Quat<float>{static_cast<float>(x.w), static_cast<float>(x.x), static_cast<float>(x.y), static_cast<float>(x.z)};
  };
  std::vector<Case<float>> out;
  for (int stratum = 0; stratum < 5; ++stratum) {
    for (int i = 0; i < per_stratum; ++i) {
      const Quat<double> p = unit_d();
      Quat<double> q = unit_d();
      if (stratum != 0) {
        const double alpha = stratum == 1 || stratum == 3 ? log_uniform(1e-9, 0.1)
                             : stratum == 2              ? pi - log_uniform(1e-9, 0.1)
                                                         : pi * (1 - uni());
        const double z = 2 * uni() - 1, phi = 2 * pi * uni(), rr = std::sqrt(std::max(0.0, 1 - z * z));
        const double c = std::cos(alpha / 2), sn = std::sin(alpha / 2);
        q = p * Quat<double>{c, sn * rr * std::cos(phi), sn * rr * std::sin(phi), sn * z};
        if (stratum == 3) q = -q;
      }
      const int k = static_cast<int>(rng() % 4);
      const float t = k == 0 ? 0.0f : k == 1 ? 1.0f : in.t();
      out.push_back({to_float(p), to_float(q), t, rng() % 4 == 0 ? Path::as_given : Path::shortest});
    }
  }
  return out;
}

TEST(DoubleReference, HandComputedCases) {
  // The 90° rotation about z at t = ½: (cos π/8, 0, 0, sin π/8), Ω = π/4 (see the long double
  // test for why (c, 0, 0, c) with c = 0.70710677f is exactly a 90° rotation).
  const auto f = slerp_reference_d(Quat<float>{1, 0, 0, 0}, Quat<float>{0.70710677f, 0, 0, 0.70710677f}, 0.5f, Path::shortest);
  const Truth b(cheap_reference_d_bound(0.5));
  EXPECT_LE(abs(Truth(Truth(f.value.w) - cos_pi_8())), b);
  EXPECT_LE(abs(Truth(Truth(f.value.z) - sin_pi_8())), b);
  EXPECT_EQ(f.value.x, 0.0);
  EXPECT_LE(abs(Truth(Truth(f.omega) - truth_pi() / 4)), Truth(cheap_omega_d_relative_bound) * truth_pi() / 4);
  EXPECT_LE(abs(Truth(Truth(f.rotation_angle_from_p(0.5)) - truth_pi() / 4)), 13 * Truth(ud) * truth_pi() / 4);
  // The same through −q: shortest flips, as given goes the long way (s(½) = (sin π/8, 0, 0, −cos π/8)).
  const Quat<float> nq{-0.70710677f, 0, 0, -0.70710677f};
  const auto s = slerp_reference_d(Quat<float>{1, 0, 0, 0}, nq, 0.5f, Path::shortest);
  EXPECT_TRUE(s.flipped);
  EXPECT_LE(abs(Truth(Truth(s.value.w) - cos_pi_8())), b);
  const auto g = slerp_reference_d(Quat<float>{1, 0, 0, 0}, nq, 0.5f, Path::as_given);
  EXPECT_FALSE(g.flipped);
  EXPECT_LE(abs(Truth(Truth(g.value.w) - sin_pi_8())), b);
  EXPECT_LE(abs(Truth(Truth(g.value.z) + cos_pi_8())), b);
  // Exact antipode as given: the circle through i·p̂; shortest: Ω = 0, s = p̂.
  const auto a = slerp_reference_d(Quat<float>{1, 0, 0, 0}, Quat<float>{-1, 0, 0, 0}, 0.5f, Path::as_given);
  EXPECT_TRUE(a.antipodal);
  EXPECT_LE(std::fabs(a.value.x - 1), cheap_reference_d_bound(0.5));
  EXPECT_LE(std::fabs(a.value.w), cheap_reference_d_bound(0.5));
  const auto z = slerp_reference_d(Quat<float>{1, 0, 0, 0}, Quat<float>{-2, 0, 0, 0}, 0.3f, Path::shortest);
  EXPECT_TRUE(z.flipped);
  EXPECT_EQ(z.omega, 0.0);
  EXPECT_EQ(z.value.w, 1.0);
  // Invalid input: NaN and the flag.
  const auto n = slerp_reference_d(Quat<float>{0, 0, 0, 0}, Quat<float>{1, 0, 0, 0}, 0.5f, Path::shortest);
  EXPECT_FALSE(n.valid);
  EXPECT_TRUE(std::isnan(n.value.w));
  EXPECT_FALSE(slerp_reference_d(Quat<float>{1, 0, 0, 0}, Quat<float>{1, 0, 0, 0}, INFINITY, Path::shortest).valid);
}

/// slerp_reference_d accepts t only as a float (a double t would be rounded silently).
template <class Tt>
concept DoubleReferenceTakes = requires(Tt t) { slerp_reference_d(Quat<float>{}, Quat<float>{}, t, Path::shortest); };
static_assert(DoubleReferenceTakes<float> && !DoubleReferenceTakes<double> && !DoubleReferenceTakes<long double>);

TEST(DoubleReference, SignOfADotProductThatDoubleRoundsWrongIsDecidedExactly) {
  // p·q = 1 + 2^-60 − 1 − 2^-61 = +2^-61 exactly, but double sums (1 + 2^-60) to 1 and gets
  // −2^-61: the wrong sign. Below the 2^-50·Σ|p_i q_i| threshold the exact decision is used.
  const Quat<float> p{1, std::ldexp(1.0f, -30), -1, -std::ldexp(1.0f, -31)};
  const Quat<float> q{1, std::ldexp(1.0f, -30), 1, std::ldexp(1.0f, -30)};
  const auto dbl = [](float v) { return static_cast<double>(v); };
  const double naive = dbl(p.w) * dbl(q.w) + dbl(p.x) * dbl(q.x) + dbl(p.y) * dbl(q.y) + dbl(p.z) * dbl(q.z);
  ASSERT_LT(naive, 0.0);  // the case really discriminates
  EXPECT_FALSE(slerp_reference_d(p, q, 0.5f, Path::shortest).flipped);
  EXPECT_FALSE((slerp_reference_mpfr<40>(p, q, 0.5f, Path::shortest).flipped));
  // The negated q: exact sign −, flipped.
  EXPECT_TRUE(slerp_reference_d(p, -q, 0.5f, Path::shortest).flipped);
}

TEST(DoubleReference, FloatInputsWithinTheProvenBound) {
  // 15000 cases of the study's five strata + 6000 adversarial (12 kinds × 500) + 3000 random
  // from Inputs, against the MPFR reference at 134 bits (its own proven error 47·2^-134 ≈ 2e-39,
  // 10^-24 of the bound tested, is added to the tolerance).
  std::vector<Case<float>> all = study_strata(20240611, 3000);
  for (const Case<float>& c : cases<float>(20240612, 3000, 6000)) all.push_back(c);
  ASSERT_GE(all.size(), 20000u);
  double worst_ratio = 0, worst_dev_u = 0, worst_omega_u = 0;
  std::string worst_case;
  for (const Case<float>& c : all) {
    const auto s = slerp_reference_d(c.p, c.q, c.t, c.path);
    const auto h = slerp_reference_mpfr<40>(c.p, c.q, c.t, c.path);
    ASSERT_TRUE(s.valid && h.valid) << show(c.p, c.q, c.t, c.path);
    ASSERT_EQ(s.flipped, h.flipped) << show(c.p, c.q, c.t, c.path);
    ASSERT_EQ(s.antipodal, h.antipodal) << show(c.p, c.q, c.t, c.path);
    const Truth hv[4] = {Truth(h.value.w), Truth(h.value.x), Truth(h.value.y), Truth(h.value.z)};
    const Truth dev = max_dev(s.value, Quat<Truth>{hv[0], hv[1], hv[2], hv[3]});
    const double bound = cheap_reference_d_bound(static_cast<double>(c.t));
    ASSERT_LE(dev, Truth(bound) + Truth(mpfr_reference_bound<40>(Mpfr<40>(c.t)))) << show(c.p, c.q, c.t, c.path);
    const double ratio = static_cast<double>(dev / Truth(bound));
    if (ratio > worst_ratio) worst_ratio = ratio, worst_case = show(c.p, c.q, c.t, c.path);
    worst_dev_u = std::max(worst_dev_u, static_cast<double>(dev / Truth(ud)));
    const Truth om_err = abs(Truth(Truth(s.omega) - Truth(h.omega)));
    ASSERT_LE(om_err, (Truth(cheap_omega_d_relative_bound) + ldexp(Truth(1), -120)) * Truth(h.omega)) << show(c.p, c.q, c.t, c.path);
    if (h.omega > 0) worst_omega_u = std::max(worst_omega_u, static_cast<double>(om_err / Truth(h.omega) / Truth(ud)));
  }
  std::printf("[float inputs] double reference vs MPFR-134 over %zu cases: max componentwise deviation %.3f u (u = 2^-53; "
              "bound 19 + 16|t| u, <= 35 u = %.3e), max deviation/bound %.4f, max relative Omega error %.3f u (bound 12 u); "
              "worst at %s\n",
              all.size(), worst_dev_u, cheap_reference_d_bound(1.0), worst_ratio, worst_omega_u, worst_case.c_str());
  ::testing::Test::RecordProperty("float_double_reference_max_deviation_u", std::to_string(worst_dev_u));
  // Not absurdly loose, and the comparison sees double rounding (not a copy of the truth).
  EXPECT_GE(worst_ratio, 1e-3);
  EXPECT_GT(worst_dev_u, 0.05);
}

TEST(DoubleReference, AgreesWithTheLongDoubleReference) {
  // Both evaluate the same exact value: they agree to the sum of their bounds, and more closely
  // than the double bound alone (a gross formula error in either would show).
  const std::vector<Case<float>> all = study_strata(555, 400);
  for (const Case<float>& c : all) {
    const auto d = slerp_reference_d(c.p, c.q, c.t, c.path);
    const auto l = slerp_reference(c.p, c.q, c.t, c.path);
    ASSERT_EQ(d.flipped, l.flipped);
    const LD tol = static_cast<LD>(cheap_reference_d_bound(static_cast<double>(c.t))) + cheap_reference_bound(static_cast<LD>(c.t));
    const LD dev = std::max({std::fabs(d.value.w - l.value.w), std::fabs(d.value.x - l.value.x), std::fabs(d.value.y - l.value.y),
                             std::fabs(d.value.z - l.value.z)});
    ASSERT_LE(dev, tol) << show(c.p, c.q, c.t, c.path);
  }
}

/// ulp of a double value y: 2^(floor(log2|y|) − 52).
Mpfr<40> ulp_d(const Mpfr<40>& y) {
  const long e = mpfr_get_exp(y.backend().data());  // y = m·2^e, m ∈ [½, 1)
  return ldexp(Mpfr<40>(1), static_cast<int>(e - 53));
}

TEST(CheapReferenceAssumptions, DoubleLibmWithinOneUlp) {
  // A1d of reference.hpp (and the atan2 of fast_angle.hpp): glibc's double sin, cos, atan2
  // within 1 ulp on the arguments the double reference uses (θ = tΩ ∈ [0, π], tiny, near π
  // and π/2; atan2 of S ≥ 0 and C of either sign, also of very different magnitudes).
  std::mt19937_64 rng(17);
  const auto uni = [&] { return std::ldexp(static_cast<double>(rng() >> 11), -53); };
  const double pi = 3.141592653589793;
  double worst_sin = 0, worst_cos = 0, worst_atan2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const int k = static_cast<int>(rng() % 50);
    const double theta = i % 4 == 0   ? pi * uni()
                         : i % 4 == 1 ? std::ldexp(uni(), -k - 10)
                         : i % 4 == 2 ? pi - std::ldexp(uni(), -k)
                                      : pi / 2 + (rng() % 2 ? 1 : -1) * std::ldexp(uni(), -k);
    const Mpfr<40> x(theta);
    const Mpfr<40> sx = sin(x), cx = cos(x);
    worst_sin = std::max(worst_sin, static_cast<double>(abs(Mpfr<40>(Mpfr<40>(std::sin(theta)) - sx)) / ulp_d(sx)));
    worst_cos = std::max(worst_cos, static_cast<double>(abs(Mpfr<40>(Mpfr<40>(std::cos(theta)) - cx)) / ulp_d(cx)));
    const double s = std::ldexp(uni(), -static_cast<int>(rng() % 100));
    const double c = (rng() % 2 ? 1 : -1) * std::ldexp(uni(), -static_cast<int>(rng() % 100));
    const Mpfr<40> at = atan2(Mpfr<40>(s), Mpfr<40>(c));
    worst_atan2 = std::max(worst_atan2, static_cast<double>(abs(Mpfr<40>(Mpfr<40>(std::atan2(s, c)) - at)) / ulp_d(at)));
  }
  std::printf("libm (double) max errors: sin %.3f ulp, cos %.3f ulp, atan2 %.3f ulp (assumed <= 1)\n", worst_sin, worst_cos,
              worst_atan2);
  EXPECT_LE(worst_sin, 1.0);
  EXPECT_LE(worst_cos, 1.0);
  EXPECT_LE(worst_atan2, 1.0);
}

// ---- why not cpp_bin_float ---------------------------------------------------------------

using Cbf = boost::multiprecision::cpp_bin_float_50;  // 168-bit significand
using Mp168 = Mpfr<50>;                                // MPFR at the same 168 bits
using Mi168 = Mpi<50>;

/// The error of a 168-bit value against the truth, in ulps of the 168-bit format.
double ulps168(const Truth& value, const Truth& truth) {
  const long e = mpfr_get_exp(truth.backend().data());  // truth = m·2^e, m ∈ [½, 1)
  return static_cast<double>(abs(Truth(value - truth)) / ldexp(Truth(1), static_cast<int>(e - 168)));
}

enum class Fn { sin, cos, acos };

struct Discrepancy {
  Fn fn;
  double x;
  double min_ulps;  // asserted lower bound on cpp_bin_float_50's error (measured value / ~3)
};

TEST(WhyNotCppBinFloat, Boost174CppBinFloat50IsOffByManyUlpsWhereMpfrIsCorrectlyRounded) {
  static_assert(std::numeric_limits<Cbf>::digits == 168 && std::numeric_limits<Mp168>::digits == 168,
                "compared at the same precision");
  // Inputs found by a search in this environment (Boost 1.74). The measured errors of
  // cpp_bin_float_50 in ulps of its own 168-bit precision are in the comments; the asserted
  // minimum is about a third of each, so the test keeps failing-evidence but tolerates a
  // different rounding of the last digits. All are arguments a slerp reference meets:
  // sin near π (as-given arcs, θ = tΩ → π), cos near π/2 (Ω → π/2), acos near 1 (the
  // textbook angle of nearly equal quaternions).
  const Discrepancy cases[] = {
      {Fn::sin, 0x1.921fb54442d18p+1, 2e15},   // sin(double nearest π): measured 7.3e15 ulp
      {Fn::sin, 0x1.921f9f01b866ep+1, 1e5},    // sin(3.14159): measured 4.25e5 ulp
      {Fn::cos, 0x1.921fb4d12d84ap+0, 9e6},    // cos(1.5707963): measured 2.72e7 ulp
      {Fn::cos, 0x1.921fb54442d18p+0, 2e15},   // cos(double nearest π/2): measured 7.3e15 ulp
      {Fn::acos, 0x1.fffffff8p-1, 5e3},        // acos(1 − 2^-30): measured 1.64e4 ulp
      {Fn::acos, 0x1.fd5447d251e6ap-1, 20},    // acos(0.99478...): measured 73.6 ulp
  };
  for (const Discrepancy& d : cases) {
    const Truth xt(d.x);
    const Cbf xc(d.x);
    const Mp168 xm(d.x);
    const Mi168 xi(d.x);
    Truth truth, via_cbf, via_mpfr;
    Mi168 enclosure;
    switch (d.fn) {
      case Fn::sin: truth = sin(xt), via_cbf = Truth(Cbf(sin(xc)).str(0, std::ios_base::scientific)), via_mpfr = Truth(Mp168(sin(xm))), enclosure = sin(xi); break;
      case Fn::cos: truth = cos(xt), via_cbf = Truth(Cbf(cos(xc)).str(0, std::ios_base::scientific)), via_mpfr = Truth(Mp168(cos(xm))), enclosure = cos(xi); break;
      case Fn::acos: truth = acos(xt), via_cbf = Truth(Cbf(acos(xc)).str(0, std::ios_base::scientific)), via_mpfr = Truth(Mp168(acos(xm))), enclosure = acos(xi); break;
    }
    const double cbf_ulps = ulps168(via_cbf, truth), mpfr_ulps = ulps168(via_mpfr, truth);
    std::printf("x = %a: cpp_bin_float_50 %.3g ulp, MPFR-168 %.3f ulp\n", d.x, cbf_ulps, mpfr_ulps);
    EXPECT_GE(cbf_ulps, d.min_ulps) << std::hexfloat << d.x;
    // MPFR rounds correctly: at most half an ulp (plus the 336-bit truth's 2^-168 ulp).
    EXPECT_LE(mpfr_ulps, 0.5 + 1e-40) << std::hexfloat << d.x;
    // MPFI at the same precision encloses the truth, and the MPFR value — and certifies that
    // the cpp_bin_float value is wrong (it lies outside the enclosure).
    EXPECT_TRUE(encloses(enclosure, truth)) << std::hexfloat << d.x;
    EXPECT_TRUE(encloses(enclosure, Mp168(via_mpfr))) << std::hexfloat << d.x;
    EXPECT_FALSE(encloses(enclosure, via_cbf)) << std::hexfloat << d.x;
  }
}

}  // namespace
