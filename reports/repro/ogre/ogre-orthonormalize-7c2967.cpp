// ogre 1.12.10 (float): Ogre::Matrix3::orthonormalised() — wrong rotation.
// Reproduction of orientcheck conformance finding ogre-orthonormalize-7c2967, found with ogre 1.12.10
// (orientcheck call orthonormalize).
//
// Expected: Gram-Schmidt on the columns (OgreMatrix3.h:188-214): q0 = c0/|c0|, q1 = c1 - (q0.c1) q0
// normalized, q2 likewise; orient::orthonormalized in MPFR.
// orientcheck observed [(0x1.f09e8ap-1, -0x1.1ef9cp-5, 0x1.ed18bep-3), (0x1.fbb13ap-14, 0x1.fab2f6p-1, -0x1.25a2cp-3), (-0x1.f235a4p-3, -0x1.1d0d1ap-3, 0x1.eb7c74p-1)];
// max entry error = 0.286903 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-orthonormalize-7c2967.cpp -o ogre-orthonormalize-7c2967 /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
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
  const T m[3][3] = {{0x1.d3a52ap-1f, -0x1.31fa42p-3f, 0x1.c4a604p-4f}, {0x1.de1278p-14f, 0x1.d93842p-1f, -0x1.6d7f9ap-9f}, {-0x1.d52484p-3f, -0x1.9c92b2p-4f, 0x1.decb7cp-1f}};  // m[row][column], column vectors

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  Ogre::Matrix3 om;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) om[i][j] = m[i][j];  // row-major, column vectors
  const Ogre::Matrix3 on = om.orthonormalised();
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = on[i][j];

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{0x1.f09e88p-1f, -0x1.1ef9c2p-5f, 0x1.ed045p-3f}, {0x1.fbb138p-14f, 0x1.fab2f4p-1f, 0x1.25f0e2p-3f}, {-0x1.f235a2p-3f, -0x1.1d0d18p-3f, 0x1.eb7adp-1f}};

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
  const double recorded = 0x1.25c9d0df0b6cep-2;  // orientcheck's error here, 0.286903

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
