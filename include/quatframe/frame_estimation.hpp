// quatframe frames: the estimation parts typed — RotationSpline<To, From>, align_directions from
// Direction<A> and Direction<B> to a FrameRotation<B, A>, and means of FrameRotation<To, From>.
// Each is a thin layer over its untyped form (spline.hpp, alignment.hpp, averaging.hpp), with the
// same validation and the same numbers; tangents follow so3.hpp's one convention.
#pragma once

#include <optional>
#include <vector>

#include "alignment.hpp"
#include "averaging.hpp"
#include "frame_rotation.hpp"
#include "frame_vector.hpp"
#include "spline.hpp"

namespace quatframe {

namespace detail {
/// The quaternions ^From_To q of typed rotations, in order.
template <typename To, typename From, typename T>
std::vector<Quaternion<T>> quaternions_of(const std::vector<FrameRotation<To, From, T>>& rs) {
  std::vector<Quaternion<T>> qs;
  qs.reserve(rs.size());
  for (const auto& r : rs) qs.push_back(r.quaternion());
  return qs;
}
}  // namespace detail

/// The C² rotation spline through timed keys FrameRotation<To, From> (QuaternionSpline typed):
/// rotation(t) is a FrameRotation<To, From>, the angular velocity and acceleration of To
/// relative to From are tangents written in To (what a gyroscope fixed in To reads) or, asked
/// for, in From.
template <typename To, typename From, typename T = double>
class RotationSpline {
 public:
  /// Throws as QuaternionSpline's constructor (the keys are unit already).
  RotationSpline(std::vector<T> times, const std::vector<FrameRotation<To, From, T>>& keys)
      : spline_(std::move(times), detail::quaternions_of(keys)) {}

  [[nodiscard]] T start_time() const { return spline_.start_time(); }
  [[nodiscard]] T end_time() const { return spline_.end_time(); }
  [[nodiscard]] int iterations() const { return spline_.iterations(); }

  /// The rotation at time t (the keys at their times). Throws Error(out_of_range) outside the keys.
  [[nodiscard]] FrameRotation<To, From, T> rotation(const T& t) const {
    return FrameRotation<To, From, T>::from_unit_quaternion_unchecked(spline_.rotation(t));
  }
  /// The angular velocity (rad/s) of To relative to From at time t, written in F (To or From):
  /// rotation(t + dt) ≈ rotation(t).plus(ω·dt) in F's form.
  template <typename F = To>
  [[nodiscard]] Tangent<F, T> angular_velocity(const T& t) const {
    return in_frame<F>(spline_.angular_velocity(t), t);
  }
  /// The angular acceleration (rad/s²) at time t, written in F (To or From).
  template <typename F = To>
  [[nodiscard]] Tangent<F, T> angular_acceleration(const T& t) const {
    return in_frame<F>(spline_.angular_acceleration(t), t);
  }
  /// The untyped spline underneath.
  [[nodiscard]] const QuaternionSpline<T>& quaternion_spline() const { return spline_; }

 private:
  template <typename F>
  [[nodiscard]] Tangent<F, T> in_frame(const Vector3<T>& in_To, const T& t) const {
    static_assert(std::is_same_v<F, To> || std::is_same_v<F, From>,
                  "quatframe: the spline's angular velocity is written in its To or From frame, not a third one");
    if constexpr (std::is_same_v<F, To>) {
      return Tangent<F, T>(in_To);
    } else {
      return Tangent<F, T>(rotation(t).inverse() * in_To);  // From = inverse · To; ω and α alike
    }
  }
  QuaternionSpline<T> spline_;
};

/// The result of the typed align_directions: the FrameRotation<B, A> (^A_B q) that carries the
/// directions seen in A onto the same directions seen in B.
template <typename B, typename A, typename T = double>
struct FrameAlignment {
  FrameRotation<B, A, T> rotation;
  /// √(Σ wᵢ‖bᵢ − R·aᵢ‖²).
  T rssd = T(0);
  /// False when all directions lie on one line (rotation is then the minimal one).
  bool unique = true;
  /// The covariance of the estimate's error δ, a `Tangent<B>` (true = rotation.plus(δ)), for
  /// weights 1/σᵢ²; empty unless unique.
  std::optional<Matrix3<T>> covariance;
};

/// Wahba's problem on typed directions: the FrameRotation<B, A> minimising Σ wᵢ‖bᵢ − R·aᵢ‖² for
/// directions aᵢ seen in A and bᵢ seen in B. Throws as the untyped align_directions.
template <typename A, typename B, typename T>
[[nodiscard]] FrameAlignment<B, A, T> align_directions(const std::vector<Direction<A, T>>& a_in_A,
                                                       const std::vector<Direction<B, T>>& b_in_B,
                                                       const std::vector<T>& weights = {}) {
  std::vector<Vector3<T>> a, b;
  a.reserve(a_in_A.size());
  b.reserve(b_in_B.size());
  for (const auto& d : a_in_A) a.push_back(d.coords());
  for (const auto& d : b_in_B) b.push_back(d.coords());
  Alignment<T> r = align_directions(a, b, weights);
  return {FrameRotation<B, A, T>::from_unit_quaternion_unchecked(r.rotation), r.rssd, r.unique, r.covariance};
}

/// The chordal mean of rotations of the same frames (a vector of FrameRotation<To, From> cannot
/// hold any other). Throws as the untyped chordal_mean.
template <typename To, typename From, typename T>
[[nodiscard]] FrameRotation<To, From, T> chordal_mean(const std::vector<FrameRotation<To, From, T>>& rs,
                                                      const std::vector<T>& weights = {}) {
  return FrameRotation<To, From, T>::from_unit_quaternion_unchecked(chordal_mean(detail::quaternions_of(rs), weights));
}

/// The typed geodesic mean and how it converged.
template <typename To, typename From, typename T = double>
struct FrameGeodesicMean {
  FrameRotation<To, From, T> mean;
  int iterations = 0;
  T last_step = T(0);
  bool converged = false;
};

/// The geodesic (Karcher) mean of rotations of the same frames. Throws as the untyped form.
template <typename To, typename From, typename T>
[[nodiscard]] FrameGeodesicMean<To, From, T> geodesic_mean(const std::vector<FrameRotation<To, From, T>>& rs,
                                                           const std::vector<T>& weights = {}, int max_iterations = 100,
                                                           T step_tolerance = T(-1)) {
  const GeodesicMean<T> g = geodesic_mean(detail::quaternions_of(rs), weights, max_iterations, step_tolerance);
  return {FrameRotation<To, From, T>::from_unit_quaternion_unchecked(g.mean), g.iterations, g.last_step, g.converged};
}

}  // namespace quatframe
