// Representations: matrix, axis–angle, rotation vector, and their validation.
// References: Eigen's own (active) quaternion and angle-axis code, and closed forms by hand.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "test_helpers.hpp"

namespace {

using quatframe::ErrorCode;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using M = quatframe::Matrix3<double>;
const double pi = std::acos(-1.0);
constexpr double eps = std::numeric_limits<double>::epsilon();

using qf_test::code_of;

Q random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Q(n(rng), n(rng), n(rng), n(rng)).normalized();
}

TEST(Matrix, MatchesEigenForTheSameCoefficients) {
  // The seed's ③ is the standard matrix of the quaternion's coefficients, so Eigen's
  // toRotationMatrix of the same (w, x, y, z) is an independent reference.
  std::mt19937_64 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Q q = random_unit(rng);
    const Eigen::Quaterniond e(q.w(), q.x(), q.y(), q.z());
    EXPECT_TRUE(qf_test::near_mat(quatframe::matrix_from_quaternion(q), e.toRotationMatrix(), 4 * eps));
  }
}

TEST(Matrix, ToQuaternionIsExactNear180Degrees) {
  // Rotations by π − δ about random axes: the reference quaternion comes from cos/sin of the
  // half angle, the matrix from Eigen's AngleAxis (both independent of Shepperd's method).
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n;
  for (double delta : {0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-4}) {
    for (int i = 0; i < 200; ++i) {
      const V axis = V(n(rng), n(rng), n(rng)).normalized();
      const double angle = pi - delta;
      const M m = Eigen::AngleAxisd(-angle, axis).toRotationMatrix();  // frame: ^A_B M of B = A turned by angle
      const Q want(std::cos(angle / 2), -std::sin(angle / 2) * axis);
      const Q got = quatframe::quaternion_from_matrix(m);
      EXPECT_GE(got.w(), 0.0);
      EXPECT_TRUE(qf_test::same_rotation(got, want, 8 * eps)) << "delta " << delta;
    }
  }
}

TEST(Matrix, ToQuaternionIsExactNearIdentity) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (double angle : {0.0, 1e-12, 1e-8, 1e-3}) {
    const V axis = V(n(rng), n(rng), n(rng)).normalized();
    const M m = Eigen::AngleAxisd(-angle, axis).toRotationMatrix();
    const Q want(std::cos(angle / 2), -std::sin(angle / 2) * axis);
    EXPECT_TRUE(qf_test::near_quat(quatframe::quaternion_from_matrix(m), want, 4 * eps));
  }
}

TEST(Matrix, RejectsWhatIsNoRotation) {
  M scaled = M::Identity() * 1.01;
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_matrix(scaled); }), ErrorCode::not_orthonormal);
  M sheared = M::Identity();
  sheared(0, 1) = 1e-3;
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_matrix(sheared); }), ErrorCode::not_orthonormal);
  M mirror = M::Identity();
  mirror(2, 2) = -1;
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_matrix(mirror); }), ErrorCode::reflection);
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_matrix(M(-M::Identity())); }), ErrorCode::reflection);
  M with_nan = M::Identity();
  with_nan(1, 2) = std::nan("");
  try {
    (void)quatframe::quaternion_from_matrix(with_nan);
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::non_finite);
    EXPECT_STREQ(e.what(), "matrix entry (2,3) is NaN or infinite");
  }
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_matrix(M(M::Zero())); }), ErrorCode::not_orthonormal);
}

TEST(Matrix, ToleranceIsDocumentedAndAdjustable) {
  EXPECT_EQ(quatframe::default_tolerance<double>(), 1e-6);
  EXPECT_NEAR(quatframe::default_tolerance<float>(), 64 * std::numeric_limits<float>::epsilon(), 1e-12);
  // Six printed digits of a 45° turn pass at the default tolerance.
  const double c = 0.707107;
  M printed;
  printed << c, -c, 0, c, c, 0, 0, 0, 1;
  const Q q = quatframe::quaternion_from_matrix(printed);
  EXPECT_NEAR(q.norm(), 1.0, eps);
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_matrix(printed, 1e-9); }), ErrorCode::not_orthonormal);
}

TEST(AxisAngle, FrameQuaternionHasTheSeedsMinusSign) {
  const V n = V(1, 2, 2) / 3;
  const double t = 1.2;
  EXPECT_TRUE(qf_test::near_quat(quatframe::quaternion_from_axis_angle(n, t), Q(std::cos(t / 2), -std::sin(t / 2) * n),
                                 2 * eps));
  // and it is the conjugate of Eigen's active AngleAxis quaternion
  const Eigen::Quaterniond active(Eigen::AngleAxisd(t, n));
  EXPECT_TRUE(qf_test::near_quat(quatframe::quaternion_from_axis_angle(n, t),
                                 Q(active.w(), -active.x(), -active.y(), -active.z()), 2 * eps));
}

TEST(AxisAngle, RoundTripAndRanges) {
  const V n = V(-2, 3, 6) / 7;
  for (double t : {1e-12, 0.3, 2.0, pi - 1e-9, pi}) {
    const auto aa = quatframe::axis_angle_from_quaternion(quatframe::quaternion_from_axis_angle(n, t));
    EXPECT_NEAR(aa.angle, t, 4 * eps);
    if (t < pi) {
      EXPECT_TRUE(qf_test::near_mat(aa.axis, n, t < 1e-6 ? 1e-4 : 8 * eps));
    }
  }
  // A negative angle is the opposite axis.
  const auto neg = quatframe::axis_angle_from_quaternion(quatframe::quaternion_from_axis_angle(n, -0.5));
  EXPECT_NEAR(neg.angle, 0.5, 2 * eps);
  EXPECT_TRUE(qf_test::near_mat(neg.axis, V(-n), 2 * eps));
  const auto id = quatframe::axis_angle_from_quaternion(Q());
  EXPECT_EQ(id.angle, 0.0);
  EXPECT_EQ(id.axis, V(1, 0, 0));
}

TEST(AxisAngle, RejectsBadAxes) {
  EXPECT_EQ(code_of([] { (void)quatframe::quaternion_from_axis_angle(V(0, 0, 0), 1.0); }), ErrorCode::zero_norm);
  EXPECT_EQ(code_of([] { (void)quatframe::quaternion_from_axis_angle(V(1, 1, 0), 1.0); }), ErrorCode::not_unit);
  EXPECT_EQ(code_of([] { (void)quatframe::quaternion_from_axis_angle(V(1, 0, std::nan("")), 1.0); }),
            ErrorCode::non_finite);
  EXPECT_EQ(code_of([] { (void)quatframe::quaternion_from_axis_angle(V(1, 0, 0), HUGE_VAL); }), ErrorCode::non_finite);
}

TEST(RotationVector, TinyAnglesAreExact) {
  // r = 1e-12 · n: q = (cos θ/2, −sin(θ/2)·n), and sin(θ/2) = θ/2 to far below ε at θ = 1e-12.
  const V n = V(2, -3, 6) / 7;
  for (double t : {1e-300, 1e-20, 1e-12, 1e-8, 1e-4}) {
    const Q q = quatframe::quaternion_from_rotation_vector(V(t * n));
    const Q want(std::cos(t / 2), -std::sin(t / 2) * n);
    EXPECT_LE((q.vec() - want.vec()).norm(), 2 * eps * want.vec().norm()) << t;
    EXPECT_NEAR(q.w(), want.w(), eps);
    const V back = quatframe::rotation_vector_from_quaternion(q);
    EXPECT_LE((back - t * n).norm(), 4 * eps * t) << t;
  }
  EXPECT_EQ(quatframe::rotation_vector_from_quaternion(Q()), V(0, 0, 0));
}

TEST(RotationVector, HugeButFiniteIsARotation) {
  // Found by tests/fuzz/fuzz_conversions: ‖r‖² overflowed to Inf and the result was NaN.
  const V r(3.5e-323, 0, -3.105036189616867e+231);
  const Q q = quatframe::quaternion_from_rotation_vector(r);
  EXPECT_TRUE(q.wxyz().allFinite());
  EXPECT_NEAR(q.norm(), 1.0, 4 * eps);
  EXPECT_NEAR(std::abs(q.w()), std::abs(std::cos(3.105036189616867e+231 / 2)), 4 * eps);
  EXPECT_EQ(q.x(), 0.0);  // the axis is −z (x underflows to 0 against 3e231)
  EXPECT_EQ(q.y(), 0.0);
}

TEST(RotationVector, NormBeyondTheLargestDoubleIsRejected) {
  try {
    (void)quatframe::quaternion_from_rotation_vector(V(-1.6e308, -1.7e308, 0));
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::non_finite);
  }
}

TEST(AxisAngle, SubnormalVectorPartStillGivesAUnitAxis) {
  // Found by fuzzing: ‖v‖ of subnormal components is itself imprecise; the axis must not be.
  const Q q = Q(1, 0, 2.42764e-319, 1.186e-321).normalized();
  const auto aa = quatframe::axis_angle_from_quaternion(q);
  EXPECT_NEAR(aa.axis.norm(), 1.0, 2 * eps);
  (void)quatframe::quaternion_from_axis_angle(aa.axis, aa.angle);  // passes the unit check
}

TEST(RotationVector, NearPi) {
  const V n = V(2, -3, 6) / 7;
  for (double t : {pi - 1e-7, pi}) {
    const V back = quatframe::rotation_vector_from_quaternion(quatframe::quaternion_from_rotation_vector(V(t * n)));
    EXPECT_TRUE(qf_test::near_mat(back, V(t * n), 16 * eps)) << t;
  }
}

TEST(UnitQuaternion, CheckAndCanonical) {
  EXPECT_EQ(code_of([] { quatframe::check_unit_quaternion(Q(0, 0, 0, 0)); }), ErrorCode::zero_norm);
  EXPECT_EQ(code_of([] { quatframe::check_unit_quaternion(Q(1, 1, 0, 0)); }), ErrorCode::not_unit);
  EXPECT_EQ(code_of([] { quatframe::check_unit_quaternion(Q(std::nan(""), 0, 0, 0)); }), ErrorCode::non_finite);
  quatframe::check_unit_quaternion(Q(1 + 5e-7, 0, 0, 0));
  EXPECT_EQ(quatframe::canonical(Q(-0.5, 0.5, -0.5, 0.5)), Q(0.5, -0.5, 0.5, -0.5));
  EXPECT_EQ(quatframe::canonical(Q(0, -1, 0, 0)), Q(0, 1, 0, 0));
  EXPECT_EQ(quatframe::canonical(Q(0, 0, 0, -1)), Q(0, 0, 0, 1));
  EXPECT_EQ(quatframe::canonical(Q(0, 0.6, -0.8, 0)), Q(0, 0.6, -0.8, 0));
}

}  // namespace
