// accuracy/src/study_support.hpp — what the studies' translation units share (internal): the
// scalar and quaternion shorthands, the deterministic generator's step, lifting and rounding
// between precisions, hex text, the rounding study's reference scalar and angle measures.
#pragma once

#include "orientcheck/accuracy/study.hpp"

#include "orientcheck/accuracy/certify.hpp"
#include "orientcheck/accuracy/fast_angle.hpp"
#include "orientcheck/accuracy/reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>
#include <optional>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <orient/axis_angle.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat.hpp>
#include <orientcheck/show.hpp>

namespace orientcheck::accuracy::study_detail {

using LD = long double;
/// The smallest rotation angle whose angular velocity is measured (see run_rounding).
inline constexpr LD velocity_min_alpha = 1e-3L;
template <class T>
using Q = orient::Quat<T>;

// ---- deterministic randomness: every sample from (seed, index) alone ----
inline std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
template <class T>
Q<T> round_to(const Q<LD>& q) {
  return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}
template <class T>
Q<LD> lift(const Q<T>& q) {
  return {static_cast<LD>(q.w), static_cast<LD>(q.x), static_cast<LD>(q.y), static_cast<LD>(q.z)};
}
template <class T>
bool finite(const Q<T>& q) {
  return std::isfinite(static_cast<LD>(q.w)) && std::isfinite(static_cast<LD>(q.x)) && std::isfinite(static_cast<LD>(q.y)) &&
         std::isfinite(static_cast<LD>(q.z));
}

/// Hex float text of a float or double (orientcheck::exact, properties/include/orientcheck/show.hpp:
/// the one printer of exact scalars).
template <class T>
std::string hex(const T& v) {
  return orientcheck::exact(v);
}
template <class T>
std::string hex(const Q<T>& q) {
  return "(" + hex(q.w) + ", " + hex(q.x) + ", " + hex(q.y) + ", " + hex(q.z) + ")";
}

/// The 3D rotation angle from a to the normalized b.
inline LD angle_to(const Q<LD>& a, const Q<LD>& b) { return orient::angle_between(orient::normalized(a), orient::normalized(b)); }

/// The scalar of the rounding study's reference for inputs in T: double for float inputs
/// (slerp_reference_d: componentwise <= (19 + 16t) 2^-53 proven, 6.5e-8 of a float ulp), long
/// double for double inputs (slerp_reference: <= (24 + 23t) 2^-64, 0.012 of a double ulp).
template <class T>
using RefScalar = std::conditional_t<std::is_same_v<T, float>, double, LD>;

template <class T>
SlerpReference<RefScalar<T>> reference_of(const Q<T>& p, const Q<T>& q, const T& t, orient::Path path) {
  if constexpr (std::is_same_v<T, float>) return slerp_reference_d(p, q, t, path);
  else return slerp_reference(p, q, t, path);
}

template <class R, class T>
Q<R> lift_to(const Q<T>& q) {
  return {static_cast<R>(q.w), static_cast<R>(q.x), static_cast<R>(q.y), static_cast<R>(q.z)};  // exact
}

/// The 3D rotation angle between a unit reference and a method's result r, normalized in R
/// (fast_angle.hpp: relative error <= 10 2^-53 in double, 12 2^-64 in long double).
template <class R, class T>
R angle_to_unit(const Q<R>& unit_ref, const Q<T>& r) {
  return rotation_angle_between_units<R>(unit_ref, orient::normalized(lift_to<R>(r)));
}


/// work(k) for k = 0 .. threads - 1, k = 0 on the calling thread and each other k on a thread
/// of its own; returns when every one has finished.
template <class Work>
void run_on_threads(int threads, const Work& work) {
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work, k);
  work(0);
  for (auto& th : pool) th.join();
}

}  // namespace orientcheck::accuracy::study_detail
