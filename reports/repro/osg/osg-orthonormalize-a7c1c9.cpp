// osg 3.6.5 (double): osg::Matrixd::orthoNormalize(Matrixd) — wrong rotation.
// Reproduction of orientcheck conformance finding osg-orthonormalize-a7c1c9, found with osg 3.6.5
// (orientcheck call orthonormalize).
//
// Expected: the orthonormalization of the rotation-and-scale matrix (Gram-Schmidt on the columns,
// orient::orthonormalized): a rotation matrix close to m (osg/Matrixd:251 "ortho-normalize the 3x3 rotation").
// orientcheck observed [(-0x1p-60, -0x1.0000000001p-20, -0x1p-60), (0x1.fffffffffep-21, -0x1p-60, -0x1p-60), (-0x1p-60, -0x1p-60, 0x1.fffffffffep-21)];
// max entry error = 0.999999 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG osg-orthonormalize-a7c1c9.cpp -o osg-orthonormalize-a7c1c9 /usr/lib/x86_64-linux-gnu/libosg.so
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
  const T m[3][3] = {{-0x1p-60, -0x1.0000000001p-20, -0x1p-60}, {0x1.fffffffffep-21, -0x1p-60, -0x1p-60}, {-0x1p-60, -0x1p-60, 0x1.fffffffffep-21}};  // m[row][column], column vectors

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
  const T want[3][3] = {{-0x1.0000000001p-40, -0x1p+0, -0x1p-40}, {0x1p+0, -0x1.0000000002p-40, 0x1p-40}, {-0x1.0000000001p-40, -0x1.fffffffffep-41, 0x1p+0}};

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
  const double recorded = 0x1.ffffep-1;  // orientcheck's error here, 0.999999

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
