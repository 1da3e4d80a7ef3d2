// quatframe frames: the untyped rigid transform (rotation and translation), the frame graph's
// currency and the group SE(3) of se3.hpp; FrameTransform (transform.hpp) is its typed form.
#pragma once

#include <Eigen/Core>

#include "matrix.hpp"
#include "quaternion.hpp"

namespace quatframe {

/// A rigid transform with its frames known only at run time (the frame graph's currency):
/// `rotation` is ^From_To q (carries From coordinates to To) and `translation` is the origin of
/// From written in To, so that a point maps as p_To = R · p_From + translation.
template <typename T = double>
struct RigidTransform {
  Quaternion<T> rotation;
  Vector3<T> translation = Vector3<T>::Zero();

  [[nodiscard]] static RigidTransform identity() noexcept(detail::nothrow_scalar<T>) {
    return {Quaternion<T>(), Vector3<T>::Zero()};
  }
  /// Point: rotate, then translate.
  [[nodiscard]] Vector3<T> apply_to_point(const Vector3<T>& p_in_From) const noexcept(detail::nothrow_scalar<T>) {
    return transform(rotation, p_in_From) + translation;
  }
  /// Direction: rotate only.
  [[nodiscard]] Vector3<T> apply_to_direction(const Vector3<T>& d_in_From) const noexcept(detail::nothrow_scalar<T>) {
    return transform(rotation, d_in_From);
  }
  /// To ← From becomes From ← To: rotation conjugated, translation −R⁻¹ · t.
  [[nodiscard]] RigidTransform inverse() const noexcept(detail::nothrow_scalar<T>) {
    const Quaternion<T> inv = rotation.conjugate();
    return {inv, -transform(inv, translation)};
  }
  /// The 4×4 homogeneous matrix [^From_To M, t; 0 0 0 1].
  [[nodiscard]] Eigen::Matrix<T, 4, 4> matrix() const noexcept(detail::nothrow_scalar<T>) {
    Eigen::Matrix<T, 4, 4> h = Eigen::Matrix<T, 4, 4>::Identity();
    h.template topLeftCorner<3, 3>() = matrix_from_quaternion(rotation);
    h.template topRightCorner<3, 1>() = translation;
    return h;
  }
};

/// (C ← B) ∘ (B ← A) = C ← A: rotation ^B_C q ⊗ ^A_B q (renormalised, as FrameRotation's
/// product, so that chains of transforms stay rigid), translation R_CB · t_BA + t_CB.
template <typename T>
[[nodiscard]] RigidTransform<T> operator*(const RigidTransform<T>& C_from_B,
                                          const RigidTransform<T>& B_from_A) noexcept(detail::nothrow_scalar<T>) {
  return {renormalized(C_from_B.rotation * B_from_A.rotation), C_from_B.apply_to_point(B_from_A.translation)};
}

/// Validates a homogeneous 4×4 matrix and returns its transform: the last row must be exactly
/// (0, 0, 0, 1) (Error(not_orthonormal) otherwise — it is no rigid motion), the rotation block
/// passes check_rotation_matrix, the translation is finite.
template <typename T>
[[nodiscard]] RigidTransform<T> rigid_transform_from_matrix(const Eigen::Matrix<T, 4, 4>& h,
                                                            const T& tol = default_tolerance<T>()) {
  if (!(h(3, 0) == T(0) && h(3, 1) == T(0) && h(3, 2) == T(0) && h(3, 3) == T(1))) {
    ::quatframe::detail::raise(ErrorCode::not_orthonormal, "homogeneous matrix's last row is not (0, 0, 0, 1)");
  }
  const Matrix3<T> r = h.template topLeftCorner<3, 3>();
  const Vector3<T> t = h.template topRightCorner<3, 1>();
  detail::require_finite("translation", t.x(), t.y(), t.z());
  return {quaternion_from_matrix(r, tol), t};
}

}  // namespace quatframe
