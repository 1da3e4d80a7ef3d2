// quatframe representations: the other quaternion conventions users arrive with, each reached by
// a named function. quatframe's own is the frame rotation ^A_B q, scalar first, Hamilton product.
#pragma once

#include "axis_angle.hpp"
#include "quaternion.hpp"

namespace quatframe {

/// The active quaternion of ^A_B q: the rotation that turns A's axes onto B's, i.e. the
/// orientation of B in A as Eigen, scipy and ROS build it from the same axis and angle:
/// (cos θ/2, +sin θ/2 · n). It is the conjugate, ^B_A q, and carries coordinates from B to A.
template <typename T>
[[nodiscard]] Quaternion<T> active_from_frame(const Quaternion<T>& q_A_B) noexcept(detail::nothrow_scalar<T>) {
  return q_A_B.conjugate();
}
/// ^A_B q from the active quaternion that turns A's axes onto B's (the conjugate).
template <typename T>
[[nodiscard]] Quaternion<T> frame_from_active(const Quaternion<T>& active) noexcept(detail::nothrow_scalar<T>) {
  return active.conjugate();
}

/// The coefficients in scalar-last order (x, y, z, w). Storage only: the meaning is unchanged.
template <typename T>
[[nodiscard]] Vector4<T> to_scalar_last(const Quaternion<T>& q) noexcept(detail::nothrow_scalar<T>) {
  return Vector4<T>(q.x(), q.y(), q.z(), q.w());
}
/// A quaternion from coefficients in scalar-last order (x, y, z, w).
template <typename T>
[[nodiscard]] Quaternion<T> from_scalar_last(const Vector4<T>& xyzw) noexcept(detail::nothrow_scalar<T>) {
  return Quaternion<T>(xyzw(3), xyzw(0), xyzw(1), xyzw(2));
}

/// The JPL quaternion q̄ = (x, y, z, w) (Trawny & Roumeliotis, "Indirect Kalman filter for 3D
/// attitude estimation", 2005: scalar last, i⊗j = −k) of the same frame rotation: its C(q̄)
/// is ^A_B M, carrying A coordinates to B. Its coefficients are (−x, −y, −z, w) of ^A_B q —
/// numerically the active quaternion in scalar-last order — and q̄_AC = q̄_BC ⊗_JPL q̄_AB
/// composes in the same order as quatframe.
template <typename T>
[[nodiscard]] Vector4<T> to_jpl(const Quaternion<T>& q_A_B) noexcept(detail::nothrow_scalar<T>) {
  return Vector4<T>(-q_A_B.x(), -q_A_B.y(), -q_A_B.z(), q_A_B.w());
}
/// ^A_B q from the JPL quaternion (x, y, z, w) whose C(q̄) carries A coordinates to B.
template <typename T>
[[nodiscard]] Quaternion<T> from_jpl(const Vector4<T>& jpl_xyzw) noexcept(detail::nothrow_scalar<T>) {
  return Quaternion<T>(jpl_xyzw(3), -jpl_xyzw(0), -jpl_xyzw(1), -jpl_xyzw(2));
}
/// The JPL product a ⊗_JPL b of two JPL quaternions (x, y, z, w): equal to b ⊗ a under Hamilton's rule.
template <typename T>
[[nodiscard]] Vector4<T> jpl_product(const Vector4<T>& a, const Vector4<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return to_scalar_last(from_scalar_last(b) * from_scalar_last(a));
}

/// scipy's `Rotation.as_quat()` of the active rotation that turns A's axes onto B's (scalar
/// last): (−x, −y, −z, w) of ^A_B q. scipy's `as_matrix()` of it is ^B_A M = (^A_B M)ᵀ; its
/// `as_rotvec()`, `as_mrp()` and `as_euler()` equal quatframe's.
template <typename T>
[[nodiscard]] Vector4<T> to_scipy_quat(const Quaternion<T>& q_A_B) noexcept(detail::nothrow_scalar<T>) {
  return to_scalar_last(active_from_frame(q_A_B));
}
/// ^A_B q from scipy's `Rotation.from_quat([x, y, z, w])` that turns A's axes onto B's.
template <typename T>
[[nodiscard]] Quaternion<T> from_scipy_quat(const Vector4<T>& xyzw) noexcept(detail::nothrow_scalar<T>) {
  return frame_from_active(from_scalar_last(xyzw));
}

}  // namespace quatframe
