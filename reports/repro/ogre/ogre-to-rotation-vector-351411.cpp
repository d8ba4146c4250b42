// ogre 1.12.10 (float): Ogre::Quaternion::Log(), times 2 — wrong rotation.
// Reproduction of orientcheck conformance finding ogre-to-rotation-vector-351411, found with ogre 1.12.10
// (orientcheck call to_rotation_vector).
//
// Expected: the rotation vector angle * axis (angle in [0, pi]) of the rotation q stands for,
// i.e. 2 log(q) of the unit q on the short branch.
// orientcheck observed (0x1.770df6p-14, -0x1.bb67acp-11, 0x1.f35bc2p-12);
// relative error |v - v_ref| / max(|v_ref|, |input|) = 2 (wrong rotation).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/OGRE ogre-to-rotation-vector-351411.cpp -o ogre-to-rotation-vector-351411 /usr/lib/x86_64-linux-gnu/libOgreMain.so.1.12.10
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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {-0x1p+0f, 0x1.770df6p-15f, -0x1.bb67acp-12f, 0x1.f35bc2p-13f};

  // The call (as orientcheck's adapter properties/backends/ogre.hpp makes it).
  const Ogre::Quaternion g = Ogre::Quaternion(q[0], q[1], q[2], q[3]).Log();  // Quaternion(w, x, y, z)
  const T r[3] = {2.0f * g.x, 2.0f * g.y, 2.0f * g.z};  // the rotation vector is 2 log(q)

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3] = {-0x1.770df4p-14f, 0x1.bb67aap-11f, -0x1.f35bcp-12f};

  std::printf("Ogre::Quaternion::Log(), times 2: (%a, %a, %a)\n", r[0], r[1], r[2]);
  std::printf("expected (orient, MPFR):          (%a, %a, %a)\n", want[0], want[1], want[2]);

  const bool finite = all_finite(r, 3);
  // The error: |r - expected| / |expected| (absolute when expected = 0).
  R diff[3];
  for (int i = 0; i < 3; ++i) diff[i] = R(r[i]) - R(want[i]);
  const double error = double(norm(want, 3) > 0 ? norm(diff, 3) / norm(want, 3) : norm(diff, 3));
  const double eps = std::numeric_limits<T>::epsilon();
  if (finite && std::isnan(error)) {
    std::puts("internal error: the error is NaN for a finite result");
    return 2;
  }
  if (finite) std::printf("error: %g = %.3g eps (relative error |v - v_ref| / max(|v_ref|, |input|))\n", error, error / eps);
  else std::puts("error: the result is not finite");
  const double recorded = 0x1.000000aa0442cp+1;  // orientcheck's error here, 2

  // Reproduced: not finite, or an error of at least half orientcheck's and above 1e-3
  // (orientcheck's wrong_threshold: beyond it the result is a different rotation / a wrong value).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 0.001);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
