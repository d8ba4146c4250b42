// glm 0.9.9.8 (float): glm::log(qua), times 2 — NaN/Inf.
// Reproduction of orientcheck conformance finding glm-to-rotation-vector-2885b4, found with glm 0.9.9.8
// (orientcheck call to_rotation_vector).
//
// Expected: the rotation vector angle * axis (angle in [0, pi]) of the rotation q stands for,
// i.e. 2 log(q) of the unit q on the short branch.
// orientcheck observed (inf, inf, inf);
// relative error |v - v_ref| / max(|v_ref|, |input|) = NaN (NaN/Inf).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG glm-to-rotation-vector-2885b4.cpp -o glm-to-rotation-vector-2885b4
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#define GLM_ENABLE_EXPERIMENTAL  // for the gtx headers
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using T = float;  // the precision of the finding
using R = long double;  // the error is measured in long double

template <class X>
bool all_finite(const X* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// |v| in long double (no overflow or underflow for float or double components).
template <class X>
R norm(const X* v, int n) {
  R s = 0;
  for (int i = 0; i < n; ++i) s += R(v[i]) * R(v[i]);
  return std::sqrt(s);
}

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x0p+0f, 0x0p+0f, 0x0p+0f, 0x0p+0f};

  // The call (as orientcheck's adapter properties/backends/glm.hpp makes it).
  const glm::qua<T> g = glm::log(glm::qua<T>(q[0], q[1], q[2], q[3]));  // qua(w, x, y, z)
  const T r[3] = {T(2) * g.x, T(2) * g.y, T(2) * g.z};  // the rotation vector is 2 log(q)

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3] = {0x0p+0f, 0x0p+0f, 0x0p+0f};

  std::printf("glm::log(qua), times 2:  (%a, %a, %a)\n", r[0], r[1], r[2]);
  std::printf("expected (orient, MPFR): (%a, %a, %a)\n", want[0], want[1], want[2]);

  const bool finite = all_finite(r, 3);
  // The error: |r - expected| / |expected| (absolute when expected = 0).
  R diff[3];
  for (int i = 0; i < 3; ++i) diff[i] = R(r[i]) - R(want[i]);
  const double error = double(norm(want, 3) > 0 ? norm(diff, 3) / norm(want, 3) : norm(diff, 3));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (relative error |v - v_ref| / max(|v_ref|, |input|))\n", error, error / eps);
  else std::puts("error: the result is not finite");

  // Reproduced: a NaN or Inf where orient's exact answer is finite.
  const bool reproduced = !finite;
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
