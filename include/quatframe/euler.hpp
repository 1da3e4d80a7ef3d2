// quatframe representations: Euler angles, all 12 sequences, intrinsic and extrinsic (the seed's ⑤).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "detail/atan2.hpp"
#include "matrix.hpp"
#include "tolerance.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

/// Whether each turn of an Euler sequence is about an axis of the moving frame (intrinsic:
/// the seed's "about its own z, then the new y, then the new x") or of the fixed start frame
/// (extrinsic). Always explicit; there is no default.
enum class EulerFrame { intrinsic, extrinsic };

/// Three axes named in the order the turns are applied, e.g. "zyx": first about z, then y, then x.
/// Tait–Bryan (all three differ: xyz xzy yxz yzx zxy zyx) or proper Euler (first = third:
/// xyx xzx yxy yzy zxz zyz). Consecutive axes always differ.
class EulerSequence {
 public:
  /// Axis indices 0 = x, 1 = y, 2 = z; throws Error(unknown_sequence) for any other triple.
  constexpr EulerSequence(int first, int second, int third) : axes_{first, second, third} {
    if (!valid(first, second, third)) {
      ::quatframe::detail::raise(ErrorCode::unknown_sequence,
                                 "Euler sequence must have three axes x, y, z with no two "
                                 "consecutive axes equal");
    }
  }
  /// From a name such as "zyx" or "ZXZ" (case ignored), or ErrorCode::unknown_sequence.
  [[nodiscard]] static Result<EulerSequence> try_parse(std::string_view name) noexcept {
    std::array<int, 3> a{-1, -1, -1};
    if (name.size() == 3) {
      for (int i = 0; i < 3; ++i) {
        const char c = name[static_cast<std::size_t>(i)];
        a[static_cast<std::size_t>(i)] = (c == 'x' || c == 'X')   ? 0
                                         : (c == 'y' || c == 'Y') ? 1
                                         : (c == 'z' || c == 'Z') ? 2
                                                                  : -1;
      }
    }
    if (!valid(a[0], a[1], a[2])) return ErrorCode::unknown_sequence;
    return EulerSequence(a[0], a[1], a[2]);
  }
  /// From a name such as "zyx" or "ZXZ" (case ignored); throws Error(unknown_sequence) naming it.
  [[nodiscard]] static EulerSequence parse(std::string_view name) {
    const Result<EulerSequence> r = try_parse(name);
    if (!r) {
      ::quatframe::detail::raise(ErrorCode::unknown_sequence,
                                 "unknown Euler sequence '" + std::string(name) +
                                     "': use one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz");
    }
    return *r;
  }
  /// The seed's sequence: z, then y, then x.
  [[nodiscard]] static constexpr EulerSequence zyx() { return EulerSequence(2, 1, 0); }

  [[nodiscard]] constexpr int axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] constexpr bool is_proper() const { return axes_[0] == axes_[2]; }
  [[nodiscard]] std::string name() const {
    const char* letters = "xyz";
    return {letters[axes_[0]], letters[axes_[1]], letters[axes_[2]]};
  }
  constexpr bool operator==(const EulerSequence& o) const {
    return axes_[0] == o.axes_[0] && axes_[1] == o.axes_[1] && axes_[2] == o.axes_[2];
  }

 private:
  static constexpr bool valid(int a, int b, int c) {
    return a >= 0 && a < 3 && b >= 0 && b < 3 && c >= 0 && c < 3 && a != b && b != c;
  }
  std::array<int, 3> axes_;
};

/// Three Euler angles (radians), each with the axis of the same position in `sequence`.
/// Ranges from euler_from_quaternion: first and third in (−π, π]; middle in [−π/2, π/2]
/// (Tait–Bryan) or [0, π] (proper). Near a gimbal lock (the middle angle near ±π/2, or 0 / π)
/// only the sum or the difference of first and third is well determined: an error e in the
/// input moves each of them by about e / lock_distance.
template <typename T>
struct EulerAngles {
  Vector3<T> angles;
  EulerSequence sequence;
  EulerFrame frame;
  /// The middle angle is within the lock tolerance of its singular value (lock_distance ≤
  /// tolerance; default gimbal_lock_tolerance(), scipy's 1e-7 rad). A report only: the angles
  /// are still the ones that rebuild the rotation to a few ε.
  bool gimbal_lock;
  /// |middle angle − its nearest singular value| in radians (0 … π/2); absolute error ≈ 2ε.
  T lock_distance;
  /// At the lock to rounding (a half-angle term of Bernardes & Viollet ≤ 2ε, i.e. lock_distance
  /// ≲ 4ε), where first and third cannot be told apart at all: the third is set to exactly 0,
  /// the middle to its singular value, and the first carries the whole turn. This moves the
  /// rotation by at most ≈ 4ε, so it costs nothing.
  bool third_zeroed;
};

namespace detail {
/// Wraps an angle in [−3π, 3π] into (−π, π].
template <typename T>
[[nodiscard]] T wrap_pi(T a) {
  const T pi = constant<T>(3.141592653589793238462643383279502884L);
  if (a > pi) a -= T(2) * pi;
  if (a <= -pi) a += T(2) * pi;
  return a;
}
}  // namespace detail

namespace detail {
/// The frame quaternion of the turns about the axes A, B, C in the order of the product (see
/// quaternion_from_euler_unchecked), from the cosines and sines of their half-angles. The axes are template
/// arguments so that every index below is a constant: the arrays live in registers, with no
/// stores and reloads through the stack (which cost float a store-forwarding stall per call).
template <int A, int B, int C, typename T>
[[nodiscard]] EIGEN_ALWAYS_INLINE Quaternion<T> quaternion_from_half_angles(const T& ca, const T& sa, const T& cb,
                                                                            const T& sb, const T& cc, const T& sc) {
  // p = (ca + sa·e_A) ⊗ (cb + sb·e_B), A ≠ B: e_A ⊗ e_B = ±e_k, + when B follows A in x y z.
  const T pw = ca * cb;
  T pv[3] = {T(0), T(0), T(0)};
  pv[A] = sa * cb;
  pv[B] = ca * sb;
  pv[3 - A - B] = (B == (A + 1) % 3) ? T(sa * sb) : T(-(sa * sb));
  // r = p ⊗ (cc + sc·e_C) = (pw·cc − p_C·sc, cc·pv + sc·pw·e_C + sc·(pv × e_C)).
  constexpr int c1 = (C + 1) % 3, c2 = (C + 2) % 3;
  T rv[3] = {T(0), T(0), T(0)};
  rv[C] = cc * pv[C] + sc * pw;
  rv[c1] = cc * pv[c1] + sc * pv[c2];
  rv[c2] = cc * pv[c2] - sc * pv[c1];
  const T rw = pw * cc - pv[C] * sc;
  return Quaternion<T>(rw, -rv[0], -rv[1], -rv[2]);
}

/// quaternion_from_euler without the finiteness check (the batch kernel's inner step).
template <typename T>
[[nodiscard]] EIGEN_ALWAYS_INLINE Quaternion<T> quaternion_from_euler_unchecked(const T* angles, EulerSequence sequence,
                                                                                EulerFrame frame) {
  // The active quaternion of ^B_A M is e₀ ⊗ e₁ ⊗ e₂ (intrinsic; extrinsic: e₂ ⊗ e₁ ⊗ e₀) with
  // eᵢ = (cos αᵢ/2, sin αᵢ/2 · axisᵢ); the frame rotation ^A_B q is its conjugate. Written out
  // for the sparse factors instead of two general products, one instance per axis triple (a
  // jump on a run-time sequence; folded away when the sequence is a constant).
  const bool intrinsic = frame == EulerFrame::intrinsic;
  const int first = intrinsic ? 0 : 2, last = intrinsic ? 2 : 0;
  const int a = sequence.axis(first), b = sequence.axis(1), c = sequence.axis(last);
  T ca, sa, cb, sb, cc, sc;  // before the jump: one sincos each, shared by every case
  sin_cos(T(angles[first] / T(2)), sa, ca);
  sin_cos(T(angles[1] / T(2)), sb, cb);
  sin_cos(T(angles[last] / T(2)), sc, cc);
  switch (9 * a + 3 * b + c) {
    // Tait–Bryan
    case 9 * 0 + 3 * 1 + 2:
      return quaternion_from_half_angles<0, 1, 2>(ca, sa, cb, sb, cc, sc);
    case 9 * 0 + 3 * 2 + 1:
      return quaternion_from_half_angles<0, 2, 1>(ca, sa, cb, sb, cc, sc);
    case 9 * 1 + 3 * 0 + 2:
      return quaternion_from_half_angles<1, 0, 2>(ca, sa, cb, sb, cc, sc);
    case 9 * 1 + 3 * 2 + 0:
      return quaternion_from_half_angles<1, 2, 0>(ca, sa, cb, sb, cc, sc);
    case 9 * 2 + 3 * 0 + 1:
      return quaternion_from_half_angles<2, 0, 1>(ca, sa, cb, sb, cc, sc);
    case 9 * 2 + 3 * 1 + 0:
      return quaternion_from_half_angles<2, 1, 0>(ca, sa, cb, sb, cc, sc);
    // proper Euler
    case 9 * 0 + 3 * 1 + 0:
      return quaternion_from_half_angles<0, 1, 0>(ca, sa, cb, sb, cc, sc);
    case 9 * 0 + 3 * 2 + 0:
      return quaternion_from_half_angles<0, 2, 0>(ca, sa, cb, sb, cc, sc);
    case 9 * 1 + 3 * 0 + 1:
      return quaternion_from_half_angles<1, 0, 1>(ca, sa, cb, sb, cc, sc);
    case 9 * 1 + 3 * 2 + 1:
      return quaternion_from_half_angles<1, 2, 1>(ca, sa, cb, sb, cc, sc);
    case 9 * 2 + 3 * 0 + 2:
      return quaternion_from_half_angles<2, 0, 2>(ca, sa, cb, sb, cc, sc);
    default:
      return quaternion_from_half_angles<2, 1, 2>(ca, sa, cb, sb, cc, sc);  // zyz: EulerSequence holds no other
  }
}
}  // namespace detail

/// ^A_B q for B obtained from A by the turns angles(0), angles(1), angles(2) (radians) about
/// the axes of `sequence`, in that order, each about the moving frame's axis (intrinsic) or
/// the fixed frame A's axis (extrinsic). With R_i the usual right-handed elementary matrices:
///   intrinsic "abc": ^B_A M = R_a(angles(0)) · R_b(angles(1)) · R_c(angles(2))
///   extrinsic "abc": ^B_A M = R_c(angles(2)) · R_b(angles(1)) · R_a(angles(0))
/// and ^A_B M = (^B_A M)ᵀ. The seed's "zyx order (r, β, α)" is intrinsic zyx. Throws
/// Error(non_finite) for a NaN or infinite angle.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_euler(const Vector3<T>& angles, EulerSequence sequence, EulerFrame frame) {
  detail::require_finite("Euler angles", angles(0), angles(1), angles(2));
  return detail::quaternion_from_euler_unchecked(angles.data(), sequence, frame);
}

namespace detail {

/// What Bernardes & Viollet's method needs of a sequence and frame, worked out once (a batch
/// works it out before its loop). The method is stated for the active quaternion and extrinsic
/// turns about i, j, k; an intrinsic sequence is the extrinsic one with axes and angles reversed.
struct EulerPlan {
  EulerPlan(EulerSequence sequence, EulerFrame frame)
      : extrinsic(frame == EulerFrame::extrinsic),
        proper(sequence.is_proper()),
        i(sequence.axis(extrinsic ? 0 : 2)),
        j(sequence.axis(1)),
        k(proper ? 3 - i - j : sequence.axis(extrinsic ? 2 : 0)),
        sign((i - j) * (j - k) * (k - i) / 2) {}
  bool extrinsic;
  bool proper;
  int i, j, k;
  int sign;  ///< +1 for an even permutation (x y z) of i, j, k, −1 for an odd one
};

/// An EulerPlan known at compile time (the batch kernels instantiate the block loop for each
/// of the 24 and pick one by a switch): every index a constant, every branch on the sequence
/// folded away, as when a caller's inlined code sees a constant sequence.
template <int I, int J, bool Proper, bool Extrinsic>
struct FixedEulerPlan {
  static constexpr bool extrinsic = Extrinsic;
  static constexpr bool proper = Proper;
  static constexpr int i = I, j = J, k = 3 - I - J;
  static constexpr int sign = (I - J) * (J - (3 - I - J)) * ((3 - I - J) - I) / 2;
};

/// The method's first half for the unit ^A_B q: the two half-angle pairs (a, b), (c, d) and
/// their norms. Then atan2(b, a), atan2(d, c) and atan2(‖cd‖, ‖ab‖) are what euler_finish needs.
template <typename T, typename Plan>
EIGEN_ALWAYS_INLINE void euler_half_angles(const T& w, const T& x, const T& y, const T& z, const Plan& plan,
                                           T (&y_out)[3], T (&x_out)[3]) {
  using std::sqrt;
  // The active quaternion is the conjugate of ^A_B q.
  const T qw = w;
  const T qv[3] = {-x, -y, -z};
  const T s = T(plan.sign);
  T a, b, c, d;
  if (plan.proper) {
    a = qw, b = qv[plan.i], c = qv[plan.j], d = qv[plan.k] * s;
  } else {
    a = qw - qv[plan.j], b = qv[plan.i] + qv[plan.k] * s, c = qv[plan.j] + qw, d = qv[plan.k] * s - qv[plan.i];
  }
  // ‖(a, b)‖, ‖(c, d)‖ plainly (they are at most 2 for a unit q), unless a square underflowed.
  const T ab2 = a * a + b * b, cd2 = c * c + d * d;
  const T ab = plain_square_sum(ab2) ? sqrt(ab2) : safe_norm(Eigen::Matrix<T, 2, 1>(a, b));
  const T cd = plain_square_sum(cd2) ? sqrt(cd2) : safe_norm(Eigen::Matrix<T, 2, 1>(c, d));
  y_out[0] = b, x_out[0] = a;    // half the sum of the outer angles
  y_out[1] = d, x_out[1] = c;    // half their difference
  y_out[2] = cd, x_out[2] = ab;  // half the middle angle
}

/// Where the third angle is set to 0: a half-angle term at most 2ε (the lock itself, to rounding).
template <typename T>
[[nodiscard]] T gimbal_snap_tolerance() {
  using Real = typename Eigen::NumTraits<T>::Real;
  return T(Real(2) * Eigen::NumTraits<Real>::epsilon());
}

/// What euler_finish finds about the lock.
template <typename T>
struct LockReport {
  bool lock;     ///< lock_distance ≤ the report tolerance
  bool snapped;  ///< third angle set to 0 (see EulerAngles::third_zeroed)
  T distance;    ///< the middle angle's distance from its singular value, radians
};

/// The method's second half: the angles in the caller's order from the three atan2 values
/// (`half` = {atan2(b, a), atan2(d, c), atan2(cd, ab)}) and the two norms (x_in[2], y_in[2] of
/// euler_half_angles). Returns what it found about the gimbal lock (`lock_tolerance` is the
/// report tolerance, radians).
template <typename T, typename Plan>
[[nodiscard]] EIGEN_ALWAYS_INLINE LockReport<T> euler_finish(const Plan& plan, const T& ab, const T& cd,
                                                             const T (&half)[3], const T& lock_tolerance, T* angles) {
  const T pi = constant<T>(3.141592653589793238462643383279502884L);
  // half[2] = atan2(cd, ab) ∈ [0, π/2] is half the (unshifted) middle angle; the locks are at 0 and π/2.
  const T twice = T(2) * half[2];
  const T distance = cd <= ab ? twice : pi - twice;
  const T snap = gimbal_snap_tolerance<T>();
  // e0, e1, e2: angles of the extrinsic sequence i, j, k (before the Tait–Bryan sign and shift).
  T e0, e1, e2;
  const bool snapped = cd <= snap || ab <= snap;
  if (snapped) {
    // Only e0 + e2 (middle 0) or e2 − e0 (middle π) is fixed. The caller's third angle is set to
    // 0: that is e2 for an extrinsic caller, e0 for an intrinsic one (the order is reversed).
    const bool middle_zero = cd <= ab;
    e1 = middle_zero ? T(0) : pi;
    const T fixed = middle_zero ? T(2) * half[0] : T(2) * half[1];  // e0 + e2, or e2 − e0
    if (plan.extrinsic) {
      e2 = T(0);
      e0 = middle_zero ? fixed : -fixed;
    } else {
      e0 = T(0);
      e2 = fixed;
    }
  } else {
    e1 = T(2) * half[2];
    e0 = half[0] - half[1];
    e2 = half[0] + half[1];
  }
  if (!plan.proper) {
    e2 = e2 * T(plan.sign);
    e1 = e1 - pi / T(2);
  }
  angles[0] = wrap_pi(plan.extrinsic ? e0 : e2);
  angles[1] = e1;
  angles[2] = wrap_pi(plan.extrinsic ? e2 : e0);
  return {snapped || distance <= lock_tolerance, snapped, distance};
}

/// Both halves for one quaternion (w, x, y, z): the angles into `angles`, returns the lock report.
template <typename T, typename Plan>
[[nodiscard]] EIGEN_ALWAYS_INLINE LockReport<T> euler_one(const T& w, const T& x, const T& y, const T& z,
                                                          const Plan& plan, const T& lock_tolerance, T* angles) {
  T ys[3], xs[3], half[3];
  euler_half_angles(w, x, y, z, plan, ys, xs);
  atan2_n<3>(ys, xs, half);
  return euler_finish(plan, xs[2], ys[2], half, lock_tolerance, angles);
}

}  // namespace detail

/// The Euler angles of a unit ^A_B q (not checked) for `sequence` and `frame`, such that
/// quaternion_from_euler(result.angles, sequence, frame) is ±q. Computed from the quaternion
/// directly, without a matrix: Bernardes & Viollet, "Quaternion to Euler angles conversion: a
/// direct, general and computationally efficient method", PLOS ONE 17(11), 2022. Ranges and
/// the gimbal-lock rule: see EulerAngles. Near (not at) a lock the angles still rebuild q to
/// within a few ε, since the half-angle terms lose only absolute, not relative, precision.
/// Its cost is its three atan2: for double and float the header's own (detail/atan2.hpp: within
/// 0.9 ulp, two to three times cheaper than libm's call, no instruction-set macro); for other
/// scalars the type's atan2. euler_from_quaternions sends a batch's to SLEEF.
/// `lock_tolerance` (radians) decides EulerAngles::gimbal_lock; it changes no angle.
template <typename T>
[[nodiscard]] EulerAngles<T> euler_from_quaternion(const Quaternion<T>& q_A_B, EulerSequence sequence, EulerFrame frame,
                                                   const T& lock_tolerance = gimbal_lock_tolerance<T>()) {
  Vector3<T> out;
  const detail::LockReport<T> r = detail::euler_one(q_A_B.w(), q_A_B.x(), q_A_B.y(), q_A_B.z(),
                                                    detail::EulerPlan(sequence, frame), lock_tolerance, out.data());
  return {out, sequence, frame, r.lock, r.distance, r.snapped};
}

namespace detail {
/// Euler angles read from the entries of ^A_B M (not validated; `m` should be orthonormal).
/// With R = mᵀ the active matrix ^B_A M = R_k(e2) · R_j(e1) · R_i(e0) (Tait–Bryan; proper:
/// R_i(e2) · R_j(e1) · R_i(e0)), the plan's extrinsic form. The middle angle is atan2(sin, cos)
/// of one entry and the hypot of the two entries that hold the other factor (never asin or
/// acos). The caller's third angle (e2 extrinsic, e0 intrinsic) is the atan2 of the two entries
/// that are single products of sines and cosines (Shoemake, "Euler angle conversion", Graphics
/// Gems IV, 1994), which keep their relative precision near a lock (KDL's cases: the angles to
/// 1e-14 at 1.6e-10 rad from it). The caller's first angle is not read from its own product
/// entries, which near a lock are both noise (cos e1 · (sin, cos) ≈ ε: atan2 of them is any
/// angle): the third's turn is taken out of R and the first read from the row or column that is
/// left with the cosine and sine of the first alone (as Day, "Extracting Euler angles from a
/// rotation matrix", Insomniac Games, 2012). Near the lock that is the well-conditioned sum or
/// difference of the two outer angles minus the third, so the three rebuild R to a few ε at any
/// distance from the lock, for a noisy R too; at the lock to rounding the third is 0.
template <typename T>
[[nodiscard]] LockReport<T> euler_from_matrix_entries(const Matrix3<T>& m, const EulerPlan& plan,
                                                      const T& lock_tolerance, T* angles) {
  using std::abs;
  using std::sqrt;
  const auto R = [&m](int row, int col) -> const T& { return m(col, row); };  // R = mᵀ
  // √(a² + b²) of two entries (|a|, |b| ≤ 1 + tol: no overflow; a square that underflows is of
  // an entry below 1e-154, inside the snap band, where the angle is set anyway).
  const auto length = [](const T& a, const T& b) -> T { return sqrt(T(a * a + b * b)); };
  const int i = plan.i, j = plan.j, k = plan.k;  // proper: k is the third axis, not i
  const T s = T(plan.sign);
  const T snap = T(2) * gimbal_snap_tolerance<T>();  // the lock to rounding: 4ε on sin(distance)
  // The left factor's axis L (k Tait–Bryan, i proper) turns e_j into cos·e_j + σ·sin·e_m.
  const int mm = plan.proper ? k : i;
  const T sigma = plan.proper ? s : T(-s);
  // The caller's third angle (e2 extrinsic, e0 intrinsic) is atan2(y, x) of its product entries,
  // (x, y) = h·(cos, sin) with h = cos e1 (Tait–Bryan) or sin e1 (proper); h is also what the
  // middle angle needs, and (x, y)/h is the third's cosine and sine without a sin_cos.
  //   Tait–Bryan: −s·R_ki = sin e1, (s·R_kj, R_kk) = cos e1 (sin e0, cos e0), (s·R_ji, R_ii) = cos e1 (sin e2, cos e2);
  //   proper: R_ii = cos e1, (R_ij, s·R_ik) = sin e1 (sin e0, cos e0), (R_ji, −s·R_ki) = sin e1 (sin e2, cos e2).
  T x, y;
  if (plan.proper) {
    x = plan.extrinsic ? T(-s * R(k, i)) : T(s * R(i, k));
    y = plan.extrinsic ? R(j, i) : R(i, j);
  } else {
    x = plan.extrinsic ? R(i, i) : R(k, k);
    y = plan.extrinsic ? T(s * R(j, i)) : T(s * R(k, j));
  }
  const T h = length(x, y);
  const bool snapped = h <= snap;  // h > 4ε otherwise: the divisions below are safe
  const T c3 = snapped ? T(1) : T(x / h), s3 = snapped ? T(0) : T(y / h);
  // The four atan2 are independent (the first angle needs the third's cosine and sine, not the
  // angle): one atan2_n, the header's own atan2 for double and float (detail/atan2.hpp).
  T ys[4], xs[4], out[4];
  ys[0] = plan.proper ? h : T(-s * R(k, i)), xs[0] = plan.proper ? R(i, i) : h;  // the middle angle
  ys[1] = h, xs[1] = plan.proper ? T(abs(R(i, i))) : T(abs(R(k, i)));           // its distance from the lock
  ys[2] = y, xs[2] = x;                                                         // the third angle
  if (plan.extrinsic) {
    // R_L(e2)ᵀ R = R_j(e1) R_i(e0), whose row j is row j of R_i(e0): (cos e0 at j, −s·sin e0 at k).
    ys[3] = -s * (c3 * R(j, k) + sigma * s3 * R(mm, k));
    xs[3] = c3 * R(j, j) + sigma * s3 * R(mm, j);
  } else {
    // R R_i(e0)ᵀ = R_L(e2) R_j(e1), whose column j is R_L(e2) e_j = cos e2 · e_j + σ sin e2 · e_m.
    ys[3] = sigma * (c3 * R(mm, j) - s * s3 * R(mm, k));
    xs[3] = c3 * R(j, j) - s * s3 * R(j, k);
  }
  atan2_n<4>(ys, xs, out);
  T e1 = out[0];
  const T distance = out[1];
  const T third = snapped ? T(0) : out[2];
  T e0 = plan.extrinsic ? out[3] : third;
  T e2 = plan.extrinsic ? third : out[3];
  if (snapped) {
    const T pi = constant<T>(3.141592653589793238462643383279502884L);
    // The middle angle exactly at its singular value, as from a quaternion.
    const T half_pi = pi / T(2);
    e1 = plan.proper ? (R(i, i) > T(0) ? T(0) : pi) : (-s * R(k, i) > T(0) ? half_pi : T(-half_pi));
  }
  angles[0] = wrap_pi(plan.extrinsic ? e0 : e2);
  angles[1] = e1;
  angles[2] = wrap_pi(plan.extrinsic ? e2 : e0);
  return {snapped || distance <= lock_tolerance, snapped, distance};
}
}  // namespace detail

/// The Euler angles of ^A_B M: validates m (check_rotation_matrix, throws what it throws), then
/// reads the angles from the matrix entries directly (detail::euler_from_matrix_entries), which
/// near a gimbal lock keeps the precision the matrix holds (KDL's cases: 1e-14 at 1.6e-10 rad from
/// the lock, where a detour through a quaternion loses 2.5e-8). Ranges, the lock report and the
/// third angle zeroed at the lock itself: as euler_from_quaternion.
template <typename T>
[[nodiscard]] EulerAngles<T> euler_from_matrix(const Matrix3<T>& m, EulerSequence sequence, EulerFrame frame,
                                               const T& tol = default_tolerance<T>(),
                                               const T& lock_tolerance = gimbal_lock_tolerance<T>()) {
  check_rotation_matrix(m, tol);
  Vector3<T> out;
  const detail::LockReport<T> r =
      detail::euler_from_matrix_entries(m, detail::EulerPlan(sequence, frame), lock_tolerance, out.data());
  return {out, sequence, frame, r.lock, r.distance, r.snapped};
}

/// ^A_B M from Euler angles, the matrix form of quaternion_from_euler.
template <typename T>
[[nodiscard]] Matrix3<T> matrix_from_euler(const Vector3<T>& angles, EulerSequence sequence, EulerFrame frame) {
  return matrix_from_quaternion(quaternion_from_euler(angles, sequence, frame));
}

}  // namespace quatframe
