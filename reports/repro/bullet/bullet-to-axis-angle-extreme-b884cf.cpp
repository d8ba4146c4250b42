// bullet 3.24 (double): btQuaternion::getAxis(), btQuaternion::getAngle() — garbage.
// Reproduction of orientcheck conformance finding bullet-to-axis-angle-extreme-b884cf, found with bullet 3.24
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (-0x1.9fc5936f9eaa1p-1005, -0x1.71d964dd06b2fp-1006, 0x1.1a12b6d0755ebp-1004), angle 0x1.421510cd37e0ep-17;
// | |axis| - 1 | = 1 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/bullet bullet-to-axis-angle-extreme-b884cf.cpp -o bullet-to-axis-angle-extreme-b884cf /usr/lib/x86_64-linux-gnu/libLinearMath-float64.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#define BT_USE_DOUBLE_PRECISION  // btScalar = double (libLinearMath-float64)
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>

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
  const T q[4] = {0x1.ffffffffe6ac7p-1, -0x1.058c5cf890605p-1022, -0x0.745477fe56307p-1022, 0x1.62e2bffe7b3f7p-1022};

  // The call (as orientcheck's adapter properties/backends/bullet.hpp makes it).
  const btQuaternion g = btQuaternion(q[1], q[2], q[3], q[0]);  // btQuaternion(x, y, z, w)
  const btVector3 ga = g.getAxis();
  const T axis[3] = {ga.x(), ga.y(), ga.z()};
  const T angle = g.getAngle();

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {-0x1.25b47744f52a3p-1, -0x1.0543caee758b9p-2, 0x1.8e849a42028a5p-1};
  const T want_angle = 0x1.c7f16b44d2382p-1021;

  std::printf("btQuaternion::getAxis(), btQuaternion::getAngle(): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):                           axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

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
