// Tests of orient/euler.hpp, for every scalar type and all 24 conventions.
#include <orient/euler.hpp>

#include <array>
#include <cstdlib>
#include <string>
#include <vector>

#include <orient/axis_angle.hpp>

#include "test_support.hpp"

namespace orient::test {
namespace {

// ---- the sequence vocabulary is usable at compile time --------------------------------------
constexpr EulerSequence intrinsic_zyx = EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x);
constexpr EulerSequence extrinsic_xyz = EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z);
static_assert(name(intrinsic_zyx) == "intrinsic zyx");
static_assert(name(extrinsic_xyz) == "extrinsic xyz");
static_assert(name(EulerSequence::extrinsic(Axis::z, Axis::x, Axis::z)) == "extrinsic zxz");
static_assert(name(EulerSequence::intrinsic(Axis::x, Axis::x, Axis::y)) == "invalid");
static_assert(reversed(intrinsic_zyx) == extrinsic_xyz);
static_assert(reversed(reversed(intrinsic_zyx)) == intrinsic_zyx);
static_assert(is_tait_bryan(intrinsic_zyx) && !is_proper_euler(intrinsic_zyx));
static_assert(is_proper_euler(EulerSequence::intrinsic(Axis::y, Axis::z, Axis::y)));
static_assert(!is_valid(EulerSequence::intrinsic(Axis::x, Axis::y, Axis::y)));
static_assert(all_euler_sequences.size() == 24);

TEST(EulerSequenceTest, AllTwentyFourConventionsAreDistinctValidAndNamed) {
  int tait_bryan = 0, intrinsic = 0;
  for (std::size_t i = 0; i < all_euler_sequences.size(); ++i) {
    const EulerSequence s = all_euler_sequences[i];
    EXPECT_TRUE(is_valid(s));
    tait_bryan += is_tait_bryan(s) ? 1 : 0;
    intrinsic += s.frame == Frame::intrinsic ? 1 : 0;
    const std::string expected = std::string(s.frame == Frame::intrinsic ? "intrinsic " : "extrinsic ") +
                                 axis_name(s.first) + axis_name(s.second) + axis_name(s.third);
    EXPECT_EQ(name(s), expected);
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(all_euler_sequences[j] == s) << name(s);
    // reversed() maps the set onto itself.
    bool found = false;
    for (const EulerSequence& t : all_euler_sequences) found = found || t == reversed(s);
    EXPECT_TRUE(found) << name(s);
  }
  EXPECT_EQ(tait_bryan, 12);
  EXPECT_EQ(intrinsic, 12);
}

template <class T>
class EulerTest : public ::testing::Test {};
TYPED_TEST_SUITE(EulerTest, ScalarTypes, ScalarNames);

// ---- independent references: elementary rotations written out by hand -----------------------
template <class T>
Mat3<T> Rx(const T& t) {
  const T c = math::cos(t), s = math::sin(t);
  return Mat3<T>::from_rows({T(1), T(0), T(0)}, {T(0), c, T(-s)}, {T(0), s, c});
}
template <class T>
Mat3<T> Ry(const T& t) {
  const T c = math::cos(t), s = math::sin(t);
  return Mat3<T>::from_rows({c, T(0), s}, {T(0), T(1), T(0)}, {T(-s), T(0), c});
}
template <class T>
Mat3<T> Rz(const T& t) {
  const T c = math::cos(t), s = math::sin(t);
  return Mat3<T>::from_rows({c, T(-s), T(0)}, {s, c, T(0)}, {T(0), T(0), T(1)});
}
template <class T>
Mat3<T> R(Axis a, const T& t) {
  return a == Axis::x ? Rx(t) : (a == Axis::y ? Ry(t) : Rz(t));
}
template <class T>
Vec3<T> unit(Axis a) {
  Vec3<T> v{T(0), T(0), T(0)};
  v[axis_index(a)] = T(1);
  return v;
}
/// The axis quaternion by way of axis_angle.hpp (not euler.hpp's own helper).
template <class T>
Quat<T> Q(Axis a, const T& t) {
  return quat_from_axis_angle(unit<T>(a), t);
}

template <class T>
EulerAngles<T> angles(double a0, double a1, double a2) {
  return {{T(a0), T(a1), T(a2)}};
}
template <class T>
EulerAngles<T> degrees(double a0, double a1, double a2) {
  return {{deg<T>(a0), deg<T>(a1), deg<T>(a2)}};
}

using orient::test::hex;
template <class T>
std::string hex(const EulerAngles<T>& e) {
  return "(" + orient::test::hex(e[0]) + ", " + orient::test::hex(e[1]) + ", " + orient::test::hex(e[2]) + ")";
}

using orient::test::near;
/// Angles equal componentwise within tol, compared modulo 2π (so π and −π + tiny are close).
template <class T>
::testing::AssertionResult near(const EulerAngles<T>& got, const EulerAngles<T>& want, const T& tol) {
  T err(0);
  for (std::size_t i = 0; i < 3; ++i) err = math::max(err, math::abs(wrap_angle(T(got[i] - want[i]))));
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << hex(got) << " want " << hex(want) << " max|err| "
                                       << orient::test::hex(err) << " > tol " << orient::test::hex(tol);
}

/// The canonical ranges of euler_from_matrix.
template <class T>
::testing::AssertionResult in_canonical_range(const EulerSequence& s, const EulerAngles<T>& e) {
  const T p = pi<T>(), h = T(pi<T>() / T(2));
  const bool outer = e[0] > -p && e[0] <= p && e[2] > -p && e[2] <= p;
  const bool middle = is_tait_bryan(s) ? (e[1] >= -h && e[1] <= h) : (e[1] >= T(0) && e[1] <= p);
  if (outer && middle) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << name(s) << ": " << hex(e) << " outside the canonical ranges";
}

/// The hand-built product that defines the convention (euler.hpp's doc comment):
/// intrinsic R_a0·R_a1·R_a2, extrinsic R_a2·R_a1·R_a0.
template <class T>
Mat3<T> reference_matrix(const EulerSequence& s, const EulerAngles<T>& e) {
  const Mat3<T> m0 = R(s.first, e[0]), m1 = R(s.second, e[1]), m2 = R(s.third, e[2]);
  return s.frame == Frame::intrinsic ? m0 * m1 * m2 : m2 * m1 * m0;
}
template <class T>
Quat<T> reference_quat(const EulerSequence& s, const EulerAngles<T>& e) {
  const Quat<T> q0 = Q(s.first, e[0]), q1 = Q(s.second, e[1]), q2 = Q(s.third, e[2]);
  return s.frame == Frame::intrinsic ? q0 * q1 * q2 : q2 * q1 * q0;
}

/// Generic angle triples inside the canonical ranges, away from the ±π seam of the outer angles
/// and from gimbal lock (|cos θ1| resp. |sin θ1| ≥ 0.14 for all of them).
template <class T>
std::vector<EulerAngles<T>> generic_angles(const EulerSequence& s) {
  if (is_tait_bryan(s))
    return {angles<T>(0.3, -0.7, 1.1), angles<T>(-2.5, 1.2, -0.4), angles<T>(2.9, -1.3, 3.0),
            angles<T>(-1.0, 0.05, 2.0), angles<T>(0.0, 0.0, 0.0)};
  return {angles<T>(0.3, 0.7, 1.1), angles<T>(-2.5, 2.2, -0.4), angles<T>(2.9, 0.4, 3.0), angles<T>(-1.0, 3.0, 2.0),
          angles<T>(1.5, 1.5707, -3.0)};
}

/// |cos θ1| (Tait–Bryan) or |sin θ1| (proper): the conditioning of the angles. An ε-perturbation
/// of the matrix moves the outer angles by about ε divided by this.
template <class T>
T lock_distance(const EulerSequence& s, const EulerAngles<T>& e) {
  return math::abs(is_tait_bryan(s) ? math::cos(e[1]) : math::sin(e[1]));
}

/// Generic rotations: two arbitrary ones, one 2·10⁻³ rad from the identity (a gimbal-lock
/// neighbourhood for the proper sequences) and one within 10⁻³ of a half turn.
template <class T>
std::vector<Quat<T>> generic_rotations() {
  return {normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}), normalized(Quat<T>{T(-0.1), T(0.9), T(0.3), T(-0.4)}),
          normalized(Quat<T>{T(1), T(1e-3), T(-2e-3), T(5e-4)}), normalized(Quat<T>{T(1e-3), T(0.6), T(-0.8), T(0.01)})};
}

// ---- (1) round trips, matrix/quaternion agreement, intrinsic = reversed extrinsic -------------

TYPED_TEST(EulerTest, AnglesToRotationToAnglesRoundTrip) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    for (const EulerAngles<T>& e : generic_angles<T>(s)) {
      // The matrix has entry errors of a few ε; the recovered angles carry them amplified by the
      // conditioning 1/lock_distance (≤ 1/0.14 here). Observed: ≤ 2ε/lock_distance in all four
      // types (the quaternion path is the worse one); 4ε/lock_distance + 2ε (the middle angle's
      // own rounding) leaves a factor 2.
      const T tol = T(ulps<T>(4) / lock_distance(s, e) + ulps<T>(2));
      const Mat3<T> m = matrix_from_euler(s, e);
      const EulerDecomposition<T> d = euler_from_matrix(s, m);
      EXPECT_FALSE(d.gimbal_lock) << name(s);
      EXPECT_TRUE(in_canonical_range(s, d.angles));
      EXPECT_TRUE(near(d.angles, e, tol)) << name(s);
      const EulerDecomposition<T> dq = euler_from_quat(s, quat_from_euler(s, e));
      EXPECT_FALSE(dq.gimbal_lock) << name(s);
      EXPECT_TRUE(in_canonical_range(s, dq.angles));
      EXPECT_TRUE(near(dq.angles, e, tol)) << name(s);
    }
  }
}

TYPED_TEST(EulerTest, RotationToAnglesToRotationRoundTrip) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    for (const Quat<T>& q : generic_rotations<T>()) {
      const Mat3<T> m = matrix_from_quat(q);
      const EulerDecomposition<T> d = euler_from_matrix(s, m);
      EXPECT_TRUE(in_canonical_range(s, d.angles));
      // 8ε: the recovered angles reproduce the rotation to rounding (the compensated third
      // angle absorbs the ill-conditioning of the first); rebuilding is three rounded 3×3
      // products of entries ≤ 1. Observed ≤ 2.5ε.
      EXPECT_TRUE(near(matrix_from_euler(s, d.angles), m, ulps<T>(8))) << name(s);
      const EulerDecomposition<T> dq = euler_from_quat(s, q);
      EXPECT_EQ(dq.angles, d.angles) << name(s);  // euler_from_quat is euler_from_matrix(matrix_from_quat)
      // 8ε in rotation angle, for the same reasons (angle_between measures without
      // cancellation). Observed ≤ 3.4ε.
      EXPECT_TRUE(same_rotation(quat_from_euler(s, dq.angles), q, ulps<T>(8))) << name(s);
    }
  }
}

TYPED_TEST(EulerTest, MatrixAndQuaternionAgree) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    for (const EulerAngles<T>& e : generic_angles<T>(s)) {
      const Quat<T> q = quat_from_euler(s, e);
      // 4ε: three products of unit quaternions, each ~2ε in the norm.
      EXPECT_TRUE(near(norm(q), T(1), ulps<T>(4))) << name(s);
      // 4ε: both sides are a few rounded products of sines and cosines (entries ≤ 1).
      // Observed ≤ 2ε.
      EXPECT_TRUE(near(matrix_from_quat(q), matrix_from_euler(s, e), ulps<T>(4))) << name(s);
    }
  }
}

// Extrinsic (a0,a1,a2),(θ0,θ1,θ2) ≡ intrinsic (a2,a1,a0),(θ2,θ1,θ0): exact, by construction.
TYPED_TEST(EulerTest, IntrinsicIsReversedExtrinsic) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    if (s.frame != Frame::intrinsic) continue;
    const EulerSequence x = EulerSequence::extrinsic(s.third, s.second, s.first);
    EXPECT_EQ(x, reversed(s));
    for (const EulerAngles<T>& e : generic_angles<T>(s)) {
      const EulerAngles<T> r{{e[2], e[1], e[0]}};
      EXPECT_EQ(matrix_from_euler(s, e), matrix_from_euler(x, r)) << name(s);
      EXPECT_EQ(quat_from_euler(s, e), quat_from_euler(x, r)) << name(s);
      const Mat3<T> m = matrix_from_euler(s, e);
      EXPECT_EQ(euler_from_matrix(x, m).angles, reversed(euler_from_matrix(s, m).angles)) << name(s);
    }
  }
}

// ---- (2) each convention against its defining product ----------------------------------------

TYPED_TEST(EulerTest, EveryConventionIsItsDefiningProduct) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    for (const EulerAngles<T>& e : generic_angles<T>(s)) {
      // 4ε: the same three elementary matrices multiplied in the same order, so in practice
      // identical; the bound allows for a different association of the rounded products.
      EXPECT_TRUE(near(matrix_from_euler(s, e), reference_matrix(s, e), ulps<T>(4))) << name(s);
      // 8ε: quat_from_axis_angle normalizes the axis and halves the angle the same way; the
      // products round identically up to a few ε.
      EXPECT_TRUE(near(quat_from_euler(s, e), reference_quat(s, e), ulps<T>(8))) << name(s);
    }
  }
}

TYPED_TEST(EulerTest, ExplicitProducts) {
  using T = TypeParam;
  const T a(0.4), b(-1.1), c(2.3);
  const EulerAngles<T> e{{a, b, c}};
  // 4ε as above (the product is the same computation, possibly associated differently).
  const T tol = ulps<T>(4);
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z), e), Rx(a) * Ry(b) * Rz(c), tol));
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z), e), Rz(c) * Ry(b) * Rx(a), tol));
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::intrinsic(Axis::z, Axis::x, Axis::z), e), Rz(a) * Rx(b) * Rz(c), tol));
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::extrinsic(Axis::z, Axis::x, Axis::z), e), Rz(c) * Rx(b) * Rz(a), tol));
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::intrinsic(Axis::y, Axis::z, Axis::x), e), Ry(a) * Rz(b) * Rx(c), tol));
  // Elementary rotations by 90° move the axes as the right-hand rule says (exact up to the
  // rounding of cos(π/2) ≈ ε/2): R_x takes y to z, R_y takes z to x, R_z takes x to y.
  const T q = deg<T>(90);
  const Vec3<T> X{T(1), T(0), T(0)}, Y{T(0), T(1), T(0)}, Z{T(0), T(0), T(1)};
  const EulerAngles<T> only_first{{q, T(0), T(0)}};
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z), only_first) * Y, Z, ulps<T>(2)));
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::intrinsic(Axis::y, Axis::z, Axis::y), only_first) * Z, X, ulps<T>(2)));
  EXPECT_TRUE(near(matrix_from_euler(EulerSequence::intrinsic(Axis::z, Axis::y, Axis::x), only_first) * X, Y, ulps<T>(2)));
}

// The meaning of "intrinsic": rotate about a0, then about the MOVED a1, then the twice-moved a2,
// each step a rotation about a world-frame vector composed on the left. Built here with
// Rodrigues' formula about the current body axes, independently of any product formula.
// And "extrinsic": the same with the fixed world axes.
TYPED_TEST(EulerTest, IntrinsicRotatesAboutMovedAxesExtrinsicAboutFixedAxes) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    const std::array<Axis, 3> ax{s.first, s.second, s.third};
    for (const EulerAngles<T>& e : generic_angles<T>(s)) {
      Mat3<T> m = Mat3<T>::identity();
      for (std::size_t i = 0; i < 3; ++i) {
        const Vec3<T> axis = s.frame == Frame::intrinsic ? m * unit<T>(ax[i]) : unit<T>(ax[i]);
        m = matrix_from_axis_angle(axis, e[i]) * m;
      }
      // 24ε: three Rodrigues matrices about computed (rounded) axes and three products; each
      // step adds a few ε to entries ≤ 1.
      EXPECT_TRUE(near(matrix_from_euler(s, e), m, ulps<T>(24))) << name(s);
    }
  }
}

// ---- (3) gimbal lock ---------------------------------------------------------------------------

/// s = +1 if (first, second, remaining) is a cyclic permutation of (x, y, z), else −1.
inline int parity(const EulerSequence& s) {
  return (axis_index(s.second) - axis_index(s.first) + 3) % 3 == 1 ? 1 : -1;
}

/// The middle angles at which `s` is locked: ±π/2 (Tait–Bryan), 0 and π (proper).
template <class T>
std::array<T, 2> lock_middles(const EulerSequence& s) {
  if (is_tait_bryan(s)) return {T(pi<T>() / T(2)), T(-pi<T>() / T(2))};
  return {T(0), pi<T>()};
}

/// The decomposition euler.hpp documents at lock, computed from the input angles: for the
/// intrinsic form (b0, b1, b2) the first angle becomes b0 + k·b2 and the third 0, where
///   Tait–Bryan: R_x(b0)·R_y(±π/2)·R_z(s·b2) = R_x(b0 ± s·b2)·R_y(±π/2), so k = sin(b1)·s;
///   proper:     R_x(b0)·R_y(0 or π)·R_x(b2) = R_x(b0 ± b2)·R_y(b1),     so k = cos(b1);
/// an extrinsic sequence is decomposed as its reversed intrinsic one and the result reversed.
template <class T>
EulerAngles<T> expected_lock_angles(const EulerSequence& s, const EulerAngles<T>& e) {
  const EulerSequence is = s.frame == Frame::intrinsic ? s : reversed(s);
  const EulerAngles<T> ie = s.frame == Frame::intrinsic ? e : reversed(e);
  const T k = is_tait_bryan(is) ? T((ie[1] > T(0) ? 1 : -1) * parity(is)) : T(ie[1] < T(1) ? 1 : -1);
  const EulerAngles<T> r{{wrap_angle(T(ie[0] + k * ie[2])), ie[1], T(0)}};
  return s.frame == Frame::intrinsic ? r : reversed(r);
}

TYPED_TEST(EulerTest, ExactGimbalLock) {
  using T = TypeParam;
  // Outer angle pairs: one whose sum/difference stays in range, one that needs wrapping.
  const std::array<std::array<T, 2>, 2> outers{{{T(0.7), T(-1.9)}, {T(2.5), T(2.0)}}};
  for (const EulerSequence& s : all_euler_sequences) {
    for (const T& mid : lock_middles<T>(s)) {
      for (const std::array<T, 2>& o : outers) {
        const EulerAngles<T> e{{o[0], mid, o[1]}};
        const Mat3<T> m = matrix_from_euler(s, e);
        const EulerDecomposition<T> d = euler_from_matrix(s, m);
        EXPECT_TRUE(d.gimbal_lock) << name(s) << " middle " << hex(mid);
        // The documented choice: the third intrinsic angle, i.e. the first extrinsic one, is 0.
        EXPECT_EQ(d.angles[s.frame == Frame::intrinsic ? 2 : 0], T(0)) << name(s);
        EXPECT_TRUE(in_canonical_range(s, d.angles));
        // 8ε: the surviving angle is one atan2 of two entries with errors of a few ε; the
        // middle one is atan2 near ±π/2 (or 0, π) of such entries.
        EXPECT_TRUE(near(d.angles, expected_lock_angles(s, e), ulps<T>(8))) << name(s);
        // 8ε: at exact lock (|cos θ1| ≤ ε/2 from rounding π/2) dropping θ2 moves the rotation by
        // ≤ ε; the rebuild adds a few ε.
        EXPECT_TRUE(near(matrix_from_euler(s, d.angles), m, ulps<T>(8))) << name(s);
        // The same from the quaternion: matrix_from_quat's entries carry a few ε, still well
        // inside the 8ε lock tolerance.
        const Quat<T> q = quat_from_euler(s, e);
        const EulerDecomposition<T> dq = euler_from_quat(s, q);
        EXPECT_TRUE(dq.gimbal_lock) << name(s) << " middle " << hex(mid);
        EXPECT_EQ(dq.angles[s.frame == Frame::intrinsic ? 2 : 0], T(0)) << name(s);
        EXPECT_TRUE(same_rotation(quat_from_euler(s, dq.angles), q, ulps<T>(8))) << name(s);
      }
    }
  }
}

TYPED_TEST(EulerTest, SlightlyAwayFromLock) {
  using T = TypeParam;
  const T delta(1e-3);
  for (const EulerSequence& s : all_euler_sequences) {
    // Inside the canonical range, 10⁻³ from each lock value.
    const std::array<T, 2> mids = is_tait_bryan(s) ? std::array<T, 2>{T(pi<T>() / T(2) - delta), T(-pi<T>() / T(2) + delta)}
                                                   : std::array<T, 2>{delta, T(pi<T>() - delta)};
    for (const T& mid : mids) {
      const EulerAngles<T> e{{T(0.7), mid, T(-1.9)}};
      const Mat3<T> m = matrix_from_euler(s, e);
      const EulerDecomposition<T> d = euler_from_matrix(s, m);
      // |cos θ1| ≈ 10⁻³ ≫ 8ε in every type: not locked.
      EXPECT_FALSE(d.gimbal_lock) << name(s);
      EXPECT_TRUE(in_canonical_range(s, d.angles));
      // From the elementary product the angles come back exact to rounding, 4ε: near lock the
      // small entries (e.g. −sin θ0·cos θ1) are single products, without cancellation, so they
      // keep their relative accuracy and the conditioning 1/|cos θ1| = 1000 is not felt
      // (observed ≤ 1ε).
      EXPECT_TRUE(near(d.angles, e, ulps<T>(4))) << name(s);
      // The rotation is exact to rounding: 8ε (observed ≤ 1.5ε).
      EXPECT_TRUE(near(matrix_from_euler(s, d.angles), m, ulps<T>(8))) << name(s);
      // From a quaternion the small entries are differences like 2(yz − wx) with absolute
      // errors of ε, so the outer angles do feel the conditioning (observed ≤ 1.2ε·1000):
      // 4ε·1000; the rotation is still reproduced to 8ε.
      const Quat<T> q = quat_from_euler(s, e);
      const EulerDecomposition<T> dq = euler_from_quat(s, q);
      EXPECT_FALSE(dq.gimbal_lock) << name(s);
      EXPECT_TRUE(near(dq.angles, e, T(ulps<T>(4) / delta))) << name(s);
      EXPECT_TRUE(same_rotation(quat_from_euler(s, dq.angles), q, ulps<T>(8))) << name(s);
    }
  }
}

TYPED_TEST(EulerTest, WithinAFewUlpOfLock) {
  using T = TypeParam;
  for (const EulerSequence& s : all_euler_sequences) {
    for (const T& lock : lock_middles<T>(s)) {
      // k·ε on both sides of the lock value: from "rounding of the lock angle" (k ≤ 2, always
      // flagged), across the 8ε tolerance, to clearly unlocked (k = 64).
      for (int k : {-64, -16, -9, -8, -7, -4, -2, -1, 1, 2, 4, 7, 8, 9, 16, 64}) {
        const EulerAngles<T> e{{T(-2.2), T(lock + T(k) * eps<T>()), T(0.9)}};
        const Mat3<T> m = matrix_from_euler(s, e);
        const EulerDecomposition<T> d = euler_from_matrix(s, m);
        // Whichever branch is taken, the rotation is reproduced: at lock, dropping θ2 costs
        // ≤ 2·8ε (euler.hpp, gimbal_lock_tolerance); otherwise the compensated third angle
        // keeps the error at rounding. 16ε + 8ε of rounding.
        EXPECT_TRUE(near(matrix_from_euler(s, d.angles), m, ulps<T>(24))) << name(s) << " k " << k;
        const Quat<T> q = quat_from_euler(s, e);
        const EulerDecomposition<T> dq = euler_from_quat(s, q);
        EXPECT_TRUE(same_rotation(quat_from_euler(s, dq.angles), q, ulps<T>(24))) << name(s) << " k " << k;
        if (std::abs(k) <= 2) {
          EXPECT_TRUE(d.gimbal_lock) << name(s) << " k " << k;
          EXPECT_TRUE(dq.gimbal_lock) << name(s) << " k " << k;
        }
        if (std::abs(k) >= 16) {
          EXPECT_FALSE(d.gimbal_lock) << name(s) << " k " << k;
          EXPECT_FALSE(dq.gimbal_lock) << name(s) << " k " << k;
        }
      }
    }
  }
}

// Canonical ranges at the seam: atan2 returns −π for (−0, negative); the result is +π.
TYPED_TEST(EulerTest, MinusPiBecomesPi) {
  using T = TypeParam;
  const T o(0), mo(-0.0), l(1);
  // R_x(π) with +0 off the diagonal: for intrinsic xyz, θ0 = atan2(−m12, m22) = atan2(−0, −1).
  const Mat3<T> rx_pi = Mat3<T>::from_rows({l, o, o}, {o, T(-1), o}, {o, o, T(-1)});
  const EulerDecomposition<T> d = euler_from_matrix(EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z), rx_pi);
  EXPECT_EQ(d.angles[0], pi<T>());
  EXPECT_EQ(d.angles[1], T(0));
  EXPECT_EQ(d.angles[2], T(0));
  // R_z(π) with m10 = −0: the third angle is atan2(−0, −1) = −π before wrapping.
  const Mat3<T> rz_pi = Mat3<T>::from_rows({T(-1), o, o}, {mo, T(-1), o}, {o, o, l});
  const EulerDecomposition<T> dz = euler_from_matrix(EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z), rz_pi);
  EXPECT_EQ(dz.angles[0], T(0));
  EXPECT_EQ(dz.angles[2], pi<T>());
}

// ---- (4) the seed's worked examples ------------------------------------------------------------

// Slide 20: "Example with z-y-x fixed angles: (90, 90, 90) = (0, 90, 0)".
// It holds for R = R_z(90°)·R_y(90°)·R_x(90°), which in orient is intrinsic z-y-x, equivalently
// extrinsic x-y-z (x applied first): the slide names fixed angles in the order the matrices are
// written. In orient's naming, extrinsic z-y-x (z applied first) is R_x·R_y·R_z, for which the
// claim is false: there (90, 90, 90) = (0, 90, 180) (orient's lock choice: first extrinsic angle
// 0), a different rotation from (0, 90, 0) (they differ by a half turn about y's image).
TYPED_TEST(EulerTest, Slide20GimbalLockExample) {
  using T = TypeParam;
  const EulerAngles<T> all90 = degrees<T>(90, 90, 90), only_y = degrees<T>(0, 90, 0);
  // 8ε: products of sines and cosines of rounded multiples of π/2.
  const T tol = ulps<T>(8);
  for (const EulerSequence& s : {intrinsic_zyx, extrinsic_xyz}) {
    const Mat3<T> m = matrix_from_euler(s, all90);
    EXPECT_TRUE(near(m, Rz(deg<T>(90)) * Ry(deg<T>(90)) * Rx(deg<T>(90)), tol)) << name(s);
    EXPECT_TRUE(near(m, matrix_from_euler(s, only_y), tol)) << name(s);
    EXPECT_TRUE(near(m, Ry(deg<T>(90)), tol)) << name(s);
    // Decomposing gives exactly the slide's right-hand side: orient's lock choice.
    const EulerDecomposition<T> d = euler_from_matrix(s, m);
    EXPECT_TRUE(d.gimbal_lock);
    EXPECT_TRUE(near(d.angles, only_y, tol)) << name(s) << " " << hex(d.angles);
  }
  // orient's extrinsic z-y-x: not equal.
  const EulerSequence extrinsic_zyx = EulerSequence::extrinsic(Axis::z, Axis::y, Axis::x);
  const Mat3<T> m = matrix_from_euler(extrinsic_zyx, all90);
  EXPECT_TRUE(near(m, Rx(deg<T>(90)) * Ry(deg<T>(90)) * Rz(deg<T>(90)), tol));
  const Mat3<T> other = matrix_from_euler(extrinsic_zyx, only_y);
  EXPECT_TRUE(near(m(1, 1), T(-1), tol));  // y ↦ −y here, y ↦ y for (0, 90, 0)
  EXPECT_TRUE(near(other(1, 1), T(1), tol));
  const EulerDecomposition<T> d = euler_from_matrix(extrinsic_zyx, m);
  EXPECT_TRUE(d.gimbal_lock);
  EXPECT_TRUE(near(d.angles, degrees<T>(0, 90, 180), tol)) << hex(d.angles);
  EXPECT_TRUE(near(matrix_from_euler(extrinsic_zyx, degrees<T>(0, 90, 180)), m, tol));
}

// Slide 18: "Halfway between (0, 90, 0) & (90, 45, 90): lerp directly, get (45, 67.5, 45);
// desired result is (90, 22.5, 90)."
//
// In the convention of slide 20 (R = R_z(θ0)·R_y(θ1)·R_x(θ2), orient's intrinsic z-y-x):
// - the lerp is (45, 67.5, 45), as the slide says;
// - the true halfway rotation (the slerp midpoint) is (90, 67.5, 90), NOT (90, 22.5, 90). By
//   slide 20, (0, 90, 0) = (90, 90, 90), and R_z(90)·R_y(θ)·R_x(90) = [R_z(90)·R_y(θ−90)·R_z(−90)]·
//   R_z(90)·R_y(90)·R_x(90) is a one-parameter subgroup (about the fixed axis R_z(90)·y = −x)
//   times a fixed rotation, i.e. a geodesic: the rotations are 45° apart and the midpoint has
//   θ1 = 67.5°. The slide's (90, 22.5, 90) lies on the same geodesic but at θ1 = 22.5°, i.e.
//   22.5° BEYOND the end point (t = 1.5): 45° from the true midpoint, 67.5° from the start and
//   22.5° from the end. (22.5 = 90 − 67.5: plausibly a slip for 67.5.) The slide's lerp result is
//   17.13° from the true midpoint.
TYPED_TEST(EulerTest, Slide18EulerLerpIsNotHalfwayRotation) {
  using T = TypeParam;
  const EulerSequence s = intrinsic_zyx;
  const EulerAngles<T> e0 = degrees<T>(0, 90, 0), e1 = degrees<T>(90, 45, 90);
  const EulerAngles<T> lerp = euler_lerp(s, e0, e1, T(0.5));
  // 4ε: each component is ½·a + ½·b of rounded degree conversions (values ≤ 2).
  EXPECT_TRUE(near(lerp, degrees<T>(45, 67.5, 45), ulps<T>(4))) << hex(lerp);
  EXPECT_EQ(euler_lerp(s, e0, e1, T(0)), e0);
  EXPECT_EQ(euler_lerp(s, e0, e1, T(1)), e1);

  // The true halfway rotation: the slerp midpoint normalized(q0 + q1), with q1's sign chosen
  // so that q0·q1 ≥ 0 (the shorter arc).
  const Quat<T> q0 = quat_from_euler(s, e0);
  const Quat<T> q1_raw = quat_from_euler(s, e1);
  const Quat<T> q1 = dot(q0, q1_raw) < T(0) ? -q1_raw : q1_raw;
  const Quat<T> mid = normalized(q0 + q1);
  // 16ε in angle: a few quaternion products and angle_between's 4·atan2 of small differences.
  const T tol = ulps<T>(16);
  EXPECT_TRUE(near(angle_between(q0, q1), deg<T>(45), tol));
  EXPECT_TRUE(near(angle_between(q0, mid), deg<T>(22.5), tol));
  EXPECT_TRUE(near(angle_between(mid, q1), deg<T>(22.5), tol));

  const EulerDecomposition<T> dm = euler_from_quat(s, mid);
  EXPECT_FALSE(dm.gimbal_lock);
  // 24ε: the angles' conditioning is 1/cos(67.5°) ≈ 2.6 times the few-ε matrix error.
  EXPECT_TRUE(near(dm.angles, degrees<T>(90, 67.5, 90), ulps<T>(24))) << hex(dm.angles);

  // The slide's "desired result" is not the midpoint.
  const Quat<T> desired = quat_from_euler(s, degrees<T>(90, 22.5, 90));
  EXPECT_TRUE(near(angle_between(desired, mid), deg<T>(45), tol));
  EXPECT_TRUE(near(angle_between(desired, q0), deg<T>(67.5), tol));
  EXPECT_TRUE(near(angle_between(desired, q1), deg<T>(22.5), tol));
  // ... and neither is the lerp: about 17.126° from the midpoint.
  const T lerp_error = angle_between(quat_from_euler(s, lerp), mid);
  EXPECT_GT(lerp_error, deg<T>(17.12));
  EXPECT_LT(lerp_error, deg<T>(17.13));
}

// Slide 18 in the other plausible reading, R = R_x(θ0)·R_y(θ1)·R_z(θ2) (orient's intrinsic x-y-z
// = extrinsic z-y-x, the one where slide 20 fails): (0, 90, 0) and (90, 45, 90) are then 180°
// apart (q0·q1 = 0 exactly), so there is no unique halfway rotation. The two midpoints
// normalized(q0 ± q1), with C = cos 22.5°, are
//   (atan C, asin C², atan C)              ≈ (42.734°, 58.600°, 42.734°)
//   (π − atan C, asin C², π − atan C)      ≈ (137.266°, 58.600°, 137.266°)
// Neither is (90, 22.5, 90) (which is ≥ 45° from both), so the slide's claim fails here too.
TYPED_TEST(EulerTest, Slide18InTheOtherConvention) {
  using T = TypeParam;
  const EulerSequence s = EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z);
  const Quat<T> q0 = quat_from_euler(s, degrees<T>(0, 90, 0));
  const Quat<T> q1 = quat_from_euler(s, degrees<T>(90, 45, 90));
  // 8ε: the dot product of two 3-fold products of unit quaternions, exactly 0 in real arithmetic.
  EXPECT_TRUE(near(dot(q0, q1), T(0), ulps<T>(8)));
  // 16ε in angle, as in the previous test.
  const T tol = ulps<T>(16);
  EXPECT_TRUE(near(angle_between(q0, q1), pi<T>(), tol));
  const T C = math::cos(deg<T>(22.5));
  const T side = math::atan2(C, T(1)), middle = math::asin(T(C * C));
  const std::array<Quat<T>, 2> mids{normalized(q0 + q1), normalized(q0 - q1)};
  const std::array<EulerAngles<T>, 2> want{EulerAngles<T>{{side, middle, side}},
                                           EulerAngles<T>{{T(pi<T>() - side), middle, T(pi<T>() - side)}}};
  const Quat<T> desired = quat_from_euler(s, degrees<T>(90, 22.5, 90));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(near(angle_between(q0, mids[i]), deg<T>(90), tol));
    EXPECT_TRUE(near(angle_between(mids[i], q1), deg<T>(90), tol));
    const EulerDecomposition<T> d = euler_from_quat(s, mids[i]);
    // 32ε: conditioning 1/cos(58.6°) ≈ 1.9, and the closed forms are themselves rounded.
    EXPECT_TRUE(near(d.angles, want[i], ulps<T>(32))) << i << " " << hex(d.angles);
    EXPECT_GT(angle_between(desired, mids[i]), deg<T>(45));
  }
}

// ---- (5) bad input -------------------------------------------------------------------------------

template <class T>
bool all_nan(const Mat3<T>& m) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!math::isnan(m(i, j))) return false;
  return true;
}
template <class T>
bool all_nan(const EulerAngles<T>& e) {
  return math::isnan(e[0]) && math::isnan(e[1]) && math::isnan(e[2]);
}

TYPED_TEST(EulerTest, NonFiniteAngles) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const EulerSequence& s : all_euler_sequences) {
    for (const EulerAngles<T>& e : {EulerAngles<T>{{nan, T(0), T(0)}}, EulerAngles<T>{{T(0.1), T(0.2), inf}}}) {
      // All nine entries NaN, although R_x(NaN) alone leaves its first row and column finite.
      EXPECT_TRUE(all_nan(matrix_from_euler(s, e))) << name(s);
      const Quat<T> q = quat_from_euler(s, e);
      EXPECT_TRUE(math::isnan(q.w) && math::isnan(q.x) && math::isnan(q.y) && math::isnan(q.z)) << name(s);
      EXPECT_EQ(matrix_from_euler_checked(s, e).error(), Error::non_finite);
      EXPECT_EQ(quat_from_euler_checked(s, e).error(), Error::non_finite);
    }
    EXPECT_TRUE(matrix_from_euler_checked(s, angles<T>(0.1, 0.2, 0.3)).has_value());
    EXPECT_TRUE(quat_from_euler_checked(s, angles<T>(0.1, 0.2, 0.3)).has_value());
  }
}

TYPED_TEST(EulerTest, BadMatrices) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const Mat3<T> r = matrix_from_quat(normalized(Quat<T>{T(0.3), T(-0.5), T(0.7), T(0.2)}));
  // A NaN where the other entries of its row are 0 (a scaled hypot that skipped NaN would
  // report a lock here).
  Mat3<T> nan_m = Mat3<T>::identity();
  nan_m(1, 2) = nan;
  Mat3<T> shear = Mat3<T>::identity();
  shear(0, 1) = T(0.5);
  const Mat3<T> reflection = T(-1) * r;  // det −1
  for (const EulerSequence& s : all_euler_sequences) {
    const EulerDecomposition<T> dn = euler_from_matrix(s, nan_m);
    EXPECT_TRUE(all_nan(dn.angles)) << name(s);
    EXPECT_FALSE(dn.gimbal_lock);
    EXPECT_EQ(euler_from_matrix_checked(s, nan_m).error(), Error::non_finite);

    // Non-orthogonal: finite, canonical, not meaningful; the checked form rejects it.
    const EulerDecomposition<T> ds = euler_from_matrix(s, shear);
    EXPECT_TRUE(in_canonical_range(s, ds.angles));
    EXPECT_FALSE(near(matrix_from_euler(s, ds.angles), shear, T(0.1)));
    EXPECT_EQ(euler_from_matrix_checked(s, shear).error(), Error::not_orthogonal);
    // A positive multiple of a rotation has the rotation's angles (every formula is a ratio):
    // exact in binary floating point (scaling by 2 is exact), and the tolerance of the
    // round-trip test otherwise.
    const EulerDecomposition<T> d1 = euler_from_matrix(s, r);
    const EulerDecomposition<T> d2 = euler_from_matrix(s, T(2) * r);
    EXPECT_TRUE(near(d2.angles, d1.angles, T(ulps<T>(8) / lock_distance(s, d1.angles) + ulps<T>(4)))) << name(s);
    EXPECT_EQ(euler_from_matrix_checked(s, T(2) * r).error(), Error::not_orthogonal);

    // Reflection: the formula's angles are of some rotation, which is not the reflection.
    const EulerDecomposition<T> dr = euler_from_matrix(s, reflection);
    EXPECT_TRUE(in_canonical_range(s, dr.angles));
    EXPECT_FALSE(near(matrix_from_euler(s, dr.angles), reflection, T(0.1)));
    EXPECT_EQ(euler_from_matrix_checked(s, reflection).error(), Error::reflection);

    const Checked<EulerDecomposition<T>> ok = euler_from_matrix_checked(s, r);
    ASSERT_TRUE(ok.has_value());
    EXPECT_EQ(ok->angles, euler_from_matrix(s, r).angles);
  }
  // An invalid sequence has no decomposition.
  EXPECT_TRUE(all_nan(euler_from_matrix(EulerSequence::intrinsic(Axis::x, Axis::x, Axis::y), r).angles));
}

TYPED_TEST(EulerTest, BadQuaternions) {
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const Quat<T> zero{T(0), T(0), T(0), T(0)};
  const Quat<T> q = normalized(Quat<T>{T(-0.1), T(0.9), T(0.3), T(-0.4)});
  for (const EulerSequence& s : all_euler_sequences) {
    EXPECT_TRUE(all_nan(euler_from_quat(s, zero).angles)) << name(s);
    EXPECT_EQ(euler_from_quat_checked(s, zero).error(), Error::zero_norm);
    EXPECT_TRUE(all_nan(euler_from_quat(s, Quat<T>{nan, T(0), T(0), T(0)}).angles)) << name(s);
    EXPECT_EQ(euler_from_quat_checked(s, Quat<T>{T(0), nan, T(0), T(0)}).error(), Error::non_finite);
    // A non-unit nonzero quaternion is its normalized rotation, and −q is the same rotation:
    // the tolerance of the round-trip test (matrix_from_quat rounds 3·q differently).
    const EulerAngles<T> want = euler_from_quat(s, q).angles;
    const T tol = T(ulps<T>(8) / lock_distance(s, want) + ulps<T>(4));
    const Checked<EulerDecomposition<T>> c = euler_from_quat_checked(s, T(3) * q);
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(near(c->angles, want, tol)) << name(s);
    EXPECT_TRUE(near(euler_from_quat(s, -q).angles, want, tol)) << name(s);
  }
}

}  // namespace
}  // namespace orient::test
