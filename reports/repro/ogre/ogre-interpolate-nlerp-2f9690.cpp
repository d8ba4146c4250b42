// ogre 1.12.10 (float): Ogre::Quaternion::nlerp(t, p, q) — NaN/Inf.
// Reproduction of orientcheck conformance finding ogre-interpolate-nlerp-2f9690, found with ogre 1.12.10
// (orientcheck call interpolate[nlerp]).
//
// Expected: normalize((1 - t) p + t q') with q' = q (shortestPath = false: no flip) (OgreQuaternion.h:320-333), exactly.
// orientcheck observed (w=-nan, x=-inf, y=-inf, z=inf);
// rotation angle (rad) = NaN (NaN/Inf).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-interpolate-nlerp-2f9690.cpp -o ogre-interpolate-nlerp-2f9690 /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <OgreMatrix3.h>
#include <OgreQuaternion.h>
#include <OgreVector.h>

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
  const T p[4] = {0x1p+0f, 0x1.0a47c8p-115f, 0x1.1ba60cp-116f, -0x1.29ec66p-116f};
  const T q[4] = {-0x1p+0f, -0x1.0a4a52p-115f, -0x1.1ba6bcp-116f, 0x1.29f27ep-116f};
  const T t = 0x1p-1f;

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  const Ogre::Quaternion P(p[0], p[1], p[2], p[3]), Q(q[0], q[1], q[2], q[3]);  // Quaternion(w, x, y, z)
  const Ogre::Quaternion g = Ogre::Quaternion::nlerp(t, P, Q);
  const T r[4] = {g.w, g.x, g.y, g.z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x0p+0f, -0x1.468cdap-1f, -0x1.61add2p-4f, 0x1.87dc38p-1f};

  std::printf("Ogre::Quaternion::nlerp(t, p, q): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):          (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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

  // Reproduced: a NaN or Inf where orient's exact answer is finite.
  const bool reproduced = !finite;
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
