// ogre 1.12.10 (float): Quaternion::ToRotationMatrix + Matrix3::ToEulerAnglesYZX — wrong rotation.
// Reproduction of orientcheck conformance finding ogre-euler-from-quat-intrinsic-yzx-e89ede, found with ogre 1.12.10
// (orientcheck call euler.from_quat[intrinsic yzx]).
//
// Expected: angles whose rotation Ry(a0) Rz(a1) Rx(a2) (the library's own convention)
// is q's rotation, outer angles in (-pi, pi], the middle one in [-pi/2, pi/2].
// orientcheck observed (-0x0p+0, -0x1.91ffb6p+0, -0x0p+0);
// rotation angle of the angles' rotation vs q (rad) = 3.10174 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-euler-from-quat-intrinsic-yzx-e89ede.cpp -o ogre-euler-from-quat-intrinsic-yzx-e89ede /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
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
  const T q[4] = {0x1.cdaa3ap-7f, -0x1.69f78p-1f, 0x1.69f77ep-1f, -0x1.cdaa3ap-7f};

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  Ogre::Matrix3 om;
  Ogre::Quaternion(q[0], q[1], q[2], q[3]).ToRotationMatrix(om);  // Quaternion(w, x, y, z)
  Ogre::Radian a0, a1, a2;
  om.ToEulerAnglesYZX(a0, a1, a2);
  const T r[3] = {a0.valueRadians(), a1.valueRadians(), a2.valueRadians()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3] = {-0x1.4677d2p-6f, -0x1.921fb4p+0f, -0x1.8f92c6p+1f};

  std::printf("Quaternion::ToRotationMatrix + Matrix3::ToEulerAnglesYZX: (%a, %a, %a)\n", r[0], r[1], r[2]);
  std::printf("expected (orient, MPFR):                                  (%a, %a, %a)\n", want[0], want[1], want[2]);

  const bool finite = all_finite(r, 3);
  // The error: the angle between the rotation of the returned angles (orient's intrinsic yzx)
  // and q's rotation (rad).
  R rot[4];
  euler_quat("yzx", true, r, rot);
  const double error = double(angle_between(rot, q));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (rotation angle of the angles' rotation vs q (rad))\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.8d05d601f326ap+1;  // orientcheck's error here, 3.10174

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
