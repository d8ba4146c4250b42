// Tests of Traced<B> (orientcheck/traced.hpp), the evidence behind every conformance finding:
// planted defects in toy backends must be attributed with the right kind of error, a correct
// backend must agree with the MPFR reference, and the wrapper must have exactly the wrapped
// backend's capabilities. CTest label: conformance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>

#include "orientcheck/erased_catalogue.hpp"
#include "orientcheck/registry.hpp"
#include "orientcheck/traced.hpp"

namespace {

using orientcheck::Trace;
using orientcheck::ErrorKind;
using orientcheck::EulerAngles;
using orientcheck::Quat;
using orientcheck::Traced;
using orientcheck::Vec3;

/// A toy library with planted defects: inverse() forgets to divide by |q|² (right for unit q
/// only), rotate() rotates by the conjugate (the passive/active mix-up), normalize() returns
/// NaN for tiny q, and slerp is nlerp (not exact slerp, as it claims).
struct Toy {
  using scalar = double;
  static constexpr std::string_view name = "toy";
  static std::string version() { return "1"; }
  static std::map<std::string, std::string> library_functions() {
    return {{"multiply", "toy::mul"}, {"inverse", "toy::inv"}, {"rotate", "toy::rot"}, {"normalize", "toy::norm"}};
  }
  static Quat<double> multiply(const Quat<double>& a, const Quat<double>& b) { return a * b; }
  static Quat<double> inverse(const Quat<double>& q) { return orient::conjugate(q); }
  static Vec3<double> rotate(const Quat<double>& q, const Vec3<double>& p) { return orient::rotate(orient::conjugate(q), p); }
  static Quat<double> normalize(const Quat<double>& q) {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);  // underflows for tiny q
    return Quat<double>{q.w / n, q.x / n, q.y / n, q.z / n};
  }
  static std::vector<orientcheck::EulerConvention<double>> euler_conventions() {
    orientcheck::EulerConvention<double> c;
    c.sequence = orient::EulerSequence::intrinsic(orient::Axis::z, orient::Axis::y, orient::Axis::x);
    c.functions = "toy::euler";
    c.to_quat = [s = c.sequence](const EulerAngles<double>& a) { return orient::quat_from_euler(s, a); };
    // The right rotation, but the first angle moved out of (−π, π] by a whole turn.
    c.from_quat = [s = c.sequence](const Quat<double>& q) {
      EulerAngles<double> a = orient::euler_from_quat(s, q).angles;
      a[0] += 2 * 3.14159265358979323846;
      return a;
    };
    c.canonical_ranges = true;
    return {c};
  }
  static std::vector<orientcheck::Interpolator<double>> interpolators() {
    orientcheck::Interpolator<double> m;
    m.name = "slerp";
    m.functions = "toy::slerp";
    m.traits.exact_slerp = true;
    m.fn = [](const Quat<double>& p, const Quat<double>& q, const double& t) {
      return orient::nlerp(p, q, t, orient::Path::shortest);
    };
    return {m};
  }
};

/// A recorder, switched on, and the traced backend that records into it.
struct Tracing {
  Trace trace{true, {}};
  Traced<Toy> tb{&trace};
  const orientcheck::TraceEntry& only() const {
    EXPECT_EQ(trace.entries.size(), 1u);
    return trace.entries.back();
  }
};

TEST(Traced, HasExactlyTheWrappedCapabilities) {
  using TT = Traced<Toy>;
  EXPECT_TRUE(orientcheck::HasMultiply<TT>);
  EXPECT_TRUE(orientcheck::HasInverse<TT>);
  EXPECT_TRUE(orientcheck::HasRotate<TT>);
  EXPECT_TRUE(orientcheck::HasEuler<TT>);
  EXPECT_TRUE(orientcheck::HasInterpolators<TT>);
  EXPECT_FALSE(orientcheck::HasConjugate<TT>);
  EXPECT_FALSE(orientcheck::HasToMatrix<TT>);
  EXPECT_FALSE(orientcheck::HasRotationBetween<TT>);
  EXPECT_FALSE(orientcheck::HasTransforms<TT>);
  EXPECT_TRUE(orientcheck::HasLibraryFunctions<TT>);
}

TEST(Traced, RecordsNothingWhenOff) {
  Trace off;  // a recorder that is not enabled, and a backend with none at all
  const Quat<double> q{2, 0, 0, 0};
  EXPECT_EQ(Traced<Toy>(&off).inverse(q).w, 2.0);  // the library's answer, unchanged
  EXPECT_EQ(Traced<Toy>().inverse(q).w, 2.0);
  EXPECT_TRUE(off.entries.empty());
}

TEST(Traced, WrongInverseOfNonUnitQuaternionIsGarbage) {
  Tracing on;
  on.tb.inverse(Quat<double>{2, 0, 0, 0});  // wants 1/2, gets 2: relative error 3
  const auto& e = on.only();
  EXPECT_EQ(e.capability, "inverse");
  EXPECT_EQ(e.kind, ErrorKind::garbage);
  EXPECT_NEAR(e.error, 3.0, 1e-12);
  EXPECT_NE(e.expected.find("0x1p-1"), std::string::npos) << e.expected;  // 1/2, from MPFR
}

TEST(Traced, InverseOfUnitQuaternionAgrees) {
  Tracing on;
  on.tb.inverse(orient::normalized(Quat<double>{1, 2, 3, 4}));
  EXPECT_EQ(on.only().kind, ErrorKind::agrees);
  EXPECT_LE(on.only().error_eps, orientcheck::agrees_ulps);
}

TEST(Traced, PassiveRotationIsWrongRotation) {
  Tracing on;
  const Quat<double> q = orient::quat_from_axis_angle(Vec3<double>{0, 0, 1}, 0.5);
  on.tb.rotate(q, Vec3<double>{1, 0, 0});
  EXPECT_EQ(on.only().kind, ErrorKind::wrong_rotation);
  EXPECT_NEAR(on.only().error, 2 * std::sin(0.5), 1e-12);  // |R(0.5)x − R(−0.5)x| = 2 sin 0.5
}

TEST(Traced, NaNIsNotFinite) {
  Tracing on;
  on.tb.normalize(Quat<double>{1e-200, 0, 0, 0});  // sqrt(1e-400) underflows to 0: 0/0
  EXPECT_EQ(on.only().kind, ErrorKind::not_finite);
}

TEST(Traced, RightRotationOutsideClaimedRangesIsWrongBranch) {
  Tracing on;
  const auto cs = on.tb.euler_conventions();
  cs[0].from_quat(orient::normalized(Quat<double>{0.9, 0.1, -0.3, 0.2}));
  const auto& e = on.only();
  EXPECT_EQ(e.kind, ErrorKind::wrong_branch);
  EXPECT_LE(e.error_eps, 8.0);  // the rotation itself is right
  EXPECT_EQ(e.functions, "toy::euler");
}

TEST(Traced, NlerpClaimingSlerpLosesAccuracyAgainstExactSlerp) {
  Tracing on;
  const auto ms = on.tb.interpolators();
  const Quat<double> p = Quat<double>::identity();
  const Quat<double> q = orient::quat_from_axis_angle(Vec3<double>{0, 0, 1}, 2.0);
  ms[0].fn(p, q, 0.25);
  const auto& e = on.only();
  // nlerp's angle at t = 1/4 of a 2 rad turn: 2 atan(sin(1)/4 / (3/4 + cos(1)/4)) vs slerp's 0.5.
  const double nlerp_angle = 2 * std::atan2(0.25 * std::sin(1.0), 0.75 + 0.25 * std::cos(1.0));
  EXPECT_NEAR(e.error, std::fabs(nlerp_angle - 0.5), 1e-12);
  EXPECT_EQ(e.kind, ErrorKind::wrong_rotation);
}

// The whole path the conformance command takes: a law fails, its shrunk case is replayed with
// tracing on, and the evidence names the planted defect.
TEST(Traced, ReplayOfAFailedLawAttributesThePlantedDefect) {
  const orientcheck::Registry reg = orientcheck::erased_catalogue(orientcheck::erase_backend<Traced<Toy>>());
  const orientcheck::Property* law = nullptr;
  for (const auto& p : reg.properties())
    if (p.id == "inverse.non_unit_right") law = &p;
  ASSERT_NE(law, nullptr);
  rc::detail::TestParams params;
  params.seed = 1;
  params.maxSuccess = 200;
  params.maxSize = 100;
  const orientcheck::Outcome o = orientcheck::run(*law, "toy/inverse.non_unit_right", params);
  ASSERT_EQ(o.status, orientcheck::Status::fail);
  ASSERT_TRUE(o.shrunk_case.has_value());
  Trace recorder;
  const orientcheck::Outcome again = orientcheck::replay(*law, "toy/inverse.non_unit_right", *o.shrunk_case, recorder, params);
  EXPECT_EQ(again.status, orientcheck::Status::fail);
  bool found = false;
  for (const auto& e : recorder.entries)
    if (e.capability == "inverse" && e.kind == ErrorKind::garbage) found = true;
  EXPECT_TRUE(found);
}

}  // namespace
