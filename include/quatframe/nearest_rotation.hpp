// quatframe estimation: the rotation nearest to any 3×3 matrix (the orthogonal polar factor, by
// Eigen's JacobiSVD), for scaled, sheared or drifted matrices — what scipy's from_matrix accepts.
//
// For M = U·diag(σ1, σ2, σ3)·Vᵀ (σ1 ≥ σ2 ≥ σ3 ≥ 0), the rotation R minimising the Frobenius norm
// ‖M − R‖ is U·diag(1, 1, det(U·Vᵀ))·Vᵀ (Higham, "Functions of Matrices", §8.1; for det M > 0 it is
// the orthogonal polar factor, the R of M = R·(MᵀM)^½). It is unique when det M > 0. A matrix with
// det M ≤ 0 is refused (Error(reflection)): it mirrors a frame (a left-handed axis set, a sign
// error in one axis), and the nearest rotation to a mirror is another frame altogether — a
// silently wrong answer. M is ^A_B M as everywhere (its columns A's axes written in B).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "error.hpp"
#include "frame_rotation.hpp"
#include "matrix.hpp"

namespace quatframe {

/// The nearest rotation to a matrix, and how far it moved.
template <typename T = double>
struct NearestRotation {
  Quaternion<T> rotation;      ///< unit, of `matrix`
  Matrix3<T> matrix;           ///< the rotation matrix R
  T distance;                  ///< ‖M − R‖ (Frobenius): 0 for a rotation, ‖s − 1‖·√3 for s·R
  Vector3<T> singular_values;  ///< σ1 ≥ σ2 ≥ σ3 of M (all 1 for a rotation)
};

/// The rotation R nearest to m in the Frobenius norm. Throws Error(non_finite) for a NaN or an
/// infinite entry (naming it) and Error(reflection) when det m ≤ 0 (a mirror, or a singular matrix
/// whose nearest rotation is not unique), saying which.
template <typename T>
[[nodiscard]] NearestRotation<T> nearest_rotation(const Matrix3<T>& m) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      if (!detail::is_finite(m(row, col))) {
        detail::raise(ErrorCode::non_finite, "matrix entry (" + std::to_string(row + 1) + "," +
                                                 std::to_string(col + 1) + ") is NaN or infinite");
      }
    }
  }
  const Eigen::JacobiSVD<Matrix3<T>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // A copy: through a reference GCC 12 warns that an entry may be uninitialised (it is not).
  const Vector3<T> sigma = svd.singularValues();  // NOLINT(performance-unnecessary-copy-initialization)
  const T det = m.determinant();
  // The sign of det m is that of det(U·Vᵀ) unless m is singular, where the product of the
  // singular values decides (σ3 = 0, or rounding below it).
  if (!(det > T(0)) || !(sigma(2) > T(0))) {
    detail::raise(ErrorCode::reflection, "matrix has determinant " + detail::str(det) + " (singular values " +
                                             detail::str(sigma(0)) + ", " + detail::str(sigma(1)) + ", " +
                                             detail::str(sigma(2)) + "): " +
                                             (det < T(0) ? "it mirrors a frame, and no rotation is near it"
                                                         : "it is singular, and its nearest rotation is not unique"));
  }
  const Matrix3<T>& u = svd.matrixU();
  const Matrix3<T>& v = svd.matrixV();
  Vector3<T> d(T(1), T(1), (u * v.transpose()).determinant() < T(0) ? T(-1) : T(1));
  const Matrix3<T> r = u * d.asDiagonal() * v.transpose();
  const T distance = (m - r).norm();
  Quaternion<T> q = detail::quaternion_from_valid_matrix(r).normalized();
  return {q, matrix_from_quaternion(q), distance, sigma};
}

/// ^A_B q of the rotation nearest to m (see nearest_rotation): from_matrix for a matrix that is
/// only approximately a rotation, as scipy's from_matrix.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_matrix_projected(const Matrix3<T>& m) {
  return nearest_rotation(m).rotation;
}

/// The typed form: FrameRotation<To, From> of the rotation nearest to ^From_To M.
template <typename To, typename From, typename T>
[[nodiscard]] FrameRotation<To, From, T> nearest_frame_rotation(const Matrix3<T>& m_From_To) {
  return FrameRotation<To, From, T>::from_unit_quaternion_unchecked(nearest_rotation(m_From_To).rotation);
}

}  // namespace quatframe
