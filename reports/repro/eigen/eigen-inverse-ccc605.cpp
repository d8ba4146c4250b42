// eigen 3.4.0 (float): Eigen::Quaternion::inverse() — garbage.
// Reproduction of orientcheck conformance finding eigen-inverse-ccc605, found with eigen 3.4.0
// (orientcheck call inverse).
//
// Expected: q^-1 = conj(q) / |q|^2 for every nonzero q (the conjugate is the inverse of a unit q
// only); the constants below are that, computed in MPFR and rounded to T.
// orientcheck observed (w=-0x0p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0);
// relative error |q - q_ref| / |q_ref| = 1 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 eigen-inverse-ccc605.cpp -o eigen-inverse-ccc605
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
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {-0x1.b56104p+62f, -0x1.56db7ap+62f, -0x1.862d3ap+63f, -0x1.69a02ep+62f};

  // The call (as orientcheck's adapter properties/backends/eigen.hpp makes it).
  const Eigen::Quaternion<T> g = Eigen::Quaternion<T>(q[0], q[1], q[2], q[3]).inverse();  // Quaternion(w, x, y, z)
  const T r[4] = {g.w(), g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {-0x1.b56104p-66f, 0x1.56db7ap-66f, 0x1.862d3ap-65f, 0x1.69a02ep-66f};

  std::printf("Eigen::Quaternion::inverse(): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):      (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: |r - expected| / |expected|, the relative error of the 4-vector (orientcheck's measure).
  R diff[4];
  for (int i = 0; i < 4; ++i) diff[i] = R(r[i]) - R(want[i]);
  const double error = double(norm(diff, 4) / norm(want, 4));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (relative error |q - q_ref| / |q_ref|)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
