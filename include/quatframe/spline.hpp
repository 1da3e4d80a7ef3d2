// quatframe representations: a C²-smooth rotation spline through timed key rotations, with its
// angular velocity and angular acceleration.
//
// The construction is the one of scipy's RotationSpline (N. Mayorov, "Smooth attitude
// interpolation", 2019), written in quatframe's one tangent convention (so3.hpp, the left form):
// on [tᵢ, tᵢ₊₁] the rotation is ^A_B q(t) = Exp(φ(u)) ⊗ qᵢ, u = (t − tᵢ)/hᵢ — the key frame B
// turned by φ(u), given in B — with φ a cubic in u that starts at 0 and ends at
// Δᵢ = Log(qᵢ₊₁ ⊗ qᵢ⁻¹) = qᵢ₊₁ ⊖ qᵢ; the angular velocity ω = Jl(φ)·φ̇ (in B) at the keys is
// chosen so that the angular acceleration is continuous too. That is a block-tridiagonal system in the interior
// ωₖ, linear but for a term quadratic in φ̇, solved by fixed-point iteration on that term
// (block elimination of the 3×3 blocks, factored once: O(n), for any scalar type); at the two ends
// ω is the chord rate Δ/h of the end segment. The iteration runs to rounding (scipy stops at 1e-9).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // 3×3 inverses and determinants

#include "interpolation.hpp"
#include "so3.hpp"
#include "tolerance.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

template <typename T>
class QuaternionSpline {
 public:
  /// The spline through keys[i] = ^A_B q at times[i]. Throws Error(too_few) for fewer than two
  /// keys or counts that differ, Error(non_finite) for a NaN/Inf time, Error(not_increasing) for
  /// times that do not strictly increase, what check_unit_quaternion(key, tol) throws for a key,
  /// and Error(singular) if the iteration for the angular velocities does not settle (keys more
  /// than about a half turn apart between neighbours, where Log jumps) or the key gaps are too
  /// uneven for T (such as 1e-320 beside 1).
  QuaternionSpline(std::vector<T> times, const std::vector<Quaternion<T>>& keys, const T& tol = default_tolerance<T>())
      : times_(std::move(times)) {
    const std::size_t n = times_.size();
    if (keys.size() != n) {
      ::quatframe::detail::raise(ErrorCode::too_few,
                                 std::to_string(n) + " times for " + std::to_string(keys.size()) + " key rotations");
    }
    if (n < 2)
      ::quatframe::detail::raise(ErrorCode::too_few,
                                 "a rotation spline needs at least 2 keys, got " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i) {
      detail::require_finite(("time of key " + std::to_string(i + 1)).c_str(), times_[i]);
      if (i > 0 && !(times_[i] > times_[i - 1])) {
        ::quatframe::detail::raise(ErrorCode::not_increasing, "key times must increase: key " + std::to_string(i + 1) +
                                                                  " at " + detail::str(times_[i]) + " follows " +
                                                                  detail::str(times_[i - 1]));
      }
      check_unit_quaternion(keys[i], tol);
      keys_.push_back(keys[i].normalized());
    }
    solve();
  }

  [[nodiscard]] T start_time() const { return times_.front(); }
  [[nodiscard]] T end_time() const { return times_.back(); }
  /// Fixed-point iterations the construction took (0 for two keys).
  [[nodiscard]] int iterations() const { return iterations_; }

  /// ^A_B q at time t (the keys exactly at their times). Throws Error(out_of_range) outside
  /// [start_time, end_time] unless `extrapolation` allows it: then the first or last segment's
  /// cubic goes on (as scipy's RotationSpline does).
  [[nodiscard]] Quaternion<T> rotation(const T& t, Extrapolation extrapolation = Extrapolation::refuse) const {
    const Segment s = locate(t, extrapolation);
    return canonical(so3::exp(s.phi) * keys_[s.index]);
  }

  /// The angular velocity (rad/s) of B relative to A at time t, in B coordinates — what a
  /// gyroscope fixed in B reads: the left-form tangent rate, q(t + dt) ≈ Exp(ω·dt) ⊗ q(t).
  /// Throws as rotation().
  [[nodiscard]] Vector3<T> angular_velocity(const T& t, Extrapolation extrapolation = Extrapolation::refuse) const {
    const Segment s = locate(t, extrapolation);
    return so3::left_jacobian(s.phi) * s.phi_dot;
  }

  /// The angular acceleration (rad/s²) of B relative to A at time t, in B coordinates (the
  /// derivative of angular_velocity; the same in A coordinates, turned). Continuous, also at the
  /// keys. Throws as rotation().
  [[nodiscard]] Vector3<T> angular_acceleration(const T& t, Extrapolation extrapolation = Extrapolation::refuse) const {
    const Segment s = locate(t, extrapolation);
    return so3::left_jacobian(s.phi) * s.phi_ddot + nonlinear_term(s.phi, s.phi_dot);
  }

 private:
  struct Segment {
    std::size_t index;
    Vector3<T> phi, phi_dot, phi_ddot;
  };

  /// d/dt(Jl(φ))·φ̇: the part of the angular acceleration quadratic in φ̇.
  [[nodiscard]] static Vector3<T> nonlinear_term(const Vector3<T>& phi, const Vector3<T>& phi_dot) {
    const T x = phi.squaredNorm();
    const Vector3<T> c = phi.cross(phi_dot);
    return phi.dot(phi_dot) *
               (so3::detail::rate_coefficient_1(x) * c + so3::detail::rate_coefficient_2(x) * phi.cross(c)) +
           so3::detail::theta_minus_sin_over_cube(x) * phi_dot.cross(c);
  }

  [[nodiscard]] Segment locate(const T& t, Extrapolation extrapolation) const {
    detail::require_finite("spline time", t);
    if (extrapolation == Extrapolation::refuse && (t < times_.front() || t > times_.back())) {
      ::quatframe::detail::raise(ErrorCode::out_of_range, "time " + detail::str(t) + " is outside the spline's keys [" +
                                                              detail::str(times_.front()) + ", " +
                                                              detail::str(times_.back()) + "]");
    }
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    std::size_t i = static_cast<std::size_t>(it - times_.begin());
    i = i == 0 ? 0 : i - 1;
    i = std::min(i, times_.size() - 2);
    const T h = times_[i + 1] - times_[i];
    const T u = (t - times_[i]) / h;  // in [0, 1] but when extrapolating
    const Vector3<T>& d = delta_[i];
    const Vector3<T>& a = start_tangent_[i];
    const Vector3<T>& b = end_tangent_[i];
    // Cubic Hermite in u: φ(0) = 0, φ(1) = Δ, dφ/du = h·φ̇ = A at 0 and B at 1.
    const T u2 = u * u, u3 = u2 * u;
    const Vector3<T> phi = (T(3) * u2 - T(2) * u3) * d + (u - T(2) * u2 + u3) * a + (u3 - u2) * b;
    const Vector3<T> dphi = (T(6) * u - T(6) * u2) * d + (T(1) - T(4) * u + T(3) * u2) * a + (T(3) * u2 - T(2) * u) * b;
    const Vector3<T> ddphi = (T(6) - T(12) * u) * d + (T(6) * u - T(4)) * a + (T(6) * u - T(2)) * b;
    return Segment{i, phi, dphi / h, ddphi / (h * h)};
  }

  void solve() {
    using std::abs;
    const std::size_t n = times_.size();
    const std::size_t m = n - 1;  // segments
    std::vector<T> h(m);
    std::vector<Vector3<T>>& delta = delta_;
    delta.resize(m);
    // The system is solved on times divided by the whole span, where it is scale-free: keys
    // 1e-300 s apart and 1e300 s apart give the same tangents A = h·φ̇ (angles).
    const T span = times_.back() - times_.front();
    for (std::size_t i = 0; i < m; ++i) {
      h[i] = (times_[i + 1] - times_[i]) / span;
      if (!(h[i] > T(0)) || !detail::is_finite(h[i])) {
        ::quatframe::detail::raise(ErrorCode::not_increasing, "key times " + detail::str(times_[i]) + " and " +
                                                                  detail::str(times_[i + 1]) +
                                                                  " are too close to tell apart");
      }
      delta[i] = so3::minus(keys_[i + 1], keys_[i], so3::Perturbation::left);
    }
    std::vector<Vector3<T>> omega(n);  // angular velocity at each key
    omega[0] = delta[0] / h[0];
    omega[n - 1] = delta[m - 1] / h[m - 1];
    for (std::size_t k = 1; k + 1 < n; ++k) omega[k] = delta[k] / h[k];  // starting guess
    std::vector<Matrix3<T>> jr(m), jr_inv(m);
    for (std::size_t i = 0; i < m; ++i) {
      jr[i] = so3::left_jacobian(delta[i]);
      jr_inv[i] = so3::left_jacobian_inverse(delta[i]);
    }
    if (n > 2) {
      // Equation at interior key k (unknown ω_k, k = 1 … n−2): continuity of the angular acceleration,
      // (2/h₋)·Jl(Δ₋)·ω_{k−1} + 4(1/h₋ + 1/h₊)·ω_k + (2/h₊)·Jl(Δ₊)⁻¹·ω_{k+1}
      //   = 6Δ₋/h₋² + 6Δ₊/h₊² − N(Δ₋, Jl(Δ₋)⁻¹·ω_k),   with ₋ = segment k−1, ₊ = segment k.
      // Block tridiagonal and block diagonally dominant (‖Jl‖ ≤ 1 and ‖Jl⁻¹‖ ≤ π/2 for ‖Δ‖ ≤ π,
      // against a diagonal of 4/h₋ + 4/h₊), so block elimination without pivoting is stable: it is
      // factored once (3×3 blocks, any scalar type) and solved once per fixed-point iteration.
      const std::size_t unknowns = n - 2;
      std::vector<Matrix3<T>> lower(unknowns), upper(unknowns), pivot_inverse(unknowns), reduced_upper(unknowns);
      for (std::size_t k = 1; k + 1 < n; ++k) {
        const std::size_t r = k - 1;
        lower[r] = k > 1 ? Matrix3<T>((T(2) / h[k - 1]) * jr[k - 1]) : Matrix3<T>::Zero();
        upper[r] = k + 2 < n ? Matrix3<T>((T(2) / h[k]) * jr_inv[k]) : Matrix3<T>::Zero();
        Matrix3<T> pivot = Matrix3<T>::Identity() * (T(4) * (T(1) / h[k - 1] + T(1) / h[k]));
        if (r > 0) pivot -= lower[r] * reduced_upper[r - 1];
        const T det = pivot.determinant();
        if (!(abs(det) > T(0)) || !detail::is_finite(det)) {
          ::quatframe::detail::raise(
              ErrorCode::singular, "the rotation spline's system cannot be solved: key times are too unevenly spaced");
        }
        pivot_inverse[r] = pivot.inverse();
        reduced_upper[r] = pivot_inverse[r] * upper[r];
      }
      const auto solve_blocks = [&](std::vector<Vector3<T>>& x) {  // x: right-hand side in, solution out
        x[0] = pivot_inverse[0] * x[0];
        for (std::size_t r = 1; r < unknowns; ++r) x[r] = pivot_inverse[r] * Vector3<T>(x[r] - lower[r] * x[r - 1]);
        for (std::size_t r = unknowns - 1; r-- > 0;) x[r] -= reduced_upper[r] * x[r + 1];
      };
      std::vector<Vector3<T>> fixed(unknowns), x(unknowns);
      for (std::size_t k = 1; k + 1 < n; ++k) {
        Vector3<T> b = T(6) * delta[k - 1] / (h[k - 1] * h[k - 1]) + T(6) * delta[k] / (h[k] * h[k]);
        if (k == 1) b -= (T(2) / h[0]) * (jr[0] * omega[0]);
        if (k + 2 == n) b -= (T(2) / h[k]) * (jr_inv[k] * omega[n - 1]);
        fixed[k - 1] = b;
      }
      const T eps = Eigen::NumTraits<T>::epsilon();
      bool settled = false;
      for (iterations_ = 1; iterations_ <= 200; ++iterations_) {
        for (std::size_t k = 1; k + 1 < n; ++k) {
          x[k - 1] = fixed[k - 1] - nonlinear_term(delta[k - 1], Vector3<T>(jr_inv[k - 1] * omega[k]));
        }
        solve_blocks(x);
        T change = T(0), size = T(0);
        for (std::size_t k = 1; k + 1 < n; ++k) {
          const Vector3<T>& next = x[k - 1];
          change = std::max<T>(change, (next - omega[k]).cwiseAbs().maxCoeff());
          size = std::max<T>(size, next.cwiseAbs().maxCoeff());
          omega[k] = next;
        }
        if (!detail::is_finite(change)) break;
        if (change <= T(8) * eps * size) {
          settled = true;
          break;
        }
      }
      if (!settled) {
        ::quatframe::detail::raise(
            ErrorCode::singular,
            "the rotation spline's angular velocities did not settle; are neighbouring keys more than a "
            "half turn apart?");
      }
    }
    start_tangent_.resize(m);
    end_tangent_.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      start_tangent_[i] = h[i] * omega[i];                  // h·φ̇ at the segment's start (Jl(0) = I)
      end_tangent_[i] = h[i] * (jr_inv[i] * omega[i + 1]);  // h·φ̇ at its end
      if (!start_tangent_[i].allFinite() || !end_tangent_[i].allFinite()) {
        ::quatframe::detail::raise(ErrorCode::singular,
                                   "the rotation spline overflows: key times are too unevenly spaced");
      }
    }
  }

  std::vector<T> times_;
  std::vector<Quaternion<T>> keys_;        // the key ^A_B qᵢ, normalised
  std::vector<Vector3<T>> delta_;          // Δᵢ = qᵢ₊₁ ⊖ qᵢ in the left form, in B
  std::vector<Vector3<T>> start_tangent_;  // hᵢ·φ̇ at the start and end of each segment
  std::vector<Vector3<T>> end_tangent_;
  int iterations_ = 0;
};

}  // namespace quatframe
