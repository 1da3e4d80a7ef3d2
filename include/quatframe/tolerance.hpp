// quatframe: the tolerances that decide whether an input is a rotation.
#pragma once

#include <Eigen/Core>

namespace quatframe {

/// Default tolerance for validating inputs: a quaternion or axis is unit when |‖q‖ − 1| ≤ tol,
/// a matrix is orthonormal when max|MᵀM − I| ≤ tol. It is max(1e-6, 64·ε): loose enough for
/// values printed to 7 significant digits, tight enough that no scaled or sheared input
/// passes. Inputs that pass are normalised exactly, so the tolerance never leaks into a result.
template <typename T>
T default_tolerance() {
  using Real = typename Eigen::NumTraits<T>::Real;
  const Real floor = static_cast<Real>(1e-6);
  const Real scaled = Real(64) * Eigen::NumTraits<Real>::epsilon();
  return T(scaled > floor ? scaled : floor);
}

/// Tolerance for calling an Euler decomposition a gimbal lock: 2·ε on the half-angle terms of
/// Bernardes & Viollet, i.e. a middle angle within about 4ε (≈ 1e-15 rad in double) of 0, ±π/2
/// or π — the lock itself, to rounding. Inside it the third angle is 0 and the middle angle is
/// snapped to the singular value, which moves the rotation by at most about 4ε; outside it the
/// general formulas rebuild the rotation to a few ε (docs/accuracy.md).
template <typename T>
T gimbal_lock_tolerance() {
  using Real = typename Eigen::NumTraits<T>::Real;
  return T(Real(2) * Eigen::NumTraits<Real>::epsilon());
}

}  // namespace quatframe
