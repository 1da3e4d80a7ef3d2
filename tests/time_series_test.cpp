// Time series: sign continuity restores a log with random sign flips; angular rates are exact for
// a constant rate and second order for a coning motion, against an independent reference (the
// quaternion's derivative by a fine central difference in long double, ω = −2·vec(q̇ ⊗ q*) in B),
// on even and uneven steps; bad samples are named.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <quatframe/quatframe.hpp>
#include <quatframe/time_series.hpp>

#include "test_helpers.hpp"

namespace {

using qf_test::code_of;
using qf_test::near_mat;
using quatframe::Quaternion;
using quatframe::RateFrame;
using LD = long double;
using Q = Quaternion<LD>;
using V3 = Eigen::Matrix<LD, 3, 1>;

TEST(TimeSeries, SignContinuityUndoesFlips) {
  // A smooth path (consecutive samples 0.06 rad apart), with the signs of a third of its samples
  // flipped at random: afterwards every sample is the path's own times the first sample's sign.
  std::vector<Q> smooth;
  smooth.reserve(200);
  for (int k = 0; k < 200; ++k) smooth.push_back(quatframe::so3::exp(V3(0.05L * k, 0.02L * k, -0.01L * k)));
  std::vector<Q> fixed = smooth;
  std::mt19937_64 gen(5);
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    if (gen() % 3 == 0) fixed[k] = -fixed[k];
  }
  const Q first = fixed[0];
  EXPECT_GT(quatframe::make_sign_continuous(fixed.begin(), fixed.end()), 50u);
  const LD sign = first.wxyz().dot(smooth[0].wxyz()) > 0 ? 1 : -1;
  for (std::size_t k = 0; k < fixed.size(); ++k)
    EXPECT_TRUE(near_mat(fixed[k].wxyz(), sign * smooth[k].wxyz(), 0)) << k;
  EXPECT_TRUE(near_mat(fixed[0].wxyz(), first.wxyz(), 0));  // the first is kept
  EXPECT_EQ(quatframe::make_sign_continuous(fixed.begin(), fixed.end()), 0u);
  std::vector<Q> none;
  EXPECT_EQ(quatframe::make_sign_continuous(none.begin(), none.end()), 0u);
}

/// A coning motion ^A_B q(t): B spins about its z axis while that axis precesses about A's z.
Q coning(LD t) {
  const V3 z(0, 0, 1);
  const Q precess = quatframe::quaternion_from_axis_angle(z, 0.7L * t);
  const Q tilt = quatframe::quaternion_from_axis_angle(V3(1, 0, 0), 0.4L);
  const Q spin = quatframe::quaternion_from_axis_angle(z, 2.0L * t + 0.3L * std::sin(1.3L * t));
  return spin * tilt * precess;  // A → precessed → tilted → spun = B
}

/// ω of q(t) in B (left form: q̇ = ½(0, −ω) ⊗ q, so ω = −2 vec(q̇ ⊗ q*)) or in A (right form:
/// q̇ = ½ q ⊗ (0, −ω), ω = −2 vec(q* ⊗ q̇)), q̇ by a central difference with step 1e-5 (error 1e-11).
V3 reference_rate(LD t, RateFrame frame) {
  const LD h = 1e-5L;
  const Q dq = (1 / (2 * h)) * (coning(t + h) - coning(t - h));
  const Q q = coning(t);
  return frame == RateFrame::to_frame ? V3(-2 * (dq * q.conjugate()).vec()) : V3(-2 * (q.conjugate() * dq).vec());
}

V3 reference_acceleration(LD t, RateFrame frame) {
  const LD h = 1e-4L;
  return (reference_rate(t + h, frame) - reference_rate(t - h, frame)) / (2 * h);
}

struct Errors {
  LD velocity = 0;      ///< largest over all samples
  LD acceleration = 0;  ///< largest over the samples but the two at each end
  LD acceleration_ends = 0;
};

Errors errors(const std::vector<LD>& times, RateFrame frame) {
  std::vector<Q> qs;
  qs.reserve(times.size());
  for (LD t : times) qs.push_back(coning(t));
  const auto r = quatframe::angular_rates(times, qs, frame);
  Errors e;
  const std::size_t n = times.size();
  for (std::size_t k = 0; k < n; ++k) {
    e.velocity = std::max(e.velocity, (r.velocity[k] - reference_rate(times[k], frame)).norm());
    const LD ea = (r.acceleration[k] - reference_acceleration(times[k], frame)).norm();
    if (k < 2 || k + 2 >= n) {
      e.acceleration_ends = std::max(e.acceleration_ends, ea);
    } else {
      e.acceleration = std::max(e.acceleration, ea);
    }
  }
  return e;
}

TEST(TimeSeries, RatesAreSecondOrderInBothFrames) {
  // Halving the step divides the errors by 4 (second order): the velocity everywhere, the
  // acceleration inside; at the end samples the acceleration is first order (÷ 2).
  for (RateFrame frame : {RateFrame::to_frame, RateFrame::from_frame}) {
    Errors last;
    for (int level = 0; level < 4; ++level) {
      const LD h = 0.02L / (1 << level);
      std::vector<LD> times;
      for (int k = 0; k * h <= 2.0L; ++k) times.push_back(k * h);
      const Errors e = errors(times, frame);
      EXPECT_LT(e.velocity, 2.0L * h * h) << static_cast<double>(h);
      if (level > 0) {
        EXPECT_NEAR(static_cast<double>(last.velocity / e.velocity), 4.0, 0.5) << static_cast<double>(h);
        EXPECT_NEAR(static_cast<double>(last.acceleration / e.acceleration), 4.0, 0.5) << static_cast<double>(h);
        EXPECT_NEAR(static_cast<double>(last.acceleration_ends / e.acceleration_ends), 2.0, 0.3)
            << static_cast<double>(h);
      }
      last = e;
    }
  }
}

TEST(TimeSeries, RatesOnUnevenStepsAndThroughSignFlips) {
  std::mt19937_64 gen(9);
  std::uniform_real_distribution<LD> step(0.005L, 0.015L);
  std::vector<LD> times = {0};
  while (times.back() < 2) times.push_back(times.back() + step(gen));
  const Errors e = errors(times, RateFrame::to_frame);
  EXPECT_LT(e.velocity, 2e-4L);
  EXPECT_LT(e.acceleration, 2e-3L);
  EXPECT_LT(e.acceleration_ends, 5e-2L);
  // Flipping the signs of samples changes nothing (the differences go through Log).
  std::vector<Q> qs, flipped;
  for (std::size_t k = 0; k < times.size(); ++k) {
    qs.push_back(coning(times[k]));
    flipped.push_back(k % 2 ? -qs.back() : qs.back());
  }
  const auto a = quatframe::angular_rates(times, qs, RateFrame::to_frame);
  const auto b = quatframe::angular_rates(times, flipped, RateFrame::to_frame);
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_TRUE(near_mat(a.velocity[k], b.velocity[k], 1e-15));
}

TEST(TimeSeries, AConstantRateIsExact) {
  // Exp(ω t) ⊗ q0 turns B at ω in B: exact at every sample (every Log is of a constant-rate step).
  const V3 w(0.3L, -1.1L, 0.6L);
  const Q q0 = Q(0.8L, 0.1L, -0.5L, 0.3L).normalized();
  const std::vector<LD> times = {0, 0.01L, 0.025L, 0.03L, 0.07L, 0.08L};
  std::vector<Q> qs;
  qs.reserve(times.size());
  for (LD t : times) qs.push_back(quatframe::so3::exp(V3(w * t)) * q0);
  const auto r = quatframe::angular_rates(times, qs, RateFrame::to_frame);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_TRUE(near_mat(r.velocity[k], w, 1e-15)) << k;
    EXPECT_TRUE(near_mat(r.acceleration[k], V3::Zero(), 1e-12)) << k;
  }
  // In A the same motion has the rate M(q)ᵀ ω, constant only if ω is along … — check against it.
  const auto ra = quatframe::angular_rates(times, qs, RateFrame::from_frame);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_TRUE(near_mat(ra.velocity[k], V3(quatframe::matrix_from_quaternion(qs[k]).transpose() * w), 1e-12)) << k;
  }
}

TEST(TimeSeries, LargeStepsBelowAHalfTurnAreExactEverywhere) {
  // Issue 26: with 100° steps the end samples read 280°/s (the two-step Log wrapped: 200° read as
  // 160° the other way). A constant rate ω, turned in B (Exp(ω t) ⊗ q0) or in A (q0 ⊗ Exp(ω t)),
  // is ω at every sample, ends included, for steps of 100°, 170° and 179°, even and uneven times;
  // the acceleration is 0. In double, the reference ω exact by construction.
  using D = double;
  using V = Eigen::Vector3d;
  const V axis = V(0.3, -1.1, 0.6).normalized();
  const Quaternion<D> q0 = Quaternion<D>(0.8, 0.1, -0.5, 0.3).normalized();
  const D deg = 3.14159265358979323846 / 180;
  for (const D step_deg : {100.0, 170.0, 179.0}) {
    for (const bool uneven : {false, true}) {
      std::vector<D> times = {0.0};
      for (int k = 1; k < 9; ++k) times.push_back(times.back() + (uneven && k % 3 == 1 ? 0.55 : 1.0) * 0.02);
      const V w = axis * (step_deg * deg / 0.02);  // the longest step turns step_deg
      for (RateFrame frame : {RateFrame::to_frame, RateFrame::from_frame}) {
        std::vector<Quaternion<D>> qs;
        for (D t : times) {
          const Quaternion<D> e = quatframe::so3::exp(V(w * t));
          qs.push_back(frame == RateFrame::to_frame ? e * q0 : q0 * e);
        }
        const auto r = quatframe::angular_rates(times, qs, frame);
        for (std::size_t k = 0; k < times.size(); ++k) {
          EXPECT_LT((r.velocity[k] - w).norm() / w.norm(), 1e-12)
              << step_deg << "° uneven " << uneven << " sample " << k << ": " << r.velocity[k].transpose();
          EXPECT_LT(r.acceleration[k].norm() / (w.norm() / 0.02), 1e-11) << step_deg << "° sample " << k;
        }
      }
    }
  }
}

TEST(TimeSeries, BadSamplesAreNamed) {
  const std::vector<LD> t = {0, 1, 1, 3};
  const std::vector<Q> q(4);
  EXPECT_EQ(code_of([&] { (void)quatframe::angular_rates(t, q, RateFrame::to_frame); }),
            quatframe::ErrorCode::not_increasing);
  try {
    (void)quatframe::angular_rates(t, q, RateFrame::to_frame);
  } catch (const quatframe::Error& e) {
    EXPECT_NE(std::string(e.what()).find("sample 2"), std::string::npos) << e.what();
  }
  std::vector<Q> bad(4);
  bad[3] = Q(2, 0, 0, 0);
  EXPECT_EQ(code_of([&] {
              (void)quatframe::angular_rates(std::vector<LD>{0, 1, 2, 3}, bad, RateFrame::to_frame);
            }),
            quatframe::ErrorCode::not_unit);
  EXPECT_EQ(code_of([&] {
              (void)quatframe::angular_rates(std::vector<LD>{0, 1}, std::vector<Q>(2), RateFrame::to_frame);
            }),
            quatframe::ErrorCode::too_few);
  EXPECT_EQ(code_of([&] {
              (void)quatframe::angular_rates(std::vector<LD>{0, 1, 2}, std::vector<Q>(2), RateFrame::to_frame);
            }),
            quatframe::ErrorCode::size_mismatch);
}

}  // namespace
