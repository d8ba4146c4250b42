// Shared helpers of the adapter unit tests (properties/tests/<lib>_adapter_test.cpp): known
// rotations built with orient's core, and comparisons at a fixed 16 ε — an adapter test checks
// conventions on well-conditioned inputs (90° turns, distinct components), where any library
// computes to a few ε and a convention mistake is an O(1) error.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

#include "orientcheck/backend.hpp"
#include "orientcheck/bad_input_probes.hpp"

namespace orientcheck::adapter_test {

using orient::Axis;

/// 16 ε: a few rounded operations on unit-size values; a convention error is O(1).
template <class T>
T tol() {
  return T(16) * std::numeric_limits<T>::epsilon();
}
template <class T>
T pi() {
  return T(3.14159265358979323846L);
}
template <class T>
Vec3<T> unit_axis(Axis a) {
  return Vec3<T>{a == Axis::x ? T(1) : T(0), a == Axis::y ? T(1) : T(0), a == Axis::z ? T(1) : T(0)};
}
/// orient's (cos θ/2, sin θ/2 · axis) about a coordinate axis.
template <class T>
Quat<T> about(Axis a, T angle) {
  return orient::quat_from_axis_angle(unit_axis<T>(a), angle);
}
/// An asymmetric rotation with four distinct nonzero components: a permutation or a
/// transposition of it is a different rotation.
template <class T>
Quat<T> asymmetric() {
  return orient::normalized(Quat<T>{T(0.9), T(0.1), T(-0.3), T(0.2)});
}
template <class T>
void expect_quat(const Quat<T>& got, const Quat<T>& want) {
  EXPECT_NEAR(got.w, want.w, tol<T>());
  EXPECT_NEAR(got.x, want.x, tol<T>());
  EXPECT_NEAR(got.y, want.y, tol<T>());
  EXPECT_NEAR(got.z, want.z, tol<T>());
}
template <class T>
void expect_vec(const Vec3<T>& got, const Vec3<T>& want) {
  EXPECT_NEAR(got.x, want.x, tol<T>());
  EXPECT_NEAR(got.y, want.y, tol<T>());
  EXPECT_NEAR(got.z, want.z, tol<T>());
}
template <class T>
void expect_matrix(const Mat3<T>& got, const Mat3<T>& want) {
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(got.m[r][c], want.m[r][c], tol<T>()) << "entry " << r << "," << c;
}
/// Same rotation (q and −q equal), by orient's angle between them.
template <class T>
void expect_same_rotation(const Quat<T>& got, const Quat<T>& want) {
  EXPECT_LE(orient::angle_between(got, want), tol<T>())
      << "got (" << got.w << ", " << got.x << ", " << got.y << ", " << got.z << "), want (" << want.w << ", " << want.x
      << ", " << want.y << ", " << want.z << ")";
}

/// The keys of DeclaredConvention (backend.hpp), with "euler.ranges[<orient::name(sequence)>]"
/// for each of the 24 sequences.
inline std::set<std::string> declared_convention_keys() {
  std::set<std::string> keys{"axis_angle.angle_range", "axis_angle.identity_axis", "inverse.unit_only",
                             "euler.ranges",           "euler.lock",               "rotation_vector.range",
                             "two_vectors.antiparallel"};
  for (const orient::EulerSequence& s : orient::all_euler_sequences)
    keys.insert("euler.ranges[" + std::string(orient::name(s)) + "]");
  return keys;
}

namespace detail {
/// A documentation line without its indentation, comment leader ("//", "///", "//!", "/**", "/*!",
/// "/*", "*") and trailing "*/" or blanks.
inline std::string doc_text(std::string line) {
  const auto ltrim = [](std::string& t) { t.erase(0, t.find_first_not_of(" \t")); };
  ltrim(line);
  for (const char* leader : {"/**", "/*!", "/*", "///", "//!", "//", "*"}) {
    const std::string l(leader);
    if (line.compare(0, l.size(), l) == 0 && line.compare(0, 2, "*/") != 0) {
      line.erase(0, l.size());
      break;
    }
  }
  ltrim(line);
  if (line.size() >= 2 && line.compare(line.size() - 2, 2, "*/") == 0) line.erase(line.size() - 2);
  line.erase(line.find_last_not_of(" \t\r") + 1);
  return line;
}
}  // namespace detail

/// Evidence "path:line: quoted text" (or "path:first-last: ..." for a quote over several lines):
/// the quoted text must be found, verbatim, on that line of the file (several lines: their text,
/// comment leaders removed, joined by single blanks). The path is relative to `root` unless
/// absolute (root "/usr/include/" for a library's installed headers).
inline void expect_quoted(const std::string& evidence, const std::string& root = "/usr/include/") {
  ASSERT_FALSE(evidence.empty());
  // "path:L: text" or "path:L1-L2: text"; the path itself has no ':'.
  const std::size_t c1 = evidence.find(':');
  ASSERT_NE(c1, std::string::npos) << evidence;
  const std::size_t c2 = evidence.find(": ", c1 + 1);
  ASSERT_NE(c2, std::string::npos) << evidence;
  const std::string path = evidence.substr(0, c1);
  const std::string lines = evidence.substr(c1 + 1, c2 - c1 - 1);
  const std::string quote = evidence.substr(c2 + 2);
  ASSERT_FALSE(quote.empty()) << evidence;
  const std::size_t dash = lines.find('-');
  const int first = std::stoi(lines.substr(0, dash));
  const int last = dash == std::string::npos ? first : std::stoi(lines.substr(dash + 1));
  ASSERT_GE(last, first) << evidence;
  std::ifstream in(path.front() == '/' ? path : root + path);
  ASSERT_TRUE(in.good()) << "cannot open " << path;
  std::string text, joined;
  for (int i = 1; i <= last && std::getline(in, text); ++i) {
    if (i < first) continue;
    if (first == last) joined = text;  // one line: the quote is a verbatim part of it
    else joined += (joined.empty() ? "" : " ") + detail::doc_text(text);
  }
  EXPECT_NE(joined.find(quote), std::string::npos) << path << ":" << lines << " reads \"" << joined << "\", not \""
                                                    << quote << "\"";
}

/// Each declared convention (backend.hpp, DeclaredConvention) has a known key, a statement, and
/// evidence quoted from the library's installed headers (expect_quoted).
inline void expect_declared_conventions_well_formed(const std::vector<DeclaredConvention>& declared) {
  const std::set<std::string> keys = declared_convention_keys();
  for (const DeclaredConvention& d : declared) {
    SCOPED_TRACE("declared convention " + d.key);
    EXPECT_EQ(keys.count(d.key), 1U) << "unknown key " << d.key;
    EXPECT_FALSE(d.statement.empty());
    expect_quoted(d.evidence);
  }
}

/// Each documented bad-input result of B (backend.hpp, DeclaredBadInput) is quoted (expect_quoted),
/// names a function and input class B has a probe for (bad_input_probes.hpp; otherwise its law is
/// n/a) and is declared once. With `must_hold` (orient's own core), every variant of the class
/// also gives the documented outcome in the survey; for a third-party library a broken
/// documented result is a conformance finding (its law fails), not an adapter error.
template <class B>
void expect_declared_bad_input_well_formed(const std::string& root = "/usr/include/", bool must_hold = false) {
  using T = typename B::scalar;
  const std::vector<BadInputProbe<T>> probes = bad_input_probes<B>();
  std::set<std::pair<std::string, int>> seen;
  for (const DeclaredBadInput& d : B::declared_bad_input()) {
    SCOPED_TRACE("declared bad input " + d.function + " / " + to_string(d.input));
    EXPECT_TRUE(seen.insert({d.function, static_cast<int>(d.input)}).second) << "declared twice";
    expect_quoted(d.evidence, root);
    std::size_t i = 0;
    while (i < probes.size() && !(probes[i].function == d.function && probes[i].input == d.input)) ++i;
    ASSERT_LT(i, probes.size()) << "no probe for this function and input class";
    if (!must_hold) continue;
    const BadInputSurveyRow row = survey_probe<B>(i);
    for (const BadInputObservation& o : row.observations)
      EXPECT_EQ(to_string(o.outcome), std::string(to_string(d.outcome))) << d.function << "(" << o.input << ") = " << o.result;
  }
}

}  // namespace orientcheck::adapter_test
