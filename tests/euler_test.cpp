// Euler angles, all 12 sequences, intrinsic and extrinsic. The reference is a product of
// elementary matrices written out here, independent of the quaternion code under test.
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>

#include "test_helpers.hpp"

namespace {

using quatframe::EulerFrame;
using quatframe::EulerSequence;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using M = quatframe::Matrix3<double>;
const double pi = std::acos(-1.0);
constexpr double eps = std::numeric_limits<double>::epsilon();

const char* const kSequences[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

/// The usual right-handed elementary (active) rotation about basis axis 0, 1 or 2.
M elementary(int axis, double t) {
  const double c = std::cos(t), s = std::sin(t);
  M m;
  if (axis == 0) m << 1, 0, 0, 0, c, -s, 0, s, c;
  if (axis == 1) m << c, 0, s, 0, 1, 0, -s, 0, c;
  if (axis == 2) m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

/// ^A_B M by the definition: intrinsic ^B_A M = R1 R2 R3, extrinsic ^B_A M = R3 R2 R1.
M reference_A_B(const V& a, EulerSequence s, EulerFrame f) {
  const M r1 = elementary(s.axis(0), a(0)), r2 = elementary(s.axis(1), a(1)), r3 = elementary(s.axis(2), a(2));
  const M B_A = f == EulerFrame::intrinsic ? M(r1 * r2 * r3) : M(r3 * r2 * r1);
  return B_A.transpose();
}

struct Case {
  std::string name;
  EulerFrame frame;
};

std::vector<Case> all_cases() {
  std::vector<Case> out;
  for (const char* s : kSequences) {
    out.push_back({s, EulerFrame::intrinsic});
    out.push_back({s, EulerFrame::extrinsic});
  }
  return out;
}

std::string label(const Case& c) { return c.name + (c.frame == EulerFrame::intrinsic ? " intrinsic" : " extrinsic"); }

TEST(Euler, SequenceParsing) {
  EXPECT_EQ(EulerSequence::parse("zyx"), EulerSequence::zyx());
  EXPECT_EQ(EulerSequence::parse("ZXZ").name(), "zxz");
  EXPECT_TRUE(EulerSequence::parse("zxz").is_proper());
  EXPECT_FALSE(EulerSequence::zyx().is_proper());
  for (const char* bad : {"", "zy", "zzx", "xyy", "abc", "zyxz", "x y"}) {
    try {
      (void)EulerSequence::parse(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const quatframe::Error& e) {
      EXPECT_EQ(e.code(), quatframe::ErrorCode::unknown_sequence);
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos);
    }
  }
}

TEST(Euler, FromAnglesMatchesElementaryProducts) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    for (int i = 0; i < 200; ++i) {
      const V a(u(rng), u(rng), u(rng));
      EXPECT_TRUE(
          qf_test::near_mat(quatframe::matrix_from_euler(a, seq, c.frame), reference_A_B(a, seq, c.frame), 8 * eps))
          << label(c);
    }
  }
}

TEST(Euler, ToAnglesRecoversAnglesInsideTheRanges) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-pi * 0.999, pi * 0.999);
  std::uniform_real_distribution<double> tb(-pi / 2 * 0.999, pi / 2 * 0.999);
  std::uniform_real_distribution<double> pe(pi * 0.001, pi * 0.999);
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    for (int i = 0; i < 300; ++i) {
      const V a(u(rng), seq.is_proper() ? pe(rng) : tb(rng), u(rng));
      const M ref = reference_A_B(a, seq, c.frame);
      const auto e = quatframe::euler_from_quaternion(quatframe::quaternion_from_matrix(ref), seq, c.frame);
      EXPECT_FALSE(e.gimbal_lock);
      EXPECT_TRUE(qf_test::near_mat(e.angles, a, 1e-12)) << label(c);
      EXPECT_TRUE(qf_test::near_mat(reference_A_B(e.angles, seq, c.frame), ref, 8 * eps)) << label(c);
    }
  }
}

TEST(Euler, GimbalLockEverySequenceBothSingularities) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    const std::vector<double> locks =
        seq.is_proper() ? std::vector<double>{0.0, pi} : std::vector<double>{-pi / 2, pi / 2};
    for (double middle : locks) {
      for (int i = 0; i < 50; ++i) {
        const V a(u(rng), middle, u(rng));
        const M ref = reference_A_B(a, seq, c.frame);
        // The same rule from a quaternion and from a matrix (read from its entries).
        const auto from_q =
            quatframe::euler_from_quaternion(quatframe::quaternion_from_euler(a, seq, c.frame), seq, c.frame);
        const auto from_m = quatframe::euler_from_matrix(ref, seq, c.frame);
        for (const auto& e : {from_q, from_m}) {
          EXPECT_TRUE(e.gimbal_lock) << label(c) << " middle " << middle;
          EXPECT_TRUE(e.third_zeroed) << label(c) << " middle " << middle;
          EXPECT_EQ(e.angles(2), 0.0) << label(c);
          EXPECT_EQ(e.angles(1), middle) << label(c);
          EXPECT_GT(e.angles(0), -pi);
          EXPECT_LE(e.angles(0), pi);
          EXPECT_TRUE(qf_test::near_mat(reference_A_B(e.angles, seq, c.frame), ref, 16 * eps)) << label(c);
        }
      }
    }
  }
}

TEST(Euler, NearGimbalLockStillRebuildsToFullPrecision) {
  // The lock is reported within gimbal_lock_tolerance (1e-7 rad, scipy's threshold) with its
  // distance, but no angle changes for it: they rebuild the rotation to a few ε all the same.
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    const double lock = seq.is_proper() ? 0.0 : pi / 2;
    for (double delta : {1e-13, 1e-11, 1e-9, 3e-8, 3e-7, 1e-5}) {
      for (double middle : {lock + delta, seq.is_proper() ? pi - delta : -lock + delta}) {
        const V a(u(rng), middle, u(rng));
        const M ref = reference_A_B(a, seq, c.frame);
        const auto e =
            quatframe::euler_from_quaternion(quatframe::quaternion_from_euler(a, seq, c.frame), seq, c.frame);
        EXPECT_EQ(e.gimbal_lock, delta < 1e-7) << label(c) << " delta " << delta;
        EXPECT_FALSE(e.third_zeroed) << label(c) << " delta " << delta;
        // The middle angle itself carries ~2e-16 of rounding (and √ε-size error from the
        // quaternion's rounding near the lock): the distance is the input's to that.
        EXPECT_NEAR(e.lock_distance, delta, 4e-16 + 2e-8 * std::sqrt(delta)) << label(c) << " delta " << delta;
        EXPECT_TRUE(qf_test::near_mat(reference_A_B(e.angles, seq, c.frame), ref, 16 * eps))
            << label(c) << " " << delta;
      }
    }
    // A wider tolerance flags more, and still changes no angle.
    const V a(0.3, lock - 1e-4, 0.7);
    const Q q = quatframe::quaternion_from_euler(a, seq, c.frame);
    const auto strict = quatframe::euler_from_quaternion(q, seq, c.frame);
    const auto wide = quatframe::euler_from_quaternion(q, seq, c.frame, 1e-3);
    EXPECT_FALSE(strict.gimbal_lock);
    EXPECT_TRUE(wide.gimbal_lock) << label(c);
    EXPECT_EQ(strict.angles, wide.angles);
  }
}

TEST(Euler, GimbalLockOfAQuaternionComputedElsewhere) {
  // scipy 1.10: Rotation.from_euler('ZYX', [0.3, pi/2, 0.7]).as_quat() = (x, y, z, w)
  // (0.14048043101898117, 0.6930117232058352, -0.1404804310189811, 0.6930117232058353); the
  // frame rotation is its conjugate, scalar first. In double it is at the lock to rounding (the
  // third angle is zeroed); in long double, as the tool computes, 1.8e-16 rad from it, which the
  // old 2ε band (on the half-angle terms, in long double's ε) did not report.
  const Q q(0.6930117232058353, -0.14048043101898117, -0.6930117232058352, 0.1404804310189811);
  const auto e = quatframe::euler_from_quaternion(q, EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(e.gimbal_lock);
  EXPECT_LT(e.lock_distance, 1e-15);
  using LQ = quatframe::Quaternion<long double>;
  const LQ lq(0.6930117232058353L, -0.14048043101898117L, -0.6930117232058352L, 0.1404804310189811L);
  const auto le = quatframe::euler_from_quaternion(lq, EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(le.gimbal_lock);
  EXPECT_FALSE(le.third_zeroed);
  EXPECT_GT(le.lock_distance, 1e-17L);
  EXPECT_LT(le.lock_distance, 1e-15L);
  EXPECT_NEAR(static_cast<double>(le.angles(0) - le.angles(2)), 0.3 - 0.7, 1e-8);
  // Only the difference of first and third is determined at pitch +90°: 0.3 − 0.7.
  EXPECT_NEAR(e.angles(0) - e.angles(2), 0.3 - 0.7, 1e-8);
  EXPECT_TRUE(qf_test::same_rotation(
      quatframe::quaternion_from_euler(e.angles, EulerSequence::zyx(), EulerFrame::intrinsic), q, 8 * eps));
}

TEST(Euler, FromMatrixNearGimbalLockKeepsTheMatrixPrecision) {
  // KDL's case: a matrix built from its products of sines and cosines keeps relative precision
  // in the small entries near the lock (cos of the pitch is 1.6e-10 at f = 1 − 1e-10), and the
  // angles come back from it to 1e-14. Through a quaternion (sums of entries) they do not:
  // the old euler_from_matrix was 2.5e-8 off here.
  for (double f : {0.999, 0.9999, 0.99999, 0.999999, 0.9999999, 0.99999999, 0.999999999, 0.9999999999}) {
    for (double sign : {1.0, -1.0}) {
      const V a(0.3, sign * f * pi / 2, 0.0);
      const M m = reference_A_B(a, EulerSequence::zyx(), EulerFrame::intrinsic);
      const auto e = quatframe::euler_from_matrix(m, EulerSequence::zyx(), EulerFrame::intrinsic);
      EXPECT_NEAR(e.angles(0), a(0), 1e-14) << "f " << f << " sign " << sign;
      EXPECT_NEAR(e.angles(1), a(1), 1e-14) << "f " << f << " sign " << sign;
      EXPECT_NEAR(e.angles(2), a(2), 1e-14) << "f " << f << " sign " << sign;
      EXPECT_FALSE(e.third_zeroed);
      EXPECT_NEAR(e.lock_distance, (1 - f) * pi / 2, 1e-15);
    }
  }
  // KDL's frames test (TestRotation2) at (10°, 20°, 30°): RPY(a, b, c) = R_z(c) R_y(b) R_x(a) is
  // extrinsic xyz, EulerZYX and EulerZYZ are intrinsic zyx and zyz; each rebuilt to 1e-14.
  const double d = pi / 180;
  for (const char* name : {"xyz", "zyx", "zyz"}) {
    const EulerFrame f = std::string(name) == "xyz" ? EulerFrame::extrinsic : EulerFrame::intrinsic;
    const V a(10 * d, 20 * d, 30 * d);
    const auto e = quatframe::euler_from_matrix(reference_A_B(a, EulerSequence::parse(name), f), EulerSequence::parse(name), f);
    EXPECT_TRUE(qf_test::near_mat(e.angles, a, 1e-14)) << name;
  }
  // Every sequence and frame, both locks, distances 1e-3 … 1e-10.
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    const std::vector<double> locks =
        seq.is_proper() ? std::vector<double>{0.0, pi} : std::vector<double>{-pi / 2, pi / 2};
    for (double lock : locks) {
      for (double delta : {1e-3, 1e-5, 3e-7, 3e-8, 1e-9, 1e-10}) {
        const double middle = lock > 0 ? lock - delta : lock + delta;
        const V a(0.3, middle, -2.1);
        const M m = reference_A_B(a, seq, c.frame);
        const auto e = quatframe::euler_from_matrix(m, seq, c.frame);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(e.angles(i), a(i), 1e-14) << label(c) << " lock " << lock << " delta " << delta << " angle " << i;
        }
        EXPECT_EQ(e.gimbal_lock, delta < 1e-7) << label(c) << " delta " << delta;
        EXPECT_NEAR(e.lock_distance, delta, 1e-15 + 1e-15 * delta) << label(c) << " delta " << delta;
      }
    }
  }
}

/// reference_A_B in long double, for a rebuild whose own rounding is below double's.
Eigen::Matrix<long double, 3, 3> reference_A_B_wide(const V& a, EulerSequence s, EulerFrame f) {
  const auto el = [](int axis, long double t) {
    const long double c = std::cos(t), sn = std::sin(t);
    Eigen::Matrix<long double, 3, 3> m;
    if (axis == 0) m << 1, 0, 0, 0, c, -sn, 0, sn, c;
    if (axis == 1) m << c, 0, sn, 0, 1, 0, -sn, 0, c;
    if (axis == 2) m << c, -sn, 0, sn, c, 0, 0, 0, 1;
    return m;
  };
  const auto r1 = el(s.axis(0), a(0)), r2 = el(s.axis(1), a(1)), r3 = el(s.axis(2), a(2));
  const Eigen::Matrix<long double, 3, 3> B_A = f == EulerFrame::intrinsic ? (r1 * r2 * r3).eval() : (r3 * r2 * r1).eval();
  return B_A.transpose();
}

TEST(Euler, FromNoisyMatrixRebuildsItAtAnyDistanceFromTheLock) {
  // Issue 26: 4e-16 rad from a lock the old code took atan2 of two noise-level entries for both
  // outer angles and rebuilt the matrix with errors up to 0.98 (≈ ε/distance). Now, for every
  // sequence and frame, both locks, distances from 0 to 0.3 rad, and matrices with ε-level noise
  // (from a quaternion; entries perturbed by up to 3ε and not re-orthonormalised; re-orthonormalised
  // through a quaternion), the angles rebuild the matrix (in long double) to a few ε.
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> u(-pi, pi);
  std::uniform_int_distribution<int> noise(-3, 3);
  double worst = 0;
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    const std::vector<double> locks = seq.is_proper() ? std::vector<double>{0.0, pi} : std::vector<double>{-pi / 2, pi / 2};
    for (double lock : locks) {
      for (double delta : {0.0, 1e-18, 1e-16, 4e-16, 1e-15, 3e-15, 1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 0.3}) {
        for (int trial = 0; trial < 6; ++trial) {
          const double middle = lock > 0 ? lock - delta : lock + delta;
          const V a(u(rng), middle, u(rng));
          const M from_q = quatframe::matrix_from_euler(a, seq, c.frame);
          M perturbed = from_q;
          for (int e = 0; e < 9; ++e) perturbed(e) += noise(rng) * eps * std::max(std::abs(perturbed(e)), 0.5);
          const M reortho = quatframe::matrix_from_quaternion(
              quatframe::quaternion_from_matrix_unchecked(perturbed).normalized());
          for (const M& m : {from_q, perturbed, reortho}) {
            const auto e = quatframe::euler_from_matrix(m, seq, c.frame);
            const double err = static_cast<double>(
                (reference_A_B_wide(e.angles, seq, c.frame) - m.cast<long double>()).cwiseAbs().maxCoeff());
            worst = std::max(worst, err);
            EXPECT_LE(err, 8 * eps) << label(c) << " lock " << lock << " delta " << delta;
          }
        }
      }
    }
  }
  std::cout << "worst rebuild error " << worst / eps << " eps\n";
}

TEST(Euler, FromMatrixAgreesWithTheQuaternionRouteAwayFromTheLock) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-pi, pi);
  for (const Case& c : all_cases()) {
    const auto seq = EulerSequence::parse(c.name);
    for (int i = 0; i < 200; ++i) {
      const Q q = quatframe::random_rotation<double>(rng);
      const M m = quatframe::matrix_from_quaternion(q);
      const auto from_m = quatframe::euler_from_matrix(m, seq, c.frame);
      const auto from_q = quatframe::euler_from_quaternion(q, seq, c.frame);
      if (from_q.lock_distance < 1e-4) continue;  // the angles are ill-conditioned there
      for (int k = 0; k < 3; ++k) {
        double d = std::remainder(from_m.angles(k) - from_q.angles(k), 2 * pi);
        EXPECT_LT(std::abs(d), 1e-13) << label(c) << " angle " << k;
      }
      EXPECT_TRUE(qf_test::near_mat(reference_A_B(from_m.angles, seq, c.frame), m, 16 * eps)) << label(c);
      EXPECT_NEAR(from_m.lock_distance, from_q.lock_distance, 1e-14) << label(c);
    }
  }
  EXPECT_THROW((void)quatframe::euler_from_matrix(M(2 * M::Identity()), EulerSequence::zyx(), EulerFrame::intrinsic),
               quatframe::Error);
}

TEST(Euler, SeedSequenceAndExtrinsicEquivalence) {
  // Intrinsic zyx (r, β, α) is extrinsic xyz (α, β, r).
  const V a(0.4, -1.1, 2.5);
  const Q intrinsic = quatframe::quaternion_from_euler(a, EulerSequence::zyx(), EulerFrame::intrinsic);
  const Q extrinsic =
      quatframe::quaternion_from_euler(V(a(2), a(1), a(0)), EulerSequence::parse("xyz"), EulerFrame::extrinsic);
  EXPECT_TRUE(qf_test::near_quat(intrinsic, extrinsic, 4 * eps));
}

TEST(Euler, NonFiniteAnglesAreRejected) {
  try {
    (void)quatframe::quaternion_from_euler(V(0, std::nan(""), 0), EulerSequence::zyx(), EulerFrame::intrinsic);
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), quatframe::ErrorCode::non_finite);
  }
}

}  // namespace
