// Tests of orient/fast_slerp.hpp, for every scalar type.
//
// Accuracy bounds. docs/references/fast-slerp.md gives the methods' formulas and coefficients but no accuracy
// figures, and no accuracy claim from the original sources is recorded in this repository, so
// every bound below is MEASURED: the method evaluated in mpfr100 (100 digits, so rounding is
// irrelevant and only the approximation error remains) on a 401 × 401 grid of the 4D angle
// α ∈ [0, π/2] (i/400·π/2: every pair the shortest path can produce, 3D rotations from 0° to
// 180°) and t ∈ [0, 1] (j/400), against the mpfr100 slerp. The error measure is the 3D rotation
// angle (radians) between the normalized result and slerp, angle_between(), which is twice the 4D
// angle; for Eberly's unnormalized results also the 4D distance |r − slerp| (which includes the
// deviation from unit norm). The methods are rotation-equivariant (their weights depend only on
// p·q and t), so the error does not depend on p or on the rotation axis, and one (p, axis) pair
// suffices for the measurement. Each test bound is that grid maximum × 1.1 (a margin for points
// between the grid nodes: the error is smooth in α and t, and a 400-step grid resolves its peaks
// to well under 1 %), plus a rounding allowance in ε of T (derived at kRoundingAngle below).
#include <orient/fast_slerp.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <utility>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/interpolate.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

template <class T>
class FastSlerpTest : public ::testing::Test {};
TYPED_TEST_SUITE(FastSlerpTest, ScalarTypes, ScalarNames);

// ---- the methods under test and their measured accuracy ------------------------------------

template <class T>
using Method = Quat<T> (*)(const Quat<T>&, const Quat<T>&, const T&);

template <class T>
Quat<T> nlerp_shortest(const Quat<T>& p, const Quat<T>& q, const T& t) {
  return nlerp(p, q, t, Path::shortest);
}

template <class T>
struct MethodInfo {
  const char* name;
  Method<T> f;
  bool normalizes;   // true: the result is unit to rounding; false (Eberly): used as is
  double max_angle;  // measured grid maximum of the 3D angle error, radians (see the header)
  double max_4d;     // measured grid maximum of |r − slerp| (4D), for the unnormalized methods
};

// The measured maxima (mpfr100, 401 × 401 grid; the location of the maximum in parentheses).
// nlerp is the baseline every fast method improves on (except at small angles, see Blow).
template <class T>
std::vector<MethodInfo<T>> methods() {
  using K = KapoulkineCoefficients;
  using L = EberlyLambda;
  return {
      // 0.1422259 at α = π/2 (180° rotations), t = 0.2375.
      {"nlerp", &nlerp_shortest<T>, true, 1.422259e-01, 0},
      // Blow: k(d → 1) = K(1 − A)² ≠ 0, so the warp does not vanish for small angles and the
      // error there is O(α) (3.7e-4 at 10°) instead of nlerp's O(α³) (2.1e-5 at 10°); the
      // maxima are at 180° rotations: 0.01841954 (t = 0.315), and 0.04265011 (t = 0.285) for
      // the sample-code constants, which are worse than the article's at large angles.
      {"blow_article", &slerp_blow_article<T>, true, 1.841954e-02, 0},
      {"blow_code", &slerp_blow_code<T>, true, 4.265011e-02, 0},
      // Kapoulkine, maxima at α = π/2 except K1 (α = 1.5001): K0 t = 0.0875, K1 t = 0.195,
      // K2 t = 0.3825. The notebook coefficients are not more accurate in this measure (they
      // differ from the posts' in the 7th digit of the error).
      {"kapoulkine_k0", &slerp_kapoulkine_k0<K::post, T>, true, 8.410851e-03, 0},
      {"kapoulkine_k1", &slerp_kapoulkine_k1<K::post, T>, true, 1.095628e-03, 0},
      {"kapoulkine_k2", &slerp_kapoulkine_k2<K::post, T>, true, 7.761941e-04, 0},
      {"kapoulkine_k0_notebook", &slerp_kapoulkine_k0<K::notebook, T>, true, 8.410891e-03, 0},
      {"kapoulkine_k1_notebook", &slerp_kapoulkine_k1<K::notebook, T>, true, 1.095548e-03, 0},
      {"kapoulkine_k2_notebook", &slerp_kapoulkine_k2<K::notebook, T>, true, 7.762297e-04, 0},
      // Eberly over the full shortest-path range: n = 8 is NOT accurate to double ε here (the
      // series in y = 1 − cos α converges like 2⁻ⁿ at α = π/2): 1.7e-5 rad. Maxima near α = π/2,
      // t ≈ 0.23.
      {"eberly8_2011", &slerp_eberly<8, L::paper2011, T>, false, 1.762209e-05, 3.855029e-05},
      {"eberly8_2023", &slerp_eberly<8, L::revised2023, T>, false, 1.661345e-05, 2.864936e-05},
      {"eberly16_2011", &slerp_eberly<16, L::paper2011, T>, false, 2.985410e-08, 6.024862e-08},
      {"eberly16_2023", &slerp_eberly<16, L::revised2023, T>, false, 2.548658e-08, 4.510347e-08},
      // The restricted-range variant (α/2 ≤ π/4 after the midpoint reduction, y ≤ 0.293):
      // maxima at α = π/2, t = 0.115 (and symmetric).
      {"eberly_restricted8", &slerp_eberly_restricted<8, T>, false, 7.026562e-11, 2.286807e-10},
      {"eberly_restricted12", &slerp_eberly_restricted<12, T>, false, 1.810582e-14, 6.050832e-14},
  };
}

/// Rounding allowance, 3D angle: 32ε. The reference slerp is evaluated in mpfr100 from the exact
/// values of the T inputs (normalized there), so only the method's own rounding in T counts:
/// the time warp or the Eberly weights (≲ 6ε relative: about a dozen operations; in the nested
/// forms every factor |b_i| ≤ ½ damps the inner errors), the weighted sum (2ε per component),
/// the normalization (≈ 3ε) and the inputs' own distance from unit length (≈ 2ε): ≲ 13ε in 4D,
/// and the 3D angle is twice the 4D distance: ≲ 26ε.
template <class T>
T rounding_angle() {
  return ulps<T>(32);
}
/// The same budget for the 4D distance: ≲ 13ε → 16ε.
template <class T>
T rounding_4d() {
  return ulps<T>(16);
}

// ---- samples ---------------------------------------------------------------------------------

template <class T>
Quat<mpfr100> to_mp(const Quat<T>& q) {
  return {mpfr100(q.w), mpfr100(q.x), mpfr100(q.y), mpfr100(q.z)};
}

template <class T>
struct Sample {
  Quat<T> p, q;
  T t;
};

/// The grid i/40·(π/2) × j/40 (a subset of the measurement grid, so it contains the measured
/// maxima's neighbourhoods), plus 200 pseudo-random (α, t) between the nodes (which is what the
/// ×1.1 margin is for). p cycles through generic unit quaternions and the axis through generic
/// directions; every other q is passed negated, so the methods' own shortest-path handling is
/// exercised. A pair whose dot product is exactly 0 in T is skipped: there q and −q are equally
/// near, and the method and the reference may legitimately choose different paths.
template <class T>
std::vector<Sample<T>> samples() {
  const std::array<Quat<T>, 3> ps = {normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}),
                                     normalized(Quat<T>{T(-0.1), T(0.9), T(0.3), T(-0.4)}), Quat<T>::identity()};
  const std::array<Vec3<T>, 3> axes = {normalized(Vec3<T>{T(1), T(2), T(-2)}), Vec3<T>{T(0), T(0), T(1)},
                                       normalized(Vec3<T>{T(-3), T(1), T(0.5)})};
  std::vector<Sample<T>> out;
  int k = 0;
  auto add = [&](const T& alpha, const T& t) {
    const Quat<T>& p = ps[static_cast<std::size_t>(k % 3)];
    const Quat<T> q0 = quat_from_axis_angle(axes[static_cast<std::size_t>((k / 3) % 3)], T(T(2) * alpha)) * p;
    const Quat<T> q = k % 2 == 0 ? q0 : -q0;
    ++k;
    if (dot(p, q) == T(0)) return;
    out.push_back({p, q, t});
  };
  const T half_pi = T(pi<T>() / T(2));
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) add(T(T(i) / T(40) * half_pi), T(T(j) / T(40)));
  std::uint32_t s = 12345u;  // a fixed LCG: reproducible
  auto next = [&s]() {
    s = s * 1664525u + 1013904223u;
    return static_cast<int>(s >> 8);  // 24 random bits
  };
  for (int n = 0; n < 200; ++n) {
    const T a = T(T(next()) / T(1 << 24) * half_pi);
    add(a, T(T(next()) / T(1 << 24)));
  }
  return out;
}

/// The reference: mpfr100 slerp from p toward q or −q, chosen by the sign of p·q *as computed in
/// T* (the decision the method itself makes).
template <class T>
Quat<mpfr100> reference(const Sample<T>& s) {
  const Quat<mpfr100> p = normalized(to_mp(s.p));
  const Quat<mpfr100> q = normalized(to_mp(dot(s.p, s.q) < T(0) ? Quat<T>(-s.q) : s.q));
  return slerp(p, q, mpfr100(s.t), Path::as_given);
}

// ---- accuracy ----------------------------------------------------------------------------------

// Every method stays within its measured bound (× 1.1, plus rounding) on the test samples, in
// every T; in mpfr100 the test grid also reaches at least 0.9 of the measured maximum, which
// shows the bound is attained (the implementation is the published method, not a better or a
// worse one) and that the samples do reach the worst region.
TYPED_TEST(FastSlerpTest, AngleErrorAgainstSlerpIsWithinTheMeasuredBound) {
  using T = TypeParam;
  const std::vector<MethodInfo<T>> ms = methods<T>();
  std::vector<double> worst(ms.size(), 0.0), worst4(ms.size(), 0.0);
  for (const Sample<T>& s : samples<T>()) {
    const Quat<mpfr100> ref = reference(s);
    for (std::size_t m = 0; m < ms.size(); ++m) {
      const Quat<mpfr100> r = to_mp(ms[m].f(s.p, s.q, s.t));
      const mpfr100 angle = angle_between(normalized(r), ref);
      const mpfr100 bound = mpfr100(ms[m].max_angle * 1.1) + mpfr100(rounding_angle<T>());
      EXPECT_LE(angle, bound) << ms[m].name << " p " << hex(s.p) << " q " << hex(s.q) << " t " << hex(s.t);
      worst[m] = std::max(worst[m], static_cast<double>(angle));
      if (!ms[m].normalizes) {
        const mpfr100 d4 = norm(r - ref);
        EXPECT_LE(d4, mpfr100(ms[m].max_4d * 1.1) + mpfr100(rounding_4d<T>())) << ms[m].name << " t " << hex(s.t);
        worst4[m] = std::max(worst4[m], static_cast<double>(d4));
      }
    }
  }
  for (std::size_t m = 0; m < ms.size(); ++m) {
    std::printf("  %-24s max angle error %.6e rad (measured bound %.6e)", ms[m].name, worst[m], ms[m].max_angle);
    if (!ms[m].normalizes) std::printf(", max |r - slerp| %.6e (%.6e)", worst4[m], ms[m].max_4d);
    std::printf("\n");
    if constexpr (std::is_same_v<T, mpfr100>) {
      EXPECT_GE(worst[m], 0.9 * ms[m].max_angle) << ms[m].name;
      if (!ms[m].normalizes) {
        EXPECT_GE(worst4[m], 0.9 * ms[m].max_4d) << ms[m].name;
      }
    }
  }
}

// Eberly's estimate converges: on a coarser grid (α ∈ [0, π/2] in 20 steps, t in 20 steps) the
// maximum error strictly decreases with the degree n, for both λ tables (n = 1..16) and for the
// restricted-range variant (n = 1..12). In mpfr100, so the approximation error is not masked by
// rounding at high degrees. Measured in the 4D distance (the quantity the λ are fitted to; the
// angle error after normalization decreases too, checked as well).
template <int N, EberlyLambda L>
std::pair<mpfr100, mpfr100> eberly_max_error(bool restricted) {
  mpfr100 worst_angle(0), worst_4d(0);
  const Quat<mpfr100> p = normalized(Quat<mpfr100>{mpfr100(0.3), mpfr100(-0.5), mpfr100(0.7), mpfr100(0.2)});
  const Vec3<mpfr100> axis = normalized(Vec3<mpfr100>{mpfr100(1), mpfr100(2), mpfr100(-2)});
  for (int i = 0; i <= 20; ++i) {
    const mpfr100 alpha = mpfr100(i) / mpfr100(20) * pi<mpfr100>() / mpfr100(2);
    const Quat<mpfr100> q = quat_from_axis_angle(axis, mpfr100(mpfr100(2) * alpha)) * p;
    for (int j = 0; j <= 20; ++j) {
      const mpfr100 t = mpfr100(j) / mpfr100(20);
      Quat<mpfr100> r;
      if constexpr (N <= 12) {
        r = restricted ? slerp_eberly_restricted<N>(p, q, t) : slerp_eberly<N, L>(p, q, t);
      } else {
        r = slerp_eberly<N, L>(p, q, t);
      }
      const Quat<mpfr100> ref = slerp(p, q, t, Path::shortest);
      worst_angle = math::max(worst_angle, angle_between(normalized(r), ref));
      worst_4d = math::max(worst_4d, norm(r - ref));
    }
  }
  return {worst_angle, worst_4d};
}

template <EberlyLambda L, int... I>
std::vector<std::pair<mpfr100, mpfr100>> eberly_errors(bool restricted, std::integer_sequence<int, I...>) {
  return {eberly_max_error<I + 1, L>(restricted)...};
}

TEST(FastSlerpMpfr, EberlyErrorDecreasesWithDegree) {
  const auto check = [](const std::vector<std::pair<mpfr100, mpfr100>>& e, const char* name) {
    for (std::size_t n = 1; n < e.size(); ++n) {
      EXPECT_LT(e[n].second, e[n - 1].second) << name << " 4D error, degree " << n + 1;
      EXPECT_LT(e[n].first, e[n - 1].first) << name << " angle error, degree " << n + 1;
    }
    std::printf("  %-20s 4D error n=1: %.3e  n=%zu: %.3e\n", name, static_cast<double>(e.front().second), e.size(),
                static_cast<double>(e.back().second));
  };
  check(eberly_errors<EberlyLambda::paper2011>(false, std::make_integer_sequence<int, 16>{}), "paper2011");
  check(eberly_errors<EberlyLambda::revised2023>(false, std::make_integer_sequence<int, 16>{}), "revised2023");
  check(eberly_errors<EberlyLambda::revised2023>(true, std::make_integer_sequence<int, 12>{}), "restricted (R)");
}

// ---- laws ------------------------------------------------------------------------------------------

template <class T>
std::vector<std::pair<Quat<T>, Quat<T>>> law_pairs() {
  const Quat<T> p = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const Vec3<T> axis = normalized(Vec3<T>{T(1), T(2), T(-2)});
  std::vector<std::pair<Quat<T>, Quat<T>>> out;
  for (const double d : {1.0, 30.0, 90.0, 150.0, 179.0}) {
    const Quat<T> q = quat_from_axis_angle(axis, deg<T>(d)) * p;
    out.push_back({p, q});
    out.push_back({p, -q});  // the same rotation through the other sign: p·q < 0
  }
  return out;
}

// Endpoints: every method gives p at t = 0 and q' (the shortest-path q) at t = 1. Eberly's
// weights are exactly 0 and 1 there (g_n(0) = 0, g_n(1) = 1 bit for bit) and there is no
// normalization: exact. The normalizing methods renormalize the (unit to ≈ 2ε) endpoint:
// 2ε for the rounding of the reciprocal square root and the product, 2ε for |p|² − 1: 4ε.
TYPED_TEST(FastSlerpTest, Endpoints) {
  using T = TypeParam;
  for (const MethodInfo<T>& m : methods<T>()) {
    for (const auto& [p, q] : law_pairs<T>()) {
      const Quat<T> q2 = shortest_path(p, q);
      if (m.normalizes) {
        EXPECT_TRUE(near(m.f(p, q, T(0)), p, ulps<T>(4))) << m.name;
        EXPECT_TRUE(near(m.f(p, q, T(1)), q2, ulps<T>(4))) << m.name;
      } else {
        EXPECT_EQ(m.f(p, q, T(0)), p) << m.name;
        EXPECT_EQ(m.f(p, q, T(1)), q2) << m.name;
      }
    }
  }
}

// The seed's slide-46 transcription fails the endpoint law at t = 0 (t'(0) = 1 + k), as
// documented; t = 1 holds (t'(1) = 2k − 3k + 1 + k = 1). The value at t = 0: the weights
// (−k, 1 + k) put the result at the 4D angle φ = atan2((1 + k)·sin α, (1 + k)·cos α − k) from p,
// i.e. past q. For p, q 90° apart (α = 45°): k = 0.5069269·(1 − 0.7878088·cos 45°)² = 0.099455,
// 2φ = 1.707253 rad = 97.82° (instead of 0). With q passed negated the signed dot makes
// k = 1.229020 and 2φ = 2.708031 rad = 155.16°: the documented second defect. Budget for the formula check:
// the method's rounding (≈ 13ε in 4D, as in rounding_angle) and the formula's (a few ε), ×2
// for the 3D angle: 32ε.
TYPED_TEST(FastSlerpTest, Slide46LiteralFailsTheEndpointLaw) {
  using T = TypeParam;
  const Quat<T> p = normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)});
  const Quat<T> q = quat_from_axis_angle(normalized(Vec3<T>{T(1), T(2), T(-2)}), deg<T>(90)) * p;
  for (const bool negate : {false, true}) {
    const Quat<T> qq = negate ? -q : q;
    const Quat<T> at0 = slerp_slide46_literal(p, qq, T(0));
    const T angle = angle_between(at0, p);
    const T ca = dot(p, qq);
    const T f = T(T(1) - ORIENT_CONSTANT(T, 0.7878088) * ca);
    const T k = T(ORIENT_CONSTANT(T, 0.5069269) * f * f);
    const T alpha = deg<T>(45);
    const T expected = T(T(2) * math::atan2(T(T(T(1) + k) * math::sin(alpha)), T(T(T(1) + k) * math::cos(alpha) - k)));
    std::printf("  slide46 literal at t = 0 (q %s): angle from p %.6f rad, k = %.6f (endpoint law wants 0)\n",
                negate ? "negated" : "as is", static_cast<double>(angle), static_cast<double>(k));
    EXPECT_GT(angle, deg<T>(90));  // not at p: beyond q
    EXPECT_TRUE(near(angle, expected, ulps<T>(32)));
    EXPECT_TRUE(near(slerp_slide46_literal(p, qq, T(1)), shortest_path(p, qq), ulps<T>(4)));
  }
  // The hand-computed values quoted above, to their sixth decimal (so 1e-6, not an ε bound;
  // float's ε·angle is 2e-7).
  EXPECT_TRUE(near(angle_between(slerp_slide46_literal(p, q, T(0)), p), T(1.707253), T(1e-6)));
  EXPECT_TRUE(near(angle_between(slerp_slide46_literal(p, -q, T(0)), p), T(2.708031), T(1e-6)));
}

// Symmetry: method(p, q, t) and method(q, p, 1 − t) are the same point up to the sign of the
// pair (q' from p's side, p' from q's side). It holds exactly in arithmetic for every method
// (the warps satisfy t'(1 − t) = 1 − t'(t); Eberly's weights are g(1 − t), g(t)); t is dyadic
// so that 1 − t is exact. Each side is within the rounding budget (≈ 13ε in 4D, see
// rounding_angle) of the same exact point: 32ε. The slide-46 form is not symmetric:
// t'(t) + t'(1 − t) = 1 + (1 + k(1 − 2t)²) ≠ 1, so the two differ grossly.
TYPED_TEST(FastSlerpTest, SymmetryUnderReversal) {
  using T = TypeParam;
  for (const MethodInfo<T>& m : methods<T>()) {
    for (const auto& [p, q] : law_pairs<T>()) {
      const T sign = dot(p, q) < T(0) ? T(-1) : T(1);
      for (int i = 1; i < 8; ++i) {
        const T t = T(T(i) / T(8));
        EXPECT_TRUE(near(m.f(q, p, T(T(1) - t)), sign * m.f(p, q, t), ulps<T>(32))) << m.name << " t " << hex(t);
      }
    }
  }
  const std::vector<std::pair<Quat<T>, Quat<T>>> pairs = law_pairs<T>();
  const std::pair<Quat<T>, Quat<T>>& pq = pairs[4];  // 90° apart
  const Quat<T> forward = slerp_slide46_literal(pq.first, pq.second, T(0.75));
  const Quat<T> backward = slerp_slide46_literal(pq.second, pq.first, T(0.25));
  EXPECT_GT(norm(backward - forward), T(0.1));
}

// The normalizing methods return unit quaternions: the fast normalization has ≲ 3.5ε error in
// the norm (|x|² to ≈ 2ε relative, halved by the square root, plus the reciprocal, the square
// root and the product, ½ε each), so 4ε. Eberly's does not normalize: its norm deviates by at
// most its 4D error (|‖r‖ − 1| ≤ |r − slerp| since slerp is unit), plus rounding.
TYPED_TEST(FastSlerpTest, UnitNorm) {
  using T = TypeParam;
  const std::vector<Sample<T>> ss = samples<T>();
  for (const MethodInfo<T>& m : methods<T>()) {
    for (std::size_t i = 0; i < ss.size(); i += 7) {  // every 7th sample: all α and t are visited
      const Sample<T>& s = ss[i];
      const T n = norm(m.f(s.p, s.q, s.t));
      if (m.normalizes) {
        EXPECT_TRUE(near(n, T(1), ulps<T>(4))) << m.name << " t " << hex(s.t);
      } else {
        EXPECT_TRUE(near(n, T(1), T(T(m.max_4d * 1.1) + rounding_4d<T>()))) << m.name << " t " << hex(s.t);
      }
    }
  }
  // Eberly's norm deviation is real, not rounding (it is what the 4D bound measures): at
  // α = π/2, t = ½ the degree-8 estimate is short by about 2.7e-5 (above 100ε even in float).
  const Quat<T> p = Quat<T>::identity();
  const Quat<T> q{T(0), T(1), T(0), T(0)};  // 180° about x: α = π/2
  EXPECT_GT(math::abs(T(norm(slerp_eberly<8, EberlyLambda::revised2023>(p, q, T(0.5))) - T(1))), T(1e-5));
}

// ---- precision: constants and float code paths ------------------------------------------------------

template <class T>
T parse(const char* text) {
  if constexpr (std::is_same_v<T, float>) {
    return std::strtof(text, nullptr);
  } else if constexpr (std::is_same_v<T, double>) {
    return std::strtod(text, nullptr);
  } else if constexpr (std::is_same_v<T, long double>) {
    return std::strtold(text, nullptr);
  } else {
    return T(text);
  }
}

// ORIENT_CONSTANT gives the nearest T to the published decimal (what the correctly rounding
// strto* and MPFR's parser give), not the double nearest to it: in MPFR the two differ.
// Eberly's u_i = 1/(i(2i+1)) and v_i = i/(2i+1) are computed in T from integers: correctly
// rounded quotients, so u_i·i(2i+1) = 1 within ε (½ulp for the quotient, ½ulp for the check's
// product).
TYPED_TEST(FastSlerpTest, ConstantsAreNearestInT) {
  using T = TypeParam;
  EXPECT_EQ(ORIENT_CONSTANT(T, 0.7878088), parse<T>("0.7878088"));
  EXPECT_EQ(ORIENT_CONSTANT(T, 0.58549219), parse<T>("0.58549219"));
  EXPECT_EQ(ORIENT_CONSTANT(T, 1.9166674811124804201), parse<T>("1.9166674811124804201"));
  EXPECT_EQ(detail::eberly_lambda_2023<T>()[15], parse<T>("1.9166674811124804201"));
  EXPECT_EQ(detail::eberly_lambda_restricted<T>()[11], parse<T>("1.1598375000000000767"));
  if constexpr (std::is_same_v<T, mpfr100>) {
    EXPECT_NE(ORIENT_CONSTANT(T, 0.7878088), T(0.7878088));  // the double literal is 1e-17 off
  }
  const detail::EberlyCoefficients<T, 8>& c = detail::eberly_coefficients<T, 8, EberlyLambda::paper2011>();
  for (int i = 1; i < 8; ++i) {
    EXPECT_TRUE(near(T(c.u[i] * T(i * (2 * i + 1))), T(1), ulps<T>(1))) << i;
    EXPECT_TRUE(near(T(c.v[i] * T(2 * i + 1)), T(i), T(T(i) * ulps<T>(1)))) << i;
  }
  // The scaled last pair: u_8 = λ_8/136, v_8 = 8λ_8/17 (one more rounding for 8λ_8: exact, 8 is
  // a power of two).
  const T lambda8 = detail::eberly_lambda_2011<T>()[7];
  EXPECT_TRUE(near(T(c.u[8] * T(136)), lambda8, T(lambda8 * ulps<T>(1))));
  EXPECT_TRUE(near(T(c.v[8] * T(17)), T(T(8) * lambda8), T(T(8) * lambda8 * ulps<T>(1))));
  if constexpr (std::is_same_v<T, mpfr100>) {
    EXPECT_NE(c.u[3], T(1.0 / 21.0));  // not computed through double
  }
}

// Float code stays in float: every method returns Quat<float> for float input, and the build
// compiles this file (and the header) with -Wdouble-promotion -Werror, so any float → double
// promotion inside the methods would fail to compile. (ORIENT_CONSTANT gives float literals.)
TEST(FastSlerpFloat, FloatCodePathsStayInFloat) {
  const Quat<float> p = Quat<float>::identity();
  const Quat<float> q{0.0f, 1.0f, 0.0f, 0.0f};
  static_assert(std::is_same_v<decltype(slerp_blow_article(p, q, 0.5f)), Quat<float>>);
  static_assert(std::is_same_v<decltype(slerp_blow_code(p, q, 0.5f)), Quat<float>>);
  static_assert(std::is_same_v<decltype(slerp_kapoulkine_k0(p, q, 0.5f)), Quat<float>>);
  static_assert(
      std::is_same_v<decltype(slerp_kapoulkine_k2<KapoulkineCoefficients::notebook>(p, q, 0.5f)), Quat<float>>);
  static_assert(std::is_same_v<decltype(slerp_eberly<8, EberlyLambda::paper2011>(p, q, 0.5f)), Quat<float>>);
  static_assert(std::is_same_v<decltype(slerp_eberly_restricted<12>(p, q, 0.5f)), Quat<float>>);
  static_assert(std::is_same_v<decltype(slerp_slide46_literal(p, q, 0.5f)), Quat<float>>);
  static_assert(std::is_same_v<decltype(ORIENT_CONSTANT(float, 0.7878088)), float>);
  EXPECT_EQ(ORIENT_CONSTANT(float, 0.7878088), 0.7878088f);
  // 180° about x at t = ½ is 90° about x: (cos 45°, sin 45°, 0, 0); Kapoulkine K2 is within its
  // measured bound there (α = π/2 is its worst case) plus the float rounding allowance.
  const Quat<float> r = slerp_kapoulkine_k2(p, q, 0.5f);
  EXPECT_TRUE(same_rotation(r, Quat<float>{0.70710678f, 0.70710678f, 0.0f, 0.0f},
                            static_cast<float>(7.761941e-04 * 1.1) + ulps<float>(32)));
}

}  // namespace
}  // namespace orient::test
