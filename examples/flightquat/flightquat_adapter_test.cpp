// flightquat_adapter_test.cpp — unit tests of the flightquat adapter (flightquat_backend.hpp),
// at fixed, hand-checkable inputs; the gate then runs the whole catalogue on it. Checked here:
//  * every mapping (storage order, product order, matrix layout and product, Euler argument
//    order, slerp's argument order) agrees with orient on rotations whose answer is known;
//  * the declared conventions are really what the library does — the adapter did not "fix"
//    them — and each one's evidence is a line of flightquat.hpp, quoted verbatim.
// CTest test flightquat_adapter_test (label gate). FLIGHTQUAT_HEADER is the header's path.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>

#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "flightquat_backend.hpp"

namespace {

using B = examples::FlightquatBackend;
using Q = orient::Quat<float>;
using V = orient::Vec3<float>;
using M = orient::Mat3<float>;

int failures = 0;
void check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}
constexpr float tol = 1e-6f;
bool close(float a, float b, float t = tol) { return std::fabs(a - b) <= t; }
bool close(const V& a, const V& b) { return close(a.x, b.x) && close(a.y, b.y) && close(a.z, b.z); }
bool same_rotation(const Q& a, const Q& b) { return orient::angle_between(a, b) <= 4e-7f; }
bool close(const M& a, const M& b) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!close(a(r, c), b(r, c))) return false;
  return true;
}
const float half_pi = 1.57079632679f;
Q about(V axis, float angle) { return orient::quat_from_axis_angle(axis, angle); }

}  // namespace

int main() {
  const V x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  const Q rz = about(z, half_pi), rx = about(x, half_pi);
  const Q generic = orient::normalized(Q{0.3f, -0.5f, 0.7f, 0.2f});
  const Q other = orient::normalized(Q{-0.6f, 0.1f, 0.4f, 0.9f});

  // Storage: orient (w, x, y, z) = (4, 1, 2, 3) is flightquat's {x = 1, y = 2, z = 3, w = 4}.
  const flightquat::quat s = B::to_fq(Q{4, 1, 2, 3});
  check(s.x == 1 && s.y == 2 && s.z == 3 && s.w == 4, "storage: (w, x, y, z) -> {x, y, z, w}");
  check(B::from_fq(flightquat::quat{1, 2, 3, 4}) == Q{4, 1, 2, 3}, "storage: {x, y, z, w} -> (w, x, y, z)");

  // Product order: orient's rx * rz applies rz first: x -> y (rz), then y -> z (rx).
  check(close(orient::rotate(B::multiply(rx, rz), x), z), "multiply(rx, rz) applies rz first: x -> z");
  check(same_rotation(B::multiply(generic, other), generic * other), "multiply = orient's Hamilton product");
  check(close(flightquat::rotate(B::to_fq(rz) * B::to_fq(rx), {1, 0, 0}).z, 1.0f),
        "flightquat's own a * b applies a first (C5)");

  // Matrix layout: the columns are the images of the axes; flightquat stores them contiguously.
  const M mz = B::to_matrix(rz);
  check(close(mz, orient::matrix_from_quat(rz)), "to_matrix = orient::matrix_from_quat");
  check(close(mz(1, 0), 1.0f) && close(mz(0, 1), -1.0f), "to_matrix(90 deg about z): m(1,0) = 1, m(0,1) = -1");
  const flightquat::mat3 raw = flightquat::to_matrix(B::to_fq(rz));
  check(close(raw.m[1], 1.0f) && close(raw.m[3], -1.0f), "flightquat's storage is column-major (C7)");
  check(same_rotation(B::from_matrix(orient::matrix_from_quat(generic)), generic), "from_matrix inverts to_matrix");
  const M ma = orient::matrix_from_quat(generic), mb = orient::matrix_from_quat(other);
  check(close(B::matrix_multiply(ma, mb), ma * mb), "matrix_multiply = orient's a * b (b first)");
  check(close(B::matrix_apply(ma, V{1, 2, 3}), ma * V{1, 2, 3}), "matrix_apply = M v");

  // Axis-angle: the axis and the angle's meaning are orient's.
  check(same_rotation(B::from_axis_angle(z, 1.0f), about(z, 1.0f)), "from_axis_angle = (cos a/2, sin a/2 n)");
  const orient::AxisAngle<float> aa = B::to_axis_angle(about(y, 1.0f));
  check(close(aa.angle, 1.0f) && close(aa.axis, y), "to_axis_angle(1 rad about y) = (y, 1)");

  // Euler: from_euler(roll, pitch, yaw) is orient's intrinsic z-y-x with (yaw, pitch, roll).
  const auto cs = B::euler_conventions();
  check(cs.size() == 1 && orient::name(cs[0].sequence) == "intrinsic zyx", "one convention: intrinsic z-y-x");
  const orient::EulerAngles<float> ypr{{0.3f, -0.4f, 1.1f}};  // yaw, pitch, roll
  check(same_rotation(cs[0].to_quat(ypr), orient::quat_from_euler(cs[0].sequence, ypr)),
        "to_quat(yaw, pitch, roll) = orient::quat_from_euler(intrinsic zyx)");
  check(same_rotation(B::from_fq(flightquat::from_euler(1.1f, -0.4f, 0.3f)),
                      about(z, 0.3f) * about(y, -0.4f) * about(x, 1.1f)),
        "flightquat::from_euler(roll, pitch, yaw): yaw about z first, then y', then x''");
  const orient::EulerAngles<float> back = cs[0].from_quat(cs[0].to_quat(ypr));
  check(close(back[0], 0.3f) && close(back[1], -0.4f) && close(back[2], 1.1f), "from_quat returns (yaw, pitch, roll)");

  // Interpolation: slerp(t, from, to) mapped to fn(p, q, t).
  const auto is = B::interpolators();
  check(is.size() == 2 && is[0].name == "slerp" && is[1].name == "nlerp", "interpolators: slerp, nlerp");
  check(same_rotation(is[0].fn(generic, other, 0.25f), orient::slerp(generic, other, 0.25f, orient::Path::shortest)),
        "slerp(p, q, 0.25) = orient::slerp");
  check(same_rotation(is[1].fn(generic, other, 0.25f), orient::nlerp(generic, other, 0.25f, orient::Path::shortest)),
        "nlerp(p, q, 0.25) = orient::nlerp");

  // The declared conventions are the library's behaviour, passed through unchanged.
  const orient::AxisAngle<float> neg = B::to_axis_angle(-about(y, 1.0f));
  check(close(neg.angle, 2 * 3.14159265f - 1.0f, 1e-6f) && close(neg.axis, -y),
        "declared axis_angle.angle_range: to_axis_angle(-q) = (-y, 2 pi - 1), not folded into [0, pi]");
  const Q two = Q{2, 0, 0, 0} * generic;
  check(B::inverse(two) == orient::conjugate(two), "declared inverse.unit_only: inverse(2q) = conj(2q), not divided");
  check(cs[0].from_quat(about(z, -1.0f))[0] > 5.28f, "declared euler.ranges: yaw of -1 rad comes back as 2 pi - 1");

  // ... and each one's evidence is a line of the header, quoted verbatim.
  const auto declared = B::declared_conventions();
  const std::set<std::string> keys{"axis_angle.angle_range", "inverse.unit_only", "euler.ranges", "euler.lock"};
  check(declared.size() == keys.size(), "four declared conventions");
  for (const orientcheck::DeclaredConvention& d : declared) {
    check(keys.count(d.key) == 1, "known key " + d.key);
    const std::string prefix = "examples/flightquat/flightquat.hpp:";
    bool found = false;
    if (d.evidence.rfind(prefix, 0) == 0) {
      const std::size_t colon = d.evidence.find(": ", prefix.size());
      const int line = std::stoi(d.evidence.substr(prefix.size(), colon - prefix.size()));
      const std::string quoted = d.evidence.substr(colon + 2);
      std::ifstream in(FLIGHTQUAT_HEADER);
      std::string text;
      for (int i = 0; i < line && std::getline(in, text); ++i) {
      }
      found = text == "// " + quoted;
    }
    check(found, d.key + ": evidence quotes " + d.evidence.substr(0, d.evidence.find(": ")) + " verbatim");
  }

  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
