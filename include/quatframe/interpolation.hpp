// quatframe representations: interpolating rotations.
#pragma once

#include <cmath>
#include <limits>

#include "quaternion.hpp"

namespace quatframe {

/// What an interpolation (a frame-graph lookup, a spline) may do outside its data.
enum class Extrapolation {
  refuse,  ///< a time outside [first, last] sample is Error(out_of_range), naming the range
  allow,   ///< continue the end piece: the nearest two samples of a frame graph (constant
           ///< angular and linear rate), the end segment's cubic of a spline
};

/// Spherical linear interpolation from unit q0 (s = 0) to unit q1 (s = 1) along the shorter
/// arc (q1 is negated when q0·q1 < 0), at constant angular rate: q0 ⊗ exp(s · log(q0* ⊗ q1)).
/// Evaluated as sin((1−s)θ)/sin θ · q0 + sin(sθ)/sin θ · q1 with the angle θ between the two as
/// 4-vectors taken from θ/2 = atan(‖q1 − q0‖ / ‖q1 + q0‖) (and sin θ from the same two norms),
/// never from acos of the dot product: exact when q0 and q1 are nearly equal (θ keeps its
/// relative precision, and the weights tend to 1 − s and s) and when they are nearly opposite
/// (nearly equal after the sign flip). s outside [0, 1] extrapolates along the same geodesic
/// (normalised there: unit to a few ε for any finite s). Inputs are not checked (unit inputs
/// give a unit result); a NaN s throws Error(non_finite).
template <typename T>
[[nodiscard]] Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1, const T& s) {
  using std::atan;
  using std::sin;
  using std::sqrt;
  const T dot = q0.w() * q1.w() + q0.x() * q1.x() + q0.y() * q1.y() + q0.z() * q1.z();
  const Vector4<T> a = q0.wxyz();
  const Vector4<T> b = dot < T(0) ? Vector4<T>(-q1.wxyz()) : q1.wxyz();
  const Vector4<T> difference = b - a;
  const T d2 = difference.squaredNorm();
  const T s2 = (b + a).squaredNorm();
  if (d2 == T(0) && difference.isZero(T(0))) return q0;
  // ‖b − a‖ plainly, unless its square underflowed (components below ~1e-154).
  const T dn =
      d2 > (std::numeric_limits<T>::min)() / Eigen::NumTraits<T>::epsilon() ? sqrt(d2) : detail::safe_norm(difference);
  const T sn = sqrt(s2);
  const T theta = T(2) * atan2(dn, sn);  // θ/2 ∈ [0, π/4]: sn ≥ dn after the sign flip
  // sin θ = 2 sin(θ/2) cos(θ/2) = 2·dn·sn / (dn² + sn²).
  const T inv_sin = (dn * dn + s2) / (T(2) * dn * sn);
  const T wa = sin((T(1) - s) * theta) * inv_sin;
  const T wb = sin(s * theta) * inv_sin;
  const Quaternion<T> r = Quaternion<T>::from_wxyz(wa * a + wb * b);
  if (s >= T(0) && s <= T(1)) return r;
  // Far outside [0, 1] the arguments (1 − s)θ and sθ are rounded apart (by ε·|s|θ), and the blend
  // is off the unit sphere by as much (1e-5 at s = 1e12); it is still in the plane of q0 and q1,
  // so normalising puts it back on their geodesic.
  return r.normalized();
}

/// Normalised linear interpolation along the shorter arc: (1−s)·q0 + s·q1, normalised. Cheaper
/// than slerp and the same path, but not at constant rate. Throws Error(zero_norm) only if the
/// blend vanishes, which the shorter arc rules out for unit inputs.
template <typename T>
[[nodiscard]] Quaternion<T> nlerp(const Quaternion<T>& q0, const Quaternion<T>& q1, const T& s) {
  const T dot = q0.w() * q1.w() + q0.x() * q1.x() + q0.y() * q1.y() + q0.z() * q1.z();
  const Quaternion<T> target = dot < T(0) ? -q1 : q1;
  return (T(T(1) - s) * q0 + s * target).normalized();
}

}  // namespace quatframe
