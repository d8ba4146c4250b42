// Every value a property draws is named in its counterexample. RapidCheck describes each drawn
// value by its generator's name (Gen::as) or, without one, by its C++ type, and a counterexample
// that reads "int = 2" or "orient::Quat<double> = (...)" tells a library maintainer nothing. So a
// deliberately broken backend is run through the whole catalogue, and every counterexample entry
// of every property that fails must carry a name, not a type. CTest label: properties.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/transform.hpp>
#include <orient/two_vectors.hpp>

#include "orientcheck/erased_catalogue.hpp"
#include "orientcheck/registry.hpp"

namespace {

using orientcheck::AxisAngle;
using orientcheck::EulerAngles;
using orientcheck::EulerConvention;
using orientcheck::Interpolator;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Transform;
using orientcheck::Vec3;
using orient::Path;

/// The error Broken plants: a fixed rotation by `angle` about a skew axis. 1e-3 rad is far above
/// every tolerance of the catalogue in double (k eps, about 1e-14) and far below anything
/// non-finite or absurd, so every law that can see it fails with an ordinary counterexample.
Quat<double> nudge(double angle = 1e-3) {
  return orient::quat_from_axis_angle(orient::normalized(Vec3<double>{1, 2, 3}), angle);
}

/// A nudge that depends on the sign of w, so that q and -q are treated differently and the
/// double-cover laws (which compare a function with itself) fail too.
Quat<double> nudge_for(const Quat<double>& q) { return q.w >= 0 ? nudge() : nudge(-2e-3); }

/// A nudge that grows with the deviation of |p| from 1, so that a method is not the same
/// function of near-unit inputs as of their normalizations (robust.interpolate compares them).
Quat<double> nudge_by_norm(const Quat<double>& p) { return nudge(1e-3 + 1e3 * (orient::norm(p) - 1)); }

/// t moved by a bump that is symmetric about 1/2 and steeper than t: an interpolator evaluated at
/// it is neither symmetric nor monotone in t (and misses the midpoint), with both endpoints kept.
double bumped(double t) {
  const double s = std::sin(orient::pi<double>() * t);
  return t + 0.5 * s * s;
}

/// Angles bent by a term quadratic in each: a convention evaluated at them no longer makes a
/// change of one angle a constant-speed rotation (euler.single_axis_lerp_is_slerp).
EulerAngles<double> bent(const EulerAngles<double>& a) {
  return {{a[0] + 1e-3 * a[0] * a[0], a[1] + 1e-3 * a[1] * a[1], a[2] + 1e-3 * a[2] * a[2]}};
}

/// A deliberately broken library: every capability of the backend contract (backend.hpp) that is
/// cheap to write, each returning a wrong but finite answer, and wrong in a way that as many laws
/// as possible can see (a law that holds for it is a law whose draws this test cannot check).
struct Broken {
  using scalar = double;
  static constexpr std::string_view name = "broken";
  static std::string version() { return "0"; }

  static Quat<double> multiply(const Quat<double>& a, const Quat<double>& b) { return a * b * nudge(); }
  static Quat<double> conjugate(const Quat<double>& q) { return orient::conjugate(q * nudge()); }
  static Quat<double> inverse(const Quat<double>& q) { return orient::conjugate(q); }  // right for unit q only
  static Quat<double> normalize(const Quat<double>& q) { return (1 / (1.001 * orient::norm(q))) * q; }
  // Takes the norm of q as a power of its rotation (so 0.5 q is half the rotation: the seed's
  // slide-50 misconception), nudged, and lengthens the result.
  static Vec3<double> rotate(const Quat<double>& q, const Vec3<double>& p) {
    const AxisAngle<double> aa = orient::axis_angle_from_quat(q);
    const Quat<double> r = orient::quat_from_axis_angle(aa.axis, aa.angle * orient::norm(q)) * nudge_for(q);
    return 1.001 * orient::rotate(r, p);
  }
  static Vec3<double> rotate_sandwich(const Quat<double>& q, const Vec3<double>& p) {
    return 1.001 * orient::rotate_sandwich(q, p);
  }
  static Mat3<double> to_matrix(const Quat<double>& q) { return 1.002 * orient::matrix_from_quat(q * nudge_for(q)); }
  static Quat<double> from_matrix(const Mat3<double>& m) { return 1.001 * (orient::quat_from_matrix(m) * nudge()); }
  static Mat3<double> matrix_multiply(const Mat3<double>& a, const Mat3<double>& b) {
    return a * b * orient::matrix_from_quat(nudge());
  }
  static Vec3<double> matrix_apply(const Mat3<double>& m, const Vec3<double>& v) { return 1.001 * (m * v); }
  static Quat<double> from_axis_angle(const Vec3<double>& axis, const double& angle) {
    return orient::quat_from_axis_angle(axis, angle) * nudge();
  }
  static AxisAngle<double> to_axis_angle(const Quat<double>& q) {
    AxisAngle<double> aa = orient::axis_angle_from_quat(q);
    aa.angle += 1e-3;
    return aa;
  }
  static Quat<double> from_rotation_vector(const Vec3<double>& r) {
    return orient::quat_from_rotation_vector(r) * nudge();
  }
  static Vec3<double> to_rotation_vector(const Quat<double>& q) {
    return orient::rotation_vector_from_quat(q) + Vec3<double>{1e-3, 0, 0};
  }
  // Nudged by an amount that depends on the length of a (so not scale invariant), and not unit.
  static Quat<double> rotation_between(const Vec3<double>& a, const Vec3<double>& b) {
    return 1.001 * (orient::rotation_between(a, b) * nudge(1e-3 * (1 + std::abs(std::log2(orient::norm(a))))));
  }
  static Mat3<double> nearest_rotation(const Mat3<double>& m) {
    return 1.001 * (orient::nearest_rotation(m) * orient::matrix_from_quat(nudge()));
  }
  static Mat3<double> orthonormalize(const Mat3<double>& m) {
    return 1.001 * (orient::orthonormalized(m) * orient::matrix_from_quat(nudge()));
  }
  static Vec3<double> transform_apply(const Transform<double>& a, const Vec3<double>& p) {
    return 1.001 * orient::apply(a, p);
  }
  static Transform<double> transform_compose(const Transform<double>& a, const Transform<double>& b) {
    Transform<double> c = orient::compose(a, b);
    c.translation = 1.001 * c.translation;
    c.scale *= 1.001;
    return c;
  }
  static Transform<double> transform_inverse(const Transform<double>& a) { return orient::inverse(a); }
  static Mat3<double> interpolate_matrices(const Mat3<double>& a, const Mat3<double>& b, const double& t) {
    return orient::interpolate_matrices(a, b, t) * orient::matrix_from_quat(nudge());
  }
  // Always the first key: a rotation, so the law that the halfway lerp is NOT one fails.
  static Mat3<double> lerp_matrices(const Mat3<double>& a, const Mat3<double>&, const double&) { return a; }
  // Flips nothing.
  static std::size_t align_keyframe_signs(std::vector<Quat<double>>&) { return 0; }
  // A false claim: it makes the laws of orient's own bad-input contract (and its gimbal-lock
  // choice) run here, so that their draws are checked as well.
  static constexpr bool checks_bad_input = true;

  /// Three conventions, so that every per-convention law applies: intrinsic z-y-x with bent
  /// angles, a middle angle off on the way back and a lock flag that is always set; its reversed
  /// extrinsic x-y-z (intrinsic_is_reversed_extrinsic needs both), whose to_quat is the identity
  /// (so the Euler lerp midpoint IS the slerp one) and whose first angle comes back 4 rad off; and
  /// the proper intrinsic z-x-z, bent and nudged, its third angle off and its lock flag inverted.
  static std::vector<EulerConvention<double>> euler_conventions() {
    using orient::Axis;
    using orient::EulerSequence;
    const EulerSequence zyx = EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x);
    const EulerSequence xyz = orient::reversed(zyx);
    const EulerSequence zxz = EulerSequence::intrinsic(Axis::z, Axis::x, Axis::z);
    const auto from_quat_off = [](EulerSequence s, std::size_t i, double off) {
      return [s, i, off](const Quat<double>& q) {
        EulerAngles<double> a = orient::euler_from_quat(s, q).angles;
        a[i] += off;
        return a;
      };
    };
    EulerConvention<double> a;
    a.sequence = zyx;
    a.functions = "broken::euler_zyx";
    a.to_quat = [zyx](const EulerAngles<double>& e) { return orient::quat_from_euler(zyx, bent(e)); };
    a.from_quat = from_quat_off(zyx, 1, 1e-3);
    a.reports_gimbal_lock = true;
    a.gimbal_lock = [](const Quat<double>&) { return true; };
    EulerConvention<double> b;
    b.sequence = xyz;
    b.functions = "broken::euler_xyz";
    b.to_quat = [](const EulerAngles<double>&) { return Quat<double>::identity(); };
    b.from_quat = from_quat_off(xyz, 0, 4);
    EulerConvention<double> c;
    c.sequence = zxz;
    c.functions = "broken::euler_zxz";
    c.to_quat = [zxz](const EulerAngles<double>& e) { return orient::quat_from_euler(zxz, bent(e)) * nudge(); };
    c.from_quat = from_quat_off(zxz, 2, 1e-3);
    c.reports_gimbal_lock = true;
    c.gimbal_lock = [zxz](const Quat<double>& q) { return !orient::euler_from_quat(zxz, q).gimbal_lock; };
    return {a, b, c};
  }

  /// Three methods, so that every per-method law applies: a bumped slerp claiming exact slerp; a
  /// shortest-path lerp slowed in the middle; and a bumped nlerp without shortest path. Each is
  /// lengthened and nudged by the deviation of its first key from unit norm.
  static std::vector<Interpolator<double>> interpolators() {
    Interpolator<double> slerp;
    slerp.name = "slerp_bumped";
    slerp.functions = "broken::slerp";
    slerp.traits.exact_slerp = true;
    slerp.fn = [](const Quat<double>& p, const Quat<double>& q, const double& t) {
      return 1.001 * (orient::slerp(p, q, bumped(t), Path::shortest) * nudge_by_norm(p));
    };
    Interpolator<double> lerp;
    lerp.name = "lerp_slow_middle";
    lerp.functions = "broken::lerp";
    lerp.traits.normalizes = false;
    lerp.traits.linear_blend = true;
    lerp.fn = [](const Quat<double>& p, const Quat<double>& q, const double& t) {
      const double slow = t + 0.05 * std::sin(2 * orient::pi<double>() * t);  // slope 0.69 at t = 1/2
      return 1.001 * (orient::lerp(p, q, slow, Path::shortest) * nudge_by_norm(p));
    };
    Interpolator<double> long_way;
    long_way.name = "nlerp_as_given_bumped";
    long_way.functions = "broken::nlerp";
    long_way.traits.shortest_path = false;
    long_way.traits.linear_blend = true;
    long_way.fn = [](const Quat<double>& p, const Quat<double>& q, const double& t) {
      return 1.001 * (orient::nlerp(p, q, bumped(t), Path::as_given) * nudge_by_norm(p));
    };
    return {slerp, lerp, long_way};
  }
};

/// Whether a counterexample entry's description is what RapidCheck prints for an unnamed draw:
/// the value's C++ type ("int", "unsigned long", "orient::Quat<double>", "std::pair<...>",
/// "orientcheck::Exact<double>"). A name never contains "::" or ends in a template argument list.
bool is_type_name(const std::string& d) {
  static const std::set<std::string> builtin = {
      "bool", "char", "signed char", "unsigned char", "short", "unsigned short", "int", "unsigned int", "long",
      "unsigned long", "long long", "unsigned long long", "float", "double", "long double"};
  return d.empty() || d.find("::") != std::string::npos || d.back() == '>' || builtin.count(d) > 0;
}

/// What a run of the catalogue found.
struct Sweep {
  std::map<orientcheck::Status, int> count;
  int checked_failures = 0;         // failed properties held to the check
  std::set<std::string> names;      // every name seen in a counterexample
  std::set<std::string> laws;       // the laws (ids without "[variant]") that failed and were checked
  std::map<std::string, std::string> shown;  // id -> describe(), for the ids asked for
};

/// Run every property of `reg` with `params` and check every counterexample entry of every
/// failing property: it is named (not a C++ type), and no two entries share a name.
Sweep sweep(const orientcheck::Registry& reg, const rc::detail::TestParams& params, const std::string& run,
            const std::set<std::string>& show_ids = {}) {
  Sweep out;
  for (const orientcheck::Property& p : reg.properties()) {
    const orientcheck::Outcome o = orientcheck::run(p, "broken/" + p.id, params);
    ++out.count[o.status];
    if (o.status != orientcheck::Status::fail) continue;
    if (show_ids.count(p.id) > 0) out.shown[p.id] = orientcheck::describe(o);
    EXPECT_FALSE(o.counterexample.empty()) << run << ": " << p.id << " failed without a counterexample:\n"
                                           << orientcheck::describe(o);
    std::map<std::string, int> seen;
    std::string unnamed;  // the offending entries, one a line
    int n_unnamed = 0;
    for (const auto& [description, value] : o.counterexample) {
      ++seen[description];
      if (!is_type_name(description)) {
        out.names.insert(description);
        continue;
      }
      ++n_unnamed;
      unnamed += "  '" + description + "' (= " + value + ")\n";
    }
    ++out.checked_failures;
    out.laws.insert(p.id.substr(0, p.id.find('[')));
    if (n_unnamed > 0)
      ADD_FAILURE() << run << ": " << p.id << ": " << n_unnamed << " draws have no name, only a type: name them "
                    << "(*gen::...().as(\"name\") or gen::draw(g, \"name\"))\n"
                    << unnamed << orientcheck::describe(o);
    // Two draws of one law share a name only by mistake (a helper called twice with the same
    // name): the counterexample could not say which value is which.
    for (const auto& [description, n] : seen)
      if (n > 1 && !is_type_name(description))
        ADD_FAILURE() << run << ": " << p.id << ": " << n << " draws are named '" << description
                      << "': give each its own name\n"
                      << orientcheck::describe(o);
  }
  return out;
}

rc::detail::TestParams small_params(std::uint64_t seed, bool shrink) {
  rc::detail::TestParams params;
  params.seed = seed;
  params.maxSuccess = 100;
  params.maxSize = 100;
  params.disableShrinking = !shrink;
  return params;
}

// The shrunk counterexamples, as a failure prints them.
TEST(NamedDraws, EveryShrunkCounterexampleEntryOfABrokenBackendIsNamed) {
  const orientcheck::Registry reg = orientcheck::erased_catalogue(orientcheck::erase_backend<Broken>());
  // Fixed seed: the counts below are then reproducible.
  Sweep s = sweep(reg, small_params(20250101, true), "shrunk",
                  {"axis_angle.composition_same_axis", "transform.compose_then_apply",
                   "euler.gimbal_flag[intrinsic zyx]"});
  std::cout << "broken backend: " << reg.properties().size() << " properties, " << s.count[orientcheck::Status::fail]
            << " failed (" << s.checked_failures << " checked, of " << s.laws.size() << " laws), "
            << s.count[orientcheck::Status::pass] << " passed, " << s.count[orientcheck::Status::not_applicable]
            << " n/a, " << s.count[orientcheck::Status::gave_up] << " gave up, " << s.count[orientcheck::Status::error]
            << " errors; " << s.names.size() << " distinct names\n";
  for (const auto& [id, text] : s.shown) std::cout << id << ":\n" << text;

  // The check covers the catalogue only if nearly every law fails somewhere. Observed with this
  // seed: 132 of the 138 properties fail, and with them 101 laws (all 94 outside bad_input.*, and
  // 7 of its 10 orient-contract laws); the properties that pass are instances of laws that fail
  // for another convention or method (the identity to_quat makes x-y-z's single-axis Euler lerp
  // exact; the slowed lerp is still monotone) or bad_input laws whose documented results Broken
  // happens to keep. 120 and 94 leave a little room for a law that changes; both bounds fail if
  // the backend or the run stop exercising the catalogue.
  EXPECT_GE(s.checked_failures, 120) << "too few properties failed for the check to cover the catalogue";
  EXPECT_GE(s.laws.size(), 94u) << "some law no longer fails for the broken backend: its draws go unchecked";
}

// Shrinking takes most draws to their simplest branch (kind 0, the first case of a switch), so
// the shrunk counterexamples show only some of the names; the first failing case of unshrunk runs
// at several seeds shows the draws of the other branches too.
TEST(NamedDraws, EveryUnshrunkCounterexampleEntryOfABrokenBackendIsNamed) {
  const orientcheck::Registry reg = orientcheck::erased_catalogue(orientcheck::erase_backend<Broken>());
  std::set<std::string> names;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const Sweep s = sweep(reg, small_params(seed, false), "unshrunk, seed " + std::to_string(seed));
    names.insert(s.names.begin(), s.names.end());
  }
  std::cout << names.size() << " distinct names in the unshrunk counterexamples of 16 seeds\n";
  // Observed: 169 with the bad_input.* draws (157 without them; the shrunk run alone 123); fewer
  // than 150 means branches of the helper generators went unchecked.
  EXPECT_GE(names.size(), 150u) << "the unshrunk runs no longer reach most of the named draws";
}

}  // namespace
