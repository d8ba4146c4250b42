// orientcheck/methods/method_info.hpp — what the catalogue says about one interpolation method:
// its name, family, degree, formula in words, source, published constants and traits.
//
// The catalogue (catalogue.hpp) holds one MethodInfo per method of lib/; everything else that
// needs to know about a method (the accuracy engine's registry, the property catalogue's
// interpolators, the fits' published constants, the report's families, colours and groupings,
// the "methods" section of the accuracy results) reads it from there. This header depends on
// nothing but the standard library.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace orientcheck::methods {

/// The families of lib/'s methods, in the order the report lists them.
enum class Family {
  linear,             ///< lerp and nlerp: a (normalized) linear blend of the keys
  exact_slerp,        ///< slerp and slerp_textbook: exact slerp, to rounding
  blow,               ///< Jonathan Blow's time correction of nlerp (article and code constants)
  kapoulkine,         ///< Arseny Kapoulkine's K0, K1, K2 time corrections (post and notebook constants)
  polyslerp,          ///< orientcheck's own polynomial time correction, after Busser's PolySlerp
  eberly_2011,        ///< David Eberly's series, the 2011 paper's λ table
  eberly_revised,     ///< the same series with the revised 2023 λ table
  eberly_restricted,  ///< the series on the half arc (midpoint reduction), the "R" λ table
  defective,          ///< the seed's slide 46 as transcribed: kept to show a published defect
};

/// The family's identifier in files ("eberly_2011") and its title in the report ("Eberly 2011").
struct FamilyInfo {
  Family family;
  std::string_view id;
  std::string_view title;
};

/// Every family in the order above.
inline const std::vector<FamilyInfo>& families() {
  static const std::vector<FamilyInfo> f = {
      {Family::linear, "linear", "lerp, nlerp"},
      {Family::exact_slerp, "exact_slerp", "slerp, slerp_textbook"},
      {Family::blow, "blow", "Blow"},
      {Family::kapoulkine, "kapoulkine", "Kapoulkine K0-K2"},
      {Family::polyslerp, "polyslerp", "polyslerp 1-5"},
      {Family::eberly_2011, "eberly_2011", "Eberly 2011"},
      {Family::eberly_revised, "eberly_revised", "Eberly 2023 revised"},
      {Family::eberly_restricted, "eberly_restricted", "Eberly restricted"},
      {Family::defective, "defective", "slide46_literal"},
  };
  return f;
}

inline const FamilyInfo& family_info(Family f) {
  for (const FamilyInfo& i : families())
    if (i.family == f) return i;
  return families().front();  // unreachable: every enumerator is listed
}

/// What a method does, in exact arithmetic. The laws of the property catalogue follow from these
/// (a normalizing method is held to unit norm, a symmetric one to f(p, q, t) = f(q, p, 1 − t), …);
/// the accuracy engine takes the angle error after normalization when `normalizes` is false.
struct Traits {
  bool normalizes = true;     ///< returns unit quaternions (lerp and Eberly do not)
  bool shortest_path = true;  ///< interpolates along the short arc (toward −q when p·q < 0)
  bool exact_slerp = false;   ///< claims exact slerp: no approximation error in exact arithmetic
  bool symmetric = true;      ///< f(p, q, t) = f(q, p, 1 − t) (up to the pair's sign)
  bool monotone = true;       ///< the angle from p grows with t
  bool endpoints = true;      ///< f(p, q, 0) = p and f(p, q, 1) = q'
  bool linear_blend = false;  ///< a (normalized) linear blend of p and q: lerp, nlerp
  bool known_defective = false;  ///< kept to show a published defect
  /// For a known-defective method, the laws (short names) it is known to violate: they are run
  /// anyway and must fail, so that the suite keeps catching the defect.
  std::vector<std::string> known_failures = {};
};

struct MethodInfo {
  std::string name;       ///< "kapoulkine_k2": the name in every results file and table
  Family family = Family::linear;
  /// The method's place in its family: Eberly's number of series terms N, polyslerp's degree N,
  /// Kapoulkine's K index (0, 1, 2); 0 in families whose members have no order (lerp, Blow).
  int degree = 0;
  /// An alternative constant set or evaluation of a member drawn beside it (Kapoulkine's
  /// notebook constants, Blow's code, lerp beside nlerp, slerp_textbook beside slerp): the report
  /// draws it dashed in the same colour ramp.
  bool variant = false;
  std::string functions;  ///< the lib/ function(s) it calls, with their template arguments
  std::string formula;    ///< the formula in words
  std::string source;     ///< who published it, where; the section of docs/references/fast-slerp.md
  /// The published constants in the order the source lists them, as the decimal text lib/ uses
  /// (fit.hpp reads them as exact decimals; accuracy/tests/fit_test.cpp checks that these are
  /// the constants lib/'s function evaluates). Empty where the method has none or where they are
  /// generated (polyslerp: lib/include/orient/polyslerp_coefficients.hpp).
  std::vector<std::string> constants;
  Traits traits;
  /// One of the 17 representatives (catalogue.hpp, Selection::representatives): every member of
  /// a family without degrees, the lowest and highest degree of the others.
  bool representative = false;
};

}  // namespace orientcheck::methods
