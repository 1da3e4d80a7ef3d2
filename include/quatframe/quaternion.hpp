// quatframe algebra: the quaternion, scalar first, with the seed's Hamilton product.
// Nothing in this file knows about frames or rotations; see frame_rotation.hpp for those.
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "detail/scalar.hpp"
#include "error.hpp"

namespace quatframe {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vector4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

namespace detail {
/// ‖v‖ without overflow or underflow: the plain √(v·v) when squaring the largest component can
/// neither overflow nor go subnormal (about 1e-150 to 1e150 in double), else scaled by it first,
/// so that components of 1e-161 or 1e231 keep full precision.
template <typename T, int N>
[[nodiscard]] T safe_norm(const Eigen::Matrix<T, N, 1>& v) {
  using std::sqrt;
  using Real = typename Eigen::NumTraits<T>::Real;
  static const Real lo = Real(4) * sqrt((std::numeric_limits<Real>::min)() / Eigen::NumTraits<Real>::epsilon());
  static const Real hi = sqrt(Eigen::NumTraits<Real>::highest()) / Real(4);
  const T largest = v.cwiseAbs().maxCoeff();
  if (largest == T(0)) return T(0);
  if (largest > T(lo) && largest < T(hi)) return sqrt(v.squaredNorm());
  const Eigen::Matrix<T, N, 1> scaled = v / largest;
  return largest * sqrt(scaled.squaredNorm());
}

/// safe_norm kept out of line, for the rare branch of a hot function (so that its code does not
/// weigh on the caller's inlining and registers).
template <typename T, int N>
[[nodiscard]] EIGEN_DONT_INLINE T safe_norm_out_of_line(const Eigen::Matrix<T, N, 1>& v) {
  return safe_norm(v);
}

/// Whether a sum of squares s can be square-rooted as it is: it neither overflowed nor lost more
/// than ε relatively to underflowed terms (s > min/ε). Otherwise safe_norm rescales.
template <typename T>
[[nodiscard]] bool plain_square_sum(const T& s) {
  using Real = base_real_t<T>;
  return s > T((std::numeric_limits<Real>::min)() / std::numeric_limits<Real>::epsilon()) &&
         s <= T((std::numeric_limits<Real>::max)());
}
}  // namespace detail

/// A quaternion q = w + x·i + y·j + z·k, stored and written scalar first: (w, x, y, z) =
/// (q1, q2, q3, q4) in the seed. Any value, not only unit ones; the default is the identity.
template <typename T>
class Quaternion {
 public:
  using Scalar = T;

  Quaternion() noexcept(detail::nothrow_scalar<T>) : w_(1), x_(0), y_(0), z_(0) {}
  Quaternion(T w, T x, T y, T z) noexcept(detail::nothrow_scalar<T>) : w_(w), x_(x), y_(y), z_(z) {}
  /// (w, v): scalar part w, vector part v.
  Quaternion(T w, const Vector3<T>& v) noexcept(detail::nothrow_scalar<T>) : w_(w), x_(v.x()), y_(v.y()), z_(v.z()) {}

  [[nodiscard]] static Quaternion identity() noexcept(detail::nothrow_scalar<T>) { return Quaternion(); }
  /// The pure quaternion (0, v) that stands for a 3-vector in q ⊗ (0, v) ⊗ q*.
  [[nodiscard]] static Quaternion pure(const Vector3<T>& v) noexcept(detail::nothrow_scalar<T>) {
    return Quaternion(T(0), v);
  }
  /// From the four coefficients in the order (w, x, y, z).
  [[nodiscard]] static Quaternion from_wxyz(const Vector4<T>& wxyz) noexcept(detail::nothrow_scalar<T>) {
    return Quaternion(wxyz(0), wxyz(1), wxyz(2), wxyz(3));
  }

  [[nodiscard]] const T& w() const noexcept(detail::nothrow_scalar<T>) { return w_; }
  [[nodiscard]] const T& x() const noexcept(detail::nothrow_scalar<T>) { return x_; }
  [[nodiscard]] const T& y() const noexcept(detail::nothrow_scalar<T>) { return y_; }
  [[nodiscard]] const T& z() const noexcept(detail::nothrow_scalar<T>) { return z_; }
  T& w() noexcept(detail::nothrow_scalar<T>) { return w_; }
  T& x() noexcept(detail::nothrow_scalar<T>) { return x_; }
  T& y() noexcept(detail::nothrow_scalar<T>) { return y_; }
  T& z() noexcept(detail::nothrow_scalar<T>) { return z_; }

  /// The vector part (x, y, z).
  [[nodiscard]] Vector3<T> vec() const noexcept(detail::nothrow_scalar<T>) { return Vector3<T>(x_, y_, z_); }
  /// The four coefficients in the order (w, x, y, z).
  [[nodiscard]] Vector4<T> wxyz() const noexcept(detail::nothrow_scalar<T>) { return Vector4<T>(w_, x_, y_, z_); }

  [[nodiscard]] T squared_norm() const noexcept(detail::nothrow_scalar<T>) {
    return w_ * w_ + x_ * x_ + y_ * y_ + z_ * z_;
  }
  /// ‖q‖ without overflow or underflow: the plain √(q·q) when the sum of squares is in range
  /// (one compare), else scaled by the largest |component| first, so that ‖(1e200, 0, 0, 1e200)‖
  /// is 1.41e200 and ‖(1e-200, …)‖ is not 0. NaN for a NaN, ∞ for an infinity.
  [[nodiscard]] T norm() const noexcept(detail::nothrow_scalar<T>) {
    using std::sqrt;
    const T n2 = squared_norm();
    if (detail::plain_square_sum(n2)) return sqrt(n2);
    return norm_rescaled(n2);
  }

  /// q* = (w, −x, −y, −z).
  [[nodiscard]] Quaternion conjugate() const noexcept(detail::nothrow_scalar<T>) {
    return Quaternion(w_, -x_, -y_, -z_);
  }

  /// q⁻¹ = q* / ‖q‖². Throws Error(zero_norm) for a zero quaternion, Error(non_finite) for NaN/Inf,
  /// Error(out_of_range) when ‖q‖ is so small (below ≈ 1/DBL_MAX) that 1/‖q‖ overflows. Any other
  /// finite q works, ‖q‖² out of range or not (q is then scaled by its largest |component| first).
  [[nodiscard]] Quaternion inverse() const {
    const T n2 = squared_norm();
    if (detail::plain_square_sum(n2)) return Quaternion(w_ / n2, -x_ / n2, -y_ / n2, -z_ / n2);
    return inverse_rescaled();
  }

  /// q / ‖q‖. Throws Error(zero_norm) for a zero quaternion, Error(non_finite) for NaN/Inf; any
  /// other q works, however large or small (scaled by its largest |component| first when ‖q‖²
  /// would overflow or underflow; the common case costs one compare more).
  [[nodiscard]] Quaternion normalized() const {
    using std::sqrt;
    const T n2 = squared_norm();
    if (detail::plain_square_sum(n2)) {
      const T n = sqrt(n2);
      return Quaternion(w_ / n, x_ / n, y_ / n, z_ / n);
    }
    return normalized_rescaled();
  }
  /// Normalises in place; throws as normalized().
  void normalize() { *this = normalized(); }

  template <typename U>
  [[nodiscard]] Quaternion<U> cast() const {
    return Quaternion<U>(static_cast<U>(w_), static_cast<U>(x_), static_cast<U>(y_), static_cast<U>(z_));
  }

  Quaternion operator-() const noexcept(detail::nothrow_scalar<T>) { return Quaternion(-w_, -x_, -y_, -z_); }
  Quaternion& operator+=(const Quaternion& o) noexcept(detail::nothrow_scalar<T>) {
    w_ += o.w_, x_ += o.x_, y_ += o.y_, z_ += o.z_;
    return *this;
  }
  Quaternion& operator-=(const Quaternion& o) noexcept(detail::nothrow_scalar<T>) {
    w_ -= o.w_, x_ -= o.x_, y_ -= o.y_, z_ -= o.z_;
    return *this;
  }

 private:
  // The rare paths, kept out of line so that the common one stays small enough to inline.
  EIGEN_DONT_INLINE T norm_rescaled(const T& n2) const {
    using std::sqrt;
    if (!detail::all_finite(wxyz())) return sqrt(n2);  // NaN, or ∞
    return detail::safe_norm(wxyz());
  }
  EIGEN_DONT_INLINE Quaternion normalized_rescaled() const {
    using std::sqrt;
    T largest;
    const Quaternion u = scaled_by_largest("quaternion to normalise", largest);
    const T n = sqrt(u.squared_norm());  // in [1, 2]
    return Quaternion(u.w_ / n, u.x_ / n, u.y_ / n, u.z_ / n);
  }
  EIGEN_DONT_INLINE Quaternion inverse_rescaled() const {
    T largest;
    const Quaternion u = scaled_by_largest("quaternion to invert", largest);
    const T u2 = u.squared_norm();  // in [1, 4]
    Quaternion r(u.w_ / u2 / largest, -u.x_ / u2 / largest, -u.y_ / u2 / largest, -u.z_ / u2 / largest);
    if (!detail::all_finite(r.wxyz())) {
      ::quatframe::detail::raise(ErrorCode::out_of_range, "quaternion to invert has norm " + detail::str(norm()) +
                                                              ": its inverse is out of the floating-point range");
    }
    return r;
  }

  /// q / max|component| (its largest |component| is 1), the maximum into `largest`, for the rare
  /// q whose squared norm is out of range. Throws Error(non_finite) for NaN/Inf, Error(zero_norm) for 0.
  [[nodiscard]] Quaternion scaled_by_largest(const char* what, T& largest) const {
    detail::require_finite(what, w_, x_, y_, z_);
    largest = wxyz().cwiseAbs().maxCoeff();
    if (!(largest > T(0))) {
      ::quatframe::detail::raise(ErrorCode::zero_norm,
                                 std::string(what) + " is zero: it has no inverse and no direction");
    }
    return Quaternion(w_ / largest, x_ / largest, y_ / largest, z_ / largest);
  }

  T w_, x_, y_, z_;
};

/// The Hamilton product a ⊗ b, exactly as printed in the seed (a = [a1..a4], b = [b1..b4]):
/// [a1b1 − a2b2 − a3b3 − a4b4, a1b2 + a2b1 + a3b4 − a4b3, a1b3 − a2b4 + a3b1 + a4b2,
///  a1b4 + a2b3 − a3b2 + a4b1]. Not commutative; i·j = k.
template <typename T>
[[nodiscard]] Quaternion<T> operator*(const Quaternion<T>& a,
                                      const Quaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return Quaternion<T>(a.w() * b.w() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z(),
                       a.w() * b.x() + a.x() * b.w() + a.y() * b.z() - a.z() * b.y(),
                       a.w() * b.y() - a.x() * b.z() + a.y() * b.w() + a.z() * b.x(),
                       a.w() * b.z() + a.x() * b.y() - a.y() * b.x() + a.z() * b.w());
}

template <typename T>
[[nodiscard]] Quaternion<T> operator+(Quaternion<T> a, const Quaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return a += b;
}
template <typename T>
[[nodiscard]] Quaternion<T> operator-(Quaternion<T> a, const Quaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return a -= b;
}
template <typename T>
[[nodiscard]] Quaternion<T> operator*(const T& s, const Quaternion<T>& q) noexcept(detail::nothrow_scalar<T>) {
  return Quaternion<T>(s * q.w(), s * q.x(), s * q.y(), s * q.z());
}
template <typename T>
[[nodiscard]] Quaternion<T> operator*(const Quaternion<T>& q, const T& s) noexcept(detail::nothrow_scalar<T>) {
  return s * q;
}

/// Exact coefficient-wise equality (use is_approx for tolerances).
template <typename T>
bool operator==(const Quaternion<T>& a, const Quaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return a.w() == b.w() && a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}
template <typename T>
bool operator!=(const Quaternion<T>& a, const Quaternion<T>& b) noexcept(detail::nothrow_scalar<T>) {
  return !(a == b);
}

namespace detail {
/// ‖v‖: the plain square root of v·v where that is exact to rounding, else safe_norm.
template <typename T, int N>
[[nodiscard]] T fast_norm(const Eigen::Matrix<T, N, 1>& v) {
  using std::sqrt;
  const T s = v.squaredNorm();
  return plain_square_sum(s) ? sqrt(s) : safe_norm(v);
}

/// v/‖v‖ for a non-zero v, accurate even when ‖v‖ itself would be subnormal (v is first scaled by
/// its largest component, so the division never uses an imprecise tiny norm).
template <typename T, int N>
[[nodiscard]] Eigen::Matrix<T, N, 1> unit_direction(const Eigen::Matrix<T, N, 1>& v) {
  using std::sqrt;
  const Eigen::Matrix<T, N, 1> scaled = v / v.cwiseAbs().maxCoeff();
  return scaled / sqrt(scaled.squaredNorm());
}

/// sin(t)/t from t and sin t, accurate at and near t = 0 (Taylor series below t² ≤ √ε, where its
/// error is < ε²), for callers that have sin t already (from sin_cos, with cos t).
template <typename T>
[[nodiscard]] T sinc_given(const T& t, const T& sin_t) {
  using std::sqrt;
  const T t2 = t * t;
  if (t2 <= constant<T>(sqrt(base_epsilon<T>()))) {
    return T(1) - t2 / T(6) + t2 * t2 / T(120);
  }
  return sin_t / t;
}

/// sin(t)/t, accurate at and near t = 0 (see sinc_given).
template <typename T>
[[nodiscard]] T sinc(const T& t) {
  using std::sin;
  return sinc_given(t, T(sin(t)));
}
}  // namespace detail

/// The quaternion exponential exp(w, v) = e^w · (cos‖v‖, sin‖v‖ · v/‖v‖); exact at v = 0.
template <typename T>
[[nodiscard]] Quaternion<T> exp(const Quaternion<T>& q) {
  using std::cos;
  using std::exp;
  using std::sin;
  const Vector3<T> v = q.vec();
  const T angle = detail::fast_norm(v);
  const T scale = exp(q.w());
  T sine, cosine;
  detail::sin_cos(angle, sine, cosine);
  return Quaternion<T>(scale * cosine, (scale * detail::sinc_given(angle, sine)) * v);
}

/// The principal quaternion logarithm log q = (ln‖q‖, atan2(‖v‖, w) · v/‖v‖), whose vector part
/// has norm in [0, π]. Throws Error(zero_norm) for q = 0 and Error(non_finite) for NaN/Inf.
/// A negative real q has no defined direction; its log takes the x axis: log(−1) = (0, π, 0, 0).
/// Exact over the whole double range: ‖q‖ and ‖v‖ are rescaled when their squares would
/// underflow or overflow (log of (1e-200, 0, 0, 0) is ln 1e-200, not an error).
template <typename T>
[[nodiscard]] Quaternion<T> log(const Quaternion<T>& q) {
  using std::atan2;
  using std::log;
  detail::require_finite("quaternion for log", q.w(), q.x(), q.y(), q.z());
  const T n2 = q.squared_norm();
  T log_norm;
  if (detail::plain_square_sum(n2)) {
    log_norm = log(n2) / T(2);
  } else {
    const T n = detail::safe_norm(q.wxyz());
    if (!(n > T(0))) {
      ::quatframe::detail::raise(ErrorCode::zero_norm, "quaternion for log is zero: log 0 is undefined");
    }
    log_norm = log(n);
  }
  const Vector3<T> v = q.vec();
  const T vn = detail::fast_norm(v);
  if (vn == T(0)) {
    if (q.w() < T(0)) {
      const T pi = detail::constant<T>(EIGEN_PI);
      return Quaternion<T>(log_norm, pi, T(0), T(0));
    }
    return Quaternion<T>(log_norm, T(0), T(0), T(0));
  }
  const T angle = atan2(vn, q.w());
  return Quaternion<T>(log_norm, (angle / vn) * v);
}

}  // namespace quatframe
