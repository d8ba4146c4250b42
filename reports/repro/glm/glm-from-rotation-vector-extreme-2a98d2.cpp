// glm 0.9.9.8 (double): glm::exp(qua) of (0, v/2) — garbage.
// Reproduction of orientcheck conformance finding glm-from-rotation-vector-extreme-2a98d2, found with glm 0.9.9.8
// (orientcheck call from_rotation_vector).
//
// Expected: exp((0, v/2)) = (cos(|v|/2), sin(|v|/2) v/|v|), the rotation by |v| about v: finite
// and accurate for every finite v, however small.
// orientcheck observed (w=0x0p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0);
// rotation angle (rad) = 1 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG glm-from-rotation-vector-extreme-2a98d2.cpp -o glm-from-rotation-vector-extreme-2a98d2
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

// The angle between the rotations a and b stand for (orient::angle_between of a/|a| and b/|b|):
// 4 atan2(|a - b'|, |a + b'|) with b' = b or -b, whichever is nearer to a.
template <class X, class Y>
R angle_between(const X* a, const Y* b) {
  const R na = norm(a, 4), nb = norm(b, 4);
  R dot = 0, d[4], s[4];
  for (int i = 0; i < 4; ++i) dot += R(a[i]) * R(b[i]);
  for (int i = 0; i < 4; ++i) {
    const R bi = (dot < 0 ? -R(b[i]) : R(b[i])) / nb;
    d[i] = R(a[i]) / na - bi;
    s[i] = R(a[i]) / na + bi;
  }
  return 4 * std::atan2(norm(d, 4), norm(s, 4));
}

int main() {
  // The input, exactly as in orientcheck's report.
  const T v[3] = {0x0.0000000000002p-1022, 0x0p+0, 0x0p+0};

  // The call (as orientcheck's adapter properties/backends/glm.hpp makes it).
  const glm::qua<T> g = glm::exp(glm::qua<T>(T(0), v[0] / T(2), v[1] / T(2), v[2] / T(2)));
  const T r[4] = {g.w, g.x, g.y, g.z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1p+0, 0x0.0000000000001p-1022, 0x0p+0, 0x0p+0};

  std::printf("glm::exp(qua) of (0, v/2): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):   (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: the angle between the rotation r stands for and the expected one (rad); a zero r is 1.
  const double error = norm(r, 4) == 0 ? 1.0 : double(angle_between(r, want));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (rotation angle (rad))\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
