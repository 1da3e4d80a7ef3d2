// Davenport angles: about coordinate axes they are the Euler angles (the 12 sequences, both
// frames, against euler.hpp, itself checked against scipy); about any axes the rotation is the
// product of Eigen's AngleAxis turns; scipy 1.11's test_as_davenport and
// test_as_davenport_degenerate cases (axes e1, e2 and e1 turned by λ about e2); the refusals.
#include <array>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <quatframe/davenport.hpp>
#include <quatframe/quatframe.hpp>

#include "test_helpers.hpp"

namespace {

using qf_test::code_of;
using qf_test::near_mat;
using qf_test::same_rotation;
using quatframe::EulerFrame;
using quatframe::EulerSequence;
using quatframe::Quaternion;
using V3 = Eigen::Vector3d;
using Axes = std::array<V3, 3>;

const double pi = 3.141592653589793;
const char* const sequences[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

Axes axes_of(const EulerSequence& s) { return {V3::Unit(s.axis(0)), V3::Unit(s.axis(1)), V3::Unit(s.axis(2))}; }

TEST(Davenport, AboutCoordinateAxesTheyAreTheEulerAngles) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (const char* name : sequences) {
    const EulerSequence seq = EulerSequence::parse(name);
    for (EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
      for (int i = 0; i < 50; ++i) {
        const V3 angles(u(gen), u(gen) / 2 + (seq.axis(0) == seq.axis(2) ? pi / 2 : 0), u(gen));
        const Quaternion<double> want = quatframe::quaternion_from_euler(angles, seq, frame);
        const Quaternion<double> got = quatframe::quaternion_from_davenport(axes_of(seq), angles, frame);
        EXPECT_TRUE(same_rotation(got, want, 4e-16)) << name;
        const auto back = quatframe::davenport_from_quaternion(axes_of(seq), want, frame);
        const auto euler = quatframe::euler_from_quaternion(want, seq, frame);
        // Near a lock the outer angles carry the input's rounding divided by the lock distance.
        const double tol = 2e-15 * (1 + 1 / euler.lock_distance);
        EXPECT_TRUE(near_mat(back.angles, euler.angles, tol)) << name << " " << angles.transpose();
        EXPECT_NEAR(back.lock_distance, euler.lock_distance, 2e-15);
        EXPECT_TRUE(same_rotation(quatframe::quaternion_from_davenport(axes_of(seq), back.angles, frame), want, 1e-15));
        EXPECT_FALSE(back.gimbal_lock);
      }
    }
  }
}

TEST(Davenport, AnyAxesGiveTheProductOfTheTurns) {
  std::mt19937_64 gen(12);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Axes axes = {V3(u(gen), u(gen), u(gen)).normalized(), V3(u(gen), u(gen), u(gen)).normalized(),
                       V3(u(gen), u(gen), u(gen)).normalized()};
    const V3 a(3 * u(gen), 3 * u(gen), 3 * u(gen));
    // Active turns, B's axes in A: intrinsic R = R1·R2·R3, extrinsic R = R3·R2·R1; ^A_B M = Rᵀ.
    const Eigen::Matrix3d r1 = Eigen::AngleAxisd(a(0), axes[0]).toRotationMatrix();
    const Eigen::Matrix3d r2 = Eigen::AngleAxisd(a(1), axes[1]).toRotationMatrix();
    const Eigen::Matrix3d r3 = Eigen::AngleAxisd(a(2), axes[2]).toRotationMatrix();
    EXPECT_TRUE(near_mat(
        quatframe::matrix_from_quaternion(quatframe::quaternion_from_davenport(axes, a, EulerFrame::intrinsic)),
        Eigen::Matrix3d((r1 * r2 * r3).transpose()), 2e-15));
    EXPECT_TRUE(near_mat(
        quatframe::matrix_from_quaternion(quatframe::quaternion_from_davenport(axes, a, EulerFrame::extrinsic)),
        Eigen::Matrix3d((r3 * r2 * r1).transpose()), 2e-15));
  }
}

/// scipy's axes: e1, e2, and e1 turned by λ about e2 (active, from_rotvec(λ e2).apply(e1)).
Axes lambda_axes(double lambda) { return {V3(1, 0, 0), V3(0, 1, 0), V3(std::cos(lambda), 0, -std::sin(lambda))}; }

TEST(Davenport, ScipyAsDavenportCases) {
  // test_as_davenport: first and third uniform in [−π, π], middle uniform in [0, π] shifted by −λ,
  // 20 values of λ in [0, π], both orders (extrinsic takes the axes reversed); the angles come back.
  std::mt19937_64 gen(0);
  std::uniform_real_distribution<double> outer(-pi, pi), middle(0, pi), lam(0, pi);
  for (int k = 0; k < 20; ++k) {
    const double lambda = lam(gen);
    const Axes ax = lambda_axes(lambda);
    for (EulerFrame frame : {EulerFrame::extrinsic, EulerFrame::intrinsic}) {
      const Axes axes = frame == EulerFrame::intrinsic ? ax : Axes{ax[2], ax[1], ax[0]};
      for (int i = 0; i < 100; ++i) {
        const V3 angles(outer(gen), middle(gen) - lambda, outer(gen));
        const Quaternion<double> q = quatframe::quaternion_from_davenport(axes, angles, frame);
        const auto back = quatframe::davenport_from_quaternion(axes, q, frame);
        // (scipy asserts rtol 1e-7; here 2e-15 over the lock distance, the rounding it amplifies.)
        EXPECT_TRUE(near_mat(back.angles, angles, 2e-15 * (1 + 1 / back.lock_distance)))
            << lambda << " " << angles.transpose();
      }
    }
  }
}

TEST(Davenport, ScipyDegenerateCasesReportTheLockAndRebuildTheRotation) {
  // test_as_davenport_degenerate: the middle angle at 0 or π (shifted by −λ): a lock; the angles
  // returned still give the rotation.
  std::mt19937_64 gen(0);
  std::uniform_real_distribution<double> outer(-pi, pi), lam(0, pi);
  for (int k = 0; k < 5; ++k) {
    const double lambda = lam(gen);
    const Axes ax = lambda_axes(lambda);
    for (EulerFrame frame : {EulerFrame::extrinsic, EulerFrame::intrinsic}) {
      const Axes axes = frame == EulerFrame::intrinsic ? ax : Axes{ax[2], ax[1], ax[0]};
      for (double m : {0.0, pi}) {
        const V3 angles(outer(gen), m - lambda, outer(gen));
        const Quaternion<double> q = quatframe::quaternion_from_davenport(axes, angles, frame);
        const auto back = quatframe::davenport_from_quaternion(axes, q, frame);
        EXPECT_TRUE(back.gimbal_lock) << lambda << " " << m;
        EXPECT_LT(back.lock_distance, 1e-7);
        EXPECT_TRUE(same_rotation(quatframe::quaternion_from_davenport(axes, back.angles, frame), q, 1e-12));
      }
    }
  }
  // At the lock to rounding the third angle is exactly 0 (as for Euler angles).
  const Axes zyz = {V3(0, 0, 1), V3(0, 1, 0), V3(0, 0, 1)};
  const auto locked = quatframe::davenport_from_quaternion(
      zyz, quatframe::quaternion_from_davenport(zyz, V3(0.3, 0, 0.4), EulerFrame::intrinsic), EulerFrame::intrinsic);
  EXPECT_TRUE(locked.third_zeroed);
  EXPECT_EQ(locked.angles(2), 0.0);
  EXPECT_EQ(locked.angles(1), 0.0);
  EXPECT_NEAR(locked.angles(0), 0.7, 1e-15);
}

TEST(Davenport, RefusesBadAxes) {
  const Axes not_unit = {V3(0, 0, 1), V3(0, 2, 0), V3(1, 0, 0)};
  EXPECT_EQ(code_of([&] { (void)quatframe::quaternion_from_davenport(not_unit, V3(0, 0, 0), EulerFrame::extrinsic); }),
            quatframe::ErrorCode::not_unit);
  const Axes fine = {V3(0, 0, 1), V3(0, 1, 0), V3(1, 0, 0)};
  EXPECT_EQ(
      code_of([&] { (void)quatframe::quaternion_from_davenport(fine, V3(0, std::nan(""), 0), EulerFrame::extrinsic); }),
      quatframe::ErrorCode::non_finite);
}

}  // namespace

namespace {

TEST(Davenport, AxesNotPerpendicularReachSomeRotations) {
  // The middle axis at 60° and 110° from the others: the angles rebuild the rotation for every
  // reachable one (those made from such turns), in both frames; a rotation out of reach is refused.
  std::mt19937_64 gen(21);
  std::uniform_real_distribution<double> u(-pi, pi);
  const Axes axes = {V3(1, 0, 0), V3(std::cos(pi / 3), std::sin(pi / 3), 0), V3(std::cos(1.9), 0, std::sin(1.9))};
  int locked = 0;
  for (EulerFrame frame : {EulerFrame::intrinsic, EulerFrame::extrinsic}) {
    for (int i = 0; i < 500; ++i) {
      const V3 angles(u(gen), u(gen), u(gen));
      const Quaternion<double> q = quatframe::quaternion_from_davenport(axes, angles, frame);
      const auto back = quatframe::davenport_from_quaternion(axes, q, frame);
      EXPECT_TRUE(same_rotation(quatframe::quaternion_from_davenport(axes, back.angles, frame), q, 1e-12))
          << angles.transpose() << " → " << back.angles.transpose();
      locked += back.gimbal_lock;
    }
  }
  // At an end of the middle angle's range (where u1·Rot(u2, β)·u3 is extreme, so two values of β
  // merge: β = atan2(u1·(u2 × u3), u1·u3 − (u1·u2)(u2·u3)) for the intrinsic order) the lock is
  // reported, and the rotation still rebuilds.
  const V3& u1 = axes[0];
  const V3& u3 = axes[2];
  const V3 u2 = axes[1].normalized();
  const double end = std::atan2(u1.dot(u2.cross(u3)), u1.dot(u3) - u1.dot(u2) * u2.dot(u3));
  const Quaternion<double> lock = quatframe::quaternion_from_davenport(axes, V3(0.4, end, -0.7), EulerFrame::intrinsic);
  const auto at = quatframe::davenport_from_quaternion(axes, lock, EulerFrame::intrinsic);
  EXPECT_TRUE(at.gimbal_lock);
  EXPECT_NEAR(at.angles(1), end, 1e-7);
  EXPECT_TRUE(same_rotation(quatframe::quaternion_from_davenport(axes, at.angles, EulerFrame::intrinsic), lock, 1e-12));
  EXPECT_LT(locked, 10);
  // A half turn about the third axis's normal in the first two's plane is out of reach here.
  int refused = 0;
  for (int i = 0; i < 200; ++i) {
    const Quaternion<double> q = quatframe::random_rotation<double>(gen).normalized();
    try {
      (void)quatframe::davenport_from_quaternion(axes, q, EulerFrame::intrinsic);
    } catch (const quatframe::Error& e) {
      EXPECT_EQ(e.code(), quatframe::ErrorCode::singular);
      ++refused;
    }
  }
  EXPECT_GT(refused, 0);  // not every rotation has angles about these axes
  EXPECT_LT(refused, 200);
  // Parallel first and second axes are refused.
  const Axes parallel = {V3(0, 0, 1), V3(0, 0, 1), V3(1, 0, 0)};
  EXPECT_EQ(code_of([&] {
              (void)quatframe::davenport_from_quaternion(parallel, Quaternion<double>(), EulerFrame::intrinsic);
            }),
            quatframe::ErrorCode::bad_axes);
}

}  // namespace
