// tf2 0.7.6 (double): tf2::Quaternion::getAxis(), tf2::Quaternion::getAngle() — garbage.
// Reproduction of orientcheck conformance finding tf2-to-axis-angle-fb110c, found with tf2 0.7.6
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (-0x1.f44033f571bcfp-206, -0x0p+0, 0x1.c50cbefd081acp-206), angle 0x1.921e32122e3e2p+2;
// | |axis| - 1 | = 1 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG tf2-to-axis-angle-fb110c.cpp -o tf2-to-axis-angle-fb110c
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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {-0x1.fffffff6d97e3p-1, -0x1.7a4f75a51280dp-220, -0x0p+0, 0x1.569d72cf565e7p-220};

  // The call (as orientcheck's adapter properties/backends/tf2.hpp makes it).
  const tf2::Quaternion g = tf2::Quaternion(q[1], q[2], q[3], q[0]);  // Quaternion(x, y, z, w)
  const tf2::Vector3 ga = g.getAxis();
  const T axis[3] = {ga.x(), ga.y(), ga.z()};
  const T angle = g.getAngle();

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {0x1.7b7fde149a472p-1, 0x0p+0, -0x1.57b122553c50cp-1};
  const T want_angle = 0x1.fe654f3dc1145p-219;

  std::printf("tf2::Quaternion::getAxis(), tf2::Quaternion::getAngle(): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):                                 axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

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
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
