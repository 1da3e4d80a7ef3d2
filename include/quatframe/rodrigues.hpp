// quatframe representations: modified Rodrigues parameters and the Gibbs (Rodrigues) vector.
// Like the rotation vector they point along the axis n that turns A into B (given in A):
// rotation vector θ·n, Gibbs tan(θ/2)·n, MRP tan(θ/4)·n — the same values scipy gives for
// the active rotation that turns A's axes onto B's.
#pragma once

#include <cmath>
#include <limits>

#include "unit_quaternion.hpp"

namespace quatframe {

/// The modified Rodrigues parameters p = tan(θ/4)·n of a unit ^A_B q (not checked), with
/// θ ∈ [0, π] so that ‖p‖ ≤ 1 (the canonical quaternion; its shadow set −p/‖p‖² is the same
/// rotation). Computed as −v/(1 + w) for the canonical q = (w, v): no cancellation anywhere.
template <typename T>
[[nodiscard]] Vector3<T> mrp_from_quaternion(const Quaternion<T>& q_in) noexcept(detail::nothrow_scalar<T>) {
  const Quaternion<T> q = canonical(q_in);
  return (T(-1) / (T(1) + q.w())) * q.vec();
}

/// ^A_B q from modified Rodrigues parameters p (any finite p; ‖p‖ > 1 is the shadow set):
/// ((1 − ‖p‖²), −2p) / (1 + ‖p‖²). Throws Error(non_finite) for NaN/Inf.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_mrp(const Vector3<T>& p_in) {
  detail::require_finite("modified Rodrigues parameters", p_in.x(), p_in.y(), p_in.z());
  Vector3<T> p = p_in;
  const T s = p.cwiseAbs().maxCoeff();
  if (s > T(1)) {
    // The shadow set −p/‖p‖² (‖·‖ < 1) is the same rotation; scaled so ‖p‖² cannot overflow.
    const Vector3<T> unit_scaled = p / s;
    p = (T(-1) / (s * unit_scaled.squaredNorm())) * unit_scaled;
  }
  const T p2 = p.squaredNorm();
  const T d = T(1) + p2;
  return Quaternion<T>((T(1) - p2) / d, (T(-2) / d) * p).normalized();
}

/// The Gibbs vector g = tan(θ/2)·n of a unit ^A_B q (not checked): −v/w. It is infinite for a
/// half turn: when w is 0, or so small that g overflows, this throws Error(singular) —
/// "Gibbs vector is infinite for a 180° turn" — rather than returning Inf.
template <typename T>
[[nodiscard]] Vector3<T> gibbs_from_quaternion(const Quaternion<T>& q_in) {
  const Quaternion<T> q = canonical(q_in);
  if (q.w() == T(0)) {
    ::quatframe::detail::raise(ErrorCode::singular, "Gibbs vector is infinite for a 180° turn (w = 0)");
  }
  Vector3<T> g = (T(-1) / q.w()) * q.vec();
  if (!(detail::is_finite(g.x()) && detail::is_finite(g.y()) && detail::is_finite(g.z()))) {
    ::quatframe::detail::raise(ErrorCode::singular,
                               "Gibbs vector is infinite for a 180° turn (w = " + detail::str(q.w()) +
                                   " is too close to 0 for it to be a double)");
  }
  return g;
}

/// ^A_B q from a Gibbs vector g (any finite g): (1, −g)/√(1 + ‖g‖²), evaluated without
/// overflow for large ‖g‖. Throws Error(non_finite) for NaN/Inf.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_gibbs(const Vector3<T>& g) {
  detail::require_finite("Gibbs vector", g.x(), g.y(), g.z());
  const T s = g.cwiseAbs().maxCoeff();
  if (s > T(1)) {
    // Scale by the largest component so that squaring cannot overflow.
    return Quaternion<T>(T(1) / s, (T(-1) / s) * g).normalized();
  }
  return Quaternion<T>(T(1), -g).normalized();
}

}  // namespace quatframe
