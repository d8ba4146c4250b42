// glm 0.9.9.8 (double): glm::axis(qua), glm::angle(qua) — garbage.
// Reproduction of orientcheck conformance finding glm-to-axis-angle-8ae3e2, found with glm 0.9.9.8
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (0x1.dcd5e39c4db02p-389, -0x1.666414db3863fp-389, 0x1.645d5bbdb8f2dp-394), angle 0x1.a156a5c54f734p-400;
// | |axis| - 1 | = 1 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG glm-to-axis-angle-8ae3e2.cpp -o glm-to-axis-angle-8ae3e2
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#define GLM_ENABLE_EXPERIMENTAL  // for the gtx headers
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

using T = double;  // the precision of the finding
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
  const T q[4] = {0x1.ffffff82bb6b4p-1, 0x1.4d8e488ee2076p-401, -0x1.f5672aebd2686p-402, 0x1.f2917423d8633p-407};

  // The call (as orientcheck's adapter properties/backends/glm.hpp makes it).
  const glm::qua<T> g(q[0], q[1], q[2], q[3]);  // qua(w, x, y, z)
  const glm::vec<3, T> ga = glm::axis(g);
  const T axis[3] = {ga.x, ga.y, ga.z};
  const T angle = glm::angle(g);

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {0x1.9936acfa7c38bp-1, -0x1.3390ec667d033p-1, 0x1.31d3c3339c28p-6};
  const T want_angle = 0x1.a156a62b6b019p-400;

  std::printf("glm::axis(qua), glm::angle(qua): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):         axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

  const bool finite = all_finite(axis, 3) && std::isfinite(angle);
  // The error: | |axis| - 1 | (the axis must be a unit vector).
  const double error = double(std::fabs(norm(axis, 3) - 1));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (| |axis| - 1 |)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
