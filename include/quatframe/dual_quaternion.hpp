// quatframe representations: unit dual quaternions for rigid transforms, and screw linear
// interpolation (ScLERP) through them.
//
// Convention: a RigidTransform x = (^From_To q, t), p_To = M(q)·p_From + t, is the dual quaternion
// q̂ = q + ε·½(0, t) ⊗ q, with the seed's Hamilton product (the same as GLM's dualquat(q, t) and
// Kavan et al.'s, since M(q) is the usual matrix of q). The map is a homomorphism: the dual
// quaternion of x·y is q̂(x) ⊗ q̂(y), that of x⁻¹ the conjugate (both parts conjugated), and q̂ and
// −q̂ are the same transform. Points map as (1 + ε p) ↦ q̂ ⊗ (1 + ε p) ⊗ q̂*' (transform_point).
//
// Powers q̂^s = exp(s·log q̂) use the dual angle and axis of the screw (Kavan, Collins, Žára,
// O'Sullivan, "Geometric skinning with approximate dual quaternion blending", 2008) written so
// that no division by sin(θ/2) remains: the coefficients are series in (θ/2)² (so3.hpp's), exact
// for pure translations and tiny turns and differentiable there. ScLERP(q̂0, q̂1, s) =
// q̂0 ⊗ (q̂0* ⊗ q̂1)^s with the sign of q̂0* ⊗ q̂1 chosen for the shorter turn; it is se3::sclerp.
#pragma once

#include <cmath>

#include "detail/scalar.hpp"
#include "rigid_transform.hpp"
#include "so3.hpp"

namespace quatframe {

/// real + ε·dual. Unit when ‖real‖ = 1 and real·dual = 0 (as 4-vectors); the functions below assume
/// unit input and do not check it (dual_quaternion_from makes unit ones, normalized restores one).
template <typename T = double>
struct DualQuaternion {
  Quaternion<T> real;
  Quaternion<T> dual = Quaternion<T>(T(0), T(0), T(0), T(0));

  [[nodiscard]] static DualQuaternion identity() noexcept(detail::nothrow_scalar<T>) {
    return {Quaternion<T>(), Quaternion<T>(T(0), T(0), T(0), T(0))};
  }
  /// Both parts conjugated: the inverse of a unit dual quaternion.
  [[nodiscard]] DualQuaternion conjugate() const noexcept(detail::nothrow_scalar<T>) {
    return {real.conjugate(), dual.conjugate()};
  }
};

/// (a_r + ε a_d) ⊗ (b_r + ε b_d) = a_r ⊗ b_r + ε (a_r ⊗ b_d + a_d ⊗ b_r).
template <typename T>
[[nodiscard]] DualQuaternion<T> operator*(const DualQuaternion<T>& a,
                                          const DualQuaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

/// The dual quaternion of x: x.rotation + ε·½(0, x.translation) ⊗ x.rotation.
template <typename T>
[[nodiscard]] DualQuaternion<T> dual_quaternion_from(const RigidTransform<T>& x) noexcept(detail::nothrow_scalar<T>) {
  const Quaternion<T> t = Quaternion<T>::pure(x.translation);
  return {x.rotation, T(0.5) * (t * x.rotation)};
}

/// The transform of a unit dual quaternion: rotation real, translation the vector part of
/// 2·dual ⊗ real*.
template <typename T>
[[nodiscard]] RigidTransform<T> rigid_transform_from(const DualQuaternion<T>& d) noexcept(detail::nothrow_scalar<T>) {
  const Quaternion<T> t = T(2) * (d.dual * d.real.conjugate());
  return {d.real, t.vec()};
}

/// The point p of From carried to To: M(real)·p + translation.
template <typename T>
[[nodiscard]] Vector3<T> transform_point(const DualQuaternion<T>& d,
                                         const Vector3<T>& p) noexcept(detail::nothrow_scalar<T>) {
  // M(r)·p = p + 2 r_w (r_v × p) + 2 r_v × (r_v × p) and the translation 2·vec(dual ⊗ real*) =
  // 2(r_w d_v − d_w r_v + r_v × d_v) share their cross products with r_v:
  // p + 2(r_v × (r_v × p + r_w p + d_v) + r_w d_v − d_w r_v).
  const Vector3<T> rv = d.real.vec();
  const Vector3<T> dv = d.dual.vec();
  const T rw = d.real.w();
  const Vector3<T> inner = detail::cross(rv, p) + rw * p + dv;
  return p + T(2) * (detail::cross(rv, inner) + rw * dv - d.dual.w() * rv);
}

/// The nearest unit dual quaternion: real/‖real‖, and dual/‖real‖ less its component along real
/// (so that real·dual = 0). real must not be zero.
template <typename T>
[[nodiscard]] DualQuaternion<T> normalized(const DualQuaternion<T>& d) noexcept(detail::nothrow_scalar<T>) {
  using std::sqrt;
  const T n = sqrt(d.real.wxyz().squaredNorm());
  const Quaternion<T> r = (T(1) / n) * d.real;
  const Quaternion<T> du = (T(1) / n) * d.dual;
  const T along = r.wxyz().dot(du.wxyz());
  return {r, Quaternion<T>::from_wxyz(Vector4<T>(du.wxyz() - along * r.wxyz()))};
}

namespace detail {

/// sin a / a and (sin a − a cos a)/a³ as functions of x = a² (series below 9, as so3.hpp's).
template <typename T>
void screw_coefficients(const T& x, T& sinc, T& g) noexcept(detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < detail::constant<T>(so3::detail::series_limit)) {
    sinc = so3::detail::series(so3::detail::sinc_c, x);
    g = so3::detail::series(so3::detail::sin_minus_u_cos_c, x);
    return;
  }
  const T a = sqrt(x);
  sinc = sin(a) / a;
  g = (sin(a) - a * cos(a)) / (x * a);
}

}  // namespace detail

/// log q̂ of a unit dual quaternion with real.w ≥ 0 (half the screw: the pure dual quaternion
/// (a·n) + ε(a_d·n + a·m), a = θ/2, a_d half the slide along the axis, m the axis moment), returned
/// as its two vector parts (real, dual).
template <typename T>
void screw_log(const DualQuaternion<T>& d, Vector3<T>& log_real,
               Vector3<T>& log_dual) noexcept(detail::nothrow_scalar<T>) {
  using std::atan2;
  using std::sqrt;
  const Vector3<T> v = d.real.vec();
  const T s2 = v.squaredNorm();
  const T w = d.real.w();
  T a2;  // a², a = atan2(√s2, w) in [0, π/2] for w ≥ 0; near 0 from atan's series (no √0)
  if (s2 < detail::constant<T>(so3::detail::log_series_limit<T>()) * (w * w)) {
    const T t2 = s2 / (w * w);
    const T r = so3::detail::atan_over_t(t2);
    a2 = t2 * r * r;
  } else {
    const T a = atan2(sqrt(s2), w);
    a2 = a * a;
  }
  T sinc, g;
  detail::screw_coefficients<T>(a2, sinc, g);
  const T f = T(1) / sinc;  // a / sin a
  log_real = f * v;
  log_dual = f * d.dual.vec() - (d.dual.w() * g * f * f * f) * v;
}

/// exp of the pure dual quaternion p + ε u: (cos α, sinc α · p) + ε(−sinc α (p·u),
/// sinc α · u − g(α)(p·u) p), α = ‖p‖.
template <typename T>
[[nodiscard]] DualQuaternion<T> screw_exp(const Vector3<T>& p,
                                          const Vector3<T>& u) noexcept(detail::nothrow_scalar<T>) {
  using std::cos;
  using std::sqrt;
  const T x = p.squaredNorm();
  T sinc, g;
  detail::screw_coefficients<T>(x, sinc, g);
  const T pu = p.dot(u);
  // cos α from its series too near 0, where √x has no derivative: 1 − x·(1 − cos α)/α².
  const T c = x < detail::constant<T>(so3::detail::series_limit) ? T(1) - x * so3::detail::one_minus_cos_over_sq(x)
                                                                 : T(cos(sqrt(x)));
  return {Quaternion<T>(c, Vector3<T>(sinc * p)), Quaternion<T>(-sinc * pu, Vector3<T>(sinc * u - (g * pu) * p))};
}

/// q̂^s = exp(s·log q̂) for a unit q̂, about the screw of the shorter turn (q̂ and −q̂ give the same
/// transform). s = ½ is the transform halfway along the screw; s outside [0, 1] extrapolates.
template <typename T>
[[nodiscard]] DualQuaternion<T> power(const DualQuaternion<T>& d, const T& s) noexcept(detail::nothrow_scalar<T>) {
  const bool flip = d.real.w() < T(0);
  const DualQuaternion<T> e = flip ? DualQuaternion<T>{-d.real, -d.dual} : d;
  Vector3<T> lr, ld;
  screw_log(e, lr, ld);
  return screw_exp<T>(Vector3<T>(s * lr), Vector3<T>(s * ld));
}

/// Screw linear interpolation q̂0 ⊗ (q̂0* ⊗ q̂1)^s: q̂0 at s = 0, ±q̂1 at s = 1, at constant twist.
template <typename T>
[[nodiscard]] DualQuaternion<T> sclerp(const DualQuaternion<T>& d0, const DualQuaternion<T>& d1,
                                       const T& s) noexcept(detail::nothrow_scalar<T>) {
  return d0 * power(d0.conjugate() * d1, s);
}

}  // namespace quatframe
