// quatframe representations: Davenport angles — three turns about any three axes, the Euler
// angles' generalisation (P. B. Davenport, 1973; scipy 1.11's from_davenport / as_davenport).
//
// Convention (the seed's, as euler.hpp): B is A turned by angles[0] about axes[0], then by
// angles[1] about axes[1], then by angles[2] about axes[2]; intrinsic turns are about the moving
// frame's axes (the axis numbers are the same in every frame of the chain), extrinsic ones about
// A's fixed axes. The result is the frame rotation ^A_B q. With the coordinate axes (e.g. z, y, x)
// the Davenport angles are the Euler angles of that sequence, bit for bit the same rotation.
//
// Every rotation has Davenport angles exactly when axes[1] is perpendicular to axes[0] and to
// axes[2] (Davenport); as_davenport requires that (Error(bad_axes) otherwise), from_davenport
// accepts any three unit axes. With λ = the angle from axes[0] to axes[2] about axes[1] (in the
// order the turns are applied), the middle angle lies in [−λ, π − λ] for λ ≥ 0 and [−λ − π, −λ]
// for λ < 0 — scipy's ranges: [−π/2, π/2] for Tait–Bryan axes, [0, π] for proper Euler axes —
// and the first and third in (−π, π]. At its ends is the gimbal lock, reported as for Euler
// angles (DavenportAngles::gimbal_lock, lock_distance; the third angle set to 0 only at the lock
// to rounding). Method: Bernardes & Viollet, "Quaternion to Euler angles conversion: a direct,
// general and computationally efficient method", PLoS ONE 17(11), 2022 (as scipy).
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "axis_angle.hpp"
#include "euler.hpp"
#include "so3.hpp"

namespace quatframe {

/// Davenport angles (radians), each about the axis of the same position, and the lock report.
template <typename T>
struct DavenportAngles {
  Vector3<T> angles;
  /// The middle angle is within the lock tolerance of an end of its range (as EulerAngles).
  bool gimbal_lock;
  /// Distance of the middle angle from the nearer end of its range, radians (0 … π/2).
  T lock_distance;
  /// At the lock to rounding: the third angle is exactly 0 and the first carries the turn.
  bool third_zeroed;
};

namespace detail {
template <typename T>
void check_davenport_axes(const std::array<Vector3<T>, 3>& axes, const T& tol) {
  for (int i = 0; i < 3; ++i) {
    if (const auto problem = unit_axis_problem(axes[i], tol)) {
      raise(*problem, "Davenport axis " + std::to_string(i + 1) + " (" + str(axes[i].x()) + ", " + str(axes[i].y()) +
                          ", " + str(axes[i].z()) + ") is not a finite unit vector");
    }
  }
}
}  // namespace detail

/// ^A_B q of the turns `angles` about `axes` (unit, to `tol`: Error(not_unit), zero_norm,
/// non_finite naming the axis; the angles must be finite). Any three axes.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_davenport(const std::array<Vector3<T>, 3>& axes, const Vector3<T>& angles,
                                                      EulerFrame frame, const T& tol = default_tolerance<T>()) {
  detail::check_davenport_axes(axes, tol);
  detail::require_finite("Davenport angles", angles(0), angles(1), angles(2));
  Quaternion<T> q;
  for (int i = 0; i < 3; ++i) {
    const Quaternion<T> turn = so3::exp(Vector3<T>(angles(i) * axes[i].normalized()));
    // Intrinsic: ^A_B = q3 ⊗ q2 ⊗ q1 (each turn about the moving frame); extrinsic: q1 ⊗ q2 ⊗ q3.
    q = frame == EulerFrame::intrinsic ? turn * q : q * turn;
  }
  return q.normalized();
}

/// The Davenport angles of ^A_B q about `axes` (unit to `tol`; axes[1] perpendicular to axes[0]
/// and axes[2] to `tol`, Error(bad_axes) otherwise). Ranges and lock: see the file comment.
template <typename T>
[[nodiscard]] DavenportAngles<T> davenport_from_quaternion(const std::array<Vector3<T>, 3>& axes,
                                                           const Quaternion<T>& q_A_B, EulerFrame frame,
                                                           const T& lock_tolerance = gimbal_lock_tolerance<T>(),
                                                           const T& tol = default_tolerance<T>()) {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::hypot;
  using std::sin;
  detail::check_davenport_axes(axes, tol);
  const bool extrinsic = frame == EulerFrame::extrinsic;
  // Bernardes & Viollet work on the active quaternion of an extrinsic sequence n1, n2, n3; an
  // intrinsic sequence is the extrinsic one reversed.
  const Vector3<T> n1 = (extrinsic ? axes[0] : axes[2]).normalized();
  Vector3<T> n2 = axes[1].normalized();
  const Vector3<T> n3 = (extrinsic ? axes[2] : axes[0]).normalized();
  if (!(abs(n1.dot(n2)) <= tol) || !(abs(n3.dot(n2)) <= tol)) {
    detail::raise(ErrorCode::bad_axes,
                  "Davenport axes: the second axis must be perpendicular to the first and the "
                  "third (their dot products are " +
                      detail::str(T(axes[0].dot(axes[1]))) + " and " + detail::str(T(axes[2].dot(axes[1]))) +
                      "), or not every rotation has angles about them");
  }
  Vector3<T> nc = detail::cross(n1, n2);
  T lambda = atan2(n3.dot(nc), n3.dot(n1));
  const bool flipped = lambda < T(0);  // the other set, matching the Euler angles' ranges (as scipy)
  if (flipped) {
    n2 = -n2;
    nc = -nc;
    lambda = -lambda;
  }
  const Quaternion<T> active = q_A_B.conjugate();
  const Quaternion<T> q_lambda(cos(lambda / T(2)), Vector3<T>(sin(lambda / T(2)) * n2));
  const Quaternion<T> t = q_lambda * active;
  const T a = t.w();
  const T b = t.vec().dot(n1);
  const T c = t.vec().dot(n2);
  const T d = t.vec().dot(nc);
  const T ab = hypot(a, b);
  const T cd = hypot(c, d);
  const T pi = detail::constant<T>(3.141592653589793238462643383279502884L);
  const T middle = T(2) * atan2(cd, ab);  // in [0, π]; the locks at 0 and π
  const T distance = cd <= ab ? middle : pi - middle;
  const T snap = detail::gimbal_snap_tolerance<T>();
  const T half_sum = atan2(b, a);
  const T half_diff = atan2(d, c);
  Vector3<T> out;
  const int first = extrinsic ? 0 : 2;
  const int third = extrinsic ? 2 : 0;
  const bool snapped = cd <= snap || ab <= snap;
  if (snapped) {
    // Only the sum (middle 0) or the difference (middle π) of the outer turns is fixed: the
    // caller's third angle is 0, the first carries it.
    const bool middle_zero = cd <= ab;
    out(1) = middle_zero ? T(0) : pi;
    out(2) = T(0);
    out(0) = middle_zero ? T(2) * half_sum : T(2) * half_diff * (extrinsic ? T(-1) : T(1));
  } else {
    out(1) = middle;
    out(first) = half_sum - half_diff;
    out(third) = half_sum + half_diff;
  }
  out(1) -= lambda;
  if (flipped) out(1) = -out(1);
  out(0) = detail::wrap_pi(out(0));
  out(2) = detail::wrap_pi(out(2));
  return {out, snapped || distance <= lock_tolerance, distance, snapped};
}

}  // namespace quatframe
