// SE(3) beside its peers in the same binary as bench.cpp: quatframe's se3::exp / se3::log / act
// against Sophus's formulas for SE3::exp, SE3::log and SE3 * point (Sophus is not a Debian
// package: they are written here from its documentation — quaternion SO3::exp with a small-angle
// branch, V = I + (1 − cos θ)/θ² Ω + (θ − sin θ)/θ³ Ω², V⁻¹ with (1 − θ cos(θ/2)/(2 sin(θ/2)))/θ²,
// SO3::log by 2 atan(n/w)/n), and dual quaternions against GLM's dualquat (Debian libglm-dev).
// Names op/library/scalar, as bench.cpp's, so benchmarks/report.py puts them in its table.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#define GLM_FORCE_INTRINSICS
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <quatframe/quatframe.hpp>

#include "bench_util.hpp"

namespace {

using quatframe_bench::kPool;

/// Sophus-style SE3: a unit quaternion (Eigen's, active) and a translation.
template <typename T>
struct SophusSE3 {
  Eigen::Quaternion<T> q;
  Eigen::Matrix<T, 3, 1> t;
};

template <typename T>
Eigen::Matrix<T, 3, 3> hat(const Eigen::Matrix<T, 3, 1>& w) {
  Eigen::Matrix<T, 3, 3> m;
  m << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return m;
}

/// SE3::exp((υ, ω)) as Sophus documents it.
template <typename T>
SophusSE3<T> sophus_exp(const Eigen::Matrix<T, 6, 1>& a) {
  const Eigen::Matrix<T, 3, 1> upsilon = a.template head<3>();
  const Eigen::Matrix<T, 3, 1> omega = a.template tail<3>();
  const T theta_sq = omega.squaredNorm();
  const T theta = std::sqrt(theta_sq);
  const T half = theta / T(2);
  T real, imag;
  if (theta < Eigen::NumTraits<T>::epsilon()) {
    real = T(1) - T(1) / T(8) * theta_sq;
    imag = T(0.5) - T(1) / T(48) * theta_sq;
  } else {
    real = std::cos(half);
    imag = std::sin(half) / theta;
  }
  SophusSE3<T> x;
  x.q = Eigen::Quaternion<T>(real, imag * omega.x(), imag * omega.y(), imag * omega.z());
  const Eigen::Matrix<T, 3, 3> big = hat(omega);
  Eigen::Matrix<T, 3, 3> v;
  if (theta < Eigen::NumTraits<T>::epsilon()) {
    v = Eigen::Matrix<T, 3, 3>::Identity() + T(0.5) * big;
  } else {
    v = Eigen::Matrix<T, 3, 3>::Identity() + (T(1) - std::cos(theta)) / theta_sq * big +
        (theta - std::sin(theta)) / (theta_sq * theta) * (big * big);
  }
  x.t = v * upsilon;
  return x;
}

/// SE3::log as Sophus documents it.
template <typename T>
Eigen::Matrix<T, 6, 1> sophus_log(const SophusSE3<T>& x) {
  const T n = x.q.vec().norm();
  const T w = x.q.w();
  T two_atan_nbyw_by_n;
  if (n < Eigen::NumTraits<T>::epsilon()) {
    two_atan_nbyw_by_n = T(2) / w - T(2) / T(3) * n * n / (w * w * w);
  } else {
    two_atan_nbyw_by_n = (std::abs(w) < Eigen::NumTraits<T>::epsilon() ? (w > 0 ? T(EIGEN_PI) : -T(EIGEN_PI))
                                                                       : T(2) * std::atan(n / w)) /
                         n;
  }
  const T theta = two_atan_nbyw_by_n * n;
  const Eigen::Matrix<T, 3, 1> omega = two_atan_nbyw_by_n * x.q.vec();
  const Eigen::Matrix<T, 3, 3> big = hat(omega);
  Eigen::Matrix<T, 3, 3> v_inv;
  if (std::abs(theta) < Eigen::NumTraits<T>::epsilon()) {
    v_inv = Eigen::Matrix<T, 3, 3>::Identity() - T(0.5) * big + T(1) / T(12) * (big * big);
  } else {
    const T half = T(0.5) * theta;
    v_inv = Eigen::Matrix<T, 3, 3>::Identity() - T(0.5) * big +
            (T(1) - T(0.5) * theta * std::cos(half) / std::sin(half)) / (theta * theta) * (big * big);
  }
  Eigen::Matrix<T, 6, 1> a;
  a << v_inv * x.t, omega;
  return a;
}

template <typename T>
struct Se3Pool {
  std::vector<quatframe::se3::Vector6<T>> xi;
  std::vector<quatframe::RigidTransform<T>> x, y;
  std::vector<SophusSE3<T>> sx;
  std::vector<quatframe::DualQuaternion<T>> dx, dy;
  std::vector<glm::tdualquat<T>> gx, gy;
  std::vector<quatframe::Vector3<T>> p;
  std::vector<glm::vec<3, T>> gp;
  std::vector<T> s;
  Se3Pool() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < kPool; ++i) {
      quatframe::se3::Vector6<T> a;
      for (int k = 0; k < 6; ++k) a(k) = T(u(rng));
      xi.push_back(a);
      x.push_back(quatframe::se3::exp(a));
      quatframe::se3::Vector6<T> b;
      for (int k = 0; k < 6; ++k) b(k) = T(u(rng));
      y.push_back(quatframe::se3::exp(b));
      const auto& r = x.back();
      // The same transform for the Sophus formulas (active quaternion: the conjugate).
      sx.push_back({Eigen::Quaternion<T>(r.rotation.w(), -r.rotation.x(), -r.rotation.y(), -r.rotation.z()),
                    r.translation});
      dx.push_back(quatframe::dual_quaternion_from(x.back()));
      dy.push_back(quatframe::dual_quaternion_from(y.back()));
      const auto glm_of = [](const quatframe::RigidTransform<T>& t) {
        return glm::tdualquat<T>(glm::qua<T>(t.rotation.w(), t.rotation.x(), t.rotation.y(), t.rotation.z()),
                                 glm::vec<3, T>(t.translation.x(), t.translation.y(), t.translation.z()));
      };
      gx.push_back(glm_of(x.back()));
      gy.push_back(glm_of(y.back()));
      p.emplace_back(T(u(rng)), T(u(rng)), T(u(rng)));
      gp.emplace_back(p.back().x(), p.back().y(), p.back().z());
      s.push_back(T((u(rng) + 1) / 2));
    }
  }
};
template <typename T>
const Se3Pool<T>& se3_pool() {
  static const Se3Pool<T> p;
  return p;
}

using quatframe_bench::throughput;

template <typename T> void se3_exp_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return quatframe::se3::exp(P.xi[i]); }); }
template <typename T> void se3_exp_sophus_formulas(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return sophus_exp(P.xi[i]); }); }
template <typename T> void se3_log_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return quatframe::se3::log(P.x[i]); }); }
template <typename T> void se3_log_sophus_formulas(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return sophus_log(P.sx[i]); }); }
template <typename T> void se3_act_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return P.x[i].apply_to_point(P.p[i]); }); }
template <typename T> void se3_act_sophus_formulas(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return quatframe::Vector3<T>(P.sx[i].q * P.p[i] + P.sx[i].t); }); }
template <typename T> void se3_act_glm(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return P.gx[i] * P.gp[i]; }); }
template <typename T> void dualquat_product_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return P.dx[i] * P.dy[i]; }); }
template <typename T> void dualquat_product_glm(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return P.gx[i] * P.gy[i]; }); }
template <typename T> void dualquat_act_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return quatframe::transform_point(P.dx[i], P.p[i]); }); }
template <typename T> void dualquat_act_glm(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return P.gx[i] * P.gp[i]; }); }
template <typename T> void sclerp_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return quatframe::sclerp(P.dx[i], P.dy[i], P.s[i]); }); }
template <typename T> void se3_sclerp_quatframe(benchmark::State& s) { const auto& P = se3_pool<T>(); throughput(s, [&](int i) { return quatframe::se3::sclerp(P.x[i], P.y[i], P.s[i]); }); }

#define QF_SE3(op, lib)                                                            \
  BENCHMARK_TEMPLATE(op##_##lib, double)->Name(#op "/" #lib "/double");            \
  BENCHMARK_TEMPLATE(op##_##lib, float)->Name(#op "/" #lib "/float");

QF_SE3(se3_exp, quatframe)
QF_SE3(se3_exp, sophus_formulas)
QF_SE3(se3_log, quatframe)
QF_SE3(se3_log, sophus_formulas)
QF_SE3(se3_act, quatframe)
QF_SE3(se3_act, sophus_formulas)
QF_SE3(se3_act, glm)
QF_SE3(dualquat_product, quatframe)
QF_SE3(dualquat_product, glm)
QF_SE3(dualquat_act, quatframe)
QF_SE3(dualquat_act, glm)
QF_SE3(sclerp, quatframe)
QF_SE3(se3_sclerp, quatframe)

}  // namespace
