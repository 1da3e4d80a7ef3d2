// quatframe frames: the relative rotation between two attitudes (the seed's ⑥).
#pragma once

#include <cmath>

#include "frame_rotation.hpp"

namespace quatframe {

/// How body frame B is turned relative to body frame A: B is A turned by `angle` ∈ [0, π]
/// about an axis fixed in both, written in the global frame (`axis_in_global`) and in A's own
/// coordinates (`axis_in_first`); the two are always the same direction. For angle 0 the axis
/// is undefined: axis_in_first is (1, 0, 0) and axis_in_global that direction written in G.
template <typename T>
struct RelativeRotation {
  T angle;
  Vector3<T> axis_in_global;
  Vector3<T> axis_in_first;
};

/// The seed's ⑥: given the attitudes ^A_G q and ^B_G q of two bodies in a global frame G
/// (each carries body coordinates into G), the turn that takes A onto B.
/// ^B_G q ⊗ (^A_G q)* = (cos θ/2, sin θ/2 · ^G r) gives the axis in G, and
/// (^A_G q)* ⊗ ^B_G q = (cos θ/2, sin θ/2 · ^A r) the same axis in A (active sense). Both
/// products have the same scalar part; one sign (w ≥ 0 of the first) is applied to both, so
/// that at θ = π the two axes still agree.
template <typename T>
[[nodiscard]] RelativeRotation<T> relative_rotation(const Quaternion<T>& q_A_G, const Quaternion<T>& q_B_G) {
  using std::atan2;
  using std::sqrt;
  Quaternion<T> in_global = q_B_G * q_A_G.conjugate();
  Quaternion<T> in_first = q_A_G.conjugate() * q_B_G;
  if (in_global.w() < T(0)) {
    in_global = -in_global;
    in_first = -in_first;
  }
  const T s_global = detail::safe_norm(in_global.vec());
  const T s_first = detail::safe_norm(in_first.vec());
  RelativeRotation<T> out;
  if (s_global == T(0) || s_first == T(0)) {
    out.angle = T(0);
    out.axis_in_first = Vector3<T>(T(1), T(0), T(0));
    out.axis_in_global = transform(q_A_G, out.axis_in_first);
    return out;
  }
  out.angle = T(2) * atan2(s_global, in_global.w());
  out.axis_in_global = detail::unit_direction(in_global.vec());
  out.axis_in_first = detail::unit_direction(in_first.vec());
  return out;
}

/// The typed form: attitudes G_from_A = ^A_G q and G_from_B = ^B_G q in the same global frame G.
template <typename G, typename A, typename B, typename T>
[[nodiscard]] RelativeRotation<T> relative_rotation(const FrameRotation<G, A, T>& G_from_A, const FrameRotation<G, B, T>& G_from_B) {
  return relative_rotation(G_from_A.quaternion(), G_from_B.quaternion());
}

}  // namespace quatframe
