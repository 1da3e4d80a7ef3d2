// quatframe representations: interpolating rotations.
#pragma once

#include <cmath>
#include <limits>

#include "quaternion.hpp"

namespace quatframe {

/// Spherical linear interpolation from unit q0 (s = 0) to unit q1 (s = 1) along the shorter
/// arc (q1 is negated when q0·q1 < 0), at constant angular rate: q0 ⊗ exp(s · log(q0* ⊗ q1)).
/// With d = q0* ⊗ q1 = (cos α, sin α · n), α = atan2(‖v‖, w) ∈ [0, π/2], the result is
/// q0 ⊗ (cos sα, (sin sα / ‖v‖) · v): no 0/0 when q0 and q1 are nearly equal (where the textbook
/// sin((1−s)Ω)/sin Ω divides 0 by 0; here sin(sα)/‖v‖ → s/w) nor when they are nearly opposite
/// (nearly equal after the sign flip). s outside [0, 1] extrapolates along the same geodesic.
/// Inputs are not checked; the result is unit to a few ε.
template <typename T>
Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1, const T& s) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T dot = q0.w() * q1.w() + q0.x() * q1.x() + q0.y() * q1.y() + q0.z() * q1.z();
  const Quaternion<T> target = dot < T(0) ? -q1 : q1;
  const Quaternion<T> d = q0.conjugate() * target;  // the turn from q0 to q1, w ≥ 0
  const Vector3<T> v = d.vec();
  const T n2 = v.squaredNorm();
  // ‖v‖ plainly, unless its square under- or overflowed (components below ~1e-154).
  const T sin_alpha = n2 > (std::numeric_limits<T>::min)() / Eigen::NumTraits<T>::epsilon() ? sqrt(n2)
                                                                                              : detail::safe_norm(v);
  if (sin_alpha == T(0)) {
    return q0;
  }
  const T angle = s * atan2(sin_alpha, d.w());
  return q0 * Quaternion<T>(cos(angle), (sin(angle) / sin_alpha) * v);
}

/// Normalised linear interpolation along the shorter arc: (1−s)·q0 + s·q1, normalised. Cheaper
/// than slerp and the same path, but not at constant rate. Throws Error(zero_norm) only if the
/// blend vanishes, which the shorter arc rules out for unit inputs.
template <typename T>
Quaternion<T> nlerp(const Quaternion<T>& q0, const Quaternion<T>& q1, const T& s) {
  const T dot = q0.w() * q1.w() + q0.x() * q1.x() + q0.y() * q1.y() + q0.z() * q1.z();
  const Quaternion<T> target = dot < T(0) ? -q1 : q1;
  return ((T(1) - s) * q0 + s * target).normalized();
}

}  // namespace quatframe
