// Unit tests of the OpenCV adapter (backends/opencv.hpp) on known rotations, in float and double:
// they pin the conversions (argument and storage order, Hamilton product, row-major active
// matrices, axis–angle and rotation vectors, the 24 Euler types, the interpolators) before the
// catalogue is run against OpenCV, and they check cv::Rodrigues, which no capability wraps.
// CTest label: conformance.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/opencv.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using orientcheck::adapter_test::about;
using orientcheck::adapter_test::asymmetric;
using orientcheck::adapter_test::expect_matrix;
using orientcheck::adapter_test::expect_quat;
using orientcheck::adapter_test::expect_same_rotation;
using orientcheck::adapter_test::expect_vec;
using orientcheck::adapter_test::pi;
using orientcheck::adapter_test::tol;

template <class T>
class OpenCVAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(OpenCVAdapter, Scalars);

template <class T>
using B = orientcheck::backends::OpenCVBackend<T>;

template <class T>
T half_pi() {
  return pi<T>() / T(2);
}

TYPED_TEST(OpenCVAdapter, VersionIsTheHeadersMacro) {
  EXPECT_EQ(B<TypeParam>::version(), std::string(CV_VERSION));
}

TYPED_TEST(OpenCVAdapter, StorageIsWFirst) {
  using T = TypeParam;
  const cv::Quat<T> c = orientcheck::backends::opencv_detail::to_cv(Quat<T>{1, 2, 3, 4});
  EXPECT_EQ(c.w, T(1));
  EXPECT_EQ(c.x, T(2));
  EXPECT_EQ(c.z, T(4));
  EXPECT_EQ(c.toVec()[0], T(1));  // toVec and at(0) are w: real part first
  EXPECT_EQ(c.at(3), T(4));
  const Quat<T> back = orientcheck::backends::opencv_detail::from_cv(c);
  EXPECT_EQ(back.w, T(1));
  EXPECT_EQ(back.y, T(3));
}

TYPED_TEST(OpenCVAdapter, NinetyAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, half_pi<T>());
  expect_vec(B<T>::rotate(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  expect_vec(B<T>::rotate_sandwich(q, Vec3<T>{1, 0, 0}), Vec3<T>{0, 1, 0});
  const auto aa = B<T>::to_axis_angle(q);
  EXPECT_NEAR(aa.angle, half_pi<T>(), tol<T>());
  expect_vec(aa.axis, Vec3<T>{0, 0, 1});
  // createFromAngleAxis takes the angle first; the adapter passes (angle, axis) in that order.
  expect_same_rotation(B<T>::from_axis_angle(Vec3<T>{0, 0, 1}, half_pi<T>()), q);
  // It normalizes the axis (quaternion.hpp:231).
  expect_same_rotation(B<T>::from_axis_angle(Vec3<T>{0, 0, 3}, half_pi<T>()), q);
  expect_same_rotation(B<T>::from_rotation_vector(Vec3<T>{0, 0, half_pi<T>()}), q);
  expect_vec(B<T>::to_rotation_vector(q), Vec3<T>{0, 0, half_pi<T>()});
  // The single-axis constructors (used by createFromEulerAngles) are the same rotations.
  expect_quat(orientcheck::backends::opencv_detail::from_cv(cv::Quat<T>::createFromZRot(half_pi<T>())), q);
  expect_quat(orientcheck::backends::opencv_detail::from_cv(cv::Quat<T>::createFromXRot(half_pi<T>())),
              about(Axis::x, half_pi<T>()));
  expect_quat(orientcheck::backends::opencv_detail::from_cv(cv::Quat<T>::createFromYRot(half_pi<T>())),
              about(Axis::y, half_pi<T>()));
}

TYPED_TEST(OpenCVAdapter, AxisAngleOfAnAsymmetricRotationRoundTrips) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();  // w = 0.9 > 0: angle < pi, orient's and OpenCV's ranges agree
  const auto aa = B<T>::to_axis_angle(q);
  const auto want = orient::axis_angle_from_quat(q);
  EXPECT_NEAR(aa.angle, want.angle, tol<T>());
  expect_vec(aa.axis, want.axis);
  expect_same_rotation(B<T>::from_axis_angle(aa.axis, aa.angle), q);
  expect_vec(B<T>::to_rotation_vector(q), orient::rotation_vector_from_quat(q));
  expect_same_rotation(B<T>::from_rotation_vector(orient::rotation_vector_from_quat(q)), q);
  // For w < 0 OpenCV does not flip: getAngle is 2 acos(w) in (pi, 2 pi] (the declared
  // axis_angle.angle_range), the same rotation.
  const Quat<T> n = -q;
  const auto an = B<T>::to_axis_angle(n);
  EXPECT_NEAR(an.angle, T(2) * pi<T>() - want.angle, T(4) * tol<T>());  // 2 acos(-w): 4 roundings of pi-sized values
  expect_same_rotation(B<T>::from_axis_angle(an.axis, an.angle), q);
}

TYPED_TEST(OpenCVAdapter, HamiltonProductIJIsKAndRightFactorFirst) {
  using T = TypeParam;
  const Quat<T> i{0, 1, 0, 0}, j{0, 0, 1, 0};
  expect_quat(B<T>::multiply(i, j), Quat<T>{0, 0, 0, 1});  // JPL would give -k
  expect_quat(B<T>::multiply(j, i), Quat<T>{0, 0, 0, -1});
  // operator*= (the sandwich's product) is Hamilton too.
  cv::Quat<T> c(0, 1, 0, 0);
  c *= cv::Quat<T>(0, 0, 1, 0);
  EXPECT_EQ(c.z, T(1));
  // multiply(a, b) applies b first: 90° about z, then 90° about x, maps x to z.
  const Quat<T> z90 = about(Axis::z, half_pi<T>()), x90 = about(Axis::x, half_pi<T>());
  expect_vec(B<T>::rotate(B<T>::multiply(x90, z90), Vec3<T>{1, 0, 0}), Vec3<T>{0, 0, 1});
  const Quat<T> a = asymmetric<T>(), b = orient::normalized(Quat<T>{T(0.2), T(0.7), T(0.1), T(-0.4)});
  expect_quat(B<T>::multiply(a, b), a * b);
  expect_quat(B<T>::conjugate(Quat<T>{1, 2, 3, 4}), Quat<T>{1, -2, -3, -4});
  // inv() by default is the true inverse (conjugate / |q|^2), not the conjugate.
  const Quat<T> inv = B<T>::inverse(Quat<T>{2, 0, 0, 0});
  EXPECT_NEAR(inv.w, T(0.5), tol<T>());
  expect_quat(B<T>::normalize(Quat<T>{0, 3, 0, 4}), Quat<T>{0, T(0.6), 0, T(0.8)});
}

TYPED_TEST(OpenCVAdapter, MatrixIsActiveRowMajor) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::x, half_pi<T>());
  // R_x(90°) = [[1, 0, 0], [0, 0, -1], [0, 1, 0]] (rows): its column 1, the image of y, is z.
  const Mat3<T> want = Mat3<T>::from_rows({1, 0, 0}, {0, 0, -1}, {0, 1, 0});
  expect_matrix(B<T>::to_matrix(q), want);
  expect_same_rotation(B<T>::from_matrix(want), q);
  expect_vec(B<T>::matrix_apply(want, Vec3<T>{0, 1, 0}), Vec3<T>{0, 0, 1});
  const Mat3<T> mm = B<T>::matrix_multiply(want, want);  // 180° about x
  expect_matrix(mm, Mat3<T>::from_rows({1, 0, 0}, {0, -1, 0}, {0, 0, -1}));
  // An asymmetric rotation: a transposition (passive matrix) would differ by O(1).
  const Quat<T> a = asymmetric<T>();
  expect_matrix(B<T>::to_matrix(a), orient::matrix_from_quat(a));
  expect_same_rotation(B<T>::from_matrix(orient::matrix_from_quat(a)), a);
  // matrix_multiply(A, B) applies B first, as orient's Mat3.
  const Mat3<T> mz = orient::matrix_from_quat(about(Axis::z, half_pi<T>()));
  expect_matrix(B<T>::matrix_multiply(want, mz), want * mz);
}

// cv::Rodrigues (calib3d) maps rotation vectors to matrices and back; no capability of
// backend.hpp takes a matrix to a rotation vector, so it is pinned here against orient and
// against cv::Quat (api_functions() lists it with that reason).
TYPED_TEST(OpenCVAdapter, RodriguesAgreesWithOrientAndQuat) {
  using T = TypeParam;
  const Quat<T> a = asymmetric<T>();
  const Vec3<T> r = orient::rotation_vector_from_quat(a);
  cv::Matx<T, 3, 3> m;
  cv::Rodrigues(cv::Vec<T, 3>(r.x, r.y, r.z), m);
  const Mat3<T> got = orientcheck::backends::opencv_detail::from_cv(m);
  expect_matrix(got, orient::matrix_from_quat(a));
  expect_matrix(got, B<T>::to_matrix(B<T>::from_rotation_vector(r)));
  cv::Vec<T, 3> back;
  cv::Rodrigues(m, back);
  expect_vec(Vec3<T>{back[0], back[1], back[2]}, r);
  // 90° about z maps x to y through the Rodrigues matrix too.
  cv::Rodrigues(cv::Vec<T, 3>(0, 0, half_pi<T>()), m);
  expect_vec(Vec3<T>{m(0, 0), m(1, 0), m(2, 0)}, Vec3<T>{0, 1, 0});
}

// Each QuatEnum::EulerAnglesType, identified numerically: the quaternion of generic angles
// matches orient's for exactly two of the 24 sequences × 6 angle permutations — the mapped one
// with the angles in their given order, and its mirror, which is the same rotation by
// construction (intrinsic a-b-c with (θ0, θ1, θ2) = extrinsic c-b-a with (θ2, θ1, θ0),
// lib/README.md); the intrinsic/extrinsic choice is then pinned by the explicit products below.
TYPED_TEST(OpenCVAdapter, EachEulerTypeIsExactlyItsMappedSequence) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  ASSERT_EQ(cs.size(), 24U);
  const EulerAngles<T> e{{T(0.4), T(1.1), T(-0.7)}};  // distinct, middle in (0, pi/2): valid for all 24
  const std::array<std::array<std::size_t, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::set<std::string> seen;
  for (const auto& c : cs) {
    SCOPED_TRACE(c.functions);
    const Quat<T> got = c.to_quat(e);
    int matches = 0;
    for (const EulerSequence& s : orient::all_euler_sequences)
      for (const auto& p : perms) {
        const EulerAngles<T> pe{{e[p[0]], e[p[1]], e[p[2]]}};
        // 64 eps: a convention mistake is an O(0.1) angle; three products and rounding stay below.
        if (orient::angle_between(got, orient::quat_from_euler(s, pe)) <= T(64) * std::numeric_limits<T>::epsilon()) {
          ++matches;
          const bool mapped = s == c.sequence && p[0] == 0U && p[1] == 1U;
          const bool mirror = s == orient::reversed(c.sequence) && p[0] == 2U && p[1] == 1U;
          EXPECT_TRUE(mapped || mirror) << orient::name(s) << " with permutation " << p[0] << p[1] << p[2];
        }
      }
    EXPECT_EQ(matches, 2);  // the mapped sequence, and its mirror (the other frame, angles reversed)
    EXPECT_TRUE(seen.insert(std::string(orient::name(c.sequence))).second) << "sequence listed twice";
    // And back: toEulerAngles returns the same angles (they lie in orient's canonical ranges).
    const EulerAngles<T> back = c.from_quat(orient::quat_from_euler(c.sequence, e));
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back[i], e[i], T(64) * tol<T>()) << i;  // asin/acos of a
    // rounded matrix entry: the middle angle at 1.1 rad has condition ~2, the others ~1; 64 x 16 eps
    // covers float's conversion to Matx33d and back.
  }
}

TYPED_TEST(OpenCVAdapter, EulerExtrinsicXyzIsZYXProductAndLockSplitsLikeOrient) {
  using T = TypeParam;
  const auto cs = B<T>::euler_conventions();
  // EXT_XYZ (index 12): R = Z(θ3) Y(θ2) X(θ1) (quaternion.hpp:78).
  ASSERT_TRUE(cs[12].sequence == EulerSequence::extrinsic(Axis::x, Axis::y, Axis::z));
  const EulerAngles<T> e{{T(0.1), T(0.2), T(0.3)}};
  expect_same_rotation(cs[12].to_quat(e), about(Axis::z, T(0.3)) * about(Axis::y, T(0.2)) * about(Axis::x, T(0.1)));
  ASSERT_TRUE(cs[0].sequence == EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z));
  expect_same_rotation(cs[0].to_quat(e), about(Axis::x, T(0.1)) * about(Axis::y, T(0.2)) * about(Axis::z, T(0.3)));
  // Exact lock, middle angle pi/2: intrinsic sets the third angle to 0, extrinsic the first
  // (quaternion.hpp:1562), the same rotation.
  const EulerAngles<T> lock{{T(0.5), half_pi<T>(), T(0.2)}};
  const Quat<T> qi = orient::quat_from_euler(cs[0].sequence, lock);
  const EulerAngles<T> gi = cs[0].from_quat(qi);
  EXPECT_EQ(gi[2], T(0));
  expect_same_rotation(cs[0].to_quat(gi), qi);
  const Quat<T> qe = orient::quat_from_euler(cs[12].sequence, lock);
  const EulerAngles<T> ge = cs[12].from_quat(qe);
  EXPECT_EQ(ge[0], T(0));
  expect_same_rotation(cs[12].to_quat(ge), qe);
}

TYPED_TEST(OpenCVAdapter, InterpolatorsAtZeroHalfOne) {
  using T = TypeParam;
  const auto ms = B<T>::interpolators();
  // float: lerp and nlerp only (Quat<float>::slerp, squad and spline do not compile).
  ASSERT_EQ(ms.size(), (std::is_same_v<T, double> ? 6U : 2U));
  const Quat<T> id = Quat<T>::identity(), z90 = about(Axis::z, half_pi<T>()), z45 = about(Axis::z, half_pi<T>() / T(2));
  for (const auto& m : ms) {
    SCOPED_TRACE(m.name);
    expect_same_rotation(m.fn(id, z90, T(0)), id);
    expect_same_rotation(m.fn(id, z90, T(1)), z90);
    const Quat<T> mid = m.fn(id, z90, T(0.5));
    // lerp does not normalize: its midpoint (id + z90)/2 has the direction of z45.
    expect_same_rotation(m.traits.normalizes ? mid : orient::normalized(mid), z45);
  }
  // Shortest path: toward -z90 the shortest-path methods still pass through z45; lerp (as given)
  // and slerp_as_given take the long way.
  const Quat<T> neg = -z90;
  for (const auto& m : ms) {
    SCOPED_TRACE(m.name);
    const Quat<T> mid = orient::normalized(m.fn(id, neg, T(0.5)));
    if (m.traits.shortest_path) {
      expect_same_rotation(mid, z45);
    } else {
      EXPECT_GT(orient::angle_between(mid, z45), T(1));  // the long way: 135° from z45's 45°, O(1) apart
    }
  }
}

// The exact-arithmetic twins (Interpolator::exact) transcribe OpenCV's case analysis; evaluated
// at double inputs they must agree with the library to rounding, on both sides of slerp's 0.995
// nlerp threshold and for a negative dot.
TEST(OpenCVAdapterDouble, ExactTwinsAgreeWithTheLibrary) {
  using T = double;
  using R = orientcheck::ReferenceFor<T>;
  const auto to_r = [](const Quat<T>& q) { return Quat<R>{R(q.w), R(q.x), R(q.y), R(q.z)}; };
  const Quat<T> p = asymmetric<T>();
  const std::array<Quat<T>, 4> qs{p * about(Axis::y, T(1.9)),     // dot cos(0.95) ≈ 0.58: the sine formula
                                  p * about(Axis::x, T(0.05)),    // dot ≈ 0.9997 > 0.995: the nlerp branch
                                  -(p * about(Axis::z, T(0.8))),  // negative dot: the sign flips
                                  p * about(Axis::z, T(2.9))};    // dot ≈ 0.12
  for (const auto& m : B<T>::interpolators()) {
    ASSERT_TRUE(static_cast<bool>(m.exact)) << m.name;
    for (const Quat<T>& q : qs)
      for (const T t : {T(0), T(0.25), T(0.5), T(0.8), T(1)}) {
        const Quat<T> got = m.fn(p, q, t);
        const Quat<R> ex = m.exact(to_r(p), to_r(q), R(t));
        const Quat<T> ex_t{static_cast<T>(ex.w), static_cast<T>(ex.x), static_cast<T>(ex.y), static_cast<T>(ex.z)};
        // 64 eps: the library's own rounding over its ~20 steps (the catalogue's accuracy allowance);
        // a wrong case analysis (branch, sign, time warp) is an O(1e-3) or larger difference.
        // The sign is free (nlerp flips p where orient's shortest path flips q): compare up to q = -q.
        const T d = std::min(orient::norm(got - ex_t), orient::norm(got + ex_t));
        EXPECT_LE(d, T(64) * std::numeric_limits<T>::epsilon()) << m.name << " t = " << t << " dot " << orient::dot(p, q);
      }
  }
}

// spline(p, p, q, q, t) is slerp at the time warp t/2 + 3t²/2 − t³ (derived in opencv.hpp), away
// from the nlerp branches: pinned at t = 1/4 for a 2.5 rad relative rotation (there every slerp
// inside squad has a dot below 0.995: the outer one's is cos(2.5 / 16) ≈ 0.988).
TEST(OpenCVAdapterDouble, SplineOfTwoKeysIsATimeWarpedSlerp) {
  using T = double;
  const auto ms = B<T>::interpolators();
  const Quat<T> p = asymmetric<T>(), q = p * about(Axis::y, T(2.5));
  const T t = 0.25, warp = t / 2 + 1.5 * t * t - t * t * t;
  int found = 0;
  for (const auto& m : ms) {
    if (m.name != "spline_two_keys") continue;
    ++found;
    expect_same_rotation(m.fn(p, q, t), orient::slerp(p, q, warp, orient::Path::shortest));
    // ... and not plain slerp at t (a constant-velocity claim would be false): 0.12 rad apart,
    // far above rounding.
    EXPECT_GT(orient::angle_between(m.fn(p, q, t), orient::slerp(p, q, t, orient::Path::shortest)), 0.01);
  }
  EXPECT_EQ(found, 1);
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent).
TYPED_TEST(OpenCVAdapter, ApiFunctionsEachWrappedOrExplained) {
  EXPECT_GE(B<TypeParam>::api_functions().size(), 90U);  // 42 + 48 Euler entries + the 3-4 slerp-family entries
  orientcheck::adapter_test::expect_api_functions_consistent<B<TypeParam>>();
}

TYPED_TEST(OpenCVAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  orientcheck::adapter_test::expect_declared_conventions_well_formed(B<TypeParam>::declared_conventions());
  orientcheck::adapter_test::expect_declared_bad_input_well_formed<B<TypeParam>>();
}

}  // namespace
