// kdl 1.5.1 (double): KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle()) — lost precision.
// Reproduction of orientcheck conformance finding kdl-interpolate-matrices-extreme-ee7670, found with kdl 1.5.1
// (orientcheck call interpolate_matrices).
//
// Expected: the rotation a fraction t of the way from A to B about the single axis of A^T B
// (orient::interpolate_matrices of the nearest rotations, in MPFR).
// orientcheck observed [(0x1p+0, 0x0p+0, 0x0p+0), (0x0p+0, 0x1p+0, 0x0.0000000000002p-1022), (0x0p+0, -0x0.0000000000002p-1022, 0x1p+0)];
// max entry error = 1.42109e-14 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-interpolate-matrices-extreme-ee7670.cpp -o kdl-interpolate-matrices-extreme-ee7670 /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <kdl/frames.hpp>
#include <kdl/rotational_interpolation_sa.hpp>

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
  // The input, exactly as in orientcheck's report.
  const T a[3][3] = {{0x1p+0, -0x0p+0, 0x0p+0}, {0x0p+0, 0x1p+0, 0x0.0000000000002p-1022}, {-0x0p+0, -0x0.0000000000002p-1022, 0x1p+0}};  // m[row][column], column vectors
  const T b[3][3] = {{0x1p+0, 0x1.10a54790d4d25p-46, 0x0p+0}, {-0x1.10a54790d4d25p-46, 0x1p+0, -0x0p+0}, {-0x0p+0, 0x0p+0, 0x1p+0}};
  const T t = 0x1.e0bdc31af4d1p-1;

  // The call (as orientcheck's adapter properties/backends/kdl.hpp makes it).
  KDL::Rotation A, B;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = a[i][j], B(i, j) = b[i][j];
  KDL::RotationalInterpolation_SingleAxis sa;
  sa.SetStartEnd(A, B);
  const KDL::Rotation g = sa.Pos(t * sa.Angle());  // Pos takes the angle turned, not a fraction
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = g(i, j);

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{0x1p+0, 0x1.0000000000001p-46, 0x0p+0}, {-0x1.0000000000001p-46, 0x1p+0, 0x0p+0}, {0x0p+0, 0x0p+0, 0x1p+0}};

  std::printf("KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle()): [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]);
  std::printf("expected (orient, MPFR):                                                [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", want[0][0], want[0][1], want[0][2], want[1][0], want[1][1], want[1][2], want[2][0], want[2][1], want[2][2]);

  const bool finite = all_finite(&r[0][0], 9);
  // The error: the largest entry error max |r[i][j] - expected[i][j]|.
  R worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::fmax(worst, std::fabs(R(r[i][j]) - R(want[i][j])));
  const double error = double(worst);
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (max entry error)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.0000000000001p-46;  // orientcheck's error here, 1.42109e-14

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
