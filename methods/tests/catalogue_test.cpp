// The method catalogue: every entry complete and unique, the families' degrees contiguous, and
// each entry's traits true of the method it names, evaluated in double on a few inputs (the
// property catalogue then holds every method to its traits on random inputs, in every precision).
#include <orientcheck/methods/catalogue.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/quat.hpp>

namespace {

using orientcheck::methods::catalogue;
using orientcheck::methods::Family;
using orientcheck::methods::MethodInfo;
// Long double: ε = 1.1e-19, so that the most accurate approximation (eberly_restricted_12, 1.8e-14
// rad) is still told apart from exact slerp, which double's rounding (~1e-15) cannot.
using L = long double;
using Q = orient::Quat<L>;

TEST(MethodCatalogue, EntriesAreCompleteAndUnique) {
  std::set<std::string> names;
  for (const MethodInfo& m : catalogue()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name << " twice";
    EXPECT_FALSE(m.functions.empty()) << m.name;
    EXPECT_FALSE(m.formula.empty()) << m.name;
    EXPECT_FALSE(m.source.empty()) << m.name;
    EXPECT_EQ(orientcheck::methods::find(m.name), &m);
  }
  EXPECT_EQ(orientcheck::methods::find("eigen.slerp"), nullptr);
  // 62 = lerp, nlerp, 2 exact slerps, 2 Blow, 6 Kapoulkine, 5 polyslerp, 16 + 16 Eberly,
  // 12 restricted Eberly, the slide-46 literal: the count accuracy/README.md quotes.
  EXPECT_EQ(catalogue().size(), 62u);
}

// Each family has members, one main member per degree, and the degrees of the ordered families
// are contiguous (the report's colour ramps span them).
TEST(MethodCatalogue, FamiliesHaveContiguousDegrees) {
  for (const auto& f : orientcheck::methods::families()) {
    std::map<int, int> main_members;
    for (const MethodInfo& m : catalogue())
      if (m.family == f.family && !m.variant) ++main_members[m.degree];
    ASSERT_FALSE(main_members.empty()) << f.id;
    int expected = main_members.begin()->first;
    for (const auto& [degree, count] : main_members) {
      EXPECT_EQ(degree, expected++) << f.id;
      EXPECT_EQ(count, 1) << f.id << " degree " << degree;
    }
  }
}

// The constants: Blow's A and K, Kapoulkine's 3 (K0) or 7 (K1, K2), polyslerp's generated ones
// (3, 7, 12, 18, 25 for degrees 1..5: lib/include/orient/polyslerp_coefficients.hpp); their
// values are checked against lib/'s functions in accuracy/tests/fit_test.cpp (MatchesOrientsMethodsInMpfr).
TEST(MethodCatalogue, ConstantsHaveTheSizeOfTheirForm) {
  const std::map<int, std::size_t> polyslerp_sizes = {{1, 3}, {2, 7}, {3, 12}, {4, 18}, {5, 25}};
  for (const MethodInfo& m : catalogue()) {
    switch (m.family) {
      case Family::blow: EXPECT_EQ(m.constants.size(), 2u) << m.name; break;
      case Family::kapoulkine: EXPECT_EQ(m.constants.size(), m.degree == 0 ? 3u : 7u) << m.name; break;
      case Family::polyslerp: EXPECT_EQ(m.constants.size(), polyslerp_sizes.at(m.degree)) << m.name; break;
      default: EXPECT_TRUE(m.constants.empty()) << m.name;
    }
  }
}

// The representatives: every member of the families without degrees (linear, exact slerp, Blow,
// the defective literal) and the lowest and highest degree of the others, 17 in all; the
// selection visits exactly the entries flagged so.
TEST(MethodCatalogue, RepresentativesAreTheFamiliesExtremes) {
  std::set<std::string> flagged, visited;
  for (const MethodInfo& m : catalogue())
    if (m.representative) flagged.insert(m.name);
  orientcheck::methods::for_each_method<orientcheck::methods::Selection::representatives>(
      [&visited](const MethodInfo& info, const auto&) { visited.insert(info.name); });
  EXPECT_EQ(flagged, visited);
  EXPECT_EQ(flagged.size(), 17u);
  for (const auto& f : orientcheck::methods::families()) {
    int lo = 1000, hi = -1;
    for (const MethodInfo& m : catalogue())
      if (m.family == f.family) lo = std::min(lo, m.degree), hi = std::max(hi, m.degree);
    for (const MethodInfo& m : catalogue()) {
      if (m.family != f.family) continue;
      const bool extreme = !m.variant && (m.degree == lo || m.degree == hi);
      const bool without_degrees = lo == hi;
      EXPECT_EQ(m.representative, without_degrees || extreme) << m.name;
    }
  }
}

/// A few key pairs: rotations of 10°, 90°, 170° and 179.9° between p and q, q also negated.
std::vector<std::pair<Q, Q>> pairs() {
  const Q p = orient::normalized(Q{0.3L, -0.5L, 0.7L, 0.2L});
  std::vector<std::pair<Q, Q>> out;
  for (const L deg : {10.0L, 90.0L, 170.0L, 179.9L}) {
    const Q r = orient::quat_from_axis_angle(orient::normalized(orient::Vec3<L>{1, 2, -2}), deg * orient::pi<L>() / 180);
    out.push_back({p, r * p});
    out.push_back({p, -(r * p)});
  }
  return out;
}

/// The rotation angle between a and b, of any nonzero norm (Eberly's and lerp's results are not unit).
L rotation_distance(const Q& a, const Q& b) { return orient::angle_between(orient::normalized(a), orient::normalized(b)); }

// The traits, on the inputs above in long double. Tolerances: 1e-12 rad or 1e-12 in norm for the
// exact-arithmetic identities (long double rounding of these formulas is below 1e-17); a trait
// that is false must show an effect above 1e-16 (the smallest one, eberly_restricted_12's
// distance from slerp, is 1.7e-14 at these inputs; rounding stays below 1e-17).
TEST(MethodCatalogue, TraitsAreWhatTheMethodsDo) {
  constexpr L exact = 1e-12L, effect = 1e-16L;
  orientcheck::methods::for_each_method([&](const MethodInfo& info, const auto& f) {
    const auto& tr = info.traits;
    L worst_norm = 0, worst_symmetry = 0, worst_slerp = 0, worst_start = 0, worst_end = 0;
    bool path_short = true;
    for (const auto& [p, q] : pairs()) {
      const Q q_short = orient::dot(p, q) < 0 ? -q : q;
      for (const L t : {0.0L, 0.1L, 0.25L, 0.5L, 0.8L, 1.0L}) {
        const Q r = f(p, q, t);
        worst_norm = std::max(worst_norm, std::abs(orient::norm(r) - 1));
        worst_symmetry = std::max(worst_symmetry, rotation_distance(r, f(q, p, L(1 - t))));
        worst_slerp = std::max(worst_slerp, rotation_distance(r, orient::slerp(p, q, t, orient::Path::shortest)));
        // On the short arc, the result is closer (as a 4D vector) to q' than to −q' at t = 1/2.
        if (t == 0.5L && orient::dot(orient::normalized(r), q_short) < 0) path_short = false;
      }
      worst_start = std::max(worst_start, rotation_distance(f(p, q, L(0)), p));
      worst_end = std::max(worst_end, rotation_distance(f(p, q, L(1)), q));
    }
    if (tr.normalizes) {
      EXPECT_LT(worst_norm, exact) << info.name << " claims unit output";
    } else {
      EXPECT_GT(worst_norm, effect) << info.name << " is unit: it normalizes";
    }
    if (tr.exact_slerp) {
      EXPECT_LT(worst_slerp, exact) << info.name << " claims exact slerp";
    } else {
      EXPECT_GT(worst_slerp, effect) << info.name << " is exact slerp";
    }
    if (tr.symmetric) {
      EXPECT_LT(worst_symmetry, exact) << info.name << " claims symmetry";
    } else {
      EXPECT_GT(worst_symmetry, effect) << info.name;
    }
    if (tr.endpoints && !tr.known_defective) {
      EXPECT_LT(worst_start, exact) << info.name;
      EXPECT_LT(worst_end, exact) << info.name;
    }
    if (tr.known_defective) {
      EXPECT_GT(worst_start, effect) << info.name << ": the known failure endpoint_start no longer fails";
    }
    if (tr.shortest_path && !tr.known_defective) {
      EXPECT_TRUE(path_short) << info.name << " claims the short arc";
    }
  });
}

}  // namespace
