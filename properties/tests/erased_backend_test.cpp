// Unit tests of the type-erased backend (erased_backend.hpp, capabilities.hpp): a backend's
// table has exactly the capabilities its adapter defines, the catalogue compiled once per
// scalar type registers a law only when the table has every capability the law needs (n/a with
// the reason otherwise), and calling a missing capability is an error, never a silent pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "backends/orient_core.hpp"
#include "orientcheck/capabilities.hpp"
#include "orientcheck/erased_backend.hpp"
#include "orientcheck/erased_catalogue.hpp"
#include "orientcheck/registry.hpp"
#include "orientcheck/traced.hpp"

namespace {

using orientcheck::Capability;
using orientcheck::Quat;

/// A library with a product only.
struct MultiplyOnly {
  using scalar = double;
  static constexpr std::string_view name = "multiply_only";
  static std::string version() { return "1"; }
  static Quat<double> multiply(const Quat<double>& a, const Quat<double>& b) { return a * b; }
  static std::map<std::string, std::string> library_functions() { return {{"multiply", "operator*"}}; }
};

/// A library with a product, a vector rotation and one interpolator.
struct ProductRotateSlerp {
  using scalar = double;
  static constexpr std::string_view name = "product_rotate_slerp";
  static std::string version() { return "1"; }
  static Quat<double> multiply(const Quat<double>& a, const Quat<double>& b) { return a * b; }
  static orient::Vec3<double> rotate(const Quat<double>& q, const orient::Vec3<double>& p) { return orient::rotate(q, p); }
  static std::vector<orientcheck::Interpolator<double>> interpolators() {
    orientcheck::Interpolator<double> m;
    m.name = "slerp";
    m.functions = "orient::slerp";
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<double>& p, const Quat<double>& q, const double& t) { return orient::slerp(p, q, t, orient::Path::shortest); };
    return {m};
  }
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "operator*"}, {"rotate", "rotate"}, {"interpolate", "slerp"}};
  }
};

const orientcheck::Property* find(const orientcheck::Registry& r, const std::string& id) {
  for (const auto& p : r.properties())
    if (p.id == id) return &p;
  return nullptr;
}

TEST(Capabilities, NamesFollowTheList) {
  EXPECT_EQ(orientcheck::capability_name(Capability::multiply), "multiply");
  EXPECT_EQ(orientcheck::capability_name(Capability::interpolate_matrices), "interpolate_matrices");
  EXPECT_EQ(orientcheck::capability_name(Capability::interpolators), "interpolators");
  EXPECT_EQ(orientcheck::capability_name(Capability::checks_bad_input), "checks_bad_input");
  const std::set<std::string_view> unique(orientcheck::capability_names.begin(), orientcheck::capability_names.end());
  EXPECT_EQ(unique.size(), orientcheck::capability_count);
}

TEST(Capabilities, ConceptsDetectTheMembers) {
  static_assert(orientcheck::HasMultiply<MultiplyOnly>);
  static_assert(!orientcheck::HasRotate<MultiplyOnly>);
  static_assert(!orientcheck::HasInterpolators<MultiplyOnly>);
  static_assert(orientcheck::HasInterpolators<ProductRotateSlerp>);
  static_assert(orientcheck::HasRotate<orientcheck::Traced<ProductRotateSlerp>>);
  static_assert(!orientcheck::HasToMatrix<orientcheck::Traced<ProductRotateSlerp>>);
  static_assert(orientcheck::traces_every_capability<orientcheck::backends::OrientCore<double>>());
  SUCCEED();
}

TEST(ErasedBackend, TheTableHasExactlyTheAdaptersCapabilities) {
  const auto t = orientcheck::erase_backend<orientcheck::Traced<ProductRotateSlerp>>();
  EXPECT_EQ(t->name, "product_rotate_slerp");
  EXPECT_EQ(t->capability_list(), (std::vector<std::string>{"multiply", "rotate", "interpolators"}));
  EXPECT_TRUE(t->has_library_functions);
  EXPECT_FALSE(t->has_declared_conventions);
  EXPECT_FALSE(t->checks_bad_input);
  // The table calls the library.
  const orientcheck::ErasedBackend<double> bk(t.get(), nullptr);
  const Quat<double> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  EXPECT_EQ(bk.multiply(i, j), (Quat<double>{0, 0, 0, 1}));
  EXPECT_EQ(bk.interpolators().size(), 1u);
}

TEST(ErasedBackend, CallingAMissingCapabilityThrows) {
  const auto t = orientcheck::erase_backend<MultiplyOnly>();
  const orientcheck::ErasedBackend<double> bk(t.get(), nullptr);
  EXPECT_THROW(bk.to_matrix(Quat<double>::identity()), std::logic_error);
  EXPECT_THROW(bk.interpolators(), std::logic_error);
}

TEST(ErasedBackend, LawsWithoutTheirCapabilitiesAreNotApplicable) {
  const orientcheck::Registry r = orientcheck::erased_catalogue(orientcheck::erase_backend<MultiplyOnly>());
  const auto* assoc = find(r, "concat.associative");
  ASSERT_NE(assoc, nullptr);
  EXPECT_TRUE(assoc->applicable());
  const auto* homo = find(r, "concat.matrix_homomorphism");  // needs multiply and to_matrix
  ASSERT_NE(homo, nullptr);
  EXPECT_FALSE(homo->applicable());
  EXPECT_EQ(homo->not_applicable, "backend has no multiply, to_matrix");  // the law's needs, as it states them
  const auto* interp = find(r, "interp.*");
  ASSERT_NE(interp, nullptr);
  EXPECT_FALSE(interp->applicable());
  // Every applicable law of a multiply-only backend calls nothing else: run each once.
  rc::detail::TestParams params;
  params.seed = 7;
  params.maxSuccess = 20;
  params.maxSize = 100;
  int ran = 0;
  for (const auto& p : r.properties()) {
    if (!p.applicable()) continue;
    const orientcheck::Outcome o = orientcheck::run(p, "multiply_only/" + p.id, params);
    EXPECT_NE(o.status, orientcheck::Status::error) << p.id << ": " << o.message;
    ++ran;
  }
  // concat.associative, .identity, .commutator and robust.multiply: the laws of a product alone.
  EXPECT_EQ(ran, 4);
}

TEST(ErasedBackend, InterpolatorsRegisterOnePropertyPerMethod) {
  const orientcheck::Registry r =
      orientcheck::erased_catalogue(orientcheck::erase_backend<orientcheck::Traced<ProductRotateSlerp>>());
  const auto* endpoint = find(r, "interp.endpoint_start[slerp]");
  ASSERT_NE(endpoint, nullptr);
  EXPECT_TRUE(endpoint->applicable());
  rc::detail::TestParams params;
  params.seed = 3;
  params.maxSuccess = 50;
  params.maxSize = 100;
  EXPECT_EQ(orientcheck::run(*endpoint, "p/interp.endpoint_start[slerp]", params).status, orientcheck::Status::pass);
  const auto* euler = find(r, "euler.angles_roundtrip");
  ASSERT_NE(euler, nullptr);
  EXPECT_FALSE(euler->applicable());
}

TEST(ErasedBackend, OrientsCoreHasEveryLawButItsOwnAbsences) {
  const orientcheck::Registry r =
      orientcheck::erased_catalogue(orientcheck::erase_backend<orientcheck::backends::OrientCore<double>>());
  std::vector<std::string> na;
  for (const auto& p : r.properties())
    if (!p.applicable()) na.push_back(p.id + ": " + p.not_applicable);
  // orient's core has every capability of capabilities.hpp: nothing is n/a.
  EXPECT_TRUE(na.empty()) << na.front();
  EXPECT_GT(r.properties().size(), 200u);
}

}  // namespace
