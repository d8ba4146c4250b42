// orientcheck/accuracy/drift.hpp — the drift study: what repeated composition of small
// rotations does to a quaternion and to a 3×3 matrix in float and double, with and without
// renormalization, measured against an exact (MPFR) reference.
//
// WHAT IT COMPUTES
//   Starting from the identity, the accumulated rotation A is composed with a small step rotation
//   N times, A ← step · A (orient's own product: `step * acc`, the step applied after what came
//   before), in the scalar T (float, double or long double), in one of two representations:
//     - quaternion: A is an orient::Quat<T>, renormalized with orient::normalized;
//     - matrix:     A is an orient::Mat3<T>, the step matrix is orient::matrix_from_quat(step)
//                   computed in T, renormalized with orient::orthonormalized (Gram–Schmidt, the
//                   default) or orient::nearest_rotation (MatrixRepair::nearest_rotation).
//   Renormalization happens after step n when renormalize_every = k > 0 and n % k == 0
//   (k = 1: every step; k = 0: never). A checkpoint at step n is measured after that step and
//   after its renormalization, if any.
//
//   The step is either
//     - the same rotation every time (same_step = true): orient::quat_from_axis_angle(axis, δ)
//       evaluated in T (axis and δ = step_angle rounded to T first), or an explicit step
//       quaternion rounded to T (config.step_quaternion), or
//     - a deterministic pseudo-random sequence (same_step = false): step i is a rotation by
//       exactly δ (rounded to T) about an axis uniform on the sphere, drawn from a splitmix64
//       stream seeded with config.seed by rejection from the cube [−1, 1)³. The axis sequence is
//       produced in double with only exact operations (integer → double scaling, comparisons),
//       so it is bit-for-bit the same on every IEEE platform and for every T; it is then rounded
//       to T and turned into a quaternion with quat_from_axis_angle in T (whose sin/cos are
//       the platform's libm for T — the only platform-dependent step).
//
// AT EACH CHECKPOINT (every quantity is computed in MPFR at 134 bits, DriftReference, from the
// T state lifted exactly — no rounding of T enters the measurement):
//   norm_or_orthogonality_error  quaternion: |‖q‖ − 1|;  matrix: max_ij |(MᵀM − I)_ij|
//   determinant_error            matrix: |det M − 1|;  quaternion: NaN (NOT APPLICABLE — a
//                                quaternion has no determinant; write it as null in JSON)
//   angle_error_rad              the rotation angle between the rotation A represents and the
//                                exact reference rotation, via orient::angle_between in MPFR,
//                                in [0, π]. The rotation a quaternion represents is q/‖q‖ (what
//                                rotate_sandwich and matrix_from_quat apply); the rotation a
//                                drifted matrix represents is its nearest rotation in the
//                                Frobenius norm (orient::nearest_rotation_quat in MPFR, the
//                                rotation factor of the polar decomposition).
//
// THE REFERENCE (what "exact" means here)
//   The reference is the exact composition of the rotations that the T-ROUNDED steps represent
//   (each step quaternion s_T, lifted exactly to MPFR and normalized). So the rounding of
//   the step itself (δ → T, sin/cos in T) is not counted as drift; everything the T
//   accumulation does afterwards is. For matrices this means the rounding of
//   matrix_from_quat(s_T) in T IS counted (the matrix of the T step is itself a slightly wrong
//   rotation, a per-step bias); DriftResult::step_matrix_angle_error_rad reports its size.
//   Two ways to compute it:
//     - ReferenceMethod::power (O(1) per checkpoint; only for same_step): s = ‖s‖·(cos θ, sin θ·v̂)
//       with θ = atan2(|v|, w), so the exact N-th power of the normalized step is
//       (cos Nθ, sin Nθ·v̂) (exact_power below) — the rotation by 2Nθ about v̂.
//     - ReferenceMethod::product (O(N)): the MPFR product of the lifted steps, accumulated
//       alongside (one 134-bit quaternion product per step: about 1.3 µs on the 2-core CI
//       machine, so 0.13 s for N = 10^5 and 1.3 s for N = 10^6 per configuration; measured
//       with a float quaternion run of 10^6 same steps, 0.014 s with the power reference).
//     - ReferenceMethod::automatic (default): power when same_step, product otherwise.
//
// GUARANTEES
//   - Deterministic: the same config gives the same numbers (no global state, no threads).
//   - Measurement error: the checkpoint quantities are exact functions of the T state evaluated
//     at 134 bits (ε_R = 2^-133 ≈ 9.2e-41); their own error is below ~1e-33 absolute for
//     N ≤ 10^6 (the power formula's argument Nθ ≤ 10^6·π carries ~ε_R relative, ≤ 3e-34
//     absolute; the product reference accumulates ≤ ~8 roundings of ε_R per step, ≤ 8e-34 for
//     N = 10^6). That is 17 orders of magnitude below double's ε, so every reported nonzero
//     error above ~1e-30 is the T computation's error, not the reference's.
//   - The reference is computed from the steps as rounded to T; the reported DriftResult fields
//     say which reference method was used and at which precision.
//   - Config errors (no checkpoints, checkpoint outside [1, max_steps] or not increasing,
//     negative renormalize_every, non-finite or zero-axis step, power reference without
//     same_step) throw std::invalid_argument.
//
// COST (measured on the 2-core CI machine, -O2): one T product per step (~15–30 ns); a
//   nearest_rotation repair is a 4×4 Jacobi eigenproblem in T (~0.5 µs); a checkpoint costs
//   ~23 µs (quaternion) or ~140 µs (matrix: a 4×4 Jacobi at 134 bits) in MPFR. A 10^6-step
//   same-step configuration with the 19 log-spaced checkpoints takes 0.02–0.2 s, 0.5 s with
//   nearest_rotation every step; the product reference adds 1.3 s per 10^6 steps. Steps after
//   the last checkpoint are not computed (max_steps only bounds the checkpoints).
//
// USAGE
//   #include <orientcheck/accuracy/drift.hpp>
//   using namespace orientcheck::accuracy;
//   DriftConfig c;                          // 10^6 steps of 0.01 rad about (1, 2, 3)/|(1, 2, 3)|
//   c.rep = Representation::matrix;
//   c.renormalize_every = 100;              // Gram–Schmidt every 100 steps
//   c.checkpoints = drift_checkpoints(c.max_steps);   // 1, 2, 5, 10, 20, 50, ..., 10^6
//   const DriftResult r = run_drift_study<float>(c);  // points + provenance of the reference
//   for (const DriftPoint& p : r.points) std::printf("%d %g %g\n", p.steps, p.angle_error_rad,
//                                                     p.norm_or_orthogonality_error);
//   std::vector<DriftPoint> pts = run_drift<double>(c); // just the points
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/multiprecision/mpfr.hpp>
#include <orient/axis_angle.hpp>
#include <orient/mat3.hpp>
#include <orient/nearest_rotation.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

namespace orientcheck::accuracy {

/// The scalar of the drift references and measurements: MPFR, 40 decimal digits (134 bits;
/// ε = 2^-133 ≈ 9.2e-41), expression templates off (the same type as orientcheck::Reference in
/// properties/include/orientcheck/scalars.hpp; an alias, so the two are interchangeable).
using DriftReference =
    boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<40>, boost::multiprecision::et_off>;

enum class Representation { quaternion, matrix };

/// How a matrix is renormalized (ignored for quaternions, which always use orient::normalized).
enum class MatrixRepair {
  gram_schmidt,      ///< orient::orthonormalized (column 0 keeps its direction)
  nearest_rotation,  ///< orient::nearest_rotation (Frobenius-nearest, order-independent)
};

/// How the exact reference rotation is computed (see the header comment).
enum class ReferenceMethod { automatic, power, product };

struct DriftConfig {
  /// Number of composed steps N (≥ 1). The last checkpoint must not exceed it.
  int max_steps = 1000000;
  /// Steps after which to measure, strictly increasing, each in [1, max_steps]. Empty means
  /// drift_checkpoints(max_steps).
  std::vector<int> checkpoints{};
  /// Renormalize after every k-th step; 0 = never.
  int renormalize_every = 0;
  Representation rep = Representation::quaternion;
  /// true: the same step every time; false: the seeded random sequence.
  bool same_step = true;
  /// Step angle δ in radians (rounded to T). 0.01 rad ≈ 0.57°, a typical per-frame rotation.
  double step_angle = 0.01;
  /// Seed of the random step sequence (same_step = false).
  std::uint64_t seed = 1;
  /// Axis of the same step (need not be unit; rounded to T, then normalized in T). The default
  /// (1, 2, 3) is generic: no zero components that would make some products exact.
  std::array<double, 3> axis{1.0, 2.0, 3.0};
  MatrixRepair matrix_repair = MatrixRepair::gram_schmidt;
  /// If set (same_step only): the step quaternion (w, x, y, z), rounded to T, used as is instead
  /// of quat_from_axis_angle(axis, step_angle). Need not be unit (the reference uses the rotation
  /// it represents). For hand-checkable cases such as (½, ½, ½, ½).
  std::optional<std::array<double, 4>> step_quaternion{};
  ReferenceMethod reference = ReferenceMethod::automatic;
};

/// One checkpoint. All values computed in MPFR from the exact T state (see the header comment).
struct DriftPoint {
  int steps;
  /// quaternion: |‖q‖ − 1|; matrix: max_ij |(MᵀM − I)_ij|.
  double norm_or_orthogonality_error;
  /// matrix: |det M − 1|; quaternion: NaN (not applicable).
  double determinant_error;
  /// Angle (rad, in [0, π]) between the represented rotation and the exact reference rotation.
  double angle_error_rad;
};

/// A run with its provenance.
struct DriftResult {
  DriftConfig config;              ///< as given, with checkpoints filled in if they were empty
  std::string scalar;              ///< "float", "double" or "long double"
  std::string reference;           ///< how the reference was computed, in words
  ReferenceMethod reference_method;  ///< power or product (never automatic)
  int reference_bits;              ///< MPFR precision of reference and measurements (134)
  /// The step quaternion as rounded to T (same_step), or the first step of the sequence.
  std::array<double, 4> step_quaternion;
  /// same_step: rotation angle (rad) the T step represents, and its |‖s‖ − 1|, in MPFR.
  /// NaN for the random sequence.
  double step_rotation_angle_rad;
  double step_norm_error;
  /// same_step and matrix: angle (rad) between the rotation of matrix_from_quat(s) computed in
  /// T (its nearest rotation) and the rotation of s — the per-step bias the matrix path carries
  /// before any accumulation. NaN otherwise.
  double step_matrix_angle_error_rad;
  std::vector<DriftPoint> points;
  /// The T state at the last checkpoint (after its renormalization, if any): quaternion
  /// (w, x, y, z) or matrix row-major, converted to double (exact for float and double), so a
  /// run can be reproduced and checked bit for bit.
  std::vector<double> final_state;
};

/// A one-line description of a configuration, for labels in tables and JSON, e.g.
/// "matrix, Gram-Schmidt every 10 steps, same step 0.01 rad about (1, 2, 3), 1000000 steps".
inline std::string describe(const DriftConfig& c) {
  std::string s = c.rep == Representation::quaternion ? "quaternion, " : "matrix, ";
  if (c.renormalize_every == 0) {
    s += "never renormalized";
  } else {
    s += c.rep == Representation::quaternion          ? "normalized"
         : c.matrix_repair == MatrixRepair::gram_schmidt ? "Gram-Schmidt"
                                                         : "nearest rotation";
    s += c.renormalize_every == 1 ? " every step" : " every " + std::to_string(c.renormalize_every) + " steps";
  }
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  if (!c.same_step) {
    s += ", random steps of " + num(c.step_angle) + " rad (seed " + std::to_string(c.seed) + ")";
  } else if (c.step_quaternion) {
    const std::array<double, 4>& q = *c.step_quaternion;
    s += ", same step quaternion (" + num(q[0]) + ", " + num(q[1]) + ", " + num(q[2]) + ", " + num(q[3]) + ")";
  } else {
    s += ", same step " + num(c.step_angle) + " rad about (" + num(c.axis[0]) + ", " + num(c.axis[1]) + ", " +
         num(c.axis[2]) + ")";
  }
  return s + ", " + std::to_string(c.max_steps) + " steps";
}

/// Log-spaced checkpoints 1, 2, 5, 10, 20, 50, ... up to max_steps, with max_steps appended if
/// it is not already one of them. max_steps < 1 gives an empty list.
inline std::vector<int> drift_checkpoints(int max_steps) {
  std::vector<int> c;
  for (long long decade = 1; decade <= max_steps; decade *= 10)
    for (const long long m : {1LL, 2LL, 5LL})
      if (m * decade <= max_steps) c.push_back(static_cast<int>(m * decade));
  if (max_steps >= 1 && (c.empty() || c.back() != max_steps)) c.push_back(max_steps);
  return c;
}

/// The exact n-th power of the rotation the (nonzero, not necessarily unit) quaternion s
/// represents: with s = ‖s‖·(cos θ, sin θ·v̂), θ = atan2(|v|, w) ∈ [0, π], the result is the unit
/// quaternion (cos nθ, sin nθ·v̂), i.e. normalized(s)ⁿ, computed in R in O(1). For v = 0 (s a
/// real multiple of ±1) the result is (cos nθ, 0, 0, 0) = (±1)ⁿ. Accuracy: R's relative
/// precision times |nθ| in the arguments of cos and sin.
template <class R>
inline orient::Quat<R> exact_power(const orient::Quat<R>& s, std::int64_t n) {
  const orient::Vec3<R> v = s.vec();
  const R vn = orient::norm(v);
  const R theta = orient::math::atan2(vn, s.w);
  const R a = R(R(n) * theta);
  const R c = orient::math::cos(a);
  const R sn = orient::math::sin(a);
  if (vn == R(0)) return {c, R(0), R(0), R(0)};
  const orient::Vec3<R> u = v / vn;
  return orient::Quat<R>::from_parts(c, sn * u);
}

namespace detail_drift {

/// splitmix64 (Steele, Lea, Flood 2014): a fixed, fully specified 64-bit generator, so the
/// sequence is the same with every standard library (std:: distributions are not).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [−1, 1): the top 53 bits scaled by 2^-52, minus 1 (every operation exact).
  double symmetric() { return static_cast<double>(next() >> 11) * 0x1p-52 - 1.0; }
};

/// A direction uniform on the unit sphere, not normalized: a point uniform in the unit ball
/// (rejection from the cube), excluding the origin. Only exact double operations are used.
inline std::array<double, 3> random_axis(SplitMix64& rng) {
  for (;;) {
    const double x = rng.symmetric(), y = rng.symmetric(), z = rng.symmetric();
    const double r2 = x * x + y * y + z * z;  // rounded, but only compared: deterministic
    if (r2 > 0.0 && r2 <= 1.0) return {x, y, z};
  }
}

template <class T>
inline const char* scalar_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else return "long double";
}

using R = DriftReference;

template <class T>
inline orient::Quat<R> lift(const orient::Quat<T>& q) {
  return {R(q.w), R(q.x), R(q.y), R(q.z)};
}

template <class T>
inline orient::Mat3<R> lift(const orient::Mat3<T>& m) {
  orient::Mat3<R> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = R(m(i, j));
  return r;
}

inline double to_double(const R& x) { return static_cast<double>(x); }

inline orient::Quat<R> unit(const orient::Quat<R>& q) { return q / orient::norm(q); }

template <class T>
inline orient::Quat<T> axis_angle_step(const std::array<double, 3>& axis, double angle) {
  const orient::Vec3<T> a{static_cast<T>(axis[0]), static_cast<T>(axis[1]), static_cast<T>(axis[2])};
  return orient::quat_from_axis_angle(a, static_cast<T>(angle));
}

inline void validate(const DriftConfig& c) {
  if (c.max_steps < 1) throw std::invalid_argument("drift: max_steps must be >= 1");
  if (c.renormalize_every < 0) throw std::invalid_argument("drift: renormalize_every must be >= 0 (0 = never)");
  if (!std::isfinite(c.step_angle)) throw std::invalid_argument("drift: step_angle must be finite");
  int prev = 0;
  for (const int n : c.checkpoints) {
    if (n <= prev) throw std::invalid_argument("drift: checkpoints must be >= 1 and strictly increasing");
    if (n > c.max_steps) throw std::invalid_argument("drift: checkpoint beyond max_steps");
    prev = n;
  }
  if (c.reference == ReferenceMethod::power && !c.same_step)
    throw std::invalid_argument("drift: the power reference needs same_step (use product or automatic)");
  if (c.step_quaternion && !c.same_step)
    throw std::invalid_argument("drift: step_quaternion needs same_step");
  if (c.same_step && !c.step_quaternion) {
    if (!(std::isfinite(c.axis[0]) && std::isfinite(c.axis[1]) && std::isfinite(c.axis[2])) ||
        (c.axis[0] == 0.0 && c.axis[1] == 0.0 && c.axis[2] == 0.0))
      throw std::invalid_argument("drift: the step axis must be finite and nonzero");
  }
  if (c.step_quaternion) {
    const std::array<double, 4>& q = *c.step_quaternion;
    bool nonzero = false;
    for (const double v : q) {
      if (!std::isfinite(v)) throw std::invalid_argument("drift: step_quaternion must be finite");
      nonzero = nonzero || v != 0.0;
    }
    if (!nonzero) throw std::invalid_argument("drift: step_quaternion must be nonzero");
  }
}

template <class T>
inline void check_step(const orient::Quat<T>& s) {
  // A float step built from a finite double can still overflow (|component| > FLT_MAX) or
  // flush to zero; neither is a rotation to accumulate.
  if (!orient::isfinite(s) || orient::detail::max_abs(s) == T(0))
    throw std::invalid_argument("drift: the step quaternion is zero or not finite in T");
}

}  // namespace detail_drift

/// Run one drift configuration in scalar T (float, double or long double); see the header
/// comment for what is computed and how. Throws std::invalid_argument for a bad config.
template <class T>
inline DriftResult run_drift_study(const DriftConfig& config_in) {
  static_assert(std::is_floating_point_v<T>, "run_drift_study: T is float, double or long double");
  static_assert(std::numeric_limits<T>::digits < std::numeric_limits<DriftReference>::digits,
                "the 134-bit reference must be more precise than T");
  using detail_drift::R;
  using detail_drift::lift;
  using detail_drift::to_double;
  using orient::Mat3;
  using orient::Quat;

  DriftConfig config = config_in;
  if (config.checkpoints.empty()) config.checkpoints = drift_checkpoints(config.max_steps);
  detail_drift::validate(config);

  const ReferenceMethod method = config.reference == ReferenceMethod::automatic
                                     ? (config.same_step ? ReferenceMethod::power : ReferenceMethod::product)
                                     : config.reference;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  DriftResult result{};
  result.scalar = detail_drift::scalar_name<T>();
  result.reference_method = method;
  result.reference_bits = std::numeric_limits<R>::digits;
  result.reference = method == ReferenceMethod::power
                         ? "exact power of the T-rounded step: (cos N*theta, sin N*theta * v/|v|), theta = "
                           "atan2(|v|, w), MPFR 134-bit, O(1) per checkpoint"
                         : "MPFR 134-bit product of the T-rounded steps (each lifted exactly), accumulated "
                           "alongside, normalized at each checkpoint, O(N)";
  result.step_rotation_angle_rad = nan;
  result.step_norm_error = nan;
  result.step_matrix_angle_error_rad = nan;

  // The step (same_step) or the random stream.
  detail_drift::SplitMix64 rng{config.seed};
  const T angle_t = static_cast<T>(config.step_angle);
  Quat<T> step;
  if (config.same_step) {
    if (config.step_quaternion) {
      const std::array<double, 4>& q = *config.step_quaternion;
      step = {static_cast<T>(q[0]), static_cast<T>(q[1]), static_cast<T>(q[2]), static_cast<T>(q[3])};
    } else {
      step = detail_drift::axis_angle_step<T>(config.axis, config.step_angle);
    }
  } else {
    step = orient::quat_from_axis_angle(
        [&] {
          const std::array<double, 3> a = detail_drift::random_axis(rng);
          return orient::Vec3<T>{static_cast<T>(a[0]), static_cast<T>(a[1]), static_cast<T>(a[2])};
        }(),
        angle_t);
  }
  detail_drift::check_step(step);
  result.step_quaternion = {static_cast<double>(step.w), static_cast<double>(step.x), static_cast<double>(step.y),
                            static_cast<double>(step.z)};

  const Quat<R> step_r = lift(step);
  Mat3<T> step_m = orient::matrix_from_quat(step);
  if (config.same_step) {
    result.step_rotation_angle_rad = to_double(orient::rotation_angle(step_r));
    result.step_norm_error = to_double(orient::math::abs(R(orient::norm(step_r) - R(1))));
    if (config.rep == Representation::matrix)
      result.step_matrix_angle_error_rad = to_double(
          orient::angle_between(orient::nearest_rotation_quat(lift(step_m)), detail_drift::unit(step_r)));
  }

  Quat<T> acc_q = Quat<T>::identity();
  Mat3<T> acc_m = Mat3<T>::identity();
  Quat<R> ref_product = Quat<R>::identity();
  const bool product_reference = method == ReferenceMethod::product;
  const int k = config.renormalize_every;
  std::size_t next = 0;
  result.points.reserve(config.checkpoints.size());

  Quat<R> step_lifted = step_r;  // the current step in MPFR (product reference only)
  for (int n = 1; n <= config.max_steps; ++n) {
    if (!config.same_step && n > 1) {
      const std::array<double, 3> a = detail_drift::random_axis(rng);
      step = orient::quat_from_axis_angle(
          orient::Vec3<T>{static_cast<T>(a[0]), static_cast<T>(a[1]), static_cast<T>(a[2])}, angle_t);
      if (product_reference) step_lifted = lift(step);
      if (config.rep == Representation::matrix) step_m = orient::matrix_from_quat(step);
    }
    const bool repair = k > 0 && n % k == 0;
    if (config.rep == Representation::quaternion) {
      acc_q = step * acc_q;
      if (repair) acc_q = orient::normalized(acc_q);
    } else {
      acc_m = step_m * acc_m;
      if (repair)
        acc_m = config.matrix_repair == MatrixRepair::gram_schmidt ? orient::orthonormalized(acc_m)
                                                                   : orient::nearest_rotation(acc_m);
    }
    if (product_reference) ref_product = step_lifted * ref_product;

    if (n != config.checkpoints[next]) continue;
    const Quat<R> ref = product_reference ? detail_drift::unit(ref_product) : exact_power(step_r, n);
    DriftPoint p{n, nan, nan, nan};
    if (config.rep == Representation::quaternion) {
      const Quat<R> q = lift(acc_q);
      const R qn = orient::norm(q);
      p.norm_or_orthogonality_error = to_double(orient::math::abs(R(qn - R(1))));
      p.angle_error_rad = to_double(orient::angle_between(Quat<R>(q / qn), ref));
    } else {
      const Mat3<R> m = lift(acc_m);
      p.norm_or_orthogonality_error = to_double(orient::orthogonality_error(m));
      p.determinant_error = to_double(orient::math::abs(R(orient::determinant(m) - R(1))));
      p.angle_error_rad = to_double(orient::angle_between(orient::nearest_rotation_quat(m), ref));
    }
    result.points.push_back(p);
    if (++next == config.checkpoints.size()) break;
  }
  if (config.rep == Representation::quaternion) {
    result.final_state = {static_cast<double>(acc_q.w), static_cast<double>(acc_q.x), static_cast<double>(acc_q.y),
                          static_cast<double>(acc_q.z)};
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) result.final_state.push_back(static_cast<double>(acc_m(i, j)));
  }
  result.config = std::move(config);
  return result;
}

/// The points of run_drift_study<T>(config): the API the engine's grid uses.
template <class T>
inline std::vector<DriftPoint> run_drift(const DriftConfig& config) {
  return run_drift_study<T>(config).points;
}

}  // namespace orientcheck::accuracy
