// Unit tests of the ODE adapter (backends/ode.hpp) on known rotations, in double (ODE's dReal in
// the installed build). They pin ODE's conventions as the adapter maps them — the real part first
// in dQuaternion, Hamilton's i·j = k, which factor of dQMultiply0 acts first, the conjugates of
// dQMultiply1/2, the 3×4 row-major dMatrix3, active rotation of column vectors, the meaning of
// dRFromEulerAngles (identified numerically), the row order of dOrthogonalizeR — so that a
// property failure against ODE is ODE's and not the adapter's. CTest label: conformance.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include <orient/axis_angle.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat_matrix.hpp>

#include "adapter_test_support.hpp"
#include "backends/ode.hpp"

namespace {

using orient::Axis;
using orient::EulerSequence;
using orientcheck::EulerAngles;
using orientcheck::Mat3;
using orientcheck::Quat;
using orientcheck::Vec3;
using namespace orientcheck::adapter_test;

template <class T>
class OdeAdapter : public ::testing::Test {};
using Scalars = ::testing::Types<double>;  // dReal is double (ode.pc precision=dDOUBLE)
TYPED_TEST_SUITE(OdeAdapter, Scalars);

using B = orientcheck::backends::OdeBackend;

TYPED_TEST(OdeAdapter, VersionAndPrecision) {
  EXPECT_EQ(B::version(), "0.16.2");
  EXPECT_EQ(B::name, "ode");
  static_assert(std::is_same_v<B::scalar, TypeParam>);
  // The library itself was built in double (not only the header's default).
  EXPECT_EQ(dCheckConfiguration("ODE_double_precision"), 1);
}

TYPED_TEST(OdeAdapter, RealPartFirstAndHamiltonIJIsK) {
  using T = TypeParam;
  const Quat<T> i{T(0), T(1), T(0), T(0)}, j{T(0), T(0), T(1), T(0)}, k{T(0), T(0), T(0), T(1)};
  // Exact: one product term per component. JPL would give −k; a w-last layout would read i as 1.
  expect_quat(B::multiply(i, j), k);
  expect_quat(B::multiply(j, k), i);
  expect_quat(B::multiply(k, i), j);
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_quat(B::multiply(a, b), a * b);
  // dQSetIdentity is (1, 0, 0, 0): index dQUE_R = 0 is the real part.
  dQuaternion id;
  dQSetIdentity(id);
  EXPECT_EQ(id[0], T(1));
  EXPECT_EQ(id[1], T(0));
}

TYPED_TEST(OdeAdapter, MultiplyAppliesSecondFactorFirst) {
  using T = TypeParam;
  // "qa = rotate by qc, then qb": 90° about z, then 90° about x, maps x ↦ y ↦ z.
  const Quat<T> z90 = about(Axis::z, pi<T>() / 2), x90 = about(Axis::x, pi<T>() / 2);
  expect_vec(B::rotate(B::multiply(x90, z90), Vec3<T>{T(1), T(0), T(0)}), Vec3<T>{T(0), T(0), T(1)});
  // And the matrix of a product is the product of the matrices (dRfromQ is Hamilton's
  // homomorphism; with JPL's convention it would reverse the order).
  const Quat<T> a = asymmetric<T>(), b = about(Axis::x, T(0.7)) * about(Axis::y, T(-0.4));
  expect_matrix(B::to_matrix(B::multiply(a, b)), B::matrix_multiply(B::to_matrix(a), B::to_matrix(b)));
}

TYPED_TEST(OdeAdapter, InverseAndSandwichAreConjugates) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  // dQMultiply1(q, 1): exactly the conjugate.
  const Quat<T> inv = B::inverse(q);
  EXPECT_EQ(inv.w, q.w);
  EXPECT_EQ(inv.x, -q.x);
  EXPECT_EQ(inv.y, -q.y);
  EXPECT_EQ(inv.z, -q.z);
  // For a non-unit q, ODE's "inverse" is the conjugate, not q⁻¹ = conj(q)/|q|²: 2q gives 2 conj(q).
  const Quat<T> q2{T(2) * q.w, T(2) * q.x, T(2) * q.y, T(2) * q.z};
  expect_quat(B::inverse(q2), Quat<T>{T(2) * q.w, T(-2) * q.x, T(-2) * q.y, T(-2) * q.z});
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  expect_vec(B::rotate_sandwich(q, p), orient::rotate(q, p));
  // ... so the sandwich of 2q is 4 times the rotation (|q|² = 4): the conjugate, not the inverse.
  expect_vec(B::rotate_sandwich(q2, p), T(4) * orient::rotate(q, p));
}

TYPED_TEST(OdeAdapter, NinetyDegreesAboutZMapsXToY) {
  using T = TypeParam;
  const Quat<T> q = about(Axis::z, pi<T>() / 2);
  const Vec3<T> x{T(1), T(0), T(0)}, y{T(0), T(1), T(0)};
  expect_vec(B::rotate(q, x), y);
  expect_vec(B::rotate(q, y), Vec3<T>{T(-1), T(0), T(0)});
  expect_vec(B::rotate_sandwich(q, x), y);
  const Mat3<T> m = B::to_matrix(q);
  expect_matrix(m, Mat3<T>::from_rows({T(0), T(-1), T(0)}, {T(1), T(0), T(0)}, {T(0), T(0), T(1)}));
  expect_vec(B::matrix_apply(m, x), y);
  expect_same_rotation(B::from_axis_angle(Vec3<T>{T(0), T(0), T(1)}, pi<T>() / 2), q);
  expect_same_rotation(B::from_matrix(m), q);
}

TYPED_TEST(OdeAdapter, MatrixIsThreeRowsOfFour) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  const Mat3<T> want = orient::matrix_from_quat(q);
  ASSERT_GT(std::abs(want.m[0][1] - want.m[1][0]), T(0.1));  // asymmetric: a transpose shows
  dQuaternion cq{q.w, q.x, q.y, q.z};
  dMatrix3 R;
  dRfromQ(R, cq);
  // Row r, column c at 4r + c; the fourth entry of each row is padding.
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(R[4 * r + c], want.m[r][c], tol<T>()) << r << "," << c;
  expect_matrix(B::to_matrix(q), want);
  expect_quat(B::from_matrix(want), q);  // w > 0: ODE's representative is q itself
  const Vec3<T> p{T(0.3), T(-1.2), T(0.8)};
  expect_vec(B::matrix_apply(want, p), orient::rotate(q, p));
  expect_vec(B::rotate(q, p), orient::rotate(q, p));
  // dMultiply0_333 is A·B (B applied first).
  const Mat3<T> rx = orient::matrix_from_quat(about(Axis::x, pi<T>() / 2));
  const Mat3<T> rz = orient::matrix_from_quat(about(Axis::z, pi<T>() / 2));
  expect_vec(B::matrix_apply(B::matrix_multiply(rz, rx), Vec3<T>{T(0), T(1), T(0)}), Vec3<T>{T(0), T(0), T(1)});
}

TYPED_TEST(OdeAdapter, FromMatrixOnEachBranch) {
  using T = TypeParam;
  for (const Vec3<T>& axis : {Vec3<T>{T(0.2), T(0.3), T(0.9)}, Vec3<T>{T(0.9), T(0.2), T(-0.3)},
                              Vec3<T>{T(-0.3), T(0.9), T(0.2)}, Vec3<T>{T(0.1), T(-0.2), T(0.95)}})
    for (const T angle : {T(0.8), T(2.6)}) {
      const Quat<T> q = orient::quat_from_axis_angle(orient::normalized(axis), angle);
      expect_same_rotation(B::from_matrix(orient::matrix_from_quat(q)), q);
    }
}

TYPED_TEST(OdeAdapter, AxisAngleNormalizesTheAxis) {
  using T = TypeParam;
  const Vec3<T> axis = orient::normalized(Vec3<T>{T(1), T(-2), T(2)});
  expect_same_rotation(B::from_axis_angle(axis, T(2.5)), orient::quat_from_axis_angle(axis, T(2.5)));
  expect_same_rotation(B::from_axis_angle(T(3) * axis, T(2.5)), orient::quat_from_axis_angle(axis, T(2.5)));
  // dRFromAxisAndAngle (listed, not wrapped) equals dQFromAxisAndAngle then dRfromQ bit for bit,
  // as its api_functions() entry says.
  dMatrix3 R1, R2;
  dQuaternion q;
  dRFromAxisAndAngle(R1, T(1), T(-2), T(2), T(2.5));
  dQFromAxisAndAngle(q, T(1), T(-2), T(2), T(2.5));
  dRfromQ(R2, q);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(R1[4 * r + c], R2[4 * r + c]) << r << "," << c;
}

TYPED_TEST(OdeAdapter, NormalizeAndOrthogonalizeRows) {
  using T = TypeParam;
  const Quat<T> q = asymmetric<T>();
  expect_quat(B::normalize(Quat<T>{T(3) * q.w, T(3) * q.x, T(3) * q.y, T(3) * q.z}), q);
  // dOrthogonalizeR works on ROWS (observed, ODE 0.16.2): row 0 is normalized (keeps its
  // direction), row 2 is made orthogonal to row 0 and normalized, and row 1 is LEFT AS GIVEN — the
  // result is no rotation unless row 1 already was row 2 × row 0, although odemath.h:535 promises
  // "a proper rotation". Pinned here so that the catalogue's failure of
  // matrix.gram_schmidt_is_rotation is seen to be ODE's (the adapter copies rows in and out).
  const Mat3<T> r = orient::matrix_from_quat(q);
  Mat3<T> m = r;
  m.m[0][1] += T(0.01);  // row 0 and column 1 tilted
  m.m[2][0] -= T(0.02);  // row 2 and column 0 tilted
  m.m[1][2] += T(0.03);  // row 1 tilted
  const Mat3<T> g = B::orthonormalize(m);
  const Vec3<T> row0{m.m[0][0], m.m[0][1], m.m[0][2]}, row1{m.m[1][0], m.m[1][1], m.m[1][2]};
  const Vec3<T> g0{g.m[0][0], g.m[0][1], g.m[0][2]}, g1{g.m[1][0], g.m[1][1], g.m[1][2]};
  const Vec3<T> g2{g.m[2][0], g.m[2][1], g.m[2][2]};
  expect_vec(g0, orient::normalized(row0));
  EXPECT_NEAR(orient::dot(g0, g2), T(0), tol<T>());
  EXPECT_NEAR(orient::norm(g2), T(1), tol<T>());
  EXPECT_EQ(g1.x, row1.x);  // row 1 untouched, exactly
  EXPECT_EQ(g1.y, row1.y);
  EXPECT_EQ(g1.z, row1.z);
  EXPECT_FALSE(orient::is_rotation(g));
  // Column 0 of m does not keep its direction (0.02 off): a column Gram–Schmidt would keep it.
  EXPECT_GT(orient::norm(g.column(0) - orient::normalized(m.column(0))), T(1e-3));
  // A rotation comes back unchanged (to rounding).
  expect_matrix(B::orthonormalize(r), r);
}

// dRFromEulerAngles identified numerically: over all 24 orient sequences × 6 angle orders × 8 sign
// patterns, exactly intrinsic x-y-z with (−φ, −θ, −ψ) and, the same rotation by construction,
// extrinsic z-y-x with (−ψ, −θ, −φ) give ODE's matrix.
TYPED_TEST(OdeAdapter, EulerConventionIsPassiveZYXThatIsIntrinsicXYZNegated) {
  using T = TypeParam;
  const auto cs = B::euler_conventions();
  ASSERT_EQ(cs.size(), 1U);
  const auto& c = cs[0];
  EXPECT_EQ(c.sequence, EulerSequence::intrinsic(Axis::x, Axis::y, Axis::z));
  EXPECT_FALSE(static_cast<bool>(c.from_quat));
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const std::array<T, 3>& ode_angles :
       {std::array<T, 3>{T(0.3), T(-0.5), T(0.7)}, std::array<T, 3>{T(-1.1), T(0.4), T(2.3)}}) {
    dMatrix3 R;
    dRFromEulerAngles(R, ode_angles[0], ode_angles[1], ode_angles[2]);
    dQuaternion dq;
    dQfromR(dq, R);
    const Quat<T> ode_q{dq[0], dq[1], dq[2], dq[3]};
    std::set<std::string> matches;
    for (const EulerSequence& s : orient::all_euler_sequences)
      for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
          EulerAngles<T> a{};
          for (std::size_t i = 0; i < 3; ++i)
            a[i] = ((signs >> i) & 1 ? T(-1) : T(1)) * ode_angles[static_cast<std::size_t>(p[i])];
          // 1e-3 rad: a match agrees to rounding, another convention is off by O(0.1) rad here.
          if (orient::angle_between(ode_q, orient::quat_from_euler(s, a)) < T(1e-3))
            matches.insert(std::string(orient::name(s)) + " " + std::to_string(p[0]) + std::to_string(p[1]) +
                           std::to_string(p[2]) + " signs " + std::to_string(signs));
        }
    EXPECT_EQ(matches, (std::set<std::string>{"intrinsic xyz 012 signs 7", "extrinsic zyx 210 signs 7"}));
    // The adapter's convention: orient's angles (−φ, −θ, −ψ) give ODE's rotation.
    expect_same_rotation(c.to_quat(EulerAngles<T>{{-ode_angles[0], -ode_angles[1], -ode_angles[2]}}), ode_q);
  }
  // Known product: intrinsic x-y-z (0.3, −0.5, 0.7) is Rx(0.3)·Ry(−0.5)·Rz(0.7).
  expect_same_rotation(c.to_quat(EulerAngles<T>{{T(0.3), T(-0.5), T(0.7)}}),
                       about(Axis::x, T(0.3)) * about(Axis::y, T(-0.5)) * about(Axis::z, T(0.7)));
  // ODE's row 0 is (cψ cθ, sψ cθ, −sθ): the passive matrix (Rz(ψ)·Ry(θ)·Rx(φ))ᵀ.
  dMatrix3 R;
  dRFromEulerAngles(R, T(0.3), T(-0.5), T(0.7));
  EXPECT_NEAR(R[0], std::cos(T(0.7)) * std::cos(T(-0.5)), tol<T>());
  EXPECT_NEAR(R[1], std::sin(T(0.7)) * std::cos(T(-0.5)), tol<T>());
  EXPECT_NEAR(R[2], -std::sin(T(-0.5)), tol<T>());
}

TYPED_TEST(OdeAdapter, DeclaredConventionsHaveKnownKeysAndQuotedEvidence) {
  expect_declared_conventions_well_formed(B::declared_conventions());
  expect_declared_bad_input_well_formed<B>();
}

// The api_functions() inventory agrees with the backend (adapter_test_support.hpp,
// expect_api_functions_consistent).
TYPED_TEST(OdeAdapter, ApiFunctionsAreWrappedOrExplained) {
  expect_api_functions_consistent<B>({"rotate"});  // dRfromQ then dMultiply0_331, listed under to_matrix and matrix_apply
}

}  // namespace
