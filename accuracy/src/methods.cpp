// The method registry (methods.hpp): every interpolation method of lib/, one line each.
#include "orientcheck/accuracy/methods.hpp"

#include <algorithm>
#include <utility>

#include <orient/fast_slerp.hpp>
#include <orient/interpolate.hpp>
#include <orient/polyslerp.hpp>

namespace orientcheck::accuracy {
namespace {

using orient::EberlyLambda;
using orient::KapoulkineCoefficients;
using orient::Path;

template <int... N>
void add_eberly(std::vector<Method>& r, std::integer_sequence<int, N...>) {
  (add(r, "eberly_" + std::to_string(N + 1), "orient::slerp_eberly<" + std::to_string(N + 1) + ", paper2011>", false,
       false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<N + 1, EberlyLambda::paper2011>(p, q, t); }),
   ...);
  (add(r, "eberly_revised_" + std::to_string(N + 1), "orient::slerp_eberly<" + std::to_string(N + 1) + ", revised2023>",
       false, false,
       [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly<N + 1, EberlyLambda::revised2023>(p, q, t); }),
   ...);
}
template <int... N>
void add_eberly_restricted(std::vector<Method>& r, std::integer_sequence<int, N...>) {
  (add(r, "eberly_restricted_" + std::to_string(N + 1), "orient::slerp_eberly_restricted<" + std::to_string(N + 1) + ">",
       false, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_eberly_restricted<N + 1>(p, q, t); }),
   ...);
}

std::vector<Method> make_registry() {
  std::vector<Method> r;
  // clang-format off
  add(r, "lerp", "orient::lerp(Path::shortest)", false, false, [](const auto& p, const auto& q, const auto& t) { return orient::lerp(p, q, t, Path::shortest); });
  add(r, "nlerp", "orient::nlerp(Path::shortest)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::nlerp(p, q, t, Path::shortest); });
  add(r, "slerp_textbook", "orient::slerp_textbook(Path::shortest)", true, true, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_textbook(p, q, t, Path::shortest); });
  add(r, "slerp", "orient::slerp(Path::shortest)", true, true, [](const auto& p, const auto& q, const auto& t) { return orient::slerp(p, q, t, Path::shortest); });
  add(r, "blow_article", "orient::slerp_blow_article", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_article(p, q, t); });
  add(r, "blow_code", "orient::slerp_blow_code", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_blow_code(p, q, t); });
  add(r, "kapoulkine_k0", "orient::slerp_kapoulkine_k0<post>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0<KapoulkineCoefficients::post>(p, q, t); });
  add(r, "kapoulkine_k1", "orient::slerp_kapoulkine_k1<post>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1<KapoulkineCoefficients::post>(p, q, t); });
  add(r, "kapoulkine_k2", "orient::slerp_kapoulkine_k2<post>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2<KapoulkineCoefficients::post>(p, q, t); });
  add(r, "kapoulkine_k0_notebook", "orient::slerp_kapoulkine_k0<notebook>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k0<KapoulkineCoefficients::notebook>(p, q, t); });
  add(r, "kapoulkine_k1_notebook", "orient::slerp_kapoulkine_k1<notebook>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k1<KapoulkineCoefficients::notebook>(p, q, t); });
  add(r, "kapoulkine_k2_notebook", "orient::slerp_kapoulkine_k2<notebook>", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_kapoulkine_k2<KapoulkineCoefficients::notebook>(p, q, t); });
  add(r, "polyslerp_1", "orient::slerp_polyslerp<1> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<1>(p, q, t); });
  add(r, "polyslerp_2", "orient::slerp_polyslerp<2> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<2>(p, q, t); });
  add(r, "polyslerp_3", "orient::slerp_polyslerp<3> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<3>(p, q, t); });
  add(r, "polyslerp_4", "orient::slerp_polyslerp<4> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<4>(p, q, t); });
  add(r, "polyslerp_5", "orient::slerp_polyslerp<5> (fitted by orientcheck-fit)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_polyslerp<5>(p, q, t); });
  add_eberly(r, std::make_integer_sequence<int, 16>{});
  add_eberly_restricted(r, std::make_integer_sequence<int, 12>{});
  add(r, "slide46_literal", "orient::slerp_slide46_literal (the seed's slide 46 as transcribed: known defective)", true, false, [](const auto& p, const auto& q, const auto& t) { return orient::slerp_slide46_literal(p, q, t); });
  // clang-format on
  return r;
}

}  // namespace

std::vector<Method>& registry() {
  static std::vector<Method> all = make_registry();
  return all;
}
const std::vector<Method>& methods() { return registry(); }

std::vector<const Method*> select_methods(const std::vector<std::string>& names, std::vector<std::string>& unknown) {
  std::vector<const Method*> out;
  const auto& all = methods();
  if (names.empty() || (names.size() == 1 && names[0] == "all")) {
    for (const Method& m : all) out.push_back(&m);
    return out;
  }
  for (const std::string& n : names) {
    bool found = false;
    for (const Method& m : all) {
      const bool match = (!n.empty() && n.back() == '*') ? m.name.compare(0, n.size() - 1, n, 0, n.size() - 1) == 0 : m.name == n;
      if (match && std::find(out.begin(), out.end(), &m) == out.end()) {
        out.push_back(&m);
        found = true;
      } else if (match) {
        found = true;
      }
    }
    if (!found) unknown.push_back(n);
  }
  return out;
}

}  // namespace orientcheck::accuracy
