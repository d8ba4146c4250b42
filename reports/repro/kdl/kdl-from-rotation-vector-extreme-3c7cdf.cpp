// kdl 1.5.1 (double): KDL::Rot(Vector), KDL::Rotation::GetQuaternion — lost precision.
// Reproduction of orientcheck conformance finding kdl-from-rotation-vector-extreme-3c7cdf, found with kdl 1.5.1
// (orientcheck call from_rotation_vector).
//
// Expected: exp((0, v/2)) = (cos(|v|/2), sin(|v|/2) v/|v|), the rotation by |v| about v: finite
// and accurate for every finite v, however small.
// orientcheck observed (w=0x1p+0, x=0x0p+0, y=0x0p+0, z=0x0p+0);
// rotation error relative to the angle = 1 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-from-rotation-vector-extreme-3c7cdf.cpp -o kdl-from-rotation-vector-extreme-3c7cdf /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <kdl/frames.hpp>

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
  // The input, exactly as in orientcheck's report.
  const T v[3] = {0x0p+0, 0x0p+0, -0x0.0000000000009p-1022};

  // The call (as orientcheck's adapter properties/backends/kdl.hpp makes it).
  const KDL::Rotation g = KDL::Rot(KDL::Vector(v[0], v[1], v[2]));
  double x = 0, y = 0, z = 0, w = 0;
  g.GetQuaternion(x, y, z, w);
  const T r[4] = {w, x, y, z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1p+0, 0x0p+0, 0x0p+0, -0x0.0000000000004p-1022};

  std::printf("KDL::Rot(Vector), KDL::Rotation::GetQuaternion: (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):                        (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

  const bool finite = all_finite(r, 4);
  // The error: the angle between r's rotation and the expected one, relative to the rotation's angle
  // |v| (a tiny rotation returned as the identity is 100 % wrong).
  const double error = double(angle_between(r, want) / norm(v, 3));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (rotation error relative to the angle)\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1p+0;  // orientcheck's error here, 1

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
