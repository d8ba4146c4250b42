// ogre 1.12.10 (float): Ogre::Quaternion::ToAngleAxis(Radian&, Vector3&) — garbage.
// Reproduction of orientcheck conformance finding ogre-to-axis-angle-9e25cb, found with ogre 1.12.10
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (0x0p+0, 0x0p+0, -0x1.6a09eep-1), angle 0x1p-10;
// | |axis| - 1 | = 0.292893 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-to-axis-angle-9e25cb.cpp -o ogre-to-axis-angle-9e25cb /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x1.fffffcp-1f, 0x0p+0f, 0x0p+0f, -0x1.000006p-75f};

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  Ogre::Radian ra;
  Ogre::Vector3 ga;
  Ogre::Quaternion(q[0], q[1], q[2], q[3]).ToAngleAxis(ra, ga);  // Quaternion(w, x, y, z)
  const T axis[3] = {ga.x, ga.y, ga.z};
  const T angle = ra.valueRadians();

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {0x0p+0f, 0x0p+0f, -0x1p+0f};
  const T want_angle = 0x1.000008p-74f;

  std::printf("Ogre::Quaternion::ToAngleAxis(Radian&, Vector3&): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):                          axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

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
  const double recorded = 0x1.2bec24p-2;  // orientcheck's error here, 0.292893

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
