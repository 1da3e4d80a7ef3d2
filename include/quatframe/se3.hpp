// quatframe representations: calculus on the rigid-motion group SE(3) — hat/vee of twists,
// Exp/Log, the adjoint, the left and right Jacobians and their inverses, ⊕/⊖ in both perturbation
// forms, the Jacobians of compose, inverse and act-on-a-point, and screw linear interpolation.
//
// The convention extends so3.hpp's (docs/calculus.md, "SE(3)"):
//  * The group is RigidTransform: x = (^From_To q, t) with p_To = M(q)·p_From + t, i.e. the
//    homogeneous matrix H(x) = [M t; 0 1]; products compose as these matrices do.
//  * A twist ξ = (ρ, φ) ∈ R⁶, translation part first (as Sophus and manif store it), means the
//    frame *moved* by ξ, as so3's φ means the frame turned by φ: Exp(ξ) is the transform from the
//    old frame's coordinates to those of the frame carried along the screw motion whose body
//    velocity is ξ (ρ the velocity of its origin, φ its rotation vector), for unit time. On the
//    matrix, Exp(ξ) = exp(−ξ^) with ξ^ = [[φ]× ρ; 0 0]: the literature's (Sophus, manif, Barfoot)
//    Exp(−ξ). Its rotation is so3::exp(φ); its translation −left_jacobian(φ)·ρ.
//  * The perturbation forms are so3's. For x = T_To←From:
//    Perturbation::left:  x ⊕ ξ = Exp(ξ)·x, y ⊖ x = Log(y·x⁻¹): the To frame moved by ξ written in
//      To (for a body pose T_Body←World: the body-frame twist, a strapdown IMU's frame).
//    Perturbation::right: x ⊕ ξ = x·Exp(ξ), y ⊖ x = Log(x⁻¹·y): the To frame moved by ξ written
//      in From.
//    The adjoint converts: x·Exp(ξ) = Exp(Ad(x)·ξ)·x, Ad(x) = [[M, [t]×M]; [0, M]].
//  * J_out_in is 6×6 (3×6 for a point), f(x ⊕ δ) ⊖ f(x) ≈ J·δ. As in so3.hpp the closed forms of
//    the literature's Jacobians appear with their names exchanged: right_jacobian(ξ) here is
//    Barfoot's J(ξ) (the "left" Jacobian of the active convention).
//
// All functions are templates on the scalar (float, double, long double, automatic
// differentiation); small angles take series in θ², so derivatives at the identity are exact.
// Inputs are assumed unit (rotations) and finite and are not checked (inner-loop functions).
#pragma once

#include <Eigen/Core>

#include "detail/scalar.hpp"
#include "rigid_transform.hpp"
#include "so3.hpp"

namespace quatframe::se3 {

using so3::Perturbation;

template <typename T>
using Vector6 = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;
template <typename T>
using Matrix4 = Eigen::Matrix<T, 4, 4>;

/// The twist's translation part ρ (its first three coordinates).
template <typename T>
[[nodiscard]] Vector3<T> rho(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return xi.template head<3>();
}
/// The twist's rotation part φ (its last three coordinates).
template <typename T>
[[nodiscard]] Vector3<T> phi(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return xi.template tail<3>();
}
/// (ρ, φ) as one 6-vector.
template <typename T>
[[nodiscard]] Vector6<T> twist(const Vector3<T>& rho,
                               const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Vector6<T> xi;
  xi << rho, phi;
  return xi;
}

/// ξ^ = [[φ]× ρ; 0 0 0 0] (4×4). Exp(ξ) is the matrix exponential of −ξ^.
template <typename T>
[[nodiscard]] Matrix4<T> hat(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Matrix4<T> m = Matrix4<T>::Zero();
  m.template topLeftCorner<3, 3>() = so3::hat(phi(xi));
  m.template topRightCorner<3, 1>() = rho(xi);
  return m;
}
/// The twist of a 4×4 matrix of the form hat(ξ) (of any other, that of its skew rotation block
/// and its translation column).
template <typename T>
[[nodiscard]] Vector6<T> vee(const Matrix4<T>& m) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return twist<T>(m.template topRightCorner<3, 1>(), so3::vee<T>(m.template topLeftCorner<3, 3>()));
}

namespace detail {

// Taylor coefficients in x = θ² (exact rationals rounded to long double, generated with Python's
// fractions as so3.hpp's).
// (θ² + 2cos θ − 2)/(2θ⁴) = Σ (−1)^j x^j / (2j+4)!
constexpr long double q_coefficient_2_c[] = {
    4.166666666666666666667e-2L,   -1.388888888888888888889e-3L,  2.480158730158730158730e-5L,
    -2.755731922398589065256e-7L,  2.087675698786809897921e-9L,   -1.147074559772972471385e-11L,
    4.779477332387385297438e-14L,  -1.561920696858622646222e-16L, 4.110317623312164858478e-19L,
    -8.896791392450573286749e-22L, 1.611737571096118349049e-24L,  -2.479596263224797460075e-27L,
    3.279889237069837910152e-30L,  -3.769987628815905643853e-33L};
// (2θ − 3 sin θ + θ cos θ)/(2θ⁵) = ½ Σ_{k≥2} (−1)^k (2k−2) x^(k−2) / (2k+1)!
constexpr long double q_coefficient_3_c[] = {
    8.333333333333333333333e-3L,   -3.968253968253968253968e-4L,  8.267195767195767195767e-6L,
    -1.002084335417668751002e-7L,  8.029521918410807299696e-10L,  -4.588298239091889885541e-12L,
    1.968020078041864534239e-14L,  -6.576508197299463773565e-17L, 1.761564695705213510776e-19L,
    -3.868170170630684037717e-22L, 7.091645312822920735814e-25L,  -1.102042783655465537811e-27L,
    1.470295175238203201103e-30L,  -1.702575058174925129482e-33L};

/// (θ² + 2cos θ − 2)/(2θ⁴) as a function of x = θ².
template <typename T>
[[nodiscard]] T q_coefficient_2(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(so3::detail::series_limit)) return so3::detail::series(q_coefficient_2_c, x);
  const T t = sqrt(x);
  return (x + T(2) * cos(t) - T(2)) / (T(2) * x * x);
}

/// (2θ − 3 sin θ + θ cos θ)/(2θ⁵) as a function of x = θ².
template <typename T>
[[nodiscard]] T q_coefficient_3(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(so3::detail::series_limit)) return so3::detail::series(q_coefficient_3_c, x);
  const T t = sqrt(x);
  return (T(2) * t - T(3) * sin(t) + t * cos(t)) / (T(2) * x * x * t);
}

/// Barfoot's Q(ρ, φ), the coupling block of the SE(3) Jacobian:
/// ½ρ^ + c1 (φ^ρ^ + ρ^φ^ + φ^ρ^φ^) + c2 (φ^φ^ρ^ + ρ^φ^φ^ − 3φ^ρ^φ^) + c3 (φ^ρ^φ^φ^ + φ^φ^ρ^φ^),
/// c1 = (θ − sin θ)/θ³, c2 = (θ² + 2cos θ − 2)/(2θ⁴), c3 = (2θ − 3 sin θ + θ cos θ)/(2θ⁵).
template <typename T>
[[nodiscard]] Matrix3<T> coupling(const Vector3<T>& rho,
                                  const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const T x = phi.squaredNorm();
  const Matrix3<T> p = so3::hat(phi);
  const Matrix3<T> r = so3::hat(rho);
  const Matrix3<T> pr = p * r;
  const Matrix3<T> rp = r * p;
  const Matrix3<T> prp = pr * p;
  const Matrix3<T> ppr = p * pr;
  const Matrix3<T> rpp = rp * p;
  return r / T(2) + so3::detail::theta_minus_sin_over_cube(x) * (pr + rp + prp) +
         q_coefficient_2(x) * (ppr + rpp - T(3) * prp) + q_coefficient_3(x) * (prp * p + p * prp);
}

/// [[A, B]; [0, A]] (6×6).
template <typename T>
[[nodiscard]] Matrix6<T> upper_block(const Matrix3<T>& a,
                                     const Matrix3<T>& b) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Matrix6<T> m;
  m.template topLeftCorner<3, 3>() = a;
  m.template topRightCorner<3, 3>() = b;
  m.template bottomLeftCorner<3, 3>().setZero();
  m.template bottomRightCorner<3, 3>() = a;
  return m;
}

}  // namespace detail

/// Exp(ξ): the rotation so3::exp(φ) and the translation −left_jacobian(φ)·ρ; as a matrix
/// exp(−ξ^). Exact at and near ξ = 0.
template <typename T>
[[nodiscard]] RigidTransform<T> exp(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> p = phi(xi);
  const Vector3<T> r = rho(xi);
  const T x = p.squaredNorm();
  // −Jl(φ)·ρ = −(ρ − a φ×ρ + b φ×(φ×ρ)), without forming the matrix.
  const Vector3<T> pr = quatframe::detail::cross(p, r);
  const Vector3<T> ppr = quatframe::detail::cross(p, pr);
  const Vector3<T> t = so3::detail::one_minus_cos_over_sq(x) * pr - r - so3::detail::theta_minus_sin_over_cube(x) * ppr;
  return {so3::exp(p), t};
}

/// Log(x): the twist ξ with Exp(ξ) = x and ‖φ‖ ∈ [0, π] (φ = so3::log of the rotation, the same
/// for q and −q); ρ = −left_jacobian(φ)⁻¹·t.
template <typename T>
[[nodiscard]] Vector6<T> log(const RigidTransform<T>& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> p = so3::log(x.rotation);
  const Vector3<T>& t = x.translation;
  // −Jl(φ)⁻¹·t = −(t + ½ φ×t + c φ×(φ×t)), without forming the matrix.
  const Vector3<T> pt = quatframe::detail::cross(p, t);
  const Vector3<T> ppt = quatframe::detail::cross(p, pt);
  const T c = so3::detail::inverse_jacobian_coefficient(T(p.squaredNorm()));
  return twist<T>(Vector3<T>(-t - pt / T(2) - c * ppt), p);
}

/// The adjoint Ad(x) = [[M, [t]×·M]; [0, M]]: Exp(Ad(x)·ξ) = x·Exp(ξ)·x⁻¹. It turns a right-form
/// twist (From-frame coordinates) into the left form (To-frame coordinates).
template <typename T>
[[nodiscard]] Matrix6<T> adjoint(const RigidTransform<T>& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Matrix3<T> m = matrix_from_quaternion(x.rotation);
  return detail::upper_block<T>(m, so3::hat(x.translation) * m);
}

/// The right Jacobian: Exp(ξ + δ) ≈ Exp(ξ)·Exp(Jr(ξ)·δ); [[Jr(φ), Q(ρ, φ)]; [0, Jr(φ)]] with so3's
/// right_jacobian and Barfoot's Q.
template <typename T>
[[nodiscard]] Matrix6<T> right_jacobian(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> r = rho(xi);
  const Vector3<T> p = phi(xi);
  return detail::upper_block<T>(so3::right_jacobian(p), detail::coupling(r, p));
}

/// The left Jacobian: Exp(ξ + δ) ≈ Exp(Jl(ξ)·δ)·Exp(ξ); Jl(ξ) = Jr(−ξ) = Ad(Exp ξ)·Jr(ξ), here
/// [[Jl(φ), Q(−ρ, −φ)]; [0, Jl(φ)]].
template <typename T>
[[nodiscard]] Matrix6<T> left_jacobian(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> r = rho(xi);
  const Vector3<T> p = phi(xi);
  return detail::upper_block<T>(so3::left_jacobian(p), detail::coupling<T>(-r, -p));
}

namespace detail {
/// [[A, Q]; [0, A]]⁻¹ = [[A⁻¹, −A⁻¹·Q·A⁻¹]; [0, A⁻¹]] from A⁻¹.
template <typename T>
[[nodiscard]] Matrix6<T> inverse_upper_block(const Matrix3<T>& a_inverse,
                                             const Matrix3<T>& q) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return upper_block<T>(a_inverse, -(a_inverse * q * a_inverse));
}
}  // namespace detail

/// Jr(ξ)⁻¹, in closed form (finite for ‖φ‖ < 2π).
template <typename T>
[[nodiscard]] Matrix6<T> right_jacobian_inverse(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> r = rho(xi);
  const Vector3<T> p = phi(xi);
  return detail::inverse_upper_block<T>(so3::right_jacobian_inverse(p), detail::coupling(r, p));
}

/// Jl(ξ)⁻¹, in closed form (finite for ‖φ‖ < 2π).
template <typename T>
[[nodiscard]] Matrix6<T> left_jacobian_inverse(const Vector6<T>& xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> r = rho(xi);
  const Vector3<T> p = phi(xi);
  return detail::inverse_upper_block<T>(so3::left_jacobian_inverse(p), detail::coupling<T>(-r, -p));
}

/// x ⊕ ξ: x·Exp(ξ) (right) or Exp(ξ)·x (left).
template <typename T>
[[nodiscard]] RigidTransform<T> plus(const RigidTransform<T>& x, const Vector6<T>& xi,
                                     Perturbation form) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return form == Perturbation::right ? x * se3::exp(xi) : se3::exp(xi) * x;
}

/// y ⊖ x: Log(x⁻¹·y) (right) or Log(y·x⁻¹) (left), so that x ⊕ (y ⊖ x) = y.
template <typename T>
[[nodiscard]] Vector6<T> minus(const RigidTransform<T>& y, const RigidTransform<T>& x,
                               Perturbation form) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return form == Perturbation::right ? se3::log(x.inverse() * y) : se3::log(y * x.inverse());
}

/// Screw linear interpolation (ScLERP): x0 ⊕ s·(x1 ⊖ x0) = x0·Exp(s·Log(x0⁻¹·x1)), the constant-
/// twist motion from x0 (s = 0) to x1 (s = 1) along the screw of the shorter turn (the same path
/// in either perturbation form). s outside [0, 1] extrapolates along the same screw.
template <typename T>
[[nodiscard]] RigidTransform<T> sclerp(const RigidTransform<T>& x0, const RigidTransform<T>& x1,
                                       const T& s) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return x0 * se3::exp(Vector6<T>(s * se3::log(x0.inverse() * x1)));
}

// ---- The same operations with their Jacobians (J_out_in, in the given form). ----

/// Exp(ξ) and J = d Exp(ξ)/dξ: Jr(ξ) in the right form, Jl(ξ) in the left.
template <typename T>
RigidTransform<T> exp(const Vector6<T>& xi, Perturbation form,
                      Matrix6<T>& J_out_xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  J_out_xi = form == Perturbation::right ? right_jacobian(xi) : left_jacobian(xi);
  return se3::exp(xi);
}

/// Log(x) and J = d Log(x)/dx: Jr(ξ)⁻¹ in the right form, Jl(ξ)⁻¹ in the left.
template <typename T>
Vector6<T> log(const RigidTransform<T>& x, Perturbation form,
               Matrix6<T>& J_out_x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Vector6<T> xi = se3::log(x);
  J_out_x = form == Perturbation::right ? right_jacobian_inverse(xi) : left_jacobian_inverse(xi);
  return xi;
}

/// a·b with J_out_a and J_out_b: right form Ad(b)⁻¹ and I; left form I and Ad(a).
template <typename T>
RigidTransform<T> compose(const RigidTransform<T>& a, const RigidTransform<T>& b, Perturbation form,
                          Matrix6<T>& J_out_a, Matrix6<T>& J_out_b) noexcept(quatframe::detail::nothrow_scalar<T>) {
  if (form == Perturbation::right) {
    J_out_a = adjoint(b.inverse());
    J_out_b.setIdentity();
  } else {
    J_out_a.setIdentity();
    J_out_b = adjoint(a);
  }
  return a * b;
}

/// x⁻¹ with J_out_x: −Ad(x) in the right form, −Ad(x)⁻¹ in the left.
template <typename T>
RigidTransform<T> inverse(const RigidTransform<T>& x, Perturbation form,
                          Matrix6<T>& J_out_x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  RigidTransform<T> inv = x.inverse();
  J_out_x = -(form == Perturbation::right ? adjoint(x) : adjoint(inv));
  return inv;
}

/// x·p = M·p + t (a point of From carried to To) with J_out_x (3×6) and J_out_p = M:
/// right form [−M, M·[p]×], left form [−I, [x·p]×] (moving the frame by δ moves the coordinates
/// of a fixed point by −δ).
template <typename T>
Vector3<T> act(const RigidTransform<T>& x, const Vector3<T>& p, Perturbation form, Eigen::Matrix<T, 3, 6>& J_out_x,
               Matrix3<T>& J_out_p) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Matrix3<T> m = matrix_from_quaternion(x.rotation);
  Vector3<T> out = m * p + x.translation;
  if (form == Perturbation::right) {
    J_out_x.template leftCols<3>() = -m;
    J_out_x.template rightCols<3>() = m * so3::hat(p);
  } else {
    J_out_x.template leftCols<3>() = -Matrix3<T>::Identity();
    J_out_x.template rightCols<3>() = so3::hat(out);
  }
  J_out_p = m;
  return out;
}

/// x ⊕ ξ with J_out_x and J_out_xi: right form Ad(Exp ξ)⁻¹ and Jr(ξ); left form Ad(Exp ξ) and Jl(ξ).
template <typename T>
RigidTransform<T> plus(const RigidTransform<T>& x, const Vector6<T>& xi, Perturbation form, Matrix6<T>& J_out_x,
                       Matrix6<T>& J_out_xi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const RigidTransform<T> e = se3::exp(xi);
  if (form == Perturbation::right) {
    J_out_x = adjoint(e.inverse());
    J_out_xi = right_jacobian(xi);
    return x * e;
  }
  J_out_x = adjoint(e);
  J_out_xi = left_jacobian(xi);
  return e * x;
}

/// y ⊖ x with J_out_y and J_out_x: right form Jr(d)⁻¹ and −Jl(d)⁻¹; left form Jl(d)⁻¹ and −Jr(d)⁻¹,
/// d the result.
template <typename T>
Vector6<T> minus(const RigidTransform<T>& y, const RigidTransform<T>& x, Perturbation form, Matrix6<T>& J_out_y,
                 Matrix6<T>& J_out_x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Vector6<T> d = se3::minus(y, x, form);
  if (form == Perturbation::right) {
    J_out_y = right_jacobian_inverse(d);
    J_out_x = -left_jacobian_inverse(d);
  } else {
    J_out_y = left_jacobian_inverse(d);
    J_out_x = -right_jacobian_inverse(d);
  }
  return d;
}

}  // namespace quatframe::se3
