// The batch component: the float and double batch functions of <quatframe/batch.hpp>, one kernel
// set per instruction set (kernels.inl, compiled three times under GCC/clang target attributes, no
// -m flag), and the one dispatcher that picks a set at run time with the compiler's CPU model
// (__builtin_cpu_supports, which also checks that the OS saves the wide registers).
#include <quatframe/batch.hpp>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) || defined(_M_X64)
#include <immintrin.h>
#define QUATFRAME_BATCH_X86 1
#else
#define QUATFRAME_BATCH_X86 0
#endif

#if QUATFRAME_BATCH_SLEEF
#include <sleef.h>
// sleef.h declares its AVX2 and AVX-512 entry points only under -mavx / -mavx512f; the kernels
// that call them are compiled for those sets by attribute instead, so they are declared here
// when sleef.h did not.
// Each carries the target of the code SLEEF compiled it for, so that the compiler passes the
// vector arguments in the wide registers that code expects (clang refuses the call otherwise).
extern "C" {
#if !defined(__AVX__)
__attribute__((target("avx2,fma"))) __m256d Sleef_atan2d4_u10avx2(__m256d, __m256d);
__attribute__((target("avx2,fma"))) __m256 Sleef_atan2f8_u10avx2(__m256, __m256);
#endif
#if !defined(__AVX512F__)
__attribute__((target("avx512f"))) __m512d Sleef_atan2d8_u10avx512f(__m512d, __m512d);
__attribute__((target("avx512f"))) __m512 Sleef_atan2f16_u10avx512f(__m512, __m512);
#endif
}
#endif

namespace quatframe::batch_kernels {

template <typename T>
struct Kernels {
  void (*transform_one)(const Quaternion<T>&, const T*, T*, std::size_t) noexcept;
  void (*transform_soa)(const Quaternion<T>&, const T*, const T*, const T*, T*, T*, T*, std::size_t) noexcept;
  void (*transform_each)(const T*, const T*, T*, std::size_t) noexcept;
  void (*euler)(const T*, T*, std::size_t, const detail::EulerPlan&, bool*, T) noexcept;
  void (*compose)(const T*, const T*, T*, std::size_t) noexcept;
  void (*matrices)(const T*, T*, std::size_t) noexcept;
  void (*from_matrices)(const T*, T*, std::size_t) noexcept;
  void (*from_euler)(const T*, T*, std::size_t, EulerSequence, EulerFrame) noexcept;
};

struct Table {
  BatchTarget target;
  Kernels<double> d;
  Kernels<float> f;
};

}  // namespace quatframe::batch_kernels

#define QUATFRAME_KERNEL_NS baseline
#define QUATFRAME_KERNEL_LEVEL 0
#define QUATFRAME_KERNEL_ATTR
#include "kernels.inl"
#undef QUATFRAME_KERNEL_NS
#undef QUATFRAME_KERNEL_LEVEL
#undef QUATFRAME_KERNEL_ATTR

#if QUATFRAME_BATCH_X86
#define QUATFRAME_KERNEL_NS avx2
#define QUATFRAME_KERNEL_LEVEL 2
#define QUATFRAME_KERNEL_ATTR __attribute__((target("avx2,fma")))
#include "kernels.inl"
#undef QUATFRAME_KERNEL_NS
#undef QUATFRAME_KERNEL_LEVEL
#undef QUATFRAME_KERNEL_ATTR

#define QUATFRAME_KERNEL_NS avx512
#define QUATFRAME_KERNEL_LEVEL 3
#define QUATFRAME_KERNEL_ATTR __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")))
#include "kernels.inl"
#undef QUATFRAME_KERNEL_NS
#undef QUATFRAME_KERNEL_LEVEL
#undef QUATFRAME_KERNEL_ATTR
#endif

namespace quatframe {
namespace {

using batch_kernels::Table;

constexpr Table baseline_table{BatchTarget::baseline, batch_kernels::baseline::kernels<double>(),
                               batch_kernels::baseline::kernels<float>()};
#if QUATFRAME_BATCH_X86
constexpr Table avx2_table{BatchTarget::avx2, batch_kernels::avx2::kernels<double>(),
                           batch_kernels::avx2::kernels<float>()};
constexpr Table avx512_table{BatchTarget::avx512, batch_kernels::avx512::kernels<double>(),
                             batch_kernels::avx512::kernels<float>()};
#endif

const Table* table_of(BatchTarget target) noexcept {
#if QUATFRAME_BATCH_X86
  if (target == BatchTarget::avx512) return &avx512_table;
  if (target == BatchTarget::avx2) return &avx2_table;
#endif
  (void)target;
  return &baseline_table;
}

BatchTarget best_target() noexcept {
  if (batch_target_supported(BatchTarget::avx512)) return BatchTarget::avx512;
  if (batch_target_supported(BatchTarget::avx2)) return BatchTarget::avx2;
  return BatchTarget::baseline;
}

/// QUATFRAME_BATCH_TARGET if it names a target this CPU has, else the best one.
BatchTarget initial_target() noexcept {
  const char* requested = std::getenv("QUATFRAME_BATCH_TARGET");  // NOLINT(concurrency-mt-unsafe): read once
  if (requested != nullptr) {
    for (const BatchTarget t : {BatchTarget::baseline, BatchTarget::avx2, BatchTarget::avx512}) {
      if (std::strcmp(requested, batch_target_name(t)) == 0 && batch_target_supported(t)) return t;
    }
  }
  return best_target();
}

std::atomic<const Table*>& current() noexcept {
  static std::atomic<const Table*> table{table_of(initial_target())};
  return table;
}

const Table& kernels() noexcept { return *current().load(std::memory_order_acquire); }

}  // namespace

BatchTarget batch_target() noexcept { return kernels().target; }

bool batch_target_supported(BatchTarget target) noexcept {
#if QUATFRAME_BATCH_X86
  __builtin_cpu_init();
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  switch (target) {
    case BatchTarget::baseline: return true;
    case BatchTarget::avx2: return avx2;
    case BatchTarget::avx512:
      return avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  }
  return false;
#else
  return target == BatchTarget::baseline;
#endif
}

bool set_batch_target(BatchTarget target) noexcept {
  if (!batch_target_supported(target)) return false;
  current().store(table_of(target), std::memory_order_release);
  return true;
}

const char* batch_target_name(BatchTarget target) noexcept {
  switch (target) {
    case BatchTarget::baseline: return "baseline";
    case BatchTarget::avx2: return "avx2";
    case BatchTarget::avx512: return "avx512";
  }
  return "unknown";
}

void transform_vectors(const Quaternion<double>& q_A_B, const double* in_xyz, double* out_xyz, std::size_t n) noexcept {
  kernels().d.transform_one(q_A_B, in_xyz, out_xyz, n);
}
void transform_vectors(const Quaternion<float>& q_A_B, const float* in_xyz, float* out_xyz, std::size_t n) noexcept {
  kernels().f.transform_one(q_A_B, in_xyz, out_xyz, n);
}
void transform_vectors(const Quaternion<double>& q_A_B, const double* x, const double* y, const double* z, double* ox,
                       double* oy, double* oz, std::size_t n) noexcept {
  kernels().d.transform_soa(q_A_B, x, y, z, ox, oy, oz, n);
}
void transform_vectors(const Quaternion<float>& q_A_B, const float* x, const float* y, const float* z, float* ox,
                       float* oy, float* oz, std::size_t n) noexcept {
  kernels().f.transform_soa(q_A_B, x, y, z, ox, oy, oz, n);
}
void transform_vectors(const double* q_wxyz, const double* in_xyz, double* out_xyz, std::size_t n) noexcept {
  kernels().d.transform_each(q_wxyz, in_xyz, out_xyz, n);
}
void transform_vectors(const float* q_wxyz, const float* in_xyz, float* out_xyz, std::size_t n) noexcept {
  kernels().f.transform_each(q_wxyz, in_xyz, out_xyz, n);
}
void euler_from_quaternions(const double* q_wxyz, double* angles, std::size_t n, EulerSequence sequence,
                            EulerFrame frame, bool* gimbal_lock, double lock_tolerance) noexcept {
  kernels().d.euler(q_wxyz, angles, n, detail::EulerPlan(sequence, frame), gimbal_lock, lock_tolerance);
}
void euler_from_quaternions(const float* q_wxyz, float* angles, std::size_t n, EulerSequence sequence,
                            EulerFrame frame, bool* gimbal_lock, float lock_tolerance) noexcept {
  kernels().f.euler(q_wxyz, angles, n, detail::EulerPlan(sequence, frame), gimbal_lock, lock_tolerance);
}
void compose_rotations(const double* a_wxyz, const double* b_wxyz, double* out_wxyz, std::size_t n) noexcept {
  kernels().d.compose(a_wxyz, b_wxyz, out_wxyz, n);
}
void compose_rotations(const float* a_wxyz, const float* b_wxyz, float* out_wxyz, std::size_t n) noexcept {
  kernels().f.compose(a_wxyz, b_wxyz, out_wxyz, n);
}
void matrices_from_quaternions(const double* q_wxyz, double* m_rows, std::size_t n) noexcept {
  kernels().d.matrices(q_wxyz, m_rows, n);
}
void matrices_from_quaternions(const float* q_wxyz, float* m_rows, std::size_t n) noexcept {
  kernels().f.matrices(q_wxyz, m_rows, n);
}
void quaternions_from_matrices(const double* m_rows, double* q_wxyz, std::size_t n) noexcept {
  kernels().d.from_matrices(m_rows, q_wxyz, n);
}
void quaternions_from_matrices(const float* m_rows, float* q_wxyz, std::size_t n) noexcept {
  kernels().f.from_matrices(m_rows, q_wxyz, n);
}
void quaternions_from_euler(const double* angles, double* q_wxyz, std::size_t n, EulerSequence sequence,
                            EulerFrame frame) noexcept {
  kernels().d.from_euler(angles, q_wxyz, n, sequence, frame);
}
void quaternions_from_euler(const float* angles, float* q_wxyz, std::size_t n, EulerSequence sequence,
                            EulerFrame frame) noexcept {
  kernels().f.from_euler(angles, q_wxyz, n, sequence, frame);
}

}  // namespace quatframe
