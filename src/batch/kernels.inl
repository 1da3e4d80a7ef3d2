// The batch kernels of one instruction set. Included by batch.cpp once per target, with
//   QUATFRAME_KERNEL_NS     the namespace of this target's kernels,
//   QUATFRAME_KERNEL_LEVEL  0 baseline x86-64 (SSE2), 2 AVX2 + FMA, 3 AVX-512,
//   QUATFRAME_KERNEL_ATTR   the GCC/clang function attribute target("…") of that set (empty for 0).
// Every kernel is a function with that attribute; the loops of <quatframe/detail/batch_kernels.hpp>
// are always-inline templates without one, so each is compiled into every target's kernel with the
// target's instructions (and its vectorisation). No -m flag is involved, so nothing compiled here
// for one target can stand in for another's code (one-definition rule), and the headers stay the
// same for every user. A private source, not a public header: its macros are its own.

namespace quatframe::batch_kernels::QUATFRAME_KERNEL_NS {

using detail::EulerPlan;

/// 3 × block atan2 through SLEEF's 1-ulp functions at this target's width (libm without SLEEF).
struct Atan2 {
  template <std::size_t N, typename T>
  QUATFRAME_KERNEL_ATTR static inline void run(const T* y, const T* x, T* out) noexcept {
#if QUATFRAME_BATCH_SLEEF
    constexpr std::size_t lanes128 = 16 / sizeof(T);
    constexpr std::size_t w = QUATFRAME_KERNEL_LEVEL >= 3 ? 4 * lanes128 : QUATFRAME_KERNEL_LEVEL >= 2 ? 2 * lanes128 : lanes128;
    constexpr std::size_t full = N / w * w;
    for (std::size_t i = 0; i < full; i += w) chunk(y + i, x + i, out + i);
    if constexpr (full < N) {  // the rest, padded with atan2(0, 1)
      T py[w] = {}, px[w] = {}, po[w];
      for (std::size_t i = full; i < N; ++i) py[i - full] = y[i], px[i - full] = x[i];
      for (std::size_t i = N - full; i < w; ++i) px[i] = T(1);
      chunk(py, px, po);
      for (std::size_t i = full; i < N; ++i) out[i] = po[i - full];
    }
#else
    detail::atan2_n<N>(y, x, out);
#endif
  }

#if QUATFRAME_BATCH_SLEEF
  // One register's worth; unaligned loads and stores.
#if QUATFRAME_KERNEL_LEVEL >= 3
  QUATFRAME_KERNEL_ATTR static inline void chunk(const double* y, const double* x, double* out) noexcept {
    _mm512_storeu_pd(out, Sleef_atan2d8_u10avx512f(_mm512_loadu_pd(y), _mm512_loadu_pd(x)));
  }
  QUATFRAME_KERNEL_ATTR static inline void chunk(const float* y, const float* x, float* out) noexcept {
    _mm512_storeu_ps(out, Sleef_atan2f16_u10avx512f(_mm512_loadu_ps(y), _mm512_loadu_ps(x)));
  }
#elif QUATFRAME_KERNEL_LEVEL >= 2
  QUATFRAME_KERNEL_ATTR static inline void chunk(const double* y, const double* x, double* out) noexcept {
    _mm256_storeu_pd(out, Sleef_atan2d4_u10avx2(_mm256_loadu_pd(y), _mm256_loadu_pd(x)));
  }
  QUATFRAME_KERNEL_ATTR static inline void chunk(const float* y, const float* x, float* out) noexcept {
    _mm256_storeu_ps(out, Sleef_atan2f8_u10avx2(_mm256_loadu_ps(y), _mm256_loadu_ps(x)));
  }
#else
  // SSE2 width; SLEEF's dispatching entry point picks its best 128-bit code at run time.
  static inline void chunk(const double* y, const double* x, double* out) noexcept {
    _mm_storeu_pd(out, Sleef_atan2d2_u10(_mm_loadu_pd(y), _mm_loadu_pd(x)));
  }
  static inline void chunk(const float* y, const float* x, float* out) noexcept {
    _mm_storeu_ps(out, Sleef_atan2f4_u10(_mm_loadu_ps(y), _mm_loadu_ps(x)));
  }
#endif
#endif
};

#if QUATFRAME_KERNEL_LEVEL >= 2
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
QUATFRAME_KERNEL_ATTR inline void stream_block(double* dst, const double* buffer) noexcept {
  _mm256_stream_pd(dst, _mm256_load_pd(buffer));
  _mm256_stream_pd(dst + 4, _mm256_load_pd(buffer + 4));
  _mm256_stream_pd(dst + 8, _mm256_load_pd(buffer + 8));
}
QUATFRAME_KERNEL_ATTR inline void stream_block(float* dst, const float* buffer) noexcept {
  _mm256_stream_ps(dst, _mm256_load_ps(buffer));
  _mm256_stream_ps(dst + 8, _mm256_load_ps(buffer + 8));
  _mm256_stream_ps(dst + 16, _mm256_load_ps(buffer + 16));
}
#endif

template <typename T>
QUATFRAME_KERNEL_ATTR void transform_one(const Quaternion<T>& q_A_B, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
  const Matrix3<T> m = matrix_from_quaternion(q_A_B);
#if QUATFRAME_KERNEL_LEVEL >= 2
  // Out of cache: non-temporal stores skip the read-for-ownership of each output line.
  const std::size_t head = streaming_head(out_xyz, n);
  if (3 * sizeof(T) * n >= detail::streaming_bytes && head < n) {
    detail::rotate_aos(m, in_xyz, out_xyz, 0, head);
    constexpr std::size_t per_block = streaming_block<T>;
    alignas(32) T buffer[3 * per_block];
    std::size_t i = head;
    for (; i + per_block <= n; i += per_block) {
      detail::rotate_aos(m, in_xyz + 3 * i, buffer, 0, per_block);
      stream_block(out_xyz + 3 * i, buffer);
    }
    _mm_sfence();  // streaming stores are weakly ordered: make them visible before returning
    detail::rotate_aos(m, in_xyz, out_xyz, i, n);
    return;
  }
#endif
  detail::rotate_aos(m, in_xyz, out_xyz, 0, n);
}

template <typename T>
QUATFRAME_KERNEL_ATTR void transform_soa(const Quaternion<T>& q_A_B, const T* x, const T* y, const T* z, T* ox, T* oy,
                                         T* oz, std::size_t n) noexcept {
  detail::rotate_soa(matrix_from_quaternion(q_A_B), x, y, z, ox, oy, oz, n);
}

template <typename T>
QUATFRAME_KERNEL_ATTR void transform_each(const T* q_wxyz, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
#if QUATFRAME_KERNEL_LEVEL >= 2
  const std::size_t head = streaming_head(out_xyz, n);
  if (3 * sizeof(T) * n >= detail::streaming_bytes && head < n) {
    detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, 0, head);
    constexpr std::size_t per_block = streaming_block<T>;
    alignas(32) T buffer[3 * per_block];
    std::size_t i = head;
    for (; i + per_block <= n; i += per_block) {
      // The block's vectors into the buffer (its indices shifted so that vector i lands at 0).
      detail::rotate_each_aos(q_wxyz + 4 * i, in_xyz + 3 * i, buffer, 0, per_block);
      stream_block(out_xyz + 3 * i, buffer);
    }
    _mm_sfence();
    detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, i, n);
    return;
  }
#endif
  detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, 0, n);
}

// Euler angles: one function per sequence and frame, the plan a compile-time constant (every
// index fixed, every branch on the sequence folded), chosen by a switch. Measured with AVX-512:
// 70 against 40 million conversions per second for one loop over a run-time plan, and against
// 42 when the 24 instances were inlined into one function (too large for GCC to keep the
// blocks in registers). Not inlined into the switch for the same reason.
template <typename T, int I, int J, bool Proper, bool Extrinsic>
QUATFRAME_KERNEL_ATTR __attribute__((noinline)) void euler_fixed(const T* q_wxyz, T* angles, std::size_t n,
                                                                 bool* gimbal_lock, T lock_tolerance) noexcept {
  constexpr detail::FixedEulerPlan<I, J, Proper, Extrinsic> plan{};
  if (gimbal_lock == nullptr) {  // a copy of the loop without the flags (and the branch on them)
    detail::euler_blocks<Atan2>(q_wxyz, angles, n, plan, static_cast<bool*>(nullptr), lock_tolerance);
  } else {
    detail::euler_blocks<Atan2>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
  }
}

template <typename T, int I, int J>
void euler_ij(const T* q_wxyz, T* angles, std::size_t n, const EulerPlan& plan, bool* gimbal_lock,
              T lock_tolerance) noexcept {
  if (plan.proper) {
    (plan.extrinsic ? euler_fixed<T, I, J, true, true> : euler_fixed<T, I, J, true, false>)(q_wxyz, angles, n,
                                                                                            gimbal_lock, lock_tolerance);
  } else {
    (plan.extrinsic ? euler_fixed<T, I, J, false, true> : euler_fixed<T, I, J, false, false>)(q_wxyz, angles, n,
                                                                                              gimbal_lock, lock_tolerance);
  }
}

template <typename T>
void euler(const T* q_wxyz, T* angles, std::size_t n, const EulerPlan& plan, bool* gimbal_lock,
           T lock_tolerance) noexcept {
  switch (3 * plan.i + plan.j) {  // k = 3 − i − j for every plan
    case 1: return euler_ij<T, 0, 1>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
    case 2: return euler_ij<T, 0, 2>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
    case 3: return euler_ij<T, 1, 0>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
    case 5: return euler_ij<T, 1, 2>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
    case 6: return euler_ij<T, 2, 0>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
    default: return euler_ij<T, 2, 1>(q_wxyz, angles, n, plan, gimbal_lock, lock_tolerance);
  }
}

// With AVX2: one quaternion per 256-bit (double) or 128-bit (float) register, explicitly, because
// what GCC 12 makes of the plain loop with AVX-512 (two quaternions per unaligned 512-bit access)
// runs at half the memory bandwidth once the arrays leave the cache (measured at N = 1e6: 180
// against 400 million per second for 64-byte aligned arrays or 256-bit code).
QUATFRAME_KERNEL_ATTR void compose(const double* a_wxyz, const double* b_wxyz, double* out_wxyz, std::size_t n) noexcept {
#if QUATFRAME_KERNEL_LEVEL >= 2
  // c = aw·b + ax·(−bx, bw, −bz, by) + ay·(−by, bz, bw, −bx) + az·(−bz, −by, bx, bw): the terms
  // in the order of operator*, each sign folded into the broadcast factor.
  const __m256d sx = _mm256_setr_pd(-1, 1, -1, 1), sy = _mm256_setr_pd(-1, 1, 1, -1), sz = _mm256_setr_pd(-1, -1, 1, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const double* a = a_wxyz + 4 * i;
    const __m256d b = _mm256_loadu_pd(b_wxyz + 4 * i);
    const __m256d b_x = _mm256_permute_pd(b, 0x5);          // bx bw bz by
    const __m256d b_y = _mm256_permute2f128_pd(b, b, 0x1);  // by bz bw bx
    const __m256d b_z = _mm256_permute_pd(b_y, 0x5);        // bz by bx bw
    const __m256d fw = _mm256_broadcast_sd(a), fx = _mm256_mul_pd(_mm256_broadcast_sd(a + 1), sx),
                  fy = _mm256_mul_pd(_mm256_broadcast_sd(a + 2), sy), fz = _mm256_mul_pd(_mm256_broadcast_sd(a + 3), sz);
    _mm256_storeu_pd(out_wxyz + 4 * i,
                     _mm256_fmadd_pd(fz, b_z, _mm256_fmadd_pd(fy, b_y, _mm256_fmadd_pd(fx, b_x, _mm256_mul_pd(fw, b)))));
  }
#else
  detail::compose_plain(a_wxyz, b_wxyz, out_wxyz, 0, n);
#endif
}
QUATFRAME_KERNEL_ATTR void compose(const float* a_wxyz, const float* b_wxyz, float* out_wxyz, std::size_t n) noexcept {
#if QUATFRAME_KERNEL_LEVEL >= 2
  const __m128 sx = _mm_setr_ps(-1, 1, -1, 1), sy = _mm_setr_ps(-1, 1, 1, -1), sz = _mm_setr_ps(-1, -1, 1, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const float* a = a_wxyz + 4 * i;
    const __m128 b = _mm_loadu_ps(b_wxyz + 4 * i);
    const __m128 b_x = _mm_permute_ps(b, _MM_SHUFFLE(2, 3, 0, 1));  // bx bw bz by
    const __m128 b_y = _mm_permute_ps(b, _MM_SHUFFLE(1, 0, 3, 2));  // by bz bw bx
    const __m128 b_z = _mm_permute_ps(b, _MM_SHUFFLE(0, 1, 2, 3));  // bz by bx bw
    const __m128 fw = _mm_broadcast_ss(a), fx = _mm_mul_ps(_mm_broadcast_ss(a + 1), sx),
                 fy = _mm_mul_ps(_mm_broadcast_ss(a + 2), sy), fz = _mm_mul_ps(_mm_broadcast_ss(a + 3), sz);
    _mm_storeu_ps(out_wxyz + 4 * i, _mm_fmadd_ps(fz, b_z, _mm_fmadd_ps(fy, b_y, _mm_fmadd_ps(fx, b_x, _mm_mul_ps(fw, b)))));
  }
#else
  detail::compose_plain(a_wxyz, b_wxyz, out_wxyz, 0, n);
#endif
}

template <typename T>
QUATFRAME_KERNEL_ATTR void matrices(const T* q_wxyz, T* m_rows, std::size_t n) noexcept {
  detail::matrices_plain(q_wxyz, m_rows, n);
}
template <typename T>
QUATFRAME_KERNEL_ATTR void from_matrices(const T* m_rows, T* q_wxyz, std::size_t n) noexcept {
  detail::quaternions_from_matrices_plain(m_rows, q_wxyz, n);
}
template <typename T>
QUATFRAME_KERNEL_ATTR void from_euler(const T* angles, T* q_wxyz, std::size_t n, EulerSequence sequence,
                                      EulerFrame frame) noexcept {
  detail::quaternions_from_euler_plain(angles, q_wxyz, n, sequence, frame);
}

template <typename T>
constexpr Kernels<T> kernels() {
  return {&transform_one<T>, &transform_soa<T>, &transform_each<T>, &euler<T>,
          static_cast<void (*)(const T*, const T*, T*, std::size_t) noexcept>(&compose),
          &matrices<T>, &from_matrices<T>, &from_euler<T>};
}

}  // namespace quatframe::batch_kernels::QUATFRAME_KERNEL_NS
