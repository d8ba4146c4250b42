// orientcheck/methods/catalogue.hpp — THE list of lib/'s interpolation methods: one entry per
// method, its metadata (method_info.hpp) beside the generic callable that evaluates it.
//
// for_each_method(visit) calls visit(info, f) once per method, in the catalogue's order, with f a
// generic lambda f(p, q, t) that instantiates the method for any scalar type. Everything that
// lists methods follows from it:
//   - the accuracy engine's registry (accuracy/src/methods.cpp, and its float+fma twins compiled
//     again from this same list, accuracy/src/fma_methods.cpp);
//   - orient's interpolators in the property catalogue (properties/backends/orient_core.hpp: every
//     method through the interpolation laws, plus the Path::as_given variants of lerp, nlerp and
//     slerp);
//   - the fits' published constants (accuracy/include/orientcheck/accuracy/fit.hpp);
//   - the report's families, colours and groupings (through the accuracy results' "methods"
//     section, which is catalogue() written out).
// Adding a method of lib/ is one entry here. Depends on lib/ only.
#pragma once

#include "method_info.hpp"

#include <string>
#include <utility>
#include <vector>

#include <orient/fast_slerp.hpp>
#include <orient/interpolate.hpp>
#include <orient/polyslerp.hpp>

namespace orientcheck::methods {

/// Which methods for_each_method visits.
enum class Selection {
  all,              ///< every method of the catalogue
  /// The representatives (MethodInfo::representative): every member of the families without
  /// degrees, and the lowest and highest degree of the others (their main members). 17 of the 62,
  /// the same code paths with the extremes of each family's constants: what the property
  /// catalogue runs in long double, MPFR and the sanitizer build, where all 62 would cost test
  /// and compile time without reaching code the representatives do not.
  representatives,
};

namespace detail {

/// visit(info, f) if the selection includes the method; `representative` is a constant so that an
/// excluded method's callable is never instantiated.
template <Selection S, bool Representative, class Visit, class F>
void emit(Visit& visit, MethodInfo info, F f) {
  if constexpr (S == Selection::all || Representative) {
    info.representative = Representative;
    visit(static_cast<const MethodInfo&>(info), f);
  }
}

inline std::string eberly_formula(int n, std::string_view table) {
  return "Weights g_N(1 − t) on p and ±g_N(t) on q, g_N the first N = " + std::to_string(n) +
         " terms of the series of sin(tα)/sin α in 1 − cos α, the last scaled by λ_N from the " + std::string(table) +
         "; no trigonometry, no division, no normalization.";
}

template <int N>
std::vector<std::string> polyslerp_constants() {
  const auto& d = orient::detail::PolyslerpCoefficients<N>::decimal;
  return {d.begin(), d.end()};
}

template <Selection S, class Visit, int... I>
void eberly(Visit& visit, std::integer_sequence<int, I...>) {
  using orient::EberlyLambda;
  const Traits no_norm{.normalizes = false};
  (emit<S, (I == 0 || I + 1 == 16)>(visit, MethodInfo{"eberly_" + std::to_string(I + 1), Family::eberly_2011, I + 1, false,
                    "orient::slerp_eberly<" + std::to_string(I + 1) + ", paper2011>",
                    eberly_formula(I + 1, "2011 paper's table"),
                    "David Eberly, \"A Fast and Accurate Algorithm for Computing SLERP\", JGT 15(3), 2011 "
                    "(docs/references/fast-slerp.md §4)",
                    {},
                    no_norm},
         [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<I + 1, EberlyLambda::paper2011>(p, q, t); }),
   ...);
  (emit<S, (I == 0 || I + 1 == 16)>(visit, MethodInfo{"eberly_revised_" + std::to_string(I + 1), Family::eberly_revised, I + 1, false,
                    "orient::slerp_eberly<" + std::to_string(I + 1) + ", revised2023>",
                    eberly_formula(I + 1, "revised 2023 table (fitted for α ≤ π/2)"),
                    "David Eberly, Geometric Tools, revised λ table (2023) (docs/references/fast-slerp.md §4)",
                    {},
                    no_norm},
         [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<I + 1, EberlyLambda::revised2023>(p, q, t); }),
   ...);
}

template <Selection S, class Visit, int... I>
void eberly_restricted(Visit& visit, std::integer_sequence<int, I...>) {
  const Traits no_norm{.normalizes = false};
  (emit<S, (I == 0 || I + 1 == 12)>(visit, MethodInfo{"eberly_restricted_" + std::to_string(I + 1), Family::eberly_restricted, I + 1, false,
                    "orient::slerp_eberly_restricted<" + std::to_string(I + 1) + ">",
                    "The exact midpoint h = (p + q')/|p + q'| first, then Eberly's series with N = " + std::to_string(I + 1) +
                        " terms and the \"R\" λ table on the half arc that contains t (angle ≤ π/4); no normalization.",
                    "David Eberly, Geometric Tools, the restricted-range \"R\" variant (docs/references/fast-slerp.md §4)",
                    {},
                    no_norm},
         [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly_restricted<I + 1>(p, q, t); }),
   ...);
}

template <Selection S, class Visit, int... I>
void polyslerp(Visit& visit, std::integer_sequence<int, I...>) {
  (emit<S, (I == 0 || I + 1 == orient::detail::polyslerp_max_degree)>(visit, MethodInfo{"polyslerp_" + std::to_string(I + 1), Family::polyslerp, I + 1, false,
                    "orient::slerp_polyslerp<" + std::to_string(I + 1) + "> (fitted by orientcheck-fit)",
                    "nlerp at t' = t + t(t − ½)(t − 1)·y·(2/3 + y·R(u, y)), y = 1 − |p·q|, u = (2t − 1)², R a polynomial "
                    "of degree " + std::to_string(I) + " in u, fitted minimax by orientcheck-fit.",
                    "orientcheck's own fit after Thomas Busser, \"PolySlerp\", Game Developer, Feb. 2004, whose "
                    "coefficients are not public (docs/references/fast-slerp.md §5); not Busser's method",
                    polyslerp_constants<I + 1>(),
                    {}},
         [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<I + 1>(p, q, t); }),
   ...);
}

inline constexpr const char* blow_source =
    "Jonathan Blow, \"Hacking Quaternions\", Game Developer, March 2002 (docs/references/fast-slerp.md §2)";
inline constexpr const char* kapoulkine_source =
    "Arseny Kapoulkine, \"Approximating slerp\" (2015) and \"Optimizing slerp\" (2016) (docs/references/fast-slerp.md §3)";
inline constexpr const char* k0_formula =
    "nlerp at t' = t + K·t(t − ½)(t − 1), K = k0 − k1·d + k2·d², d = |p·q|.";
inline constexpr const char* k12_formula =
    "nlerp at t' = t + K·t(t − ½)(t − 1), K = A(d)·(t − ½)² + B(d), A = a0 − a1·d + a2·d² − a3·d³, "
    "B = b0 − b1·d + b2·d², d = |p·q|.";

}  // namespace detail

/// Calls visit(const MethodInfo&, f) for every method of lib/ in the selection, in the catalogue's
/// order; f is a generic callable f(p, q, t) returning orient::Quat<T> for any scalar T.
template <Selection S = Selection::all, class Visit>
void for_each_method(Visit&& visit) {
  using orient::KapoulkineCoefficients;
  using orient::Path;
  const Traits unit{};
  const Traits linear_raw{.normalizes = false, .linear_blend = true};
  const Traits linear_unit{.linear_blend = true};
  const Traits exact{.exact_slerp = true};
  // slide 46: t'(0) = 1 + k, and t' is not antisymmetric about ½ (lib/include/orient/interpolate.hpp).
  const Traits defective{.symmetric = false,
                         .monotone = false,
                         .known_defective = true,
                         .known_failures = {"endpoint_start", "symmetric", "monotone", "shortest_path"}};
  const auto kp = [](auto f) { return f; };  // keeps the clang-format of the lines below readable
  // clang-format off
  detail::emit<S, true>(visit, MethodInfo{"lerp", Family::linear, 0, true, "orient::lerp(Path::shortest)",
                   "(1 − t)·p + t·q', q' = ±q on the short arc; not normalized.",
                   "the seed (Van Verth, \"Orientation Representation\"); docs/references/fast-slerp.md §1", {}, linear_raw},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::lerp(p, q, t, Path::shortest); }));
  detail::emit<S, true>(visit, MethodInfo{"nlerp", Family::linear, 0, false, "orient::nlerp(Path::shortest)",
                   "lerp, then normalized: slerp's great circle at the wrong speed (faster in the middle).",
                   "the seed; docs/references/fast-slerp.md §1", {}, linear_unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::nlerp(p, q, t, Path::shortest); }));
  detail::emit<S, true>(visit, MethodInfo{"slerp_textbook", Family::exact_slerp, 0, true, "orient::slerp_textbook(Path::shortest)",
                   "[sin((1 − t)α)·p + sin(tα)·q'] / sin α with α = acos(p·q'), lerp weights when 1 − p·q' ≤ ε.",
                   "the seed; Shoemake, \"Animating Rotation with Quaternion Curves\", SIGGRAPH 1985", {}, exact},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_textbook(p, q, t, Path::shortest); }));
  detail::emit<S, true>(visit, MethodInfo{"slerp", Family::exact_slerp, 0, false, "orient::slerp(Path::shortest)",
                   "Exact slerp with the angle from atan2(|p − q'|, |p + q'|) and sin(tα)/sin α evaluated without "
                   "cancellation (lib/include/orient/interpolate.hpp).",
                   "orientcheck's robust form of Shoemake's slerp", {}, exact},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp(p, q, t, Path::shortest); }));
  detail::emit<S, true>(visit, MethodInfo{"blow_article", Family::blow, 0, false, "orient::slerp_blow_article",
                   "nlerp at t' = 2k·t³ − 3k·t² + (1 + k)·t, k = K·(1 − A·d)², d = |p·q|; constants A, K as printed in the article.",
                   detail::blow_source, {"0.7878088", "0.5069269"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_article(p, q, t); }));
  detail::emit<S, true>(visit, MethodInfo{"blow_code", Family::blow, 0, true, "orient::slerp_blow_code",
                   "Blow's warp with the sample code's constants A, K and its symmetric evaluation about t = ½.",
                   detail::blow_source, {"0.82279687", "0.58549219"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_code(p, q, t); }));
  detail::emit<S, true>(visit, MethodInfo{"kapoulkine_k0", Family::kapoulkine, 0, false, "orient::slerp_kapoulkine_k0<post>", detail::k0_formula,
                   detail::kapoulkine_source, {"0.931872", "1.25654", "0.331442"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0<KapoulkineCoefficients::post>(p, q, t); }));
  detail::emit<S, false>(visit, MethodInfo{"kapoulkine_k1", Family::kapoulkine, 1, false, "orient::slerp_kapoulkine_k1<post>", detail::k12_formula,
                   detail::kapoulkine_source, {"1.0615", "2.97792", "2.89199", "0.983735", "0.853322", "1.07504", "0.225676"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1<KapoulkineCoefficients::post>(p, q, t); }));
  detail::emit<S, true>(visit, MethodInfo{"kapoulkine_k2", Family::kapoulkine, 2, false, "orient::slerp_kapoulkine_k2<post>", detail::k12_formula,
                   detail::kapoulkine_source, {"1.0904", "3.2452", "3.55645", "1.43519", "0.848013", "1.06021", "0.215638"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2<KapoulkineCoefficients::post>(p, q, t); }));
  detail::emit<S, false>(visit, MethodInfo{"kapoulkine_k0_notebook", Family::kapoulkine, 0, true, "orient::slerp_kapoulkine_k0<notebook>",
                   detail::k0_formula, detail::kapoulkine_source,
                   {"0.9318715216714115", "1.2565373635681034", "0.3314415124580582"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0<KapoulkineCoefficients::notebook>(p, q, t); }));
  detail::emit<S, false>(visit, MethodInfo{"kapoulkine_k1_notebook", Family::kapoulkine, 1, true, "orient::slerp_kapoulkine_k1<notebook>",
                   detail::k12_formula, detail::kapoulkine_source,
                   {"1.0614955141127433", "2.977916060065289", "2.8919879808130133", "0.9837346974152782",
                    "0.8533221268232563", "1.075044136945437", "0.22567551596208954"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1<KapoulkineCoefficients::notebook>(p, q, t); }));
  detail::emit<S, false>(visit, MethodInfo{"kapoulkine_k2_notebook", Family::kapoulkine, 2, true, "orient::slerp_kapoulkine_k2<notebook>",
                   detail::k12_formula, detail::kapoulkine_source,
                   {"1.090396913602512", "3.2451999891023524", "3.556454779847742", "1.4351868917790611",
                    "0.8480127106348381", "1.060207692424315", "0.21563837097828362"}, unit},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2<KapoulkineCoefficients::notebook>(p, q, t); }));
  detail::polyslerp<S>(visit, std::make_integer_sequence<int, orient::detail::polyslerp_max_degree>{});
  detail::eberly<S>(visit, std::make_integer_sequence<int, 16>{});
  detail::eberly_restricted<S>(visit, std::make_integer_sequence<int, 12>{});
  detail::emit<S, true>(visit, MethodInfo{"slide46_literal", Family::defective, 0, false,
                   "orient::slerp_slide46_literal (the seed's slide 46 as transcribed: known defective)",
                   "The seed's slide 46 as transcribed: Blow's warp without its final factor t, so t'(0) = 1 + k; the signed dot in k.",
                   "the seed, slide 46 (docs/references/fast-slerp.md §2)", {}, defective},
        kp([](const auto& p, const auto& q, const auto& t) { return orient::slerp_slide46_literal(p, q, t); }));
  // clang-format on
}

/// The metadata of every method, in the catalogue's order.
inline const std::vector<MethodInfo>& catalogue() {
  static const std::vector<MethodInfo> all = [] {
    std::vector<MethodInfo> v;
    for_each_method([&v](const MethodInfo& info, const auto&) { v.push_back(info); });
    return v;
  }();
  return all;
}

/// The method of that name, or nullptr (a library's method, "eigen.slerp", is not in the catalogue).
inline const MethodInfo* find(std::string_view name) {
  for (const MethodInfo& m : catalogue())
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace orientcheck::methods
