// The batch kernels as they were before the compiled, dispatched component (commit e0f51a8:
// header-only, their SIMD paths chosen by the compiler flags of the including translation unit),
// in namespace quatframe::v0, for the benchmark's old-versus-new table only. Not a public header.
#pragma once
#include <quatframe/euler.hpp>
// quatframe detail: several atan2 at once, in SIMD registers through SLEEF where it is there.

#include <cmath>
#include <cstddef>
#include <type_traits>

// QUATFRAME_HAVE_SLEEF is defined by the CMake target quatframe::quatframe when SLEEF
// (libsleef-dev) was found; it links libsleef. Without it every atan2 below is std::atan2.
#if defined(QUATFRAME_HAVE_SLEEF) && (defined(__x86_64__) || defined(_M_X64))
#include <immintrin.h>
#include <sleef.h>
#define QUATFRAME_SLEEF_X86 1
#endif

namespace quatframe::v0::detail {
using namespace quatframe::detail;

#if defined(QUATFRAME_SLEEF_X86)
// One SIMD register's worth of atan2 through SLEEF's 1-ulp ("u10") functions. The widths a
// compilation can use follow its target: AVX-512 (8 doubles / 16 floats), AVX2 with FMA
// (4 / 8), and always the SSE2 width (2 / 4), for which SLEEF chooses the best code at run
// time. Each load and store is unaligned; y, x, out may be any addresses.
template <typename T, int W>
struct SleefAtan2;

template <>
struct SleefAtan2<double, 2> {
  static void run(const double* y, const double* x, double* out) {
    _mm_storeu_pd(out, Sleef_atan2d2_u10(_mm_loadu_pd(y), _mm_loadu_pd(x)));
  }
};
template <>
struct SleefAtan2<float, 4> {
  static void run(const float* y, const float* x, float* out) {
    _mm_storeu_ps(out, Sleef_atan2f4_u10(_mm_loadu_ps(y), _mm_loadu_ps(x)));
  }
};
#if defined(__AVX2__) && defined(__FMA__)
#define QUATFRAME_SLEEF_AVX2 1
template <>
struct SleefAtan2<double, 4> {
  static void run(const double* y, const double* x, double* out) {
    _mm256_storeu_pd(out, Sleef_atan2d4_u10avx2(_mm256_loadu_pd(y), _mm256_loadu_pd(x)));
  }
};
template <>
struct SleefAtan2<float, 8> {
  static void run(const float* y, const float* x, float* out) {
    _mm256_storeu_ps(out, Sleef_atan2f8_u10avx2(_mm256_loadu_ps(y), _mm256_loadu_ps(x)));
  }
};
#endif
#if defined(__AVX512F__)
#define QUATFRAME_SLEEF_AVX512 1
template <>
struct SleefAtan2<double, 8> {
  static void run(const double* y, const double* x, double* out) {
    _mm512_storeu_pd(out, Sleef_atan2d8_u10avx512f(_mm512_loadu_pd(y), _mm512_loadu_pd(x)));
  }
};
template <>
struct SleefAtan2<float, 16> {
  static void run(const float* y, const float* x, float* out) {
    _mm512_storeu_ps(out, Sleef_atan2f16_u10avx512f(_mm512_loadu_ps(y), _mm512_loadu_ps(x)));
  }
};
#endif

/// The register width (lanes) used for N values of T: the narrowest one that holds N, else the
/// widest the compilation has.
template <typename T, std::size_t N>
constexpr int sleef_width() {
  constexpr int lanes128 = static_cast<int>(16 / sizeof(T));
#if defined(QUATFRAME_SLEEF_AVX512)
  constexpr int widest = 4 * lanes128;
#elif defined(QUATFRAME_SLEEF_AVX2)
  constexpr int widest = 2 * lanes128;
#else
  constexpr int widest = lanes128;
#endif
  int w = lanes128;
  while (w < widest && static_cast<std::size_t>(w) < N) w *= 2;
  return w;
}
#endif

/// out[i] = atan2(y[i], x[i]) for i < N, with std::atan2's special cases (signed zeros, ±π).
/// For double and float, N ≥ 8, with SLEEF: its vectorised atan2, at most 1 ulp from the true
/// value (std::atan2 of glibc: 0.5 ulp here), N values in ⌈N / width⌉ calls. Any other T (long
/// double, automatic-differentiation scalars) or without SLEEF: std::atan2 (or the T's own
/// atan2 found by argument-dependent lookup) for each.
template <std::size_t N, typename T>
inline void atan2_n(const T* y, const T* x, T* out) {
#if defined(QUATFRAME_SLEEF_X86)
  // A SLEEF call pays off for a batch's blocks only: one alone is latency-bound (≈ 45 ns here
  // for 2 to 8 lanes), and three libm atan2 in a loop overlap with the neighbouring iterations
  // (measured: 44 ns against SLEEF's 49 per double conversion, 30 against 45 in float), besides
  // being correctly rounded more often.
  if constexpr ((std::is_same_v<T, double> || std::is_same_v<T, float>) && N >= 8) {
    constexpr int w = sleef_width<T, N>();
    constexpr std::size_t full = N / w * w;
    for (std::size_t i = 0; i < full; i += w) SleefAtan2<T, w>::run(y + i, x + i, out + i);
    if constexpr (full < N) {  // the rest, padded with atan2(0, 1)
      T py[w] = {}, px[w] = {}, po[w];
      for (std::size_t i = full; i < N; ++i) py[i - full] = y[i], px[i - full] = x[i];
      for (std::size_t i = N - full; i < static_cast<std::size_t>(w); ++i) px[i] = T(1);
      SleefAtan2<T, w>::run(py, px, po);
      for (std::size_t i = full; i < N; ++i) out[i] = po[i - full];
    }
    return;
  }
#endif
  using std::atan2;
  for (std::size_t i = 0; i < N; ++i) out[i] = atan2(y[i], x[i]);
}

}  // namespace quatframe::v0::detail
// quatframe batch: many vectors or rotations at once, over contiguous memory. Hot paths: nothing
// is validated (the rotations must be unit), nothing allocates, nothing throws.
//
// Layouts: array of structures (AoS) `x0 y0 z0 x1 y1 z1 …`, quaternions `w0 x0 y0 z0 w1 …`
// (scalar first, as everywhere in quatframe); structure of arrays (SoA) as separate x, y, z arrays.

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include <quatframe/euler.hpp>
#include <quatframe/matrix.hpp>

namespace quatframe::v0 {

namespace detail {
using namespace quatframe::detail;

/// Out-of-cache batches: above this many output bytes the AoS kernels write with non-temporal
/// (streaming) stores, which skip the read-for-ownership of each output cache line; at N = 1e7
/// on this project's machine that lifted the one-rotation batch from 80 % of memcpy to above it
/// (docs/performance.md).
constexpr std::size_t streaming_bytes = std::size_t(8) << 20;

template <typename T>
void rotate_aos(const Matrix3<T>& m, const T* in_xyz, T* out_xyz, std::size_t begin, std::size_t end) noexcept {
  const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0),
          m21 = m(2, 1), m22 = m(2, 2);
  for (std::size_t i = begin; i < end; ++i) {
    const T x = in_xyz[3 * i], y = in_xyz[3 * i + 1], z = in_xyz[3 * i + 2];
    out_xyz[3 * i] = m00 * x + m01 * y + m02 * z;
    out_xyz[3 * i + 1] = m10 * x + m11 * y + m12 * z;
    out_xyz[3 * i + 2] = m20 * x + m21 * y + m22 * z;
  }
}

/// q[i] ⊗ in[i] ⊗ q[i]* for i in [begin, end): v + 2w(u × v) + 2u × (u × v).
template <typename T>
void rotate_each_aos(const T* q_wxyz, const T* in_xyz, T* out_xyz, std::size_t begin, std::size_t end) noexcept {
  for (std::size_t i = begin; i < end; ++i) {
    const T w = q_wxyz[4 * i], ux = q_wxyz[4 * i + 1], uy = q_wxyz[4 * i + 2], uz = q_wxyz[4 * i + 3];
    const T x = in_xyz[3 * i], y = in_xyz[3 * i + 1], z = in_xyz[3 * i + 2];
    const T tx = T(2) * (uy * z - uz * y), ty = T(2) * (uz * x - ux * z), tz = T(2) * (ux * y - uy * x);
    out_xyz[3 * i] = x + w * tx + (uy * tz - uz * ty);
    out_xyz[3 * i + 1] = y + w * ty + (uz * tx - ux * tz);
    out_xyz[3 * i + 2] = z + w * tz + (ux * ty - uy * tx);
  }
}

#if defined(__AVX__)
/// Vectors per 96-byte block: 4 double or 8 float 3-vectors, three 32-byte stores.
template <typename T>
constexpr std::size_t streaming_block = 96 / (3 * sizeof(T));

/// How many leading vectors to write plainly before out_xyz + 3·head is 32-byte aligned; n if it
/// never is (out_xyz not aligned to its scalar, or too short).
template <typename T>
std::size_t streaming_head(const T* out_xyz, std::size_t n) noexcept {
  const auto address = reinterpret_cast<std::uintptr_t>(out_xyz);
  if (address % sizeof(T) != 0) return n;
  std::size_t head = 0;
  while (head < n && (address + 3 * sizeof(T) * head) % 32 != 0) ++head;
  return head;
}

/// Streams one 96-byte block from an aligned buffer to a 32-byte aligned destination.
template <typename T>
void stream_block(T* dst, const T* buffer) noexcept {
  if constexpr (std::is_same_v<T, double>) {
    _mm256_stream_pd(dst, _mm256_load_pd(buffer));
    _mm256_stream_pd(dst + 4, _mm256_load_pd(buffer + 4));
    _mm256_stream_pd(dst + 8, _mm256_load_pd(buffer + 8));
  } else {
    static_assert(std::is_same_v<T, float>);
    _mm256_stream_ps(dst, _mm256_load_ps(buffer));
    _mm256_stream_ps(dst + 8, _mm256_load_ps(buffer + 8));
    _mm256_stream_ps(dst + 16, _mm256_load_ps(buffer + 16));
  }
}
#endif

}  // namespace detail

/// out[i] = ^A_B q · in[i] for n AoS vectors (coordinates in A → in B), through the matrix of q,
/// computed once. `in` and `out` may be the same array. With AVX, float or double, and more than
/// 8 MiB of output, the output is written with streaming stores (it would not stay in cache).
template <typename T>
void transform_vectors(const Quaternion<T>& q_A_B, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
  const Matrix3<T> m = matrix_from_quaternion(q_A_B);
#if defined(__AVX__)
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    const std::size_t head = detail::streaming_head(out_xyz, n);
    if (3 * sizeof(T) * n >= detail::streaming_bytes && head < n) {
      detail::rotate_aos(m, in_xyz, out_xyz, 0, head);
      const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2),
              m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
      constexpr std::size_t per_block = detail::streaming_block<T>;
      alignas(32) T buffer[3 * per_block];
      std::size_t i = head;
      for (; i + per_block <= n; i += per_block) {
        for (std::size_t k = 0; k < per_block; ++k) {
          const T x = in_xyz[3 * (i + k)], y = in_xyz[3 * (i + k) + 1], z = in_xyz[3 * (i + k) + 2];
          buffer[3 * k] = m00 * x + m01 * y + m02 * z;
          buffer[3 * k + 1] = m10 * x + m11 * y + m12 * z;
          buffer[3 * k + 2] = m20 * x + m21 * y + m22 * z;
        }
        detail::stream_block(out_xyz + 3 * i, buffer);
      }
      _mm_sfence();  // streaming stores are weakly ordered: make them visible before returning
      detail::rotate_aos(m, in_xyz, out_xyz, i, n);
      return;
    }
  }
#endif
  detail::rotate_aos(m, in_xyz, out_xyz, 0, n);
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
/// holds 4n scalars, scalar first): v + 2w(u × v) + 2u × (u × v). Streaming stores above 8 MiB of
/// output, as for one rotation.
template <typename T>
void transform_vectors(const T* q_wxyz, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
#if defined(__AVX__)
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    const std::size_t head = detail::streaming_head(out_xyz, n);
    if (3 * sizeof(T) * n >= detail::streaming_bytes && head < n) {
      detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, 0, head);
      constexpr std::size_t per_block = detail::streaming_block<T>;
      alignas(32) T buffer[3 * per_block];
      std::size_t i = head;
      for (; i + per_block <= n; i += per_block) {
        // The block's vectors into the buffer (its indices shifted so that vector i lands at 0).
        detail::rotate_each_aos(q_wxyz + 4 * i, in_xyz + 3 * i, buffer, 0, per_block);
        detail::stream_block(out_xyz + 3 * i, buffer);
      }
      _mm_sfence();
      detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, i, n);
      return;
    }
  }
#endif
  detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, 0, n);
}

/// Euler angles (3n, in sequence order) of n unit quaternions ^A_B q (4n, scalar first); see
/// euler_from_quaternion for the ranges and the gimbal-lock rule. `gimbal_lock` (n flags) may be
/// null; a flag is set when the middle angle is within `lock_tolerance` (radians) of its lock.
/// Blocks of 8 (double) or 16 (float) quaternions share their 3 × 8 or 3 × 16 atan2 calls,
/// which with SLEEF run in SIMD registers (detail::atan2_n; the tail goes one at a time). The
/// results are those of euler_from_quaternion on each quaternion to within an ulp: SLEEF's atan2
/// is within 1 ulp of the true angle, libm's (one at a time) within 0.5.
template <typename T>
void euler_from_quaternions(const T* q_wxyz, T* angles, std::size_t n, EulerSequence sequence, EulerFrame frame,
                            bool* gimbal_lock = nullptr, T lock_tolerance = gimbal_lock_tolerance<T>()) noexcept {
  const detail::EulerPlan plan(sequence, frame);
  constexpr std::size_t block = 64 / sizeof(T);
  std::size_t i = 0;
  for (; i + block <= n; i += block) {
    T y[3 * block], x[3 * block], half[3 * block];
    for (std::size_t e = 0; e < block; ++e) {
      const T* q = q_wxyz + 4 * (i + e);
      T ye[3], xe[3];
      detail::euler_half_angles(q[0], q[1], q[2], q[3], plan, ye, xe);
      for (int m = 0; m < 3; ++m) y[3 * e + m] = ye[m], x[3 * e + m] = xe[m];
    }
    detail::atan2_n<3 * block>(y, x, half);
    for (std::size_t e = 0; e < block; ++e) {
      const T he[3] = {half[3 * e], half[3 * e + 1], half[3 * e + 2]};
      const bool lock =
          detail::euler_finish(plan, x[3 * e + 2], y[3 * e + 2], he, lock_tolerance, angles + 3 * (i + e)).lock;
      if (gimbal_lock != nullptr) gimbal_lock[i + e] = lock;
    }
  }
  for (; i < n; ++i) {
    const T* q = q_wxyz + 4 * i;
    const bool lock = detail::euler_one(q[0], q[1], q[2], q[3], plan, lock_tolerance, angles + 3 * i).lock;
    if (gimbal_lock != nullptr) gimbal_lock[i] = lock;
  }
}

/// out[i] = a[i] ⊗ b[i] for n pairs of quaternions (4n each, scalar first): with a[i] = ^A_B q and
/// b[i] = ^B_C q, out[i] = ^A_C q. `out` may be `a` or `b`.
/// With AVX: one quaternion per 256-bit (double) or 128-bit (float) register, explicitly, because what GCC 12 makes
/// of the plain loop with AVX-512 (two quaternions per unaligned 512-bit access) runs at half
/// the memory bandwidth once the arrays leave the cache (measured at N = 1e6: 180 against
/// 400 million per second for 64-byte aligned arrays or 256-bit code).
template <typename T>
void compose_rotations(const T* a_wxyz, const T* b_wxyz, T* out_wxyz, std::size_t n) noexcept {
  std::size_t first = 0;
#if defined(__AVX__)
  if constexpr (std::is_same_v<T, double>) {
    // c = aw·b + ax·(−bx, bw, −bz, by) + ay·(−by, bz, bw, −bx) + az·(−bz, −by, bx, bw): the terms
    // in the order of operator*, each sign folded into the broadcast factor.
    const __m256d sx = _mm256_setr_pd(-1, 1, -1, 1), sy = _mm256_setr_pd(-1, 1, 1, -1),
                  sz = _mm256_setr_pd(-1, -1, 1, 1);
    for (; first < n; ++first) {
      const T* a = a_wxyz + 4 * first;
      const __m256d b = _mm256_loadu_pd(b_wxyz + 4 * first);
      const __m256d b_x = _mm256_permute_pd(b, 0x5);                 // bx bw bz by
      const __m256d b_y = _mm256_permute2f128_pd(b, b, 0x1);         // by bz bw bx
      const __m256d b_z = _mm256_permute_pd(b_y, 0x5);               // bz by bx bw
      const __m256d fw = _mm256_broadcast_sd(a), fx = _mm256_mul_pd(_mm256_broadcast_sd(a + 1), sx),
                    fy = _mm256_mul_pd(_mm256_broadcast_sd(a + 2), sy), fz = _mm256_mul_pd(_mm256_broadcast_sd(a + 3), sz);
#if defined(__FMA__)
      const __m256d c = _mm256_fmadd_pd(fz, b_z, _mm256_fmadd_pd(fy, b_y, _mm256_fmadd_pd(fx, b_x, _mm256_mul_pd(fw, b))));
#else
      const __m256d c = _mm256_add_pd(
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(fw, b), _mm256_mul_pd(fx, b_x)), _mm256_mul_pd(fy, b_y)),
          _mm256_mul_pd(fz, b_z));
#endif
      _mm256_storeu_pd(out_wxyz + 4 * first, c);
    }
  } else if constexpr (std::is_same_v<T, float>) {  // the same in one 128-bit register
    const __m128 sx = _mm_setr_ps(-1, 1, -1, 1), sy = _mm_setr_ps(-1, 1, 1, -1), sz = _mm_setr_ps(-1, -1, 1, 1);
    for (; first < n; ++first) {
      const T* a = a_wxyz + 4 * first;
      const __m128 b = _mm_loadu_ps(b_wxyz + 4 * first);
      const __m128 b_x = _mm_permute_ps(b, _MM_SHUFFLE(2, 3, 0, 1));  // bx bw bz by
      const __m128 b_y = _mm_permute_ps(b, _MM_SHUFFLE(1, 0, 3, 2));  // by bz bw bx
      const __m128 b_z = _mm_permute_ps(b, _MM_SHUFFLE(0, 1, 2, 3));  // bz by bx bw
      const __m128 fw = _mm_broadcast_ss(a), fx = _mm_mul_ps(_mm_broadcast_ss(a + 1), sx),
                   fy = _mm_mul_ps(_mm_broadcast_ss(a + 2), sy), fz = _mm_mul_ps(_mm_broadcast_ss(a + 3), sz);
#if defined(__FMA__)
      const __m128 c = _mm_fmadd_ps(fz, b_z, _mm_fmadd_ps(fy, b_y, _mm_fmadd_ps(fx, b_x, _mm_mul_ps(fw, b))));
#else
      const __m128 c =
          _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(fw, b), _mm_mul_ps(fx, b_x)), _mm_mul_ps(fy, b_y)), _mm_mul_ps(fz, b_z));
#endif
      _mm_storeu_ps(out_wxyz + 4 * first, c);
    }
  }
#endif
  for (std::size_t i = first; i < n; ++i) {
    const Quaternion<T> a(a_wxyz[4 * i], a_wxyz[4 * i + 1], a_wxyz[4 * i + 2], a_wxyz[4 * i + 3]);
    const Quaternion<T> b(b_wxyz[4 * i], b_wxyz[4 * i + 1], b_wxyz[4 * i + 2], b_wxyz[4 * i + 3]);
    const Quaternion<T> c = a * b;
    out_wxyz[4 * i] = c.w();
    out_wxyz[4 * i + 1] = c.x();
    out_wxyz[4 * i + 2] = c.y();
    out_wxyz[4 * i + 3] = c.z();
  }
}

/// Matrices ^A_B M (9n, each row by row) of n unit quaternions ^A_B q (4n, scalar first); see
/// matrix_from_quaternion.
template <typename T>
void matrices_from_quaternions(const T* q_wxyz, T* m_rows, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix3<T> m = matrix_from_quaternion(
        Quaternion<T>(q_wxyz[4 * i], q_wxyz[4 * i + 1], q_wxyz[4 * i + 2], q_wxyz[4 * i + 3]));
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(m_rows + 9 * i) = m;
  }
}

/// Quaternions ^A_B q (4n, scalar first) of n rotation matrices ^A_B M (9n, each row by row), by
/// quaternion_from_matrix_unchecked: the matrices are not validated and the results not
/// normalised (unit to a few ε for an orthonormal input).
template <typename T>
void quaternions_from_matrices(const T* m_rows, T* q_wxyz, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Map<const Eigen::Matrix<T, 3, 3, Eigen::RowMajor>> m(m_rows + 9 * i);
    const Quaternion<T> q = quaternion_from_matrix_unchecked(Matrix3<T>(m));
    q_wxyz[4 * i] = q.w();
    q_wxyz[4 * i + 1] = q.x();
    q_wxyz[4 * i + 2] = q.y();
    q_wxyz[4 * i + 3] = q.z();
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

}  // namespace quatframe::v0
