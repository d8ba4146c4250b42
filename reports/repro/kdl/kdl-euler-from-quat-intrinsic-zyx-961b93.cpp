// kdl 1.5.1 (double): KDL::Rotation::Quaternion, KDL::Rotation::GetEulerZYX(alfa, beta, gamma) — lost precision.
// Reproduction of orientcheck conformance finding kdl-euler-from-quat-intrinsic-zyx-961b93, found with kdl 1.5.1
// (orientcheck call euler.from_quat[intrinsic zyx]).
//
// Expected: angles whose rotation Rz(alfa) Ry(beta) Rx(gamma) (the library's own convention)
// is q's rotation, outer angles in (-pi, pi], the middle one in [-pi/2, pi/2].
// orientcheck observed (-0x1.a4fb46faa8d9fp+0, 0x1.921fb54441987p+0, -0x1.32002aa4b70a4p+0);
// rotation angle of the angles' rotation vs q (rad) = 5.48821e-05 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-euler-from-quat-intrinsic-zyx-961b93.cpp -o kdl-euler-from-quat-intrinsic-zyx-961b93 /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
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

// The Hamilton product a b of quaternions (w, x, y, z).
void multiply(const R* a, const R* b, R* out) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

// The quaternion of Euler angles e about the axes "abc" (orient's meaning): intrinsic
// Ra(e[0]) Rb(e[1]) Rc(e[2]), extrinsic Rc(e[2]) Rb(e[1]) Ra(e[0]).
template <class X>
void euler_quat(const char* axes, bool intrinsic, const X* e, R* out) {
  R q[4] = {1, 0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    const int i = intrinsic ? k : 2 - k;
    R f[4] = {std::cos(R(e[i]) / 2), 0, 0, 0}, t[4];
    f[1 + (axes[i] - 'x')] = std::sin(R(e[i]) / 2);
    multiply(q, f, t);
    for (int j = 0; j < 4; ++j) q[j] = t[j];
  }
  for (int j = 0; j < 4; ++j) out[j] = q[j];
}

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x1.60f32d3b10026p-1, 0x1.42731d7a50132p-3, 0x1.60f32d3b0fbfdp-1, -0x1.42731d7a56e9fp-3};

  // The call (as orientcheck's adapter properties/backends/kdl.hpp makes it).
  double alfa = 0, beta = 0, gamma = 0;
  KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]).GetEulerZYX(alfa, beta, gamma);  // Quaternion(x, y, z, w)
  const T r[3] = {alfa, beta, gamma};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3] = {-0x1.a4f909084e13p+0, 0x1.921fb54441987p+0, -0x1.32018576fb524p+0};

  std::printf("KDL::Rotation::Quaternion, KDL::Rotation::GetEulerZYX(alfa, beta, gamma): (%a, %a, %a)\n", r[0], r[1], r[2]);
  std::printf("expected (orient, MPFR):                                                  (%a, %a, %a)\n", want[0], want[1], want[2]);

  const bool finite = all_finite(r, 3);
  // The error: the angle between the rotation of the returned angles (orient's intrinsic zyx)
  // and q's rotation (rad).
  R rot[4];
  euler_quat("zyx", true, r, rot);
  const double error = double(angle_between(rot, q));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (rotation angle of the angles' rotation vs q (rad))\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.cc624f877763cp-15;  // orientcheck's error here, 5.48821e-05

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
