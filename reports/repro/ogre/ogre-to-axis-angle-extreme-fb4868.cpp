// ogre 1.12.10 (float): Ogre::Quaternion::ToAngleAxis(Radian&, Vector3&) — lost precision.
// Reproduction of orientcheck conformance finding ogre-to-axis-angle-extreme-fb4868, found with ogre 1.12.10
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (0x1p+0, 0x0p+0, 0x0p+0), angle 0x0p+0;
// relative angle error = 1 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-to-axis-angle-extreme-fb4868.cpp -o ogre-to-axis-angle-extreme-fb4868 /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x1p+0f, -0x1.cp-146f, 0x1p-148f, -0x1.7cp-143f};

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  Ogre::Radian ra;
  Ogre::Vector3 ga;
  Ogre::Quaternion(q[0], q[1], q[2], q[3]).ToAngleAxis(ra, ga);  // Quaternion(w, x, y, z)
  const T axis[3] = {ga.x, ga.y, ga.z};
  const T angle = ra.valueRadians();

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {-0x1.2a855cp-3f, 0x1.552ab2p-6f, -0x1.fa6b62p-1f};
  const T want_angle = 0x1.8p-142f;

  std::printf("Ogre::Quaternion::ToAngleAxis(Radian&, Vector3&): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):                          axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

  const bool finite = all_finite(axis, 3) && std::isfinite(angle);
  // The error: |angle - expected angle| / expected angle.
  const double error = double(std::fabs(R(angle) - R(want_angle)) / R(want_angle));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (relative angle error)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
