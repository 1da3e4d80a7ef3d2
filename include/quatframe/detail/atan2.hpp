// quatframe detail: several atan2 at once. The header form is one libm call each; the compiled
// batch component (src/batch/) sends whole blocks to SLEEF's SIMD atan2 instead.
#pragma once

#include <cmath>
#include <cstddef>

namespace quatframe::detail {

/// out[i] = atan2(y[i], x[i]) for i < N, with std::atan2's special cases (signed zeros, ±π):
/// std::atan2, or the scalar type's own atan2 found by argument-dependent lookup.
template <std::size_t N, typename T>
inline void atan2_n(const T* y, const T* x, T* out) {
  using std::atan2;
  for (std::size_t i = 0; i < N; ++i) out[i] = atan2(y[i], x[i]);
}

}  // namespace quatframe::detail
