// orient/euler.hpp — Euler angles: all 12 axis sequences, intrinsic and extrinsic (24
// conventions), to and from rotation matrices and quaternions.
//
// Conventions (lib/README.md): radians; active rotation of column vectors in a right-handed
// frame; R_x(θ), R_y(θ), R_z(θ) are the elementary rotations by θ counter-clockwise about the
// coordinate axes (right-hand rule):
//   R_x(θ) = [1 0 0; 0 c −s; 0 s c],  R_y(θ) = [c 0 s; 0 1 0; −s 0 c],  R_z(θ) = [c −s 0; s c 0; 0 0 1]
// with unit quaternions (cos(θ/2), sin(θ/2)·e_axis). M1·M0 and q1·q0 apply M0 / q0 first.
//
// What a sequence means. A sequence names three axes (a0, a1, a2) and a Frame; the angles
// (θ0, θ1, θ2) are given in SEQUENCE ORDER: θi is the angle about the i-th named axis.
// - Extrinsic ("fixed angles"): rotate about the fixed world axis a0 by θ0 first, then about the
//   fixed a1 by θ1, then about the fixed a2 by θ2:
//       R = R_a2(θ2) · R_a1(θ1) · R_a0(θ0).
// - Intrinsic ("Euler angles", rotating axes): rotate about a0 by θ0, then about the rotated
//   (body) a1 by θ1, then about the twice-rotated a2 by θ2:
//       R = R_a0(θ0) · R_a1(θ1) · R_a2(θ2).
//   (Rotating about the moved axis R0·e_a1 is R0·R_a1·R0ᵀ, and composing it after R0 gives
//   R0·R_a1: each body rotation multiplies on the right.)
// Hence extrinsic (a0, a1, a2) with (θ0, θ1, θ2) IS intrinsic (a2, a1, a0) with (θ2, θ1, θ0) — the
// seed's slide 17, "x-y-z Euler angles = z-y-x fixed angles". orient makes this hold BY
// CONSTRUCTION: every extrinsic conversion below is the intrinsic one called with the reversed
// sequence and the reversed angle order (see reversed()), so the two can never disagree.
//
// Beware the naming trap this creates: some texts (the seed's slide 20 among them) name fixed
// angles in the order the matrices are WRITTEN (z-y-x fixed = R_z·R_y·R_x), which in orient's
// naming, where fixed angles are named in the order they are APPLIED, is extrinsic x-y-z.
// euler_test.cpp checks the seed's examples under both readings.
//
// Tait–Bryan sequences use three different axes (xyz, xzy, yxz, yzx, zxy, zyx); proper Euler
// sequences repeat the first axis last (xyx, xzx, yxy, yzy, zxz, zyz).
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include <orient/checked.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>
#include <orient/scalar.hpp>
#include <orient/vec3.hpp>

namespace orient {

/// A coordinate axis. The underlying values 0, 1, 2 are the row/column indices of the axis.
enum class Axis { x = 0, y = 1, z = 2 };

/// Whether the axes of a sequence are fixed (world) or move with the body.
enum class Frame {
  intrinsic,  ///< rotating (body) axes: "Euler angles"; R = R_a0(θ0)·R_a1(θ1)·R_a2(θ2)
  extrinsic,  ///< fixed (world) axes: "fixed angles"; R = R_a2(θ2)·R_a1(θ1)·R_a0(θ0)
};

/// Index 0, 1, 2 of an axis.
constexpr int axis_index(Axis a) { return static_cast<int>(a); }

/// 'x', 'y' or 'z'.
constexpr char axis_name(Axis a) { return a == Axis::x ? 'x' : (a == Axis::y ? 'y' : 'z'); }

/// An axis sequence (first, second, third) and the frame its axes are taken in. The angles that
/// go with it are in the same order: angle i is about the i-th axis of the sequence.
/// Valid sequences (is_valid) have second ≠ first and third ≠ second: the 6 Tait–Bryan
/// (three distinct axes) and the 6 proper Euler (third == first) sequences, in each frame.
struct EulerSequence {
  Axis first, second, third;
  Frame frame;

  static constexpr EulerSequence intrinsic(Axis a0, Axis a1, Axis a2) { return {a0, a1, a2, Frame::intrinsic}; }
  static constexpr EulerSequence extrinsic(Axis a0, Axis a1, Axis a2) { return {a0, a1, a2, Frame::extrinsic}; }

  friend constexpr bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

/// One of the 24 conventions: consecutive axes differ.
constexpr bool is_valid(const EulerSequence& s) { return s.first != s.second && s.second != s.third; }

/// Three distinct axes (xyz, xzy, yxz, yzx, zxy, zyx).
constexpr bool is_tait_bryan(const EulerSequence& s) { return is_valid(s) && s.first != s.third; }

/// First axis repeated last (xyx, xzx, yxy, yzy, zxz, zyz).
constexpr bool is_proper_euler(const EulerSequence& s) { return is_valid(s) && s.first == s.third; }

/// The same rotations described in the other frame: axes in reverse order, the other Frame.
/// matrix_from_euler(reversed(s), reversed(θ)) == matrix_from_euler(s, θ) exactly (it is how the
/// extrinsic conversions are implemented). reversed(reversed(s)) == s.
constexpr EulerSequence reversed(const EulerSequence& s) {
  return {s.third, s.second, s.first, s.frame == Frame::intrinsic ? Frame::extrinsic : Frame::intrinsic};
}

/// All 24 conventions: the 6 Tait–Bryan then the 6 proper Euler sequences, intrinsic first.
inline constexpr std::array<EulerSequence, 24> all_euler_sequences = [] {
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  constexpr std::array<std::array<Axis, 3>, 12> axes{{{X, Y, Z}, {X, Z, Y}, {Y, X, Z}, {Y, Z, X}, {Z, X, Y}, {Z, Y, X},
                                                      {X, Y, X}, {X, Z, X}, {Y, X, Y}, {Y, Z, Y}, {Z, X, Z}, {Z, Y, Z}}};
  std::array<EulerSequence, 24> r{};
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t i = 0; i < 12; ++i)
      r[12 * f + i] = {axes[i][0], axes[i][1], axes[i][2], f == 0 ? Frame::intrinsic : Frame::extrinsic};
  return r;
}();

namespace detail {
inline constexpr std::array<std::string_view, 24> euler_sequence_names{
    "intrinsic xyz", "intrinsic xzy", "intrinsic yxz", "intrinsic yzx", "intrinsic zxy", "intrinsic zyx",
    "intrinsic xyx", "intrinsic xzx", "intrinsic yxy", "intrinsic yzy", "intrinsic zxz", "intrinsic zyz",
    "extrinsic xyz", "extrinsic xzy", "extrinsic yxz", "extrinsic yzx", "extrinsic zxy", "extrinsic zyx",
    "extrinsic xyx", "extrinsic xzx", "extrinsic yxy", "extrinsic yzy", "extrinsic zxz", "extrinsic zyz"};
}  // namespace detail

/// "intrinsic zyx", "extrinsic xyx", ...; "invalid" for a sequence that is not one of the 24.
constexpr std::string_view name(const EulerSequence& s) {
  for (std::size_t i = 0; i < all_euler_sequences.size(); ++i)
    if (all_euler_sequences[i] == s) return detail::euler_sequence_names[i];
  return "invalid";
}

/// Three angles in radians, in sequence order: a[i] is the angle about the i-th axis of the
/// EulerSequence they are used with.
template <class T>
struct EulerAngles {
  std::array<T, 3> a{};

  const T& operator[](std::size_t i) const { return a[i]; }
  T& operator[](std::size_t i) { return a[i]; }
  friend bool operator==(const EulerAngles& p, const EulerAngles& q) { return p.a == q.a; }
  friend bool operator!=(const EulerAngles& p, const EulerAngles& q) { return !(p == q); }
};

/// (θ2, θ1, θ0): the angles to use with reversed(sequence).
template <class T>
inline EulerAngles<T> reversed(const EulerAngles<T>& e) {
  return {{e.a[2], e.a[1], e.a[0]}};
}

/// The result of decomposing a rotation: the canonical angles, and whether the rotation is at
/// gimbal lock (the middle angle aligns the first and third axes, so only their sum or
/// difference is determined and the documented choice below was made).
template <class T>
struct EulerDecomposition {
  EulerAngles<T> angles;
  bool gimbal_lock = false;
};

/// The decomposition reports gimbal lock when the quantity that measures the distance from
/// lock — |cos θ1| for Tait–Bryan, |sin θ1| for proper Euler, read off the matrix as a scaled
/// hypot of two entries — is ≤ 8·ε.
/// Why 8: the nearest T to π/2 is off by at most half an ulp, so even an exactly-specified lock
/// has |cos θ1| up to ε/2 (≈ 0.37ε in float, 0.28ε in double), and |sin(fl(π))| ≤ ε likewise;
/// the entries of a matrix built from angles or from a unit quaternion carry absolute errors of
/// a few ε. 8ε therefore flags every rotation that is within rounding of exact lock, and flags
/// nothing that is measurably (more than a few ε) away from it.
/// What the choice costs: when flagged, the dropped angle is replaced by 0, which moves the
/// rotation by at most 2·|cos θ1|·|sin(θ2/2)| ≤ 2·8ε = 16ε radians (the body axis a2 is within
/// |cos θ1| radians of ±a0, and two rotations by the same angle about axes δ apart differ by
/// 2·|sin(θ/2)|·δ), i.e. no more than the rounding error the matrix already had, to a small
/// factor. Away from lock the algorithm below is accurate anyway, so nothing hinges on the
/// exact value.
template <class T>
inline T gimbal_lock_tolerance() {
  return T(T(8) * eps<T>());
}

namespace detail {

template <class T>
inline Quat<T> axis_quat(Axis axis, const T& angle) {
  const T h = T(angle / T(2));
  const T c = math::cos(h), s = math::sin(h);
  switch (axis) {
    case Axis::x: return {c, s, T(0), T(0)};
    case Axis::y: return {c, T(0), s, T(0)};
    case Axis::z: break;
  }
  return {c, T(0), T(0), s};
}

template <class T>
inline Mat3<T> axis_matrix(Axis axis, const T& angle) {
  const T c = math::cos(angle), s = math::sin(angle);
  const T o(0), l(1);
  switch (axis) {
    case Axis::x: return Mat3<T>::from_rows({l, o, o}, {o, c, T(-s)}, {o, s, c});
    case Axis::y: return Mat3<T>::from_rows({c, o, s}, {o, l, o}, {T(-s), o, c});
    case Axis::z: break;
  }
  return Mat3<T>::from_rows({c, T(-s), o}, {s, c, o}, {o, o, l});
}

template <class T>
inline bool isfinite(const EulerAngles<T>& e) {
  return math::isfinite(e.a[0]) && math::isfinite(e.a[1]) && math::isfinite(e.a[2]);
}

template <class T>
inline EulerDecomposition<T> nan_decomposition() {
  const T nan = std::numeric_limits<T>::quiet_NaN();
  return {{{nan, nan, nan}}, false};
}

/// hypot(x, y) without overflow or underflow (the scaled norm of vec3.hpp).
template <class T>
inline T scaled_hypot(const T& x, const T& y) {
  return norm(Vec3<T>{x, y, T(0)});
}

/// Decomposition for an intrinsic sequence (the extrinsic one is reduced to this).
///
/// Reduction to x-y-z / x-y-x. Let (i, j) be the first two axes and k the remaining one, and
/// s = +1 if (i, j, k) is a cyclic (even) permutation of (x, y, z), −1 otherwise. The signed
/// permutation P with P·e_x = e_i, P·e_y = e_j, P·e_z = s·e_k has det = sign(i,j,k)·s = +1, so
/// it is a rotation, and Pᵀ·R_i(θ)·P = R_x(θ), Pᵀ·R_j(θ)·P = R_y(θ), Pᵀ·R_k(θ)·P = R_z(s·θ).
/// Hence M' = Pᵀ·M·P, i.e. M'[a][b] = σa·σb·M[perm a][perm b] with perm = (i, j, k) and
/// σ = (1, 1, s) (exact: only signs change), is
///   Tait–Bryan i-j-k:  M' = R_x(θ0)·R_y(θ1)·R_z(s·θ2)
///   proper i-j-i:      M' = R_x(θ0)·R_y(θ1)·R_x(θ2)
///
/// For M' = R_x(a)·R_y(b)·R_z(c) (c = s·θ2):
///   M' = [ cb·cc            −cb·sc             sb    ]
///        [ ca·sc + sa·sb·cc  ca·cc − sa·sb·sc  −sa·cb ]
///        [ sa·sc − ca·sb·cc  sa·cc + ca·sb·sc   ca·cb ]
///   b = atan2(m'02, hypot(m'00, m'01))          ∈ [−π/2, π/2]
///   a = atan2(−m'12, m'22)
///   c = atan2(ca·m'10 + sa·m'20, ca·m'11 + sa·m'21)   (= atan2(sc, cc) for any a: rows 1–2
///       of R_x(−a)·M')
/// For M' = R_x(a)·R_y(b)·R_x(c):
///   M' = [ cb       sb·sc              sb·cc            ]
///        [ sa·sb    ca·cc − sa·cb·sc   −ca·sc − sa·cb·cc ]
///        [ −ca·sb   sa·cc + ca·cb·sc   −sa·sc + ca·cb·cc ]
///   b = atan2(hypot(m'10, m'20), m'00)          ∈ [0, π]
///   a = atan2(m'10, −m'20)
///   c = atan2(−(ca·m'12 + sa·m'22), ca·m'11 + sa·m'21)
/// Computing c from the computed a (rather than from its own pair of entries) keeps the
/// product consistent: whatever error a has near lock, c compensates it, so the angles
/// reproduce M' to rounding everywhere; the two-argument forms have no acos/asin loss anywhere.
/// Lock: the first angle absorbs the whole rotation about the aligned axes and c = 0:
///   a = atan2(m'21, m'11)
/// (at cb = 0, resp. sb = 0: m'11 = cos(a ± c), m'21 = sin(a ± c)).
template <class T>
inline EulerDecomposition<T> euler_from_matrix_intrinsic(const EulerSequence& seq, const Mat3<T>& m) {
  const int i = axis_index(seq.first), j = axis_index(seq.second), k = 3 - i - j;
  const bool even = (j - i + 3) % 3 == 1;
  const std::array<int, 3> perm{i, j, k};
  const std::array<bool, 3> negate{false, false, !even};
  Mat3<T> p;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const T v = m(perm[static_cast<std::size_t>(r)], perm[static_cast<std::size_t>(c)]);
      p(r, c) = negate[static_cast<std::size_t>(r)] != negate[static_cast<std::size_t>(c)] ? T(-v) : v;
    }

  EulerDecomposition<T> d;
  T a, b, c;
  if (is_tait_bryan(seq)) {
    const T cos_b = scaled_hypot(p(1, 2), p(2, 2));
    d.gimbal_lock = cos_b <= gimbal_lock_tolerance<T>();
    b = math::atan2(p(0, 2), scaled_hypot(p(0, 0), p(0, 1)));
    if (d.gimbal_lock) {
      a = math::atan2(p(2, 1), p(1, 1));
      c = T(0);
    } else {
      a = math::atan2(T(-p(1, 2)), p(2, 2));
      const T ca = math::cos(a), sa = math::sin(a);
      c = math::atan2(T(ca * p(1, 0) + sa * p(2, 0)), T(ca * p(1, 1) + sa * p(2, 1)));
      if (!even) c = T(-c);
    }
  } else {
    const T sin_b = scaled_hypot(p(1, 0), p(2, 0));
    d.gimbal_lock = sin_b <= gimbal_lock_tolerance<T>();
    b = math::atan2(sin_b, p(0, 0));
    if (d.gimbal_lock) {
      a = math::atan2(p(2, 1), p(1, 1));
      c = T(0);
    } else {
      a = math::atan2(p(1, 0), T(-p(2, 0)));
      const T ca = math::cos(a), sa = math::sin(a);
      c = math::atan2(T(-(ca * p(1, 2) + sa * p(2, 2))), T(ca * p(1, 1) + sa * p(2, 1)));
    }
  }
  // atan2 returns [−π, π]; wrap_angle maps −π (from a −0 or a negated c) to π, everything else
  // in (−π, π] unchanged (remainder is exact there). c = 0 at lock is kept as an exact +0.
  d.angles = {{wrap_angle(a), b, d.gimbal_lock ? T(0) : wrap_angle(c)}};
  return d;
}

}  // namespace detail

/// The rotation matrix of the angles (θ0, θ1, θ2) in the convention `seq`:
///   intrinsic (a0, a1, a2):  R = R_a0(θ0)·R_a1(θ1)·R_a2(θ2)
///   extrinsic (a0, a1, a2):  R = R_a2(θ2)·R_a1(θ1)·R_a0(θ0)   (computed as intrinsic reversed)
/// evaluated as the product of the three elementary matrices (each entry a short sum of
/// products of sines and cosines: error a few ε). Agrees with matrix_from_quat(quat_from_euler)
/// to rounding. Any angles are accepted (no range restriction; θ and θ + 2π give the same
/// matrix up to the rounding of the larger argument). Any three axes are accepted (even an
/// invalid sequence such as x-x-y is a well-defined product). Defined result for bad input:
/// a non-finite angle gives an all-NaN matrix (matrix_from_euler_checked reports it).
template <class T>
inline Mat3<T> matrix_from_euler(const EulerSequence& seq, const EulerAngles<T>& angles) {
  if (seq.frame == Frame::extrinsic) return matrix_from_euler(reversed(seq), reversed(angles));
  if (!detail::isfinite(angles)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return Mat3<T>::from_rows({nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan});
  }
  return detail::axis_matrix(seq.first, angles.a[0]) * detail::axis_matrix(seq.second, angles.a[1]) *
         detail::axis_matrix(seq.third, angles.a[2]);
}

/// The unit quaternion of the angles in the convention `seq`, the product of the three axis
/// quaternions q_a(θ) = (cos(θ/2), sin(θ/2)·e_a) in the same order as the matrices:
///   intrinsic (a0, a1, a2):  q = q_a0(θ0)·q_a1(θ1)·q_a2(θ2)
///   extrinsic (a0, a1, a2):  q = q_a2(θ2)·q_a1(θ1)·q_a0(θ0)   (computed as intrinsic reversed)
/// The sign is that of the product (not canonical: θ0 + 2π gives −q). |q| = 1 to a few ε.
/// Defined result for bad input: a non-finite angle gives an all-NaN quaternion.
template <class T>
inline Quat<T> quat_from_euler(const EulerSequence& seq, const EulerAngles<T>& angles) {
  if (seq.frame == Frame::extrinsic) return quat_from_euler(reversed(seq), reversed(angles));
  if (!detail::isfinite(angles)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  return detail::axis_quat(seq.first, angles.a[0]) * detail::axis_quat(seq.second, angles.a[1]) *
         detail::axis_quat(seq.third, angles.a[2]);
}

/// matrix_from_euler, or Error::non_finite for a non-finite angle.
template <class T>
inline Checked<Mat3<T>> matrix_from_euler_checked(const EulerSequence& seq, const EulerAngles<T>& angles) {
  if (!detail::isfinite(angles)) return Error::non_finite;
  return matrix_from_euler(seq, angles);
}

/// quat_from_euler, or Error::non_finite for a non-finite angle.
template <class T>
inline Checked<Quat<T>> quat_from_euler_checked(const EulerSequence& seq, const EulerAngles<T>& angles) {
  if (!detail::isfinite(angles)) return Error::non_finite;
  return quat_from_euler(seq, angles);
}

/// The canonical Euler angles of the rotation matrix m in the convention `seq`, such that
/// matrix_from_euler(seq, result.angles) reproduces m to rounding (the algorithm and its
/// formulas are in detail::euler_from_matrix_intrinsic above: a signed axis permutation maps
/// every sequence to x-y-z or x-y-x, then two-argument arctangents with the third angle
/// compensated from the first).
/// Canonical ranges (angles in sequence order):
///   Tait–Bryan:   θ0, θ2 ∈ (−π, π],  θ1 ∈ [−π/2, π/2]
///   proper Euler: θ0, θ2 ∈ (−π, π],  θ1 ∈ [0, π]
/// Away from lock the canonical angles are unique. Their conditioning is 1/|cos θ1| (Tait–Bryan)
/// or 1/|sin θ1| (proper): an ε-perturbation of m moves θ0 and θ2 by about ε/|cos θ1|, which is
/// the nature of Euler angles, not an artefact of the algorithm; the REPRODUCED rotation is
/// accurate to a few ε everywhere, including near lock.
/// Gimbal lock (|cos θ1|, resp. |sin θ1|, ≤ gimbal_lock_tolerance, which see): gimbal_lock is
/// set, and of the two angles only their sum or difference is determined. The documented
/// choice: for an intrinsic sequence the third angle θ2 is 0 and the first θ0 carries the whole
/// rotation about the aligned axes; for an extrinsic sequence the same choice in extrinsic
/// order — the FIRST extrinsic angle θ0 (the one applied first) is 0 and θ2 carries the
/// rotation (the extrinsic result is the reversed intrinsic one).
/// Extrinsic sequences: euler_from_matrix(seq, m) = reversed(euler_from_matrix(reversed(seq), m)).
/// Defined result for bad input:
///   - a non-finite m gives NaN angles and gimbal_lock = false;
///   - an invalid sequence (is_valid false) gives NaN angles and gimbal_lock = false;
///   - a non-orthonormal m gives the formula's angles: finite, in the canonical ranges, but
///     not meaningful (they are not the nearest rotation's angles). A positive multiple s·R of a
///     rotation gives R's angles (every formula is a ratio), except that the lock test compares
///     an absolute quantity with the tolerance;
///   - a reflection gives the formula's angles, a rotation that is not m.
/// euler_from_matrix_checked rejects non-finite, non-orthonormal and reflecting matrices.
template <class T>
inline EulerDecomposition<T> euler_from_matrix(const EulerSequence& seq, const Mat3<T>& m) {
  if (!is_valid(seq) || !isfinite(m)) return detail::nan_decomposition<T>();
  if (seq.frame == Frame::extrinsic) {
    EulerDecomposition<T> d = detail::euler_from_matrix_intrinsic(reversed(seq), m);
    d.angles = reversed(d.angles);
    return d;
  }
  return detail::euler_from_matrix_intrinsic(seq, m);
}

/// The canonical Euler angles of the rotation q: euler_from_matrix(seq, matrix_from_quat(q)).
/// Any nonzero finite q is accepted: matrix_from_quat gives the rotation of normalized(q), so a
/// non-unit q needs no normalization first; q and −q give the same angles. Defined result for
/// bad input: q = 0 or a non-finite q gives NaN angles (matrix_from_quat returns a NaN matrix).
template <class T>
inline EulerDecomposition<T> euler_from_quat(const EulerSequence& seq, const Quat<T>& q) {
  return euler_from_matrix(seq, matrix_from_quat(q));
}

/// euler_from_matrix, or an error for a non-finite (non_finite), non-orthonormal
/// (not_orthogonal, beyond orthogonality_tolerance) or reflecting (reflection) matrix, as
/// rotation_checked decides. The sequence must be valid (there is no error code for it; an
/// invalid one gives NaN angles as in the plain form).
template <class T>
inline Checked<EulerDecomposition<T>> euler_from_matrix_checked(const EulerSequence& seq, const Mat3<T>& m) {
  const Checked<Mat3<T>> r = rotation_checked(m);
  if (!r) return r.error();
  return euler_from_matrix(seq, m);
}

/// euler_from_quat, or an error for a non-finite (non_finite) or zero (zero_norm) q. A non-unit
/// nonzero q is not an error: it is the rotation of normalized(q) (see euler_from_quat).
template <class T>
inline Checked<EulerDecomposition<T>> euler_from_quat_checked(const EulerSequence& seq, const Quat<T>& q) {
  if (!isfinite(q)) return Error::non_finite;
  if (detail::max_abs(q) == T(0)) return Error::zero_norm;
  return euler_from_quat(seq, q);
}

/// Componentwise linear interpolation of the angles, (1 − t)·θ0ᵢ + t·θ1ᵢ (exact at t = 0 and
/// t = 1; no wrapping). This is what "interpolating Euler angles" does, kept to show that it
/// does NOT interpolate rotations: the path it traces is not the shortest arc, its speed is not
/// constant, it depends on the convention, and its midpoint is in general not the halfway
/// rotation (the seed's slide 18; euler_test.cpp measures by how much). Use slerp on
/// quaternions to interpolate rotations. `seq` does not enter the arithmetic; it is taken so
/// that the convention the angles belong to is stated at the call.
template <class T>
inline EulerAngles<T> euler_lerp([[maybe_unused]] const EulerSequence& seq, const EulerAngles<T>& angles0,
                                 const EulerAngles<T>& angles1, const T& t) {
  const T u = T(T(1) - t);
  EulerAngles<T> r;
  for (std::size_t i = 0; i < 3; ++i) r.a[i] = T(u * angles0.a[i] + t * angles1.a[i]);
  return r;
}

}  // namespace orient
