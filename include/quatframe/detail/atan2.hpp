// quatframe detail: several atan2 at once, in SIMD registers through SLEEF where it is there.
#pragma once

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

namespace quatframe::detail {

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

}  // namespace quatframe::detail
