// quatframe representations: calculus on the rotation group SO(3) for estimation and
// optimisation — hat/vee, Exp/Log, the left and right Jacobians, ⊕/⊖ in both perturbation forms,
// and the Jacobians of compose, inverse and transform-a-vector (manif's J_out_in style).
//
// The convention, once (docs/calculus.md has it in one table, used by the whole library):
//  * The group is the unit quaternions under the seed's Hamilton product: frame rotations
//    ^A_B q, each carrying A coordinates to B (matrix M = matrix_from_quaternion(q)). Products
//    compose as matrices do: M(a ⊗ b) = M(a)·M(b).
//  * A tangent vector φ ∈ R³ is a rotation vector in the seed's frame sense, the same as
//    everywhere else in quatframe (axis_angle.hpp, to_rotation_vector, angular velocities):
//    Exp(φ) = quaternion_from_rotation_vector(φ) = (cos θ/2, −sin(θ/2)·φ/θ), θ = ‖φ‖, "the frame
//    turned by θ about φ/θ"; its matrix is exp(−[φ]×). Log is its inverse, with ‖Log q‖ ∈ [0, π]:
//    Log(q) = rotation_vector_from_quaternion(q).
//  * Both perturbation forms turn the To frame by φ; they differ in the frame whose coordinates
//    φ is written in. For x = ^A_B q:
//    Perturbation::left:  x ⊕ φ = Exp(φ) ⊗ x, y ⊖ x = Log(y ⊗ x⁻¹): B turned by φ given in B
//      (the To frame) — for ^G_B q of a body B, the body-frame angular velocity a gyroscope reads.
//    Perturbation::right: x ⊕ φ = x ⊗ Exp(φ), y ⊖ x = Log(x⁻¹ ⊗ y): B turned by φ given in A
//      (the From frame) — for ^G_B q, the angular velocity in the global frame.
//    The two are related by the adjoint: x ⊗ Exp(φ) = Exp(M(x)·φ) ⊗ x.
//  * A Jacobian J_out_in is the 3×3 matrix with f(x ⊕ δ) ⊖ f(x) ≈ J·δ, using the chosen form's ⊕
//    and ⊖ on every group-valued input and output, and plain + and − on vectors. Because Exp(φ)
//    is the matrix exponential of −[φ]×, the closed forms of Jr and Jl are those of the
//    literature (Solà, Barfoot) with their names exchanged: right_jacobian(φ) here is the
//    literature's Jl(φ) = Jr(−φ).
//
// All functions are templates on the scalar and work with float, double, long double and
// automatic-differentiation scalars (Eigen's AutoDiffScalar, ceres' Jet): small angles take
// series in θ², never √0, so derivatives at the identity are exact. Quaternion inputs are
// assumed unit and are not checked (these are inner-loop functions).
#pragma once

#include <cmath>
#include <limits>

#include "detail/scalar.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"

namespace quatframe::so3 {

/// Which side a tangent perturbation acts on; see the file comment. Always passed explicitly.
enum class Perturbation { right, left };

/// [v]×, the skew-symmetric matrix with [v]×·u = v × u.
template <typename T>
[[nodiscard]] Matrix3<T> hat(const Vector3<T>& v) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Matrix3<T> m;
  // clang-format off
  m << T(0),  -v.z(), v.y(),
       v.z(),  T(0), -v.x(),
      -v.y(),  v.x(), T(0);
  // clang-format on
  return m;
}

/// The vector v of a skew-symmetric matrix [v]×; of any other matrix, that of its
/// skew-symmetric part (m − mᵀ)/2.
template <typename T>
[[nodiscard]] Vector3<T> vee(const Matrix3<T>& m) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return Vector3<T>((m(2, 1) - m(1, 2)) / T(2), (m(0, 2) - m(2, 0)) / T(2), (m(1, 0) - m(0, 1)) / T(2));
}

namespace detail {

/// Σ c[k]·x^k by Horner's rule.
template <typename T, std::size_t N>
[[nodiscard]] T series(const long double (&c)[N], const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  T sum = quatframe::detail::constant<T>(c[N - 1]);
  for (std::size_t k = N - 1; k-- > 0;) {
    sum = sum * x + quatframe::detail::constant<T>(c[k]);
  }
  return sum;
}

/// Below θ² < 9 (θ < 3) the Jacobian coefficients come from their Taylor series in θ² (14 terms:
/// the first omitted one is below 1e-20 of the sum there), above it from the closed forms, whose
/// cancellation costs at most a few ulps for θ ≥ 3.
constexpr long double series_limit = 9.0L;

// Taylor coefficients in x = θ² (exact rationals rounded to long double; generated with Python's
// fractions, see docs/calculus.md).
// (1 − cos θ)/θ² = Σ (−1)^k x^k / (2k+2)!
constexpr long double one_minus_cos_c[] = {
    5.000000000000000000000e-1L,   -4.166666666666666666667e-2L,  1.388888888888888888889e-3L,
    -2.480158730158730158730e-5L,  2.755731922398589065256e-7L,   -2.087675698786809897921e-9L,
    1.147074559772972471385e-11L,  -4.779477332387385297438e-14L, 1.561920696858622646222e-16L,
    -4.110317623312164858478e-19L, 8.896791392450573286749e-22L,  -1.611737571096118349049e-24L,
    2.479596263224797460075e-27L,  -3.279889237069837910152e-30L};
// (θ − sin θ)/θ³ = Σ (−1)^k x^k / (2k+3)!
constexpr long double theta_minus_sin_c[] = {
    1.666666666666666666667e-1L,   -8.333333333333333333333e-3L,  1.984126984126984126984e-4L,
    -2.755731922398589065256e-6L,  2.505210838544171877505e-8L,   -1.605904383682161459939e-10L,
    7.647163731819816475901e-13L,  -2.811457254345520763199e-15L, 8.220635246624329716956e-18L,
    -1.957294106339126123085e-20L, 3.868170170630684037717e-23L,  -6.446950284384473396195e-26L,
    9.183689863795546148426e-29L,  -1.130996288644771693156e-31L};
// With y = u² = (θ/2)²: (sin u − u cos u)/u³ = Σ_{k≥1} (−1)^(k+1) 2k y^(k−1) / (2k+1)!
constexpr long double sin_minus_u_cos_c[] = {
    3.333333333333333333333e-1L,   -3.333333333333333333333e-2L,  1.190476190476190476190e-3L,
    -2.204585537918871252205e-5L,  2.505210838544171877505e-7L,   -1.927085260418593751927e-9L,
    1.070602922454774306626e-11L,  -4.498331606952833221118e-14L, 1.479714344392379349052e-16L,
    -3.914588212678252246170e-19L, 8.509974375387504882977e-22L,  -1.547268068252273615087e-24L,
    2.387759364586841998591e-27L,  -3.166789608205360740836e-30L};
// sin u / u = Σ (−1)^k y^k / (2k+1)!
constexpr long double sinc_c[] = {
    1.000000000000000000000e+0L,   -1.666666666666666666667e-1L,  8.333333333333333333333e-3L,
    -1.984126984126984126984e-4L,  2.755731922398589065256e-6L,   -2.505210838544171877505e-8L,
    1.605904383682161459939e-10L,  -7.647163731819816475901e-13L, 2.811457254345520763199e-15L,
    -8.220635246624329716956e-18L, 1.957294106339126123085e-20L,  -3.868170170630684037717e-23L,
    6.446950284384473396195e-26L,  -9.183689863795546148426e-29L};
// (2(1 − cos θ) − θ sin θ)/θ⁴ = −2 d/dx of (1 − cos θ)/θ²
constexpr long double rate_d1_c[] = {
    8.333333333333333333333e-2L,   -5.555555555555555555556e-3L,  1.488095238095238095238e-4L,
    -2.204585537918871252205e-6L,  2.087675698786809897921e-8L,   -1.376489471727566965662e-10L,
    6.691268265342339416413e-13L,  -2.499073114973796233955e-15L, 7.398571721961896745260e-18L,
    -1.779358278490114657350e-20L, 3.545822656411460367907e-23L,  -5.951031031739513904180e-26L,
    8.527712016381578566395e-29L,  -1.055596536068453580279e-31L};
// (3 sin θ − θ cos θ − 2θ)/θ⁵ = 2 d/dx of (θ − sin θ)/θ³
constexpr long double rate_d2_c[] = {
    -1.666666666666666666667e-2L,  7.936507936507936507937e-4L,   -1.653439153439153439153e-5L,
    2.004168670835337502004e-7L,   -1.605904383682161459939e-9L,  9.176596478183779771081e-12L,
    -3.936040156083729068479e-14L, 1.315301639459892754713e-16L,  -3.523129391410427021553e-19L,
    7.736340341261368075434e-22L,  -1.418329062564584147163e-24L, 2.204085567310931075622e-27L,
    -2.940590350476406402205e-30L, 3.405150116349850258964e-33L};

/// (1 − cos θ)/θ² as a function of x = θ².
template <typename T>
[[nodiscard]] T one_minus_cos_over_sq(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(series_limit)) return series(one_minus_cos_c, x);
  const T t = sqrt(x);
  return (T(1) - cos(t)) / x;
}

/// (θ − sin θ)/θ³ as a function of x = θ².
template <typename T>
[[nodiscard]] T theta_minus_sin_over_cube(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::sin;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(series_limit)) return series(theta_minus_sin_c, x);
  const T t = sqrt(x);
  return (t - sin(t)) / (x * t);
}

/// 1/θ² − (1 + cos θ)/(2θ sin θ), the [φ]×² coefficient of the inverse Jacobians, as a function of
/// x = θ² (singular at θ = 2π, never reached by Log). With u = θ/2 it is
/// (sin u − u cos u)/(4u³) ÷ (sin u / u), whose numerator series Σ (−1)^(k+1) 2k u^(2k−2)/(2k+1)!
/// has no cancellation.
template <typename T>
[[nodiscard]] T inverse_jacobian_coefficient(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(series_limit)) {
    const T y = x / T(4);  // u²
    return series(sin_minus_u_cos_c, y) / (T(4) * series(sinc_c, y));
  }
  const T t = sqrt(x);
  const T u = t / T(2);
  return T(1) / x - cos(u) / (T(2) * t * sin(u));
}

/// (2(1 − cos θ) − θ sin θ)/θ⁴ = −(d/dθ of (1 − cos θ)/θ²)/θ, as a function of x = θ².
template <typename T>
[[nodiscard]] T rate_coefficient_1(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(series_limit)) return series(rate_d1_c, x);
  const T t = sqrt(x);
  return (T(2) * (T(1) - cos(t)) - t * sin(t)) / (x * x);
}

/// (3 sin θ − θ cos θ − 2θ)/θ⁵ = (d/dθ of (θ − sin θ)/θ³)/θ, as a function of x = θ².
template <typename T>
[[nodiscard]] T rate_coefficient_2(const T& x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < quatframe::detail::constant<T>(series_limit)) return series(rate_d2_c, x);
  const T t = sqrt(x);
  return (T(3) * sin(t) - t * cos(t) - T(2) * t) / (x * x * t);
}

/// Series thresholds for Exp and Log: below them a few Taylor terms are exact to ε of the type.
template <typename T>
[[nodiscard]] long double exp_series_limit() {
  // cos u and sin u / u to u⁶: first omitted term u⁸/8! — below ε when θ² = 4u² < 4·(8!·ε)^(1/4).
  return 4.0L * std::sqrt(std::sqrt(40320.0L * quatframe::detail::base_epsilon<T>()));
}
template <typename T>
[[nodiscard]] long double log_series_limit() {
  // atan t / t to t⁸: first omitted term t¹⁰/11 — below ε when t² < (11·ε)^(1/5).
  return std::pow(11.0L * quatframe::detail::base_epsilon<T>(), 0.2L);
}

/// atan t / t from t² below log_series_limit: 1 − t²/3 + t⁴/5 − t⁶/7 + t⁸/9.
template <typename T>
[[nodiscard]] T atan_over_t(const T& t2) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return T(1) - t2 * (T(1) / T(3) - t2 * (T(1) / T(5) - t2 * (T(1) / T(7) - t2 / T(9))));
}

}  // namespace detail

/// Exp(φ): the unit quaternion (cos θ/2, −sin(θ/2)·φ/θ), θ = ‖φ‖, of the frame turned by φ —
/// quaternion_from_rotation_vector(φ) without its input check; its matrix is exp(−[φ]×). Exact
/// at and near φ = 0 (and differentiable there for automatic-differentiation scalars).
template <typename T>
[[nodiscard]] Quaternion<T> exp(const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T x = phi.squaredNorm();
  if (x < quatframe::detail::constant<T>(detail::exp_series_limit<T>())) {
    const T y = x / T(4);  // (θ/2)²
    const T c = T(1) - y / T(2) * (T(1) - y / T(12) * (T(1) - y / T(30)));
    const T s_over_t = (T(1) - y / T(6) * (T(1) - y / T(20) * (T(1) - y / T(42)))) / T(2);  // sin(θ/2)/θ
    return Quaternion<T>(c, (-s_over_t) * phi);
  }
  // ‖φ‖ plainly, unless ‖φ‖² overflowed (‖φ‖ beyond 1e154: a wound but valid angle, not NaN).
  const T t = x <= quatframe::detail::constant<T>((std::numeric_limits<quatframe::detail::base_real_t<T>>::max)())
                  ? T(sqrt(x))
                  : T(quatframe::detail::safe_norm_out_of_line(phi));
  T sine, cosine;
  quatframe::detail::sin_cos(T(t / T(2)), sine, cosine);
  return Quaternion<T>(cosine, (-sine / t) * phi);
}

/// Log(q): the tangent vector φ with Exp(φ) = ±q and ‖φ‖ ∈ [0, π], for a unit q (not checked;
/// the result is that of q/‖q‖) — rotation_vector_from_quaternion(q). q and −q give the same φ.
/// Exact for tiny angles and near π (through atan2; at exactly π the axis is minus q's vector
/// part with w ≥ 0).
template <typename T>
[[nodiscard]] Vector3<T> log(const Quaternion<T>& q) noexcept(quatframe::detail::nothrow_scalar<T>) {
  using std::atan2;
  using std::sqrt;
  const bool flip = q.w() < T(0);
  const T w = flip ? -q.w() : q.w();
  const Vector3<T> v = flip ? Vector3<T>(-q.vec()) : q.vec();
  const T s2 = v.squaredNorm();
  const T w2 = w * w;
  if (s2 < quatframe::detail::constant<T>(detail::log_series_limit<T>()) * w2) {
    const T t2 = s2 / w2;  // tan²(θ/2)
    const T atan_ratio = detail::atan_over_t(t2);
    return (T(-2) * atan_ratio / w) * v;
  }
  // ‖v‖ plainly, unless ‖v‖² overflowed (a non-unit q of 1e200: the result is still that of q/‖q‖).
  const T s = s2 <= quatframe::detail::constant<T>((std::numeric_limits<quatframe::detail::base_real_t<T>>::max)())
                  ? T(sqrt(s2))
                  : T(quatframe::detail::safe_norm_out_of_line(v));
  return (T(-2) * atan2(s, w) / s) * v;
}

/// Exp(φ) as a rotation matrix, exp(−[φ]×).
template <typename T>
[[nodiscard]] Matrix3<T> exp_matrix(const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return matrix_from_quaternion(so3::exp(phi));
}

/// The right Jacobian Jr(φ) = I + (1−cos θ)/θ²·[φ]× + (θ−sin θ)/θ³·[φ]×²: Exp(φ + δ) ≈
/// Exp(φ) ⊗ Exp(Jr(φ)·δ). It maps the rate of φ to the angular velocity in the right form
/// (From-frame coordinates). (The literature's Jl, see the file comment.)
template <typename T>
[[nodiscard]] Matrix3<T> right_jacobian(const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const T x = phi.squaredNorm();
  const Matrix3<T> k = hat(phi);
  return Matrix3<T>::Identity() + detail::one_minus_cos_over_sq(x) * k + detail::theta_minus_sin_over_cube(x) * (k * k);
}

/// The left Jacobian Jl(φ) = Jr(−φ) = I − (1−cos θ)/θ²·[φ]× + (θ−sin θ)/θ³·[φ]×²: Exp(φ + δ) ≈
/// Exp(Jl(φ)·δ) ⊗ Exp(φ). It maps the rate of φ to the angular velocity in the left form
/// (To-frame coordinates: what a gyroscope in the To frame reads).
template <typename T>
[[nodiscard]] Matrix3<T> left_jacobian(const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const T x = phi.squaredNorm();
  const Matrix3<T> k = hat(phi);
  return Matrix3<T>::Identity() - detail::one_minus_cos_over_sq(x) * k + detail::theta_minus_sin_over_cube(x) * (k * k);
}

/// Jr(φ)⁻¹ = I − ½[φ]× + (1/θ² − (1+cos θ)/(2θ sin θ))·[φ]×², in closed form; finite for θ < 2π.
template <typename T>
[[nodiscard]] Matrix3<T> right_jacobian_inverse(const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const T x = phi.squaredNorm();
  const Matrix3<T> k = hat(phi);
  return Matrix3<T>::Identity() - k / T(2) + detail::inverse_jacobian_coefficient(x) * (k * k);
}

/// Jl(φ)⁻¹ = Jr(−φ)⁻¹ = I + ½[φ]× + (1/θ² − (1+cos θ)/(2θ sin θ))·[φ]×².
template <typename T>
[[nodiscard]] Matrix3<T> left_jacobian_inverse(const Vector3<T>& phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const T x = phi.squaredNorm();
  const Matrix3<T> k = hat(phi);
  return Matrix3<T>::Identity() + k / T(2) + detail::inverse_jacobian_coefficient(x) * (k * k);
}

/// The adjoint Ad(q) = M(q): Exp(Ad(q)·φ) = q ⊗ Exp(φ) ⊗ q⁻¹. It turns a right-form tangent
/// vector (From-frame coordinates) into the left form (To-frame coordinates).
template <typename T>
[[nodiscard]] Matrix3<T> adjoint(const Quaternion<T>& q) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return matrix_from_quaternion(q);
}

/// x ⊕ φ: x ⊗ Exp(φ) (right) or Exp(φ) ⊗ x (left).
template <typename T>
[[nodiscard]] Quaternion<T> plus(const Quaternion<T>& x, const Vector3<T>& phi,
                                 Perturbation form) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return form == Perturbation::right ? x * so3::exp(phi) : so3::exp(phi) * x;
}

namespace detail {
/// y ⊗ x* (left) or x* ⊗ y (right) of unit quaternions, written as (yw xw + yv·xv,
/// xw yv − yw xv ∓ yv × xv) so that the vector part is exactly 0 for y = x: xw yv − yw xv and
/// v × v cancel term by term, where the component-wise Hamilton product leaves a rounding.
template <typename T>
[[nodiscard]] Quaternion<T> relative(const Quaternion<T>& y, const Quaternion<T>& x,
                                     Perturbation form) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Vector3<T> yv = y.vec();
  const Vector3<T> xv = x.vec();
  const Vector3<T> c = form == Perturbation::left ? quatframe::detail::cross(yv, xv) : quatframe::detail::cross(xv, yv);
  return Quaternion<T>(y.w() * x.w() + yv.dot(xv), Vector3<T>((x.w() * yv - y.w() * xv) - c));
}
}  // namespace detail

/// y ⊖ x: Log(x⁻¹ ⊗ y) (right) or Log(y ⊗ x⁻¹) (left), so that x ⊕ (y ⊖ x) = ±y.
template <typename T>
[[nodiscard]] Vector3<T> minus(const Quaternion<T>& y, const Quaternion<T>& x,
                               Perturbation form) noexcept(quatframe::detail::nothrow_scalar<T>) {
  return so3::log(detail::relative(y, x, form));
}

// ---- The same operations with their Jacobians (J_out_in: d out / d in, in the given form). ----

/// Exp(φ) and J = d Exp(φ)/dφ: Jr(φ) in the right form, Jl(φ) in the left.
template <typename T>
Quaternion<T> exp(const Vector3<T>& phi, Perturbation form,
                  Matrix3<T>& J_out_phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  J_out_phi = form == Perturbation::right ? right_jacobian(phi) : left_jacobian(phi);
  return so3::exp(phi);
}

/// Log(q) and J = d Log(q)/dq: Jr(φ)⁻¹ in the right form, Jl(φ)⁻¹ in the left.
template <typename T>
Vector3<T> log(const Quaternion<T>& q, Perturbation form,
               Matrix3<T>& J_out_q) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Vector3<T> phi = so3::log(q);
  J_out_q = form == Perturbation::right ? right_jacobian_inverse(phi) : left_jacobian_inverse(phi);
  return phi;
}

/// a ⊗ b with J_out_a and J_out_b: right form M(b)ᵀ and I; left form I and M(a).
template <typename T>
Quaternion<T> compose(const Quaternion<T>& a, const Quaternion<T>& b, Perturbation form, Matrix3<T>& J_out_a,
                      Matrix3<T>& J_out_b) noexcept(quatframe::detail::nothrow_scalar<T>) {
  if (form == Perturbation::right) {
    J_out_a = matrix_from_quaternion(b).transpose();
    J_out_b.setIdentity();
  } else {
    J_out_a.setIdentity();
    J_out_b = matrix_from_quaternion(a);
  }
  return a * b;
}

/// a⁻¹ (the conjugate of a unit a) with J_out_a: −M(a) in the right form, −M(a)ᵀ in the left.
template <typename T>
Quaternion<T> inverse(const Quaternion<T>& a, Perturbation form,
                      Matrix3<T>& J_out_a) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Matrix3<T> m = matrix_from_quaternion(a);
  J_out_a = form == Perturbation::right ? Matrix3<T>(-m) : Matrix3<T>(-m.transpose());
  return a.conjugate();
}

/// M(q)·v (for q = ^A_B q: ^A v carried to ^B v) with J_out_q and J_out_v = M(q):
/// J_out_q = M(q)·[v]× in the right form, [M(q)·v]× in the left (turning the frame by δ turns
/// the coordinates of a fixed vector by −δ).
template <typename T>
Vector3<T> act(const Quaternion<T>& q, const Vector3<T>& v, Perturbation form, Matrix3<T>& J_out_q,
               Matrix3<T>& J_out_v) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Matrix3<T> m = matrix_from_quaternion(q);
  Vector3<T> out = m * v;
  J_out_q = form == Perturbation::right ? Matrix3<T>(m * hat(v)) : Matrix3<T>(hat(out));
  J_out_v = m;
  return out;
}

/// x ⊕ φ with J_out_x and J_out_phi: right form M(Exp φ)ᵀ and Jr(φ); left form M(Exp φ) and Jl(φ).
template <typename T>
Quaternion<T> plus(const Quaternion<T>& x, const Vector3<T>& phi, Perturbation form, Matrix3<T>& J_out_x,
                   Matrix3<T>& J_out_phi) noexcept(quatframe::detail::nothrow_scalar<T>) {
  const Quaternion<T> e = so3::exp(phi);
  const Matrix3<T> m = matrix_from_quaternion(e);
  if (form == Perturbation::right) {
    J_out_x = m.transpose();
    J_out_phi = right_jacobian(phi);
    return x * e;
  }
  J_out_x = m;
  J_out_phi = left_jacobian(phi);
  return e * x;
}

/// y ⊖ x with J_out_y and J_out_x: right form Jr(d)⁻¹ and −Jl(d)⁻¹; left form Jl(d)⁻¹ and −Jr(d)⁻¹,
/// d the result.
template <typename T>
Vector3<T> minus(const Quaternion<T>& y, const Quaternion<T>& x, Perturbation form, Matrix3<T>& J_out_y,
                 Matrix3<T>& J_out_x) noexcept(quatframe::detail::nothrow_scalar<T>) {
  Vector3<T> d = so3::minus(y, x, form);
  if (form == Perturbation::right) {
    J_out_y = right_jacobian_inverse(d);
    J_out_x = -left_jacobian_inverse(d);
  } else {
    J_out_y = left_jacobian_inverse(d);
    J_out_x = -right_jacobian_inverse(d);
  }
  return d;
}

}  // namespace quatframe::so3
