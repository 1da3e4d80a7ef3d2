// Other conventions (active, scalar last, JPL, Eigen, scipy), MRP and Gibbs vectors, random
// rotations and distances. References: formulas written out here from their papers, Eigen's
// own geometry code, hand values.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "test_helpers.hpp"

namespace {

using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using V4 = quatframe::Vector4<double>;
using M = quatframe::Matrix3<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = std::acos(-1.0);

M skew(const V& v) {
  M m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Trawny & Roumeliotis (2005) eq. 78: C(q̄) = (2q4² − 1) I − 2 q4 ⌊q×⌋ + 2 q qᵀ, q̄ = (q, q4).
M jpl_matrix(const V4& qbar) {
  const V q = qbar.head<3>();
  const double q4 = qbar(3);
  return (2 * q4 * q4 - 1) * M::Identity() - 2 * q4 * skew(q) + 2 * q * q.transpose();
}

/// Trawny & Roumeliotis eq. 8: q̄ ⊗ p̄ = [q4 p + p4 q − q × p; q4 p4 − q·p].
V4 jpl_product_by_formula(const V4& a, const V4& b) {
  const V qa = a.head<3>(), qb = b.head<3>();
  V4 out;
  out.head<3>() = a(3) * qb + b(3) * qa - qa.cross(qb);
  out(3) = a(3) * b(3) - qa.dot(qb);
  return out;
}

TEST(Conventions, ActiveIsTheConjugate) {
  const V n = V(1, 2, 2) / 3;
  const Q q = quatframe::quaternion_from_axis_angle(n, 0.8);  // ^A_B q
  const Q active = quatframe::active_from_frame(q);
  EXPECT_TRUE(qf_test::near_quat(active, Q(std::cos(0.4), std::sin(0.4) * n), 2 * eps));
  EXPECT_EQ(quatframe::frame_from_active(active), q);
  // Eigen's AngleAxis of the same axis and angle is the active quaternion.
  const Eigen::Quaterniond eigen_active(Eigen::AngleAxisd(0.8, n));
  EXPECT_TRUE(qf_test::near_quat(quatframe::from_eigen(eigen_active), active, 2 * eps));
  // The active matrix is the transpose of ^A_B M.
  EXPECT_TRUE(
      qf_test::near_mat(eigen_active.toRotationMatrix(), quatframe::matrix_from_quaternion(q).transpose(), 4 * eps));
}

TEST(Conventions, ScalarLast) {
  const Q q(0.1, 0.2, 0.3, 0.4);
  EXPECT_EQ(quatframe::to_scalar_last(q), V4(0.2, 0.3, 0.4, 0.1));
  EXPECT_EQ(quatframe::from_scalar_last(V4(0.2, 0.3, 0.4, 0.1)), q);
}

TEST(Conventions, JplMatrixAndProduct) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Q a = quatframe::random_rotation(rng);  // ^A_B q
    const Q b = quatframe::random_rotation(rng);  // ^B_C q
    const V4 ja = quatframe::to_jpl(a), jb = quatframe::to_jpl(b);
    // C(q̄) carries A coordinates to B: the same matrix as ^A_B M.
    EXPECT_TRUE(qf_test::near_mat(jpl_matrix(ja), quatframe::matrix_from_quaternion(a), 8 * eps));
    EXPECT_TRUE(qf_test::near_mat(quatframe::jpl_product(jb, ja), jpl_product_by_formula(jb, ja), 8 * eps));
    // Composition in the same order: q̄_AC = q̄_BC ⊗ q̄_AB.
    EXPECT_TRUE(qf_test::near_mat(quatframe::to_jpl(b * a), jpl_product_by_formula(jb, ja), 8 * eps));
    EXPECT_TRUE(
        qf_test::near_mat(jpl_matrix(jpl_product_by_formula(jb, ja)), jpl_matrix(jb) * jpl_matrix(ja), 16 * eps));
    EXPECT_EQ(quatframe::from_jpl(ja), a);
  }
}

TEST(Conventions, EigenQuaternionIsTheSameCoordinateMap) {
  std::mt19937_64 rng(6);
  const Q q = quatframe::random_rotation(rng);
  const Eigen::Quaterniond e = quatframe::to_eigen(q);
  const V v(0.3, -2, 1.5);
  EXPECT_TRUE(qf_test::near_mat(e * v, quatframe::transform(q, v), 8 * eps));
  EXPECT_EQ(quatframe::from_eigen(e), q);
  EXPECT_EQ(e.coeffs(), V4(q.x(), q.y(), q.z(), q.w()));  // Eigen stores scalar last
  const quatframe::AxisAngle<double> aa{V(0, 0, 1), 0.5};
  const Eigen::AngleAxisd eaa = quatframe::to_eigen(aa);
  EXPECT_EQ(eaa.angle(), 0.5);
  EXPECT_EQ(quatframe::from_eigen(eaa).axis, V(0, 0, 1));
}

TEST(Conventions, ScipyQuaternion) {
  // scipy: Rotation.from_rotvec([0, 0, pi/2]).as_quat() = [0, 0, sin 45°, cos 45°]: the active
  // turn of A onto B = A turned 90° about z, whose frame quaternion is (√2/2, 0, 0, −√2/2).
  const double h = std::sqrt(0.5);
  const Q q = quatframe::from_scipy_quat(V4(0, 0, h, h));
  EXPECT_EQ(q, Q(h, 0, 0, -h));
  EXPECT_EQ(quatframe::to_scipy_quat(q), V4(0, 0, h, h));
}

TEST(Rodrigues, HandValues) {
  // B = A turned 90° about z: MRP tan(22.5°)·z, Gibbs tan(45°)·z.
  const Q q = quatframe::quaternion_from_axis_angle(V(0, 0, 1), pi / 2);
  EXPECT_TRUE(qf_test::near_mat(quatframe::mrp_from_quaternion(q), V(0, 0, std::tan(pi / 8)), 2 * eps));
  EXPECT_TRUE(qf_test::near_mat(quatframe::gibbs_from_quaternion(q), V(0, 0, 1), 2 * eps));
  EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_mrp(V(0, 0, std::tan(pi / 8))), q, 2 * eps));
  EXPECT_TRUE(qf_test::same_rotation(quatframe::quaternion_from_gibbs(V(0, 0, 1)), q, 2 * eps));
  // A half turn: MRP of norm 1; Gibbs is infinite and reported.
  const Q half = quatframe::quaternion_from_axis_angle(V(0, 1, 0), pi);
  EXPECT_NEAR(quatframe::mrp_from_quaternion(half).norm(), 1.0, 2 * eps);
  try {
    (void)quatframe::gibbs_from_quaternion(Q(0, 0, 1, 0));
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), quatframe::ErrorCode::singular);
  }
  // Just short of a half turn the Gibbs vector is large and exact.
  const double t = pi - 1e-7;
  const V g = quatframe::gibbs_from_quaternion(quatframe::quaternion_from_axis_angle(V(1, 0, 0), t));
  EXPECT_NEAR(g.x() / std::tan(t / 2), 1.0, 1e-8);
}

TEST(Rodrigues, GibbsOfANearHalfTurnThatOverflowsIsSingular) {
  // Found by fuzzing: w subnormal, −v/w overflows; reported as singular, never Inf.
  const Q q =
      quatframe::quaternion_from_gibbs(V(-1.4259542991235878e+308, 3.38697961399643e-306, -1.4259542991235878e+308));
  try {
    const V g = quatframe::gibbs_from_quaternion(q);
    EXPECT_TRUE(g.allFinite());
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), quatframe::ErrorCode::singular);
  }
}

TEST(Rodrigues, ShadowSetsAndHugeInputs) {
  const V p(0.3, -0.4, 1.2);  // ‖p‖ > 1
  const V shadow = -p / p.squaredNorm();
  EXPECT_TRUE(
      qf_test::same_rotation(quatframe::quaternion_from_mrp(p), quatframe::quaternion_from_mrp(shadow), 4 * eps));
  EXPECT_LE(quatframe::mrp_from_quaternion(quatframe::quaternion_from_mrp(p)).norm(), 1.0);
  // A Gibbs vector of 1e200 is a half turn about its direction, without overflow.
  const Q huge = quatframe::quaternion_from_gibbs(V(1e200, 0, 0));
  EXPECT_TRUE(qf_test::same_rotation(huge, Q(0, -1, 0, 0), 2 * eps));
  const Q huge_mrp = quatframe::quaternion_from_mrp(V(0, 1e300, 0));
  EXPECT_TRUE(qf_test::same_rotation(huge_mrp, Q(1, 0, 0, 0), 2 * eps));  // tan(θ/4) → ∞: a full turn
  EXPECT_THROW((void)quatframe::quaternion_from_mrp(V(0, std::nan(""), 0)), quatframe::Error);
  EXPECT_THROW((void)quatframe::quaternion_from_gibbs(V(HUGE_VAL, 0, 0)), quatframe::Error);
}

TEST(Random, ShoemakeIsUniformAndReproducible) {
  std::mt19937_64 a(42), b(42);
  EXPECT_EQ(quatframe::random_rotation(a), quatframe::random_rotation(b));
  // Kolmogorov–Smirnov on the rotation angle: for the Haar measure P(θ ≤ t) = (t − sin t)/π.
  std::mt19937_64 rng(2026);
  const int n = 20000;
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) {
    const Q q = quatframe::random_rotation(rng);
    EXPECT_NEAR(q.norm(), 1.0, 4 * eps);
    angles.push_back(quatframe::axis_angle_from_quaternion(q).angle);
  }
  std::sort(angles.begin(), angles.end());
  double d = 0;
  for (int i = 0; i < n; ++i) {
    const double cdf = (angles[i] - std::sin(angles[i])) / pi;
    d = std::max({d, std::abs(cdf - double(i) / n), std::abs(cdf - double(i + 1) / n)});
  }
  EXPECT_LT(d, 1.63 / std::sqrt(double(n)));  // 1% critical value
}

TEST(Distance, GeodesicAngle) {
  const Q a = quatframe::quaternion_from_axis_angle(V(0, 0, 1), 0.3);
  const Q b = quatframe::quaternion_from_axis_angle(V(0, 0, 1), 1.0);
  EXPECT_NEAR(quatframe::angular_distance(a, b), 0.7, 2 * eps);
  EXPECT_NEAR(quatframe::angular_distance(a, -b), 0.7, 2 * eps);  // sign-invariant
  const Q tiny = quatframe::quaternion_from_axis_angle(V(0, 1, 0), 1e-10);
  EXPECT_NEAR(quatframe::angular_distance(Q(), tiny), 1e-10, 1e-10 * 2 * eps);
  EXPECT_TRUE(quatframe::is_approx_rotation(a, -a, 4 * eps));
  EXPECT_FALSE(quatframe::is_approx_rotation(Q(), tiny, 1e-11));
  EXPECT_TRUE(qf_test::near_quat(quatframe::canonical(-a), a, 0.0));
}

}  // namespace
