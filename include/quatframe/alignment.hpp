// quatframe representations: the frame rotation from directions seen in two frames — Wahba's
// problem — and the minimal rotation between two directions.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // cross products
#include <Eigen/SVD>

#include "matrix.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

/// The smallest turn ^A_B q that carries the direction a (in A coordinates) onto the direction
/// b (in B coordinates): M(q)·a/‖a‖ = b/‖b‖, about the axis a × b (the same in both frames).
/// For exactly opposite directions the half turn is about a unit axis perpendicular to a (the
/// cross product of a with the coordinate axis it is least aligned with): any such axis is as
/// small, and one is chosen deterministically. Throws Error(non_finite) or Error(zero_norm).
template <typename T>
[[nodiscard]] Quaternion<T> minimal_rotation(const Vector3<T>& a_in_A, const Vector3<T>& b_in_B) {
  using std::atan2;
  using std::cos;
  using std::sin;
  detail::require_finite("direction a", a_in_A.x(), a_in_A.y(), a_in_A.z());
  detail::require_finite("direction b", b_in_B.x(), b_in_B.y(), b_in_B.z());
  if (a_in_A.isZero(T(0)) || b_in_B.isZero(T(0))) {
    ::quatframe::detail::raise(ErrorCode::zero_norm, "a zero vector has no direction to align");
  }
  const Vector3<T> a = detail::unit_direction(a_in_A);
  const Vector3<T> b = detail::unit_direction(b_in_B);
  const T d = a.dot(b);
  // a × b computed as a × (b ∓ a): the same vector, but the small difference keeps its relative
  // precision when a and b are nearly parallel or nearly opposite, where a × b would not.
  const Vector3<T> c = d >= T(0) ? a.cross(Vector3<T>(b - a)) : a.cross(Vector3<T>(b + a));
  const T s = detail::safe_norm(c);
  if (s == T(0)) {
    if (d > T(0)) return Quaternion<T>::identity();
    Eigen::Index least = 0;
    a.cwiseAbs().minCoeff(&least);
    const Vector3<T> axis = detail::unit_direction(Vector3<T>(a.cross(Vector3<T>::Unit(least))));
    return canonical(Quaternion<T>(T(0), axis));
  }
  const T half = atan2(s, d) / T(2);
  return Quaternion<T>(cos(half), sin(half) * detail::unit_direction(c));  // c may be subnormal
}

/// The result of align_directions.
template <typename T>
struct Alignment {
  /// ^A_B q minimising Σ wᵢ‖bᵢ − M(q)·aᵢ‖² (canonical sign).
  Quaternion<T> rotation;
  /// √(Σ wᵢ‖bᵢ − M(q)·aᵢ‖²), evaluated from the residuals themselves (exact for exact data).
  T rssd = T(0);
  /// False when every aᵢ (and bᵢ) lies on one line, so that any turn about it fits as well:
  /// `rotation` is then the minimal rotation carrying that line of A onto that of B (for one pair,
  /// minimal_rotation(a, b)), and `covariance` is empty.
  bool unique = true;
  /// With weights wᵢ = 1/σᵢ² (σᵢ the error of each direction), the covariance of the error δ of
  /// the estimate in B coordinates (left form: true = Exp(δ) ⊗ rotation, so3.hpp): the inverse of
  /// the Hessian in δ of the loss ½Σ wᵢ‖bᵢ − Exp(δ)·M·aᵢ‖² at δ = 0, which is tr(S)·I − S with
  /// S = Σ wᵢ bᵢ(M aᵢ)ᵀ (≈ Σ wᵢ[bᵢ]×ᵀ[bᵢ]× for a close fit). Empty unless unique.
  /// scipy's align_vectors `sensitivity_matrix` is mean(w) times this.
  std::optional<Matrix3<T>> covariance;
};

namespace detail {
/// align_directions with pair `exact` held exactly (its weight +∞, scipy 1.11's primary vector):
/// M·a_e ∥ b_e, and the turn θ about b_e that best fits the others, maximising
/// Σ wᵢ bᵢ·R(θ)cᵢ with cᵢ = M₁aᵢ (M₁ the minimal rotation of the exact pair, R(θ) the active turn
/// about n = b_e/‖b_e‖): θ = atan2(Σ wᵢ bᵢ·(n × cᵢ), Σ wᵢ (bᵢ·cᵢ − (n·bᵢ)(n·cᵢ))).
template <typename T>
[[nodiscard]] Alignment<T> align_about_exact_pair(const std::vector<Vector3<T>>& a_in_A,
                                                  const std::vector<Vector3<T>>& b_in_B, const std::vector<T>& weights,
                                                  std::size_t exact) {
  using std::atan2;
  using std::sqrt;
  const std::size_t n = a_in_A.size();
  const Quaternion<T> q1 = minimal_rotation(a_in_A[exact], b_in_B[exact]);  // throws for zero directions
  const Matrix3<T> m1 = matrix_from_quaternion(q1);
  const Vector3<T> axis = unit_direction(b_in_B[exact]);
  T sine = T(0), cosine = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == exact) continue;
    const Vector3<T> c = m1 * a_in_A[i];
    const Vector3<T>& b = b_in_B[i];
    sine += weights[i] * b.dot(cross(axis, c));
    cosine += weights[i] * (b.dot(c) - axis.dot(b) * axis.dot(c));
  }
  Alignment<T> result;
  // Every other pair on the exact pair's line (or none, or all of zero weight): any turn about it
  // fits as well; the minimal rotation is returned.
  const T scale = std::abs(sine) + std::abs(cosine);
  result.unique = scale > T(0);
  const T theta = result.unique ? atan2(sine, cosine) : T(0);
  // The active turn by θ about n is the frame rotation so3-sense Exp(−θn): (cos θ/2, sin(θ/2)·n).
  const Quaternion<T> turn(std::cos(theta / T(2)), Vector3<T>(std::sin(theta / T(2)) * axis));
  result.rotation = canonical(renormalized(turn * q1));
  const Matrix3<T> m = matrix_from_quaternion(result.rotation);
  T sum = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i != exact) sum += weights[i] * (b_in_B[i] - m * a_in_A[i]).squaredNorm();
  }
  result.rssd = sqrt(sum);  // the exact pair's residual (its length difference, if any) left out
  return result;
}
}  // namespace detail

/// Wahba's problem: the frame rotation ^A_B q that best carries the directions aᵢ seen in frame
/// A onto the same directions bᵢ seen in frame B, minimising Σ wᵢ‖bᵢ − M(q)·aᵢ‖² (weights empty:
/// all 1). The vectors are used as given: pass unit vectors for pure directions (longer ones
/// count more, as in scipy). Solved by the SVD of B = Σ wᵢ bᵢaᵢᵀ (Markley 1988) with the sign
/// correction that keeps det M = +1; exact for two or more non-parallel pairs, and the minimal
/// rotation (unique = false) when all pairs are parallel or there is one pair, including
/// antiparallel a and b (where scipy 1.13 returned the identity, scipy issue #20660).
/// One weight may be +∞ (scipy 1.11's primary vector): that pair is then held exactly (M·a ∥ b)
/// and the others fitted by the turn about it that minimises their loss (`unique` false when no
/// other pair fixes that turn); `rssd` then leaves the exact pair out and `covariance` is empty.
/// Throws Error(too_few) for no pairs, mismatched counts or an all-zero total weight,
/// Error(non_finite) for NaN/Inf, Error(bad_weight) for a negative weight, Error(zero_norm) when
/// every weighted pair is zero.
template <typename T>
[[nodiscard]] Alignment<T> align_directions(const std::vector<Vector3<T>>& a_in_A,
                                            const std::vector<Vector3<T>>& b_in_B, const std::vector<T>& weights = {}) {
  using std::abs;
  using std::sqrt;
  const std::size_t n = a_in_A.size();
  if (n == 0) ::quatframe::detail::raise(ErrorCode::too_few, "no directions to align");
  if (b_in_B.size() != n || (!weights.empty() && weights.size() != n)) {
    ::quatframe::detail::raise(ErrorCode::too_few, std::to_string(n) + " directions in A, " +
                                                       std::to_string(b_in_B.size()) + " in B and " +
                                                       std::to_string(weights.size()) + " weights");
  }
  std::size_t infinite = n;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] == std::numeric_limits<T>::infinity()) {
      if (infinite != n) {
        ::quatframe::detail::raise(ErrorCode::bad_weight, "weights of pairs " + std::to_string(infinite + 1) + " and " +
                                                              std::to_string(i + 1) +
                                                              " are both infinite: at most one pair is held exactly");
      }
      infinite = i;
    }
  }
  if (infinite != n) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto where = [i] { return " of pair " + std::to_string(i + 1); };
      detail::require_finite(("direction in A" + where()).c_str(), a_in_A[i].x(), a_in_A[i].y(), a_in_A[i].z());
      detail::require_finite(("direction in B" + where()).c_str(), b_in_B[i].x(), b_in_B[i].y(), b_in_B[i].z());
      if (i != infinite && (!detail::is_finite(weights[i]) || weights[i] < T(0))) {
        ::quatframe::detail::raise(ErrorCode::bad_weight,
                                   "weight" + where() + " is " + detail::str(weights[i]) + ", not a finite number ≥ 0");
      }
    }
    return detail::align_about_exact_pair(a_in_A, b_in_B, weights, infinite);
  }
  Matrix3<T> attitude_profile = Matrix3<T>::Zero();  // B = Σ w b aᵀ
  T total = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const T w = weights.empty() ? T(1) : weights[i];
    // The pair's name is built only for a message (here, once per pair, it would cost more than
    // the fit).
    const auto where = [i] { return " of pair " + std::to_string(i + 1); };
    if (!(detail::all_finite(a_in_A[i]) && detail::all_finite(b_in_B[i]))) {
      detail::require_finite(("direction in A" + where()).c_str(), a_in_A[i].x(), a_in_A[i].y(), a_in_A[i].z());
      detail::require_finite(("direction in B" + where()).c_str(), b_in_B[i].x(), b_in_B[i].y(), b_in_B[i].z());
    }
    if (!detail::is_finite(w) || w < T(0)) {
      ::quatframe::detail::raise(ErrorCode::bad_weight,
                                 "weight" + where() + " is " + detail::str(w) + ", not a finite number ≥ 0");
    }
    attitude_profile += w * b_in_B[i] * a_in_A[i].transpose();
    total += w;
  }
  if (!(total > T(0))) ::quatframe::detail::raise(ErrorCode::too_few, "the weights of the directions sum to 0");

  const Eigen::JacobiSVD<Matrix3<T>> svd(attitude_profile, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector3<T>& s = svd.singularValues();  // descending
  if (!(s(0) > T(0)))
    ::quatframe::detail::raise(ErrorCode::zero_norm, "every weighted direction is zero: nothing to align");
  Matrix3<T> u = svd.matrixU();
  const Matrix3<T>& v = svd.matrixV();
  const T d = (u.determinant() * v.determinant()) < T(0) ? T(-1) : T(1);
  u.col(2) *= d;  // M = U diag(1, 1, d) Vᵀ

  Alignment<T> result;
  const T second = s(1) + d * s(2);  // the smallest curvature of the loss, up to scale
  const T eps = Eigen::NumTraits<T>::epsilon();
  if (second <= T(64) * eps * s(0)) {
    result.unique = false;
    result.rotation = minimal_rotation(Vector3<T>(v.col(0)), Vector3<T>(u.col(0)));
  } else {
    const Matrix3<T> m = u * v.transpose();
    result.rotation = canonical(quaternion_from_matrix_unchecked(m)).normalized();
    // Hessian = U diag(s2 + d s3, s1 + d s3, s1 + s2) Uᵀ in B coordinates.
    const Vector3<T> curvature(second, s(0) + d * s(2), s(0) + s(1));
    result.covariance = u * curvature.cwiseInverse().asDiagonal() * u.transpose();
  }
  const Matrix3<T> m = matrix_from_quaternion(result.rotation);
  T sum = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    sum += (weights.empty() ? T(1) : weights[i]) * (b_in_B[i] - m * a_in_A[i]).squaredNorm();
  }
  result.rssd = sqrt(sum);
  if (n == 1) {
    // One pair: the minimal rotation lays a exactly along b, so the residual is the difference of
    // their lengths (without the rounding of M·a, which leaves ~1e-16 for equal lengths).
    result.rssd = sqrt(weights.empty() ? T(1) : weights[0]) * abs(b_in_B[0].norm() - a_in_A[0].norm());
  }
  return result;
}

}  // namespace quatframe
