// quatframe frames: rigid transforms (rotation and translation), and points versus directions.
#pragma once

#include <type_traits>

#include "frame_rotation.hpp"
#include "frame_vector.hpp"
#include "rigid_transform.hpp"
#include "se3.hpp"

namespace quatframe {

/// A twist ξ = (ρ, φ) written in frame F (se3.hpp's convention): the motion of a frame, ρ the
/// velocity of its origin and φ its rotation vector, both in F's coordinates, for unit time. A
/// twist of FrameTransform<To, From> is written in To (se3's left form) or From (the right form).
template <typename F, typename T = double>
class Twist {
 public:
  using frame = F;
  Twist() = default;
  Twist(const Direction<F, T>& linear, const Tangent<F, T>& angular) noexcept(detail::nothrow_scalar<T>)
      : xi_(se3::twist<T>(linear.coords(), angular.coords())) {}
  /// From (ρ, φ) as one 6-vector, translation first.
  explicit Twist(const se3::Vector6<T>& xi) noexcept(detail::nothrow_scalar<T>) : xi_(xi) {}
  [[nodiscard]] Direction<F, T> linear() const noexcept(detail::nothrow_scalar<T>) {
    return Direction<F, T>(se3::rho(xi_));
  }
  [[nodiscard]] Tangent<F, T> angular() const noexcept(detail::nothrow_scalar<T>) {
    return Tangent<F, T>(se3::phi(xi_));
  }
  [[nodiscard]] const se3::Vector6<T>& vector() const noexcept { return xi_; }
  [[nodiscard]] Twist operator*(const T& s) const noexcept(detail::nothrow_scalar<T>) {
    return Twist(se3::Vector6<T>(xi_ * s));
  }

 private:
  se3::Vector6<T> xi_ = se3::Vector6<T>::Zero();
};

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
  /// The same, or the ErrorCode from_matrix would throw: rigid_transform_matrix_problem, the
  /// rule both apply (non_finite anywhere, then not_orthonormal for a last row that is not
  /// 0 0 0 1, then the rotation block's problem).
  [[nodiscard]] static Result<FrameTransform> try_from_matrix(
      const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
    if (const auto problem = rigid_transform_matrix_problem(h, tol)) return *problem;
    const Matrix3<T> r = h.template topLeftCorner<3, 3>();
    const Vector3<T> t = h.template topRightCorner<3, 1>();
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

  // ---- The calculus on SE(3) (se3.hpp; rotation and translation coupled by the screw) ----
  // A twist of FrameTransform<To, From> is a Twist<To> (se3's left form: the To frame moved by ξ
  // written in To) or a Twist<From> (the right form); the twist's frame chooses the form, and a
  // third frame does not compile. Untyped Jacobians: se3:: with an explicit Perturbation.

  /// To is From moved by the twist ξ (the same numbers in To and From: a twist is unchanged by its
  /// own motion). se3::exp.
  template <typename F>
  [[nodiscard]] static FrameTransform exp(const Twist<F, T>& xi) noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<F, To> || std::is_same_v<F, From>,
                  "quatframe: the twist of FrameTransform<To, From> is written in To or From, not in a third frame");
    return FrameTransform(se3::exp(xi.vector()));
  }
  /// The twist that moves From into To, written in F (To or From), ‖φ‖ ∈ [0, π]: se3::log.
  template <typename F>
  [[nodiscard]] Twist<F, T> log() const noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<F, To> || std::is_same_v<F, From>,
                  "quatframe: the twist of FrameTransform<To, From> is written in To or From, not in a third frame");
    return Twist<F, T>(se3::log(t_));
  }
  /// self ⊕ ξ on SE(3): the To frame moved further by ξ, written in F (To: Exp(ξ)·self; From:
  /// self·Exp(ξ)).
  template <typename F>
  [[nodiscard]] FrameTransform se3_plus(const Twist<F, T>& xi) const noexcept(detail::nothrow_scalar<T>) {
    return FrameTransform(se3::plus(t_, xi.vector(), detail::tangent_form<To, From, F>()));
  }
  /// self ⊖ x on SE(3), written in F: x.se3_plus(self.se3_minus<F>(x)) is self.
  template <typename F>
  [[nodiscard]] Twist<F, T> se3_minus(const FrameTransform& x) const noexcept(detail::nothrow_scalar<T>) {
    return Twist<F, T>(se3::minus(t_, x.t_, detail::tangent_form<To, From, F>()));
  }
  /// Ad(self): Twist<From> coordinates to Twist<To> coordinates (se3::adjoint).
  [[nodiscard]] se3::Matrix6<T> adjoint() const noexcept(detail::nothrow_scalar<T>) { return se3::adjoint(t_); }
  /// Carries a twist written in From into To coordinates: Ad(self)·ξ.
  [[nodiscard]] Twist<To, T> operator*(const Twist<From, T>& xi) const noexcept(detail::nothrow_scalar<T>) {
    return Twist<To, T>(se3::Vector6<T>(se3::adjoint(t_) * xi.vector()));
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

/// Screw linear interpolation: x0 (s = 0) to x1 (s = 1) at constant twist along the screw of the
/// shorter turn (se3::sclerp); s outside [0, 1] extrapolates.
template <typename To, typename From, typename T>
[[nodiscard]] FrameTransform<To, From, T> sclerp(const FrameTransform<To, From, T>& x0,
                                                 const FrameTransform<To, From, T>& x1,
                                                 const T& s) noexcept(detail::nothrow_scalar<T>) {
  return FrameTransform<To, From, T>::from_rigid_transform(se3::sclerp(x0.rigid_transform(), x1.rigid_transform(), s));
}

/// A pure rotation moves points and directions alike (the two frames share their origin).
template <typename To, typename From, typename T, typename F, typename K>
[[nodiscard]] FrameVector<To, K, T> operator*(const FrameRotation<To, From, T>& r,
                                              const FrameVector<F, K, T>& v) noexcept(detail::nothrow_scalar<T>) {
  static_assert(std::is_same_v<F, From>, "quatframe: the vector is not in the rotation's From frame");
  return FrameVector<To, K, T>(r * v.coords());
}

}  // namespace quatframe
