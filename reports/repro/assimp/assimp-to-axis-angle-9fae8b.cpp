// assimp 5.2.4 (double): aiMatrix4x4t::Decompose(scaling, axis, angle, position) — garbage.
// Reproduction of orientcheck conformance finding assimp-to-axis-angle-9fae8b, found with assimp 5.2.4
// (orientcheck call to_axis_angle).
//
// Expected: the rotation q stands for, as a UNIT axis and an angle in [0, pi]:
// q / |q| = +-(cos(angle/2), sin(angle/2) axis).
// orientcheck observed axis (0x1.1bd59732781f1p-654, 0x1.e1019eb8e7783p-656, 0x1.5d648dd8cd32p-655), angle 0x0p+0;
// | |axis| - 1 | = 1 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG assimp-to-axis-angle-9fae8b.cpp -o assimp-to-axis-angle-9fae8b /usr/lib/x86_64-linux-gnu/libassimp.so.5.2.4
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <assimp/defs.h>
#include <assimp/vector3.h>
#include <assimp/matrix3x3.h>
#include <assimp/matrix4x4.h>
#include <assimp/quaternion.h>
#include <assimp/vector3.inl>
#include <assimp/matrix3x3.inl>
#include <assimp/matrix4x4.inl>
#include <assimp/quaternion.inl>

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

// |v| in long double (no overflow or underflow for float or double components).
template <class X>
R norm(const X* v, int n) {
  R s = 0;
  for (int i = 0; i < n; ++i) s += R(v[i]) * R(v[i]);
  return std::sqrt(s);
}

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x1p+0, 0x1.1bd59732781f1p-654, 0x1.e1019eb8e7783p-656, 0x1.5d648dd8cd32p-655};

  // The call (as orientcheck's adapter properties/backends/assimp.hpp makes it).
  const aiMatrix4x4t<T> trafo(aiVector3t<T>(T(1), T(1), T(1)), aiQuaterniont<T>(q[0], q[1], q[2], q[3]), aiVector3t<T>(T(0), T(0), T(0)));  // aiQuaterniont(w, x, y, z)
  aiVector3t<T> scaling, ga, position;
  T angle = 0;
  trafo.Decompose(scaling, ga, angle, position);
  const T axis[3] = {ga.x, ga.y, ga.z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want_axis[3] = {0x1.9a262a9e633acp-1, 0x1.5b88c47c08179p-2, 0x1.f8e20ca9a5741p-2};
  const T want_angle = 0x1.625164baf3c1cp-653;

  std::printf("aiMatrix4x4t::Decompose(scaling, axis, angle, position): axis (%a, %a, %a), angle %a\n", axis[0], axis[1], axis[2], angle);
  std::printf("expected (orient, MPFR):                                 axis (%a, %a, %a), angle %a\n", want_axis[0], want_axis[1], want_axis[2], want_angle);

  const bool finite = all_finite(axis, 3) && std::isfinite(angle);
  // The error: | |axis| - 1 | (the axis must be a unit vector).
  const double error = double(std::fabs(norm(axis, 3) - 1));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (| |axis| - 1 |)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
