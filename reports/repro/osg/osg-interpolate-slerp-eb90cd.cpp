// osg 3.6.5 (double): osg::Quat::slerp(t, from, to) — lost precision.
// Reproduction of orientcheck conformance finding osg-interpolate-slerp-eb90cd, found with osg 3.6.5
// (orientcheck call interpolate[slerp]).
//
// Expected: slerp along the short arc (OSG flips `to` when from.to < 0): the unit quaternion a
// fraction t of the way from p to +-q at constant angular velocity.
// orientcheck observed (w=0x1.4704b9b32513cp-6, x=-0x1.ffe5e373c6ca8p-1, y=0x1.d2404164d5848p-24, z=-0x1.41cad13851a73p-18);
// | |q| - 1 | = 1.92273e-09 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG osg-interpolate-slerp-eb90cd.cpp -o osg-interpolate-slerp-eb90cd /usr/lib/x86_64-linux-gnu/libosg.so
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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T p[4] = {0x1.48096c21d09aap-6, -0x1.ffe5b9d113d79p-1, -0x1.8681a00e0bbf6p-48, 0x1.ef7a61244865dp-49};
  const T q[4] = {-0x1.4602ddf6ef96dp-6, 0x1.ffe60ca26a71cp-1, -0x1.cfb66ad357545p-23, 0x1.400a51156e816p-17};
  const T t = 0x1.0166c1594dc57p-1;

  // The call (as orientcheck's adapter properties/backends/osg.hpp makes it).
  osg::Quat g;
  g.slerp(t, osg::Quat(p[1], p[2], p[3], p[0]), osg::Quat(q[1], q[2], q[3], q[0]));  // Quat(x, y, z, w)
  const T r[4] = {g.w(), g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1.4704b9bdb1a4ep-6, -0x1.ffe5e3844a12bp-1, 0x1.d2404173d1de6p-24, -0x1.41cad142a962cp-18};

  std::printf("osg::Quat::slerp(t, from, to): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):       (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: | |r| - 1 | (the result must be a unit quaternion).
  const double error = double(std::fabs(norm(r, 4) - 1));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (| |q| - 1 |)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.0841fd493dca3p-29;  // orientcheck's error here, 1.92273e-09

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
