// The samples of the rounding and search studies (study.hpp, make_sample): every sample from
// (seed, index) alone, in five strata.
#include "study_support.hpp"

namespace orientcheck::accuracy {

using namespace study_detail;

// The samples are generated in double: the inputs a method gets are the rounded values
// themselves (the reference starts from them exactly), so the generator only has to get the
// distribution right, not the digits — and double's libm is 5x cheaper than long double's, which
// matters when the reference is as cheap as it is here (see --benchmark); for the same reason the
// uniform rotations and axes use no trigonometry (Marsaglia's rejection method).
namespace {
double uniform_d(std::uint64_t& s) { return std::ldexp(static_cast<double>(splitmix(s) >> 11), -53); }
/// A point of the unit disk, uniform (rejection from the square: 4/pi tries on average).
std::pair<double, double> in_disk(std::uint64_t& s, double& r2) {
  double x, y;
  do {
    x = 2 * uniform_d(s) - 1;
    y = 2 * uniform_d(s) - 1;
    r2 = x * x + y * y;
  } while (!(r2 < 1 && r2 > 0));
  return {x, y};
}
/// Uniform on S^3 (so uniform on SO(3)) without trigonometry: Marsaglia (1972), "Choosing a
/// point from the surface of a sphere", Ann. Math. Stat. 43(2): (x1, x2, x3 f, x4 f) with
/// (x1, x2), (x3, x4) uniform in the disk and f = sqrt((1 - s1) / s2).
Q<double> uniform_rotation_d(std::uint64_t& s) {
  double s1, s2;
  const auto [x1, x2] = in_disk(s, s1);
  const auto [x3, x4] = in_disk(s, s2);
  const double f = std::sqrt((1 - s1) / s2);
  return {x1, x2, x3 * f, x4 * f};
}
/// Uniform on S^2, the same paper: (2 x sqrt(1 - r2), 2 y sqrt(1 - r2), 1 - 2 r2).
std::array<double, 3> uniform_axis_d(std::uint64_t& s) {
  double r2;
  const auto [x, y] = in_disk(s, r2);
  const double g = 2 * std::sqrt(1 - r2);
  return {x * g, y * g, 1 - 2 * r2};
}
/// Log-uniform in [1e-9, 0.1].
double log_uniform_small_angle(std::uint64_t& s) {
  static const double lo = std::log(1e-9), hi = std::log(0.1);
  return std::exp(lo + (hi - lo) * uniform_d(s));
}
}  // namespace

template <class T>
Sample<T> make_sample(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t s = seed ^ (0x632be59bd9b4e019ULL * (index + 1));
  splitmix(s);
  Sample<T> out;
  out.stratum = static_cast<int>(index % strata);
  const Q<double> p = uniform_rotation_d(s);
  Q<double> q;
  const double pi = 3.141592653589793;
  double alpha = 0;
  switch (out.stratum) {
    case 0: q = uniform_rotation_d(s); break;
    case 1: alpha = log_uniform_small_angle(s); break;
    case 2: alpha = pi - log_uniform_small_angle(s); break;
    case 3: alpha = log_uniform_small_angle(s); break;
    default: alpha = pi * (1 - uniform_d(s)); break;
  }
  if (out.stratum != 0) {
    const std::array<double, 3> axis = uniform_axis_d(s);
    const double c = std::cos(alpha / 2), sn = std::sin(alpha / 2);
    const Q<double> r{c, sn * axis[0], sn * axis[1], sn * axis[2]};
    q = p * r;
    if (out.stratum == 3) q = -q;  // the same rotation, on the far side of the 4D sphere
  }
  out.p = Q<T>{static_cast<T>(p.w), static_cast<T>(p.x), static_cast<T>(p.y), static_cast<T>(p.z)};
  out.q = Q<T>{static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
  out.t = static_cast<T>(uniform_d(s));
  return out;
}

template Sample<float> make_sample<float>(std::uint64_t, std::uint64_t);
template Sample<double> make_sample<double>(std::uint64_t, std::uint64_t);

}  // namespace orientcheck::accuracy
