// osg 3.6.5 (double): osg::Quat::getRotate(angle, Vec3d) — garbage.
// Reproduction of orientcheck conformance finding osg-to-axis-angle-7bccd3, found with osg 3.6.5
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (0x0p+0, 0x0p+0, -0x1.6a09e667f3bcdp-1), angle 0x1.fffffffp-537;
// | |axis| - 1 | = 0.292893 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG osg-to-axis-angle-7bccd3.cpp -o osg-to-axis-angle-7bccd3 /usr/lib/x86_64-linux-gnu/libosg.so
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
  const T q[4] = {0x1.00000008p+0, 0x0p+0, 0x0p+0, -0x1.6a09e667f3bcdp-538};

  // The call (as orientcheck's adapter properties/backends/osg.hpp makes it).
  T angle = 0;
  osg::Vec3d ga;
  osg::Quat(q[1], q[2], q[3], q[0]).getRotate(angle, ga);  // Quat(x, y, z, w)
  const T axis[3] = {ga.x(), ga.y(), ga.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {0x0p+0, 0x0p+0, -0x1p+0};
  const T want_angle = 0x1.6a09e65ca36dap-537;

  std::printf("osg::Quat::getRotate(angle, Vec3d): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):            axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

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
  const double recorded = 0x1.2bec333018866p-2;  // orientcheck's error here, 0.292893

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
