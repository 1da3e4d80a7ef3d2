// quatframe representations: how far apart two rotations are.
#pragma once

#include <cmath>

#include "quaternion.hpp"

namespace quatframe {

/// The geodesic angle in [0, π] between two unit rotations a and b (not checked): the angle of
/// the turn a⁻¹ ⊗ b, 2·atan2(‖vec‖, |w|). Sign-invariant (q ≡ −q). Its error is a few ε radians
/// at every angle (forming a⁻¹ ⊗ b costs that much), where the textbook 2·acos(|a·b|) loses
/// √ε ≈ 1e-8 rad near 0.
template <typename T>
[[nodiscard]] T angular_distance(const Quaternion<T>& a, const Quaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  using std::abs;
  using std::atan2;
  using std::sqrt;
  const Quaternion<T> d = a.conjugate() * b;
  return T(2) * atan2(detail::safe_norm(d.vec()), abs(d.w()));
}

/// True when a and b are the same rotation within `angle_tolerance` radians of geodesic angle.
template <typename T>
[[nodiscard]] bool is_approx_rotation(const Quaternion<T>& a, const Quaternion<T>& b,
                                      const T& angle_tolerance) noexcept(detail::nothrow_scalar<T>) {
  return angular_distance(a, b) <= angle_tolerance;
}

}  // namespace quatframe
