// SO(3) calculus: Exp against Eigen's matrix exponential, Log against the axis–angle conversion,
// every Jacobian against central differences in long double, and the whole layer through
// Eigen's AutoDiffScalar.
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <unsupported/Eigen/MatrixFunctions>

#include <quatframe/quatframe.hpp>
#include <quatframe/so3.hpp>

#include "test_helpers.hpp"

namespace {

using quatframe::Quaternion;
using quatframe::so3::Perturbation;
using LD = long double;
using V3 = Eigen::Matrix<LD, 3, 1>;
using M3 = Eigen::Matrix<LD, 3, 3>;
using qf_test::near_mat;
using qf_test::same_rotation;
namespace so3 = quatframe::so3;

const LD pi = 3.141592653589793238462643383279502884L;

/// Tangent vectors that exercise every branch: zero, tiny, the series/closed-form seam (θ = 3),
/// near π, exactly π, random.
std::vector<V3> tangent_cases() {
  std::vector<V3> cases;
  const V3 axis = V3(0.3L, -0.5L, 0.8L).normalized();
  for (LD angle : {0.0L, 1e-12L, 1e-7L, 1e-3L, 0.3L, 1.0L, 2.0L, 2.9999999L, 3.0L, 3.0000001L, 3.1L, 3.141592653L,
                   pi - 1e-9L, pi}) {
    cases.push_back(angle * axis);
  }
  std::mt19937_64 gen(20261214);
  std::uniform_real_distribution<LD> u(-1.8L, 1.8L);
  for (int i = 0; i < 40; ++i) {
    V3 v(u(gen), u(gen), u(gen));
    if (v.norm() >= pi) v *= 3.0L / v.norm();
    cases.push_back(v);
  }
  return cases;
}

std::vector<Quaternion<LD>> rotation_cases() {
  std::vector<Quaternion<LD>> qs;
  for (const V3& v : tangent_cases()) qs.push_back(so3::exp(v));
  return qs;
}

/// d f/d δ at δ = 0 by central differences (step 1e-6 in long double: error ≈ 1e-12).
M3 numeric_jacobian(const std::function<V3(const V3&)>& f) {
  const LD h = 1e-6L;
  M3 j;
  for (int c = 0; c < 3; ++c) {
    V3 d = V3::Zero();
    d(c) = h;
    j.col(c) = (f(d) - f(-d)) / (2 * h);
  }
  return j;
}

const Perturbation forms[] = {Perturbation::right, Perturbation::left};

TEST(So3, HatAndVee) {
  const V3 v(1, -2, 3), u(0.5L, 4, -1);
  EXPECT_TRUE(near_mat(so3::hat(v) * u, v.cross(u), 1e-18));
  EXPECT_TRUE(near_mat(so3::vee(so3::hat(v)), v, 0));
  M3 m = so3::hat(v);
  m(0, 0) = 7;  // a symmetric part is ignored
  m(1, 2) += 1, m(2, 1) += 1;
  EXPECT_TRUE(near_mat(so3::vee(m), v, 1e-18));
}

TEST(So3, ExpIsTheMatrixExponentialOfMinusHat) {
  // The frame turned by φ: coordinates turn by −φ, so the matrix is exp(−[φ]×).
  for (const V3& phi : tangent_cases()) {
    const M3 reference = M3(-so3::hat(phi)).exp();  // Eigen's Padé / scaling-and-squaring
    EXPECT_TRUE(near_mat(so3::exp_matrix(phi), reference, 4e-18)) << phi.transpose();
    const Eigen::Vector3d phid = phi.cast<double>();
    EXPECT_TRUE(near_mat(so3::exp_matrix(phid), reference.cast<double>(), 8e-16)) << phi.transpose();
  }
}

TEST(So3, ExpIsTheRotationVectorOfTheSeed) {
  // One tangent convention: Exp is quaternion_from_rotation_vector, Log is
  // rotation_vector_from_quaternion, and the seed's ① (B is A turned by θ about n) is Exp(θ·n).
  for (const V3& phi : tangent_cases()) {
    EXPECT_TRUE(same_rotation(so3::exp(phi), quatframe::quaternion_from_rotation_vector(phi), 1e-18));
  }
  for (const Quaternion<LD>& q : rotation_cases()) {
    const V3 phi = so3::log(q);
    if (phi.norm() > pi - 1e-9L) continue;  // ±axis at π
    EXPECT_TRUE(near_mat(phi, quatframe::rotation_vector_from_quaternion(q), 2e-18)) << phi.transpose();
  }
  const LD c = std::sqrt(0.5L);
  EXPECT_TRUE(same_rotation(so3::exp(V3(0, 0, pi / 2)), Quaternion<LD>(c, 0, 0, -c), 1e-19));
}

TEST(So3, LogInvertsExpToTheLastBits) {
  for (const V3& phi : tangent_cases()) {
    if (phi.norm() == pi) continue;  // ±φ is the same rotation at π
    const V3 back = so3::log(so3::exp(phi));
    EXPECT_LE((back - phi).norm(), 4e-19L * (1 + phi.norm())) << phi.transpose();
    const Eigen::Vector3d phid = phi.cast<double>();
    const Eigen::Vector3d backd = so3::log(so3::exp(phid));
    EXPECT_LE((backd - phid).norm(), 4e-16 * (1 + phid.norm())) << phi.transpose();
    // Relative precision for tiny angles, too.
    if (phi.norm() > 0 && phi.norm() < 1e-6L) {
      EXPECT_LE((backd - phid).norm() / phid.norm(), 4e-16);
    }
  }
}

TEST(So3, LogAgreesWithAxisAngleAndIgnoresTheSign) {
  for (const Quaternion<LD>& q : rotation_cases()) {
    const V3 phi = so3::log(q);
    EXPECT_TRUE(near_mat(so3::log(Quaternion<LD>(-q)), phi, 1e-18));
    const auto aa = quatframe::axis_angle_from_quaternion(q);
    if (aa.angle > 1e-15L && aa.angle < pi - 1e-6L) {
      EXPECT_TRUE(near_mat(phi, V3(aa.angle * aa.axis), 1e-17)) << phi.transpose();
    }
  }
  // Exactly a half turn: the norm is π.
  EXPECT_NEAR(static_cast<double>(so3::log(Quaternion<LD>(0, 0, 1, 0)).norm()), static_cast<double>(pi), 1e-16);
}

TEST(So3, PlusMinusRoundTrip) {
  const auto qs = rotation_cases();
  for (Perturbation form : forms) {
    for (std::size_t i = 0; i + 1 < qs.size(); ++i) {
      const V3 d = so3::minus(qs[i + 1], qs[i], form);
      EXPECT_TRUE(same_rotation(so3::plus(qs[i], d, form), qs[i + 1], 1e-18));
    }
  }
}

TEST(So3, RightAndLeftJacobiansMatchNumericalDifferentiation) {
  for (const V3& phi : tangent_cases()) {
    // Exp(φ + δ) ⊖ Exp(φ) in each form.
    const M3 jr = numeric_jacobian(
        [&](const V3& d) { return so3::minus(so3::exp(V3(phi + d)), so3::exp(phi), Perturbation::right); });
    const M3 jl = numeric_jacobian(
        [&](const V3& d) { return so3::minus(so3::exp(V3(phi + d)), so3::exp(phi), Perturbation::left); });
    EXPECT_TRUE(near_mat(so3::right_jacobian(phi), jr, 1e-10)) << phi.transpose();
    EXPECT_TRUE(near_mat(so3::left_jacobian(phi), jl, 1e-10)) << phi.transpose();
    if (phi.norm() < pi - 1e-3L) {
      const Quaternion<LD> q = so3::exp(phi);
      const M3 jri =
          numeric_jacobian([&](const V3& d) { return V3(so3::log(so3::plus(q, d, Perturbation::right)) - phi); });
      const M3 jli =
          numeric_jacobian([&](const V3& d) { return V3(so3::log(so3::plus(q, d, Perturbation::left)) - phi); });
      EXPECT_TRUE(near_mat(so3::right_jacobian_inverse(phi), jri, 1e-9)) << phi.transpose();
      EXPECT_TRUE(near_mat(so3::left_jacobian_inverse(phi), jli, 1e-9)) << phi.transpose();
    }
    // Exact algebraic identities.
    EXPECT_TRUE(near_mat(so3::right_jacobian(phi) * so3::right_jacobian_inverse(phi), M3::Identity(), 1e-17));
    EXPECT_TRUE(near_mat(so3::left_jacobian(phi) * so3::left_jacobian_inverse(phi), M3::Identity(), 1e-17));
    EXPECT_TRUE(near_mat(so3::left_jacobian(phi), so3::exp_matrix(phi) * so3::right_jacobian(phi), 1e-17));
  }
}

TEST(So3, CoefficientsAreExactAcrossTheSeriesSeam) {
  // Both sides of θ = 3 against each other in long double and against double.
  for (LD t : {2.999999999L, 3.0L, 3.000000001L, 0.5L, 1e-4L}) {
    const V3 phi = t * V3(0, 0, 1);
    const Eigen::Vector3d phid = phi.cast<double>();
    EXPECT_TRUE(near_mat(so3::right_jacobian_inverse(phid), so3::right_jacobian_inverse(phi).cast<double>(), 2e-16));
    EXPECT_TRUE(near_mat(so3::right_jacobian(phid), so3::right_jacobian(phi).cast<double>(), 2e-16));
  }
  // The [φ]×² coefficient of Jr⁻¹ at π is 1/π² exactly (cot(π/2) = 0).
  EXPECT_NEAR(static_cast<double>(quatframe::so3::detail::inverse_jacobian_coefficient(pi * pi)),
              static_cast<double>(1 / (pi * pi)), 1e-17);
  EXPECT_NEAR(quatframe::so3::detail::inverse_jacobian_coefficient(0.0), 1.0 / 12, 1e-18);
}

TEST(So3, OperationJacobiansMatchNumericalDifferentiation) {
  const auto qs = rotation_cases();
  const V3 v(0.7L, -1.3L, 2.1L);
  for (Perturbation form : forms) {
    for (std::size_t i = 0; i + 1 < qs.size(); ++i) {
      const Quaternion<LD> a = qs[i], b = qs[i + 1];
      M3 ja, jb;
      const Quaternion<LD> c = so3::compose(a, b, form, ja, jb);
      EXPECT_TRUE(near_mat(
          ja, numeric_jacobian([&](const V3& d) { return so3::minus(so3::plus(a, d, form) * b, c, form); }), 1e-9));
      EXPECT_TRUE(near_mat(
          jb, numeric_jacobian([&](const V3& d) { return so3::minus(a * so3::plus(b, d, form), c, form); }), 1e-9));

      M3 ji;
      const Quaternion<LD> inv = so3::inverse(a, form, ji);
      EXPECT_TRUE(near_mat(
          ji, numeric_jacobian([&](const V3& d) { return so3::minus(so3::plus(a, d, form).conjugate(), inv, form); }),
          1e-9));

      M3 jq, jv;
      const V3 out = so3::act(a, v, form, jq, jv);
      EXPECT_TRUE(near_mat(out, quatframe::transform(a, v), 1e-17));
      EXPECT_TRUE(near_mat(
          jq, numeric_jacobian([&](const V3& d) { return V3(quatframe::transform(so3::plus(a, d, form), v) - out); }),
          1e-9));
      EXPECT_TRUE(near_mat(
          jv, numeric_jacobian([&](const V3& d) { return V3(quatframe::transform(a, V3(v + d)) - out); }), 1e-9));

      const V3 phi = so3::log(b);
      M3 jx, jphi;
      const Quaternion<LD> p = so3::plus(a, phi, form, jx, jphi);
      EXPECT_TRUE(near_mat(jx, numeric_jacobian([&](const V3& d) {
                             return so3::minus(so3::plus(so3::plus(a, d, form), phi, form), p, form);
                           }),
                           1e-9));
      EXPECT_TRUE(near_mat(
          jphi, numeric_jacobian([&](const V3& d) { return so3::minus(so3::plus(a, V3(phi + d), form), p, form); }),
          1e-9));

      M3 jy, jxm;
      const V3 m = so3::minus(b, a, form, jy, jxm);
      if (m.norm() < pi - 1e-3L) {
        EXPECT_TRUE(near_mat(
            jy, numeric_jacobian([&](const V3& d) { return V3(so3::minus(so3::plus(b, d, form), a, form) - m); }),
            1e-9));
        EXPECT_TRUE(near_mat(
            jxm, numeric_jacobian([&](const V3& d) { return V3(so3::minus(b, so3::plus(a, d, form), form) - m); }),
            1e-9));
      }

      M3 je, jlg;
      so3::exp(phi, form, je);
      EXPECT_TRUE(near_mat(
          je, numeric_jacobian([&](const V3& d) { return so3::minus(so3::exp(V3(phi + d)), so3::exp(phi), form); }),
          1e-9));
      if (phi.norm() < pi - 1e-3L) {
        so3::log(b, form, jlg);
        EXPECT_TRUE(near_mat(
            jlg, numeric_jacobian([&](const V3& d) { return V3(so3::log(so3::plus(b, d, form)) - phi); }), 1e-9));
      }
    }
  }
}

TEST(So3, AdjointMovesTangentsBetweenForms) {
  for (const Quaternion<LD>& q : rotation_cases()) {
    const V3 phi(0.2L, -0.1L, 0.4L);
    EXPECT_TRUE(same_rotation(so3::plus(q, phi, Perturbation::right),
                              so3::plus(q, V3(so3::adjoint(q) * phi), Perturbation::left), 1e-18));
  }
}

// ---- Automatic differentiation ----

using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;
using AV3 = Eigen::Matrix<AD, 3, 1>;

/// δ as three independent variables at δ = base.
AV3 variables(const Eigen::Vector3d& base) {
  AV3 d;
  for (int i = 0; i < 3; ++i) d(i) = AD(base(i), 3, i);
  return d;
}

Eigen::Matrix3d derivatives(const AV3& out) {
  Eigen::Matrix3d j;
  for (int r = 0; r < 3; ++r) j.row(r) = out(r).derivatives().transpose();
  return j;
}

Quaternion<AD> lift(const Quaternion<double>& q) { return Quaternion<AD>(AD(q.w()), AD(q.x()), AD(q.y()), AD(q.z())); }

TEST(So3AutoDiff, MinusOfPlusIsTheIdentityAtZero) {
  const Quaternion<AD> x = lift(so3::exp(Eigen::Vector3d(0.3, -1.2, 0.5)));
  for (Perturbation form : forms) {
    const AV3 d = variables(Eigen::Vector3d::Zero());
    const AV3 out = so3::minus(so3::plus(x, d, form), x, form);
    EXPECT_TRUE(near_mat(derivatives(out), Eigen::Matrix3d::Identity(), 1e-15));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out(i).value(), 0, 1e-16);
  }
}

TEST(So3AutoDiff, JacobiansAgreeWithTheClosedForms) {
  for (const V3& phil : tangent_cases()) {
    const Eigen::Vector3d phi = phil.cast<double>();
    if (phi.norm() > 3.14) continue;
    const Quaternion<double> q = so3::exp(phi);
    const Eigen::Vector3d v(0.7, -1.3, 2.1);
    for (Perturbation form : forms) {
      // d act(q ⊕ δ, v)/dδ
      Eigen::Matrix3d jq, jv;
      so3::act(q, v, form, jq, jv);
      const AV3 moved =
          quatframe::transform(so3::plus(lift(q), variables(Eigen::Vector3d::Zero()), form), v.cast<AD>());
      EXPECT_TRUE(near_mat(derivatives(moved), jq, 1e-14)) << phi.transpose();
      // d Exp(φ + δ) ⊖ Exp(φ) / dδ = Jr or Jl
      Eigen::Matrix3d je;
      so3::exp(phi, form, je);
      const AV3 e = so3::minus(so3::exp(AV3(phi.cast<AD>() + variables(Eigen::Vector3d::Zero()))), lift(q), form);
      EXPECT_TRUE(near_mat(derivatives(e), je, 1e-14)) << phi.transpose();
      // d Log(q ⊕ δ)/dδ = Jr⁻¹ or Jl⁻¹
      Eigen::Matrix3d jl;
      so3::log(q, form, jl);
      const AV3 l = so3::log(so3::plus(lift(q), variables(Eigen::Vector3d::Zero()), form));
      EXPECT_TRUE(near_mat(derivatives(l), jl, 1e-13)) << phi.transpose();
    }
  }
}

TEST(So3AutoDiff, ExpAndLogAreDifferentiableAtTheIdentity) {
  // d Exp(φ)/dφ at 0: w has zero gradient, the vector part −½·I; d Log/d(vector part) at 1: −2·I.
  const AV3 d = variables(Eigen::Vector3d::Zero());
  const Quaternion<AD> e = so3::exp(d);
  EXPECT_EQ(e.w().value(), 1.0);
  EXPECT_TRUE(near_mat(e.w().derivatives(), Eigen::Vector3d::Zero(), 0));
  EXPECT_TRUE(near_mat(derivatives(e.vec()), -0.5 * Eigen::Matrix3d::Identity(), 0));
  const Quaternion<AD> q(AD(1.0), d(0), d(1), d(2));
  EXPECT_TRUE(near_mat(derivatives(so3::log(q)), -2 * Eigen::Matrix3d::Identity(), 0));
  // Jr at 0 through autodiff has finite derivatives too.
  const Eigen::Matrix<AD, 3, 3> j = so3::right_jacobian(d);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(j(r, c).derivatives().allFinite());
}

}  // namespace

TEST(So3AutoDiff, FromMatrixAndEulerFromMatrixDerivativesMatchCentralDifferences) {
  // FrameRotation<…, AutoDiffScalar>::from_matrix did not compile (a scalar expression times a
  // quaternion); euler_from_matrix reads the entries directly. Both differentiated through a
  // matrix Exp(φ + δ) and checked against central differences of the double functions.
  struct From {};
  struct To {};
  const Eigen::Vector3d phi(0.3, -0.4, 0.5);
  const Eigen::Matrix<AD, 3, 3> m = so3::exp_matrix(AV3(phi.cast<AD>() + variables(Eigen::Vector3d::Zero())));
  const auto q = quatframe::FrameRotation<To, From, AD>::from_matrix(m).quaternion();
  const auto e = quatframe::euler_from_matrix(m, quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic);
  const auto q_of = [&](const Eigen::Vector3d& d) {
    return quatframe::FrameRotation<To, From>::from_matrix(so3::exp_matrix(Eigen::Vector3d(phi + d)))
        .quaternion()
        .wxyz();
  };
  const auto e_of = [&](const Eigen::Vector3d& d) {
    return quatframe::euler_from_matrix(so3::exp_matrix(Eigen::Vector3d(phi + d)), quatframe::EulerSequence::zyx(),
                                        quatframe::EulerFrame::intrinsic)
        .angles;
  };
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d dk = h * Eigen::Vector3d::Unit(k);
    const Eigen::Vector4d dq = (q_of(dk) - q_of(-dk)) / (2 * h);
    const Eigen::Vector3d de = (e_of(dk) - e_of(-dk)) / (2 * h);
    EXPECT_NEAR(q.w().derivatives()(k), dq(0), 1e-8) << k;
    EXPECT_NEAR(q.x().derivatives()(k), dq(1), 1e-8) << k;
    EXPECT_NEAR(q.y().derivatives()(k), dq(2), 1e-8) << k;
    EXPECT_NEAR(q.z().derivatives()(k), dq(3), 1e-8) << k;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(e.angles(a).derivatives()(k), de(a), 1e-8) << k << " angle " << a;
  }
  EXPECT_FALSE(e.gimbal_lock);
  EXPECT_NEAR(q.w().value(), q_of(Eigen::Vector3d::Zero())(0), 1e-15);
}
