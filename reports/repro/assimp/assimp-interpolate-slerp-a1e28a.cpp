// assimp 5.2.4 (double): aiQuaterniont::Interpolate(out, start, end, factor) — lost precision.
// Reproduction of orientcheck conformance finding assimp-interpolate-slerp-a1e28a, found with assimp 5.2.4
// (orientcheck call interpolate[slerp]).
//
// Expected: slerp along the short arc ("a spherical interpolation", quaternion.inl:222): the unit
// quaternion a fraction t of the way from p to +-q at constant angular velocity.
// orientcheck observed (w=-0x1.fff661bccbcfcp-1, x=-0x1.c76b508cde587p-16, y=-0x1.2374b06a05dbbp-8, z=-0x1.31cf934696f08p-7);
// rotation angle (rad) = 8.45797e-08 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG assimp-interpolate-slerp-a1e28a.cpp -o assimp-interpolate-slerp-a1e28a /usr/lib/x86_64-linux-gnu/libassimp.so.5.2.4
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

// The angle between the rotations a and b stand for (orient::angle_between of a/|a| and b/|b|):
// 4 atan2(|a - b'|, |a + b'|) with b' = b or -b, whichever is nearer to a.
template <class X, class Y>
R angle_between(const X* a, const Y* b) {
  const R na = norm(a, 4), nb = norm(b, 4);
  R dot = 0, d[4], s[4];
  for (int i = 0; i < 4; ++i) dot += R(a[i]) * R(b[i]);
  for (int i = 0; i < 4; ++i) {
    const R bi = (dot < 0 ? -R(b[i]) : R(b[i])) / nb;
    d[i] = R(a[i]) / na - bi;
    s[i] = R(a[i]) / na + bi;
  }
  return 4 * std::atan2(norm(d, 4), norm(s, 4));
}

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T p[4] = {-0x1.fff2bbc561291p-1, 0x1.6b0eb4126beefp-52, -0x1.94c3c40b69033p-8, -0x1.a3fca8b2aeacp-7};
  const T q[4] = {-0x1.ffffff42e787ap-1, -0x1.9ded04e187f3cp-14, 0x1.cb4b4ea765a66p-14, -0x1.392634135a521p-13};
  const T t = 0x1.19a98d754471bp-2;

  // The call (as orientcheck's adapter properties/backends/assimp.hpp makes it).
  aiQuaterniont<T> g;
  aiQuaterniont<T>::Interpolate(g, aiQuaterniont<T>(p[0], p[1], p[2], p[3]), aiQuaterniont<T>(q[0], q[1], q[2], q[3]), t);  // aiQuaterniont(w, x, y, z)
  const T r[4] = {g.w, g.x, g.y, g.z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {-0x1.fff8fece71025p-1, -0x1.c76ee8319af5ep-16, -0x1.2375dc92abfa6p-8, -0x1.31d0d19397999p-7};

  std::printf("aiQuaterniont::Interpolate(out, start, end, factor): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):                             (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: the angle between the rotation r stands for and the expected one (rad); a zero r is 1.
  const double error = norm(r, 4) == 0 ? 1.0 : double(angle_between(r, want));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (rotation angle (rad))\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.6b4455b259913p-24;  // orientcheck's error here, 8.45797e-08

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
