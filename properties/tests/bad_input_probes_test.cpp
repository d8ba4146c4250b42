// Tests of bad_input_probes.hpp: the outcome classes, the variants of each bad-input class, and
// orient's own documented bad-input results (quoted from lib/ and holding in the survey).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "adapter_test_support.hpp"
#include "backends/orient_core.hpp"
#include "orientcheck/bad_input_probes.hpp"

namespace {

using orientcheck::BadInput;
using orientcheck::BadInputOutcome;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
namespace d = orientcheck::probe_detail;

TEST(BadInputOutcomes, ClassifyEachKindOfResult) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(d::outcome_of(Quat<double>{1, 0, nan, 0}), BadInputOutcome::non_finite);
  EXPECT_EQ(d::outcome_of(Quat<double>{1, 0, 0, -inf}), BadInputOutcome::non_finite);
  EXPECT_EQ(d::outcome_of(Quat<double>{0, -0.0, 0, 0}), BadInputOutcome::zero);
  EXPECT_EQ(d::outcome_of(Quat<double>{-1, 0, 0, 0}), BadInputOutcome::identity);  // −identity is the identity rotation
  EXPECT_EQ(d::outcome_of(Quat<double>{1, 1e-300, 0, 0}), BadInputOutcome::finite);
  EXPECT_EQ(d::outcome_of(Vec3<double>{0, -0.0, 0}), BadInputOutcome::zero);
  EXPECT_EQ(d::outcome_of(Mat3<double>::identity()), BadInputOutcome::identity);
  EXPECT_EQ(d::outcome_of(Mat3<double>::zero()), BadInputOutcome::zero);
  EXPECT_EQ(d::outcome_of(orientcheck::AxisAngle<double>{{1, 0, 0}, 0}), BadInputOutcome::identity);
  EXPECT_EQ(d::outcome_of(orientcheck::AxisAngle<double>{{0, 0, 0}, 0}), BadInputOutcome::zero);
  EXPECT_EQ(d::outcome_of(orientcheck::AxisAngle<double>{{0, 0, 1}, nan}), BadInputOutcome::non_finite);
}

// Every variant of a class is a member of it and the variants are distinct (each component, each
// of NaN, +Inf and −Inf), so a probe cannot pass on a single lucky input.
TEST(BadInputVariants, AreDistinctMembersOfTheirClass) {
  const Quat<double> q = orient::normalized(Quat<double>{0.75, 0.25, -0.5, 0.375});
  for (const BadInput in : {BadInput::zero_quaternion, BadInput::non_finite_quaternion}) {
    std::set<std::string> seen;
    for (int v = 0; v < d::variants_of(in); ++v) {
      const Quat<double> x = d::bad_quaternion(in, v, q);
      EXPECT_EQ(d::outcome_of(x), in == BadInput::zero_quaternion ? BadInputOutcome::zero : BadInputOutcome::non_finite);
      EXPECT_TRUE(seen.insert(orientcheck::exact(x)).second) << orientcheck::exact(x);
    }
  }
  std::set<std::string> seen;
  for (int v = 0; v < d::variants_of(BadInput::non_finite_matrix); ++v) {
    const Mat3<double> m = d::bad_matrix(BadInput::non_finite_matrix, v, q);
    EXPECT_EQ(d::outcome_of(m), BadInputOutcome::non_finite);
    EXPECT_TRUE(seen.insert(orientcheck::exact(m)).second);
  }
}

// A library that hides NaN behind a finite answer is seen as such by the survey.
struct HidesNaN {
  using scalar = double;
  static constexpr std::string_view name = "hides_nan";
  static std::string version() { return "0"; }
  static Quat<double> normalize(const Quat<double>& q) {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(n > 0) || !std::isfinite(n)) return Quat<double>::identity();
    return {q.w / n, q.x / n, q.y / n, q.z / n};
  }
};

TEST(BadInputSurvey, SeesAFiniteAnswerToANonFiniteInput) {
  const auto probes = orientcheck::bad_input_probes<HidesNaN>();
  ASSERT_EQ(probes.size(), 2u);  // normalize: zero and non-finite quaternions
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const orientcheck::BadInputSurveyRow row = orientcheck::survey_probe<HidesNaN>(i);
    ASSERT_EQ(static_cast<int>(row.observations.size()), probes[i].variants);
    for (const auto& o : row.observations) EXPECT_EQ(o.outcome, BadInputOutcome::identity) << o.input;
  }
}

// orient's documented results: quoted from lib/'s doc comments, and true for every variant.
TEST(OrientCoreBadInput, DeclarationsAreQuotedAndHold) {
  orientcheck::adapter_test::expect_declared_bad_input_well_formed<orientcheck::backends::OrientCore<double>>(
      ORIENTCHECK_SOURCE_DIR "/", true);
  orientcheck::adapter_test::expect_declared_bad_input_well_formed<orientcheck::backends::OrientCore<float>>(
      ORIENTCHECK_SOURCE_DIR "/", true);
}

}  // namespace
