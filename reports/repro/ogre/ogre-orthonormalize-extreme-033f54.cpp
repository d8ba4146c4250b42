// ogre 1.12.10 (float): Ogre::Matrix3::orthonormalised() — wrong rotation.
// Reproduction of orientcheck conformance finding ogre-orthonormalize-extreme-033f54, found with ogre 1.12.10
// (orientcheck call orthonormalize).
//
// Expected: Gram-Schmidt on the columns (OgreMatrix3.h:188-214): q0 = c0/|c0|, q1 = c1 - (q0.c1) q0
// normalized, q2 likewise; orient::orthonormalized in MPFR.
// orientcheck observed [(0x1.ffec28p-1, -0x1.f9b1cep-8, 0x1.005fbap-6), (0x1.fdee3ap-8, 0x1.fffaf2p-1, -0x1.6c2c06p-7), (-0x1.fdee3ap-7, 0x1.13daaep-8, 0x1.ffe7dcp-1)];
// max entry error = 0.00702516 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-orthonormalize-extreme-033f54.cpp -o ogre-orthonormalize-extreme-033f54 /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <OgreMatrix3.h>
#include <OgreQuaternion.h>
#include <OgreVector.h>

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

int main() {
  // The input, exactly as in orientcheck's report.
  const T m[3][3] = {{0x1.01p+0f, 0x1.8p-7f, 0x1p-146f}, {0x1p-7f, 0x1p+0f, -0x1p-7f}, {-0x1p-6f, 0x1p-8f, 0x1.03p+0f}};  // m[row][column], column vectors

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  Ogre::Matrix3 om;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) om[i][j] = m[i][j];  // row-major, column vectors
  const Ogre::Matrix3 on = om.orthonormalised();
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = on[i][j];

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{0x1.ffec28p-1f, -0x1.f9b1d4p-8f, 0x1.fefbecp-7f}, {0x1.fdee3ap-8f, 0x1.fffafp-1f, -0x1.0bf164p-8f}, {-0x1.fdee3ap-7f, 0x1.13daaep-8f, 0x1.ffeef8p-1f}};

  std::printf("Ogre::Matrix3::orthonormalised(): [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]);
  std::printf("expected (orient, MPFR):          [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", want[0][0], want[0][1], want[0][2], want[1][0], want[1][1], want[1][2], want[2][0], want[2][1], want[2][2]);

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
  const double recorded = 0x1.cc66a8b097fb7p-8;  // orientcheck's error here, 0.00702516

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
