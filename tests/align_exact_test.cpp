// Wahba's problem with one pair held exactly (an infinite weight, scipy 1.11's primary vector):
// the pair is aligned to rounding, the turn about it is the best one (against a fine scan of
// every turn about it), noise-free data give the true rotation, and a hand-worked case.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <quatframe/estimation.hpp>

#include "test_helpers.hpp"

namespace {

using qf_test::code_of;
using qf_test::near_mat;
using qf_test::same_rotation;
using quatframe::Quaternion;
using V3 = Eigen::Vector3d;
const double inf = std::numeric_limits<double>::infinity();

TEST(AlignExact, HandWorkedTurnAboutTheExactPair) {
  // x is held on x; y is seen turned by 30° about x (active) in B, with weight 1: the best fit is
  // the 30° turn, whatever the weight of a third pair on the x axis.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const std::vector<V3> a = {V3(1, 0, 0), V3(0, 1, 0), V3(2, 0, 0)};
  const std::vector<V3> b = {V3(1, 0, 0), V3(0, c, s), V3(2, 0, 0)};
  const auto r = quatframe::align_directions(a, b, {inf, 1.0, 5.0});
  EXPECT_TRUE(r.unique);
  // Active turn by +30° about x: the frame rotation (cos 15°, sin 15°, 0, 0).
  EXPECT_TRUE(same_rotation(r.rotation, Quaternion<double>(std::cos(M_PI / 12), std::sin(M_PI / 12), 0, 0), 1e-16));
  EXPECT_LT(r.rssd, 1e-15);
  EXPECT_FALSE(r.covariance.has_value());
}

TEST(AlignExact, HoldsThePairAndFitsTheRestBest) {
  std::mt19937_64 gen(17);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const Quaternion<double> truth = Quaternion<double>(n(gen), n(gen), n(gen), n(gen)).normalized();
    const Eigen::Matrix3d m = quatframe::matrix_from_quaternion(truth);
    std::vector<V3> a, b;
    std::vector<double> w;
    for (int i = 0; i < 6; ++i) {
      const V3 ai = V3(n(gen), n(gen), n(gen)).normalized();
      a.push_back(ai);
      b.push_back((m * ai + 0.05 * V3(n(gen), n(gen), n(gen))).normalized());  // noisy
      w.push_back(i == 2 ? inf : 0.5 + std::abs(n(gen)));
    }
    const auto r = quatframe::align_directions(a, b, w);
    const Eigen::Matrix3d got = quatframe::matrix_from_quaternion(r.rotation);
    EXPECT_TRUE(near_mat(got * a[2], b[2], 1e-15));  // the exact pair, to rounding
    // No turn about b[2] does better on the others (a scan of 20000 turns).
    const auto loss = [&](const Eigen::Matrix3d& mm) {
      double sum = 0;
      for (int i = 0; i < 6; ++i) {
        if (i != 2) sum += w[i] * (b[i] - mm * a[i]).squaredNorm();
      }
      return sum;
    };
    EXPECT_NEAR(std::sqrt(loss(got)), r.rssd, 1e-14);
    for (int k = 0; k < 20000; ++k) {
      const double t = 2 * M_PI * k / 20000;
      const Eigen::Matrix3d turn = Eigen::AngleAxisd(t, b[2]).toRotationMatrix();
      EXPECT_LE(loss(got), loss(turn * got) + 1e-12);
    }
    // Noise-free: the true rotation.
    std::vector<V3> exact_b;
    exact_b.reserve(a.size());
    for (const V3& ai : a) exact_b.push_back(m * ai);
    EXPECT_TRUE(same_rotation(quatframe::align_directions(a, exact_b, w).rotation, truth, 1e-15));
  }
}

TEST(AlignExact, DegenerateAndBadInput) {
  // Every other pair on the exact pair's line: no turn is preferred (unique = false), the minimal rotation.
  const std::vector<V3> a = {V3(0, 0, 1), V3(0, 0, 2)};
  const std::vector<V3> b = {V3(1, 0, 0), V3(3, 0, 0)};
  const auto r = quatframe::align_directions(a, b, {inf, 1.0});
  EXPECT_FALSE(r.unique);
  EXPECT_TRUE(near_mat(quatframe::matrix_from_quaternion(r.rotation) * a[0], b[0], 1e-15));
  EXPECT_EQ(code_of([&] { (void)quatframe::align_directions(a, b, {inf, inf}); }), quatframe::ErrorCode::bad_weight);
  EXPECT_EQ(code_of([&] { (void)quatframe::align_directions(a, b, {inf, -1.0}); }), quatframe::ErrorCode::bad_weight);
  EXPECT_EQ(code_of([&] {
              (void)quatframe::align_directions({V3(0, 0, 0), V3(1, 0, 0)}, b, {inf, 1.0});
            }),
            quatframe::ErrorCode::zero_norm);
}

}  // namespace
