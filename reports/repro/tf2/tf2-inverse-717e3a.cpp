// tf2 0.7.6 (double): tf2::Quaternion::inverse() — garbage.
// Reproduction of orientcheck conformance finding tf2-inverse-717e3a, found with tf2 0.7.6
// (orientcheck call inverse).
//
// Expected: q^-1 = conj(q) / |q|^2 for every nonzero q (the conjugate is the inverse of a unit q
// only); the constants below are that, computed in MPFR and rounded to T.
// orientcheck observed (w=0x1.16dae31ca3ee6p+506, x=-0x1.48a3f09c19838p+505, y=-0x1.8c3735d3f0b8fp+506, z=0x1.3e5a6b9b6fd18p+502);
// relative error |q - q_ref| / |q_ref| = 1.75556e+305 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG tf2-inverse-717e3a.cpp -o tf2-inverse-717e3a
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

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
  const T q[4] = {0x1.16dae31ca3ee6p+506, 0x1.48a3f09c19838p+505, 0x1.8c3735d3f0b8fp+506, -0x1.3e5a6b9b6fd18p+502};

  // The call (as orientcheck's adapter properties/backends/tf2.hpp makes it).
  const tf2::Quaternion g = tf2::Quaternion(q[1], q[2], q[3], q[0]).inverse();  // Quaternion(x, y, z, w)
  const T r[4] = {g.w(), g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1.16dae31ca3ee7p-508, -0x1.48a3f09c1983ap-509, -0x1.8c3735d3f0b91p-508, 0x1.3e5a6b9b6fd19p-512};

  std::printf("tf2::Quaternion::inverse(): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):    (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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
  const double recorded = 0x1.ffffffffffffep+1013;  // orientcheck's error here, 1.75556e+305

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
