// cglm 0.8.8 (float): glm_quat_slerp — garbage.
// Reproduction of orientcheck conformance finding cglm-interpolate-slerp-ffba30, found with cglm 0.8.8
// (orientcheck call interpolate[slerp]).
//
// Expected: slerp along the short arc (glm_quat_slerp negates p when p.q < 0): the unit
// quaternion a fraction t of the way from p to q at constant angular velocity.
// orientcheck observed (w=-0x1.3f2234p-105, x=0x1.7dec1cp-102, y=0x0p+0, z=0x0p+0);
// rotation angle (rad) = 3.14159 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG cglm-interpolate-slerp-ffba30.cpp -o cglm-interpolate-slerp-ffba30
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
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T p[4] = {0x0p+0f, 0x0p+0f, 0x1.fd3adp-1f, 0x1.a982fp-4f};
  const T q[4] = {-0x1.3f2234p-104f, 0x1.7dec1cp-101f, -0x1.fd3adp-1f, -0x1.a982fp-4f};
  const T t = 0x1p-1f;

  // The call (as orientcheck's adapter properties/backends/cglm.hpp makes it).
  versor cp, cq, cr;
  glm_quat_init(cp, p[1], p[2], p[3], p[0]);  // cglm stores [x, y, z, w]
  glm_quat_init(cq, q[1], q[2], q[3], q[0]);
  glm_quat_slerp(cp, cq, t, cr);
  const T r[4] = {cr[3], cr[0], cr[1], cr[2]};  // back to (w, x, y, z)

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1.3f2234p-105f, -0x1.7dec1cp-102f, 0x1.fd3adp-1f, 0x1.a982fp-4f};

  std::printf("glm_quat_slerp:          (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR): (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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
  const double recorded = 0x1.921fb54442d18p+1;  // orientcheck's error here, 3.14159

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
