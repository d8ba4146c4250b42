// eigen 3.4.0 (float): Eigen::Quaternion::FromTwoVectors(a, b) — garbage.
// Reproduction of orientcheck conformance finding eigen-rotation-between-58cd82, found with eigen 3.4.0
// (orientcheck call rotation_between).
//
// Expected: the minimal rotation taking the direction of a to the direction of b: r a r^-1 is
// parallel to b, and r turns by the angle between a and b.
// orientcheck observed (w=0x1.2b5524p-9, x=0x1.a20b1ap-1, y=-0x1.256d16p-1, z=0x1.3ca866p-3);
// | |q| - 1 | = 0.00946056 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 eigen-rotation-between-58cd82.cpp -o eigen-rotation-between-58cd82
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <Eigen/Geometry>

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
  // The input, exactly as in orientcheck's report.
  const T a[3] = {0x1.545942p-2f, 0x1.5003bep-1f, 0x1.5acffcp-1f};
  const T b[3] = {-0x1.9bc92p+1f, -0x1.953c06p+2f, -0x1.9ec294p+2f};

  // The call (as orientcheck's adapter properties/backends/eigen.hpp makes it).
  const Eigen::Quaternion<T> g = Eigen::Quaternion<T>::FromTwoVectors(Eigen::Matrix<T, 3, 1>(a[0], a[1], a[2]),
                                                                      Eigen::Matrix<T, 3, 1>(b[0], b[1], b[2]));
  const T r[4] = {g.w(), g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1.2e2a06p-9f, 0x1.9e1ffcp-1f, -0x1.22ad3cp-1f, 0x1.39b17ap-3f};

  std::printf("Eigen::Quaternion::FromTwoVectors(a, b): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):                 (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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
  const double recorded = 0x1.3600e813a7475p-7;  // orientcheck's error here, 0.00946056

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
