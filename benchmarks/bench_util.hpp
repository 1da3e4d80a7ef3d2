// What the benchmark files share: the pool size and the throughput loop.
#pragma once

#include <benchmark/benchmark.h>

namespace quatframe_bench {

/// Inputs per pool: small enough to stay in L1.
constexpr int kPool = 256;

/// Runs f(i) over the whole pool each iteration, each result through DoNotOptimize; items = kPool.
template <typename F>
void throughput(benchmark::State& state, F&& f) {
  for (auto _ : state) {
    for (int i = 0; i < kPool; ++i) benchmark::DoNotOptimize(f(i));
  }
  state.SetItemsProcessed(state.iterations() * kPool);
}

}  // namespace quatframe_bench
