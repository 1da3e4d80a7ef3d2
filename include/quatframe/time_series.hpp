// quatframe estimation: time series of rotations — sign continuity, and angular velocity and
// acceleration from timestamped samples.
//
// Sign continuity: q and −q are the same rotation, so a log may switch sign between samples (a
// filter that keeps w ≥ 0, a conversion from matrices), which breaks averaging, differentiating
// and plotting the components. make_sign_continuous negates each q[i] whose dot product with the
// (already continuous) q[i−1] is negative; the first is kept as given.
//
// Rates: for samples q_k = ^A_B q(t_k) of a frame B moving relative to A, the angular velocity is
// the rate of B's turn — the seed's and so3.hpp's tangent convention: q(t + dt) ≈ q(t) ⊕ ω·dt,
// written in B (RateFrame::to_frame: Exp(ω dt) ⊗ q, the body rate a gyroscope in B reads) or in A
// (RateFrame::from_frame: q ⊗ Exp(ω dt), the rate in the reference frame). At each sample k the
// neighbours are carried into the tangent space there, f(s) = q(t_k + s) ⊖ q_k (exact, through
// Log, so the signs of the samples do not matter), and f'(0) is taken by the three-point formula
// on the uneven steps h₋ = t_k − t_{k−1}, h₊ = t_{k+1} − t_k:
//   ω_k = (h₋/(h₋+h₊))·f(h₊)/h₊ + (h₊/(h₋+h₊))·(−f(−h₋))/h₋,
// second order: the error is −(h₋h₊/6)·f‴ + O(h³); at the two ends the one-sided three-point
// formula (error (h₁(h₁+h₂)/6)·f‴). The angular acceleration is the same three-point derivative of
// ω's components (α is the same vector whether differentiated in A or in B, since ω × ω = 0):
// second order inside, first order at the two samples at each end (which differentiate the
// one-sided velocities). Each step must turn less than a half turn (otherwise the motion is
// aliased: the sampling says nothing about which way it went); every difference is built from
// the single steps, so any step below a half turn is exact everywhere (two 170° steps at an end
// are a 340° turn, not the 20° one back that their product's Log alone would say).
#pragma once

#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

#include "error.hpp"
#include "so3.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

/// Negates each quaternion in [first, last) whose dot product with the one before (after that one
/// was made continuous) is negative. Returns the number negated.
template <typename It>
std::size_t make_sign_continuous(It first, It last) {
  std::size_t flipped = 0;
  if (first == last) return 0;
  It previous = first;
  for (It it = std::next(first); it != last; ++it, ++previous) {
    if (it->wxyz().dot(previous->wxyz()) < 0) {
      *it = -*it;
      ++flipped;
    }
  }
  return flipped;
}

/// Which frame an angular rate is written in, for samples ^A_B q: B (to_frame) or A (from_frame).
enum class RateFrame { to_frame, from_frame };

/// Angular velocity (rad per unit of time) and acceleration at each sample.
template <typename T>
struct AngularRates {
  std::vector<Vector3<T>> velocity;
  std::vector<Vector3<T>> acceleration;
};

namespace detail {
/// The three-point derivative at each sample of values y_k at times t_k (k = 0 … n−1, n ≥ 3): the
/// centred formula inside, the one-sided ones at the ends. `diff(k, j)` is y_j − y_k.
template <typename T, typename Diff>
std::vector<Vector3<T>> three_point_derivative(const std::vector<T>& t, const Diff& diff) {
  const std::size_t n = t.size();
  std::vector<Vector3<T>> d(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 || k + 1 == n) {
      // One-sided: samples k, k ± 1, k ± 2 at offsets 0, s·h1, s·(h1 + h2).
      const std::size_t j1 = k == 0 ? 1 : n - 2;
      const std::size_t j2 = k == 0 ? 2 : n - 3;
      const T h1 = k == 0 ? t[1] - t[0] : t[n - 1] - t[n - 2];
      const T h2 = k == 0 ? t[2] - t[1] : t[n - 2] - t[n - 3];
      const T s = k == 0 ? T(1) : T(-1);
      const T h12 = h1 + h2;
      d[k] = s * ((h12 * h12) * diff(k, j1) - (h1 * h1) * diff(k, j2)) / (h1 * h2 * h12);
    } else {
      const T hm = t[k] - t[k - 1];
      const T hp = t[k + 1] - t[k];
      d[k] = ((hm / (hm + hp)) / hp) * diff(k, k + 1) - ((hp / (hm + hp)) / hm) * diff(k, k - 1);
    }
  }
  return d;
}
/// The rotation vector of the same rotation as `v` (‖v‖ ≤ π) nearest to `guide`: v + 2πn·v̂ for
/// the integer n that brings it closest (v̂ = guide's direction when v = 0, a whole turn).
template <typename T>
[[nodiscard]] Vector3<T> nearest_branch(const Vector3<T>& v, const Vector3<T>& guide) {
  using std::floor;
  const T two_pi = constant<T>(6.283185307179586476925286766559005768L);
  const T theta = fast_norm(v);
  const T g = fast_norm(guide);
  if (!(theta > T(0)) && !(g > T(0))) return v;
  const Vector3<T> axis = theta > T(0) ? Vector3<T>(v / theta) : Vector3<T>(guide / g);
  const T n = floor((axis.dot(guide) - theta) / two_pi + T(0.5));
  if (n == T(0)) return v;
  return Vector3<T>(axis * T(theta + n * two_pi));
}
}  // namespace detail

/// Angular velocity and acceleration of the samples q_A_B[k] at times[k] (see the file comment).
/// Throws Error(size_mismatch) for counts that differ, Error(too_few) for fewer than 3 samples,
/// Error(non_finite) / Error(not_increasing) for a time that is not finite or not after the one
/// before, and the quaternion checks (non_finite, zero_norm, not_unit to `tol`) — each naming the
/// sample (from 0).
template <typename T>
[[nodiscard]] AngularRates<T> angular_rates(const std::vector<T>& times, const std::vector<Quaternion<T>>& q_A_B,
                                            RateFrame frame, const T& tol = default_tolerance<T>()) {
  const std::size_t n = times.size();
  if (q_A_B.size() != n) {
    detail::raise(ErrorCode::size_mismatch,
                  std::to_string(n) + " times but " + std::to_string(q_A_B.size()) + " rotations");
  }
  if (n < 3) {
    detail::raise(ErrorCode::too_few,
                  "rates need at least 3 samples (second-order differences), got " + std::to_string(n));
  }
  std::vector<Quaternion<T>> q(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string where = "sample " + std::to_string(k);
    if (!detail::is_finite(times[k])) detail::raise(ErrorCode::non_finite, where + ": time is NaN or infinite");
    if (k > 0 && !(times[k] > times[k - 1])) {
      detail::raise(ErrorCode::not_increasing,
                    where + ": time " + detail::str(times[k]) + " is not after " + detail::str(times[k - 1]));
    }
    if (const auto problem = unit_quaternion_problem(q_A_B[k], tol)) {
      detail::raise(*problem, where + ": the quaternion (" + detail::str(q_A_B[k].w()) + ", " +
                                  detail::str(q_A_B[k].x()) + ", " + detail::str(q_A_B[k].y()) + ", " +
                                  detail::str(q_A_B[k].z()) + ") is not a unit quaternion");
    }
    q[k] = q_A_B[k].normalized();
  }
  const so3::Perturbation form = frame == RateFrame::to_frame ? so3::Perturbation::left : so3::Perturbation::right;
  AngularRates<T> r;
  // Single-step logs d_k = q[k+1] ⊖ q[k], each below a half turn, so exact. The centred formula
  // needs only them (q[k−1] ⊖ q[k] = −d_{k−1} exactly: Log of an inverse is minus the Log). The
  // end formula needs the two-step f(h₁+h₂) = q[k±2] ⊖ q[k], which may exceed a half turn (two
  // 100° steps): its Log is taken and moved onto the branch nearest the single steps' sum.
  std::vector<Vector3<T>> step(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) step[k] = so3::minus(q[k + 1], q[k], form);
  r.velocity = detail::three_point_derivative<T>(times, [&](std::size_t k, std::size_t j) -> Vector3<T> {
    if (j == k + 1) return step[k];
    if (j + 1 == k) return -step[j];
    // j = k ± 2 (an end): the two steps' sum s guides the branch of the two-step Log.
    const Vector3<T> s = j > k ? Vector3<T>(step[k] + step[k + 1]) : Vector3<T>(-(step[j] + step[j + 1]));
    return detail::nearest_branch(so3::minus(q[j], q[k], form), s);
  });
  r.acceleration = detail::three_point_derivative<T>(
      times, [&](std::size_t k, std::size_t j) { return Vector3<T>(r.velocity[j] - r.velocity[k]); });
  return r;
}

}  // namespace quatframe
