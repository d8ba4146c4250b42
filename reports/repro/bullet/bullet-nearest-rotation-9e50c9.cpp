// bullet 3.24 (double): polarDecompose(const btMatrix3x3&, btMatrix3x3& u, btMatrix3x3& h) — lost precision.
// Reproduction of orientcheck conformance finding bullet-nearest-rotation-9e50c9, found with bullet 3.24
// (orientcheck call nearest_rotation).
//
// Expected: the rotation nearest to m in the Frobenius norm (the polar factor U of m = U H).
// orientcheck observed [(-0x1.24d947fcddd66p-2, 0x1.3f175479a5666p-4, 0x1.e8fde6756449ap-1), (-0x1.e86405719f682p-1, 0x1.25927efbcd8cap-4, -0x1.2a79b07c0ca0ep-2), (-0x1.75636bf09755dp-4, -0x1.fd1f8ade3e54cp-1, 0x1.b8d7019a809f5p-5)];
// max entry error = 1.02508e-08 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/bullet bullet-nearest-rotation-9e50c9.cpp -o bullet-nearest-rotation-9e50c9 /usr/lib/x86_64-linux-gnu/libLinearMath-float64.so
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
  const T m[3][3] = {{-0x1.24ec9cfeff45fp-2, 0x1.3f1592639a1cdp-4, 0x1.e9052ee422b7fp-1}, {-0x1.e865007afe8cbp-1, 0x1.25999d513dedap-4, -0x1.2a6b9789558acp-2}, {-0x1.755d53e92fb88p-4, -0x1.fd16d2cc0d4e2p-1, 0x1.b8e843e17365ep-5}};  // m[row][column], column vectors

  // The call (as orientcheck's adapter properties/backends/bullet.hpp makes it).
  const btMatrix3x3 bm(m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2]);  // row major
  btMatrix3x3 u, h;
  polarDecompose(bm, u, h);  // bm = u h, u the nearest orthogonal matrix
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = u.getRow(i)[j];

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{-0x1.24d9481dcc874p-2, 0x1.3f17543eb6e54p-4, 0x1.e8fde66352508p-1}, {-0x1.e864054d83929p-1, 0x1.25927f1d571dap-4, -0x1.2a79b03c4acep-2}, {-0x1.75636b9649f31p-4, -0x1.fd1f8a86307acp-1, 0x1.b8d701e13c3d1p-5}};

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
  const double recorded = 0x1.6037680294ea5p-27;  // orientcheck's error here, 1.02508e-08

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
