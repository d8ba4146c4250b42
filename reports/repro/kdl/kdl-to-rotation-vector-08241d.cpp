// kdl 1.5.1 (double): KDL::Rotation::Quaternion, KDL::Rotation::GetRot() — lost precision.
// Reproduction of orientcheck conformance finding kdl-to-rotation-vector-08241d, found with kdl 1.5.1
// (orientcheck call to_rotation_vector).
//
// Expected: the rotation vector angle * axis (angle in [0, pi]) of the rotation q stands for,
// i.e. 2 log(q) of the unit q on the short branch.
// orientcheck observed (-0x1.283daf724b7b6p-2, -0x1.7657965c83de4p-2, 0x1.8dabf690bb051p+1);
// relative error |v - v_ref| / max(|v_ref|, |input|) = 1.60936e-07 (lost precision).
//
// Build: /usr/bin/c++ -std=c++20 -O2 -DNDEBUG -I/usr/include/eigen3 kdl-to-rotation-vector-08241d.cpp -o kdl-to-rotation-vector-08241d /usr/lib/x86_64-linux-gnu/liborocos-kdl.so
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

int main() {
  // The input, exactly as in orientcheck's report (quaternions are (w, x, y, z)).
  const T q[4] = {0x1.0f70d31ff6cd5p-22, -0x1.792f8a3a61143p-4, -0x1.dca0910fd4cfep-4, 0x1.fa54d4e98182ap-1};

  // The call (as orientcheck's adapter properties/backends/kdl.hpp makes it).
  const KDL::Vector g = KDL::Rotation::Quaternion(q[1], q[2], q[3], q[0]).GetRot();  // Quaternion(x, y, z, w)
  const T r[3] = {g.x(), g.y(), g.z()};

  // orient's answer for the same input, computed in MPFR and rounded to T.
  const T want[3] = {-0x1.283dac526fcedp-2, -0x1.76579269c826dp-2, 0x1.8dabf25efe924p+1};

  std::printf("KDL::Rotation::Quaternion, KDL::Rotation::GetRot(): (%a, %a, %a)\n", r[0], r[1], r[2]);
  std::printf("expected (orient, MPFR):                            (%a, %a, %a)\n", want[0], want[1], want[2]);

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
  const double recorded = 0x1.599b71215c801p-23;  // orientcheck's error here, 1.60936e-07

  // Reproduced: not finite, or an error of at least half orientcheck's and above 4 eps
  // (orientcheck's agrees_ulps: within it the result is as good as a correctly rounded one).
  const bool reproduced = !finite || (error >= recorded / 2 && error > 4 * eps);
  std::puts(reproduced ? "REPRODUCED" : "not reproduced");
  return reproduced ? 1 : 0;
}
