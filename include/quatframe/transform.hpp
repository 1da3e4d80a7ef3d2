// quatframe frames: rigid transforms (rotation and translation), and points versus directions.
#pragma once

#include <type_traits>

#include "frame_rotation.hpp"

namespace quatframe {

/// A position in frame `Frame`: its coordinates there. A transform moves it by rotation and
/// translation. Points subtract to a Direction and take a Direction added; two points do not add.
template <typename Frame, typename T = double>
class Point {
 public:
  using frame = Frame;
  Point() : coords_(Vector3<T>::Zero()) {}
  explicit Point(const Vector3<T>& coords_in_Frame) : coords_(coords_in_Frame) {}
  Point(T x, T y, T z) : coords_(x, y, z) {}
  /// The coordinates in Frame.
  const Vector3<T>& coords() const { return coords_; }

 private:
  Vector3<T> coords_;
};

/// A free vector in frame `Frame`: a direction, axis, velocity or displacement. A transform
/// only rotates it; translation does not apply.
template <typename Frame, typename T = double>
class Direction {
 public:
  using frame = Frame;
  Direction() : coords_(Vector3<T>::Zero()) {}
  explicit Direction(const Vector3<T>& coords_in_Frame) : coords_(coords_in_Frame) {}
  Direction(T x, T y, T z) : coords_(x, y, z) {}
  /// The coordinates in Frame.
  const Vector3<T>& coords() const { return coords_; }

 private:
  Vector3<T> coords_;
};

template <typename F, typename T>
Direction<F, T> operator-(const Point<F, T>& a, const Point<F, T>& b) {
  return Direction<F, T>(a.coords() - b.coords());
}
template <typename F, typename T>
Point<F, T> operator+(const Point<F, T>& p, const Direction<F, T>& d) {
  return Point<F, T>(p.coords() + d.coords());
}
template <typename F, typename T>
Point<F, T> operator-(const Point<F, T>& p, const Direction<F, T>& d) {
  return Point<F, T>(p.coords() - d.coords());
}
template <typename F, typename T>
Direction<F, T> operator+(const Direction<F, T>& a, const Direction<F, T>& b) {
  return Direction<F, T>(a.coords() + b.coords());
}
template <typename F, typename T>
Direction<F, T> operator-(const Direction<F, T>& a, const Direction<F, T>& b) {
  return Direction<F, T>(a.coords() - b.coords());
}
template <typename F, typename T>
Direction<F, T> operator*(const T& s, const Direction<F, T>& d) {
  return Direction<F, T>(s * d.coords());
}

/// A rigid transform with its frames known only at run time (the frame graph's currency):
/// `rotation` is ^From_To q (carries From coordinates to To) and `translation` is the origin of
/// From written in To, so that a point maps as p_To = R · p_From + translation.
template <typename T = double>
struct RigidTransform {
  Quaternion<T> rotation;
  Vector3<T> translation = Vector3<T>::Zero();

  static RigidTransform identity() { return {Quaternion<T>(), Vector3<T>::Zero()}; }
  /// Point: rotate, then translate.
  Vector3<T> apply_to_point(const Vector3<T>& p_in_From) const { return transform(rotation, p_in_From) + translation; }
  /// Direction: rotate only.
  Vector3<T> apply_to_direction(const Vector3<T>& d_in_From) const { return transform(rotation, d_in_From); }
  /// To ← From becomes From ← To: rotation conjugated, translation −R⁻¹ · t.
  RigidTransform inverse() const {
    const Quaternion<T> inv = rotation.conjugate();
    return {inv, -transform(inv, translation)};
  }
  /// The 4×4 homogeneous matrix [^From_To M, t; 0 0 0 1].
  Eigen::Matrix<T, 4, 4> matrix() const {
    Eigen::Matrix<T, 4, 4> h = Eigen::Matrix<T, 4, 4>::Identity();
    h.template topLeftCorner<3, 3>() = matrix_from_quaternion(rotation);
    h.template topRightCorner<3, 1>() = translation;
    return h;
  }
};

/// (C ← B) ∘ (B ← A) = C ← A: rotation ^B_C q ⊗ ^A_B q (renormalised, as FrameRotation's
/// product, so that chains of transforms stay rigid), translation R_CB · t_BA + t_CB.
template <typename T>
RigidTransform<T> operator*(const RigidTransform<T>& C_from_B, const RigidTransform<T>& B_from_A) {
  return {renormalized(C_from_B.rotation * B_from_A.rotation), C_from_B.apply_to_point(B_from_A.translation)};
}

/// Validates a homogeneous 4×4 matrix and returns its transform: the last row must be exactly
/// (0, 0, 0, 1) (Error(not_orthonormal) otherwise — it is no rigid motion), the rotation block
/// passes check_rotation_matrix, the translation is finite.
template <typename T>
RigidTransform<T> rigid_transform_from_matrix(const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) {
  if (!(h(3, 0) == T(0) && h(3, 1) == T(0) && h(3, 2) == T(0) && h(3, 3) == T(1))) {
    throw Error(ErrorCode::not_orthonormal, "homogeneous matrix's last row is not (0, 0, 0, 1)");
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
  static FrameTransform identity() { return FrameTransform(); }
  /// From a homogeneous matrix [^From_To M, origin of From in To; 0 0 0 1], validated
  /// (see rigid_transform_from_matrix).
  static FrameTransform from_matrix(const Eigen::Matrix<T, 4, 4>& h, const T& tol = default_tolerance<T>()) {
    return FrameTransform(rigid_transform_from_matrix(h, tol));
  }
  /// From an untyped transform whose frames the caller vouches for.
  static FrameTransform from_rigid_transform(const RigidTransform<T>& t) { return FrameTransform(t); }

  FrameRotation<To, From, T> rotation() const {
    return FrameRotation<To, From, T>::from_unit_quaternion_unchecked(t_.rotation);
  }
  /// From's origin in To.
  Point<To, T> origin() const { return Point<To, T>(t_.translation); }
  const RigidTransform<T>& rigid_transform() const { return t_; }
  Eigen::Matrix<T, 4, 4> matrix() const { return t_.matrix(); }

  FrameTransform<From, To, T> inverse() const {
    return FrameTransform<From, To, T>::from_rigid_transform(t_.inverse());
  }

  template <typename RhsTo, typename RhsFrom>
  FrameTransform<To, RhsFrom, T> operator*(const FrameTransform<RhsTo, RhsFrom, T>& rhs) const {
    static_assert(std::is_same_v<From, RhsTo>,
                  "quatframe: frames do not chain: in FrameTransform<C, B> * FrameTransform<B, A> the left "
                  "side's From frame must be the right side's To frame");
    return FrameTransform<To, RhsFrom, T>::from_rigid_transform(t_ * rhs.rigid_transform());
  }

  template <typename F>
  Point<To, T> operator*(const Point<F, T>& p) const {
    static_assert(std::is_same_v<F, From>, "quatframe: the point is not in the transform's From frame");
    return Point<To, T>(t_.apply_to_point(p.coords()));
  }
  template <typename F>
  Direction<To, T> operator*(const Direction<F, T>& d) const {
    static_assert(std::is_same_v<F, From>, "quatframe: the direction is not in the transform's From frame");
    return Direction<To, T>(t_.apply_to_direction(d.coords()));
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
template <typename To, typename From, typename T, typename F>
Point<To, T> operator*(const FrameRotation<To, From, T>& r, const Point<F, T>& p) {
  static_assert(std::is_same_v<F, From>, "quatframe: the point is not in the rotation's From frame");
  return Point<To, T>(r * p.coords());
}
template <typename To, typename From, typename T, typename F>
Direction<To, T> operator*(const FrameRotation<To, From, T>& r, const Direction<F, T>& d) {
  static_assert(std::is_same_v<F, From>, "quatframe: the direction is not in the rotation's From frame");
  return Direction<To, T>(r * d.coords());
}

}  // namespace quatframe
