// quatframe representations: unit quaternions as frame rotations ^A_B q (the seed's ①, ②).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include "quaternion.hpp"
#include "tolerance.hpp"

namespace quatframe {

/// Why q is not a finite quaternion with |‖q‖ − 1| ≤ tol (non_finite, zero_norm, not_unit), or
/// nothing when it is: check_unit_quaternion's test, without throwing or building a message.
template <typename T>
[[nodiscard]] std::optional<ErrorCode> unit_quaternion_problem(
    const Quaternion<T>& q, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
  using std::abs;
  using std::sqrt;
  if (!(detail::is_finite(q.w()) && detail::is_finite(q.x()) && detail::is_finite(q.y()) && detail::is_finite(q.z()))) {
    return ErrorCode::non_finite;
  }
  const T n = q.norm();  // scaled when ‖q‖² is out of range: (1e-200, 0, 0, 0) is not zero
  if (n == T(0)) return ErrorCode::zero_norm;
  if (abs(n - T(1)) > tol) return ErrorCode::not_unit;
  return std::nullopt;
}

/// Throws unless q is a finite quaternion with |‖q‖ − 1| ≤ tol: Error(non_finite),
/// Error(zero_norm) or Error(not_unit), the message naming the norm found.
template <typename T>
void check_unit_quaternion(const Quaternion<T>& q, const T& tol = default_tolerance<T>()) {
  using std::sqrt;
  const std::optional<ErrorCode> problem = unit_quaternion_problem(q, tol);
  if (!problem) return;
  switch (*problem) {
    case ErrorCode::non_finite:
      ::quatframe::detail::raise(*problem, "quaternion contains NaN or infinity");
    case ErrorCode::zero_norm:
      ::quatframe::detail::raise(*problem, "quaternion is zero: (0, 0, 0, 0) is no rotation");
    default:
      ::quatframe::detail::raise(*problem, "quaternion norm is " + detail::str(q.norm()) +
                                               ", not 1 (tolerance " + detail::str(tol) + ")");
  }
}

/// The sign-canonical form of a rotation quaternion (q and −q are the same rotation):
/// w > 0, or w = 0 and the first non-zero of x, y, z positive.
template <typename T>
[[nodiscard]] Quaternion<T> canonical(const Quaternion<T>& q) noexcept(detail::nothrow_scalar<T>) {
  const bool flip =
      q.w() < T(0) ||
      (q.w() == T(0) && (q.x() < T(0) || (q.x() == T(0) && (q.y() < T(0) || (q.y() == T(0) && q.z() < T(0))))));
  return flip ? -q : q;
}

/// q scaled back onto the unit sphere by one Newton step for 1/‖q‖: q · (3 − ‖q‖²)/2. For a q
/// already unit to δ (‖q‖² = 1 + δ) the result is unit to (3/4)δ² plus rounding, so a product of
/// unit quaternions stays unit within a few ε however many are chained (Sophus renormalises its
/// products in the same spirit; scipy normalises each one). No square root, no division; not
/// meant for a q far from unit (a zero q stays zero).
template <typename T>
[[nodiscard]] Quaternion<T> renormalized(const Quaternion<T>& q) noexcept(detail::nothrow_scalar<T>) {
  // The squared norm as a tree, (w² + x²) + (y² + z²): a shorter dependency chain than a sum in order.
  const T n2 = (q.w() * q.w() + q.x() * q.x()) + (q.y() * q.y() + q.z() * q.z());
  const T scale = T(1.5) - T(0.5) * n2;
  return Quaternion<T>(q.w() * scale, q.x() * scale, q.y() * scale, q.z() * scale);
}

/// q ⊗ (0, v) ⊗ q*, the seed's ②, for a unit q (not checked). For a frame rotation q = ^A_B q
/// it carries the coordinates ^A v of a vector to ^B v. Evaluated as
/// v + 2w(u × v) + 2u × (u × v) with u the vector part: 18 multiplications, same result.
template <typename T, typename Derived>
[[nodiscard]] Vector3<T> transform(const Quaternion<T>& q,
                                   const Eigen::MatrixBase<Derived>& v) noexcept(detail::nothrow_scalar<T>) {
  const T &w = q.w(), &ux = q.x(), &uy = q.y(), &uz = q.z();
  const T &x = v(0), &y = v(1), &z = v(2);  // references: no copy for a Jet or AutoDiff scalar
  // c = u × v, d = u × c; result = v + 2 (c w + d). Written out so the compiler keeps it in
  // registers, each of the three lanes the same operations in the same order, so that GCC's
  // superword vectoriser packs them (as it does GLM's, whose order this is).
  const T cx = uy * z - uz * y, cy = uz * x - ux * z, cz = ux * y - uy * x;
  const T dx = uy * cz - uz * cy, dy = uz * cx - ux * cz, dz = ux * cy - uy * cx;
  return Vector3<T>(x + (cx * w + dx) * T(2), y + (cy * w + dy) * T(2), z + (cz * w + dz) * T(2));
}

}  // namespace quatframe
