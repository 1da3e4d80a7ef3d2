// quatframe frames: rigid transforms (rotation and translation), and points versus directions.
#pragma once

#include <type_traits>

#include "frame_rotation.hpp"

namespace quatframe {

/// What a FrameVector is: a position (translated by a transform) or a free vector (not).
struct point_kind {};
struct direction_kind {};

namespace detail {
template <typename>
inline constexpr bool always_false = false;
}  // namespace detail

/// Coordinates of a vector in frame `Frame`, of kind point_kind (a position: a transform rotates
/// and translates it) or direction_kind (a free vector — direction, axis, velocity, displacement:
/// only rotated). One template for both, used through the aliases Point<Frame> and
/// Direction<Frame>. The algebra is the affine one: point − point is a direction, point ±
/// direction a point; directions add, negate, scale, dot, cross and have a norm; two points do
/// not add and a point does not scale (either would depend on where the frame's origin is). A
/// point is never silently a direction or the other way round, and frames never mix: each of
/// those is a compile error with a quatframe message.
template <typename Frame, typename Kind, typename T = double>
class FrameVector {
  static_assert(std::is_same_v<Kind, point_kind> || std::is_same_v<Kind, direction_kind>,
                "quatframe: a FrameVector's kind is point_kind or direction_kind");

 public:
  using frame = Frame;
  using kind = Kind;
  using Scalar = T;
  static constexpr bool is_point = std::is_same_v<Kind, point_kind>;

  FrameVector() noexcept : coords_(Vector3<T>::Zero()) {}
  explicit FrameVector(const Vector3<T>& coords_in_Frame) noexcept : coords_(coords_in_Frame) {}
  FrameVector(const T& x, const T& y, const T& z) noexcept : coords_(x, y, z) {}
  /// Refused: a vector of another frame, kind or scalar type (the message says which).
  template <typename F, typename K, typename U,
            typename = std::enable_if_t<!std::is_same_v<FrameVector<F, K, U>, FrameVector>>>
  FrameVector(const FrameVector<F, K, U>&) {  // NOLINT(google-explicit-constructor): refuses, never converts
    static_assert(std::is_same_v<F, Frame>,
                  "quatframe: the vector is in another frame: carry it with a FrameRotation or FrameTransform");
    static_assert(!std::is_same_v<F, Frame> || std::is_same_v<K, Kind>,
                  "quatframe: a Point is not a Direction nor the other way round: a point minus a point is the "
                  "direction between them, a point plus a direction a point");
    static_assert(!std::is_same_v<F, Frame> || !std::is_same_v<K, Kind> || std::is_same_v<U, T>,
                  "quatframe: the scalar types differ: use .cast<U>(), quatframe does not narrow or widen silently");
  }

  /// The coordinates in Frame.
  [[nodiscard]] const Vector3<T>& coords() const noexcept { return coords_; }
  [[nodiscard]] const T& x() const noexcept { return coords_.x(); }
  [[nodiscard]] const T& y() const noexcept { return coords_.y(); }
  [[nodiscard]] const T& z() const noexcept { return coords_.z(); }

  /// The same vector in another scalar type.
  template <typename U>
  [[nodiscard]] FrameVector<Frame, Kind, U> cast() const {
    return FrameVector<Frame, Kind, U>(coords_.template cast<U>());
  }

  // Directions only (a point's length or negation depends on where the origin is).
  [[nodiscard]] T norm() const {
    static_assert(!is_point, "quatframe: a point has no length: take (p - origin).norm() for its distance");
    return coords_.norm();
  }
  [[nodiscard]] T squared_norm() const {
    static_assert(!is_point, "quatframe: a point has no length: take (p - origin).squared_norm()");
    return coords_.squaredNorm();
  }
  /// The unit direction; a zero direction gives NaN (as Eigen's normalized() does not: check norm()).
  [[nodiscard]] FrameVector normalized() const {
    static_assert(!is_point, "quatframe: a point does not normalise: it is a position, not a direction");
    return FrameVector(coords_ / coords_.norm());
  }
  [[nodiscard]] FrameVector operator-() const {
    static_assert(!is_point, "quatframe: a point does not negate: negate the direction from the origin instead");
    return FrameVector(-coords_);
  }

 private:
  Vector3<T> coords_;
};

/// A position in frame `Frame`: rotated and translated by a transform.
template <typename Frame, typename T = double>
using Point = FrameVector<Frame, point_kind, T>;
/// A free vector in frame `Frame` (direction, axis, velocity, displacement): only rotated.
template <typename Frame, typename T = double>
using Direction = FrameVector<Frame, direction_kind, T>;

namespace detail {
template <typename FA, typename FB>
constexpr void require_same_frame() {
  static_assert(std::is_same_v<FA, FB>,
                "quatframe: the two vectors are in different frames: carry one into the other's frame first");
}
}  // namespace detail

/// point − point: the direction from b to a. direction − direction: their difference.
template <typename FA, typename FB, typename K, typename T>
[[nodiscard]] FrameVector<FA, direction_kind, T> operator-(const FrameVector<FA, K, T>& a, const FrameVector<FB, K, T>& b) {
  detail::require_same_frame<FA, FB>();
  return FrameVector<FA, direction_kind, T>(a.coords() - b.coords());
}
/// point ± direction: a point; direction + direction: a direction. Two points do not add.
template <typename FA, typename FB, typename K, typename T>
[[nodiscard]] FrameVector<FA, K, T> operator+(const FrameVector<FA, K, T>& a, const FrameVector<FB, direction_kind, T>& d) {
  detail::require_same_frame<FA, FB>();
  return FrameVector<FA, K, T>(a.coords() + d.coords());
}
template <typename FA, typename FB, typename T>
[[nodiscard]] FrameVector<FA, point_kind, T> operator-(const FrameVector<FA, point_kind, T>& p,
                                         const FrameVector<FB, direction_kind, T>& d) {
  detail::require_same_frame<FA, FB>();
  return FrameVector<FA, point_kind, T>(p.coords() - d.coords());
}
/// direction + point: a point.
template <typename FA, typename FB, typename T>
[[nodiscard]] FrameVector<FB, point_kind, T> operator+(const FrameVector<FA, direction_kind, T>& d,
                                         const FrameVector<FB, point_kind, T>& p) {
  return p + d;
}
template <typename FA, typename FB, typename T>
void operator+(const FrameVector<FA, point_kind, T>&, const FrameVector<FB, point_kind, T>&) {
  static_assert(detail::always_false<T>,
                "quatframe: two points do not add (the sum depends on where the origin is): a point plus a "
                "direction is a point, a point minus a point a direction");
}
template <typename FA, typename FB, typename T>
void operator-(const FrameVector<FA, direction_kind, T>&, const FrameVector<FB, point_kind, T>&) {
  static_assert(detail::always_false<T>,
                "quatframe: a direction minus a point is nothing: a point minus a direction is a point");
}

/// Scaling: directions only.
template <typename F, typename K, typename T>
[[nodiscard]] FrameVector<F, K, T> operator*(const T& s, const FrameVector<F, K, T>& v) {
  static_assert(std::is_same_v<K, direction_kind>,
                "quatframe: a point does not scale (the result would depend on where the origin is)");
  return FrameVector<F, K, T>(s * v.coords());
}
template <typename F, typename K, typename T>
[[nodiscard]] FrameVector<F, K, T> operator*(const FrameVector<F, K, T>& v, const T& s) {
  return s * v;
}
template <typename F, typename K, typename T>
[[nodiscard]] FrameVector<F, K, T> operator/(const FrameVector<F, K, T>& v, const T& s) {
  static_assert(std::is_same_v<K, direction_kind>,
                "quatframe: a point does not scale (the result would depend on where the origin is)");
  return FrameVector<F, K, T>(v.coords() / s);
}

/// The dot product of two directions of the same frame.
template <typename FA, typename FB, typename KA, typename KB, typename T>
[[nodiscard]] T dot(const FrameVector<FA, KA, T>& a, const FrameVector<FB, KB, T>& b) {
  static_assert(std::is_same_v<KA, direction_kind> && std::is_same_v<KB, direction_kind>,
                "quatframe: dot takes two directions; for a point take the direction from an origin first");
  detail::require_same_frame<FA, FB>();
  return a.coords().dot(b.coords());
}
/// The cross product of two directions of the same (right-handed) frame.
template <typename FA, typename FB, typename KA, typename KB, typename T>
[[nodiscard]] FrameVector<FA, direction_kind, T> cross(const FrameVector<FA, KA, T>& a, const FrameVector<FB, KB, T>& b) {
  static_assert(std::is_same_v<KA, direction_kind> && std::is_same_v<KB, direction_kind>,
                "quatframe: cross takes two directions; for a point take the direction from an origin first");
  detail::require_same_frame<FA, FB>();
  const Vector3<T>& u = a.coords();
  const Vector3<T>& v = b.coords();  // written out: Eigen's cross() needs its Geometry module
  return FrameVector<FA, direction_kind, T>(u.y() * v.z() - u.z() * v.y(), u.z() * v.x() - u.x() * v.z(),
                                            u.x() * v.y() - u.y() * v.x());
}

/// A rigid transform with its frames known only at run time (the frame graph's currency):
/// `rotation` is ^From_To q (carries From coordinates to To) and `translation` is the origin of
/// From written in To, so that a point maps as p_To = R · p_From + translation.
template <typename T = double>
struct RigidTransform {
  Quaternion<T> rotation;
  Vector3<T> translation = Vector3<T>::Zero();

  [[nodiscard]] static RigidTransform identity() { return {Quaternion<T>(), Vector3<T>::Zero()}; }
  /// Point: rotate, then translate.
  [[nodiscard]] Vector3<T> apply_to_point(const Vector3<T>& p_in_From) const { return transform(rotation, p_in_From) + translation; }
  /// Direction: rotate only.
  [[nodiscard]] Vector3<T> apply_to_direction(const Vector3<T>& d_in_From) const { return transform(rotation, d_in_From); }
  /// To ← From becomes From ← To: rotation conjugated, translation −R⁻¹ · t.
  [[nodiscard]] RigidTransform inverse() const {
    const Quaternion<T> inv = rotation.conjugate();
    return {inv, -transform(inv, translation)};
  }
  /// The 4×4 homogeneous matrix [^From_To M, t; 0 0 0 1].
  [[nodiscard]] Eigen::Matrix<T, 4, 4> matrix() const {
    Eigen::Matrix<T, 4, 4> h = Eigen::Matrix<T, 4, 4>::Identity();
    h.template topLeftCorner<3, 3>() = matrix_from_quaternion(rotation);
    h.template topRightCorner<3, 1>() = translation;
    return h;
  }
};

/// (C ← B) ∘ (B ← A) = C ← A: rotation ^B_C q ⊗ ^A_B q (renormalised, as FrameRotation's
/// product, so that chains of transforms stay rigid), translation R_CB · t_BA + t_CB.
template <typename T>
[[nodiscard]] RigidTransform<T> operator*(const RigidTransform<T>& C_from_B, const RigidTransform<T>& B_from_A) {
  return {renormalized(C_from_B.rotation * B_from_A.rotation), C_from_B.apply_to_point(B_from_A.translation)};
}

/// Validates a homogeneous 4×4 matrix and returns its transform: the last row must be exactly
/// (0, 0, 0, 1) (Error(not_orthonormal) otherwise — it is no rigid motion), the rotation block
/// passes check_rotation_matrix, the translation is finite.
template <typename T>
[[nodiscard]] RigidTransform<T> rigid_transform_from_matrix(const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) {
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
  [[nodiscard]] static FrameTransform turned_and_moved(const FrameRotation<To, From, T>& turn,
                                                       const Point<From, T>& origin_of_To) {
    return FrameTransform(RigidTransform<T>{turn.quaternion(), -(turn * origin_of_To.coords())});
  }
  /// Refused: a transform of other frames or scalar type (the message says which).
  template <typename OtherTo, typename OtherFrom, typename U,
            typename = std::enable_if_t<!std::is_same_v<FrameTransform<OtherTo, OtherFrom, U>, FrameTransform>>>
  FrameTransform(const FrameTransform<OtherTo, OtherFrom, U>&) {  // NOLINT(google-explicit-constructor): refuses
    detail::refuse_other_frames<To, From, T, OtherTo, OtherFrom, U>();
  }
  [[nodiscard]] static FrameTransform identity() { return FrameTransform(); }
  /// From a homogeneous matrix [^From_To M, origin of From in To; 0 0 0 1], validated
  /// (see rigid_transform_from_matrix).
  [[nodiscard]] static FrameTransform from_matrix(const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) {
    return FrameTransform(rigid_transform_from_matrix(h, tol));
  }
  /// The same, or the ErrorCode from_matrix would throw (not_orthonormal for a last row that is
  /// not 0 0 0 1, non_finite, or the rotation block's problem).
  [[nodiscard]] static Result<FrameTransform> try_from_matrix(const Eigen::Matrix<T, 4, 4>& h,
                                                              const T& tol = default_tolerance<T>()) noexcept(
      std::is_floating_point_v<T>) {
    if (!(h(3, 0) == T(0) && h(3, 1) == T(0) && h(3, 2) == T(0) && h(3, 3) == T(1))) return ErrorCode::not_orthonormal;
    const Matrix3<T> r = h.template topLeftCorner<3, 3>();
    const Vector3<T> t = h.template topRightCorner<3, 1>();
    if (const auto problem = rotation_matrix_problem(r, tol)) return *problem;
    if (!detail::all_finite(t)) return ErrorCode::non_finite;
    return FrameTransform(RigidTransform<T>{detail::quaternion_from_valid_matrix(r), t});
  }
  /// From an untyped transform whose frames the caller vouches for.
  [[nodiscard]] static FrameTransform from_rigid_transform(const RigidTransform<T>& t) { return FrameTransform(t); }

  [[nodiscard]] FrameRotation<To, From, T> rotation() const {
    return FrameRotation<To, From, T>::from_unit_quaternion_unchecked(t_.rotation);
  }
  /// From's origin in To.
  [[nodiscard]] Point<To, T> origin() const { return Point<To, T>(t_.translation); }
  [[nodiscard]] const RigidTransform<T>& rigid_transform() const { return t_; }
  [[nodiscard]] Eigen::Matrix<T, 4, 4> matrix() const { return t_.matrix(); }

  [[nodiscard]] FrameTransform<From, To, T> inverse() const {
    return FrameTransform<From, To, T>::from_rigid_transform(t_.inverse());
  }

  template <typename RhsTo, typename RhsFrom>
  [[nodiscard]] FrameTransform<To, RhsFrom, T> operator*(const FrameTransform<RhsTo, RhsFrom, T>& rhs) const {
    static_assert(std::is_same_v<From, RhsTo>,
                  "quatframe: frames do not chain: in FrameTransform<C, B> * FrameTransform<B, A> the left "
                  "side's From frame must be the right side's To frame");
    return FrameTransform<To, RhsFrom, T>::from_rigid_transform(t_ * rhs.rigid_transform());
  }

  /// A point is rotated and translated, a direction only rotated; the vector must be in From.
  template <typename F, typename K>
  [[nodiscard]] FrameVector<To, K, T> operator*(const FrameVector<F, K, T>& v) const {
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
  explicit FrameTransform(const RigidTransform<T>& t) : t_(t) {}
  RigidTransform<T> t_ = RigidTransform<T>::identity();
};

/// A pure rotation moves points and directions alike (the two frames share their origin).
template <typename To, typename From, typename T, typename F, typename K>
[[nodiscard]] FrameVector<To, K, T> operator*(const FrameRotation<To, From, T>& r, const FrameVector<F, K, T>& v) {
  static_assert(std::is_same_v<F, From>, "quatframe: the vector is not in the rotation's From frame");
  return FrameVector<To, K, T>(r * v.coords());
}

}  // namespace quatframe
