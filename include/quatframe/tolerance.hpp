// quatframe: the tolerances that decide whether an input is a rotation.
#pragma once

#include <type_traits>

#include <Eigen/Core>

namespace quatframe {

/// Default tolerance for validating inputs: a quaternion or axis is unit when |‖q‖ − 1| ≤ tol,
/// a matrix is orthonormal when max|MᵀM − I| ≤ tol. It is max(1e-6, 64·ε): loose enough for
/// values printed to 7 significant digits, tight enough that no scaled or sheared input
/// passes. Inputs that pass are normalised exactly, so the tolerance never leaks into a result.
template <typename T>
[[nodiscard]] T default_tolerance() noexcept(std::is_floating_point_v<T>) {
  using Real = typename Eigen::NumTraits<T>::Real;
  const Real floor = static_cast<Real>(1e-6);
  const Real scaled = Real(64) * Eigen::NumTraits<Real>::epsilon();
  return T(scaled > floor ? scaled : floor);
}

/// Default tolerance (radians) for reporting a gimbal lock: the middle Euler angle within
/// max(1e-7, 8ε) of its singular value (±π/2, or 0 / π). 1e-7 is the threshold at which scipy's
/// `as_euler` warns of a lock; 8ε keeps float above its own rounding of the middle angle. Inside
/// it the first and third angles are each determined only to about (input error) / distance;
/// the report changes no angle (see EulerAngles).
template <typename T>
[[nodiscard]] T gimbal_lock_tolerance() noexcept(std::is_floating_point_v<T>) {
  using Real = typename Eigen::NumTraits<T>::Real;
  const Real floor = static_cast<Real>(1e-7);
  const Real scaled = Real(8) * Eigen::NumTraits<Real>::epsilon();
  return T(scaled > floor ? scaled : floor);
}

}  // namespace quatframe
