// quatframe beside Eigen 3.4 and GLM in one binary: same seeded inputs, L1-resident pools of 256,
// results through DoNotOptimize. Names: op/library/scalar[/N]. Throughput benchmarks process the
// whole pool per iteration (items = 256); latency benchmarks chain each result into the next.
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#define GLM_FORCE_INTRINSICS
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/ext/quaternion_exponential.hpp>
#include <quatframe/quatframe.hpp>

#include "bench_util.hpp"

#include "legacy/batch_v0.hpp"

namespace {

using quatframe_bench::kPool;

template <typename T>
struct Pool {
  std::vector<quatframe::Quaternion<T>> q, p;
  std::vector<Eigen::Quaternion<T>> eq, ep;
  std::vector<glm::qua<T>> gq, gp;
  std::vector<quatframe::Vector3<T>> v;
  std::vector<glm::vec<3, T>> gv;
  std::vector<quatframe::Matrix3<T>> m;
  std::vector<glm::mat<3, 3, T>> gm;
  std::vector<quatframe::Vector3<T>> axis;
  std::vector<T> angle, s;
  std::vector<quatframe::Vector3<T>> euler;
  Pool() {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int i = 0; i < kPool; ++i) {
      const auto a = quatframe::random_rotation<double>(rng).normalized().template cast<T>();
      const auto b = quatframe::random_rotation<double>(rng).normalized().template cast<T>();
      q.push_back(a);
      p.push_back(b);
      eq.emplace_back(a.w(), a.x(), a.y(), a.z());
      ep.emplace_back(b.w(), b.x(), b.y(), b.z());
      gq.emplace_back(a.w(), a.x(), a.y(), a.z());
      gp.emplace_back(b.w(), b.x(), b.y(), b.z());
      const quatframe::Vector3<T> vv(T(u(rng)), T(u(rng)), T(u(rng)));
      v.push_back(vv);
      gv.emplace_back(vv.x(), vv.y(), vv.z());
      m.push_back(quatframe::matrix_from_quaternion(a));
      gm.push_back(glm::mat3_cast(gq.back()));
      axis.push_back(vv.normalized());
      angle.push_back(T(u(rng)));
      s.push_back(T((u(rng) + 3) / 6));
      euler.emplace_back(T(u(rng)), T(u(rng) / 2), T(u(rng)));
    }
  }
};
template <typename T>
const Pool<T>& pool() {
  static const Pool<T> p;
  return p;
}

using quatframe_bench::throughput;

// ---- quaternion product ----
template <typename T> void product_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.q[i] * P.p[i]; }); }
template <typename T> void product_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return (P.eq[i] * P.ep[i]).coeffs(); }); }
template <typename T> void product_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.gq[i] * P.gp[i]; }); }
// latency: a dependent chain
template <typename T> void product_latency_quatframe(benchmark::State& s) {
  const auto& P = pool<T>(); auto acc = P.q[0];
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = acc * P.p[i]; benchmark::DoNotOptimize(acc); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
template <typename T> void product_latency_eigen(benchmark::State& s) {
  const auto& P = pool<T>(); auto acc = P.eq[0];
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = acc * P.ep[i]; benchmark::DoNotOptimize(acc.coeffs()); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
template <typename T> void product_latency_glm(benchmark::State& s) {
  const auto& P = pool<T>(); auto acc = P.gq[0];
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = acc * P.gp[i]; benchmark::DoNotOptimize(acc); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
// The typed product FrameRotation<C, B> * FrameRotation<B, A>, which renormalises (the class
// invariant): its cost beside the raw product above, in the same run.
struct FA {};
struct FB {};
struct FC {};
template <typename T> void product_typed_quatframe(benchmark::State& s) {
  const auto& P = pool<T>();
  static const auto make = [](const auto& qs, auto tag) {
    using R = decltype(tag);
    std::vector<R> out;
    for (const auto& q : qs) out.push_back(R::from_unit_quaternion_unchecked(q));
    return out;
  };
  static const auto cb = make(P.q, quatframe::FrameRotation<FC, FB, T>());
  static const auto ba = make(P.p, quatframe::FrameRotation<FB, FA, T>());
  throughput(s, [&](int i) { return (cb[i] * ba[i]).quaternion(); });
}
template <typename T> void product_typed_latency_quatframe(benchmark::State& s) {
  const auto& P = pool<T>();
  auto acc = quatframe::FrameRotation<FA, FA, T>::from_unit_quaternion_unchecked(P.q[0]);
  std::vector<quatframe::FrameRotation<FA, FA, T>> steps;
  for (const auto& q : P.p) steps.push_back(quatframe::FrameRotation<FA, FA, T>::from_unit_quaternion_unchecked(q));
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = acc * steps[static_cast<std::size_t>(i)]; benchmark::DoNotOptimize(acc); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
// ---- rotate a vector ----
template <typename T> void rotate_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::transform(P.q[i], P.v[i]); }); }
template <typename T> void rotate_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::Vector3<T>(P.eq[i] * P.v[i]); }); }
template <typename T> void rotate_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.gq[i] * P.gv[i]; }); }
template <typename T> void rotate_latency_quatframe(benchmark::State& s) {
  const auto& P = pool<T>(); quatframe::Vector3<T> acc = P.v[0];
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = quatframe::transform(P.q[i], acc); benchmark::DoNotOptimize(acc); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
template <typename T> void rotate_latency_eigen(benchmark::State& s) {
  const auto& P = pool<T>(); quatframe::Vector3<T> acc = P.v[0];
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = P.eq[i] * acc; benchmark::DoNotOptimize(acc); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
template <typename T> void rotate_latency_glm(benchmark::State& s) {
  const auto& P = pool<T>(); auto acc = P.gv[0];
  for (auto _ : s) { for (int i = 0; i < kPool; ++i) acc = P.gq[i] * acc; benchmark::DoNotOptimize(acc); }
  s.SetItemsProcessed(s.iterations() * kPool);
}
// ---- conversions ----
template <typename T> void quat_to_matrix_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::matrix_from_quaternion(P.q[i]); }); }
template <typename T> void quat_to_matrix_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.eq[i].toRotationMatrix(); }); }
template <typename T> void quat_to_matrix_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::mat3_cast(P.gq[i]); }); }
template <typename T> void matrix_to_quat_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::quaternion_from_matrix_unchecked(P.m[i]); }); }
template <typename T> void matrix_to_quat_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return Eigen::Quaternion<T>(P.m[i]).coeffs(); }); }
template <typename T> void matrix_to_quat_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::quat_cast(P.gm[i]); }); }
template <typename T> void axis_angle_to_quat_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::Quaternion<T>(std::cos(P.angle[i] / 2), -std::sin(P.angle[i] / 2) * P.axis[i]); }); }
template <typename T> void axis_angle_to_quat_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return Eigen::Quaternion<T>(Eigen::AngleAxis<T>(P.angle[i], P.axis[i])).coeffs(); }); }
template <typename T> void axis_angle_to_quat_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::angleAxis(P.angle[i], glm::vec<3, T>(P.axis[i].x(), P.axis[i].y(), P.axis[i].z())); }); }
template <typename T> void quat_to_euler_zyx_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::euler_from_quaternion(P.q[i], quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic).angles; }); }
template <typename T> void quat_to_euler_zyx_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.eq[i].toRotationMatrix().eulerAngles(2, 1, 0); }); }
template <typename T> void quat_to_euler_zyx_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::eulerAngles(P.gq[i]); }); }
template <typename T> void quat_to_euler_zxz_quatframe(benchmark::State& s) { const auto& P = pool<T>(); const auto seq = quatframe::EulerSequence(2, 0, 2); throughput(s, [&](int i) { return quatframe::euler_from_quaternion(P.q[i], seq, quatframe::EulerFrame::intrinsic).angles; }); }
template <typename T> void quat_to_euler_zxz_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.eq[i].toRotationMatrix().eulerAngles(2, 0, 2); }); }
template <typename T> void euler_to_quat_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::quaternion_from_euler(P.euler[i], quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic); }); }
template <typename T> void euler_to_quat_eigen(benchmark::State& s) {
  const auto& P = pool<T>(); using AA = Eigen::AngleAxis<T>;
  throughput(s, [&](int i) { return Eigen::Quaternion<T>(AA(P.euler[i](0), quatframe::Vector3<T>::UnitZ()) * AA(P.euler[i](1), quatframe::Vector3<T>::UnitY()) * AA(P.euler[i](2), quatframe::Vector3<T>::UnitX())).coeffs(); });
}
template <typename T> void euler_to_quat_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::qua<T>(glm::vec<3, T>(P.euler[i](2), P.euler[i](1), P.euler[i](0))); }); }
template <typename T> void slerp_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::slerp(P.q[i], P.p[i], P.s[i]); }); }
template <typename T> void slerp_eigen(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return P.eq[i].slerp(P.s[i], P.ep[i]).coeffs(); }); }
template <typename T> void slerp_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::slerp(P.gq[i], P.gp[i], P.s[i]); }); }
template <typename T> void exp_log_quatframe(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return quatframe::exp(quatframe::log(P.q[i])); }); }
template <typename T> void exp_log_glm(benchmark::State& s) { const auto& P = pool<T>(); throughput(s, [&](int i) { return glm::exp(glm::log(P.gq[i])); }); }

// ---- batches: N vectors, one rotation / N rotations, and the copy of as many bytes ----
template <typename T>
struct Batch {
  std::vector<T> in, out, q;
  explicit Batch(std::size_t n) : in(3 * n), out(3 * n), q(4 * n) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<T> u(-1, 1);
    for (auto& x : in) x = u(rng);
    for (std::size_t i = 0; i < n; ++i) {
      const auto r = quatframe::random_rotation<double>(rng).normalized();
      for (int k = 0; k < 4; ++k) q[4 * i + k] = T(r.wxyz()(k));
    }
  }
};
template <typename T> void bytes(benchmark::State& s, std::size_t n, std::size_t per_item) {
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
  s.SetBytesProcessed(s.iterations() * static_cast<std::int64_t>(n * per_item * sizeof(T)));
}
template <typename T> void batch_one_rotation_quatframe(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); const auto q = pool<T>().q[0];
  for (auto _ : s) { quatframe::transform_vectors(q, b.in.data(), b.out.data(), n); benchmark::ClobberMemory(); }
  bytes<T>(s, n, 6);
}
template <typename T> void batch_one_rotation_eigen(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); const auto q = pool<T>().eq[0];
  using M = Eigen::Matrix<T, 3, Eigen::Dynamic>;
  for (auto _ : s) {
    const Eigen::Matrix<T, 3, 3> r = q.toRotationMatrix();
    Eigen::Map<M>(b.out.data(), 3, static_cast<Eigen::Index>(n)).noalias() = r * Eigen::Map<const M>(b.in.data(), 3, static_cast<Eigen::Index>(n));
    benchmark::ClobberMemory();
  }
  bytes<T>(s, n, 6);
}
template <typename T> void batch_one_rotation_glm(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); const auto q = pool<T>().gq[0];
  for (auto _ : s) {
    const glm::mat<3, 3, T> m = glm::mat3_cast(q);
    const auto* in = reinterpret_cast<const glm::vec<3, T>*>(b.in.data());
    auto* out = reinterpret_cast<glm::vec<3, T>*>(b.out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = m * in[i];
    benchmark::ClobberMemory();
  }
  bytes<T>(s, n, 6);
}
template <typename T> void batch_per_vector_quatframe(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) { quatframe::transform_vectors(b.q.data(), b.in.data(), b.out.data(), n); benchmark::ClobberMemory(); }
  bytes<T>(s, n, 10);
}
template <typename T> void batch_per_vector_eigen(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Quaternion<T> q(b.q[4 * i], b.q[4 * i + 1], b.q[4 * i + 2], b.q[4 * i + 3]);
      Eigen::Map<Eigen::Matrix<T, 3, 1>>(b.out.data() + 3 * i) = q * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(b.in.data() + 3 * i);
    }
    benchmark::ClobberMemory();
  }
  bytes<T>(s, n, 10);
}
template <typename T> void batch_per_vector_glm(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) {
    const auto* in = reinterpret_cast<const glm::vec<3, T>*>(b.in.data());
    auto* out = reinterpret_cast<glm::vec<3, T>*>(b.out.data());
    for (std::size_t i = 0; i < n; ++i) out[i] = glm::qua<T>(b.q[4 * i], b.q[4 * i + 1], b.q[4 * i + 2], b.q[4 * i + 3]) * in[i];
    benchmark::ClobberMemory();
  }
  bytes<T>(s, n, 10);
}
template <typename T> void copy_one_rotation_bytes(benchmark::State& s) {  // memcpy of what one-rotation moves
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) { std::memcpy(b.out.data(), b.in.data(), 3 * n * sizeof(T)); benchmark::ClobberMemory(); }
  bytes<T>(s, n, 6);
}
template <typename T> void batch_euler_quatframe(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) { quatframe::euler_from_quaternions(b.q.data(), b.out.data(), n, quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic); benchmark::ClobberMemory(); }
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
}
template <typename T> void batch_euler_eigen(benchmark::State& s) {  // the same angles by Eigen, in a loop
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) {
    for (std::size_t i = 0; i < n; ++i) {
      // ^A_B q's angles are those of the active rotation's matrix, which is ^A_B M.
      const Eigen::Matrix<T, 3, 1> e = Eigen::Quaternion<T>(b.q[4 * i], b.q[4 * i + 1], b.q[4 * i + 2], b.q[4 * i + 3])
                                           .toRotationMatrix().eulerAngles(2, 1, 0);
      b.out[3 * i] = e(0); b.out[3 * i + 1] = e(1); b.out[3 * i + 2] = e(2);
    }
    benchmark::ClobberMemory();
  }
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
}

template <typename T> void batch_compose_quatframe(benchmark::State& s) {  // out[i] = q[i] ⊗ q[n − 1 − i]
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); std::vector<T> r(b.q.rbegin(), b.q.rend()), out(4 * n);
  for (auto _ : s) { quatframe::compose_rotations(b.q.data(), r.data(), out.data(), n); benchmark::ClobberMemory(); }
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
}
template <typename T> void batch_compose_eigen(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); std::vector<T> r(b.q.rbegin(), b.q.rend()), out(4 * n);
  for (auto _ : s) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Quaternion<T> c = Eigen::Quaternion<T>(b.q[4 * i], b.q[4 * i + 1], b.q[4 * i + 2], b.q[4 * i + 3]) *
                                     Eigen::Quaternion<T>(r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]);
      out[4 * i] = c.w(); out[4 * i + 1] = c.x(); out[4 * i + 2] = c.y(); out[4 * i + 3] = c.z();
    }
    benchmark::ClobberMemory();
  }
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
}

// The batch kernels as they were before the compiled component (header-only, SIMD chosen by
// this binary's -march=native), beside the dispatched ones: the old-versus-new table.
template <typename T> void batch_one_rotation_v0(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); const auto q = pool<T>().q[0];
  for (auto _ : s) { quatframe::v0::transform_vectors(q, b.in.data(), b.out.data(), n); benchmark::ClobberMemory(); }
  bytes<T>(s, n, 6);
}
template <typename T> void batch_per_vector_v0(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) { quatframe::v0::transform_vectors(b.q.data(), b.in.data(), b.out.data(), n); benchmark::ClobberMemory(); }
  bytes<T>(s, n, 10);
}
template <typename T> void batch_euler_v0(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n);
  for (auto _ : s) { quatframe::v0::euler_from_quaternions(b.q.data(), b.out.data(), n, quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic); benchmark::ClobberMemory(); }
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
}
template <typename T> void batch_compose_v0(benchmark::State& s) {
  const std::size_t n = static_cast<std::size_t>(s.range(0)); Batch<T> b(n); std::vector<T> r(b.q.rbegin(), b.q.rend()), out(4 * n);
  for (auto _ : s) { quatframe::v0::compose_rotations(b.q.data(), r.data(), out.data(), n); benchmark::ClobberMemory(); }
  s.SetItemsProcessed(s.iterations() * static_cast<std::int64_t>(n));
}

#define QF_OPS(op, ...) \
  BENCHMARK_TEMPLATE(op##_quatframe, double)->Name(#op "/quatframe/double"); \
  BENCHMARK_TEMPLATE(op##_quatframe, float)->Name(#op "/quatframe/float");
#define QF_PEER(op, lib) \
  BENCHMARK_TEMPLATE(op##_##lib, double)->Name(#op "/" #lib "/double"); \
  BENCHMARK_TEMPLATE(op##_##lib, float)->Name(#op "/" #lib "/float");

QF_OPS(product) QF_PEER(product, eigen) QF_PEER(product, glm)
QF_OPS(product_latency) QF_PEER(product_latency, eigen) QF_PEER(product_latency, glm)
QF_OPS(product_typed) QF_OPS(product_typed_latency)
QF_OPS(rotate) QF_PEER(rotate, eigen) QF_PEER(rotate, glm)
QF_OPS(rotate_latency) QF_PEER(rotate_latency, eigen) QF_PEER(rotate_latency, glm)
QF_OPS(quat_to_matrix) QF_PEER(quat_to_matrix, eigen) QF_PEER(quat_to_matrix, glm)
QF_OPS(matrix_to_quat) QF_PEER(matrix_to_quat, eigen) QF_PEER(matrix_to_quat, glm)
QF_OPS(axis_angle_to_quat) QF_PEER(axis_angle_to_quat, eigen) QF_PEER(axis_angle_to_quat, glm)
QF_OPS(quat_to_euler_zyx) QF_PEER(quat_to_euler_zyx, eigen) QF_PEER(quat_to_euler_zyx, glm)
QF_OPS(quat_to_euler_zxz) QF_PEER(quat_to_euler_zxz, eigen)
QF_OPS(euler_to_quat) QF_PEER(euler_to_quat, eigen) QF_PEER(euler_to_quat, glm)
QF_OPS(slerp) QF_PEER(slerp, eigen) QF_PEER(slerp, glm)
QF_OPS(exp_log) QF_PEER(exp_log, glm)

#define QF_BATCH(fn, name, T) BENCHMARK_TEMPLATE(fn, T)->Name(name "/" #T)->Arg(1000)->Arg(100000)->Arg(10000000)->Unit(benchmark::kMicrosecond);
QF_BATCH(batch_one_rotation_quatframe, "batch_one_rotation/quatframe", double)
QF_BATCH(batch_one_rotation_quatframe, "batch_one_rotation/quatframe", float)
QF_BATCH(batch_one_rotation_eigen, "batch_one_rotation/eigen", double)
QF_BATCH(batch_one_rotation_eigen, "batch_one_rotation/eigen", float)
QF_BATCH(batch_one_rotation_glm, "batch_one_rotation/glm", double)
QF_BATCH(batch_one_rotation_glm, "batch_one_rotation/glm", float)
QF_BATCH(batch_per_vector_quatframe, "batch_per_vector/quatframe", double)
QF_BATCH(batch_per_vector_quatframe, "batch_per_vector/quatframe", float)
QF_BATCH(batch_per_vector_eigen, "batch_per_vector/eigen", double)
QF_BATCH(batch_per_vector_eigen, "batch_per_vector/eigen", float)
QF_BATCH(batch_per_vector_glm, "batch_per_vector/glm", double)
QF_BATCH(batch_per_vector_glm, "batch_per_vector/glm", float)
QF_BATCH(batch_one_rotation_v0, "batch_one_rotation/quatframe-v0", double)
QF_BATCH(batch_one_rotation_v0, "batch_one_rotation/quatframe-v0", float)
QF_BATCH(batch_per_vector_v0, "batch_per_vector/quatframe-v0", double)
QF_BATCH(batch_per_vector_v0, "batch_per_vector/quatframe-v0", float)
QF_BATCH(copy_one_rotation_bytes, "copy/memcpy", double)
QF_BATCH(copy_one_rotation_bytes, "copy/memcpy", float)
#define QF_BATCH_EULER(fn, name, T) BENCHMARK_TEMPLATE(fn, T)->Name(name "/" #T)->Arg(1000000)->Unit(benchmark::kMicrosecond);
QF_BATCH_EULER(batch_euler_quatframe, "batch_euler_zyx/quatframe", double)
QF_BATCH_EULER(batch_euler_quatframe, "batch_euler_zyx/quatframe", float)
QF_BATCH_EULER(batch_euler_v0, "batch_euler_zyx/quatframe-v0", double)
QF_BATCH_EULER(batch_euler_v0, "batch_euler_zyx/quatframe-v0", float)
QF_BATCH_EULER(batch_compose_v0, "batch_compose/quatframe-v0", double)
QF_BATCH_EULER(batch_compose_v0, "batch_compose/quatframe-v0", float)
QF_BATCH_EULER(batch_euler_eigen, "batch_euler_zyx/eigen", double)
QF_BATCH_EULER(batch_euler_eigen, "batch_euler_zyx/eigen", float)
QF_BATCH_EULER(batch_compose_quatframe, "batch_compose/quatframe", double)
QF_BATCH_EULER(batch_compose_quatframe, "batch_compose/quatframe", float)
QF_BATCH_EULER(batch_compose_eigen, "batch_compose/eigen", double)
QF_BATCH_EULER(batch_compose_eigen, "batch_compose/eigen", float)

}  // namespace

int main(int argc, char** argv) {
  // Which kernels the dispatcher chose (QUATFRAME_BATCH_TARGET can force another): into the JSON.
  benchmark::AddCustomContext("quatframe_batch_target", quatframe::batch_target_name(quatframe::batch_target()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
