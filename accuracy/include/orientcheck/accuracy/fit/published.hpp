// orientcheck/accuracy/fit/published.hpp — the published constants, read from the method catalogue (methods/).
// Part of the minimax fits (fit.hpp documents the whole: forms, stages, settings, cost).
#pragma once

#include <orientcheck/methods/catalogue.hpp>
#include "model.hpp"

namespace orientcheck::accuracy::fit {

// ---- published constants: the method catalogue's (methods/, exactly as printed) ------------------------------

/// The published constants of a catalogue method ("blow_article", "kapoulkine_k2_notebook", …), in
/// the order of its form above; empty for a method without published constants.
inline Coefficients published(std::string_view method) {
  const methods::MethodInfo* m = methods::find(method);
  return m ? m->constants : Coefficients{};
}

/// A published method: its name (as in the engine's registry where it exists), form and constants.
struct Published {
  std::string method;
  Model model;
  Coefficients coefficients;
};

/// Every method of the catalogue's Blow and Kapoulkine families with the form its constants fit
/// (Blow: blow; Kapoulkine K0: kapoulkine_k0; K1 and K2: kapoulkine_k12), in catalogue order.
inline std::vector<Published> published_methods() {
  std::vector<Published> out;
  for (const methods::MethodInfo& m : methods::catalogue()) {
    if (m.family == methods::Family::blow) out.push_back({m.name, Model::blow(), m.constants});
    else if (m.family == methods::Family::kapoulkine)
      out.push_back({m.name, m.degree == 0 ? Model::kapoulkine_k0() : Model::kapoulkine_k12(), m.constants});
  }
  return out;
}

}  // namespace orientcheck::accuracy::fit
