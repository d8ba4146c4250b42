// assimp 5.2.4 (float): aiMatrix3x3t::FromToMatrix + aiQuaterniont(const aiMatrix3x3t&) — garbage.
// Reproduction of orientcheck conformance finding assimp-rotation-between-e5b1a2, found with assimp 5.2.4
// (orientcheck call rotation_between).
//
// Expected: the minimal rotation taking the direction of a to the direction of b: r a r^-1 is
// parallel to b, and r turns by the angle between a and b.
// orientcheck observed (w=-0x1.56797ap-9, x=-0x1.214bbap-1, y=0x1.1bfce4p-1, z=0x1.33705ep-1);
// angle between rotated a and b (rad) = 0.0121636 (garbage).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG assimp-rotation-between-e5b1a2.cpp -o assimp-rotation-between-e5b1a2 /usr/lib/x86_64-linux-gnu/libassimp.so.5.2.4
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

using T = float;  // the precision of the finding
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

// The Hamilton product a b of quaternions (w, x, y, z).
void multiply(const R* a, const R* b, R* out) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

// r (0, v) r^-1 for any nonzero r: the rotation r stands for, applied to v.
template <class X, class Y>
void rotate(const X* r, const Y* v, R* out) {
  const R n2 = norm(r, 4) * norm(r, 4);
  const R q[4] = {R(r[0]), R(r[1]), R(r[2]), R(r[3])}, c[4] = {R(r[0]), -R(r[1]), -R(r[2]), -R(r[3])};
  const R p[4] = {0, R(v[0]), R(v[1]), R(v[2])};
  R t[4], u[4];
  multiply(q, p, t);
  multiply(t, c, u);
  for (int i = 0; i < 3; ++i) out[i] = u[i + 1] / n2;
}

// The angle between vectors u and v: atan2(|u x v|, u . v), accurate near 0 and pi.
template <class X, class Y>
R vector_angle(const X* u, const Y* v) {
  const R c[3] = {R(u[1]) * R(v[2]) - R(u[2]) * R(v[1]), R(u[2]) * R(v[0]) - R(u[0]) * R(v[2]),
                  R(u[0]) * R(v[1]) - R(u[1]) * R(v[0])};
  return std::atan2(norm(c, 3), R(u[0]) * R(v[0]) + R(u[1]) * R(v[1]) + R(u[2]) * R(v[2]));
}

int main() {
  // The input, exactly as in orientcheck's report.
  const T a_in[3] = {-0x1.ad9c5cp-8f, 0x1.d2318cp-8f, -0x1.a6c35cp-7f};
  const T b_in[3] = {0x1.a41872p-11f, -0x1.bff6bep-11f, 0x1.99b3dp-10f};
  // aiMatrix3x3t::FromToMatrix + aiQuaterniont(const aiMatrix3x3t&) requires unit vectors: what orientcheck passed is a_in and b_in
  // normalized (by orient::normalized, in T), i.e.
  const T a[3] = {-0x1.a04758p-2f, 0x1.c3b9e8p-2f, -0x1.99a4cp-1f};
  const T b[3] = {0x1.a4187p-2f, -0x1.bff6bep-2f, 0x1.99b3cep-1f};

  // The call (as orientcheck's adapter properties/backends/assimp.hpp makes it).
  aiMatrix3x3t<T> am;
  aiMatrix3x3t<T>::FromToMatrix(aiVector3t<T>(a[0], a[1], a[2]), aiVector3t<T>(b[0], b[1], b[2]), am);
  const aiQuaterniont<T> g(am);
  const T r[4] = {g.w, g.x, g.y, g.z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1.5715a6p-9f, 0x1.2476a4p-1f, -0x1.1f1838p-1f, -0x1.32e4eap-1f};

  std::printf("aiMatrix3x3t::FromToMatrix + aiQuaterniont(const aiMatrix3x3t&): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):                                         (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: the angle between r a r^-1 and b (rad); a zero r counts as 1.
  R moved[3];
  rotate(r, a_in, moved);
  const double error = norm(r, 4) == 0 ? 1.0 : double(vector_angle(moved, b_in));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (angle between rotated a and b (rad))\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.8e938c5f8125bp-7;  // orientcheck's error here, 0.0121636

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
