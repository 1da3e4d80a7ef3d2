// quatframe representations: axis–angle (the seed's ①) and rotation vector, in the frame sense.
#pragma once

#include <cmath>
#include <optional>
#include <type_traits>

#include "tolerance.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

/// "B is A turned by `angle` (radians, right hand) about the unit `axis`, given in A."
template <typename T>
struct AxisAngle {
  Vector3<T> axis;
  T angle;
};

/// Why axis is not a finite unit axis within tol (non_finite, zero_norm, not_unit), or nothing
/// when it is: check_unit_axis's test, without throwing or building a message.
template <typename T>
[[nodiscard]] std::optional<ErrorCode> unit_axis_problem(
    const Vector3<T>& axis, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
  using std::abs;
  if (!(detail::is_finite(axis.x()) && detail::is_finite(axis.y()) && detail::is_finite(axis.z()))) {
    return ErrorCode::non_finite;
  }
  const T n = detail::safe_norm(axis);
  if (n == T(0)) return ErrorCode::zero_norm;
  if (abs(n - T(1)) > tol) return ErrorCode::not_unit;
  return std::nullopt;
}

/// Throws unless axis is finite (Error(non_finite)), non-zero (Error(zero_norm))
/// and unit within tol (Error(not_unit)).
template <typename T>
void check_unit_axis(const Vector3<T>& axis, const T& tol = default_tolerance<T>()) {
  const std::optional<ErrorCode> problem = unit_axis_problem(axis, tol);
  if (!problem) return;
  switch (*problem) {
    case ErrorCode::non_finite:
      ::quatframe::detail::raise(*problem, "axis contains NaN or infinity");
    case ErrorCode::zero_norm:
      ::quatframe::detail::raise(*problem, "axis is (0, 0, 0): a rotation needs a direction");
    default:
      ::quatframe::detail::raise(*problem, "axis norm is " + detail::str(T(detail::safe_norm(axis))) +
                                               ", not 1 (tolerance " + detail::str(tol) + ")");
  }
}

/// ^A_B q = (cos θ/2, −sin θ/2 · n) for B = A turned by θ about the unit axis n given in A (the
/// seed's ①; the minus sign makes it the frame rotation, the conjugate of the active one).
/// Validates with check_unit_axis(axis, tol) and a finite angle, then uses the exactly
/// normalised axis.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_axis_angle(const Vector3<T>& axis, const T& angle,
                                                       const T& tol = default_tolerance<T>()) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  check_unit_axis(axis, tol);
  detail::require_finite("angle", angle);
  const Vector3<T> n = detail::unit_direction(axis);
  const T half = angle / T(2);
  return Quaternion<T>(cos(half), (-sin(half)) * n);
}

/// The axis–angle of a unit ^A_B q (not checked): angle in [0, π], axis unit, given in A.
/// The identity (angle 0) has no axis; (1, 0, 0) is returned, as Eigen's AngleAxis does.
/// At angle π both ±axis are right; the one of the canonical quaternion is returned.
template <typename T>
[[nodiscard]] AxisAngle<T> axis_angle_from_quaternion(const Quaternion<T>& q_in) noexcept(detail::nothrow_scalar<T>) {
  using std::atan2;
  using std::sqrt;
  const Quaternion<T> q = canonical(q_in);
  const Vector3<T> v = q.vec();
  const T s = detail::safe_norm(v);
  if (s == T(0)) {
    return {Vector3<T>(T(1), T(0), T(0)), T(0)};
  }
  return {-detail::unit_direction(v), T(2) * atan2(s, q.w())};
}

/// ^A_B q for the rotation vector r = θ·n (n unit in A, θ radians, the meaning of ①):
/// (cos θ/2, −sin(θ/2)/θ · r), exact for tiny θ (no division by θ when θ² ≤ √ε) and finite for
/// any r whose norm is finite (computed without overflow: a norm of 1e300 is a valid, if wound,
/// angle). Throws Error(non_finite) for NaN/Inf, or a norm beyond the largest double.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_rotation_vector(const Vector3<T>& r) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  detail::require_finite("rotation vector", r.x(), r.y(), r.z());
  const T angle = detail::fast_norm(r);
  if (!detail::is_finite(angle)) {
    ::quatframe::detail::raise(ErrorCode::non_finite,
                               "rotation vector's norm (the angle) overflows: it is beyond the largest double");
  }
  if (angle > T(1)) {
    const T half = angle / T(2);
    return Quaternion<T>(cos(half), (-sin(half) / angle) * r);
  }
  const T half = angle / T(2);
  // sin(θ/2)/θ = sinc(θ/2)/2
  return Quaternion<T>(cos(half), (-detail::sinc(half) / T(2)) * r);
}

/// The rotation vector θ·n of a unit ^A_B q (not checked), θ in [0, π]: the inverse of
/// quaternion_from_rotation_vector, exact for tiny angles (atan2(s, w)/s keeps full relative
/// precision as s → 0) and continuous up to π.
template <typename T>
[[nodiscard]] Vector3<T> rotation_vector_from_quaternion(const Quaternion<T>& q_in) noexcept(
    detail::nothrow_scalar<T>) {
  using std::atan2;
  using std::sqrt;
  const Quaternion<T> q = canonical(q_in);
  const Vector3<T> v = q.vec();
  const T s = detail::safe_norm(v);
  if (s == T(0)) {
    return Vector3<T>::Zero();
  }
  return (T(-2) * atan2(s, q.w()) / s) * v;
}

}  // namespace quatframe
