// bullet 3.24 (double): polarDecompose(const btMatrix3x3&, btMatrix3x3& u, btMatrix3x3& h) — lost precision.
// Reproduction of orientcheck conformance finding bullet-nearest-rotation-extreme-5a864e, found with bullet 3.24
// (orientcheck call nearest_rotation).
//
// Expected: the rotation nearest to m in the Frobenius norm (the polar factor U of m = U H).
// orientcheck observed [(0x1.ffffeffbfd759p-1, 0x1.ff803d61843b5p-21, 0x1.00200cfd0012cp-10), (-0x1.ffa0366434d3cp-21, 0x1.0000000001253p+0, 0x1.fe6029fdc51fep-23), (-0x1.00200cfaa1666p-10, -0x1.00302ae18ad1ap-22, 0x1.ffffeffbffd82p-1)];
// max entry error = 1.52394e-12 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/bullet bullet-nearest-rotation-extreme-5a864e.cpp -o bullet-nearest-rotation-extreme-5a864e /usr/lib/x86_64-linux-gnu/libLinearMath-float64.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#define BT_USE_DOUBLE_PRECISION  // btScalar = double (libLinearMath-float64)
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btPolarDecomposition.h>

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
  const T m[3][3] = {{0x1.004p+0, -0x1p-11, 0x0.0000000001e4p-1022}, {-0x1p-11, 0x1.006p+0, -0x1p-9}, {-0x1p-9, -0x1p-9, 0x1.ffp-1}};  // m[row][column], column vectors

  // The call (as orientcheck's adapter properties/backends/bullet.hpp makes it).
  const btMatrix3x3 bm(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);  // row major
  btMatrix3x3 u, h;
  polarDecompose(bm, u, h);  // bm = u h, u the nearest orthogonal matrix
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = u.getRow(i)[j];

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{0x1.ffffeffbfce0ap-1, 0x1.ff803ce1d9d9ap-21, 0x1.00200cfc4fd17p-10}, {-0x1.ffa036e6b75c9p-21, 0x1.fffffffffef08p-1, 0x1.fe6057b93b734p-23}, {-0x1.00200cfb50592p-10, -0x1.003014038d18p-22, 0x1.ffffeffbfdd04p-1}};

  std::printf("polarDecompose(const btMatrix3x3&, btMatrix3x3& u, btMatrix3x3& h): [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]);
  std::printf("expected (orient, MPFR):                                            [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", want[0][0], want[0][1], want[0][2], want[1][0], want[1][1], want[1][2], want[2][0], want[2][1], want[2][2]);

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
  const double recorded = 0x1.acf327f1c78d9p-40;  // orientcheck's error here, 1.52394e-12

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
