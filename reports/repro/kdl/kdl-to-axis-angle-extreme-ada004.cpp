// kdl 1.5.1 (double): KDL::Rotation::Quaternion, KDL::Rotation::GetRotAngle(axis) — lost precision.
// Reproduction of orientcheck conformance finding kdl-to-axis-angle-extreme-ada004, found with kdl 1.5.1
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (0x0p+0, 0x0p+0, 0x1p+0), angle 0x0p+0;
// relative angle error = 1 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-to-axis-angle-extreme-ada004.cpp -o kdl-to-axis-angle-extreme-ada004 /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <kdl/frames.hpp>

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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x1p+0, 0x0p+0, 0x0.000004dc0aa4ep-1022, 0x1.6c3d1977f84e3p-659};

  // The call (as orientcheck's adapter properties/backends/kdl.hpp makes it).
  KDL::Vector ga;
  const T angle = KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]).GetRotAngle(ga);  // Quaternion(x, y, z, w)
  const T axis[3] = {ga.x(), ga.y(), ga.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {0x0p+0, 0x1.b52db360ff5bdp-386, 0x1p+0};
  const T want_angle = 0x1.6c3d1977f84e3p-658;

  std::printf("KDL::Rotation::Quaternion, KDL::Rotation::GetRotAngle(axis): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):                                     axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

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
