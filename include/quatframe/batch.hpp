// quatframe batch: many vectors or rotations at once, over contiguous memory. Hot paths: nothing
// is validated (the rotations must be unit), nothing allocates, nothing throws.
//
// Layouts: array of structures (AoS) `x0 y0 z0 x1 y1 z1 …`, quaternions `w0 x0 y0 z0 w1 …`
// (scalar first, as everywhere in quatframe); structure of arrays (SoA) as separate x, y, z arrays.
#pragma once

#include <cstddef>

#include "euler.hpp"
#include "matrix.hpp"

namespace quatframe {

/// out[i] = ^A_B q · in[i] for n AoS vectors (coordinates in A → in B), through the matrix of q,
/// computed once. `in` and `out` may be the same array.
template <typename T>
void transform_vectors(const Quaternion<T>& q_A_B, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
  const Matrix3<T> m = matrix_from_quaternion(q_A_B);
  const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0),
          m21 = m(2, 1), m22 = m(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const T x = in_xyz[3 * i], y = in_xyz[3 * i + 1], z = in_xyz[3 * i + 2];
    out_xyz[3 * i] = m00 * x + m01 * y + m02 * z;
    out_xyz[3 * i + 1] = m10 * x + m11 * y + m12 * z;
    out_xyz[3 * i + 2] = m20 * x + m21 * y + m22 * z;
  }
}

/// The same for SoA vectors: (x[i], y[i], z[i]) → (ox[i], oy[i], oz[i]).
template <typename T>
void transform_vectors(const Quaternion<T>& q_A_B, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                       std::size_t n) noexcept {
  const Matrix3<T> m = matrix_from_quaternion(q_A_B);
  const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0),
          m21 = m(2, 1), m22 = m(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const T a = x[i], b = y[i], c = z[i];
    ox[i] = m00 * a + m01 * b + m02 * c;
    oy[i] = m10 * a + m11 * b + m12 * c;
    oz[i] = m20 * a + m21 * b + m22 * c;
  }
}

/// out[i] = q[i] ⊗ in[i] ⊗ q[i]* for n AoS vectors, each with its own unit quaternion (`q_wxyz`
/// holds 4n scalars, scalar first): v + 2w(u × v) + 2u × (u × v).
template <typename T>
void transform_vectors(const T* q_wxyz, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const T w = q_wxyz[4 * i], ux = q_wxyz[4 * i + 1], uy = q_wxyz[4 * i + 2], uz = q_wxyz[4 * i + 3];
    const T x = in_xyz[3 * i], y = in_xyz[3 * i + 1], z = in_xyz[3 * i + 2];
    const T tx = T(2) * (uy * z - uz * y), ty = T(2) * (uz * x - ux * z), tz = T(2) * (ux * y - uy * x);
    out_xyz[3 * i] = x + w * tx + (uy * tz - uz * ty);
    out_xyz[3 * i + 1] = y + w * ty + (uz * tx - ux * tz);
    out_xyz[3 * i + 2] = z + w * tz + (ux * ty - uy * tx);
  }
}

/// Euler angles (3n, in sequence order) of n unit quaternions ^A_B q (4n, scalar first); see
/// euler_from_quaternion for the ranges and the gimbal-lock rule. `gimbal_lock` (n flags) may be null.
template <typename T>
void euler_from_quaternions(const T* q_wxyz, T* angles, std::size_t n, EulerSequence sequence, EulerFrame frame,
                            bool* gimbal_lock = nullptr) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Quaternion<T> q(q_wxyz[4 * i], q_wxyz[4 * i + 1], q_wxyz[4 * i + 2], q_wxyz[4 * i + 3]);
    const EulerAngles<T> e = euler_from_quaternion(q, sequence, frame);
    angles[3 * i] = e.angles(0);
    angles[3 * i + 1] = e.angles(1);
    angles[3 * i + 2] = e.angles(2);
    if (gimbal_lock != nullptr) gimbal_lock[i] = e.gimbal_lock;
  }
}

/// Frame quaternions (4n, scalar first) of n sets of Euler angles (3n); see quaternion_from_euler.
/// Angles must be finite (not checked).
template <typename T>
void quaternions_from_euler(const T* angles, T* q_wxyz, std::size_t n, EulerSequence sequence,
                            EulerFrame frame) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Quaternion<T> q = detail::quaternion_from_euler_unchecked(angles + 3 * i, sequence, frame);
    q_wxyz[4 * i] = q.w();
    q_wxyz[4 * i + 1] = q.x();
    q_wxyz[4 * i + 2] = q.y();
    q_wxyz[4 * i + 3] = q.z();
  }
}

}  // namespace quatframe
