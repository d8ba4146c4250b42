// orientcheck/catalogue/matrix_laws.hpp — rotation matrices: the quaternion round trips, the
// repair of matrices that should be rotations (nearest rotation, Gram–Schmidt), and
// interpolation of matrices (the seed's slides 13–15).
//
// quaternion_laws.hpp already holds matrix.of_quat_is_orthonormal,
// matrix.of_quat_has_determinant_one, matrix.apply_equals_rotate and concat.matrix_homomorphism.
//
// Tolerance reasoning used below (ε = machine epsilon of the backend's scalar):
// - a rotation matrix built from a unit quaternion in T (orient::matrix_from_quat, the reference
//   construction of every matrix input here) has entries within 4ε of the exact rotation of that
//   quaternion (each entry is 1 − 2(a² + b²) or 2(ab ± cd): 3 roundings on values ≤ 2);
// - Shepperd's quaternion of a matrix takes its square root of 1 + max(trace, 2mᵢᵢ − trace) ≥ 1,
//   so the largest component k has |q_k| ≥ 1/2 and the others are (m_ij ± m_ji)/(4 q_k): a
//   sum of two entries (4ε each, +1 rounding) divided by ≥ 2, i.e. ≤ 5ε per component; the
//   radicand's error (three 4ε entries, 3 roundings) moves q_k by ≤ 15ε/(4·1) < 4ε. So |Δq| ≤
//   √3·5ε + 4ε + 2ε (normalization) < 15ε, and the rotation angle between the decoded and the
//   true quaternion is 2·|Δq_⟂| ≤ 30ε. This holds for every rotation, near π included, which is
//   exactly what the naive trace-only formula (1 + trace → 0 at π) does not achieve;
// - a rotation angle error δ moves every entry of a rotation matrix by at most δ
//   (‖R(I + [δ]×) − R‖_max ≤ |δ|), so an angle budget converts 1:1 into an entrywise one;
// - for Frobenius distances, a 9-entry matrix with entrywise error e is within 3e.
#pragma once

#include <string>
#include <utility>

#include <orient/interpolate.hpp>
#include <orient/quat_matrix.hpp>

#include "../backend.hpp"
#include "../classify.hpp"
#include "../generators.hpp"
#include "../tolerance.hpp"
#include "law.hpp"

namespace orientcheck {

namespace matrix_laws_detail {


/// ‖a − b‖_F.
template <class T>
T frobenius_distance(const Mat3<T>& a, const Mat3<T>& b) {
  T s(0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const T d = T(a(i, j) - b(i, j));
      s += d * d;
    }
  return orient::math::sqrt(s);
}

/// |det M − 1|.
template <class T>
T determinant_error(const Mat3<T>& m) {
  return orient::math::abs(T(orient::determinant(m) - T(1)));
}

/// m is a rotation to within `tol`: finite, max|mᵀm − I| ≤ tol and |det m − 1| ≤ tol (with
/// the exact values in the message otherwise).
template <class T>
Verdict rotation_within(const Mat3<T>& m, const T& tol) {
  const T e = orient::orthogonality_error(m), de = determinant_error(m);
  if (orient::isfinite(m) && e <= tol && de <= tol) return {};
  return {false, "matrix " + exact(m) + " is not a rotation: max|M^T M - I| " + exact(e) + ", |det M - 1| " +
                     exact(de) + ", tolerance " + exact(tol)};
}

/// How far a generated near-rotation matrix is from orthonormal.
template <class T>
void tag_orthogonality(const Mat3<T>& m) {
  const T e = orient::orthogonality_error(m);
  RC_TAG(e < T(1e-9) ? "input: nearly orthonormal (error < 1e-9)"
                     : (e < T(1e-3) ? "input: slightly off (error < 1e-3)" : "input: far off (error >= 1e-3)"));
}

/// Two rotations whose relative rotation has angle theta in [1/8, π − min_deficit] (so the
/// elementwise halfway matrix is far from orthonormal): q1 = q0·rot(axis, theta), theta
/// returned. Half of the draws approach π: theta = π − tiny (tiny log-uniform down to the
/// subnormals, so theta = π exactly occurs) when min_deficit = 0, otherwise
/// theta = π − min_deficit·[1, 2^10].
template <class T>
std::pair<Quat<T>, Quat<T>> draw_separated_pair(T& theta, const T& min_deficit) {
  const Quat<T> q0 = *gen::rotation<T>().as("q0");
  const Vec3<T> axis = *gen::axis<T>().as("axis of q0^-1 q1");
  const bool approach_pi = *rc::gen::arbitrary<bool>().as("relative angle theta approaches pi");
  const T top = T(orient::pi<T>() - min_deficit);
  if (approach_pi) {
    const T deficit = min_deficit == T(0)
                          ? gen::draw(gen::tiny_angle<T>(), "pi - theta")
                          : T(min_deficit * gen::draw(gen::log_uniform<T>(0, 10), "(pi - theta) / min deficit"));
    theta = T(orient::pi<T>() - deficit);
  } else {
    theta = gen::draw(gen::real_in<T>(T(0.125), top), "relative angle theta");
  }
  return {q0, orient::normalized(q0 * orient::quat_from_axis_angle(axis, theta))};
}

}  // namespace matrix_laws_detail

template <class B>
void add_matrix_laws(Registry& r) {

  // ---- quaternion <-> matrix round trips ----
  law<B>(
      r, {Capability::to_matrix, Capability::from_matrix}, "matrix.quat_roundtrip",
      "from_matrix(to_matrix(q)) = q as rotations, for every class of q, near pi included (where the "
      "trace-only formula loses all precision because 1 + trace -> 0)",
      "40 eps (angle): to_matrix leaves entries within 4 eps of the exact rotation (6 eps for a library "
      "that assumes |q| = 1, given a q unit only to rounding); Shepperd's decoding then stays within 30 eps "
      "of angle for 4-eps entries (header: the square root is always of a number >= 1), 36 eps for 6-eps "
      "entries; 4 eps for the angle's evaluation",
      "to_matrix, from_matrix", "to_matrix, from_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(rotations_close(bk.from_matrix(bk.to_matrix(q)), q, ulps<T>(40)));
      });
  law<B>(
      r, {Capability::to_matrix, Capability::from_matrix}, "matrix.matrix_roundtrip",
      "to_matrix(from_matrix(M)) = M for rotation matrices M (built as orient::matrix_from_quat of a "
      "generated q)",
      "48 eps per entry: from_matrix is within 30 eps of angle of M's rotation, plus 4 eps for M being "
      "that rotation only to rounding, which moves every entry by as much (header); to_matrix adds its "
      "own 4 eps, and 10 eps are left for a non-normalizing from_matrix (|q| = 1 +- 5 eps)",
      "to_matrix, from_matrix", "to_matrix, from_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q (M = matrix_from_quat(q))");
        tag_rotation(q);
        const Mat3<T> m = orient::matrix_from_quat(q);
        OC_ASSERT(matrices_close(bk.to_matrix(bk.from_matrix(m)), m, ulps<T>(48)));
      });
  law<B>(
      r, {Capability::from_matrix}, "matrix.from_matrix_is_unit", "from_matrix(M) is a unit quaternion for a rotation matrix M",
      "16 eps relative: a library need not normalize; Shepperd's components are then within 5 eps each and "
      "the radicand term within 4 eps (header), so |q| = 1 within 15 eps, plus the norm's rounding",
      "from_matrix", "from_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q (M = matrix_from_quat(q))");
        tag_rotation(q);
        OC_ASSERT(scalars_close(orient::norm(bk.from_matrix(orient::matrix_from_quat(q))), T(1), ulps<T>(16), T(1)));
      });
  law<B>(
      r, {Capability::to_matrix, Capability::from_matrix}, "matrix.from_matrix_sign_blind",
      "from_matrix(to_matrix(q)) and from_matrix(to_matrix(-q)) are the same rotation: the matrix forgets "
      "the sign of q, and decoding must not depend on which sign produced it",
      "80 eps (angle): each side is within 40 eps of q as a rotation (matrix.quat_roundtrip)",
      "to_matrix, from_matrix", "to_matrix, from_matrix", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q");
        tag_rotation(q);
        OC_ASSERT(rotations_close(bk.from_matrix(bk.to_matrix(-q)), bk.from_matrix(bk.to_matrix(q)), ulps<T>(80)));
      });

  // ---- nearest rotation (Frobenius) ----
  law<B>(
      r, {Capability::nearest_rotation}, "matrix.nearest_rotation_is_rotation",
      "nearest_rotation(M) is orthonormal with determinant +1, for slightly non-orthogonal M (entries "
      "perturbed by up to 2^-4)",
      "32 eps for max|R^T R - I| and for |det R - 1|: a rotation assembled from a unit quaternion is "
      "orthonormal to 16 eps (matrix.of_quat_is_orthonormal) and its determinant within 24 eps; a product "
      "U V^T of two computed orthogonal factors (SVD-based libraries) adds the two factors' errors, 16 eps each",
      "nearest_rotation", "nearest_rotation", [](auto tag) {
        OC_BACKEND(tag);
        const Mat3<T> m = *gen::near_rotation_matrix<T>().as("M");
        matrix_laws_detail::tag_orthogonality(m);
        OC_ASSERT(matrix_laws_detail::rotation_within(bk.nearest_rotation(m), ulps<T>(32)));
      });
  law<B>(
      r, {Capability::nearest_rotation}, "matrix.nearest_rotation_fixes_rotations", "nearest_rotation(R) = R for a rotation matrix R",
      "32 eps per entry: R is a rotation to 4 eps per entry, so its nearest rotation is within 4 eps "
      "(per entry) of it; the problem is well conditioned (for Bar-Itzhack's 4x4 matrix K of a rotation the "
      "eigenvalues are 3, -1, -1, -1: gap 4 against |K| = 3, so the eigenvector moves by about the rounding of "
      "K and of the eigensolver, ~10 eps, i.e. 20 eps of angle); assembling the matrix adds 4 eps",
      "nearest_rotation", "nearest_rotation", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q (R = matrix_from_quat(q))");
        tag_rotation(q);
        const Mat3<T> m = orient::matrix_from_quat(q);
        OC_ASSERT(matrices_close(bk.nearest_rotation(m), m, ulps<T>(32)));
      });
  law<B>(
      r, {Capability::nearest_rotation}, "matrix.nearest_rotation_removes_symmetric_perturbation",
      "nearest_rotation(R (I + S)) = R for a rotation R and a small symmetric S (|S_ij| <= 1/8, so I + S is "
      "positive definite): R (I + S) is a polar decomposition, and its orthogonal factor is the nearest "
      "orthogonal matrix; with det R = +1 it is the nearest rotation",
      "64 eps per entry: M = R (I + S) is formed with entries within 10 eps of the exact product of the rounded "
      "R (three 4-eps entries of R times entries of I + S summing to <= 1 + 3/8, plus 3 roundings), and R is a "
      "rotation only to 4 eps; the polar factor moves by at most 2/(s2 + s3) <= 1.6 times a perturbation "
      "(Higham, Functions of Matrices, Thm 8.9; s2 + s3 >= 2 (1 - 3/8)), and the nearest-rotation solver "
      "rounds as in nearest_rotation_fixes_rotations; 1.6 x 10 + 4 + 32 = 52 < 64",
      "nearest_rotation", "nearest_rotation", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q (R = matrix_from_quat(q))");
        const T size = gen::draw(gen::log_uniform<T>(-40, -4), "size of S");
        // The six distinct entries of the symmetric S, each size times a factor in [-1, 1].
        constexpr const char* entry[6] = {"S00", "S01", "S02", "S11", "S12", "S22"};
        T e[6];
        for (int i = 0; i < 6; ++i)
          e[i] = T(size * T(gen::draw(gen::real_in<T>(T(-1), T(1)), std::string(entry[i]) + " / size of S")));
        const Mat3<T> s = Mat3<T>::from_rows({e[0], e[1], e[2]}, {e[1], e[3], e[4]}, {e[2], e[4], e[5]});
        const Mat3<T> rot = orient::matrix_from_quat(q);
        const Mat3<T> m = rot * (Mat3<T>::identity() + s);
        tag_rotation(q);
        RC_TAG(size < T(1e-9) ? "perturbation: < 1e-9" : (size < T(1e-3) ? "perturbation: < 1e-3" : "perturbation: >= 1e-3"));
        OC_ASSERT(matrices_close(bk.nearest_rotation(m), rot, ulps<T>(64)));
      });
  law<B>(
      r, {Capability::nearest_rotation}, "matrix.nearest_rotation_is_nearest",
      "|nearest_rotation(M) - M|_F <= |G - M|_F for the other repairs G = orthonormalize(M) (Gram-Schmidt) "
      "and G = to_matrix(from_matrix(M)) (Shepperd's quaternion of a non-rotation), both computed by orient "
      "as competitors, for slightly non-orthogonal M",
      "96 eps (absolute, distances of matrices with entries <= 1.2): the backend's result is within 32 eps per "
      "entry of the exact nearest rotation (nearest_rotation_fixes_rotations; the perturbed M keeps K's "
      "eigengap near 4), i.e. 3 x 32 = 96 eps in Frobenius norm, which bounds how much it can lose against "
      "the exact minimum; each competitor is orthonormal to a few eps, so it is within a few eps of a rotation "
      "that is at least as far from M as the exact nearest one; the distances' own rounding is < 1 eps",
      "nearest_rotation", "nearest_rotation", [](auto tag) {
        OC_BACKEND(tag);
        const Mat3<T> m = *gen::near_rotation_matrix<T>().as("M");
        matrix_laws_detail::tag_orthogonality(m);
        const T tol = ulps<T>(96);
        const T d = matrix_laws_detail::frobenius_distance(bk.nearest_rotation(m), m);
        const T d_gram_schmidt = matrix_laws_detail::frobenius_distance(orient::orthonormalized(m), m);
        const T d_shepperd = matrix_laws_detail::frobenius_distance(orient::matrix_from_quat(orient::quat_from_matrix(m)), m);
        RC_CLASSIFY(d_gram_schmidt > T(d + tol), "Gram-Schmidt measurably farther");
        RC_CLASSIFY(d_shepperd > T(d + tol), "Shepperd's quaternion measurably farther");
        if (!(d <= T(d_gram_schmidt + tol)))
          RC_FAIL("nearest rotation at distance " + exact(d) + " > Gram-Schmidt's " + exact(d_gram_schmidt) + " + " +
                  exact(tol));
        if (!(d <= T(d_shepperd + tol)))
          RC_FAIL("nearest rotation at distance " + exact(d) + " > Shepperd's " + exact(d_shepperd) + " + " + exact(tol));
      });

  // ---- Gram-Schmidt (mat3.hpp: the seed's repair, slide 13) ----
  law<B>(
      r, {Capability::orthonormalize}, "matrix.gram_schmidt_is_rotation",
      "orthonormalize(M) (Gram-Schmidt) is orthonormal with determinant +1, for slightly non-orthogonal M",
      "16 eps for max|G^T G - I| and for |det G - 1|: two unit columns (normalizations, 2 eps each), the "
      "second orthogonal to the first to 3 eps (a projection of nearly orthogonal columns is well "
      "conditioned), and a cross product (3 roundings) or a third projection for the last column",
      "orthonormalize", "orthonormalize", [](auto tag) {
        OC_BACKEND(tag);
        const Mat3<T> m = *gen::near_rotation_matrix<T>().as("M");
        matrix_laws_detail::tag_orthogonality(m);
        OC_ASSERT(matrix_laws_detail::rotation_within(bk.orthonormalize(m), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::orthonormalize}, "matrix.gram_schmidt_fixes_rotations", "orthonormalize(R) = R for a rotation matrix R",
      "24 eps per entry: R's columns are unit and orthogonal to 8 eps (entries within 4 eps of an exact "
      "rotation), so normalizing moves column 0 by <= 8 eps + 2, the projection moves column 1 by <= 8 + 8 eps "
      "(its dot with column 0, then a renormalization), and the cross product of the two differs from column "
      "2 by the same 16 eps plus 3 roundings",
      "orthonormalize", "orthonormalize", [](auto tag) {
        OC_BACKEND(tag);
        const Quat<T> q = *gen::rotation<T>().as("q (R = matrix_from_quat(q))");
        tag_rotation(q);
        const Mat3<T> m = orient::matrix_from_quat(q);
        OC_ASSERT(matrices_close(bk.orthonormalize(m), m, ulps<T>(24)));
      });
  law<B>(
      r, {Capability::orthonormalize}, "matrix.gram_schmidt_keeps_first_column_direction",
      "column 0 of orthonormalize(M) is column 0 of M normalized, for slightly non-orthogonal M scaled by "
      "2^-20 .. 2^20 (Gram-Schmidt depends on the column order: the first column keeps its direction)",
      "8 eps relative: two independent normalizations of the same vector (orient's for the reference), each "
      "within 3 eps (|v|^2 with 5 roundings, the square root halving that, one division)",
      "orthonormalize", "orthonormalize", [](auto tag) {
        OC_BACKEND(tag);
        const T scale = gen::draw(gen::log_uniform<T>(-20, 20), "scale");
        const Mat3<T> m = scale * *gen::near_rotation_matrix<T>().as("M / scale");
        matrix_laws_detail::tag_orthogonality(T(T(1) / scale) * m);
        OC_ASSERT(vectors_close(bk.orthonormalize(m).column(0), orient::normalized(m.column(0)), ulps<T>(8), T(1)));
      });

  // ---- matrix interpolation (slides 13-15) ----
  law<B>(
      r, {Capability::lerp_matrices}, "matrix.halfway_lerp_is_not_rotation",
      "the elementwise halfway matrix (R0 + R1)/2 of two rotations at relative angle theta >= 1/8 is not a "
      "rotation: its orthogonality error max|H^T H - I| is at least sin^2(theta/2)/3 (the seed's slide 13: "
      "the basis vectors get shorter in the middle)",
      "a separation, not a closeness. Derivation: H = R0 (I + R)/2 with R = R0^T R1 the rotation by theta "
      "about n; (I + R)/2 keeps n and acts on the plane perpendicular to n as cos(theta/2) times a rotation by "
      "theta/2, so H^T H - I = -sin^2(theta/2) (I - n n^T), whose largest diagonal entry is "
      "sin^2(theta/2) (1 - min n_i^2) >= (2/3) sin^2(theta/2) (the 1 - n_i^2 sum to 2). Asserted > half of "
      "that, sin^2(theta/2)/3 >= 1.3e-3, far above rounding (< 64 eps)",
      "lerp_matrices", "lerp_matrices", [](auto tag) {
        OC_BACKEND(tag);
        T theta(0);
        const auto [q0, q1] = matrix_laws_detail::draw_separated_pair<T>(theta, T(0));
        RC_TAG(theta == orient::pi<T>() ? "relative angle: pi (H has rank 1)"
                                        : (T(orient::pi<T>() - theta) < T(1e-3) ? "relative angle: near pi"
                                                                               : "relative angle: generic"));
        const Mat3<T> h = bk.lerp_matrices(orient::matrix_from_quat(q0), orient::matrix_from_quat(q1), T(0.5));
        const T sh = orient::math::sin(T(theta / T(2)));
        const T bound = T(sh * sh / T(3));
        const T err = orient::orthogonality_error(h);
        if (!(err > bound)) RC_FAIL("orthogonality error " + exact(err) + " <= sin^2(theta/2)/3 = " + exact(bound));
      });
  law<B>(
      r, {Capability::lerp_matrices, Capability::orthonormalize}, "matrix.gram_schmidt_repairs_halfway_lerp",
      "orthonormalize((R0 + R1)/2) is a rotation for two rotations at relative angle theta in [1/8, pi - 2^-10] "
      "(the seed's slide 13 repair). Near pi the halfway matrix is close to rank 1 (R0 n n^T), so its first "
      "two columns are nearly parallel (down to an angle of about 2^-11): this is where a single "
      "Gram-Schmidt pass loses orthogonality. At pi itself it has rank 1, a degenerate input (excluded)",
      "16 eps, as gram_schmidt_is_rotation: a Gram-Schmidt with re-orthogonalization (twice is enough) is "
      "orthonormal to a few eps for any input whose columns are not parallel to working precision",
      "lerp_matrices, orthonormalize", "lerp_matrices, orthonormalize", [](auto tag) {
        OC_BACKEND(tag);
        T theta(0);
        const auto [q0, q1] = matrix_laws_detail::draw_separated_pair<T>(theta, orient::math::ldexp(T(1), -10));
        RC_TAG(T(orient::pi<T>() - theta) < T(1e-2) ? "relative angle: near pi (within 1e-2)" : "relative angle: generic");
        const Mat3<T> h = bk.lerp_matrices(orient::matrix_from_quat(q0), orient::matrix_from_quat(q1), T(0.5));
        OC_ASSERT(matrix_laws_detail::rotation_within(bk.orthonormalize(h), ulps<T>(16)));
      });
  law<B>(
      r, {Capability::interpolate_matrices}, "matrix.matrix_interpolation_is_slerp",
      "interpolate_matrices(M0, M1, t) = to_matrix(slerp(q0, q1, t, shortest path)) for M_i = "
      "orient::matrix_from_quat(q_i), t in [0, 1] (the slerp computed by orient in T), and the result is a "
      "rotation. When the relative angle is within 128 eps of pi the shorter way round is not determined by "
      "the rounded matrices, and the result must then match slerp toward q1 or toward -q1",
      "64 eps per entry and 48 eps of orthogonality: M0^T M1 is formed from 4-eps entries (12 eps per entry "
      "with the product's rounding), its logarithm is within 30 eps of angle (Shepperd, header), scaling the "
      "angle by t <= 1 and re-exponentiating adds 4 eps, the product with M0 another 12 eps; the reference "
      "slerp and its matrix carry 8 eps. Orthogonality: M0 and the incremental rotation are each orthonormal "
      "to 16 eps, the product adds both plus its rounding. Path ambiguity: the inputs represent q0, q1 only "
      "to 8 eps of angle each and the relative rotation is computed to ~40 eps",
      "interpolate_matrices", "interpolate_matrices", [](auto tag) {
        OC_BACKEND(tag);
        const auto [q0, q1] = *gen::rotation_pair<T>().as("rotations (q0, q1)");
        const T t = gen::draw(gen::unit_real<T>(), "t");
        tag_pair(q0, q1);
        const Mat3<T> got = bk.interpolate_matrices(orient::matrix_from_quat(q0), orient::matrix_from_quat(q1), t);
        OC_ASSERT(matrix_laws_detail::rotation_within(got, ulps<T>(48)));
        const T tol = ulps<T>(64);
        const Mat3<T> want = orient::matrix_from_quat(orient::slerp(q0, q1, t, orient::Path::shortest));
        const bool ambiguous = T(orient::pi<T>() - orient::angle_between(q0, q1)) <= ulps<T>(128);
        RC_CLASSIFY(ambiguous, "relative angle within 128 eps of pi: either way round");
        if (ambiguous) {
          const Mat3<T> other = orient::matrix_from_quat(orient::slerp(q0, -q1, t, orient::Path::as_given));
          const Mat3<T> one = orient::matrix_from_quat(orient::slerp(q0, q1, t, orient::Path::as_given));
          const Verdict v1 = matrices_close(got, one, tol);
          if (!v1) OC_ASSERT(matrices_close(got, other, tol));
        } else {
          OC_ASSERT(matrices_close(got, want, tol));
        }
      });
  law<B>(
      r, {Capability::interpolate_matrices}, "matrix.matrix_interpolation_endpoints",
      "interpolate_matrices(M0, M1, 0) = M0 and interpolate_matrices(M0, M1, 1) = M1",
      "64 eps per entry, as matrix_interpolation_is_slerp (at t = 1 the whole logarithm-exponential round trip "
      "is taken; both ways round reach M1, so there is no path ambiguity here)",
      "interpolate_matrices", "interpolate_matrices", [](auto tag) {
        OC_BACKEND(tag);
        const auto [q0, q1] = *gen::rotation_pair<T>().as("rotations (q0, q1)");
        tag_pair(q0, q1);
        const Mat3<T> m0 = orient::matrix_from_quat(q0), m1 = orient::matrix_from_quat(q1);
        OC_ASSERT(matrices_close(bk.interpolate_matrices(m0, m1, T(0)), m0, ulps<T>(64)));
        OC_ASSERT(matrices_close(bk.interpolate_matrices(m0, m1, T(1)), m1, ulps<T>(64)));
      });
}

}  // namespace orientcheck
