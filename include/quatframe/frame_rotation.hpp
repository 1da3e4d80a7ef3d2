// quatframe frames: FrameRotation<To, From>, the seed's ^From_To q, with frames checked by the compiler.
#pragma once

#include <type_traits>

#include "axis_angle.hpp"
#include "distance.hpp"
#include "euler.hpp"
#include "frame_vector.hpp"
#include "matrix.hpp"
#include "random.hpp"
#include "rodrigues.hpp"
#include "so3.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

namespace detail {
/// The messages for a FrameRotation or FrameTransform initialised from one of other frames or
/// scalar type (a converting constructor that exists only to say why it refuses).
template <typename To, typename From, typename T, typename OtherTo, typename OtherFrom, typename U>
constexpr void refuse_other_frames() {
  constexpr bool swapped = std::is_same_v<To, OtherFrom> && std::is_same_v<From, OtherTo> && !std::is_same_v<To, From>;
  constexpr bool same_frames = std::is_same_v<To, OtherTo> && std::is_same_v<From, OtherFrom>;
  static_assert(!swapped,
                "quatframe: the frames are the other way round: the value goes From -> To in reverse (it is the "
                "inverse of what the type says); write .inverse() if that is what you mean");
  static_assert(swapped || same_frames,
                "quatframe: the frames differ: a rotation or transform of <To, From> cannot hold one of other "
                "frames; compose or invert until the frames are the ones named");
  static_assert(!same_frames || std::is_same_v<T, U>,
                "quatframe: the scalar types differ: use .cast<U>(), quatframe does not narrow or widen silently");
}

/// The perturbation form a tangent written in frame F stands for on a FrameRotation<To, From>:
/// F = To is so3's left form, F = From the right form; one quatframe message for anything else.
template <typename To, typename From, typename F>
constexpr so3::Perturbation tangent_form() {
  constexpr bool known = std::is_same_v<F, To> || std::is_same_v<F, From>;
  static_assert(known,
                "quatframe: a tangent of FrameRotation<To, From> is written in To (so3's left form) or in From (the "
                "right form), not in a third frame: carry it into To or From first");
  static_assert(!known || !std::is_same_v<To, From>,
                "quatframe: To and From are the same type, so the tangent's frame does not say the form: use "
                "so3::plus / so3::minus on quaternion() with an explicit so3::Perturbation");
  return std::is_same_v<F, To> ? so3::Perturbation::left : so3::Perturbation::right;
}
}  // namespace detail

/// The rotation of frame `To` relative to frame `From`: the seed's ^From_To q. It carries
/// coordinates from `From` to `To` (^To v = q ⊗ (0, ^From v) ⊗ q*, ^To v = ^From_To M · ^From v).
/// Any type is a frame tag (`struct Body {};`). Frames chain right to left, as the seed writes
/// them: FrameRotation<C, B> * FrameRotation<B, A> is FrameRotation<C, A>, and a product whose
/// frames do not meet does not compile.
///
/// Class invariant: quaternion() is unit within a few ε. Every named constructor validates
/// its input (throwing quatframe::Error) and then normalises exactly.
template <typename To, typename From, typename T = double>
class FrameRotation {
 public:
  using Scalar = T;
  using to_frame = To;
  using from_frame = From;

  /// The identity: To and From coincide.
  FrameRotation() = default;
  /// Refused: a rotation of other frames or scalar type (the message says which).
  template <typename OtherTo, typename OtherFrom, typename U,
            typename = std::enable_if_t<!std::is_same_v<FrameRotation<OtherTo, OtherFrom, U>, FrameRotation>>>
  FrameRotation(const FrameRotation<OtherTo, OtherFrom, U>&) {  // NOLINT(google-explicit-constructor): refuses
    detail::refuse_other_frames<To, From, T, OtherTo, OtherFrom, U>();
  }
  [[nodiscard]] static FrameRotation identity() noexcept(detail::nothrow_scalar<T>) { return FrameRotation(); }

  /// From ^From_To q (scalar first). Throws per check_unit_quaternion (NaN/Inf, zero, norm
  /// off 1 by more than tol), then normalises.
  [[nodiscard]] static FrameRotation from_quaternion(const Quaternion<T>& q_From_To,
                                                     const T& tol = default_tolerance<T>()) {
    check_unit_quaternion(q_From_To, tol);
    return FrameRotation(q_From_To.normalized());
  }
  /// From ^From_To M. Throws per check_rotation_matrix (NaN/Inf, not orthonormal, reflection).
  [[nodiscard]] static FrameRotation from_matrix(const Matrix3<T>& M_From_To, const T& tol = default_tolerance<T>()) {
    return FrameRotation(quaternion_from_matrix(M_From_To, tol));
  }
  /// To is From turned by `angle` (radians) about the unit `axis_in_From`: the seed's ①.
  /// Throws per check_unit_axis, or for a NaN/Inf angle.
  [[nodiscard]] static FrameRotation from_axis_angle(const Vector3<T>& axis_in_From, const T& angle,
                                                     const T& tol = default_tolerance<T>()) {
    return FrameRotation(quaternion_from_axis_angle(axis_in_From, angle, tol));
  }
  /// To is From turned by ‖r‖ radians about r/‖r‖, r given in From. Throws for NaN/Inf.
  [[nodiscard]] static FrameRotation from_rotation_vector(const Vector3<T>& r_in_From) {
    return FrameRotation(quaternion_from_rotation_vector(r_in_From));
  }
  /// To is From turned by the Euler angles (radians) of `sequence`, intrinsic or extrinsic;
  /// see quaternion_from_euler. Throws for NaN/Inf.
  [[nodiscard]] static FrameRotation from_euler(const Vector3<T>& angles, EulerSequence sequence, EulerFrame frame) {
    return FrameRotation(quaternion_from_euler(angles, sequence, frame));
  }

  /// To is From turned about n by θ, from modified Rodrigues parameters tan(θ/4)·n (n in From).
  [[nodiscard]] static FrameRotation from_mrp(const Vector3<T>& p_in_From) {
    return FrameRotation(quaternion_from_mrp(p_in_From));
  }
  /// To is From turned about n by θ, from the Gibbs vector tan(θ/2)·n (n in From).
  [[nodiscard]] static FrameRotation from_gibbs(const Vector3<T>& g_in_From) {
    return FrameRotation(quaternion_from_gibbs(g_in_From));
  }
  /// A uniformly random rotation from the caller's generator (Shoemake); see random_rotation.
  template <typename Generator>
  [[nodiscard]] static FrameRotation random(Generator& generator) {
    return FrameRotation(random_rotation<T>(generator).normalized());
  }

  // The non-throwing forms: the same validation and the same rotation, or the ErrorCode that the
  // throwing form would have thrown. For real-time loops and -fno-exceptions builds.

  [[nodiscard]] static Result<FrameRotation> try_from_quaternion(
      const Quaternion<T>& q_From_To, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
    if (const auto problem = unit_quaternion_problem(q_From_To, tol)) return *problem;
    using std::sqrt;
    const T n = sqrt(q_From_To.squared_norm());
    return FrameRotation(Quaternion<T>(q_From_To.w() / n, q_From_To.x() / n, q_From_To.y() / n, q_From_To.z() / n));
  }
  [[nodiscard]] static Result<FrameRotation> try_from_matrix(
      const Matrix3<T>& M_From_To, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
    if (const auto problem = rotation_matrix_problem(M_From_To, tol)) return *problem;
    return FrameRotation(detail::quaternion_from_valid_matrix(M_From_To));
  }
  [[nodiscard]] static Result<FrameRotation> try_from_axis_angle(
      const Vector3<T>& axis_in_From, const T& angle,
      const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
    if (const auto problem = unit_axis_problem(axis_in_From, tol)) return *problem;
    if (!detail::is_finite(angle)) return ErrorCode::non_finite;
    return FrameRotation(quaternion_from_axis_angle(axis_in_From, angle, tol));  // valid: does not throw
  }
  [[nodiscard]] static Result<FrameRotation> try_from_rotation_vector(const Vector3<T>& r_in_From) noexcept(
      std::is_floating_point_v<T>) {
    if (!detail::all_finite(r_in_From) || !detail::is_finite(T(detail::fast_norm(r_in_From)))) {
      return ErrorCode::non_finite;
    }
    return FrameRotation(quaternion_from_rotation_vector(r_in_From));
  }
  [[nodiscard]] static Result<FrameRotation> try_from_euler(const Vector3<T>& angles, EulerSequence sequence,
                                                            EulerFrame frame) noexcept(std::is_floating_point_v<T>) {
    if (!detail::all_finite(angles)) return ErrorCode::non_finite;
    return FrameRotation(detail::quaternion_from_euler_unchecked(angles.data(), sequence, frame));
  }
  [[nodiscard]] static Result<FrameRotation> try_from_mrp(const Vector3<T>& p_in_From) noexcept(
      std::is_floating_point_v<T>) {
    if (!detail::all_finite(p_in_From)) return ErrorCode::non_finite;
    return FrameRotation(quaternion_from_mrp(p_in_From));
  }
  [[nodiscard]] static Result<FrameRotation> try_from_gibbs(const Vector3<T>& g_in_From) noexcept(
      std::is_floating_point_v<T>) {
    if (!detail::all_finite(g_in_From)) return ErrorCode::non_finite;
    return FrameRotation(quaternion_from_gibbs(g_in_From));
  }
  /// The Gibbs vector, or ErrorCode::singular for a half turn (where to_gibbs throws).
  [[nodiscard]] Result<Vector3<T>> try_to_gibbs() const noexcept(std::is_floating_point_v<T>) {
    const Quaternion<T> q = canonical(q_);
    const Vector3<T> g = (T(-1) / q.w()) * q.vec();
    if (q.w() == T(0) || !detail::all_finite(g)) return ErrorCode::singular;
    return g;
  }

  /// ^From_To q, unit, with the sign it was built with (see canonical()).
  [[nodiscard]] const Quaternion<T>& quaternion() const noexcept(detail::nothrow_scalar<T>) { return q_; }
  /// ^From_To M: ^To v = M · ^From v; its columns are From's axes written in To.
  [[nodiscard]] Matrix3<T> matrix() const noexcept(detail::nothrow_scalar<T>) { return matrix_from_quaternion(q_); }
  /// Euler angles that turn From into To; see euler_from_quaternion for ranges and gimbal lock.
  [[nodiscard]] EulerAngles<T> to_euler(EulerSequence sequence, EulerFrame frame) const {
    return euler_from_quaternion(q_, sequence, frame);
  }
  /// The axis (in From) and angle in [0, π] that turn From into To.
  [[nodiscard]] AxisAngle<T> to_axis_angle() const noexcept(detail::nothrow_scalar<T>) {
    return axis_angle_from_quaternion(q_);
  }
  /// The rotation vector (in From), norm in [0, π], that turns From into To.
  [[nodiscard]] Vector3<T> to_rotation_vector() const noexcept(detail::nothrow_scalar<T>) {
    return rotation_vector_from_quaternion(q_);
  }

  /// Modified Rodrigues parameters tan(θ/4)·n, ‖·‖ ≤ 1.
  [[nodiscard]] Vector3<T> to_mrp() const noexcept(detail::nothrow_scalar<T>) { return mrp_from_quaternion(q_); }
  /// Gibbs vector tan(θ/2)·n; throws Error(singular) for a half turn.
  [[nodiscard]] Vector3<T> to_gibbs() const { return gibbs_from_quaternion(q_); }

  /// ^To_From q = (^From_To q)*.
  [[nodiscard]] FrameRotation<From, To, T> inverse() const noexcept(detail::nothrow_scalar<T>) {
    return FrameRotation<From, To, T>::from_unit_quaternion_unchecked(q_.conjugate());
  }

  /// ^Mid_To q = ^From_To q ⊗ ^Mid_From q: compose, right to left. Frames must chain. The
  /// product is renormalised (renormalized: one Newton step, 12 multiplications), which keeps
  /// the class invariant through any number of compositions (a million in float: unit to a few
  /// ε; without it 1000 products of a 0.1 rad float rotation drift 9e-6 off).
  template <typename RhsTo, typename RhsFrom>
  [[nodiscard]] FrameRotation<To, RhsFrom, T> operator*(const FrameRotation<RhsTo, RhsFrom, T>& rhs) const
      noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<From, RhsTo>,
                  "quatframe: frames do not chain: in FrameRotation<C, B> * FrameRotation<B, A> the left "
                  "side's From frame must be the right side's To frame");
    return FrameRotation<To, RhsFrom, T>::from_unit_quaternion_unchecked(renormalized(q_ * rhs.quaternion()));
  }

  /// ^To v from ^From v: carries a vector's coordinates from From to To.
  template <typename Derived>
  [[nodiscard]] Vector3<T> operator*(const Eigen::MatrixBase<Derived>& v_in_From) const
      noexcept(detail::nothrow_scalar<T>) {
    static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == 1,
                  "quatframe: a FrameRotation carries 3-vectors: this vector is not 3 x 1 (take .head<3>() of a "
                  "homogeneous one, or use a FrameTransform)");
    static_assert(std::is_same_v<typename Derived::Scalar, T>,
                  "quatframe: the vector's scalar type is not the rotation's: use rotation.cast<U>() or "
                  "v.cast<T>(), quatframe does not narrow or widen silently");
    if constexpr (Derived::RowsAtCompileTime == 3 && std::is_same_v<typename Derived::Scalar, T>) {
      return transform(q_, v_in_From);
    } else {
      return Vector3<T>::Zero();  // not reached: refused above (and no second error after the first)
    }
  }

  /// The same rotation in another scalar type.
  template <typename U>
  [[nodiscard]] FrameRotation<To, From, U> cast() const {
    return FrameRotation<To, From, U>::from_unit_quaternion_unchecked(q_.template cast<U>());
  }

  // ---- The calculus, typed (so3.hpp's one tangent convention; docs/calculus.md) ----
  // A tangent of FrameRotation<To, From> is a Tangent<To> or a Tangent<From> (Direction): the
  // turn of the To frame, written in To coordinates (so3's left form; for ^G_B q of a body, the
  // body-frame angular velocity) or in From coordinates (the right form). The tangent's frame
  // chooses the form, so the two cannot be confused; a tangent of a third frame does not compile.
  // Jacobians are Jacobian<Out, In> between the frames the tangents are written in. No input is
  // checked (inner-loop functions); results are renormalised, so the class invariant holds.

  /// To is From turned by φ: the rotation vector, written in To or From (its coordinates are the
  /// same in both: it is the axis). Exp of so3; as from_rotation_vector without its finiteness check.
  template <typename F>
  [[nodiscard]] static FrameRotation exp(const Tangent<F, T>& phi) noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<F, To> || std::is_same_v<F, From>,
                  "quatframe: the rotation vector of FrameRotation<To, From> is written in To or From, not in a "
                  "third frame");
    return FrameRotation(so3::exp(phi.coords()));
  }
  /// The rotation vector that turns From into To, written in F (To or From; the same numbers),
  /// norm in [0, π]: Log of so3, to_rotation_vector typed.
  template <typename F>
  [[nodiscard]] Tangent<F, T> log() const noexcept(detail::nothrow_scalar<T>) {
    static_assert(std::is_same_v<F, To> || std::is_same_v<F, From>,
                  "quatframe: the rotation vector of FrameRotation<To, From> is written in To or From, not in a "
                  "third frame");
    return Tangent<F, T>(so3::log(q_));
  }
  /// log<F>() and d log / d self, with self perturbed in F's form.
  template <typename F>
  [[nodiscard]] Tangent<F, T> log(Jacobian<F, F, T>& J_out_self) const noexcept(detail::nothrow_scalar<T>) {
    Vector3<T> phi = so3::log(q_, detail::tangent_form<To, From, F>(), J_out_self.matrix());
    return Tangent<F, T>(phi);
  }
  /// self ⊕ φ: the To frame turned further by φ, φ written in To (left form, Exp(φ) ⊗ self) or in
  /// From (right form, self ⊗ Exp(φ)).
  template <typename F>
  [[nodiscard]] FrameRotation plus(const Tangent<F, T>& phi) const noexcept(detail::nothrow_scalar<T>) {
    return FrameRotation(renormalized(so3::plus(q_, phi.coords(), detail::tangent_form<To, From, F>())));
  }
  /// self ⊕ φ with d out / d self and d out / d φ (both in F's form).
  template <typename F>
  [[nodiscard]] FrameRotation plus(const Tangent<F, T>& phi, Jacobian<F, F, T>& J_out_self,
                                   Jacobian<F, F, T>& J_out_phi) const noexcept(detail::nothrow_scalar<T>) {
    return FrameRotation(renormalized(
        so3::plus(q_, phi.coords(), detail::tangent_form<To, From, F>(), J_out_self.matrix(), J_out_phi.matrix())));
  }
  /// self ⊖ x, written in F: the turn of the To frame from x to self (x.plus(self.minus<F>(x)) is
  /// self). F = To: Log(self ⊗ x⁻¹); F = From: Log(x⁻¹ ⊗ self).
  template <typename F>
  [[nodiscard]] Tangent<F, T> minus(const FrameRotation& x) const noexcept(detail::nothrow_scalar<T>) {
    return Tangent<F, T>(so3::minus(q_, x.q_, detail::tangent_form<To, From, F>()));
  }
  /// self ⊖ x with d out / d self and d out / d x (in F's form).
  template <typename F>
  [[nodiscard]] Tangent<F, T> minus(const FrameRotation& x, Jacobian<F, F, T>& J_out_self,
                                    Jacobian<F, F, T>& J_out_x) const noexcept(detail::nothrow_scalar<T>) {
    return Tangent<F, T>(
        so3::minus(q_, x.q_, detail::tangent_form<To, From, F>(), J_out_self.matrix(), J_out_x.matrix()));
  }
  /// ^To v = self · ^From v, with d out / d self (self perturbed in F's form) and d out / d v.
  template <typename F, typename K>
  [[nodiscard]] FrameVector<To, K, T> act(const FrameVector<From, K, T>& v, Jacobian<To, F, T>& J_out_self,
                                          Jacobian<To, From, T>& J_out_v) const noexcept(detail::nothrow_scalar<T>) {
    return FrameVector<To, K, T>(
        so3::act(q_, v.coords(), detail::tangent_form<To, From, F>(), J_out_self.matrix(), J_out_v.matrix()));
  }
  /// The inverse, with d out / d self: self perturbed in F's form gives the inverse perturbed in
  /// the same form, its tangent in G (right form: From → the inverse's From, which is To; left:
  /// To → From).
  template <typename G, typename F>
  [[nodiscard]] FrameRotation<From, To, T> inverse(Jacobian<G, F, T>& J_out_self) const
      noexcept(detail::nothrow_scalar<T>) {
    constexpr so3::Perturbation form = detail::tangent_form<To, From, F>();
    static_assert(std::is_same_v<G, std::conditional_t<std::is_same_v<F, To>, From, To>>,
                  "quatframe: the inverse's tangent is written in the other frame: Jacobian<To, From> for the "
                  "right form, Jacobian<From, To> for the left");
    return FrameRotation<From, To, T>::from_unit_quaternion_unchecked(so3::inverse(q_, form, J_out_self.matrix()));
  }

  /// For code that already holds a unit ^From_To q (a hot path): no check at all. A non-unit
  /// q breaks the class invariant and every result after it.
  [[nodiscard]] static FrameRotation from_unit_quaternion_unchecked(const Quaternion<T>& q_From_To) noexcept(
      detail::nothrow_scalar<T>) {
    return FrameRotation(q_From_To);
  }

 private:
  explicit FrameRotation(const Quaternion<T>& q) noexcept(detail::nothrow_scalar<T>) : q_(q) {}
  Quaternion<T> q_;
};

/// The geodesic angle in [0, π] between two rotations of the same frames.
template <typename To, typename From, typename T>
[[nodiscard]] T angular_distance(const FrameRotation<To, From, T>& a,
                                 const FrameRotation<To, From, T>& b) noexcept(detail::nothrow_scalar<T>) {
  return angular_distance(a.quaternion(), b.quaternion());
}

/// True when a and b are the same rotation within `angle_tolerance` radians (geodesic angle).
template <typename To, typename From, typename T>
[[nodiscard]] bool is_approx(const FrameRotation<To, From, T>& a, const FrameRotation<To, From, T>& b,
                             const T& angle_tolerance) noexcept(detail::nothrow_scalar<T>) {
  return angular_distance(a, b) <= angle_tolerance;
}

/// a ⊗ b (FrameRotation<C, B> · FrameRotation<B, A>) with d out / d a and d out / d b. The
/// Jacobians' frames choose the form: right (tangents in the From frames) Jacobian<A, B> and
/// Jacobian<A, A>; left (tangents in the To frames) Jacobian<C, C> and Jacobian<C, B>.
template <typename C, typename B, typename A, typename T, typename FOa, typename FA, typename FOb, typename FB>
[[nodiscard]] FrameRotation<C, A, T> compose(const FrameRotation<C, B, T>& a, const FrameRotation<B, A, T>& b,
                                             Jacobian<FOa, FA, T>& J_out_a,
                                             Jacobian<FOb, FB, T>& J_out_b) noexcept(detail::nothrow_scalar<T>) {
  constexpr bool right =
      std::is_same_v<FOa, A> && std::is_same_v<FOb, A> && std::is_same_v<FA, B> && std::is_same_v<FB, A>;
  constexpr bool left =
      std::is_same_v<FOa, C> && std::is_same_v<FOb, C> && std::is_same_v<FA, C> && std::is_same_v<FB, B>;
  static_assert(right || left,
                "quatframe: compose's Jacobians name the tangent frames of one form: Jacobian<A, B> and "
                "Jacobian<A, A> (right: From frames) or Jacobian<C, C> and Jacobian<C, B> (left: To frames)");
  static_assert(!(right && left),
                "quatframe: the frames coincide, so the Jacobians do not say the form: use so3::compose on the "
                "quaternions with an explicit so3::Perturbation");
  const so3::Perturbation form = right ? so3::Perturbation::right : so3::Perturbation::left;
  return FrameRotation<C, A, T>::from_unit_quaternion_unchecked(
      renormalized(so3::compose(a.quaternion(), b.quaternion(), form, J_out_a.matrix(), J_out_b.matrix())));
}

}  // namespace quatframe
