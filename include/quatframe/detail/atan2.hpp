// quatframe detail: atan2 for the Euler conversions. For double and float a header-only atan2 of
// libm's accuracy that is two to three times cheaper than libm's call (below); for any other
// scalar (long double, AutoDiff, Jet) the type's own atan2. The compiled batch component
// (src/batch/) sends whole blocks to SLEEF's SIMD atan2 instead.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <utility>

namespace quatframe::detail {

/// The rounding error of s = p + q (Knuth's two-sum, any order of magnitude): p + q = s + error exactly.
[[nodiscard]] EIGEN_ALWAYS_INLINE double two_sum_error(double p, double q, double s) noexcept {
  const double q_part = s - p;
  return (p - (s - q_part)) + (q - q_part);
}

/// atan2(y, x) of doubles to within 0.9 ulp (glibc's is within 0.52), every special case
/// (signed zeros, ±π, infinities, NaN) and the extremes of the range handed to std::atan2.
///
/// The method (Cephes' reduction of atan, written for atan2 with one division): with
/// a = |x|, b = |y| and t = b / a, the first octant is cut at t = tan(0.5) and t = 2:
///   t ≤ tan(0.5):     atan t = atan(b / a)
///   tan(0.5) < t < 2: atan t = π/4 + atan((b − a) / (b + a)), b − a exact (Sterbenz)
///   t ≥ 2:            atan t = π/2 − atan(a / b)
/// so the reduced argument u = num / den has |u| ≤ tan(0.5) = 0.5463, where atan u = u + u s P(s),
/// s = u², P of degree 12, fitted to relative error 2e-18 on s ≤ 0.2986 (least squares on
/// Chebyshev nodes in long double: scripts/fit_atan_polynomial.cpp prints these coefficients).
/// The division's rounding, and in the middle octant the rounding of b + a, are recovered
/// exactly (fma residual, two-sum) and added through atan's derivative, so u carries
/// about 106 bits; the octant's base (0, π/4, π/2, and π minus those for x < 0) is added in two
/// parts, and the result is rounded once. std::fma is exact by definition, so the function means
/// the same with or without an FMA unit (without one it is glibc's fma call, slower, not wronger).
/// Always inlined, like the batch loops, so no out-of-line copy built for one instruction set can
/// be linked in for another's caller.
[[nodiscard]] EIGEN_ALWAYS_INLINE double octant_atan2(double y, double x) noexcept {
  const double a = std::fabs(x), b = std::fabs(y);
  const double sum = b + a;
  // Zeros, subnormal pairs, NaN, infinities and sums near overflow: libm's rules, libm's call.
  if (!(sum >= 0x1p-1000 && sum <= 0x1p1000)) return std::atan2(y, x);
  const bool low = b <= 0.5463024898437905 * a;   // t ≤ tan(0.5)
  const bool high = b >= 2.0 * a;                 // t ≥ 2
  const double num = low ? b : high ? a : b - a;  // exact
  const double den = low ? a : high ? b : sum;
  // The rounding error of b + a (two-sum; zero outside the middle octant, where it is unused).
  const double den_error = (low || high) ? 0.0 : two_sum_error(b, a, sum);
  const double inverse = 1.0 / den;
  const double u = num * inverse;
  // u + c is the exact quotient (of b + a itself in the middle octant) to about 2^-106 relative:
  // the residual num − u·den is exact (fma).
  const double c = (std::fma(-u, den, num) - u * den_error) * inverse;
  const double s = u * u;
  // P(s) = c0 + s (c1 + s Q(s)): Q of degree 10 by Estrin's scheme (depth 4 instead of Horner's
  // 10; the call's latency is its cost), the last two steps by Horner's, whose rounding counts most.
  const double s2 = s * s, s4 = s2 * s2, s8 = s4 * s4;
  const double q01 = -0.142857142814384488315 + 0.111111109104347878926 * s,
               q23 = -0.0909090350632493192441 + 0.0769220725222753424133 * s;
  const double q45 = -0.066654377134644470003 + 0.0587180407859916181458 * s,
               q67 = -0.0519858049531048783974 + 0.0447843321567426028642 * s;
  const double q89 = -0.0345901140223698632738 + 0.0203004553391424802025 * s;
  const double q = (q01 + q23 * s2) + (q45 + q67 * s2) * s4 + (q89 + -0.0063960355973054901833 * s2) * s8;
  const double p = -0.333333333333331576366 + s * (0.199999999999538445285 + s * q);
  // atan(u + c) = u + u s P(s) + c / (1 + s) + O(c²), 1 / (1 + s) to within s³ < 0.027.
  const double tail = u * s * p + c * (1.0 - s + s * s);
  // The result is base + sign · atan(u + c), base and sign by octant and by the sign of x.
  const bool negative_x = std::signbit(x);
  double base_high = low ? 0.0 : high ? 1.5707963267948966 : 0.7853981633974483;
  double base_low = low ? 0.0 : high ? 6.123233995736766e-17 : 3.061616997868383e-17;
  double sign = high ? -1.0 : 1.0;
  if (negative_x) {
    base_high = 3.141592653589793 - base_high;  // exact: π's double minus 0, π/4's or π/2's
    base_low = 1.2246467991473532e-16 - base_low;
    sign = -sign;
  }
  return std::copysign(base_high + (sign * u + (sign * tail + base_low)), y);
}

/// atan2(y, x) of floats, correctly rounded but for near-ties (within 0.502 ulp): octant_atan2's
/// reduction in double, with P of degree 6 (relative error 5e-11, 0.001 of float's ulp; the same
/// script, 7 terms), rounded once to float.
[[nodiscard]] EIGEN_ALWAYS_INLINE float octant_atan2(float y, float x) noexcept {
  const double a = std::fabs(double(x)), b = std::fabs(double(y));
  const double sum = b + a;
  if (!(sum > 0.0 && sum <= 0x1p1000)) return std::atan2(y, x);  // zeros, NaN, infinities
  const bool low = b <= 0.5463024898437905 * a;
  const bool high = b >= 2.0 * a;
  const double u = (low ? b : high ? a : b - a) / (low ? a : high ? b : sum);
  const double s = u * u;
  const double s2 = s * s, s4 = s2 * s2;  // P(s) by Estrin's scheme, as for double
  const double p = (-0.333333320305616633299 + 0.19999888588015420566 * s) +
                   (-0.142824434112583236193 + 0.110648515763216831877 * s) * s2 +
                   ((-0.0873258027811763425089 + 0.0609756652403409495781 * s) + -0.0258677186586917630065 * s2) * s4;
  const double atan_u = u + u * s * p;
  double base = low ? 0.0 : high ? 1.5707963267948966 : 0.7853981633974483;
  double sign = high ? -1.0 : 1.0;
  if (std::signbit(x)) base = 3.141592653589793 - base, sign = -sign;
  return float(std::copysign(base + sign * atan_u, double(y)));
}

/// One atan2: octant_atan2 for double and float (the overloads above win over this template),
/// otherwise the scalar type's own atan2, found by argument-dependent lookup, or std::atan2.
template <typename T>
[[nodiscard]] EIGEN_ALWAYS_INLINE T atan2_one(const T& y, const T& x) {
  using std::atan2;
  return atan2(y, x);
}
[[nodiscard]] EIGEN_ALWAYS_INLINE double atan2_one(double y, double x) noexcept { return octant_atan2(y, x); }
[[nodiscard]] EIGEN_ALWAYS_INLINE float atan2_one(float y, float x) noexcept { return octant_atan2(y, x); }

/// atan2_n's body written out, so that the N independent atan2 overlap and stay in registers.
template <typename T, std::size_t... I>
EIGEN_ALWAYS_INLINE void atan2_unrolled(const T* y, const T* x, T* out, std::index_sequence<I...>) {
  ((out[I] = atan2_one(y[I], x[I])), ...);
}

/// out[i] = atan2(y[i], x[i]) for i < N, with std::atan2's special cases (signed zeros, ±π).
template <std::size_t N, typename T>
EIGEN_ALWAYS_INLINE void atan2_n(const T* y, const T* x, T* out) {
  if constexpr (N <= 4) {
    atan2_unrolled(y, x, out, std::make_index_sequence<N>());
  } else {
    for (std::size_t i = 0; i < N; ++i) out[i] = atan2_one(y[i], x[i]);
  }
}

}  // namespace quatframe::detail
