// tf2 0.7.6 (double): tf2::Quaternion::slerp(q, t) — lost precision.
// Reproduction of orientcheck conformance finding tf2-interpolate-slerp-extreme-03f14b, found with tf2 0.7.6
// (orientcheck call interpolate[slerp]).
//
// Expected: slerp along the short arc (Quaternion.h:316-340 blends towards -q when p.q < 0): the
// unit quaternion a fraction t of the way from p to +-q at constant angular velocity.
// orientcheck observed (w=0x1p+0, x=-0x0.0000000000001p-1022, y=0x0p+0, z=0x0p+0);
// rotation angle (rad) = 7.10543e-15 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG tf2-interpolate-slerp-extreme-03f14b.cpp -o tf2-interpolate-slerp-extreme-03f14b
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
  const T p[4] = {0x1p+0, -0x0.0000000000001p-1022, 0x0p+0, 0x0p+0};
  const T q[4] = {0x1p+0, 0x0p+0, 0x0p+0, -0x1.10a54790d4d2ep-48};
  const T t = 0x1.e0bdc31af4d1p-1;

  // The call (as orientcheck's adapter properties/backends/tf2.hpp makes it).
  const tf2::Quaternion g = tf2::Quaternion(p[1], p[2], p[3], p[0]).slerp(tf2::Quaternion(q[1], q[2], q[3], q[0]), t);  // Quaternion(x, y, z, w)
  const T r[4] = {g.w(), g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1p+0, -0x0p+0, 0x0p+0, -0x1.000000000000ap-48};

  std::printf("tf2::Quaternion::slerp(q, t): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):      (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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
  const double recorded = 0x1.000000000000ap-47;  // orientcheck's error here, 7.10543e-15

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
