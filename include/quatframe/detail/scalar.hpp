// quatframe internals: scalar helpers that also work for autodiff scalars.
#pragma once

#include <math.h>  // glibc's sincos (a GNU extension, declared with _GNU_SOURCE)
#include <charconv>
#include <cmath>
#include <cstdio>   // snprintf, where to_chars is missing
#include <cstdlib>  // strtod, the same
#include <limits>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "../error.hpp"

namespace quatframe::detail {

/// a × b of two 3-vectors, written out: Eigen's cross() needs its Geometry module, which brings
/// SVD into the translation unit (core.hpp stays without it).
template <typename T>
[[nodiscard]] Eigen::Matrix<T, 3, 1> cross(const Eigen::Matrix<T, 3, 1>& a, const Eigen::Matrix<T, 3, 1>& b) {
  return Eigen::Matrix<T, 3, 1>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                                a.x() * b.y() - a.y() * b.x());
}

/// True for the scalar types whose arithmetic cannot throw (the built-in floating types): the
/// functions that validate nothing are noexcept(nothrow_scalar<T>). An automatic-differentiation
/// scalar may allocate (AutoDiffScalar with dynamic derivatives), so it gets no promise.
template <typename T>
inline constexpr bool nothrow_scalar = std::is_floating_point_v<T>;

template <typename T, typename = void>
struct has_value_member : std::false_type {};
template <typename T>
struct has_value_member<T, std::void_t<decltype(std::declval<const T&>().value())>> : std::true_type {};
template <typename T, typename = void>
struct has_a_member : std::false_type {};
template <typename T>
struct has_a_member<T, std::void_t<decltype(std::declval<const T&>().a)>> : std::true_type {};

/// The plain value of a scalar, for messages: itself, Eigen AutoDiffScalar's value(), ceres Jet's a.
template <typename T>
[[nodiscard]] long double plain_value(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<long double>(x);
  } else if constexpr (has_value_member<T>::value) {
    return plain_value(x.value());
  } else if constexpr (has_a_member<T>::value) {
    return plain_value(x.a);
  } else {
    return static_cast<long double>(x);
  }
}

/// The floating-point type underneath T: T itself for float, double and long double; the value
/// type of Eigen's AutoDiffScalar (value()) and of ceres' Jet (a).
template <typename T, typename = void>
struct base_real {
  using type = double;
};
template <typename T>
struct base_real<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  using type = T;
};
template <typename T>
struct base_real<T, std::enable_if_t<!std::is_floating_point_v<T> && has_value_member<T>::value>> {
  using type = typename base_real<std::decay_t<decltype(std::declval<const T&>().value())>>::type;
};
template <typename T>
struct base_real<
    T, std::enable_if_t<!std::is_floating_point_v<T> && !has_value_member<T>::value && has_a_member<T>::value>> {
  using type = typename base_real<std::decay_t<decltype(std::declval<const T&>().a)>>::type;
};
template <typename T>
using base_real_t = typename base_real<T>::type;

/// The machine epsilon of base_real_t<T>.
template <typename T>
constexpr long double base_epsilon() {
  return static_cast<long double>(std::numeric_limits<base_real_t<T>>::epsilon());
}

/// A long double constant as a T (rounded once to the underlying floating-point type).
template <typename T>
[[nodiscard]] T constant(long double c) {
  return T(static_cast<base_real_t<T>>(c));
}

/// True when x is neither NaN nor infinite (generic: inf − inf and NaN compare unequal).
/// sin x and cos x in one call where the C library has sincos (glibc: double, float, long
/// double), else std::sin and std::cos (or the T's own, found by argument-dependent lookup). The
/// compiler merges a sin and a cos of one x by itself only sometimes (not inside a switch of
/// inlined cases, measured: 2× slower there).
template <typename T>
inline void sin_cos(const T& x, T& s, T& c) {
#if defined(__GLIBC__) && defined(_GNU_SOURCE)
  if constexpr (std::is_same_v<T, double>) {
    ::sincos(x, &s, &c);
    return;
  } else if constexpr (std::is_same_v<T, float>) {
    ::sincosf(x, &s, &c);
    return;
  } else if constexpr (std::is_same_v<T, long double>) {
    ::sincosl(x, &s, &c);
    return;
  }
#endif
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

template <typename T>
[[nodiscard]] bool is_finite(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return std::isfinite(x);
  } else {
    return std::isfinite(plain_value(x));
  }
}

// libc++ before 17 (Emscripten 3.1's, used for the converter page) has no floating-point
// to_chars or from_chars.
#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 170000
#define QUATFRAME_NO_FLOAT_CHARCONV 1
#endif

/// The shortest text that reads back as v, written at `first` (room for 32 characters); returns
/// its end. std::to_chars, or the shortest "%.*g" that reads back where there is none.
inline char* shortest_chars(char* first, char* last, double v) {
#ifdef QUATFRAME_NO_FLOAT_CHARCONV
  int n = 0;
  for (int precision = 1; precision <= 17; ++precision) {
    n = std::snprintf(first, static_cast<std::size_t>(last - first), "%.*g", precision, v);
    if (v != v || std::strtod(first, nullptr) == v) break;  // NaN: any precision; else the first that reads back
  }
  return first + n;
#else
  return std::to_chars(first, last, v).ptr;
#endif
}

/// The shortest text that reads back as the same double (v rounded to double).
[[nodiscard]] inline std::string format_number(long double v) {
  char buf[64];
  return std::string(buf, shortest_chars(buf, buf + sizeof buf, static_cast<double>(v)));
}

template <typename T>
[[nodiscard]] std::string str(const T& x) {
  return format_number(plain_value(x));
}

/// Throws Error(non_finite) naming `what` when any of the values is NaN or infinite.
/// Every coefficient of v finite.
template <typename Derived>
[[nodiscard]] bool all_finite(const Eigen::MatrixBase<Derived>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!is_finite(v.derived().coeff(i))) return false;
  }
  return true;
}

template <typename T, typename... Rest>
void require_finite(const char* what, const T& first, const Rest&... rest) {
  if (!(is_finite(first) && (is_finite(rest) && ...))) {
    ::quatframe::detail::raise(ErrorCode::non_finite, std::string(what) + " contains NaN or infinity");
  }
}

}  // namespace quatframe::detail
