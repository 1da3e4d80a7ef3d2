// quatframe frames: FrameVector — the coordinates of a point or a direction in a named frame,
// with the affine algebra (Point<Frame>, Direction<Frame>; tangent vectors are directions).
#pragma once

#include <type_traits>

#include "quaternion.hpp"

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
[[nodiscard]] FrameVector<FA, direction_kind, T> operator-(const FrameVector<FA, K, T>& a,
                                                           const FrameVector<FB, K, T>& b) {
  detail::require_same_frame<FA, FB>();
  return FrameVector<FA, direction_kind, T>(a.coords() - b.coords());
}
/// point ± direction: a point; direction + direction: a direction. Two points do not add.
template <typename FA, typename FB, typename K, typename T>
[[nodiscard]] FrameVector<FA, K, T> operator+(const FrameVector<FA, K, T>& a,
                                              const FrameVector<FB, direction_kind, T>& d) {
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
[[nodiscard]] FrameVector<FA, direction_kind, T> cross(const FrameVector<FA, KA, T>& a,
                                                       const FrameVector<FB, KB, T>& b) {
  static_assert(std::is_same_v<KA, direction_kind> && std::is_same_v<KB, direction_kind>,
                "quatframe: cross takes two directions; for a point take the direction from an origin first");
  detail::require_same_frame<FA, FB>();
  const Vector3<T>& u = a.coords();
  const Vector3<T>& v = b.coords();  // written out: Eigen's cross() needs its Geometry module
  return FrameVector<FA, direction_kind, T>(u.y() * v.z() - u.z() * v.y(), u.z() * v.x() - u.x() * v.z(),
                                            u.x() * v.y() - u.y() * v.x());
}

}  // namespace quatframe

namespace quatframe {

/// A tangent vector of a rotation of frames <To, From>: a rotation vector, an angular velocity or
/// a perturbation, written in To or in From (see FrameRotation's calculus and docs/calculus.md).
/// It is a free vector, so a Direction; the alias names the intent.
template <typename Frame, typename T = double>
using Tangent = FrameVector<Frame, direction_kind, T>;

/// A 3×3 Jacobian d out / d in between vectors (or tangents) written in frame `InFrame` and
/// frame `OutFrame`: J · Direction<InFrame> is a Direction<OutFrame>, and chains multiply only
/// when their frames meet (J_c_b · J_b_a is a Jacobian<C, A>). The typed calculus fills these, so
/// a Jacobian used with the tangent of the wrong frame or form does not compile.
template <typename OutFrame, typename InFrame, typename T = double>
class Jacobian {
 public:
  using out_frame = OutFrame;
  using in_frame = InFrame;
  Jacobian() noexcept : m_(Matrix3<T>::Zero()) {}
  explicit Jacobian(const Matrix3<T>& m) noexcept : m_(m) {}
  [[nodiscard]] const Matrix3<T>& matrix() const noexcept { return m_; }
  [[nodiscard]] Matrix3<T>& matrix() noexcept { return m_; }

  /// J · δ: the change of the output (in OutFrame) for the change δ of the input (in InFrame).
  template <typename F, typename K>
  [[nodiscard]] FrameVector<OutFrame, direction_kind, T> operator*(const FrameVector<F, K, T>& d) const {
    static_assert(std::is_same_v<K, direction_kind>,
                  "quatframe: a Jacobian maps changes (directions or tangents), not points");
    static_assert(!std::is_same_v<K, direction_kind> || std::is_same_v<F, InFrame>,
                  "quatframe: the Jacobian's input is written in another frame than this vector");
    return FrameVector<OutFrame, direction_kind, T>(Vector3<T>(m_ * d.coords()));
  }
  /// The chain rule: d out / d mid · d mid / d in.
  template <typename Mid, typename In>
  [[nodiscard]] Jacobian<OutFrame, In, T> operator*(const Jacobian<Mid, In, T>& rhs) const {
    static_assert(std::is_same_v<Mid, InFrame>,
                  "quatframe: Jacobians do not chain: in J_c_b * J_b_a the left side's input frame must be the "
                  "right side's output frame");
    return Jacobian<OutFrame, In, T>(Matrix3<T>(m_ * rhs.matrix()));
  }

 private:
  Matrix3<T> m_;
};

}  // namespace quatframe
