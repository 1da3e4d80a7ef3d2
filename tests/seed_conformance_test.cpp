// The seed's worked example (READING.md ① to ⑥), every value an assertion, exact to 1e-15.
// References are the hand-worked values of READING.md, never the code under test.
#include <cmath>

#include "test_helpers.hpp"

namespace {

using quatframe::EulerFrame;
using quatframe::EulerSequence;
using quatframe::FrameRotation;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using M = quatframe::Matrix3<double>;
using qf_test::near_mat;
using qf_test::near_quat;

struct A {};
struct B {};
struct C {};

constexpr double kTol = 1e-15;
const double h = std::sqrt(2.0) / 2;  // √2/2
const double pi = std::acos(-1.0);

// ① B = A turned +90° about A's z; C = A turned +90° about A's y.
const auto B_from_A = FrameRotation<B, A>::from_axis_angle(V(0, 0, 1), pi / 2);
const auto C_from_A = FrameRotation<C, A>::from_axis_angle(V(0, 1, 0), pi / 2);

M rows(double a, double b, double c, double d, double e, double f, double g, double hh, double i) {
  M m;
  m << a, b, c, d, e, f, g, hh, i;
  return m;
}

TEST(Seed1Construct, FrameQuaternionsFromAxisAngle) {
  EXPECT_TRUE(near_quat(B_from_A.quaternion(), Q(h, 0, 0, -h), kTol));
  EXPECT_TRUE(near_quat(C_from_A.quaternion(), Q(h, 0, -h, 0), kTol));
}

TEST(Seed2Transform, HamiltonProductAsPrinted) {
  // i⊗j = k, j⊗i = −k, and a product worked through the printed formula by hand.
  EXPECT_EQ(Q(0, 1, 0, 0) * Q(0, 0, 1, 0), Q(0, 0, 0, 1));
  EXPECT_EQ(Q(0, 0, 1, 0) * Q(0, 1, 0, 0), Q(0, 0, 0, -1));
  EXPECT_EQ(Q(1, 2, 3, 4) * Q(5, 6, 7, 8), Q(-60, 12, 30, 24));
}

TEST(Seed2Transform, XAxisOfAInBAndC) {
  const Q x_A = Q::pure(V(1, 0, 0));
  const Q q_AB = B_from_A.quaternion();
  const Q q_AC = C_from_A.quaternion();
  // ^A_B q ⊗ (0,1,0,0) ⊗ (^A_B q)* = (0, 0, −1, 0): −y of B.
  EXPECT_TRUE(near_quat(q_AB * x_A * q_AB.conjugate(), Q(0, 0, -1, 0), kTol));
  EXPECT_TRUE(near_mat(B_from_A * V(1, 0, 0), V(0, -1, 0), kTol));
  // In C: (0, 0, 0, 1): z of C.
  EXPECT_TRUE(near_quat(q_AC * x_A * q_AC.conjugate(), Q(0, 0, 0, 1), kTol));
  EXPECT_TRUE(near_mat(C_from_A * V(1, 0, 0), V(0, 0, 1), kTol));
}

TEST(Seed2Transform, CompositionBToC) {
  // Errata 2: ^B_C q = ^A_C q ⊗ (^A_B q)⁻¹ = (1/2, −1/2, −1/2, 1/2).
  const Q by_hand = C_from_A.quaternion() * B_from_A.quaternion().inverse();
  EXPECT_TRUE(near_quat(by_hand, Q(0.5, -0.5, -0.5, 0.5), kTol));
  const FrameRotation<C, B> C_from_B = C_from_A * B_from_A.inverse();
  EXPECT_TRUE(near_quat(C_from_B.quaternion(), Q(0.5, -0.5, -0.5, 0.5), kTol));
  // B's x axis seen in C: (0, 1, 0) = y of C.
  EXPECT_TRUE(near_mat(C_from_B * V(1, 0, 0), V(0, 1, 0), kTol));
  const Q q = C_from_B.quaternion();
  EXPECT_TRUE(near_quat(q * Q::pure(V(1, 0, 0)) * q.conjugate(), Q(0, 0, 1, 0), kTol));
  // ^A_C = ^B_C ⊗ ^A_B and ^B_A = (^A_B)*.
  EXPECT_TRUE(near_quat((C_from_B * B_from_A).quaternion(), Q(h, 0, -h, 0), kTol));
  EXPECT_TRUE(near_quat(B_from_A.inverse().quaternion(), Q(h, 0, 0, h), kTol));
}

TEST(Seed3Matrix, FromQuaternion) {
  EXPECT_TRUE(near_mat(B_from_A.matrix(), rows(0, 1, 0, -1, 0, 0, 0, 0, 1), kTol));
  EXPECT_TRUE(near_mat(C_from_A.matrix(), rows(0, 0, -1, 0, 1, 0, 1, 0, 0), kTol));
  // The seed's formula (errata 1 applied), evaluated term by term on ^A_B q.
  const Q q = B_from_A.quaternion();
  const double q1 = q.w(), q2 = q.x(), q3 = q.y(), q4 = q.z();
  const M printed = rows(2 * q1 * q1 - 1 + 2 * q2 * q2, 2 * (q2 * q3 - q1 * q4), 2 * (q2 * q4 + q1 * q3),
                         2 * (q2 * q3 + q1 * q4), 2 * q1 * q1 - 1 + 2 * q3 * q3, 2 * (q3 * q4 - q1 * q2),
                         2 * (q2 * q4 - q1 * q3), 2 * (q3 * q4 + q1 * q2), 2 * q1 * q1 - 1 + 2 * q4 * q4);
  EXPECT_TRUE(near_mat(B_from_A.matrix(), printed, kTol));
}

TEST(Seed3Matrix, ColumnsAreAxesOfAInB) {
  const M m = B_from_A.matrix();
  EXPECT_TRUE(near_mat(m.col(0), V(0, -1, 0), kTol));  // x_A = −y_B
  EXPECT_TRUE(near_mat(m.col(1), V(1, 0, 0), kTol));   // y_A = x_B
  EXPECT_TRUE(near_mat(m.col(2), V(0, 0, 1), kTol));   // z_A = z_B
}

TEST(Seed4MatrixTransform, TransformAndCompose) {
  EXPECT_TRUE(near_mat(B_from_A.matrix() * V(1, 0, 0), V(0, -1, 0), kTol));
  EXPECT_TRUE(near_mat(C_from_A.matrix() * V(1, 0, 0), V(0, 0, 1), kTol));
  const M M_BC = rows(0, 0, -1, 1, 0, 0, 0, -1, 0);
  // Errata 3: ^B_C M = ^A_C M · ^B_A M = ^A_C M · (^A_B M)ᵀ.
  EXPECT_TRUE(near_mat(C_from_A.matrix() * B_from_A.matrix().transpose(), M_BC, kTol));
  EXPECT_TRUE(near_mat((C_from_A * B_from_A.inverse()).matrix(), M_BC, kTol));
  // And back: the matrix gives ^B_C q.
  EXPECT_TRUE(near_quat(FrameRotation<C, B>::from_matrix(M_BC).quaternion(), Q(0.5, -0.5, -0.5, 0.5), kTol));
}

TEST(Seed4MatrixTransform, PrintedMatrixIsRejectedAsReflection) {
  // Errata 3: the seed prints ^B_C M with third row [0, 1, 0]: determinant −1.
  const M printed = rows(0, 0, -1, 1, 0, 0, 0, 1, 0);
  try {
    (void)FrameRotation<C, B>::from_matrix(printed);
    FAIL() << "the printed ④ matrix was accepted";
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), quatframe::ErrorCode::reflection);
    EXPECT_NE(std::string(e.what()).find("determinant -1"), std::string::npos) << e.what();
  }
}

M Rx(double t) { return rows(1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t)); }
M Ry(double t) { return rows(std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t)); }
M Rz(double t) { return rows(std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1); }

TEST(Seed5Euler, IntrinsicZyxMatches) {
  // ^B_A M = Rz(r) Ry(β) Rx(α) for zyx (r, β, α), so ^A_B M is its transpose.
  const double r = 0.3, beta = -0.7, alpha = 1.1;
  const auto B_from_A_euler =
      FrameRotation<B, A>::from_euler(V(r, beta, alpha), EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(near_mat(B_from_A_euler.matrix(), (Rz(r) * Ry(beta) * Rx(alpha)).transpose(), 4e-16));
}

TEST(Seed5Euler, CFromBByZyxMinus90_90_0) {
  const auto C_from_B =
      FrameRotation<C, B>::from_euler(V(-pi / 2, pi / 2, 0), EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(near_quat(C_from_B.quaternion(), Q(0.5, -0.5, -0.5, 0.5), kTol));
  // ^B_C M = Ry(90°)ᵀ · Rz(−90°)ᵀ = [[0,0,−1],[1,0,0],[0,−1,0]], the same as ④.
  EXPECT_TRUE(near_mat(C_from_B.matrix(), rows(0, 0, -1, 1, 0, 0, 0, -1, 0), kTol));
  EXPECT_TRUE(near_mat(Ry(pi / 2).transpose() * Rz(-pi / 2).transpose(), C_from_B.matrix(), kTol));
}

TEST(Seed5Euler, GimbalLockOfTheSeedIsReported) {
  const M M_BC = rows(0, 0, -1, 1, 0, 0, 0, -1, 0);
  const auto e = quatframe::euler_from_matrix(M_BC, EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(e.gimbal_lock);
  // β = 90° exactly; the rule: third angle 0, so the first carries the whole turn: r = −90°.
  EXPECT_NEAR(e.angles(1), pi / 2, kTol);
  EXPECT_EQ(e.angles(2), 0.0);
  EXPECT_NEAR(e.angles(0), -pi / 2, kTol);
  const auto from_quat = FrameRotation<C, B>::from_matrix(M_BC).to_euler(EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(from_quat.gimbal_lock);
  EXPECT_TRUE(near_mat(from_quat.angles, e.angles, kTol));
}

struct G {};

TEST(Seed6Relative, Method1AxisOfTurnWrittenInC) {
  // C is global; A's z written in C: ^A_C q ⊗ (0,0,0,1) ⊗ (^A_C q)* → (−1, 0, 0).
  const Q q_AC = C_from_A.quaternion();
  EXPECT_TRUE(near_quat(q_AC * Q::pure(V(0, 0, 1)) * q_AC.conjugate(), Q(0, -1, 0, 0), kTol));
  // Errata 5: (√2/2, 0, 0, √2/2) is the A→B turn in A, active sense: (^A_B q)*.
  EXPECT_TRUE(near_quat(B_from_A.quaternion().conjugate(), Q(h, 0, 0, h), kTol));
}

TEST(Seed6Relative, Method2AxisAndAngle) {
  // Attitudes in the global frame C: ^A_C q (= C_from_A) and ^B_C q (= C_from_B).
  const FrameRotation<C, B> C_from_B = C_from_A * B_from_A.inverse();
  // Errata 6: ^B_C q ⊗ (^A_C q)* = (1/2,−1/2,−1/2,1/2) ⊗ (√2/2,0,√2/2,0) = (√2/2, −√2/2, 0, 0).
  EXPECT_TRUE(near_quat(C_from_A.quaternion().conjugate(), Q(h, 0, h, 0), kTol));
  EXPECT_TRUE(near_quat(C_from_B.quaternion() * C_from_A.quaternion().conjugate(), Q(h, -h, 0, 0), kTol));
  const auto rel = quatframe::relative_rotation(C_from_A, C_from_B);
  EXPECT_NEAR(rel.angle, pi / 2, kTol);
  EXPECT_TRUE(near_mat(rel.axis_in_global, V(-1, 0, 0), kTol));  // C's −x
  EXPECT_TRUE(near_mat(rel.axis_in_first, V(0, 0, 1), kTol));    // A's own z
  EXPECT_NEAR(2 * std::asin(h), rel.angle, kTol);
}

}  // namespace
