// orient/nearest_rotation.hpp — the rotation nearest to an arbitrary 3×3 matrix.
//
// The nearest rotation R to M in the Frobenius norm maximizes tr(Rᵀ·M) over SO(3). Writing R as
// the matrix of a unit quaternion q turns tr(Rᵀ·M) into the quadratic form qᵀ·K·q with the
// symmetric 4×4 matrix (Bar-Itzhack 2000; the same K as in Horn's absolute orientation), in the
// order (w, x, y, z):
//   K = [ m00+m11+m22   m21−m12       m02−m20       m10−m01     ]
//       [ m21−m12       m00−m11−m22   m01+m10       m02+m20     ]
//       [ m02−m20       m01+m10      −m00+m11−m22   m12+m21     ]
//       [ m10−m01       m02+m20       m12+m21      −m00−m11+m22 ]
// so q is the eigenvector of K's largest eigenvalue. Unlike Gram–Schmidt, the result does not
// depend on the column order, and it is the nearest rotation also for a reflecting M (where a
// polar decomposition would return the nearest orthogonal matrix, a reflection).
#pragma once

#include <array>

#include <orient/checked.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/quat_matrix.hpp>

namespace orient {

namespace detail {

/// Eigen-decomposition of a symmetric 4×4 matrix by cyclic Jacobi rotations.
/// On return `a` holds the eigenvalues on its diagonal and the columns of `v` the eigenvectors.
/// Converges quadratically; a sweep count of 64 is far more than the ~6–10 sweeps a 4×4 needs in
/// any precision (each sweep roughly squares the off-diagonal norm), so the cap only guards
/// against non-finite input.
template <class T>
inline void jacobi_eigen4(std::array<std::array<T, 4>, 4>& a, std::array<std::array<T, 4>, 4>& v) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) v[i][j] = T(i == j ? 1 : 0);
  for (int sweep = 0; sweep < 64; ++sweep) {
    T off(0), diag(0);
    for (int i = 0; i < 4; ++i) {
      diag += a[i][i] * a[i][i];
      for (int j = i + 1; j < 4; ++j) off += a[i][j] * a[i][j];
    }
    // Stop when the off-diagonal part is negligible against the diagonal: below ε² relative
    // in squared norm, i.e. every remaining rotation would change the eigenvalues by < ε.
    if (!(off > eps<T>() * eps<T>() * diag)) break;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == T(0)) continue;
        // Rutishauser's stable rotation: θ = (a_qq − a_pp)/(2a_pq), t = sgn(θ)/(|θ| + √(θ²+1)).
        const T theta = T((a[q][q] - a[p][p]) / (T(2) * a[p][q]));
        const T at = math::abs(theta);
        // For |θ| > 1/ε, θ² would overflow for nothing: t ≈ 1/(2θ) to full precision there.
        const T t = at > T(1) / eps<T>() ? T(T(1) / (T(2) * theta))
                                          : math::copysign(T(T(1) / (at + math::sqrt(T(theta * theta + T(1))))), theta);
        const T c = T(T(1) / math::sqrt(T(t * t + T(1))));
        const T s = T(t * c);
        for (int k = 0; k < 4; ++k) {
          const T akp = a[k][p], akq = a[k][q];
          a[k][p] = T(c * akp - s * akq);
          a[k][q] = T(s * akp + c * akq);
        }
        for (int k = 0; k < 4; ++k) {
          const T apk = a[p][k], aqk = a[q][k];
          a[p][k] = T(c * apk - s * aqk);
          a[q][k] = T(s * apk + c * aqk);
        }
        for (int k = 0; k < 4; ++k) {
          const T vkp = v[k][p], vkq = v[k][q];
          v[k][p] = T(c * vkp - s * vkq);
          v[k][q] = T(s * vkp + c * vkq);
        }
      }
    }
  }
}

template <class T>
struct NearestRotationSolution {
  Quat<T> q;
  T largest, second;  // the two largest eigenvalues of K
};

template <class T>
inline NearestRotationSolution<T> nearest_rotation_solve(const Mat3<T>& m) {
  std::array<std::array<T, 4>, 4> k{{
      {T(m(0, 0) + m(1, 1) + m(2, 2)), T(m(2, 1) - m(1, 2)), T(m(0, 2) - m(2, 0)), T(m(1, 0) - m(0, 1))},
      {T(m(2, 1) - m(1, 2)), T(m(0, 0) - m(1, 1) - m(2, 2)), T(m(0, 1) + m(1, 0)), T(m(0, 2) + m(2, 0))},
      {T(m(0, 2) - m(2, 0)), T(m(0, 1) + m(1, 0)), T(-m(0, 0) + m(1, 1) - m(2, 2)), T(m(1, 2) + m(2, 1))},
      {T(m(1, 0) - m(0, 1)), T(m(0, 2) + m(2, 0)), T(m(1, 2) + m(2, 1)), T(-m(0, 0) - m(1, 1) + m(2, 2))},
  }};
  std::array<std::array<T, 4>, 4> v;
  jacobi_eigen4(k, v);
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (k[i][i] > k[best][best]) best = i;
  int second = best == 0 ? 1 : 0;
  for (int i = 0; i < 4; ++i)
    if (i != best && k[i][i] > k[second][second]) second = i;
  return {canonical(normalized(Quat<T>{v[0][best], v[1][best], v[2][best], v[3][best]})), k[best][best],
          k[second][second]};
}

}  // namespace detail

/// The unit quaternion of the rotation nearest to m (Frobenius norm), for any finite m.
/// Returned with canonical sign (w ≥ 0). A rotation matrix is returned unchanged to rounding.
/// Defined result for degenerate input: when the nearest rotation is not unique (the two
/// largest eigenvalues of K coincide, e.g. m = 0, or m = diag(1, −1, −1)·(reflection)), one of
/// the nearest rotations, deterministically; nearest_rotation_checked reports it as singular.
/// Non-finite input gives NaN.
template <class T>
inline Quat<T> nearest_rotation_quat(const Mat3<T>& m) {
  if (!isfinite(m)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {nan, nan, nan, nan};
  }
  return detail::nearest_rotation_solve(m).q;
}

/// The rotation matrix nearest to m (Frobenius norm): matrix_from_quat(nearest_rotation_quat(m)).
template <class T>
inline Mat3<T> nearest_rotation(const Mat3<T>& m) {
  return matrix_from_quat(nearest_rotation_quat(m));
}

/// nearest_rotation(m), or an error: non_finite, or singular when the nearest rotation is not
/// unique to working precision — the gap between K's two largest eigenvalues is at most
/// 64·ε·(|λ₁| + 1): an eigenvector's error is about ε·‖K‖/gap, so below that gap the result
/// would carry an O(1) error.
template <class T>
inline Checked<Mat3<T>> nearest_rotation_checked(const Mat3<T>& m) {
  if (!isfinite(m)) return Error::non_finite;
  const detail::NearestRotationSolution<T> s = detail::nearest_rotation_solve(m);
  if (!(T(s.largest - s.second) > T(64) * eps<T>() * T(math::abs(s.largest) + T(1)))) return Error::singular;
  return matrix_from_quat(s.q);
}

}  // namespace orient
