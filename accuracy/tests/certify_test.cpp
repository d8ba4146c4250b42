// Tests of accuracy/include/orientcheck/accuracy/certify.hpp: certified enclosures of the exact
// slerp and of the true errors of computed results — hand-computed cases, containment of the
// 336-bit MPFR point values for real methods, the widths, the sign handling, and the cheap
// reference's bound re-checked with certified (not merely high-precision) errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <orient/fast_slerp.hpp>
#include <orient/interpolate.hpp>
#include <orientcheck/accuracy/certify.hpp>

namespace {

using namespace orientcheck::accuracy;
using orient::Path;
using orient::Quat;
using LD = long double;
using Truth = Mpfr<100>;  // 336 bits: the point values the enclosures are checked against
using I = Mpi<40>;        // 134-bit enclosures, the default of certify

Truth truth_pi() { return boost::math::constants::pi<Truth>(); }

/// x lies in the interval, up to `slack` (the truth's own rounding, ≤ 2^-330 relative: the
/// 336-bit value can sit that far outside an endpoint that the exact value touches).
bool encloses_within(const I& iv, const Truth& x, const Truth& slack) {
  Truth lo, hi;
  mpfi_get_left(lo.backend().data(), iv.backend().data());
  mpfi_get_right(hi.backend().data(), iv.backend().data());
  return lo - slack <= x && x <= hi + slack;
}
Truth slack_for(const Truth& x) { return Truth(ldexp(Truth(1), -330) * (abs(x) + 1)); }

Truth width_of(const I& iv) {
  Truth lo, hi;
  mpfi_get_left(lo.backend().data(), iv.backend().data());
  mpfi_get_right(hi.backend().data(), iv.backend().data());
  return hi - lo;
}

template <class F>
Quat<Truth> lift(const Quat<F>& q) {
  return {Truth(q.w), Truth(q.x), Truth(q.y), Truth(q.z)};
}

// ---- hand-computed cases -----------------------------------------------------------------

// p = identity, q = (c, 0, 0, c), c = the double nearest 1/√2: q̂ = (1, 0, 0, 1)/√2 exactly
// (w = z), a 90° rotation about z; Ω = π/4 and s(t) = (cos(tπ/4), 0, 0, sin(tπ/4)).
const Quat<double> P{1, 0, 0, 0};
const Quat<double> Q90z{0.7071067811865476, 0, 0, 0.7071067811865476};

TEST(CertifyHandComputed, NlerpAtOneQuarterAgainstItsClosedForm) {
  const Quat<double> r = orient::nlerp(P, Q90z, 0.25, Path::shortest);
  const Certificate<40> c = certify<40>(P, Q90z, 0.25, r, Path::shortest);
  ASSERT_TRUE(c.valid);
  // Exact nlerp at t = ¼ with the exact 1/√2: lerp = (¾ + ¼/√2, 0, 0, ¼/√2), whose 4D angle
  // from p is atan(1/(3√2 + 1)); slerp's is π/16; the 3D error is twice the difference:
  //   E = 2·(π/16 − atan(1/(3√2 + 1))) = 0.0157400601575137...
  const Truth E = 2 * (truth_pi() / 16 - atan(Truth(1) / (3 * sqrt(Truth(2)) + 1)));
  // The certified error is that of the double r, which differs from the exact nlerp by
  // (a) c ≠ 1/√2 (|Δc| < 2.5e-17; ∂E/∂c = 2·3/((3+c)² + c²) = 0.42, so < 1.1e-17) and
  // (b) r's rounding: w = fl(¾ + ¼c) (one rounding, 2^-53 relative) and the normalization by
  // x·(1/√|x|²) (one rounding per component, plus those of the reciprocal square root, which
  // scale every component alike and do not turn the direction): the direction moves by at most
  // ~3·2^-53 in 4D, 6·2^-53 = 6.7e-16 in 3D. Tolerance 1e-15 covers (a) + (b).
  const Bounds b = bounds(c.angle);
  EXPECT_GE(b.lower, static_cast<double>(E) - 1e-15);
  EXPECT_LE(b.upper, static_cast<double>(E) + 1e-15);
  std::printf("nlerp(t=1/4, 90 deg about z): certified 3D error [%.17g, %.17g], width %.3g; closed form %.17g\n", b.lower,
              b.upper, b.width, static_cast<double>(E));
  // The exact error of THIS r, also in closed form: r lies in the w–z plane, so its 4D angle is
  // atan2(r_z, r_w) exactly and the 3D error is 2·(π/16 − atan2(r_z, r_w)). The enclosure must
  // contain it.
  const Truth exact_r = 2 * abs(Truth(truth_pi() / 16 - atan2(Truth(r.z), Truth(r.w))));
  EXPECT_TRUE(encloses_within(c.angle, exact_r, slack_for(exact_r)));
  // Width: 134-bit interval arithmetic through ~100 operations on values ≤ 4 widens by about
  // 100·4·2^-134 ≈ 2e-38; 1e-36 leaves a margin of 50 and still shows 20 digits beyond the
  // error's own 16.
  EXPECT_LT(b.width, 1e-36);
}

TEST(CertifyHandComputed, LerpAtOneHalfNormDefectComponentsAndAngle) {
  const Quat<double> r = orient::lerp(P, Q90z, 0.5, Path::shortest);
  const Certificate<40> c = certify<40>(P, Q90z, 0.5, r, Path::shortest);
  // The exact lerp (c = 1/√2) at t = ½ is ((2+√2)/4, 0, 0, √2/4), of norm cos(π/8) (its square
  // is (2+√2)/4 · ... = (1 + cos(π/4))/2); the exact slerp is (cos π/8, 0, 0, sin π/8). So
  //   norm defect = 1 − cos(π/8) = 0.07612046748871325,
  //   max component error = cos(π/8) − (2+√2)/4 = 0.07032614187 (w; z: 0.02913004).
  const Truth cos8 = sqrt(Truth(2) + sqrt(Truth(2))) / 2;
  const Truth defect = 1 - cos8;
  const Truth comp = cos8 - (2 + sqrt(Truth(2))) / 4;
  // r's rounding: w = fl(½ + ½c) and c − 1/√2: each moves w, z and |r| by < 2^-53 + 2.5e-17 <
  // 1.4e-16; tolerance 4e-16.
  const Bounds nd = bounds(c.norm_defect), mc = bounds(c.max_component);
  EXPECT_NEAR(nd.lower, static_cast<double>(defect), 4e-16);
  EXPECT_NEAR(nd.upper, static_cast<double>(defect), 4e-16);
  EXPECT_NEAR(mc.lower, static_cast<double>(comp), 4e-16);
  EXPECT_NEAR(mc.upper, static_cast<double>(comp), 4e-16);
  // The direction of the exact lerp at t = ½ is the slerp's (symmetry), so the angle error is
  // only r's rounding; in closed form 2·|π/8 − atan2(r_z, r_w)| (r in the w–z plane).
  const Truth exact_r = 2 * abs(Truth(truth_pi() / 8 - atan2(Truth(r.z), Truth(r.w))));
  EXPECT_TRUE(encloses_within(c.angle, exact_r, slack_for(exact_r)));
  EXPECT_LT(bounds(c.angle).upper, 4e-16);
  // After normalization the components agree with the slerp to rounding (same direction).
  EXPECT_LT(bounds(c.max_component_normalized).upper, 4e-16);
}

TEST(CertifyHandComputed, ExactResultHasAnEnclosureOfZeroError) {
  // t = 0: the exact slerp is p̂ = p = identity; r = p exactly has error 0.
  const Certificate<40> c = certify<40>(P, Q90z, 0.0, P, Path::shortest);
  const Bounds a = bounds(c.angle), m = bounds(c.max_component);
  EXPECT_LE(a.lower, 0.0);
  EXPECT_GE(a.upper, 0.0);
  EXPECT_LT(a.upper, 1e-36);  // the width argument above
  EXPECT_LE(m.lower, 0.0);
  EXPECT_LT(m.upper, 1e-36);
}

TEST(CertifyHandComputed, ExactAntipodeAsGiven) {
  // q = −p as given: the defined circle through i·p̂, s(½) = (0, 1, 0, 0). orient::slerp in
  // double gives (cos(π_d/2), 1, 0, 0) = (6.1e-17, 1, 0, 0); its true 3D error is
  // 2·atan2(r_w, r_x) = 1.2246e-16.
  const Quat<double> q{-1, 0, 0, 0};
  const Quat<double> r = orient::slerp(P, q, 0.5, Path::as_given);
  const Certificate<40> c = certify<40>(P, q, 0.5, r, Path::as_given);
  EXPECT_TRUE(c.reference.antipodal);
  const Truth exact_r = 2 * atan2(abs(Truth(r.w)), Truth(r.x));
  EXPECT_TRUE(encloses_within(c.angle, exact_r, slack_for(exact_r)));
  EXPECT_GT(bounds(c.angle).lower, 1.2e-16);
}

TEST(CertifyHandComputed, NegatedResultSameRotationDifferentComponents) {
  // −r is the same rotation: the same certified angle; componentwise it is ≈ 2|s_i| away.
  const Quat<double> r = orient::slerp(P, Q90z, 0.5, Path::shortest);
  const Certificate<40> c = certify<40>(P, Q90z, 0.5, r, Path::shortest);
  const Certificate<40> n = certify<40>(P, Q90z, 0.5, Quat<double>(-r), Path::shortest);
  const Bounds ca = bounds(c.angle), na = bounds(n.angle);
  EXPECT_EQ(ca.lower, na.lower);
  EXPECT_EQ(ca.upper, na.upper);
  // |−r_w − cos(π/8)| = 2cos(π/8) = 1.8477590650225735 to r's rounding (1e-16).
  EXPECT_NEAR(bounds(n.max_component).upper, 1.8477590650225735, 1e-15);
  EXPECT_LT(bounds(c.max_component).upper, 1e-15);
}

TEST(CertifyHandComputed, InvalidResultIsFlagged) {
  EXPECT_FALSE((certify<40>(P, Q90z, 0.5, Quat<double>{0, 0, 0, 0}, Path::shortest).valid));
  EXPECT_FALSE((certify<40>(P, Q90z, 0.5, Quat<double>{NAN, 0, 0, 0}, Path::shortest).valid));
  EXPECT_FALSE((certify<40>(Quat<double>{0, 0, 0, 0}, Q90z, 0.5, P, Path::shortest).valid));
}

// ---- real methods: containment of the point values, widths -------------------------------

template <class F>
using Method = std::function<Quat<F>(const Quat<F>&, const Quat<F>&, F)>;

template <class F>
std::vector<std::pair<std::string, Method<F>>> methods() {
  return {
      {"nlerp", [](const Quat<F>& p, const Quat<F>& q, F t) { return orient::nlerp(p, q, t, Path::shortest); }},
      {"lerp", [](const Quat<F>& p, const Quat<F>& q, F t) { return orient::lerp(p, q, t, Path::shortest); }},
      {"slerp", [](const Quat<F>& p, const Quat<F>& q, F t) { return orient::slerp(p, q, t, Path::shortest); }},
      {"slerp_textbook", [](const Quat<F>& p, const Quat<F>& q, F t) { return orient::slerp_textbook(p, q, t, Path::shortest); }},
      {"blow_article", [](const Quat<F>& p, const Quat<F>& q, F t) { return orient::slerp_blow_article(p, q, t); }},
      {"kapoulkine_k2", [](const Quat<F>& p, const Quat<F>& q, F t) { return orient::slerp_kapoulkine_k2(p, q, t); }},
      {"eberly_8", [](const Quat<F>& p, const Quat<F>& q, F t) {
         return orient::slerp_eberly<8, orient::EberlyLambda::revised2023>(p, q, t);
       }},
  };
}

/// Random unit pairs plus near-identical, near-π/2 and near-antipodal ones (rounded to F).
template <class F>
std::vector<std::pair<Quat<F>, Quat<F>>> pairs(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  const auto unit = [&] {
    const Quat<LD> h = orient::normalized(Quat<LD>{static_cast<LD>(g(rng)), static_cast<LD>(g(rng)),
                                                   static_cast<LD>(g(rng)), static_cast<LD>(g(rng))});
    return Quat<F>{static_cast<F>(h.w), static_cast<F>(h.x), static_cast<F>(h.y), static_cast<F>(h.z)};
  };
  std::vector<std::pair<Quat<F>, Quat<F>>> out;
  for (int i = 0; i < n; ++i) {
    Quat<F> p = unit(), q = unit();
    const F tiny = static_cast<F>(std::pow(10.0, -static_cast<double>(3 + rng() % 25)));
    switch (i % 4) {
      case 1: p.z = F(0), q = p, q.z = tiny; break;                          // Ω ≈ tiny
      case 2: q = {static_cast<F>(-p.x + tiny), p.w, F(-p.z), p.y}; break;   // Ω ≈ π/2
      case 3: p.z = F(0), q = -p, q.z = tiny; break;                         // as given: near π
      default: break;
    }
    out.emplace_back(p, q);
  }
  return out;
}

template <class F>
void check_methods(std::uint64_t seed, const char* type) {
  std::mt19937_64 rng(seed + 1);
  Truth worst_width_angle(0), worst_width_comp(0), worst_rel_angle(0);
  int checked = 0;
  for (const auto& [p, q] : pairs<F>(seed, 60)) {
    for (const auto& [name, f] : methods<F>()) {
      const F t = static_cast<F>(std::ldexp(static_cast<double>(rng() >> 11), -53));
      const Quat<F> r = f(p, q, t);
      const Certificate<40> c = certify<40>(p, q, t, r, Path::shortest);
      ASSERT_TRUE(c.valid) << name;
      // The 336-bit point values of the same quantities.
      const auto h = slerp_reference_mpfr<100>(p, q, t, Path::shortest);
      const Quat<Truth> R = lift(r);
      const Quat<Truth> an = orient::normalized(R);
      const Truth angle = orient::angle_between(an, h.value);
      const Truth defect = abs(Truth(orient::norm(R) - 1));
      const Truth comp[4] = {abs(Truth(R.w - h.value.w)), abs(Truth(R.x - h.value.x)), abs(Truth(R.y - h.value.y)),
                             abs(Truth(R.z - h.value.z))};
      const std::string where = std::string(type) + " " + name;
      EXPECT_TRUE(encloses_within(c.angle, angle, slack_for(angle))) << where;
      EXPECT_TRUE(encloses_within(c.norm_defect, defect, slack_for(defect))) << where;
      for (std::size_t i = 0; i < 4; ++i)
        EXPECT_TRUE(encloses_within(c.component[i], comp[i], slack_for(comp[i]))) << where << " component " << i;
      worst_width_angle = std::max(worst_width_angle, width_of(c.angle));
      for (std::size_t i = 0; i < 4; ++i) worst_width_comp = std::max(worst_width_comp, width_of(c.component[i]));
      if (angle > ldexp(Truth(1), -100)) worst_rel_angle = std::max(worst_rel_angle, Truth(width_of(c.angle) / angle));
      ++checked;
    }
  }
  std::printf("[%s] %d certificates: max width of the angle enclosure %.3g rad, of a component error %.3g, "
              "max relative width of the angle %.3g\n",
              type, checked, static_cast<double>(worst_width_angle), static_cast<double>(worst_width_comp),
              static_cast<double>(worst_rel_angle));
  // Widths: see NlerpAtOneQuarterAgainstItsClosedForm for the 1e-36 budget.
  EXPECT_LT(worst_width_angle, Truth(1e-36));
  EXPECT_LT(worst_width_comp, Truth(1e-36));
}

TEST(Certify, EnclosesThePointErrorsOfRealMethodsInDouble) { check_methods<double>(31, "double"); }
TEST(Certify, EnclosesThePointErrorsOfRealMethodsInFloat) { check_methods<float>(32, "float"); }

TEST(Certify, TheCheapReferenceIsWithinItsBoundByCertifiedErrors) {
  // The long double reference as the "method": its certified componentwise error must lie
  // below the proven bound (this checks the bound with an enclosure, not with a point value).
  std::mt19937_64 rng(5);
  LD worst = 0;
  for (const auto& [p, q] : pairs<double>(41, 600)) {
    const double t = std::ldexp(static_cast<double>(rng() >> 11), -53);
    const Path path = rng() % 2 ? Path::shortest : Path::as_given;
    const auto s = slerp_reference(p, q, t, path);
    const Certificate<40> c = certify<40>(p, q, t, s.value, path);
    const Bounds b = bounds(c.max_component);
    ASSERT_LE(static_cast<LD>(b.upper), cheap_reference_bound(static_cast<LD>(t)));
    worst = std::max(worst, static_cast<LD>(b.upper) / ld_unit_roundoff);
  }
  std::printf("cheap reference, certified max componentwise error: <= %.3Lf u\n", worst);
}

}  // namespace
