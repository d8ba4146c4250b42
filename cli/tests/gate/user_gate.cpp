// cli/tests/gate/user_gate.cpp — a user's gate as orientcheck_add_conformance builds one
// (gate_main with the user's catalogue), for a hand-made backend "partial" whose few laws end in
// every way a law can: checks something and passes, is n/a (a capability the backend lacks), has
// nothing to check in any case, has nothing to check in some cases, and fails (with a tolerance
// reason the gate must print). Its interpolator is measured as "partial.nlerp". Run by
// cmake/CheckGate.cmake (CTest gate_contract) with the budgets files beside it (user_gate*.toml).
#include <rapidcheck.h>

#include <orient/interpolate.hpp>
#include <vector>

#include "gate.hpp"
#include "orientcheck/registry.hpp"

namespace {

orientcheck::Registry partial_catalogue() {
  orientcheck::Registry r;
  r.add("partial.checks_something", "x + 0 = x for an integer x", "exact: integer arithmetic", "operator+", [] {
    const int x = *rc::gen::inRange(-1000, 1000).as("x");
    RC_ASSERT(x + 0 == x);
  });
  r.not_applicable("partial.needs_frobnicate", "frobnicate(q) = q", "exact", "backend has no frobnicate");
  r.add("partial.nothing_to_check", "every convention the backend lists round-trips", "exact", "conventions",
        [] { RC_TAG("backend lists no convention: nothing to check"); });
  r.add("partial.sometimes_nothing_to_check", "when flagged, k > 0", "exact", "flag", [] {
    const int k = *rc::gen::inRange(0, 4).as("k");
    if (k == 0) {
      RC_TAG("not flagged: no choice to check");
      return;
    }
    RC_TAG("flagged");
    RC_ASSERT(k > 0);
  });
  r.add("partial.planted_failure", "2 x = x for an integer x in [1, 100) (false: a planted failure)",
        "exact: PLANTED-TOLERANCE-REASON, integers are exact", "operator*", [] {
          const int x = *rc::gen::inRange(1, 100).as("x");
          RC_ASSERT(2 * x == x);
        });
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  orientcheck::BackendCatalogue b;
  b.library = "partial";
  b.version = "1.0";
  b.precision = "float";
  b.make = partial_catalogue;
  b.float_interpolators = [] {
    orientcheck::Interpolator<float> nlerp;
    nlerp.name = "nlerp";
    nlerp.functions = "orient::nlerp";
    nlerp.traits.linear_blend = true;
    nlerp.fn = [](const orient::Quat<float>& p, const orient::Quat<float>& q, const float& t) {
      return orient::nlerp(p, q, t, orient::Path::shortest);
    };
    return std::vector<orientcheck::Interpolator<float>>{nlerp};
  };
  return orientcheck::gate::gate_main(argc, argv, {b});
}
