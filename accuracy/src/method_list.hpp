// accuracy/src/method_list.hpp — the list of lib/'s interpolation methods, written once and
// compiled twice: by methods.cpp (every precision, the registry) and by fma_methods.cpp (float
// only, with FMA contraction: the "float+fma" twins). orient_methods(add) calls
// add(name, functions, normalizes, exact_slerp, generic lambda) once per method, in order.
// Adding a method is one line here.
#pragma once

#include <string>
#include <utility>

#include <orient/fast_slerp.hpp>
#include <orient/interpolate.hpp>
#include <orient/polyslerp.hpp>

namespace orientcheck::accuracy::method_list {

using orient::EberlyLambda;
using orient::KapoulkineCoefficients;
using orient::Path;

template <class Add, int... N>
void add_eberly(Add& add, std::integer_sequence<int, N...>) {
  (add("eberly_" + std::to_string(N + 1), "orient::slerp_eberly<" + std::to_string(N + 1) + ", paper2011>", false,
       false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<N + 1, EberlyLambda::paper2011>(p, q, t); }),
   ...);
  (add("eberly_revised_" + std::to_string(N + 1), "orient::slerp_eberly<" + std::to_string(N + 1) + ", revised2023>",
       false, false,
       [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<N + 1, EberlyLambda::revised2023>(p, q, t); }),
   ...);
}
template <class Add, int... N>
void add_eberly_restricted(Add& add, std::integer_sequence<int, N...>) {
  (add("eberly_restricted_" + std::to_string(N + 1), "orient::slerp_eberly_restricted<" + std::to_string(N + 1) + ">",
       false, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly_restricted<N + 1>(p, q, t); }),
   ...);
}

template <class Add>
void orient_methods(Add&& add) {
  // clang-format off
  add("lerp", "orient::lerp(Path::shortest)", false, false, [](const auto& p, const auto& q, const auto& t) { return orient::lerp(p, q, t, Path::shortest); });
  add("nlerp", "orient::nlerp(Path::shortest)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::nlerp(p, q, t, Path::shortest); });
  add("slerp_textbook", "orient::slerp_textbook(Path::shortest)", true, true, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_textbook(p, q, t, Path::shortest); });
  add("slerp", "orient::slerp(Path::shortest)", true, true, [](const auto& p, const auto& q, const auto& t) { return orient::slerp(p, q, t, Path::shortest); });
  add("blow_article", "orient::slerp_blow_article", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_article(p, q, t); });
  add("blow_code", "orient::slerp_blow_code", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_code(p, q, t); });
  add("kapoulkine_k0", "orient::slerp_kapoulkine_k0<post>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0<KapoulkineCoefficients::post>(p, q, t); });
  add("kapoulkine_k1", "orient::slerp_kapoulkine_k1<post>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1<KapoulkineCoefficients::post>(p, q, t); });
  add("kapoulkine_k2", "orient::slerp_kapoulkine_k2<post>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2<KapoulkineCoefficients::post>(p, q, t); });
  add("kapoulkine_k0_notebook", "orient::slerp_kapoulkine_k0<notebook>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0<KapoulkineCoefficients::notebook>(p, q, t); });
  add("kapoulkine_k1_notebook", "orient::slerp_kapoulkine_k1<notebook>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1<KapoulkineCoefficients::notebook>(p, q, t); });
  add("kapoulkine_k2_notebook", "orient::slerp_kapoulkine_k2<notebook>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2<KapoulkineCoefficients::notebook>(p, q, t); });
  add("polyslerp_1", "orient::slerp_polyslerp<1> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<1>(p, q, t); });
  add("polyslerp_2", "orient::slerp_polyslerp<2> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<2>(p, q, t); });
  add("polyslerp_3", "orient::slerp_polyslerp<3> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<3>(p, q, t); });
  add("polyslerp_4", "orient::slerp_polyslerp<4> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<4>(p, q, t); });
  add("polyslerp_5", "orient::slerp_polyslerp<5> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<5>(p, q, t); });
  add_eberly(add, std::make_integer_sequence<int, 16>{});
  add_eberly_restricted(add, std::make_integer_sequence<int, 12>{});
  add("slide46_literal", "orient::slerp_slide46_literal (the seed's slide 46 as transcribed: known defective)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_slide46_literal(p, q, t); });
  // clang-format on
}


}  // namespace orientcheck::accuracy::method_list
