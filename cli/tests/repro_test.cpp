// cli/tests/repro_test.cpp — the standalone reproduction programs of conformance findings
// (cli/repro.hpp): generated from real findings of reports/conformance.json, compiled against the
// library alone and run, they reproduce (exit 1); at an input where the library agrees with orient
// they do not (exit 0); a missing template, a compile timeout and a bad request are reported, not
// thrown. With ORIENTCHECK_REPRO_ALL=1 in the environment, every committed finding's worst call is
// also generated, compiled and run (slow: one compilation per finding).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>

#include "../repro.hpp"
#include "orientcheck/traced.hpp"

namespace {

namespace fs = std::filesystem;
using orientcheck::cli::hex_float_tokens;
using orientcheck::cli::repro_source;
using orientcheck::cli::ReproOutcome;
using orientcheck::cli::ReproRequest;
using orientcheck::cli::write_compile_run;

// The generator's copy of traced.hpp's thresholds and kinds.
static_assert(orientcheck::cli::repro_agrees_ulps == orientcheck::agrees_ulps);
static_assert(orientcheck::cli::repro_wrong_threshold == orientcheck::wrong_threshold);
static_assert(static_cast<int>(orientcheck::ErrorKind::lost_precision) == 1 &&
              static_cast<int>(orientcheck::ErrorKind::wrong_branch) == 2 &&
              static_cast<int>(orientcheck::ErrorKind::wrong_rotation) == 3 &&
              static_cast<int>(orientcheck::ErrorKind::garbage) == 4 &&
              static_cast<int>(orientcheck::ErrorKind::not_finite) == 5);

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string scratch(const std::string& name) {
  const fs::path p = fs::path(ORIENTCHECK_REPRO_SCRATCH) / name;
  std::error_code ec;
  fs::remove_all(p, ec);
  fs::create_directories(p);
  return p.string();
}

ReproOutcome run(const ReproRequest& r, const std::string& name) {
  const std::string dir = scratch(name);
  return write_compile_run(r, dir + "/src", dir + "/bin");
}

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}
template <class T>
std::string quat_text(const orient::Quat<T>& q) {
  return "(w=" + hex(double(q.w)) + ", x=" + hex(double(q.x)) + ", y=" + hex(double(q.y)) + ", z=" + hex(double(q.z)) + ")";
}

/// A repro needs its library's compile flags, which CMake writes only for the backends this build
/// enables (ORIENTCHECK_BACKENDS; the sanitizer build of CI has glm alone): without them the test
/// is skipped, and says why, never counted as passed.
#define ORIENTCHECK_REQUIRE_BACKEND(library, precision)                                                  \
  do {                                                                                                  \
    if (orientcheck::cli::repro_compile_command(library, precision, "x.cpp", "x").empty())                             \
      GTEST_SKIP() << library << " " << precision << ": its backend is not enabled in this build";      \
  } while (false)

/// Finding 4 of the committed report: glm::inverse of w = 2^-123 in float is Inf/NaN (|q|² underflows).
ReproRequest glm_inverse_tiny() {
  ReproRequest r;
  r.library = "glm";
  r.version = "0.9.9.8";
  r.precision = "float";
  r.capability = "inverse";
  r.inputs = "(w=0x1p-123, x=0x0p+0, y=0x0p+0, z=0x0p+0)";
  r.observed = "(w=inf, x=-nan, y=-nan, z=-nan)";
  r.expected = "(w=0x1p+123, x=-0x0p+0, y=-0x0p+0, z=-0x0p+0)";
  r.measure = "relative error |q - q_ref| / |q_ref|";
  r.error = nan;
  r.kind = 5;
  r.finding_id = "04-glm-inverse";
  return r;
}

TEST(Repro, HexFloatTokens) {
  EXPECT_EQ(hex_float_tokens("(w=0x1p-123, x=-0x0p+0, y=0x1.8p+1, z=0x0.0000000000001p-1022)"),
            (std::vector<std::string>{"0x1p-123", "-0x0p+0", "0x1.8p+1", "0x0.0000000000001p-1022"}));
  EXPECT_EQ(hex_float_tokens("axis (0x0p+0, 0x0p+0, 0x1p+0), angle 0x1.000002p-19"),
            (std::vector<std::string>{"0x0p+0", "0x0p+0", "0x1p+0", "0x1.000002p-19"}));
  EXPECT_EQ(hex_float_tokens("(w=inf, x=-nan, y=-nan, z=nan)"), (std::vector<std::string>{"inf", "-nan", "-nan", "nan"}));
  EXPECT_EQ(hex_float_tokens("[(0x1p+0, -0x1p-21, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]; 0x1p-1").size(), 10u);
  EXPECT_TRUE(hex_float_tokens("not locked").empty());
}

TEST(Repro, SourceCallsOnlyTheLibrary) {
  const ReproRequest r = glm_inverse_tiny();
  const std::optional<std::string> s = repro_source(r);
  ASSERT_TRUE(s);
  EXPECT_NE(s->find("glm::inverse("), std::string::npos);
  EXPECT_NE(s->find("0x1p-123f"), std::string::npos);   // the exact input, as a float literal
  EXPECT_NE(s->find("0x1p+123f"), std::string::npos);   // orient's answer
  EXPECT_NE(s->find("glm 0.9.9.8"), std::string::npos);  // the version it was found with
  std::istringstream lines(*s);
  std::string line;
  const std::regex include("#include <([^>]+)>");
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, include)) continue;
    const std::string h = m[1];
    EXPECT_TRUE(h.rfind("glm/", 0) == 0 || h == "cmath" || h == "cstdio" || h == "limits") << h;
  }
}

TEST(Repro, NoTemplateIsSaidNotFaked) {
  ReproRequest r = glm_inverse_tiny();
  r.library = "kdl";  // KDL has no quaternion inverse
  r.precision = "double";
  std::string why;
  EXPECT_FALSE(repro_source(r, why));
  EXPECT_NE(why.find("KDL"), std::string::npos) << why;
  r = glm_inverse_tiny();
  r.capability = "transform_compose";
  EXPECT_FALSE(repro_source(r, why));
  r = glm_inverse_tiny();
  r.inputs = "(w=0x1p-123, x=0x0p+0, y=0x0p+0)";  // one number short
  EXPECT_FALSE(repro_source(r, why));
  EXPECT_NE(why.find("found 3"), std::string::npos) << why;
  r = glm_inverse_tiny();
  r.measure = "some other measure";
  EXPECT_FALSE(repro_source(r, why));

  const std::string dir = scratch("no_template");
  r.measure = glm_inverse_tiny().measure;
  r.library = "kdl";
  r.precision = "double";
  const ReproOutcome o = write_compile_run(r, dir + "/src", dir + "/bin");
  EXPECT_FALSE(o.generated);
  EXPECT_TRUE(o.path.empty());
  EXPECT_FALSE(fs::exists(dir + "/src/kdl"));
  EXPECT_NE(o.log.find("no repro generated"), std::string::npos) << o.log;
}

TEST(Repro, GlmInverseOfATinyQuaternionIsNaN) {
  ORIENTCHECK_REQUIRE_BACKEND("glm", "float");
  const ReproOutcome o = run(glm_inverse_tiny(), "glm_inverse");
  EXPECT_TRUE(o.generated);
  EXPECT_TRUE(o.compiled);
  EXPECT_TRUE(o.reproduced);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_TRUE(fs::exists(o.path));
  EXPECT_EQ(fs::path(o.path).filename(), "04-glm-inverse.cpp");
  EXPECT_NE(o.log.find("REPRODUCED"), std::string::npos);
  // Written atomically: no temporary left next to it.
  for (const auto& e : fs::directory_iterator(fs::path(o.path).parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(Repro, GlmInverseOfAUnitQuaternionAgrees) {
  ORIENTCHECK_REQUIRE_BACKEND("glm", "float");
  ReproRequest r = glm_inverse_tiny();
  r.inputs = "(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0)";
  r.expected = "(w=0x1p+0, x=-0x0p+0, y=-0x0p+0, z=-0x0p+0)";
  r.observed = r.expected;
  r.error = 1e-6;
  r.kind = 1;  // as if it had lost precision here: it does not
  r.finding_id = "glm-inverse-unit";
  const ReproOutcome o = run(r, "glm_inverse_unit");
  EXPECT_TRUE(o.compiled) << o.log;
  EXPECT_FALSE(o.reproduced) << o.log;
  EXPECT_EQ(o.exit_code, 0) << o.log;
  // And the NaN/Inf finding's program on this input: finite, so not reproduced either.
  r.kind = 5;
  r.error = nan;
  const ReproOutcome n = run(r, "glm_inverse_unit_nan");
  EXPECT_EQ(n.exit_code, 0) << n.log;
}

TEST(Repro, BulletInverseOfANonUnitQuaternionIsTheConjugate) {
  ORIENTCHECK_REQUIRE_BACKEND("bullet", "double");
  // Finding 11: btQuaternion::inverse() returns the conjugate, 1 (100 %) off for |q| != 1.
  ReproRequest r;
  r.library = "bullet";
  r.version = "3.24";
  r.precision = "double";
  r.capability = "inverse";
  r.inputs = "(w=0x1p-1019, x=0x0p+0, y=0x0p+0, z=0x0p+0)";
  r.observed = "(w=0x1p-1019, x=-0x0p+0, y=-0x0p+0, z=-0x0p+0)";
  r.expected = "(w=0x1p+1019, x=-0x0p+0, y=-0x0p+0, z=-0x0p+0)";
  r.measure = "relative error |q - q_ref| / |q_ref|";
  r.error = 1.0;
  r.kind = 4;
  r.finding_id = "11-bullet-inverse";
  const ReproOutcome o = run(r, "bullet_inverse");
  EXPECT_TRUE(o.compiled);
  EXPECT_EQ(o.exit_code, 1) << o.log;
  // A plainly non-unit q = (2, 0, 0, 0): inverse (1/2, 0, 0, 0), the conjugate is 300 % off.
  r.inputs = "(w=0x1p+1, x=0x0p+0, y=0x0p+0, z=0x0p+0)";
  r.expected = "(w=0x1p-1, x=-0x0p+0, y=-0x0p+0, z=-0x0p+0)";
  r.error = 3.0;
  r.finding_id = "bullet-inverse-two";
  EXPECT_EQ(run(r, "bullet_inverse_two").exit_code, 1);
  // The float build of the same function, at a unit quaternion: agrees.
  r.precision = "float";
  r.inputs = "(w=0x1p-1, x=0x1p-1, y=0x1p-1, z=0x1p-1)";
  r.expected = "(w=0x1p-1, x=-0x1p-1, y=-0x1p-1, z=-0x1p-1)";
  r.finding_id = "bullet-inverse-unit";
  const ReproOutcome u = run(r, "bullet_inverse_unit");
  EXPECT_EQ(u.exit_code, 0) << u.log;
}

ReproRequest tf2_rpy() {
  // Finding 34: tf2's getRPY at pitch -pi/2 (lock) returns angles of a rotation pi away.
  ReproRequest r;
  r.library = "tf2";
  r.version = "0.7.6";
  r.precision = "double";
  r.capability = "euler.from_quat[extrinsic xyz]";
  r.functions = "tf2::Quaternion::setRPY(roll, pitch, yaw), tf2::Matrix3x3(q).getRPY(roll, pitch, yaw)";
  r.inputs = "(w=-0x1.6a09e667f3bccp-1, x=-0x1.8f5a0be038ed6p-54, y=0x1.6a09e667f3bcdp-1, z=-0x1.8f5a0be038ed6p-54)";
  r.observed = "(-0x1.921fb54442d18p+1, -0x1.921fb54442d18p+0, 0x0p+0)";
  r.expected = "(-0x1.921fb54442d18p+1, -0x1.921fb54442d18p+0, -0x1.921fb54442d18p+1)";
  r.measure = "rotation angle of the angles' rotation vs q (rad)";
  r.error = 3.141592653589793;
  r.kind = 3;
  r.finding_id = "34-tf2-getRPY";
  return r;
}

TEST(Repro, Tf2GetRpyAtLockIsAnotherRotation) {
  ORIENTCHECK_REQUIRE_BACKEND("tf2", "double");
  const ReproOutcome o = run(tf2_rpy(), "tf2_rpy");
  EXPECT_TRUE(o.compiled);
  EXPECT_EQ(o.exit_code, 1) << o.log;
}

TEST(Repro, Tf2GetRpyAwayFromLockAgrees) {
  ORIENTCHECK_REQUIRE_BACKEND("tf2", "double");
  ReproRequest r = tf2_rpy();
  const orient::Quat<double> q = orient::normalized(orient::Quat<double>{0.9, 0.3, -0.2, 0.1});
  const auto seq = orient::EulerSequence::extrinsic(orient::Axis::x, orient::Axis::y, orient::Axis::z);
  const auto want = orient::euler_from_quat(seq, q);
  r.inputs = quat_text(q);
  r.expected = "(" + hex(want.angles[0]) + ", " + hex(want.angles[1]) + ", " + hex(want.angles[2]) + ")";
  r.finding_id = "tf2-getRPY-generic";
  const ReproOutcome o = run(r, "tf2_rpy_generic");
  EXPECT_TRUE(o.compiled);
  EXPECT_EQ(o.exit_code, 0) << o.log;
}

TEST(Repro, BulletGetEulerZyxOutsideItsRanges) {
  ORIENTCHECK_REQUIRE_BACKEND("bullet", "float");
  // Finding 38: getEulerZYX's lock branch returns yaw = 2 atan2(...) outside (-pi, pi].
  ReproRequest r;
  r.library = "bullet";
  r.version = "3.24";
  r.precision = "float";
  r.capability = "euler.from_quat[intrinsic zyx]";
  r.functions = "btQuaternion::setEulerZYX(yawZ, pitchY, rollX), btQuaternion::getEulerZYX";
  r.inputs = "(w=-0x1.6a0a9cp-1, x=0x1.0980c4p-24, y=0x1.6a093p-1, z=0x1.0980c4p-24)";
  r.observed = "(0x1.921fb4p+2, -0x1.921fb6p+0, 0x0p+0)";
  r.expected = "(-0x1.777a5ap-24, -0x1.921eb4p+0, -0x1.777a5ap-24)";
  r.measure = "angles outside the claimed ranges";
  r.error = 0;
  r.kind = 2;
  r.finding_id = "38-bullet-getEulerZYX";
  const ReproOutcome o = run(r, "bullet_euler");
  EXPECT_TRUE(o.compiled);
  EXPECT_EQ(o.exit_code, 1) << o.log;
  // The identity: all angles 0, in range.
  r.inputs = "(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0)";
  r.expected = "(0x0p+0, 0x0p+0, 0x0p+0)";
  r.finding_id = "bullet-getEulerZYX-identity";
  EXPECT_EQ(run(r, "bullet_euler_identity").exit_code, 0);
}

ReproRequest cglm_slerp() {
  // Finding 14: glm_quat_slerp of nearly antipodal p, q returns the zero quaternion.
  ReproRequest r;
  r.library = "cglm";
  r.version = "0.8.8";
  r.precision = "float";
  r.capability = "interpolate[slerp]";
  r.functions = "glm_quat_slerp";
  r.inputs = "(w=-0x1.aa2266p-2, x=0x1.d18f6ep-1, y=-0x0p+0, z=-0x0p+0); (w=0x1.aa2266p-2, x=-0x1.d18f6ep-1, y=-0x1p-149, z=-0x0p+0); 0x1p-1";
  r.observed = "(w=0x0p+0, x=0x0p+0, y=-0x0p+0, z=0x0p+0)";
  r.expected = "(w=-0x1.aa2266p-2, x=0x1.d18f6ep-1, y=0x1p-149, z=0x0p+0)";
  r.measure = "rotation angle (rad)";
  r.error = 1.0;
  r.kind = 4;
  r.finding_id = "14-cglm-slerp";
  return r;
}

TEST(Repro, CglmSlerpOfAntipodalQuaternionsIsZero) {
  ORIENTCHECK_REQUIRE_BACKEND("cglm", "float");
  const ReproOutcome o = run(cglm_slerp(), "cglm_slerp");
  EXPECT_TRUE(o.compiled);
  EXPECT_EQ(o.exit_code, 1) << o.log;
}

TEST(Repro, CglmSlerpOfGenericQuaternionsAgrees) {
  ORIENTCHECK_REQUIRE_BACKEND("cglm", "float");
  ReproRequest r = cglm_slerp();
  const orient::Quat<float> p = orient::normalized(orient::Quat<float>{0.8f, 0.1f, 0.5f, -0.2f});
  const orient::Quat<float> q = orient::normalized(orient::Quat<float>{0.3f, -0.6f, 0.2f, 0.7f});
  const float t = 0.375f;
  // orient's slerp in double, rounded to float: within an ulp of the MPFR answer.
  const orient::Quat<double> pd{p.w, p.x, p.y, p.z}, qd{q.w, q.x, q.y, q.z};
  const orient::Quat<double> s = orient::slerp(pd, qd, double(t), orient::Path::shortest);
  const orient::Quat<float> sf{float(s.w), float(s.x), float(s.y), float(s.z)};
  r.inputs = quat_text(p) + "; " + quat_text(q) + "; " + hex(double(t));
  r.expected = quat_text(sf);
  r.finding_id = "cglm-slerp-generic";
  const ReproOutcome o = run(r, "cglm_slerp_generic");
  EXPECT_TRUE(o.compiled);
  EXPECT_EQ(o.exit_code, 0) << o.log;
}

TEST(Repro, GlmMixAtTheStartIsNaN) {
  ORIENTCHECK_REQUIRE_BACKEND("glm", "float");
  // Finding 6: glm::mix(p, q, 0) of nearly antipodal p, q is NaN (glm takes the long way).
  ReproRequest r;
  r.library = "glm";
  r.version = "0.9.9.8";
  r.precision = "float";
  r.capability = "interpolate[mix]";
  r.functions = "glm::mix(qua, qua, T)";
  r.inputs = "(w=-0x1.e9c02ep-1, x=-0x1.67294ep-24, y=0x0p+0, z=0x1.2a95d2p-2); (w=0x1.e9c02ep-1, x=0x1.67294ep-24, y=-0x0p+0, z=-0x1.2a95d2p-2); 0x0p+0";
  r.observed = "(w=nan, x=nan, y=nan, z=nan)";
  r.expected = "(w=-0x1.e9c02cp-1, x=-0x1.67294cp-24, y=0x0p+0, z=0x1.2a95dp-2)";
  r.measure = "rotation angle (rad)";
  r.error = nan;
  r.kind = 5;
  r.finding_id = "06-glm-mix";
  EXPECT_EQ(run(r, "glm_mix").exit_code, 1);
}

TEST(Repro, CglmAxisOfTheIdentityIsZero) {
  ORIENTCHECK_REQUIRE_BACKEND("cglm", "float");
  // glm_quat_axis of the identity is (0, 0, 0): traced.hpp's "zero axis for the identity" (a wrong branch).
  ReproRequest r;
  r.library = "cglm";
  r.version = "0.8.8";
  r.precision = "float";
  r.capability = "to_axis_angle";
  r.inputs = "(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0)";
  r.observed = "axis (0x0p+0, 0x0p+0, 0x0p+0), angle 0x0p+0";
  r.expected = "axis (0x1p+0, 0x0p+0, 0x0p+0), angle 0x0p+0";
  r.measure = "zero axis for the identity";
  r.error = 0;
  r.kind = 2;
  r.finding_id = "cglm-axis-identity";
  EXPECT_EQ(run(r, "cglm_axis_identity").exit_code, 1);
  // A quarter turn about z: unit axis.
  r.inputs = "(w=0x1.6a09e6p-1, x=0x0p+0, y=0x0p+0, z=0x1.6a09e6p-1)";
  r.expected = "axis (0x0p+0, 0x0p+0, 0x1p+0), angle 0x1.921fb6p+0";
  r.finding_id = "cglm-axis-quarter";
  EXPECT_EQ(run(r, "cglm_axis_quarter").exit_code, 0);
}

TEST(Repro, CompileTimeoutIsReported) {
  const std::string dir = scratch("timeout");
  const ReproOutcome o = write_compile_run(glm_inverse_tiny(), dir + "/src", dir + "/bin", {0.001, 10});
  EXPECT_TRUE(o.generated);
  EXPECT_FALSE(o.compiled);
  EXPECT_FALSE(o.reproduced);
  EXPECT_EQ(o.exit_code, -1);
  EXPECT_NE(o.log.find("timed out"), std::string::npos) << o.log;
}

// ---- every template, and every committed finding (ORIENTCHECK_REPRO_ALL=1) ---------------------

TEST(Repro, EveryTemplateCompiles) {
  if (std::getenv("ORIENTCHECK_REPRO_ALL") == nullptr) GTEST_SKIP() << "set ORIENTCHECK_REPRO_ALL=1 to run (one compilation per template)";
  // (library, precision, capability, functions), one per template of cli/repro/templates.cpp, at a
  // simple input; the program must compile and run to a verdict (0 or 1: some libraries are wrong
  // even here, e.g. cglm's zero axis for the identity).
  struct Case {
    const char *library, *precision, *capability, *functions;
  };
  const Case cases[] = {
      {"glm", "float", "inverse", ""}, {"glm", "double", "conjugate", ""}, {"glm", "float", "normalize", ""},
      {"glm", "double", "to_axis_angle", ""}, {"glm", "float", "to_rotation_vector", ""}, {"glm", "float", "from_rotation_vector", ""},
      {"glm", "double", "to_matrix", ""}, {"glm", "float", "from_matrix", ""}, {"glm", "double", "orthonormalize", ""},
      {"glm", "float", "rotation_between", ""}, {"glm", "float", "interpolate[slerp]", "glm::slerp(qua, qua, T)"},
      {"glm", "double", "interpolate[lerp]", "glm::lerp(qua, qua, T)"},
      {"glm", "double", "euler.from_quat[extrinsic xyz]", "glm::qua(vec3 eulerAngle), glm::eulerAngles (pitch, yaw, roll)"},
      {"glm", "float", "euler.from_quat[intrinsic zxz]",
       "glm::eulerAngleZXZ + glm::quat_cast, glm::mat4_cast + glm::extractEulerAngleZXZ"},
      {"cglm", "float", "inverse", ""}, {"cglm", "float", "conjugate", ""}, {"cglm", "float", "normalize", ""},
      {"cglm", "float", "to_axis_angle", ""}, {"cglm", "float", "from_matrix", ""}, {"cglm", "float", "rotation_between", ""},
      {"cglm", "float", "interpolate[nlerp]", "glm_quat_nlerp"}, {"cglm", "float", "interpolate[lerpc]", "glm_quat_lerpc"},
      {"cglm", "float", "euler.from_quat[intrinsic xyz]", "glm_euler_xyz + glm_mat4_quat, glm_quat_mat4 + glm_euler_angles"},
      {"bullet", "float", "inverse", ""}, {"bullet", "double", "normalize", ""}, {"bullet", "float", "to_axis_angle", ""},
      {"bullet", "double", "from_matrix", ""}, {"bullet", "float", "rotation_between", ""}, {"bullet", "double", "nearest_rotation", ""},
      {"bullet", "float", "interpolate[slerp]", "btQuaternion::slerp(q, t) (= slerp(q1, q2, t))"},
      {"bullet", "double", "euler.from_quat[intrinsic zyx]",
       "btMatrix3x3::setEulerYPR(yaw, pitch, roll) + getRotation, btMatrix3x3(q).getEulerYPR(yaw, pitch, roll)"},
      {"bullet", "float", "euler.from_quat[extrinsic xyz]",
       "btMatrix3x3::setEulerZYX(eulerX, eulerY, eulerZ) + getRotation, btMatrix3x3(q).getEulerZYX(yaw, pitch, roll, "
       "solution_number = 2) as (roll, pitch, yaw)"},
      {"tf2", "double", "normalize", ""}, {"tf2", "double", "from_matrix", ""}, {"tf2", "double", "to_axis_angle", ""},
      {"tf2", "double", "euler.from_quat[intrinsic zyx]",
       "tf2::Matrix3x3::setEulerYPR(yaw, pitch, roll) + getRotation, tf2::Matrix3x3(q).getEulerYPR(yaw, pitch, roll)"},
      {"tf2", "double", "euler.from_quat[extrinsic xyz]",
       "tf2::Matrix3x3::setRPY(roll, pitch, yaw) + getRotation, tf2::Matrix3x3(q).getRPY(roll, pitch, yaw, solution_number = 2)"},
      {"eigen", "float", "conjugate", ""}, {"eigen", "double", "normalize", ""}, {"eigen", "float", "from_matrix", ""},
      {"eigen", "double", "to_matrix", ""}, {"eigen", "float", "rotation_between", ""},
      {"eigen", "double", "interpolate[slerp]", "Eigen::Quaternion::slerp(t, other)"},
      {"eigen", "float", "euler.from_quat[intrinsic zxz]",
       "AngleAxis*AngleAxis*AngleAxis -> Quaternion, Quaternion::toRotationMatrix().eulerAngles(a0, a1, a2)"},
      {"eigen", "double", "euler.from_quat[intrinsic yzy]",
       "Eigen::EulerAngles<T, EulerSystem>(alpha, beta, gamma) -> Quaternion, EulerAngles(Quaternion)"},
      {"osg", "double", "conjugate", ""}, {"osg", "double", "from_matrix", ""}, {"osg", "double", "to_axis_angle", ""},
      {"ogre", "float", "conjugate", ""}, {"ogre", "float", "from_rotation_vector", ""}, {"ogre", "float", "from_matrix", ""},
      {"ogre", "float", "interpolate[nlerp_shortest]", "Ogre::Quaternion::nlerp(t, p, q, shortestPath = true)"},
      {"ogre", "float", "interpolate[slerp_shortest]", "Ogre::Quaternion::Slerp(t, p, q, shortestPath = true)"},
      {"ogre", "float", "euler.from_quat[extrinsic xyz]",
       "Ogre::Matrix3::FromEulerAnglesZYX(roll, yaw, pitch) + Quaternion::FromRotationMatrix, Quaternion::getPitch/getYaw/getRoll(false)"},
      {"ogre", "float", "euler.from_quat[intrinsic yzx]",
       "Ogre::Matrix3::FromEulerAnglesYZX + Quaternion::FromRotationMatrix, Quaternion::ToRotationMatrix + Matrix3::ToEulerAnglesYZX"},
      {"assimp", "double", "normalize", ""}, {"assimp", "float", "from_matrix", ""}, {"assimp", "double", "rotation_between", ""},
      {"kdl", "double", "to_rotation_vector", ""}, {"kdl", "double", "from_matrix", ""},
      {"kdl", "double", "euler.from_quat[intrinsic zyx]",
       "KDL::Rotation::EulerZYX(Alfa, Beta, Gamma), KDL::Rotation::GetEulerZYX(Alfa, Beta, Gamma)"},
      {"boost_quaternion", "double", "conjugate", ""}, {"boost_quaternion", "float", "normalize", ""},
  };
  // A quarter turn about z, and what every capability should give for it.
  const std::string h = "0x1.6a09e667f3bcdp-1";
  const std::map<std::string, std::pair<std::string, std::string>> io{  // capability → (inputs, measure)
      {"inverse", {"(w=" + h + ", x=0x0p+0, y=0x0p+0, z=" + h + ")", "relative error |q - q_ref| / |q_ref|"}},
      {"conjugate", {"(w=" + h + ", x=0x0p+0, y=0x0p+0, z=" + h + ")", "relative error |q - q_ref| / |q_ref|"}},
      {"normalize", {"(w=0x1p+1, x=0x0p+0, y=0x0p+0, z=0x1p+1)", "| |q| - 1 |"}},
      {"to_axis_angle", {"(w=" + h + ", x=0x0p+0, y=0x0p+0, z=" + h + ")", "rotation angle (rad)"}},
      {"to_rotation_vector", {"(w=" + h + ", x=0x0p+0, y=0x0p+0, z=" + h + ")", "relative error |v - v_ref| / max(|v_ref|, |input|)"}},
      {"from_rotation_vector", {"(0x0p+0, 0x0p+0, 0x1.921fb54442d18p+0)", "| |q| - 1 |"}},
      {"to_matrix", {"(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0)", "max entry error"}},
      {"from_matrix", {"[(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]", "| |q| - 1 |"}},
      {"orthonormalize", {"[(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]", "max entry error"}},
      {"nearest_rotation", {"[(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]", "max entry error"}},
      {"rotation_between", {"(0x1p+1, 0x0p+0, 0x0p+0); (0x0p+0, 0x1p+0, 0x0p+0)", "angle between rotated a and b (rad)"}},
      {"interpolate", {"(w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0); (w=" + h + ", x=0x0p+0, y=0x0p+0, z=" + h + "); 0x1p-1", "| |q| - 1 |"}},
      {"euler.from_quat", {"(w=" + h + ", x=0x0p+0, y=0x0p+0, z=" + h + ")", "rotation angle of the angles' rotation vs q (rad)"}},
  };
  const std::map<std::string, std::string> expected{
      {"to_rotation_vector", "(0x0p+0, 0x0p+0, 0x1.921fb54442d18p+0)"},
      {"inverse", "(w=" + h + ", x=-0x0p+0, y=-0x0p+0, z=-" + h + ")"}, {"conjugate", "(w=" + h + ", x=-0x0p+0, y=-0x0p+0, z=-" + h + ")"},
      {"to_matrix", "[(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]"},
      {"orthonormalize", "[(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]"},
      {"nearest_rotation", "[(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0p+0), (0x0p+0, 0x0p+0, 0x1p+0)]"}};
  const std::string dir = scratch("templates");
  int n = 0;
  for (const Case& c : cases) {
    const std::string base = std::string(c.capability).substr(0, std::string(c.capability).find('['));
    ReproRequest r;
    r.library = c.library;
    r.version = "test";
    r.precision = c.precision;
    r.capability = c.capability;
    r.functions = c.functions;
    r.inputs = io.at(base).first;
    r.measure = io.at(base).second;
    if (r.precision == "float") {  // the quarter turn's components as floats
      for (const std::string& from : {h, std::string("0x1.921fb54442d18p+0")}) {
        const std::string to = from == h ? "0x1.6a09e6p-1" : "0x1.921fb6p+0";
        for (std::size_t at = r.inputs.find(from); at != std::string::npos; at = r.inputs.find(from)) r.inputs.replace(at, from.size(), to);
      }
    }
    r.expected = expected.count(base) ? expected.at(base) : "";
    if (r.precision == "float")
      for (const std::string& from : {h, std::string("0x1.921fb54442d18p+0")}) {
        const std::string to = from == h ? "0x1.6a09e6p-1" : "0x1.921fb6p+0";
        for (std::size_t at = r.expected.find(from); at != std::string::npos; at = r.expected.find(from)) r.expected.replace(at, from.size(), to);
      }
    r.error = 1e-3;
    r.kind = 1;
    r.finding_id = std::to_string(++n) + "-" + r.library;
    std::string why;
    if (!repro_source(r, why)) {
      ADD_FAILURE() << c.library << " " << c.capability << ": " << why;
      continue;
    }
    const ReproOutcome o = write_compile_run(r, dir + "/src", dir + "/bin");
    EXPECT_TRUE(o.compiled) << c.library << " " << c.capability << "\n" << o.log;
    EXPECT_TRUE(o.exit_code == 0 || o.exit_code == 1) << c.library << " " << c.capability << "\n" << o.log;
    std::cout << c.library << " " << c.precision << " " << c.capability << ": exit " << o.exit_code << "\n";
  }
}

int kind_value(const std::string& k) {
  static const std::map<std::string, int> m{{"agrees", 0},         {"lost precision", 1}, {"wrong branch", 2},
                                            {"wrong rotation", 3}, {"garbage", 4},        {"NaN/Inf", 5}};
  return m.at(k);
}
double error_eps_of(const nlohmann::json& e) {
  const nlohmann::json& v = e["error_eps"];
  return v.is_number() && std::isfinite(v.get<double>()) ? v.get<double>() : 1e300;
}
/// A failure's worst call, as cli/conformance.cpp picks it (the first of the highest kind and error).
const nlohmann::json* worst_of(const nlohmann::json& result) {
  const nlohmann::json* w = nullptr;
  for (const nlohmann::json& e : result["evidence"]) {
    if (w == nullptr) {
      w = &e;
      continue;
    }
    const int ke = kind_value(e["kind"]), kw = kind_value((*w)["kind"]);
    if (ke > kw || (ke == kw && error_eps_of(e) > error_eps_of(*w))) w = &e;
  }
  return w;
}

TEST(Repro, EveryCommittedFinding) {
  if (std::getenv("ORIENTCHECK_REPRO_ALL") == nullptr) GTEST_SKIP() << "set ORIENTCHECK_REPRO_ALL=1 to run (one compilation per finding)";
  std::ifstream in(std::string(ORIENTCHECK_SOURCE_DIR) + "/reports/conformance.json");
  ASSERT_TRUE(in);
  const nlohmann::json report = nlohmann::json::parse(in);
  std::map<std::string, const nlohmann::json*> results;
  for (const nlohmann::json& r : report["results"])
    results[r["library"].get<std::string>() + " " + r["precision"].get<std::string>() + " " + r["property"].get<std::string>()] = &r;
  const std::string dir = scratch("all");
  int generated = 0, reproduced = 0, total = 0;
  std::ostringstream table;
  for (const nlohmann::json& f : report["findings"]) {
    ++total;
    // The finding's representative: its failure with the largest worst-call error.
    const nlohmann::json* rep = nullptr;
    std::string precision;
    for (const nlohmann::json& law : f["failures"]) {
      const std::string s = law.get<std::string>();
      const nlohmann::json& res = *results.at(f["library"].get<std::string>() + " " + s);
      const nlohmann::json* w = worst_of(res);
      if (w != nullptr && (rep == nullptr || error_eps_of(*w) > error_eps_of(*rep))) {
        rep = w;
        precision = s.substr(0, s.find(' '));
      }
    }
    ASSERT_NE(rep, nullptr);
    ReproRequest r;
    r.library = f["library"];
    r.version = f["library_version"];
    r.precision = precision;
    r.capability = (*rep)["call"];
    r.functions = rep->value("functions", "");
    r.inputs = (*rep)["inputs"];
    r.observed = (*rep)["observed"];
    r.expected = (*rep)["expected"];
    r.measure = (*rep)["measure"];
    // JSON writes NaN and Inf as null: the summary says which.
    r.error = (*rep)["error"].is_number() ? (*rep)["error"].get<double>()
              : kind_value((*rep)["kind"]) == 5 ? nan
                                               : std::numeric_limits<double>::infinity();
    r.kind = kind_value((*rep)["kind"]);
    char id[16];
    std::snprintf(id, sizeof id, "%02d", f["rank"].get<int>());
    std::string slug = r.capability;
    for (char& c : slug)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    r.finding_id = std::string(id) + "-" + slug;
    const ReproOutcome o = write_compile_run(r, dir + "/src", dir + "/bin");
    generated += o.generated;
    reproduced += o.reproduced;
    table << id << " " << r.library << " " << r.precision << " " << r.capability << ": "
          << (!o.generated ? "no template" : !o.compiled ? "DID NOT COMPILE" : o.reproduced ? "reproduced" : "exit " + std::to_string(o.exit_code))
          << "\n";
    if (o.generated) {
      EXPECT_TRUE(o.compiled) << r.finding_id << "\n" << o.log;
      EXPECT_TRUE(o.reproduced) << r.finding_id << "\n" << o.log;
    } else {
      std::cout << r.finding_id << ": " << o.log;
    }
  }
  std::cout << table.str() << generated << " of " << total << " findings have a repro, " << reproduced << " reproduce\n";
}

}  // namespace
