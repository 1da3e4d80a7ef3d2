// The nearest rotation: against an independent algorithm (Higham's Newton iteration for the
// orthogonal polar factor, in long double), scaled rotations exactly, minimality against
// perturbed rotations, and the refusals (mirrors, singular matrices, NaN).
#include <random>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <quatframe/nearest_rotation.hpp>
#include <quatframe/quatframe.hpp>

#include "test_helpers.hpp"

namespace {

using qf_test::code_of;
using qf_test::near_mat;
using qf_test::same_rotation;
using quatframe::ErrorCode;
using quatframe::Quaternion;
using LD = long double;
using M3 = Eigen::Matrix<LD, 3, 3>;
namespace so3 = quatframe::so3;

/// X ← (X + X⁻ᵀ)/2 until it stops changing: the orthogonal polar factor of a nonsingular matrix
/// (Higham 1986), quadratically convergent; for det > 0 the nearest rotation.
M3 newton_polar(const M3& m) {
  M3 x = m;
  for (int i = 0; i < 100; ++i) {
    M3 next = (x + M3(x.inverse().transpose())) / 2;
    if ((next - x).cwiseAbs().maxCoeff() < 1e-19L) return next;
    x = next;
  }
  return x;
}

TEST(NearestRotation, AgreesWithTheNewtonPolarIteration) {
  std::mt19937_64 gen(42);
  std::uniform_real_distribution<LD> u(-1, 1);
  int tested = 0;
  for (int i = 0; i < 200; ++i) {
    M3 m;
    for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = u(gen);
    if (m.determinant() < 0.05L) continue;  // mirrors are refused; near-singular ones converge slowly
    const auto got = quatframe::nearest_rotation(m);
    const M3 want = newton_polar(m);
    EXPECT_TRUE(near_mat(got.matrix, want, 1e-17)) << m;
    EXPECT_NEAR(static_cast<double>(got.distance), static_cast<double>((m - want).norm()), 1e-17);
    EXPECT_TRUE(near_mat(quatframe::matrix_from_quaternion(got.rotation), want, 1e-17));
    ++tested;
  }
  EXPECT_GT(tested, 50);
}

TEST(NearestRotation, IsNearerThanAnyPerturbedRotation) {
  M3 m;
  m << 1.2L, 0.3L, -0.1L, 0.05L, 0.8L, 0.4L, 0.2L, -0.3L, 1.1L;  // sheared and scaled, det > 0
  const auto best = quatframe::nearest_rotation(m);
  std::mt19937_64 gen(7);
  std::normal_distribution<LD> n(0, 1e-3L);
  for (int i = 0; i < 200; ++i) {
    const Quaternion<LD> other = best.rotation * so3::exp(Eigen::Matrix<LD, 3, 1>(n(gen), n(gen), n(gen)));
    EXPECT_LT(best.distance, (m - quatframe::matrix_from_quaternion(other)).norm());
  }
}

TEST(NearestRotation, OfARotationAndOfAScaledRotation) {
  const Quaternion<double> q = Quaternion<double>(0.3, -0.5, 0.7, 0.1).normalized();
  const Eigen::Matrix3d r = quatframe::matrix_from_quaternion(q);
  const auto same = quatframe::nearest_rotation(r);
  EXPECT_TRUE(same_rotation(same.rotation, q, 1e-15));
  EXPECT_LT(same.distance, 1e-15);
  // s·R: the rotation R, moved by |s − 1|·√3, singular values all s (scipy's from_matrix gives R too).
  const auto scaled = quatframe::nearest_rotation(Eigen::Matrix3d(2.5 * r));
  EXPECT_TRUE(same_rotation(scaled.rotation, q, 1e-15));
  EXPECT_NEAR(scaled.distance, 1.5 * std::sqrt(3.0), 1e-14);
  EXPECT_TRUE(near_mat(scaled.singular_values, Eigen::Vector3d(2.5, 2.5, 2.5), 1e-14));
  EXPECT_TRUE(same_rotation(quatframe::quaternion_from_matrix_projected(Eigen::Matrix3d(0.01 * r)), q, 1e-15));
}

TEST(NearestRotation, TypedForm) {
  struct A {};
  struct B {};
  Eigen::Matrix3d m = quatframe::matrix_from_quaternion(Quaternion<double>(0.9, 0.1, -0.3, 0.2).normalized());
  m(0, 1) += 1e-3;  // drifted: refused by from_matrix at its default tolerance, accepted here
  EXPECT_EQ(code_of([&] { (void)quatframe::FrameRotation<B, A>::from_matrix(m); }), ErrorCode::not_orthonormal);
  const quatframe::FrameRotation<B, A> r = quatframe::nearest_frame_rotation<B, A>(m);
  EXPECT_TRUE(near_mat(r.matrix(), quatframe::nearest_rotation(m).matrix, 0));
}

TEST(NearestRotation, RefusesMirrorsSingularMatricesAndNaN) {
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(2, 2) = -1;
  EXPECT_EQ(code_of([&] { (void)quatframe::nearest_rotation(mirror); }), ErrorCode::reflection);
  try {
    (void)quatframe::nearest_rotation(mirror);
  } catch (const quatframe::Error& e) {
    EXPECT_NE(std::string(e.what()).find("mirrors a frame"), std::string::npos) << e.what();
  }
  Eigen::Matrix3d flat = Eigen::Matrix3d::Identity();
  flat(2, 2) = 0;
  EXPECT_EQ(code_of([&] { (void)quatframe::nearest_rotation(flat); }), ErrorCode::reflection);
  try {
    (void)quatframe::nearest_rotation(flat);
  } catch (const quatframe::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not unique"), std::string::npos) << e.what();
  }
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(1, 2) = std::nan("");
  try {
    (void)quatframe::nearest_rotation(bad);
    ADD_FAILURE() << "did not throw";
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::non_finite);
    EXPECT_NE(std::string(e.what()).find("(2,3)"), std::string::npos) << e.what();
  }
}

}  // namespace
