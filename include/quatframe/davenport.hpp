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
// axes[2] (Davenport). For other axes (the first and third not parallel to the second) only some
// rotations have them: davenport_from_quaternion finds them, or says Error(singular) when there
// are none; from_davenport accepts any three unit axes. With λ = the angle from axes[0] to axes[2] about axes[1] (in
// the order the turns are applied), the middle angle lies in [−λ, π − λ] for λ ≥ 0 and [−λ − π, −λ] for λ < 0 — scipy's
// ranges: [−π/2, π/2] for Tait–Bryan axes, [0, π] for proper Euler axes — and the first and third in (−π, π]. At its
// ends is the gimbal lock, reported as for Euler angles (DavenportAngles::gimbal_lock, lock_distance; the third angle
// set to 0 only at the lock to rounding). Method: Bernardes & Viollet, "Quaternion to Euler angles conversion: a
// direct, general and computationally efficient method", PLoS ONE 17(11), 2022 (as scipy).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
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
  for (std::size_t i = 0; i < 3; ++i) {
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
  for (std::size_t i = 0; i < 3; ++i) {
    const Quaternion<T> turn = so3::exp(Vector3<T>(angles(static_cast<Eigen::Index>(i)) * axes[i].normalized()));
    // Intrinsic: ^A_B = q3 ⊗ q2 ⊗ q1 (each turn about the moving frame); extrinsic: q1 ⊗ q2 ⊗ q3.
    q = frame == EulerFrame::intrinsic ? turn * q : q * turn;
  }
  return q.normalized();
}

namespace detail {
/// The angle about the unit axis u that turns v onto w (both projected on the plane normal to u).
template <typename T>
[[nodiscard]] T turn_about(const Vector3<T>& u, const Vector3<T>& v, const Vector3<T>& w) {
  using std::atan2;
  return atan2(u.dot(cross(v, w)), v.dot(w) - u.dot(v) * u.dot(w));
}

/// Davenport angles about axes whose middle one is not perpendicular to the others (then only
/// some rotations have them). With the active R = Rot(u1, α)·Rot(u2, β)·Rot(u3, γ) (intrinsic
/// order; an extrinsic sequence is the reversed one): u1ᵀ·R·u3 = u1ᵀ·Rot(u2, β)·u3 =
/// P + C cos β + S sin β fixes β (P = (u1·u2)(u2·u3), C = u1·u3 − P, S = u1·(u2 × u3)), on the
/// branch of the perpendicular case's range; α turns Rot(u2, β)·u3 onto R·u3 about u1, γ turns
/// Rᵀ·u1 onto Rot(u2, −β)·u1 about u3. Near the ends of β's range the angles come from an arc
/// cosine and keep √ε of precision; the rebuilt rotation stays exact.
template <typename T>
[[nodiscard]] DavenportAngles<T> davenport_general(const std::array<Vector3<T>, 3>& axes, const Quaternion<T>& q_A_B,
                                                   EulerFrame frame, const T& lock_tolerance, const T& tol) {
  using std::abs;
  using std::acos;
  using std::atan2;
  using std::sqrt;
  const bool extrinsic = frame == EulerFrame::extrinsic;
  const Vector3<T> u1 = (extrinsic ? axes[2] : axes[0]).normalized();
  const Vector3<T> u2 = axes[1].normalized();
  const Vector3<T> u3 = (extrinsic ? axes[0] : axes[2]).normalized();
  const T s1 = cross(u1, u2).norm(), s3 = cross(u3, u2).norm();
  if (!(s1 > tol) || !(s3 > tol)) {
    raise(ErrorCode::bad_axes, "Davenport axes: the first and the third must not be parallel to the second");
  }
  const Matrix3<T> r = matrix_from_quaternion(q_A_B).transpose();  // active: B's axes in A
  const T p = u1.dot(u2) * u2.dot(u3);
  const T c = u1.dot(u3) - p;
  const T s = u1.dot(cross(u2, u3));
  const T rho = sqrt(c * c + s * s);
  const T y = (u1.dot(r * u3) - p) / rho;
  if (!(abs(y) <= T(1) + T(8) * Eigen::NumTraits<T>::epsilon())) {
    raise(ErrorCode::singular, "no Davenport angles about these axes give this rotation (u1ᵀ·R·u3 is " +
                                   str(T(u1.dot(r * u3))) +
                                   ", outside what the middle turn reaches: the second "
                                   "axis is not perpendicular to the others)");
  }
  const T arc = acos(y > T(1) ? T(1) : (y < T(-1) ? T(-1) : y));  // in [0, π]
  const T phi0 = atan2(s, c);
  const T beta = phi0 <= T(0) ? phi0 + arc : phi0 - arc;
  const auto rot = [](const Vector3<T>& axis, const T& angle) {
    return Matrix3<T>(matrix_from_quaternion(so3::exp(Vector3<T>(angle * axis))).transpose());  // active
  };
  const T pi = constant<T>(3.141592653589793238462643383279502884L);
  const T distance = arc < pi - arc ? arc : pi - arc;
  const Vector3<T> v = rot(u2, beta) * u3;
  T alpha, gamma;
  const bool snapped = cross(u1, v).norm() <= T(4) * Eigen::NumTraits<T>::epsilon() ||
                       cross(u1, Vector3<T>(r * u3)).norm() <= T(4) * Eigen::NumTraits<T>::epsilon();
  const auto perpendicular = [](const Vector3<T>& u) {
    return Vector3<T>(cross(u, abs(u.x()) < T(0.9) ? Vector3<T>(1, 0, 0) : Vector3<T>(0, 1, 0)).normalized());
  };
  if (snapped && !extrinsic) {
    // u3 is carried onto u1's line: only a combination of α and γ is fixed. The caller's third
    // angle (γ) is 0: Rot(u1, α) = R·Rot(u2, −β).
    gamma = T(0);
    const Vector3<T> e = perpendicular(u1);
    alpha = turn_about(u1, e, Vector3<T>(r * rot(u2, -beta) * e));
  } else if (snapped) {
    // The caller's third angle is α here (extrinsic: the order is reversed): Rot(u3, γ) = Rot(u2, −β)·R.
    alpha = T(0);
    const Vector3<T> e = perpendicular(u3);
    gamma = turn_about(u3, e, Vector3<T>(rot(u2, -beta) * r * e));
  } else {
    alpha = turn_about(u1, v, Vector3<T>(r * u3));
    gamma = turn_about(u3, Vector3<T>(r.transpose() * u1), Vector3<T>(rot(u2, -beta) * u1));
  }
  Vector3<T> out;
  out(0) = extrinsic ? gamma : alpha;
  out(1) = beta;
  out(2) = extrinsic ? alpha : gamma;
  return {out, snapped || distance <= lock_tolerance, distance, snapped};
}
}  // namespace detail

/// The Davenport angles of ^A_B q about `axes` (unit to `tol`). With axes[1] perpendicular to
/// axes[0] and axes[2] (to `tol`) every rotation has them (Bernardes & Viollet; ranges and lock:
/// see the file comment); otherwise axes[0] and axes[2] must not be parallel to axes[1]
/// (Error(bad_axes)) and a rotation out of reach is Error(singular) (detail::davenport_general).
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
    return detail::davenport_general(axes, q_A_B, frame, lock_tolerance, tol);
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
