// eigen 3.4.0 (double): Eigen::AngleAxis(Quaternion) — garbage.
// Reproduction of orientcheck conformance finding eigen-to-axis-angle-extreme-b869d4, found with eigen 3.4.0
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (-0x1p+0, 0x0p+0, -0x1p+0), angle 0x0.0000000000002p-1022;
// | |axis| - 1 | = 0.414214 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 eigen-to-axis-angle-extreme-b869d4.cpp -o eigen-to-axis-angle-extreme-b869d4
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <Eigen/Geometry>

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
  const T q[4] = {0x1p+0, -0x0.0000000000001p-1022, 0x0p+0, -0x0.0000000000001p-1022};

  // The call (as orientcheck's adapter properties/backends/eigen.hpp makes it).
  const Eigen::AngleAxis<T> aa(Eigen::Quaternion<T>(q[0], q[1], q[2], q[3]));  // Quaternion(w, x, y, z)
  const T axis[3] = {aa.axis().x(), aa.axis().y(), aa.axis().z()};
  const T angle = aa.angle();

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {-0x1.6a09e667f3bcdp-1, 0x0p+0, -0x1.6a09e667f3bcdp-1};
  const T want_angle = 0x0.0000000000003p-1022;

  std::printf("Eigen::AngleAxis(Quaternion): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):      axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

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
  const double recorded = 0x1.a827999fcef32p-2;  // orientcheck's error here, 0.414214

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
