// quatframe detail: the batch kernels' loops, for any scalar type and no instruction set in
// particular. The compiled batch component (src/batch/) inlines them into one function per
// instruction set it dispatches to; <quatframe/batch.hpp> uses them as they are for scalar types
// other than float and double. Nothing here depends on compiler flags.
#pragma once

#include <cstddef>

#include "../euler.hpp"
#include "../matrix.hpp"

namespace quatframe::detail {

/// Out-of-cache batches: above this many output bytes the compiled AoS kernels (AVX2, AVX-512)
/// write with non-temporal (streaming) stores, which skip the read-for-ownership of each output
/// cache line (docs/performance.md).
constexpr std::size_t streaming_bytes = std::size_t(8) << 20;

template <typename T>
EIGEN_ALWAYS_INLINE void rotate_aos(const Matrix3<T>& m, const T* in_xyz, T* out_xyz, std::size_t begin,
                                    std::size_t end) noexcept {
  const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0),
          m21 = m(2, 1), m22 = m(2, 2);
  for (std::size_t i = begin; i < end; ++i) {
    const T x = in_xyz[3 * i], y = in_xyz[3 * i + 1], z = in_xyz[3 * i + 2];
    out_xyz[3 * i] = m00 * x + m01 * y + m02 * z;
    out_xyz[3 * i + 1] = m10 * x + m11 * y + m12 * z;
    out_xyz[3 * i + 2] = m20 * x + m21 * y + m22 * z;
  }
}

template <typename T>
EIGEN_ALWAYS_INLINE void rotate_soa(const Matrix3<T>& m, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                                    std::size_t n) noexcept {
  const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0),
          m21 = m(2, 1), m22 = m(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const T a = x[i], b = y[i], c = z[i];
    ox[i] = m00 * a + m01 * b + m02 * c;
    oy[i] = m10 * a + m11 * b + m12 * c;
    oz[i] = m20 * a + m21 * b + m22 * c;
  }
}

/// q[i] ⊗ in[i] ⊗ q[i]* for i in [begin, end): v + 2w(u × v) + 2u × (u × v).
template <typename T>
EIGEN_ALWAYS_INLINE void rotate_each_aos(const T* q_wxyz, const T* in_xyz, T* out_xyz, std::size_t begin,
                                         std::size_t end) noexcept {
  for (std::size_t i = begin; i < end; ++i) {
    const T w = q_wxyz[4 * i], ux = q_wxyz[4 * i + 1], uy = q_wxyz[4 * i + 2], uz = q_wxyz[4 * i + 3];
    const T x = in_xyz[3 * i], y = in_xyz[3 * i + 1], z = in_xyz[3 * i + 2];
    // The scalar transform()'s operations in its order, so that a baseline batch is bit for bit
    // the scalar result: c = u × v, d = u × c, v + 2 (c w + d).
    const T cx = uy * z - uz * y, cy = uz * x - ux * z, cz = ux * y - uy * x;
    const T dx = uy * cz - uz * cy, dy = uz * cx - ux * cz, dz = ux * cy - uy * cx;
    out_xyz[3 * i] = x + (cx * w + dx) * T(2);
    out_xyz[3 * i + 1] = y + (cy * w + dy) * T(2);
    out_xyz[3 * i + 2] = z + (cz * w + dz) * T(2);
  }
}

/// The atan2 of a block one at a time (libm's, or the scalar type's own found by ADL).
struct OneByOneAtan2 {
  template <std::size_t N, typename T>
  static EIGEN_ALWAYS_INLINE void run(const T* y, const T* x, T* out) noexcept {
    atan2_n<N>(y, x, out);
  }
};

/// Euler angles of n quaternions in blocks of 64 bytes whose 3 × block atan2 go to `Atan2::run`
/// together (SIMD registers in the compiled component), the tail one at a time.
template <typename Atan2, typename T, typename Plan>
EIGEN_ALWAYS_INLINE void euler_blocks(const T* q_wxyz, T* angles, std::size_t n, const Plan& plan, bool* gimbal_lock,
                                      const T& lock_tolerance) noexcept {
  constexpr std::size_t block = 64 / sizeof(T) > 0 ? 64 / sizeof(T) : 1;
  std::size_t i = 0;
  for (; i + block <= n; i += block) {
    T y[3 * block], x[3 * block], half[3 * block];
    for (std::size_t e = 0; e < block; ++e) {
      const T* q = q_wxyz + 4 * (i + e);
      T ye[3], xe[3];
      euler_half_angles(q[0], q[1], q[2], q[3], plan, ye, xe);
      for (std::size_t m = 0; m < 3; ++m) y[3 * e + m] = ye[m], x[3 * e + m] = xe[m];
    }
    Atan2::template run<3 * block>(y, x, half);
    for (std::size_t e = 0; e < block; ++e) {
      const T he[3] = {half[3 * e], half[3 * e + 1], half[3 * e + 2]};
      const bool lock = euler_finish(plan, x[3 * e + 2], y[3 * e + 2], he, lock_tolerance, angles + 3 * (i + e)).lock;
      if (gimbal_lock != nullptr) gimbal_lock[i + e] = lock;
    }
  }
  for (; i < n; ++i) {
    const T* q = q_wxyz + 4 * i;
    const bool lock = euler_one(q[0], q[1], q[2], q[3], plan, lock_tolerance, angles + 3 * i).lock;
    if (gimbal_lock != nullptr) gimbal_lock[i] = lock;
  }
}

template <typename T>
EIGEN_ALWAYS_INLINE void compose_plain(const T* a_wxyz, const T* b_wxyz, T* out_wxyz, std::size_t begin,
                                       std::size_t n) noexcept {
  for (std::size_t i = begin; i < n; ++i) {
    const Quaternion<T> a(a_wxyz[4 * i], a_wxyz[4 * i + 1], a_wxyz[4 * i + 2], a_wxyz[4 * i + 3]);
    const Quaternion<T> b(b_wxyz[4 * i], b_wxyz[4 * i + 1], b_wxyz[4 * i + 2], b_wxyz[4 * i + 3]);
    const Quaternion<T> c = a * b;
    out_wxyz[4 * i] = c.w();
    out_wxyz[4 * i + 1] = c.x();
    out_wxyz[4 * i + 2] = c.y();
    out_wxyz[4 * i + 3] = c.z();
  }
}

template <typename T>
EIGEN_ALWAYS_INLINE void matrices_plain(const T* q_wxyz, T* m_rows, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3<T> m =
        matrix_from_quaternion(Quaternion<T>(q_wxyz[4 * i], q_wxyz[4 * i + 1], q_wxyz[4 * i + 2], q_wxyz[4 * i + 3]));
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(m_rows + 9 * i) = m;
  }
}

template <typename T>
EIGEN_ALWAYS_INLINE void quaternions_from_matrices_plain(const T* m_rows, T* q_wxyz, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>> m(m_rows + 9 * i);
    const Quaternion<T> q = quaternion_from_matrix_unchecked(Matrix3<T>(m));
    q_wxyz[4 * i] = q.w();
    q_wxyz[4 * i + 1] = q.x();
    q_wxyz[4 * i + 2] = q.y();
    q_wxyz[4 * i + 3] = q.z();
  }
}

template <typename T>
EIGEN_ALWAYS_INLINE void quaternions_from_euler_plain(const T* angles, T* q_wxyz, std::size_t n, EulerSequence sequence,
                                                      EulerFrame frame) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Quaternion<T> q = quaternion_from_euler_unchecked(angles + 3 * i, sequence, frame);
    q_wxyz[4 * i] = q.w();
    q_wxyz[4 * i + 1] = q.x();
    q_wxyz[4 * i + 2] = q.y();
    q_wxyz[4 * i + 3] = q.z();
  }
}

}  // namespace quatframe::detail
