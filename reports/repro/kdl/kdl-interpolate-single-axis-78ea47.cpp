// kdl 1.5.1 (double): KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle()) — wrong rotation.
// Reproduction of orientcheck conformance finding kdl-interpolate-single-axis-78ea47, found with kdl 1.5.1
// (orientcheck call interpolate[single_axis]).
//
// Expected: slerp of the rotations along the short arc: the rotation a fraction t of the way from
// p's to q's at constant angular velocity (the sign of the quaternions does not matter).
// orientcheck observed (w=0x1.580ec494ae728p-1, x=0x1.f74fa4bbab118p-2, y=0x1.ad8876c3d4d16p-3, z=0x1.06802ec0d842p-1);
// rotation angle (rad) = 3.14159 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-interpolate-single-axis-78ea47.cpp -o kdl-interpolate-single-axis-78ea47 /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
// Exit status: 1 if the defect reproduces, 0 if not, 2 on an internal error.
#include <kdl/frames.hpp>
#include <kdl/rotational_interpolation_sa.hpp>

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
  const T p[4] = {0x1.ace6cc841d106p-1, 0x1.98104b920a0dbp-3, 0x1.fbc1eff313b8bp-2, -0x1.cd5b1d2027d07p-4};
  const T q[4] = {-0x1.cd5b1d2027d03p-4, -0x1.fbc1eff313b8bp-2, 0x1.98104b920a0dcp-3, -0x1.ace6cc841d106p-1};
  const T t = 0x1p-1;

  // The call (as orientcheck's adapter properties/backends/kdl.hpp makes it).
  KDL::RotationalInterpolation_SingleAxis sa;
  sa.SetStartEnd(KDL::Rotation::Quaternion(p[1], p[2], p[3], p[0]), KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]));  // Quaternion(x, y, z, w)
  const KDL::Rotation g = sa.Pos(t * sa.Angle());  // Pos takes the angle turned, not a fraction
  double x = 0, y = 0, z = 0, w = 0;
  g.GetQuaternion(x, y, z, w);
  const T r[4] = {w, x, y, z};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[4] = {0x1.06802ec0d8421p-1, -0x1.ad8876c3d4d17p-3, 0x1.f74fa4bbab119p-2, -0x1.580ec494ae727p-1};

  std::printf("KDL::RotationalInterpolation_SingleAxis::SetStartEnd, Pos(t * Angle()): (w=%a, x=%a, y=%a, z=%a)\n", r[0], r[1], r[2], r[3]);
  std::printf("expected (orient, MPFR):                                                (w=%a, x=%a, y=%a, z=%a)\n", want[0], want[1], want[2], want[3]);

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
  const double recorded = 0x1.921fb54442d18p+1;  // orientcheck's error here, 3.14159

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
