// The generators reach the edge-case classes they promise (generators.hpp), in float and double:
// drawn 2000 times at RapidCheck's full size, each class occurs. CTest label: properties.
#include <gtest/gtest.h>

#include <rapidcheck.h>

#include <map>
#include <string>

#include "orientcheck/classify.hpp"
#include "orientcheck/generators.hpp"

namespace {

using orient::Quat;
using orient::Vec3;

template <class V>
std::vector<V> sample(const rc::Gen<V>& g, int n, std::uint64_t seed) {
  std::vector<V> out;
  rc::Random random(seed);
  for (int i = 0; i < n; ++i) {
    rc::Random r = random.split();
    out.push_back(g(r, orientcheck::gen::kFullSize).value());
  }
  return out;
}

template <class T>
class GeneratorsTest : public ::testing::Test {};
using Types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(GeneratorsTest, Types);

TYPED_TEST(GeneratorsTest, RotationsHitEveryClass) {
  using T = TypeParam;
  std::map<std::string, int> seen;
  bool subnormal_angle = false, negative_w = false;
  for (const Quat<T>& q : sample(orientcheck::gen::rotation<T>(), 2000, 1)) {
    seen[orientcheck::rotation_class(q)]++;
    const T angle = orient::rotation_angle(q);
    if (angle > T(0) && angle < std::numeric_limits<T>::min()) subnormal_angle = true;
    if (q.w < T(0)) negative_w = true;
    EXPECT_TRUE(orient::is_unit(q)) << orientcheck::exact(q);
  }
  for (const char* c : {"rotation: near identity (angle < sqrt(eps))", "rotation: near pi",
                        "rotation: about an exact axis", "rotation: generic"})
    EXPECT_GT(seen[c], 0) << c;
  EXPECT_TRUE(subnormal_angle) << "no rotation angle in the subnormal range";
  EXPECT_TRUE(negative_w);
}

TYPED_TEST(GeneratorsTest, PairsHitEveryClass) {
  using T = TypeParam;
  int opposite = 0, equal = 0, near_plus = 0, near_minus = 0, obtuse = 0;
  for (const auto& [p, q] : sample(orientcheck::gen::rotation_pair<T>(), 2000, 2)) {
    const T d = orient::dot(p, q);
    if (p == -q) ++opposite;
    else if (p == q) ++equal;
    else if (T(1) - d <= T(8) * std::numeric_limits<T>::epsilon()) ++near_plus;
    else if (T(1) + d <= T(8) * std::numeric_limits<T>::epsilon()) ++near_minus;
    else if (d < T(0)) ++obtuse;
  }
  EXPECT_GT(opposite, 0);
  EXPECT_GT(equal, 0);
  EXPECT_GT(near_plus, 0) << "no pair with p.q within 8 ulp of +1";
  EXPECT_GT(near_minus, 0) << "no pair with p.q within 8 ulp of -1";
  EXPECT_GT(obtuse, 0);
}

TYPED_TEST(GeneratorsTest, VectorPairsHitParallelAndAntiparallel) {
  using T = TypeParam;
  int par = 0, anti = 0, near_par = 0, near_anti = 0;
  for (const auto& [a, b] : sample(orientcheck::gen::vector_pair<T>(), 2000, 3)) {
    const Vec3<T> u = orient::normalized(a), v = orient::normalized(b);
    const T s = orient::norm(orient::cross(u, v));
    const T c = orient::dot(u, v);
    if (s == T(0)) (c > T(0) ? par : anti)++;
    else if (s < T(1e-3)) (c > T(0) ? near_par : near_anti)++;
  }
  EXPECT_GT(par, 0);
  EXPECT_GT(anti, 0);
  EXPECT_GT(near_par, 0);
  EXPECT_GT(near_anti, 0);
}

TYPED_TEST(GeneratorsTest, NonUnitNormsSpanTheRange) {
  using T = TypeParam;
  T smallest = std::numeric_limits<T>::max(), largest = T(0);
  for (const Quat<T>& q : sample(orientcheck::gen::non_unit_quaternion<T>(), 2000, 4)) {
    const T n = orient::norm(q);
    smallest = std::min(smallest, n);
    largest = std::max(largest, n);
  }
  // Within 2^16 of both ends of the exponent range.
  EXPECT_LT(smallest, std::ldexp(T(1), std::numeric_limits<T>::min_exponent + 16));
  EXPECT_GT(largest, std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 16));
}

TYPED_TEST(GeneratorsTest, FiniteScalarsReachSubnormalsAndHugeValues) {
  using T = TypeParam;
  bool subnormal = false, huge = false, negative = false;
  for (const T x : sample(orientcheck::gen::any_finite<T>(), 4000, 5)) {
    EXPECT_TRUE(std::isfinite(x));
    if (x != T(0) && std::fabs(x) < std::numeric_limits<T>::min()) subnormal = true;
    if (std::fabs(x) > std::numeric_limits<T>::max() / T(2)) huge = true;
    if (x < T(0)) negative = true;
  }
  EXPECT_TRUE(subnormal);
  EXPECT_TRUE(huge);
  EXPECT_TRUE(negative);
}

TYPED_TEST(GeneratorsTest, UnitRealHasBothEndpoints) {
  using T = TypeParam;
  bool zero = false, one = false;
  for (const T t : sample(orientcheck::gen::unit_real<T>(), 2000, 6)) {
    EXPECT_GE(t, T(0));
    EXPECT_LE(t, T(1));
    zero |= t == T(0);
    one |= t == T(1);
  }
  EXPECT_TRUE(zero);
  EXPECT_TRUE(one);
}

}  // namespace
