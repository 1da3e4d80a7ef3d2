// quatframe representations: rotation matrix ↔ quaternion (the seed's ③, ④).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/LU>

#include "tolerance.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

/// ^A_B M from ^A_B q = [q1, q2, q3, q4] by the seed's ③ (errata 1 applied):
///   [2q1²−1+2q2²   2(q2q3−q1q4)  2(q2q4+q1q3)]
///   [2(q2q3+q1q4)  2q1²−1+2q3²   2(q3q4−q1q2)]
///   [2(q2q4−q1q3)  2(q3q4+q1q2)  2q1²−1+2q4² ]
/// so that ^B v = ^A_B M · ^A v; its columns are A's axes written in B. q must be unit (not
/// checked); the diagonal uses 1 − 2(·) forms, equal for unit q and one rounding shorter.
template <typename T>
[[nodiscard]] Matrix3<T> matrix_from_quaternion(const Quaternion<T>& q) noexcept(detail::nothrow_scalar<T>) {
  const T& w = q.w();
  const T& x = q.x();
  const T& y = q.y();
  const T& z = q.z();
  const T x2 = x + x, y2 = y + y, z2 = z + z;
  const T xx = x * x2, yy = y * y2, zz = z * z2;
  const T xy = x * y2, xz = x * z2, yz = y * z2;
  const T wx = w * x2, wy = w * y2, wz = w * z2;
  Matrix3<T> m;
  // clang-format off
  m << T(1) - (yy + zz), xy - wz,           xz + wy,
       xy + wz,           T(1) - (xx + zz), yz - wx,
       xz - wy,           yz + wx,           T(1) - (xx + yy);
  // clang-format on
  return m;
}

/// Why m is not a rotation matrix (non_finite, not_orthonormal for max|mᵀm − I| > tol,
/// reflection for det m ≤ 0), or nothing when it is: check_rotation_matrix's test, without
/// throwing or building a message.
template <typename T>
[[nodiscard]] std::optional<ErrorCode> rotation_matrix_problem(
    const Matrix3<T>& m, const T& tol = default_tolerance<T>()) noexcept(std::is_floating_point_v<T>) {
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      if (!detail::is_finite(m(row, col))) return ErrorCode::non_finite;
    }
  }
  const T deviation = (m.transpose() * m - Matrix3<T>::Identity()).cwiseAbs().maxCoeff();
  if (!(deviation <= tol)) return ErrorCode::not_orthonormal;
  if (!(m.determinant() > T(0))) return ErrorCode::reflection;
  return std::nullopt;
}

/// Throws unless m is a rotation matrix: every entry finite (Error(non_finite)),
/// max|mᵀm − I| ≤ tol (Error(not_orthonormal), naming the deviation), det m > 0
/// (Error(reflection): an orthonormal matrix of determinant −1 is a mirror, such as the seed's
/// printed ④ matrix, errata 3).
template <typename T>
void check_rotation_matrix(const Matrix3<T>& m, const T& tol = default_tolerance<T>()) {
  const std::optional<ErrorCode> problem = rotation_matrix_problem(m, tol);
  if (!problem) return;
  if (*problem == ErrorCode::non_finite) {
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (!detail::is_finite(m(row, col))) {
          ::quatframe::detail::raise(ErrorCode::non_finite, "matrix entry (" + std::to_string(row + 1) + "," +
                                                                std::to_string(col + 1) + ") is NaN or infinite");
        }
      }
    }
  }
  if (*problem == ErrorCode::not_orthonormal) {
    const T deviation = (m.transpose() * m - Matrix3<T>::Identity()).cwiseAbs().maxCoeff();
    ::quatframe::detail::raise(ErrorCode::not_orthonormal,
                               "matrix is not orthonormal: max|MᵀM − I| = " + detail::str(deviation) + " (tolerance " +
                                   detail::str(tol) + ")");
  }
  ::quatframe::detail::raise(ErrorCode::reflection, "matrix has determinant " + detail::str(T(m.determinant())) +
                                                        ": a reflection, not a rotation");
}

/// Shepperd's method (J. Guidance and Control 1(3), 1978): the quaternion of a rotation matrix
/// m = ^A_B M, from the largest of w², x², y², z², so no square root is taken of a small
/// difference and the result stays exact near 180°. The hot path: validates nothing and does not
/// normalise — for an orthonormal m the result is unit to a few ε; sign free. One square root
/// and one division.
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_matrix_unchecked(const Matrix3<T>& m) noexcept(detail::nothrow_scalar<T>) {
  using std::sqrt;
  const T trace = m(0, 0) + m(1, 1) + m(2, 2);
  if (trace >= m(0, 0) && trace >= m(1, 1) && trace >= m(2, 2)) {
    const T r = sqrt(T(1) + trace);  // 2|w|
    const T k = T(0.5) / r;
    return Quaternion<T>(T(0.5) * r, (m(2, 1) - m(1, 2)) * k, (m(0, 2) - m(2, 0)) * k, (m(1, 0) - m(0, 1)) * k);
  }
  if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    const T r = sqrt(T(1) + m(0, 0) - m(1, 1) - m(2, 2));  // 2|x|
    const T k = T(0.5) / r;
    return Quaternion<T>((m(2, 1) - m(1, 2)) * k, T(0.5) * r, (m(0, 1) + m(1, 0)) * k, (m(0, 2) + m(2, 0)) * k);
  }
  if (m(1, 1) >= m(2, 2)) {
    const T r = sqrt(T(1) - m(0, 0) + m(1, 1) - m(2, 2));  // 2|y|
    const T k = T(0.5) / r;
    return Quaternion<T>((m(0, 2) - m(2, 0)) * k, (m(0, 1) + m(1, 0)) * k, T(0.5) * r, (m(1, 2) + m(2, 1)) * k);
  }
  const T r = sqrt(T(1) - m(0, 0) - m(1, 1) + m(2, 2));  // 2|z|
  const T k = T(0.5) / r;
  return Quaternion<T>((m(1, 0) - m(0, 1)) * k, (m(0, 2) + m(2, 0)) * k, (m(1, 2) + m(2, 1)) * k, T(0.5) * r);
}

namespace detail {
/// quaternion_from_matrix after the check: one rescale absorbs the rounding and any deviation
/// inside the tolerance (the largest component is ≥ 1/2 here, so no division by a small number).
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_valid_matrix(const Matrix3<T>& m) noexcept(detail::nothrow_scalar<T>) {
  const Quaternion<T> q = quaternion_from_matrix_unchecked(m);
  const T inverse_norm = T(1) / q.norm();  // a T, not an expression (automatic-differentiation scalars)
  return canonical(inverse_norm * q);
}
}  // namespace detail

/// ^A_B q from ^A_B M (the inverse of matrix_from_quaternion), canonical sign (w ≥ 0).
/// Validates m with check_rotation_matrix(m, tol) first and throws what it throws. An input
/// inside the tolerance but not exactly orthonormal gives the unit quaternion of Shepperd's
/// method, which differs from the nearest rotation by O(tol).
template <typename T>
[[nodiscard]] Quaternion<T> quaternion_from_matrix(const Matrix3<T>& m, const T& tol = default_tolerance<T>()) {
  check_rotation_matrix(m, tol);
  return detail::quaternion_from_valid_matrix(m);
}

}  // namespace quatframe
