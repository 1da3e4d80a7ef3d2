// quatframe representations: the mean of many estimates of one frame rotation ^A_B q.
//
// Two means, both invariant to the sign of each quaternion (q and −q are the same rotation) and
// to which of the frames is called A (the mean of the inverses is the inverse of the mean):
//  * chordal (Markley, Cheng, Crassidis & Oshman 2007, "Averaging quaternions"): the unit
//    eigenvector of the largest eigenvalue of Σ wᵢ qᵢqᵢᵀ, the rotation whose matrix is nearest
//    in the Frobenius sense; what scipy's Rotation.mean computes. One pass, constant memory.
//  * geodesic (Karcher): the rotation minimising Σ wᵢ·angle(μ, qᵢ)², found by Gauss–Newton
//    steps μ ← μ ⊗ Exp(Σ wᵢ Log(μ⁻¹ ⊗ qᵢ) / Σ wᵢ) from the chordal mean. Needs all the data.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "so3.hpp"
#include "tolerance.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

/// The running sum Σ wᵢ qᵢqᵢᵀ of a chordal mean: add rotations one at a time (from a stream, in
/// constant memory), then ask for mean(). Every add() validates its input and throws before
/// changing anything.
template <typename T>
class ChordalMean {
 public:
  using Matrix4 = Eigen::Matrix<T, 4, 4>;

  /// Adds q (unit within `tol`, normalised first) with weight w ≥ 0. Throws Error(non_finite),
  /// Error(zero_norm) or Error(not_unit) for q (check_unit_quaternion), Error(bad_weight) for a
  /// negative, NaN or infinite weight.
  void add(const Quaternion<T>& q, const T& weight = T(1), const T& tol = default_tolerance<T>()) {
    check_unit_quaternion(q, tol);
    if (!detail::is_finite(weight) || weight < T(0)) {
      ::quatframe::detail::raise(ErrorCode::bad_weight,
                                 "weight " + detail::str(weight) + " is not a finite number ≥ 0");
    }
    const Vector4<T> v = q.normalized().wxyz();
    sum_ += weight * (v * v.transpose());
    total_ += weight;
    ++count_;
  }

  /// Adds n rotations at once: q_wxyz holds 4n numbers, scalar first; weights n numbers, or
  /// null for all 1. The same sum as n add() calls, in one loop without a message built per row.
  /// Validates every row and throws as add() does, naming the row, changing nothing.
  void add_all(const T* q_wxyz, const T* weights, std::size_t n, const T& tol = default_tolerance<T>()) {
    using std::sqrt;
    Matrix4 sum = Matrix4::Zero();  // added to sum_ only once every row has passed
    T total = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      const T w = weights == nullptr ? T(1) : weights[i];
      const Eigen::Map<const Vector4<T>> row(q_wxyz + 4 * i);
      const Quaternion<T> qi(row(0), row(1), row(2), row(3));
      if (const std::optional<ErrorCode> problem = unit_quaternion_problem(qi, tol)) {
        ::quatframe::detail::raise(*problem, "rotation " + std::to_string(i) + ": quaternion " + detail::str(qi.w()) +
                                                 " " + detail::str(qi.x()) + " " + detail::str(qi.y()) + " " +
                                                 detail::str(qi.z()) + " is not a unit quaternion within " +
                                                 detail::str(tol));
      }
      if (!detail::is_finite(w) || w < T(0)) {
        ::quatframe::detail::raise(ErrorCode::bad_weight, "rotation " + std::to_string(i) + ": weight " +
                                                              detail::str(w) + " is not a finite number ≥ 0");
      }
      const Vector4<T> v = (sqrt(w) / row.norm()) * row;  // √w times the normalised qᵢ
      sum.noalias() += v * v.transpose();
      total += w;
    }
    sum_ += sum;
    total_ += total;
    count_ += n;
  }

  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] T total_weight() const { return total_; }

  /// The chordal mean, canonical sign (w ≥ 0). Throws Error(too_few) with no rotations or a
  /// zero total weight, and Error(singular) when the mean is not unique: the two largest
  /// eigenvalues of Σ wᵢqᵢqᵢᵀ equal to rounding (for example two rotations a half turn apart with
  /// equal weights, where every rotation on the geodesic between them is as near).
  [[nodiscard]] Quaternion<T> mean() const {
    using std::abs;
    if (count_ == 0) ::quatframe::detail::raise(ErrorCode::too_few, "no rotations to average");
    if (!(total_ > T(0)))
      ::quatframe::detail::raise(ErrorCode::too_few, "the weights of the rotations to average sum to 0");
    const Eigen::SelfAdjointEigenSolver<Matrix4> solver(sum_ / total_);
    const auto& values = solver.eigenvalues();  // ascending
    const T gap = values(3) - values(2);
    if (gap <= T(16) * Eigen::NumTraits<T>::epsilon() * abs(values(3))) {
      ::quatframe::detail::raise(ErrorCode::singular,
                                 "the mean rotation is not unique: the two largest eigenvalues of Σ w q qᵀ are " +
                                     detail::str(values(3)) + " and " + detail::str(values(2)));
    }
    return canonical(Quaternion<T>::from_wxyz(solver.eigenvectors().col(3)).normalized());
  }

 private:
  Matrix4 sum_ = Matrix4::Zero();
  T total_ = T(0);
  std::size_t count_ = 0;
};

/// The weighted chordal mean of the rotations qs (weights empty: all 1; otherwise one per
/// rotation). Throws as ChordalMean::add and ChordalMean::mean, and Error(too_few) naming the counts when the
/// weights and rotations differ in number.
template <typename T>
[[nodiscard]] Quaternion<T> chordal_mean(const std::vector<Quaternion<T>>& qs, const std::vector<T>& weights = {},
                                         const T& tol = default_tolerance<T>()) {
  if (!weights.empty() && weights.size() != qs.size()) {
    ::quatframe::detail::raise(ErrorCode::too_few, std::to_string(weights.size()) + " weights for " +
                                                       std::to_string(qs.size()) + " rotations");
  }
  ChordalMean<T> acc;
  for (std::size_t i = 0; i < qs.size(); ++i) acc.add(qs[i], weights.empty() ? T(1) : weights[i], tol);
  return acc.mean();
}

/// The result of geodesic_mean.
template <typename T>
struct GeodesicMean {
  Quaternion<T> mean;      ///< the Karcher mean, canonical sign
  int iterations = 0;      ///< Gauss–Newton steps taken
  T last_step = T(0);      ///< the angle (rad) of the last step
  bool converged = false;  ///< last_step fell below the step tolerance within max_iterations
};

/// The weighted geodesic (Karcher) mean: the rotation μ minimising Σ wᵢ·angle(μ, qᵢ)², where
/// angle is the geodesic distance. Starts from the chordal mean and iterates until a step is below
/// `step_tolerance` rad (default 8ε·π) or `max_iterations` steps were taken; check `converged`.
/// The minimiser is unique when the rotations lie within a ball of radius π/2; for data spread
/// wider the iteration may stop at a local minimum. Throws as chordal_mean.
template <typename T>
[[nodiscard]] GeodesicMean<T> geodesic_mean(const std::vector<Quaternion<T>>& qs, const std::vector<T>& weights = {},
                                            int max_iterations = 100, T step_tolerance = T(-1),
                                            const T& tol = default_tolerance<T>()) {
  if (step_tolerance < T(0)) step_tolerance = T(8) * Eigen::NumTraits<T>::epsilon() * T(EIGEN_PI);
  GeodesicMean<T> result;
  result.mean = chordal_mean(qs, weights, tol);  // validates everything
  std::vector<Quaternion<T>> unit(qs.size());
  T total = T(0);
  for (std::size_t i = 0; i < qs.size(); ++i) {
    unit[i] = qs[i].normalized();
    total += weights.empty() ? T(1) : weights[i];
  }
  Quaternion<T> mu = result.mean;
  for (int it = 0; it < max_iterations; ++it) {
    Vector3<T> step = Vector3<T>::Zero();
    const Quaternion<T> mu_inv = mu.conjugate();
    for (std::size_t i = 0; i < unit.size(); ++i) {
      step += (weights.empty() ? T(1) : weights[i]) * so3::log(mu_inv * unit[i]);
    }
    step /= total;
    mu = (mu * so3::exp(step)).normalized();
    result.iterations = it + 1;
    result.last_step = step.norm();
    if (result.last_step <= step_tolerance) {
      result.converged = true;
      break;
    }
  }
  result.mean = canonical(mu);
  return result;
}

}  // namespace quatframe
