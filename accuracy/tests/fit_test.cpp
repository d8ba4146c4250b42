// Tests of orientcheck/accuracy/fit.hpp: the closed-form error against orient's real methods, the
// solvers against problems with known answers, the refits against the published constants, and
// the generated polyslerp header against a fresh MPFR verification.
#include <orientcheck/accuracy/fit.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/fast_slerp.hpp>
#include <orient/interpolate.hpp>
#include <orient/polyslerp.hpp>

namespace fit = orientcheck::accuracy::fit;
using fit::L;
using fit::Mp;

namespace {

/// 100 decimal digits, as lib/'s tests: the "exact arithmetic" of the cross-checks.
using mpfr100 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<100>,
                                              boost::multiprecision::et_off>;

// ---- the closed form ---------------------------------------------------------------------------------

// Hand-computed values. nlerp at α = π/2 (p ⊥ q, a 180° rotation), t = ¼: normalize(¾p + ¼q) is
// atan(1/3) from p, slerp is π/8 from p: e = 2(atan(1/3) − π/8) = −0.141897054604163922813 (the
// literal from atan(1/3) = 0.3217505543966421934014, π/8 = 0.3926990816987241548078). Blow's
// article constants at α = π/2 (d = 0, so k = K = 0.5069269), t = ¼: g(¼) = 3/64, t' = ¼ + 2k·3/64
// = 0.297524396875 exactly, e = 2(atan(t'/(1 − t')) − π/8). Kapoulkine K0 (post) at d = ½
// (α = π/3), t = 0.2: K = 0.931872 − 1.25654/2 + 0.331442/4 = 0.3864625, g(0.2) = 0.048,
// t' = 0.2185502, e = 2(atan2(t' sin α, 1 − t' + t' cos α) − 0.2α). The last two were evaluated
// in double (Python), so they are good to ~1e-16 absolute: tolerance 1e-15; the first literal
// has 21 digits: 1e-20.
TEST(FitClosedForm, HandComputedValues) {
  const std::vector<Mp> nlerp_c = {Mp(0), Mp(0), Mp(0)};  // K0 form with K = 0: nlerp
  const Mp half_pi = Mp(orient::pi<Mp>() / 2);
  const Mp e1 = fit::angle_error(fit::Model::kapoulkine_k0(), nlerp_c, half_pi, Mp("0.25"));
  EXPECT_LT(orient::math::abs(Mp(e1 - Mp("-0.141897054604163922813"))), Mp("1e-20")) << e1;
  const Mp e2 = fit::angle_error(fit::Model::blow(), fit::parse<Mp>(fit::published("blow_article")), half_pi, Mp("0.25"));
  EXPECT_LT(orient::math::abs(Mp(e2 - Mp("0.015863447986788293"))), Mp("1e-15")) << e2;
  // t' itself (a few roundings of 1e-40 relative: 1e-38).
  EXPECT_LT(orient::math::abs(Mp(fit::warp(fit::Model::blow(), fit::parse<Mp>(fit::published("blow_article")), Mp("0.25"),
                                           Mp(0)) -
                                 Mp("0.297524396875"))),
            Mp("1e-38"));
  const Mp e3 = fit::angle_error(fit::Model::kapoulkine_k0(), fit::parse<Mp>(fit::published("kapoulkine_k0")),
                                 Mp(orient::pi<Mp>() / 3), Mp("0.2"));
  EXPECT_LT(orient::math::abs(Mp(e3 - Mp("-0.0001276042443077996"))), Mp("1e-15")) << e3;
}

using MethodMp = orient::Quat<mpfr100> (*)(const orient::Quat<mpfr100>&, const orient::Quat<mpfr100>&,
                                           const mpfr100&);

template <int N>
std::pair<fit::Coefficients, MethodMp> polyslerp_case() {
  using C = orient::detail::PolyslerpCoefficients<N>;
  return {fit::Coefficients(C::decimal.begin(), C::decimal.end()), &orient::slerp_polyslerp<N, mpfr100>};
}

template <int... I>
std::vector<std::pair<fit::Coefficients, MethodMp>> polyslerp_cases(std::integer_sequence<int, I...>) {
  return {polyslerp_case<I + 1>()...};
}

/// Every method of lib/ that fit.hpp models, with its form and coefficients.
struct Case {
  std::string name;
  fit::Model model;
  fit::Coefficients coefficients;
  MethodMp f;
};

std::vector<Case> cases() {
  using K = orient::KapoulkineCoefficients;
  std::vector<Case> out = {
      {"blow_article", fit::Model::blow(), fit::published("blow_article"), &orient::slerp_blow_article<mpfr100>},
      {"blow_code", fit::Model::blow(), fit::published("blow_code"), &orient::slerp_blow_code<mpfr100>},
      {"k0", fit::Model::kapoulkine_k0(), fit::published("kapoulkine_k0"),
       &orient::slerp_kapoulkine_k0<K::post, mpfr100>},
      {"k0_notebook", fit::Model::kapoulkine_k0(), fit::published("kapoulkine_k0_notebook"),
       &orient::slerp_kapoulkine_k0<K::notebook, mpfr100>},
      {"k1", fit::Model::kapoulkine_k12(), fit::published("kapoulkine_k1"),
       &orient::slerp_kapoulkine_k1<K::post, mpfr100>},
      {"k1_notebook", fit::Model::kapoulkine_k12(), fit::published("kapoulkine_k1_notebook"),
       &orient::slerp_kapoulkine_k1<K::notebook, mpfr100>},
      {"k2", fit::Model::kapoulkine_k12(), fit::published("kapoulkine_k2"),
       &orient::slerp_kapoulkine_k2<K::post, mpfr100>},
      {"k2_notebook", fit::Model::kapoulkine_k12(), fit::published("kapoulkine_k2_notebook"),
       &orient::slerp_kapoulkine_k2<K::notebook, mpfr100>},
  };
  const auto poly = polyslerp_cases(std::make_integer_sequence<int, orient::detail::polyslerp_max_degree>{});
  for (std::size_t n = 0; n < poly.size(); ++n)
    out.push_back({"polyslerp" + std::to_string(n + 1), fit::Model::polyslerp(static_cast<int>(n + 1)), poly[n].first,
                   poly[n].second});
  return out;
}

// The closed form is orient's real method: at 60 pseudo-random (α, t) with α ∈ (0, π/2],
// t ∈ (0, 1) (both halves of t: Blow's sample code evaluates t > ½ through 1 − t), generic p and
// axis, q passed as is and negated, the 3D angle between orient's result and orient::slerp (both
// mpfr100 quaternions) equals |angle_error| in mpfr100, and so does fit::interpolate. Tolerance
// 1e-80: each side is a few dozen operations at 1e-100 relative on O(1) values (the angles are
// differences of atan2 results ≤ π), so they agree to ~1e-98; 1e-80 leaves 18 orders of margin
// and is still 68 orders below the smallest error compared (≥ 1e-12).
TEST(FitClosedForm, MatchesOrientsMethodsInMpfr) {
  using T = mpfr100;
  const orient::Quat<T> p = orient::normalized(orient::Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const orient::Vec3<T> axis = orient::normalized(orient::Vec3<T>{T(1), T(2), T(-2)});
  std::uint32_t s = 4242u;
  auto next = [&s]() {
    s = s * 1664525u + 1013904223u;
    return T(T(static_cast<int>(s >> 8) + 1) / T((1 << 24) + 2));  // in (0, 1)
  };
  const std::vector<Case> cs = cases();
  for (int n = 0; n < 60; ++n) {
    const T alpha = T(next() * orient::pi<T>() / T(2));
    const T t = next();
    const orient::Quat<T> q0 = orient::quat_from_axis_angle(axis, T(T(2) * alpha)) * p;
    const orient::Quat<T> ref = orient::slerp(p, q0, t, orient::Path::shortest);
    for (const Case& c : cs) {
      const std::vector<T> coeffs = fit::parse<T>(c.coefficients);
      const T closed = orient::math::abs(fit::angle_error(c.model, coeffs, alpha, t));
      for (const bool negate : {false, true}) {
        const orient::Quat<T> q = negate ? -q0 : q0;
        const T real = orient::angle_between(c.f(p, q, t), ref);
        EXPECT_LT(orient::math::abs(T(real - closed)), T("1e-80")) << c.name << " alpha " << alpha << " t " << t;
        const T generic = orient::angle_between(fit::interpolate(c.model, coeffs, p, q, t), ref);
        EXPECT_LT(orient::math::abs(T(generic - closed)), T("1e-80")) << c.name << " (fit::interpolate)";
      }
    }
  }
}

// Antisymmetry in t, which lets the scans use t ∈ (0, ½) only: e(α, 1 − t) = −e(α, t) for every
// form, in Mp (134 bits: both sides are ~30 operations at 1e-40 relative on O(1) values, so
// 1e-35 is the bound).
TEST(FitClosedForm, ErrorIsAntisymmetricInT) {
  const std::vector<Case> cs = cases();
  std::uint32_t s = 99u;
  auto next = [&s]() {
    s = s * 1664525u + 1013904223u;
    return Mp(Mp(static_cast<int>(s >> 8)) / Mp(1 << 24));
  };
  for (int n = 0; n < 40; ++n) {
    const Mp alpha = Mp(next() * orient::pi<Mp>() / Mp(2)), t = next();
    for (const Case& c : cs) {
      const std::vector<Mp> coeffs = fit::parse<Mp>(c.coefficients);
      const Mp a = fit::angle_error(c.model, coeffs, alpha, t);
      const Mp b = fit::angle_error(c.model, coeffs, alpha, Mp(Mp(1) - t));
      EXPECT_LT(orient::math::abs(Mp(a + b)), Mp("1e-35")) << c.name;
    }
  }
}

// ---- the solvers -------------------------------------------------------------------------------------

// The exchange solves a linear Chebyshev problem with a known answer: the best straight line to
// x² on [0, 1] is x − 1/8, with error 1/8, equioscillating at 0, ½, 1 (all on the grid of 101
// points). Rows r_i = x_i², a_i = (−1, −x_i): residual x² − δ0 − δ1·x. Every point is given twice
// (duplicate rows: a degenerate reference must not break the ratio test). Tolerance 1e-15: 3×3
// solves in long double (1e-19) with condition ≲ 1e3.
TEST(FitSolvers, ExchangeFindsTheBestLineToXSquared) {
  fit::detail::LinearMinimax p;
  p.n = 2;
  for (int rep = 0; rep < 2; ++rep)
    for (int i = 0; i <= 100; ++i) {
      const L x = L(i) / 100;
      p.r.push_back(x * x);
      p.a.push_back(-1);
      p.a.push_back(-x);
    }
  std::vector<std::size_t> ref;
  const fit::detail::ExchangeResult r = fit::detail::exchange(p, ref, 1000, 1e-15L);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(static_cast<double>(r.levelled), 0.125, 1e-15);
  EXPECT_NEAR(static_cast<double>(r.max_residual), 0.125, 1e-15);
  ASSERT_EQ(r.delta.size(), 2u);
  EXPECT_NEAR(static_cast<double>(r.delta[0]), -0.125, 1e-15);
  EXPECT_NEAR(static_cast<double>(r.delta[1]), 1.0, 1e-15);
}

// Golden-section search: the peak of −(x − 0.3)² is found to the requested bracket 1e-12 (the
// argmax then to ~1e-12, the value to ~1e-24); a maximum at the box boundary (f = x on [0, 1]) is
// returned exactly, from the endpoint candidate.
TEST(FitSolvers, GoldenSectionFindsInteriorAndBoundaryMaxima) {
  L fx = 0;
  const L x = fit::detail::golden_max([](const L& v) { return -(v - 0.3L) * (v - 0.3L); }, L(0), L(1), L(0.5), 1e-12L, fx);
  EXPECT_NEAR(static_cast<double>(x), 0.3, 1e-11);
  EXPECT_GE(static_cast<double>(fx), -1e-22);
  const L b = fit::detail::golden_max([](const L& v) { return v; }, L(0), L(1), L(0.5), 1e-12L, fx);
  EXPECT_EQ(b, L(1));
  EXPECT_EQ(fx, L(1));
}

// decimal() round-trips a long double exactly; round_up(v, 8) is ≥ v and less than one unit of
// its 8th digit above (≤ 1e-7·v).
TEST(FitText, DecimalsRoundTripAndBoundsRoundUp) {
  for (const L v : {0.1L, -0.264506823243066235558L, 1.0L / 3.0L, 7.8475345917e-03L, 2.4140178e-06L}) {
    EXPECT_EQ(std::strtold(fit::decimal(v).c_str(), nullptr), v) << fit::decimal(v);
    const L up = std::strtold(fit::round_up(std::fabs(v), 8).c_str(), nullptr);
    EXPECT_GE(up, std::fabs(v));
    EXPECT_LE(up - std::fabs(v), 1e-7L * std::fabs(v));
  }
}

// ---- the published constants and their refits --------------------------------------------------------

// The published methods' maxima agree with lib/'s own measurement (fast_slerp_test.cpp: real
// methods in mpfr100 on a 401 × 401 grid of (α, t), no refinement): the refined maximum here is
// at least that grid value (refinement only rises) and within 0.1 % above it (a 400-step grid
// resolves a smooth peak to well under 0.1 %: the values are peaks' tops, quadratic in the
// offset). An independent check of the closed form, the verification and the published values.
TEST(FitPublished, MaximaAgreeWithLibsOwnMeasurement) {
  const std::vector<std::pair<std::string, double>> lib = {
      {"blow_article", 1.841954e-02},  {"blow_code", 4.265011e-02},
      {"kapoulkine_k0", 8.410851e-03}, {"kapoulkine_k1", 1.095628e-03},
      {"kapoulkine_k2", 7.761941e-04}, {"kapoulkine_k2_notebook", 7.762297e-04},
  };
  for (const fit::Published& m : fit::published_methods()) {
    for (const auto& [name, value] : lib) {
      if (name != m.method) continue;
      const fit::Verification v = fit::verify_max_error(m.model, m.coefficients, fit::Range::full);
      // lib's values are printed to 7 digits (±5e-7 relative): the lower bound allows that.
      EXPECT_GE(static_cast<double>(v.max_error), value * (1 - 1e-6)) << name;
      EXPECT_LE(static_cast<double>(v.max_error), value * 1.001) << name;
    }
  }
}

// The refit is no worse than the published constants, for every method and both ranges, and it
// is a minimax: its verified maximum is within 1 % of the fit's own lower bound (and not below
// it by more than the first-order linearization and grid allow, 1e-6), and stage 2 keeps it
// within the cap (1 + τ) of the stage-1 maximum, plus 0.5 % for peaks between the fit's grid
// nodes that the verification's finer grid resolves. The verification grid is halved here
// (128 × 63, for the test's time); the same settings are used on both sides of each comparison.
TEST(FitPublished, RefitIsNoWorseThanPublished) {
  fit::VerifySettings vs;
  vs.alphas = 128;
  vs.ts = 64;
  for (const fit::Range range : {fit::Range::full, fit::Range::le90}) {
    for (const fit::Comparison& c : fit::compare_published(range, {}, vs)) {
      std::printf("  %-5s %-24s published %.6Le  refit %.6Le  (lower %.6Le)  x%.3Lf\n", fit::range_name(range),
                  c.method.c_str(), c.published_error.max_error, c.refit_error.max_error, c.refit.minimax_lower,
                  c.improvement());
      EXPECT_TRUE(c.refit.converged) << c.method;
      EXPECT_LE(c.refit_error.max_error, c.published_error.max_error) << c.method << " " << fit::range_name(range);
      EXPECT_LE(c.refit_error.max_error, c.refit.minimax_lower * 1.01L) << c.method;
      EXPECT_GE(c.refit_error.max_error, c.refit.minimax_lower * (1 - 1e-6L)) << c.method;
      EXPECT_LE(c.refit_error.max_error, c.refit.cap * 1.005L) << c.method;
    }
  }
}

// ---- the generated header ---------------------------------------------------------------------------

template <int N>
void check_generated_degree() {
  using C = orient::detail::PolyslerpCoefficients<N>;
  const fit::Model m = fit::Model::polyslerp(N);
  ASSERT_EQ(m.size(), static_cast<std::size_t>(C::size));
  for (int i = 0; i < N; ++i) {
    int n = 0;
    for (const fit::Term& t : m.terms) n += t.u == i;
    EXPECT_EQ(n, C::y_terms[static_cast<std::size_t>(i)]) << "degree " << N << " u-power " << i;
  }
  const fit::Coefficients c(C::decimal.begin(), C::decimal.end());
  // The verification that wrote the header, repeated with the same settings: the same value to
  // the claim's 8 digits (claim = the value rounded up: claim ≥ value ≥ claim·(1 − 1e-7)), the
  // same place (to 1e-9 rad / 1e-9 in t: golden section to 1e-12 of a grid cell).
  for (const fit::Range range : {fit::Range::full, fit::Range::le90}) {
    const fit::Verification v = fit::verify_max_error(m, c, range);
    const L claim = range == fit::Range::full ? C::max_error_full : C::max_error_le90;
    const L alpha = range == fit::Range::full ? C::argmax_alpha_full : C::argmax_alpha_le90;
    const L t = range == fit::Range::full ? C::argmax_t_full : C::argmax_t_le90;
    EXPECT_LE(v.max_error, claim) << "degree " << N << " " << fit::range_name(range);
    EXPECT_GE(v.max_error, claim * (1 - 1e-7L)) << "degree " << N << " " << fit::range_name(range);
    EXPECT_NEAR(static_cast<double>(v.alpha), static_cast<double>(alpha), 1e-9) << "degree " << N;
    EXPECT_NEAR(static_cast<double>(v.t), static_cast<double>(t), 1e-9) << "degree " << N;
  }
}

template <int... I>
void check_generated(std::integer_sequence<int, I...>) {
  (check_generated_degree<I + 1>(), ...);
}

// Every degree in lib/include/orient/polyslerp_coefficients.hpp: the layout is Model::polyslerp's
// and a fresh MPFR verification of the decimals finds the claimed maxima where they are claimed.
TEST(FitGenerated, HeaderClaimsAreReverified) {
  check_generated(std::make_integer_sequence<int, orient::detail::polyslerp_max_degree>{});
}

// The fit reproduces the header: a fresh fit of degree 2 (full range, default settings, the
// tool's) reaches the header's claimed maximum to 1e-6 relative (the same computation on the same
// kind of machine; 1e-6 allows last-digit differences of libm's long double functions elsewhere).
TEST(FitGenerated, FreshFitReachesTheHeadersMaximum) {
  const fit::FitResult r = fit::fit_minimax(fit::Model::polyslerp(2), fit::Range::full, {});
  ASSERT_TRUE(r.converged);
  const fit::Verification v = fit::verify_max_error(r.model, r.coefficients, fit::Range::full);
  EXPECT_NEAR(static_cast<double>(v.max_error / orient::detail::PolyslerpCoefficients<2>::max_error_full), 1.0, 1e-6);
}

// The generator writes negative coefficients as a negated ORIENT_CONSTANT (a literal cannot start
// with '-' inside the macro's token pasting), records the command, and lists the claims.
TEST(FitGenerated, HeaderTextFormat) {
  fit::PolyslerpResult r;
  r.degree = 1;
  r.fit.model = fit::Model::polyslerp(1);
  r.fit.coefficients = {"0.5", "-0.25", "1e-05"};
  r.full.max_error = 7.8475345917e-03L;
  r.le90.max_error = 7.86e-04L;
  const std::string text = fit::polyslerp_header({r}, "orientcheck-fit --write x.hpp", {}, {});
  EXPECT_NE(text.find("orientcheck-fit --write x.hpp"), std::string::npos);
  EXPECT_NE(text.find("ORIENT_CONSTANT(T, 0.5),"), std::string::npos);
  EXPECT_NE(text.find("T(-ORIENT_CONSTANT(T, 0.25)),"), std::string::npos);
  EXPECT_NE(text.find("ORIENT_CONSTANT(T, 1e-05),"), std::string::npos);
  EXPECT_NE(text.find("max_error_full = 7.8475346e-03L;"), std::string::npos);
  EXPECT_NE(text.find("polyslerp_max_degree = 1;"), std::string::npos);
}

}  // namespace
