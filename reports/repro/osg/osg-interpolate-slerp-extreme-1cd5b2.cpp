// osg 3.6.5 (double): osg::Quat::slerp(t, from, to) — lost precision.
// Reproduction of orientcheck conformance finding osg-interpolate-slerp-extreme-1cd5b2, found with osg 3.6.5
// (orientcheck call interpolate[slerp]).
//
// Expected: slerp along the short arc (OSG flips `to` when from.to < 0): the unit quaternion a
// fraction t of the way from p to +-q at constant angular velocity.
// orientcheck observed (w=-0x1.fffecc0700484p-1, x=0x1.32b6f24021db8p-20, y=0x1.0d009aa705a4cp-8, z=0x1.c249e1d3c47d7p-63);
// rotation angle (rad) = 1.87901e-09 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG osg-interpolate-slerp-extreme-1cd5b2.cpp -o osg-interpolate-slerp-extreme-1cd5b2 /usr/lib/x86_64-linux-gnu/libosg.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <osg/Matrixd>
#include <osg/Quat>
#include <osg/Vec3d>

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
  const T p[4] = {-0x1.fffeb074a7babp-1, 0x1.4e2c75c347bcdp-20, 0x1.2515ccc83d706p-8, 0x1.ea99ee400ccd1p-63};
  const T q[4] = {-0x1p+0, -0x0.00000000015cdp-1022, -0x0.00000000013cdp-1022, 0x0.00000000002a4p-1022};
  const T t = 0x1.5091734169d12p-4;

  // The call (as orientcheck's adapter properties/backends/osg.hpp makes it).
  osg::Quat g;
  g.slerp(t, osg::Quat(p[1], p[2], p[3], p[0]), osg::Quat(q[1], q[2], q[3], q[0]));  // Quat(x, y, z, w)
  const T r[4] = {g.w(), g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {-0x1.fffee555580fdp-1, 0x1.32b6fccf34706p-20, 0x1.0d00a3e9bc9dfp-8, 0x1.c249f15427e74p-63};

  std::printf("osg::Quat::slerp(t, from, to): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):       (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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
  const double recorded = 0x1.023fe469310ffp-29;  // orientcheck's error here, 1.87901e-09

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
