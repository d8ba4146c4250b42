// kdl 1.5.1 (double): KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle()) — wrong rotation.
// Reproduction of orientcheck conformance finding kdl-interpolate-matrices-c9fbd3, found with kdl 1.5.1
// (orientcheck call interpolate_matrices).
//
// Expected: the rotation a fraction t of the way from A to B about the single axis of A^T B
// (orient::interpolate_matrices of the nearest rotations, in MPFR).
// orientcheck observed [(-0x1.3d75410e4fe89p-2, 0x1.bfdc05b7f0b7dp-3, -0x1.d9b8f32ce53aep-1), (0x1.fb773b122bd71p-2, 0x1.bc41cca840803p-1, 0x1.3fba7e2e2403bp-5), (0x1.9f69f712a2022p-1, -0x1.c92312f341c98p-2, -0x1.826da570643b2p-2)];
// max entry error = 0.934242 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-interpolate-matrices-c9fbd3.cpp -o kdl-interpolate-matrices-c9fbd3 /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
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
  const T a[3][3] = {{-0x1.b15b34686dd31p-1, -0x1.dd2d125b364d1p-22, -0x1.10aa4e8d2e99ap-1}, {-0x1.d5f43aa1d8c3ap-20, 0x1.fffffffff8752p-1, 0x1.057449f068c4ep-19}, {0x1.10aa4e8d28adfp-1, 0x1.5a6e7421b7393p-19, -0x1.b15b346869273p-1}};  // m[row][column], column vectors
  const T b[3][3] = {{0x1.684ea2f74d4c6p-1, -0x1.6a99d8718dd8ep-1, -0x1.d0a13f570aba1p-5}, {0x1.dc2ede0e5006ep-3, 0x1.3baa4137ee30dp-3, 0x1.ebacce4c5a123p-1}, {-0x1.57bb1404cf271p-1, -0x1.60c186a3d0668p-1, 0x1.17b034c9badd8p-2}};
  const T t = 0x1.091220a79c223p-2;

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
  const T want[3][3] = {{-0x1.cbb11f0976e5dp-1, -0x1.c2cde941bdaeep-2, 0x1.26efe04b7a662p-7}, {-0x1.b0fbc6f695451p-2, 0x1.bc4189407048bp-1, 0x1.0babbfd7cc9d5p-2}, {-0x1.f7586c46bb843p-4, 0x1.d8dac7b79a0edp-3, -0x1.ee2d4b1d6966ap-1}};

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
  const double recorded = 0x1.de55049b7972ap-1;  // orientcheck's error here, 0.934242

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
