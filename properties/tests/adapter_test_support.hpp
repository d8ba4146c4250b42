// Shared helpers of the adapter unit tests (properties/tests/<lib>_adapter_test.cpp): known
// rotations built with orient's core, and comparisons at a fixed 16 ε — an adapter test checks
// conventions on well-conditioned inputs (90° turns, distinct components), where any library
// computes to a few ε and a convention mistake is an O(1) error.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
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
#include "orientcheck/capabilities.hpp"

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

// ---- api_functions() inventory (backend.hpp, ApiFunction) ----------------------------------------

/// The names an ApiFunction's wrapped_by may use, as the catalogue names its properties: the
/// capabilities of library_functions(), "interpolate[<name>]" of each interpolator, and
/// "euler.to_quat[<sequence>]" / "euler.from_quat[<sequence>]" of each Euler convention
/// (orient::name of its sequence, " #2" for a second convention of the same sequence; from_quat
/// only for a convention that has one).
template <class B>
std::set<std::string> api_wrapper_names() {
  std::set<std::string> names;
  for (const auto& [capability, function] : B::library_functions()) names.insert(capability);
  if constexpr (HasInterpolators<B>)
    for (const auto& m : B::interpolators()) names.insert("interpolate[" + m.name + "]");
  if constexpr (HasEuler<B>) {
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

/// The identifier an entry's cited header line must contain: the name before the argument list,
/// without template arguments (an operator's own '<' kept), the first of "a / b" or "a, b"
/// alternatives, without qualification or return type ("Eigen::QuaternionBase<D>::slerp(t, q)" ->
/// "slerp", "glm::qua operator*(qua, qua)" -> "operator*", "dQMultiply0, dQMultiply1" ->
/// "dQMultiply0").
inline std::string api_identifier(const std::string& function) {
  const std::string f = function.substr(0, function.find('('));
  const auto after_operator = [](const std::string& t) { return t.size() >= 8 && t.compare(t.size() - 8, 8, "operator") == 0; };
  std::string plain;
  int depth = 0;
  for (const char c : f) {
    if (c == '<' && (depth > 0 || !after_operator(plain))) ++depth;
    else if (c == '>' && depth > 0) --depth;
    else if (depth == 0) plain += c;
  }
  plain = plain.substr(0, plain.find(" / "));
  for (std::size_t slash = plain.find('/'); slash != std::string::npos; slash = plain.find('/', slash + 1))
    if (!after_operator(plain.substr(0, slash))) {
      plain.erase(slash);
      break;
    }
  plain = plain.substr(0, plain.find(','));
  plain.erase(plain.find_last_not_of(' ') + 1);
  if (const std::size_t q = plain.rfind("::"); q != std::string::npos) plain.erase(0, q + 2);
  if (const std::size_t sp = plain.rfind(' '); sp != std::string::npos && !after_operator(plain.substr(0, sp)))
    plain.erase(0, sp + 1);
  return plain;
}

/// The names of the backend (api_wrapper_names) an entry's wrapped_by claims: the name itself, or,
/// for an entry that stands for a family of Euler conventions (one library function taking the
/// axis order as an argument, backend.hpp, ApiFunction), every name the pattern matches, where
/// '*' stands for the three axis letters of a sequence ("euler.from_quat[intrinsic *]",
/// "euler.to_quat[intrinsic * #2]").
inline std::vector<std::string> api_wrapped_names(const std::string& wrapped_by, const std::set<std::string>& names) {
  const std::size_t star = wrapped_by.find('*');
  if (star == std::string::npos) return names.count(wrapped_by) != 0 ? std::vector<std::string>{wrapped_by} : std::vector<std::string>{};
  const std::string before = wrapped_by.substr(0, star), after = wrapped_by.substr(star + 1);
  std::vector<std::string> out;
  for (const std::string& n : names) {
    if (n.size() != before.size() + 3 + after.size() || n.compare(0, before.size(), before) != 0 ||
        n.compare(before.size() + 3, std::string::npos, after) != 0)
      continue;
    const std::string axes = n.substr(before.size(), 3);
    if (std::all_of(axes.begin(), axes.end(), [](char c) { return c == 'x' || c == 'y' || c == 'z'; })) out.push_back(n);
  }
  return out;
}

/// `s` without blanks: OSG writes "operator * (", an inventory "operator*(".
inline std::string without_blanks(std::string s) {
  s.erase(std::remove_if(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; }), s.end());
  return s;
}

/// An adapter's inventory of the library's public rotation functions (B::api_functions()) agrees
/// with the backend:
/// - every entry names a function, is listed once, and has exactly one of wrapped_by / reason;
/// - its header "path:line" (relative to /usr/include, or absolute) exists and that line names the
///   function (api_identifier, blanks ignored);
/// - every wrapped_by is a name of the backend (api_wrapper_names), or a pattern for a family of
///   Euler conventions that matches at least one (api_wrapped_names), or several of those
///   separated by "; ";
/// - every capability, interpolator and Euler convention of the backend is claimed by an entry, so
///   nothing the backend calls is missing from the list, except the capabilities in `composed`,
///   which the adapter builds from functions listed under other capabilities (e.g. a q·p·q⁻¹
///   sandwich of the library's product and inverse); each of those must be a capability of B.
template <class B>
void expect_api_functions_consistent(const std::set<std::string>& composed = {}) {
  const std::set<std::string> names = api_wrapper_names<B>();
  const std::vector<ApiFunction> api = B::api_functions();
  ASSERT_FALSE(api.empty());
  std::set<std::string> seen, claimed;
  for (const ApiFunction& f : api) {
    SCOPED_TRACE(f.function + " at " + f.header);
    EXPECT_FALSE(f.function.empty());
    EXPECT_TRUE(seen.insert(f.function).second) << "listed twice";
    EXPECT_NE(f.wrapped_by.empty(), f.reason.empty()) << "needs exactly one of wrapped_by / reason";
    // wrapped_by: one name or pattern, or several separated by "; " (one function behind several
    // conventions, e.g. Bullet's getEulerZYX(solution_number) behind its two extrinsic xyz ones).
    for (std::size_t from = 0; !f.wrapped_by.empty() && from != std::string::npos;) {
      const std::size_t sep = f.wrapped_by.find("; ", from);
      const std::string one = f.wrapped_by.substr(from, sep == std::string::npos ? std::string::npos : sep - from);
      from = sep == std::string::npos ? sep : sep + 2;
      const std::vector<std::string> matched = api_wrapped_names(one, names);
      EXPECT_FALSE(matched.empty()) << "wrapped_by \"" << one << "\" is not a name of the backend";
      claimed.insert(matched.begin(), matched.end());
    }
    // "path:line", or "path:first-last" for a declaration over several lines.
    const std::size_t colon = f.header.rfind(':');
    ASSERT_NE(colon, std::string::npos) << "header is not path:line";
    const std::string path = f.header.substr(0, colon), lines = f.header.substr(colon + 1);
    const int first = std::stoi(lines);
    const int last = lines.find('-') == std::string::npos ? first : std::stoi(lines.substr(lines.find('-') + 1));
    ASSERT_GE(first, 1) << f.header;
    ASSERT_GE(last, first) << f.header;
    std::ifstream in(path.front() == '/' ? path : "/usr/include/" + path);
    ASSERT_TRUE(in.good()) << "cannot open " << path;
    std::string text, cited;
    int read = 0;
    while (read < last && std::getline(in, text))
      if (++read >= first) cited += text;
    ASSERT_EQ(read, last) << path << " has fewer lines";
    const std::string id = without_blanks(api_identifier(f.function));
    ASSERT_FALSE(id.empty());
    EXPECT_NE(without_blanks(cited).find(id), std::string::npos)
        << f.header << " reads \"" << cited << "\", which does not name " << id;
  }
  for (const std::string& n : names) {
    if (composed.count(n) == 0) {
      EXPECT_EQ(claimed.count(n), 1U) << n << " wraps no listed function";
    }
  }
  for (const std::string& c : composed) {
    EXPECT_EQ(names.count(c), 1U) << c << " is not a capability of the backend";
    EXPECT_EQ(claimed.count(c), 0U) << c << " is composed, yet an entry claims it";
  }
}

}  // namespace orientcheck::adapter_test
