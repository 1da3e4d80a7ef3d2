// quatframe frames: rigid transforms (rotation and translation), and points versus directions.
#pragma once

#include <type_traits>

#include "frame_rotation.hpp"
#include "frame_vector.hpp"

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

/// The rigid motion of frame `From` relative to frame `To`: the rotation ^From_To q and the
/// origin of From written in To. p_To = T · p_From. Frames chain as FrameRotation's do:
/// FrameTransform<C, B> * FrameTransform<B, A> is FrameTransform<C, A>, and anything else does
/// not compile. Points are rotated and translated, directions only rotated; a bare Eigen vector
/// is refused, since it does not say which it is.
template <typename To, typename From, typename T = double>
class FrameTransform {
 public:
  using Scalar = T;
  using to_frame = To;
  using from_frame = From;

  FrameTransform() = default;
  /// Rotation To ← From, and From's origin written in To.
  FrameTransform(const FrameRotation<To, From, T>& rotation, const Point<To, T>& origin_of_From)
      : t_{rotation.quaternion(), origin_of_From.coords()} {}
  /// In the words "To is From turned by `turn` and moved to `origin_of_To`": To's axes are
  /// From's turned by `turn` (FrameRotation<To, From>, e.g. from_axis_angle with the axis in
  /// From, as the seed builds its frames), and To's origin is the point `origin_of_To` written in
  /// From. The result carries From coordinates to To: p_To = turn · (p_From − origin_of_To).
  [[nodiscard]] static FrameTransform turned_and_moved(
      const FrameRotation<To, From, T>& turn, const Point<From, T>& origin_of_To) noexcept(detail::nothrow_scalar<T>) {
    return FrameTransform(RigidTransform<T>{turn.quaternion(), -(turn * origin_of_To.coords())});
  }
  /// Refused: a transform of other frames or scalar type (the message says which).
  template <typename OtherTo, typename OtherFrom, typename U,
            typename = std::enable_if_t<!std::is_same_v<FrameTransform<OtherTo, OtherFrom, U>, FrameTransform>>>
  FrameTransform(const FrameTransform<OtherTo, OtherFrom, U>&) {  // NOLINT(google-explicit-constructor): refuses
    detail::refuse_other_frames<To, From, T, OtherTo, OtherFrom, U>();
  }
  [[nodiscard]] static FrameTransform identity() noexcept(detail::nothrow_scalar<T>) { return FrameTransform(); }
  /// From a homogeneous matrix [^From_To M, origin of From in To; 0 0 0 1], validated
  /// (see rigid_transform_from_matrix).
  [[nodiscard]] static FrameTransform from_matrix(const Eigen::Matrix<T, 4, 4>& h,
                                                  const T& tol = default_tolerance<T>()) {
    return FrameTransform(rigid_transform_from_matrix(h, tol));
  }
  /// The same, or the ErrorCode from_matrix would throw (not_orthonormal for a last row that is
  /// not 0 0 0 1, non_finite, or the rotation block's problem).
  [[nodiscard]] static Result<FrameTransform> try_from_matrix(
      const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
    if (!(h(3, 0) == T(0) && h(3, 1) == T(0) && h(3, 2) == T(0) && h(3, 3) == T(1))) return ErrorCode::not_orthonormal;
    const Matrix3<T> r = h.template topLeftCorner<3, 3>();
    const Vector3<T> t = h.template topRightCorner<3, 1>();
    if (const auto problem = rotation_matrix_problem(r, tol)) return *problem;
    if (!detail::all_finite(t)) return ErrorCode::non_finite;
    return FrameTransform(RigidTransform<T>{detail::quaternion_from_valid_matrix(r), t});
  }
  /// From an untyped transform whose frames the caller vouches for.
  [[nodiscard]] static FrameTransform from_rigid_transform(const RigidTransform<T>& t) { return FrameTransform(t); }

  [[nodiscard]] FrameRotation<To, From, T> rotation() const noexcept(detail::nothrow_scalar<T>) {
    return FrameRotation<To, From, T>::from_unit_quaternion_unchecked(t_.rotation);
  }
  /// From's origin in To.
  [[nodiscard]] Point<To, T> origin() const noexcept(detail::nothrow_scalar<T>) { return Point<To, T>(t_.translation); }
  [[nodiscard]] const RigidTransform<T>& rigid_transform() const noexcept(detail::nothrow_scalar<T>) { return t_; }
  [[nodiscard]] Eigen::Matrix<T, 4, 4> matrix() const noexcept(detail::nothrow_scalar<T>) { return t_.matrix(); }

  [[nodiscard]] FrameTransform<From, To, T> inverse() const noexcept(detail::nothrow_scalar<T>) {
    return FrameTransform<From, To, T>::from_rigid_transform(t_.inverse());
  }

  template <typename RhsTo, typename RhsFrom>
  [[nodiscard]] FrameTransform<To, RhsFrom, T> operator*(const FrameTransform<RhsTo, RhsFrom, T>& rhs) const
      noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<From, RhsTo>,
                  "quatframe: frames do not chain: in FrameTransform<C, B> * FrameTransform<B, A> the left "
                  "side's From frame must be the right side's To frame");
    return FrameTransform<To, RhsFrom, T>::from_rigid_transform(t_ * rhs.rigid_transform());
  }

  // ---- The calculus on the product manifold SO(3) × R³ (rotation and origin perturbed apart) ----
  // As ceres' ProductManifold or an error-state filter keeps a pose: the rotation takes
  // FrameRotation's typed ⊕ (its tangent written in To or From chooses the form), the origin of
  // From (written in To) is moved by a plain Direction<To>. (The SE(3) exponential, which couples
  // the two, is not this.)

  /// The change of a FrameTransform<To, From> on SO(3) × R³: the turn of its rotation, written in
  /// F (To or From), and the shift of From's origin, written in To.
  template <typename F>
  struct Delta {
    Tangent<F, T> turn;
    Direction<To, T> shift;
  };
  /// self ⊕ (turn, shift): rotation().plus(turn), origin() + shift.
  template <typename F>
  [[nodiscard]] FrameTransform plus(const Tangent<F, T>& turn, const Direction<To, T>& shift) const
      noexcept(detail::nothrow_scalar<T>) {
    return FrameTransform(rotation().plus(turn), origin() + shift);
  }
  /// self ⊖ x = (rotation().minus<F>(x.rotation()), origin() − x.origin()), so that
  /// x.plus(d.turn, d.shift) is self.
  template <typename F>
  [[nodiscard]] Delta<F> minus(const FrameTransform& x) const noexcept(detail::nothrow_scalar<T>) {
    return {rotation().template minus<F>(x.rotation()), origin() - x.origin()};
  }

  /// A point is rotated and translated, a direction only rotated; the vector must be in From.
  template <typename F, typename K>
  [[nodiscard]] FrameVector<To, K, T> operator*(const FrameVector<F, K, T>& v) const
      noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<F, From>, "quatframe: the vector is not in the transform's From frame");
    if constexpr (std::is_same_v<K, point_kind>) {
      return FrameVector<To, K, T>(t_.apply_to_point(v.coords()));
    } else {
      return FrameVector<To, K, T>(t_.apply_to_direction(v.coords()));
    }
  }
  template <typename Derived>
  void operator*(const Eigen::MatrixBase<Derived>&) const {
    static_assert(sizeof(Derived) == 0,
                  "quatframe: a FrameTransform needs to know whether a vector is a Point (translated) or a "
                  "Direction (not translated): wrap it in Point<From> or Direction<From>");
  }

 private:
  explicit FrameTransform(const RigidTransform<T>& t) noexcept(detail::nothrow_scalar<T>) : t_(t) {}
  RigidTransform<T> t_ = RigidTransform<T>::identity();
};

/// A pure rotation moves points and directions alike (the two frames share their origin).
template <typename To, typename From, typename T, typename F, typename K>
[[nodiscard]] FrameVector<To, K, T> operator*(const FrameRotation<To, From, T>& r,
                                              const FrameVector<F, K, T>& v) noexcept(detail::nothrow_scalar<T>) {
  static_assert(std::is_same_v<F, From>, "quatframe: the vector is not in the rotation's From frame");
  return FrameVector<To, K, T>(r * v.coords());
}

}  // namespace quatframe
