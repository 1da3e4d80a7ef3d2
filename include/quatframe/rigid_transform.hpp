// quatframe frames: the untyped rigid transform (rotation and translation), the frame graph's
// currency and the group SE(3) of se3.hpp; FrameTransform (transform.hpp) is its typed form.
#pragma once

#include <optional>
#include <type_traits>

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

/// Why the homogeneous 4×4 matrix h is not a rigid motion, or nothing when it is — the one rule
/// that rigid_transform_from_matrix and FrameTransform::try_from_matrix both apply, in this order:
/// a NaN or an infinity in any entry (non_finite); a last row that is not exactly (0, 0, 0, 1)
/// (not_orthonormal: no rigid motion); the rotation block's rotation_matrix_problem
/// (not_orthonormal, reflection).
template <typename T>
[[nodiscard]] std::optional<ErrorCode> rigid_transform_matrix_problem(
    const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
  if (!detail::all_finite(h)) return ErrorCode::non_finite;
  if (!(h(3, 0) == T(0) && h(3, 1) == T(0) && h(3, 2) == T(0) && h(3, 3) == T(1))) return ErrorCode::not_orthonormal;
  return rotation_matrix_problem(Matrix3<T>(h.template topLeftCorner<3, 3>()), tol);
}

/// Validates a homogeneous 4×4 matrix (rigid_transform_matrix_problem) and returns its transform:
/// Error(non_finite) for a NaN or an infinity anywhere, Error(not_orthonormal) for a last row that
/// is not (0, 0, 0, 1), then what check_rotation_matrix throws for the rotation block.
template <typename T>
[[nodiscard]] RigidTransform<T> rigid_transform_from_matrix(const Eigen::Matrix<T, 4, 4>& h,
                                                            const T& tol = default_tolerance<T>()) {
  const Matrix3<T> r = h.template topLeftCorner<3, 3>();
  const Vector3<T> t = h.template topRightCorner<3, 1>();
  if (const std::optional<ErrorCode> problem = rigid_transform_matrix_problem(h, tol)) {
    if (*problem == ErrorCode::non_finite && detail::all_finite(r)) {
      detail::require_finite("translation", t.x(), t.y(), t.z());
      ::quatframe::detail::raise(ErrorCode::non_finite, "homogeneous matrix's last row contains NaN or infinity");
    }
    if (*problem == ErrorCode::not_orthonormal && detail::all_finite(h) &&
        !(h(3, 0) == T(0) && h(3, 1) == T(0) && h(3, 2) == T(0) && h(3, 3) == T(1))) {
      ::quatframe::detail::raise(ErrorCode::not_orthonormal, "homogeneous matrix's last row is not (0, 0, 0, 1)");
    }
    check_rotation_matrix(r, tol);  // the rotation block's problem, with its message
    ::quatframe::detail::raise(*problem, "homogeneous matrix is not a rigid motion");  // not reached
  }
  return {detail::quaternion_from_valid_matrix(r), t};
}

}  // namespace quatframe
