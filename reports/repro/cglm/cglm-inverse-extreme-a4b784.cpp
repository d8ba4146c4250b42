// cglm 0.8.8 (float): glm_quat_inv — NaN/Inf.
// Reproduction of orientcheck conformance finding cglm-inverse-extreme-a4b784, found with cglm 0.8.8
// (orientcheck call inverse).
//
// Expected: q^-1 = conj(q) / |q|^2 for every nonzero q (the conjugate is the inverse of a unit q
// only); the constants below are that, computed in MPFR and rounded to T.
// orientcheck observed (w=inf, x=-nan, y=-nan, z=-nan);
// relative error |q - q_ref| / |q_ref| = NaN (NaN/Inf).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG cglm-inverse-extreme-a4b784.cpp -o cglm-inverse-extreme-a4b784
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <cglm/cglm.h>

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
  const T q[4] = {0x1p-123f, 0x0p+0f, 0x0p+0f, 0x0p+0f};

  // The call (as orientcheck's adapter properties/backends/cglm.hpp makes it).
  versor cq;
  glm_quat_init(cq, q[1], q[2], q[3], q[0]);  // cglm stores [x, y, z, w]
  versor cr;
  glm_quat_inv(cq, cr);
  const T r[4] = {cr[3], cr[0], cr[1], cr[2]};  // back to (w, x, y, z)

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1p+123f, -0x0p+0f, -0x0p+0f, -0x0p+0f};

  std::printf("glm_quat_inv:            (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR): (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: |r - expected| / |expected|, the relative error of the 4-vector (orientcheck's measure).
  R diff[4];
  for (int i = 0; i < 4; ++i) diff[i] = R(r[i]) - R(want[i]);
  const double error = double(norm(diff, 4) / norm(want, 4));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (relative error |q - q_ref| / |q_ref|)\n", error, error / eps);
  else std::puts("error: the result is not finite");

  // Reproduced: a NaN or Inf where orient's exact answer is finite.
  const bool reproduced = !finite;
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
