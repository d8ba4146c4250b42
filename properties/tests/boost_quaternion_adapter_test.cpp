// Unit tests of the Boost.Math quaternion adapter (backends/boost_quaternion.hpp) on known
// rotations, in float and double. They prove the mapping of Boost's conventions onto orient's —
// (a, b, c, d) = (w, x, y, z), the Hamilton product, the right division a/b = a·b⁻¹ behind the
// inverse and the sandwich, abs (not the squared "Cayley" norm) behind normalize, exp(0, r/2)
// as the rotation of a rotation vector — so that a property failure against Boost is Boost's
// and not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/quat.hpp>

#include "adapter_test_support.hpp"
#include "backends/boost_quaternion.hpp"

namespace {

using orient::Axis;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

// ---- api_functions() inventory (backend.hpp, ApiFunction) ----------------------------------------
// The names a wrapped_by may use: the capabilities of library_functions(), "interpolate[<name>]" of
// each interpolator, "euler.to_quat[<name>]" / "euler.from_quat[<name>]" of each Euler convention
// (orient::name of its sequence, " #2" for a second convention of the same sequence, as the
// catalogue names its properties).
template <class B>
std::set<std::string> api_wrapper_names() {
  std::set<std::string> names;
  for (const auto& [capability, function] : B::library_functions()) names.insert(capability);
  if constexpr (orientcheck::HasInterpolators<B>)
    for (const auto& m : B::interpolators()) names.insert("interpolate[" + m.name + "]");
  if constexpr (orientcheck::HasEuler<B>) {
    const auto cs = B::euler_conventions();
    for (std::size_t i = 0; i < cs.size(); ++i) {
      std::string n(orient::name(cs[i].sequence));
      int same = 1;
      for (std::size_t j = 0; j < i; ++j)
        if (cs[j].sequence == cs[i].sequence) ++same;
      if (same > 1) n += " #" + std::to_string(same);
      names.insert("euler.to_quat[" + n + "]");
      if (cs[i].from_quat) names.insert("euler.from_quat[" + n + "]");
    }
  }
  return names;
}
/// The identifier an entry's cited header line must contain: the function's name before its
/// argument list, first of "a / b" alternatives, without template arguments and qualification
/// ("Eigen::QuaternionBase::slerp" -> "slerp", "glm::qua operator*(qua, qua)" -> "operator*").
inline std::string api_key(std::string f) {
  f = f.substr(0, f.find('('));
  f = f.substr(0, f.find(" / "));
  f = f.substr(0, f.find('/'));
  std::string plain;
  int depth = 0;
  for (const char c : f) {
    if (c == '<') ++depth;
    else if (c == '>') --depth;
    else if (depth == 0) plain += c;
  }
  plain.erase(plain.find_last_not_of(' ') + 1);
  if (const std::size_t q = plain.rfind("::"); q != std::string::npos) plain.erase(0, q + 2);
  if (const std::size_t sp = plain.rfind(' '); sp != std::string::npos) plain.erase(0, sp + 1);
  return plain;
}
inline std::string without_blanks(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; }), s.end());
  return s;
}
/// Every entry has exactly one of wrapped_by / reason; a wrapped_by names a capability of
/// library_functions(), an interpolator or an Euler convention of B; the header "path:line" exists
/// under /usr/include and that line names the function (api_key); no entry is listed twice; every
/// interpolator wraps at least one listed function.
template <class B>
void expect_api_functions_consistent() {
  const std::set<std::string> names = api_wrapper_names<B>();
  const std::vector<orientcheck::ApiFunction> api = B::api_functions();
  ASSERT_FALSE(api.empty());
  std::set<std::string> seen, used;
  for (const orientcheck::ApiFunction& f : api) {
    SCOPED_TRACE(f.function + " @ " + f.header);
    EXPECT_FALSE(f.function.empty());
    EXPECT_NE(f.wrapped_by.empty(), f.reason.empty()) << "exactly one of wrapped_by / reason";
    if (!f.wrapped_by.empty()) {
      EXPECT_EQ(names.count(f.wrapped_by), 1U) << "wrapped_by '" << f.wrapped_by << "' is no capability of the backend";
      used.insert(f.wrapped_by);
    }
    EXPECT_TRUE(seen.insert(f.function + " @ " + f.header).second) << "listed twice";
    const std::size_t colon = f.header.rfind(':');
    ASSERT_NE(colon, std::string::npos) << "header is not path:line";
    const int line = std::stoi(f.header.substr(colon + 1));
    std::ifstream in("/usr/include/" + f.header.substr(0, colon));
    ASSERT_TRUE(in.good()) << "cannot open /usr/include/" << f.header.substr(0, colon);
    std::string text;
    int read = 0;
    while (read < line && std::getline(in, text)) ++read;
    ASSERT_EQ(read, line) << "the header has fewer lines";
    const std::string key = api_key(f.function);
    ASSERT_FALSE(key.empty());
    EXPECT_NE(without_blanks(text).find(without_blanks(key)), std::string::npos)
        << f.header << " reads \"" << text << "\", which does not name " << key;
  }
  if constexpr (orientcheck::HasInterpolators<B>) {
    for (const auto& m : B::interpolators()) {
      EXPECT_EQ(used.count("interpolate[" + m.name + "]"), 1U) << "interpolator " << m.name << " wraps no listed function";
    }
  }
}

template <class T>
class BoostQuaternionAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BoostQuaternionAdapter, Scalars);

TYPED_TEST(BoostQuaternionAdapter, VersionIs174) {
  using B = orientcheck::backends::BoostQuaternionBackend<TypeParam>;
  EXPECT_EQ(B::version(), "1.74.0");
  EXPECT_EQ(B::name, "boost_quaternion");
}

TYPED_TEST(BoostQuaternionAdapter, ComponentOrderIsRealPartFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  // Distinct components: a (w, x, y, z) ↔ (x, y, z, w) mix-up would permute them.
  const Quat<T> q{T(1), T(2), T(3), T(4)};
  const Quat<T> c = B::conjugate(q);
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(-2));
  EXPECT_EQ(c.y, T(-3));
  EXPECT_EQ(c.z, T(-4));
  // 1/q = conj(q)/|q|² with |q|² = 30: the real part stays the real part.
  expect_quat(B::inverse(q), Quat<T>{T(1) / T(30), T(-2) / T(30), T(-3) / T(30), T(-4) / T(30)});
  // normalize divides by abs (|q| = √30), not by norm (Boost's Cayley norm |q|² = 30).
  const Quat<T> n = B::normalize(q);
  const T s = std::sqrt(T(30));
  expect_quat(n, Quat<T>{T(1) / s, T(2) / s, T(3) / s, T(4) / s});
  expect_quat(B::normalize(Quat<T>{T(0), T(3), T(0), T(4)}), Quat<T>{T(0), T(0.6), T(0), T(0.8)});
}

TYPED_TEST(BoostQuaternionAdapter, HamiltonProductIJIsK) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  expect_quat(B::multiply(i, j), k);  // Hamilton: ij = k (JPL: −k)
  expect_quat(B::multiply(j, i), Quat<T>{T(0), T(0), T(0), T(-1)});
  expect_quat(B::multiply(k, k), Quat<T>{T(-1), T(0), T(0), T(0)});
  expect_quat(B::multiply(i, B::multiply(j, k)), Quat<T>{T(-1), T(0), T(0), T(0)});  // ijk = −1
  // The full product on asymmetric operands equals orient's.
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_quat(B::multiply(a, b), a * b);
}

TYPED_TEST(BoostQuaternionAdapter, MultiplyAppliesRightOperandFirst) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  // 90° about x, then 90° about z: x ↦ x ↦ y; y ↦ z ↦ z (rotated by Boost's own sandwich).
  const Quat<T> rx = about(Axis::x, pi<T>() / 2), rz = about(Axis::z, pi<T>() / 2);
  const Quat<T> both = B::multiply(rz, rx);
  expect_vec(B::rotate_sandwich(both, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate_sandwich(both, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  expect_vec(B::rotate_sandwich(both, p), B::rotate_sandwich(rz, B::rotate_sandwich(rx, p)));
}

TYPED_TEST(BoostQuaternionAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  expect_vec(B::rotate_sandwich(q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  expect_vec(B::rotate_sandwich(q, Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(-1), T(0), T(0)});
  // −q rotates the same way (q·p·q⁻¹ is even in q).
  expect_vec(B::rotate_sandwich(Quat<T>(-q), Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
  // The sandwich divides by q (a true inverse), so a non-unit q rotates by normalize(q).
  expect_vec(B::rotate_sandwich(T(3) * q, Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(1), T(0)});
}

TYPED_TEST(BoostQuaternionAdapter, SandwichOfAnAsymmetricRotationIsOrients) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> q = asymmetric<T>();
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  // The inverse rotation (a conjugation mix-up, q⁻¹·p·q) would fail here.
  expect_vec(B::rotate_sandwich(q, p), orient::rotate(q, p));
}

TYPED_TEST(BoostQuaternionAdapter, RotationVectorByExp) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2);
  expect_quat(B::from_rotation_vector(Vec3<T>{T(0), T(0), pi<T>() / 2}), z90);
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(2)});
  expect_quat(B::from_rotation_vector(T(2.5) * axis), orient::quat_from_axis_angle(axis, T(2.5)));
  // exp(0) is the identity, and a tiny rotation vector keeps its relative accuracy
  // (sinc_pi's Taylor branch): (1, r/2) to the last bit.
  expect_quat(B::from_rotation_vector(Vec3<T>{T(0), T(0), T(0)}), Quat<T>::identity());
  const T tiny = T(1e-30);
  const Quat<T> t = B::from_rotation_vector(Vec3<T>{T(0), tiny, T(0)});
  EXPECT_EQ(t.w, T(1));
  EXPECT_NEAR(t.y / (tiny / T(2)), T(1), tol<T>());
  EXPECT_EQ(t.x, T(0));
  EXPECT_EQ(t.z, T(0));
}

TYPED_TEST(BoostQuaternionAdapter, InverseIsAnInverse) {
  using T = TypeParam;
  using B = orientcheck::backends::BoostQuaternionBackend<T>;
  const Quat<T> q{T(0.5), T(-1.5), T(2), T(0.25)};
  expect_quat(B::multiply(q, B::inverse(q)), Quat<T>::identity());
  expect_quat(B::multiply(B::inverse(q), q), Quat<T>::identity());
  const Quat<T> u = asymmetric<T>();
  expect_quat(B::inverse(u), B::conjugate(u));
}

// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
// evidence quoting the installed header line it cites.
TYPED_TEST(BoostQuaternionAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  using B = orientcheck::backends::BoostQuaternionBackend<TypeParam>;
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B::declared_conventions());
}

TYPED_TEST(BoostQuaternionAdapter, ApiFunctionsAreWrappedOrGiveAReason) {
  expect_api_functions_consistent<orientcheck::backends::BoostQuaternionBackend<TypeParam>>();
}

}  // namespace
