// osg 3.6.5 (double): osg::Matrixd::orthoNormalize(Matrixd) — lost precision.
// Reproduction of orientcheck conformance finding osg-orthonormalize-extreme-e4614e, found with osg 3.6.5
// (orientcheck call orthonormalize).
//
// Expected: the orthonormalization of the rotation-and-scale matrix (Gram-Schmidt on the columns,
// orient::orthonormalized): a rotation matrix close to m (osg/Matrixd:251 "ortho-normalize the 3x3 rotation").
// orientcheck observed [(0x1.ffffffff7fff7p-1, -0x1.00007fffffffcp-17, 0x1.00007fffffffcp-17), (-0x1.fffdfffe000ap-16, 0x1.fffffffc0008p-1, 0x0.00000001d3cc3p-1022), (-0x1.7ffe7fffa0042p-16, 0x1.fffdffff80058p-18, 0x1.fffffffd8005p-1)];
// max entry error = 3.81474e-05 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG osg-orthonormalize-extreme-e4614e.cpp -o osg-orthonormalize-extreme-e4614e /usr/lib/x86_64-linux-gnu/libosg.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <osg/Matrixd>
#include <osg/Quat>
#include <osg/Vec3d>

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
  const T m[3][3] = {{0x1.8029e23b5f0b6p+19, -0x1.802aa250b033cp+2, 0x1.802aa250b033cp+2}, {-0x1.802aa250b033cp+4, 0x1.802c227b52847p+19, 0x0.0015f017433e7p-1022}, {-0x1.201ff9bc8426dp+4, 0x1.802aa250b033cp+2, 0x1.802c227b52847p+19}};  // m[row][column], column vectors

  // The call (as orientcheck's adapter properties/backends/osg.hpp makes it).
  osg::Matrixd om;  // identity; OSG multiplies row vectors, so m[i][j] is om(j, i)
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) om(j, i) = m[i][j];
  osg::Matrixd on;
  on.orthoNormalize(om);
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = on(j, i);

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{0x1.fffffff9bff9cp-1, 0x1.0000dffb1ffaep-15, 0x1.7fffc00080004p-16}, {-0x1.00007ffd1ffb7p-15, 0x1.fffffffbbffd4p-1, -0x1.fffb0002fffep-18}, {-0x1.8000bffbaff93p-16, 0x1.ffeefff8c026ep-18, 0x1.fffffffd8002p-1}};

  std::printf("osg::Matrixd::orthoNormalize(Matrixd): [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]);
  std::printf("expected (orient, MPFR):               [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", want[0][0], want[0][1], want[0][2], want[1][0], want[1][1], want[1][2], want[2][0], want[2][1], want[2][2]);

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
  const double recorded = 0x1.4000fffb1ffadp-15;  // orientcheck's error here, 3.81474e-05

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
