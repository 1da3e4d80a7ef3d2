// quatframe conventions: to and from Eigen's own Quaternion and AngleAxis (Eigen's Geometry
// module, which brings its SVD and QR with it: hence apart from the light core).
#pragma once

#include <Eigen/Geometry>

#include "axis_angle.hpp"
#include "quaternion.hpp"

namespace quatframe {

/// The Eigen quaternion with the same coefficients, so that `e * v` is q ⊗ (0, v) ⊗ q*: for
/// q = ^A_B q, `e * v_A` gives v_B (e is the coordinate map A → B, Eigen's R_BA). The active
/// orientation of B in A is `to_eigen(active_from_frame(q))`. Mind Eigen's storage: its
/// constructor takes (w, x, y, z) but `coeffs()` is (x, y, z, w).
template <typename T>
[[nodiscard]] Eigen::Quaternion<T> to_eigen(const Quaternion<T>& q) {
  return Eigen::Quaternion<T>(q.w(), q.x(), q.y(), q.z());
}
/// The quaternion with the coefficients of an Eigen quaternion: `from_eigen(e)` is ^A_B q when
/// `e * v_A = v_B`; when e is B's orientation in A, use `frame_from_active(from_eigen(e))`.
template <typename T>
[[nodiscard]] Quaternion<T> from_eigen(const Eigen::Quaternion<T>& e) {
  return Quaternion<T>(e.w(), e.x(), e.y(), e.z());
}

/// Eigen's AngleAxis(θ, n) for "B = A turned by θ about n (in A)": the same axis and angle (as
/// an active rotation it turns A's axes onto B's). Its quaternion is active_from_frame of ^A_B q.
template <typename T>
[[nodiscard]] Eigen::AngleAxis<T> to_eigen(const AxisAngle<T>& aa) {
  return Eigen::AngleAxis<T>(aa.angle, aa.axis);
}
/// The axis–angle of an Eigen AngleAxis that turns A into B (same axis, same angle).
template <typename T>
[[nodiscard]] AxisAngle<T> from_eigen(const Eigen::AngleAxis<T>& aa) {
  return {aa.axis(), aa.angle()};
}

}  // namespace quatframe
