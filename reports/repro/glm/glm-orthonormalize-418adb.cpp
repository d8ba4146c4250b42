// glm 0.9.9.8 (float): glm::orthonormalize(mat3) — wrong rotation.
// Reproduction of orientcheck conformance finding glm-orthonormalize-418adb, found with glm 0.9.9.8
// (orientcheck call orthonormalize).
//
// Expected: Gram-Schmidt on m's columns (orient::orthonormalized): a rotation matrix close to m.
// orientcheck observed [(0x1.a24194p-2, 0x1.fdb362p-2, -0x1.ae344cp-1), (-0x1.1fe418p-2, -0x1.752046p-1, -0x1.f3322ep-2), (-0x1.bc9f56p-1, 0x1.e18c6cp-2, -0x1.e61cc2p-3)];
// max entry error = 0.136835 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG glm-orthonormalize-418adb.cpp -o glm-orthonormalize-418adb
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#define GLM_ENABLE_EXPERIMENTAL  // for the gtx headers
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/orthonormalize.hpp>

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
  const T m[3][3] = {{0x1.4c5c3ep-3f, -0x1.7247e8p-3f, -0x1.5048a8p-2f}, {-0x1.c9891ep-4f, 0x1.fc94a8p-4f, 0x1.cc6c34p-3f}, {-0x1.614fd4p-2f, 0x1.8ac4a4p-2f, 0x1.654f1ep-1f}};  // m[row][column], column vectors

  // The call (as orientcheck's adapter properties/backends/glm.hpp makes it).
  glm::mat<3, 3, T> gm(T(1));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) gm[j][i] = m[i][j];  // glm is column-major: gm[column][row]
  const glm::mat<3, 3, T> g = glm::orthonormalize(gm);
  T r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = g[j][i];

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3][3] = {{0x1.a24196p-2f, 0x1.fdc694p-2f, -0x1.87b75cp-1f}, {-0x1.1fe41ap-2f, -0x1.752704p-1f, -0x1.3fa856p-1f}, {-0x1.bc9f5ap-1f, 0x1.e1632ep-2f, -0x1.430564p-3f}};

  std::printf("glm::orthonormalize(mat3): [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]);
  std::printf("expected (orient, MPFR):   [(%a, %a, %a), (%a, %a, %a), (%a, %a, %a)]\n", want[0][0], want[0][1], want[0][2], want[1][0], want[1][1], want[1][2], want[2][0], want[2][1], want[2][2]);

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
  const double recorded = 0x1.183cfe604d131p-3;  // orientcheck's error here, 0.136835

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
