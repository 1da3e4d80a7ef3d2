// SE(3) calculus: Exp against Eigen's matrix exponential of the 4×4 twist, Log as its inverse,
// every Jacobian against central differences in long double and through Eigen's AutoDiffScalar,
// the group elements and tangent vectors of Sophus's test_se3 and manif's act case, and ScLERP
// against a screw motion written by hand.
#include <functional>
// GCC 12 warns of a use after free inside Eigen's AutoDiffScalar (make_coherent of a fixed and a
// dynamic derivative vector in atan2); a false positive of the compiler, not of this code.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/AutoDiff>
#include <unsupported/Eigen/MatrixFunctions>

#include <quatframe/quatframe.hpp>
#include <quatframe/se3.hpp>

#include "test_helpers.hpp"

namespace {

using quatframe::Quaternion;
using quatframe::RigidTransform;
using quatframe::so3::Perturbation;
using LD = long double;
using V3 = Eigen::Matrix<LD, 3, 1>;
using V6 = Eigen::Matrix<LD, 6, 1>;
using M3 = Eigen::Matrix<LD, 3, 3>;
using M4 = Eigen::Matrix<LD, 4, 4>;
using M6 = Eigen::Matrix<LD, 6, 6>;
using qf_test::near_mat;
namespace se3 = quatframe::se3;
namespace so3 = quatframe::so3;

const LD pi = 3.141592653589793238462643383279502884L;

V6 tw(LD a, LD b, LD c, LD d, LD e, LD f) {
  V6 v;
  v << a, b, c, d, e, f;
  return v;
}

/// Sophus's rotation exp(ω) is the active exp([ω]×): quatframe's so3::exp(−ω).
Quaternion<LD> sophus_rotation(LD x, LD y, LD z) { return so3::exp(V3(-x, -y, -z)); }

/// Sophus test_se3's group elements (rotation, translation).
std::vector<RigidTransform<LD>> sophus_elements() {
  using RT = RigidTransform<LD>;
  const RT a{sophus_rotation(0.2L, 0.5L, 0), V3(0, 0, 0)};
  const RT flip{sophus_rotation(pi, 0, 0), V3(0, 0, 0)};
  const RT a_back{sophus_rotation(-0.2L, -0.5L, 0), V3(0, 0, 0)};
  return {a,
          {sophus_rotation(0.2L, 0.5L, -1), V3(10, 0, 0)},
          {sophus_rotation(0, 0, 0), V3(0, 100, 5)},
          {sophus_rotation(0, 0, 1e-5L), V3(0, 0, 0)},
          {sophus_rotation(0, 0, 1e-5L), V3(0, -1e-8L, 1e-10L)},
          {sophus_rotation(0, 0, 1e-5L), V3(0.01L, 0, 0)},
          {sophus_rotation(pi, 0, 0), V3(4, -5, 0)},
          a * flip * a_back,
          RT{sophus_rotation(0.3L, 0.5L, 0.1L), V3(2, 0, -7)} * flip *
              RT{sophus_rotation(-0.3L, -0.5L, -0.1L), V3(0, 6, 0)}};
}

/// Sophus test_se3's tangent vectors (υ, ω), and cases for every branch: tiny angles, the
/// series/closed-form seam at θ = 3, near π, random.
std::vector<V6> tangent_cases() {
  std::vector<V6> cases = {tw(0, 0, 0, 0, 0, 0),    tw(1, 0, 0, 0, 0, 0),  tw(0, 1, 0, 1, 0, 0),
                           tw(0, -5, 10, 0, 0, 0),  tw(-1, 1, 0, 0, 0, 1), tw(20, -1, 0, -1, 1, 0),
                           tw(30, 5, -1, 20, -1, 0)};
  const V3 axis = V3(0.3L, -0.5L, 0.8L).normalized();
  const V3 shift(0.7L, 0.2L, -1.1L);
  for (LD angle : {1e-12L, 1e-7L, 1e-3L, 0.3L, 2.0L, 2.9999999L, 3.0L, 3.0000001L, 3.1L, pi - 1e-9L}) {
    cases.push_back(se3::twist<LD>(shift, angle * axis));
  }
  std::mt19937_64 gen(20261217);
  std::uniform_real_distribution<LD> u(-1.7L, 1.7L);
  for (int i = 0; i < 30; ++i) {
    V3 p(u(gen), u(gen), u(gen));
    if (p.norm() >= 3) p *= 2.9L / p.norm();
    cases.push_back(se3::twist<LD>(V3(2 * u(gen), 2 * u(gen), 2 * u(gen)), p));
  }
  return cases;
}

/// The cases of tangent_cases with ‖φ‖ < π, where Log is Exp's inverse.
std::vector<V6> principal_cases() {
  std::vector<V6> out;
  for (const V6& xi : tangent_cases()) {
    if (se3::phi(xi).norm() < pi) out.push_back(xi);
  }
  return out;
}

/// Tolerance for results of size ~(1 + ‖ρ‖).
double scaled(const V6& xi, double tol) { return tol * (1.0 + static_cast<double>(se3::rho(xi).norm())); }

/// d f/d δ at δ = 0 by central differences (step 1e-6 in long double: error ≈ 1e-12·size).
template <int Rows, int Cols>
Eigen::Matrix<LD, Rows, Cols> numeric_jacobian(
    const std::function<Eigen::Matrix<LD, Rows, 1>(const Eigen::Matrix<LD, Cols, 1>&)>& f) {
  const LD h = 1e-6L;
  Eigen::Matrix<LD, Rows, Cols> j;
  for (int c = 0; c < Cols; ++c) {
    Eigen::Matrix<LD, Cols, 1> d = Eigen::Matrix<LD, Cols, 1>::Zero();
    d(c) = h;
    j.col(c) = (f(d) - f(-d)) / (2 * h);
  }
  return j;
}

const Perturbation forms[] = {Perturbation::right, Perturbation::left};

TEST(Se3, HatAndVee) {
  const V6 xi = tw(1, -2, 3, 0.5L, 4, -1);
  const M4 h = se3::hat(xi);
  EXPECT_TRUE(near_mat(h.topLeftCorner<3, 3>(), so3::hat(se3::phi(xi)), 0));
  EXPECT_TRUE(near_mat(h.topRightCorner<3, 1>(), V3(1, -2, 3), 0));
  EXPECT_TRUE(near_mat(h.bottomRows<1>(), Eigen::Matrix<LD, 1, 4>::Zero(), 0));
  EXPECT_TRUE(near_mat(se3::vee(h), xi, 0));
}

TEST(Se3, ExpIsTheMatrixExponentialOfMinusTheTwist) {
  for (const V6& xi : tangent_cases()) {
    const M4 want = M4(-se3::hat(xi)).exp();
    EXPECT_TRUE(near_mat(se3::exp(xi).matrix(), want, scaled(xi, 2e-17))) << xi.transpose();
  }
  // In double, to a few ulps of the result's size.
  for (const V6& xi : tangent_cases()) {
    const Eigen::Matrix<double, 6, 1> xd = xi.cast<double>();
    const M4 want = M4(-se3::hat(xi)).exp();
    EXPECT_TRUE(near_mat(se3::exp(xd).matrix().cast<LD>(), want, scaled(xi, 2e-15))) << xi.transpose();
  }
}

TEST(Se3, ExpOfAPureTranslationAndAPureRotation) {
  // The frame moved by ρ without turning: points' coordinates move by −ρ.
  const auto moved = se3::exp(tw(1, 2, 3, 0, 0, 0));
  EXPECT_TRUE(near_mat(moved.translation, V3(-1, -2, -3), 0));
  EXPECT_TRUE(near_mat(moved.rotation.wxyz(), Quaternion<LD>().wxyz(), 0));
  // The frame turned by φ about its origin: so3's Exp, no translation.
  const V3 p(0.1L, -0.4L, 0.2L);
  const auto turned = se3::exp(se3::twist<LD>(V3::Zero(), p));
  EXPECT_TRUE(near_mat(turned.rotation.wxyz(), so3::exp(p).wxyz(), 0));
  EXPECT_TRUE(near_mat(turned.translation, V3::Zero(), 0));
}

TEST(Se3, LogInvertsExp) {
  for (const V6& xi : principal_cases()) {
    EXPECT_TRUE(near_mat(se3::log(se3::exp(xi)), xi, scaled(xi, 1e-15))) << xi.transpose();
    const Eigen::Matrix<double, 6, 1> xd = xi.cast<double>();
    EXPECT_TRUE(near_mat(se3::log(se3::exp(xd)).cast<LD>(), xi, scaled(xi, 5e-14))) << xi.transpose();
  }
  for (const RigidTransform<LD>& x : sophus_elements()) {
    EXPECT_TRUE(near_mat(se3::exp(se3::log(x)).matrix(), x.matrix(), 1e-15));
  }
}

TEST(Se3, SophusAdjointAndActionCases) {
  for (const RigidTransform<LD>& x : sophus_elements()) {
    const M4 h = x.matrix();
    for (const V6& xi : tangent_cases()) {
      // Ad(x)·ξ = vee(H ξ^ H⁻¹), and Exp(Ad(x)·ξ) = x·Exp(ξ)·x⁻¹.
      const V6 want = se3::vee(M4(h * se3::hat(xi) * h.inverse()));
      EXPECT_TRUE(near_mat(se3::adjoint(x) * xi, want, 1e-13 * (1 + static_cast<double>(want.norm()))));
    }
    const V3 p(1, 2, 4);  // Sophus's point
    const Eigen::Matrix<LD, 4, 1> ph = h * Eigen::Matrix<LD, 4, 1>(1, 2, 4, 1);
    EXPECT_TRUE(near_mat(x.apply_to_point(p), ph.head<3>(), 1e-15));
  }
}

TEST(Se3, ManifActCase) {
  // manif TEST_SE3_ACT: translation (1, 1, 1), roll π, pitch π/2, yaw π/4 (R = Rz·Ry·Rx, active),
  // acting on (1, 1, 1) gives (1, −0.414213562373, 0).
  const Quaternion<LD> r = so3::exp(V3(0, 0, -pi / 4)) * so3::exp(V3(0, -pi / 2, 0)) * so3::exp(V3(-pi, 0, 0));
  const RigidTransform<LD> x{r, V3(1, 1, 1)};
  EXPECT_TRUE(near_mat(x.apply_to_point(V3(1, 1, 1)), V3(1, 1 - std::sqrt(2.0L), 0), 1e-18));
}

TEST(Se3, JacobiansAgainstCentralDifferences) {
  for (const V6& xi : principal_cases()) {
    const double tol = scaled(xi, 1e-9);
    // Exp(ξ + δ) ≈ Exp(ξ)·Exp(Jr δ) ≈ Exp(Jl δ)·Exp(ξ).
    const M6 jr = numeric_jacobian<6, 6>(
        [&](const V6& d) { return se3::minus(se3::exp(V6(xi + d)), se3::exp(xi), Perturbation::right); });
    const M6 jl = numeric_jacobian<6, 6>(
        [&](const V6& d) { return se3::minus(se3::exp(V6(xi + d)), se3::exp(xi), Perturbation::left); });
    EXPECT_TRUE(near_mat(se3::right_jacobian(xi), jr, tol)) << xi.transpose();
    EXPECT_TRUE(near_mat(se3::left_jacobian(xi), jl, tol)) << xi.transpose();
    EXPECT_TRUE(near_mat(M6(se3::right_jacobian_inverse(xi) * se3::right_jacobian(xi)), M6::Identity(), 1e-14));
    EXPECT_TRUE(near_mat(M6(se3::left_jacobian_inverse(xi) * se3::left_jacobian(xi)), M6::Identity(), 1e-14));
    // Jl = Ad(Exp ξ)·Jr.
    EXPECT_TRUE(
        near_mat(se3::left_jacobian(xi), M6(se3::adjoint(se3::exp(xi)) * se3::right_jacobian(xi)), scaled(xi, 1e-15)));
  }
}

TEST(Se3, OperationJacobiansInBothForms) {
  const auto elements = sophus_elements();
  const std::vector<V6> xis = principal_cases();
  for (Perturbation form : forms) {
    for (std::size_t i = 0; i < xis.size(); ++i) {
      const RigidTransform<LD> x = se3::exp(xis[i]);
      const RigidTransform<LD>& y = elements[i % elements.size()];
      const V6& xi = xis[(i + 3) % xis.size()];
      const double tol = 1e-8 * (1 + static_cast<double>(x.translation.norm() + y.translation.norm()));
      M6 ja, jb, j;
      // compose
      (void)se3::compose(x, y, form, ja, jb);
      EXPECT_TRUE(near_mat(
          ja, numeric_jacobian<6, 6>([&](const V6& d) { return se3::minus(se3::plus(x, d, form) * y, x * y, form); }),
          tol));
      EXPECT_TRUE(near_mat(
          jb, numeric_jacobian<6, 6>([&](const V6& d) { return se3::minus(x * se3::plus(y, d, form), x * y, form); }),
          tol));
      // inverse
      (void)se3::inverse(x, form, j);
      EXPECT_TRUE(near_mat(j, numeric_jacobian<6, 6>([&](const V6& d) {
                             return se3::minus(se3::plus(x, d, form).inverse(), x.inverse(), form);
                           }),
                           tol));
      // exp and log
      (void)se3::exp(xi, form, j);
      EXPECT_TRUE(near_mat(
          j, numeric_jacobian<6, 6>([&](const V6& d) { return se3::minus(se3::exp(V6(xi + d)), se3::exp(xi), form); }),
          scaled(xi, 1e-8)));
      (void)se3::log(x, form, j);
      // (Log jumps at θ = π: a difference straddling it is no derivative.)
      if (se3::phi(xis[i]).norm() < 3.1L) {
        EXPECT_TRUE(near_mat(
            j, numeric_jacobian<6, 6>([&](const V6& d) { return V6(se3::log(se3::plus(x, d, form)) - se3::log(x)); }),
            tol));
      }
      // plus and minus
      (void)se3::plus(x, xi, form, ja, jb);
      EXPECT_TRUE(near_mat(ja, numeric_jacobian<6, 6>([&](const V6& d) {
                             return se3::minus(se3::plus(se3::plus(x, d, form), xi, form), se3::plus(x, xi, form),
                                               form);
                           }),
                           tol));
      EXPECT_TRUE(near_mat(jb, numeric_jacobian<6, 6>([&](const V6& d) {
                             return se3::minus(se3::plus(x, V6(xi + d), form), se3::plus(x, xi, form), form);
                           }),
                           scaled(xi, tol)));
      const RigidTransform<LD> z = se3::plus(x, V6(xi / 3), form);
      (void)se3::minus(z, x, form, ja, jb);
      EXPECT_TRUE(near_mat(ja, numeric_jacobian<6, 6>([&](const V6& d) {
                             return V6(se3::minus(se3::plus(z, d, form), x, form) - se3::minus(z, x, form));
                           }),
                           tol));
      EXPECT_TRUE(near_mat(jb, numeric_jacobian<6, 6>([&](const V6& d) {
                             return V6(se3::minus(z, se3::plus(x, d, form), form) - se3::minus(z, x, form));
                           }),
                           tol));
      // act on a point
      const V3 p(1, 2, 4);
      Eigen::Matrix<LD, 3, 6> jx;
      M3 jp;
      const V3 out = se3::act(y, p, form, jx, jp);
      EXPECT_TRUE(near_mat(out, y.apply_to_point(p), 1e-15));
      EXPECT_TRUE(near_mat(
          jx, numeric_jacobian<3, 6>([&](const V6& d) { return V3(se3::plus(y, d, form).apply_to_point(p) - out); }),
          tol));
      EXPECT_TRUE(
          near_mat(jp, numeric_jacobian<3, 3>([&](const V3& d) { return V3(y.apply_to_point(p + d) - out); }), tol));
    }
  }
}

TEST(Se3, JacobiansThroughAutoDiffIncludingTheIdentity) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  using V6A = Eigen::Matrix<AD, 6, 1>;
  std::vector<V6> cases = {V6::Zero(), tw(1e-9L, 0, 0, 1e-10L, 0, 0), tw(0.5L, -1, 2, 0.1L, 0.2L, -0.3L),
                           tw(3, 1, -2, 1.2L, -2.0L, 1.5L)};
  for (const V6& xi_ld : cases) {
    const Eigen::Matrix<double, 6, 1> xi = xi_ld.cast<double>();
    for (Perturbation form : forms) {
      V6A delta;
      for (int k = 0; k < 6; ++k) delta(k) = AD(0.0, 6, k);
      V6A xa;
      for (int k = 0; k < 6; ++k) xa(k) = AD(xi(k));
      const V6A d = se3::minus(se3::exp(V6A(xa + delta)), se3::exp(xa), form);
      Eigen::Matrix<double, 6, 6> j;
      for (int r = 0; r < 6; ++r) j.row(r) = d(r).derivatives().transpose();
      const Eigen::Matrix<double, 6, 6> want =
          form == Perturbation::right ? se3::right_jacobian(xi) : se3::left_jacobian(xi);
      EXPECT_TRUE(near_mat(j, want, 1e-12 * (1 + xi.norm()))) << xi.transpose();
    }
  }
  // At the identity Exp's derivative is the identity in both forms and −I on the translation.
  Eigen::Matrix<AD, 6, 1> delta;
  for (int k = 0; k < 6; ++k) delta(k) = AD(0.0, 6, k);
  const auto e = se3::exp(delta);
  for (int r = 0; r < 3; ++r) {
    Eigen::Matrix<double, 6, 1> want = Eigen::Matrix<double, 6, 1>::Zero();
    want(r) = -1;
    EXPECT_TRUE(near_mat(e.translation(r).derivatives(), want, 0));
  }
}

/// A screw motion written by hand: turned by angle a about the unit axis n through the point c
/// (written in the fixed frame) and slid by h·a along n — active, as a map of the fixed frame's
/// points — so the frame-sense transform is its inverse.
RigidTransform<LD> screw(const V3& n, const V3& c, LD h, LD a) {
  const M3 r = Eigen::AngleAxis<LD>(a, n).toRotationMatrix();  // active turn
  const V3 t = c - r * c + h * a * n;                          // p ↦ r p + t
  M4 active = M4::Identity();
  active.topLeftCorner<3, 3>() = r;
  active.topRightCorner<3, 1>() = t;
  return quatframe::rigid_transform_from_matrix<LD>(M4(active.inverse()));
}

TEST(Se3, ScrewLinearInterpolationFollowsTheScrew) {
  const V3 n = V3(1, 2, 2) / 3;
  const V3 c(0.5L, -1, 2);
  const LD h = 0.3L;
  const RigidTransform<LD> x0 = screw(n, c, h, 0.2L);
  const RigidTransform<LD> x1 = screw(n, c, h, 2.6L);
  for (LD s : {0.0L, 0.25L, 0.5L, 0.8L, 1.0L, 1.5L, -0.5L}) {
    const RigidTransform<LD> got = se3::sclerp(x0, x1, s);
    EXPECT_TRUE(near_mat(got.matrix(), screw(n, c, h, 0.2L + s * 2.4L).matrix(), 1e-16)) << s;
  }
  // Either form's interpolation is the same path: Exp(s·(x1 ⊖ x0 left))·x0.
  const V6 d = se3::minus(x1, x0, Perturbation::left);
  EXPECT_TRUE(
      near_mat(se3::plus(x0, V6(0.3L * d), Perturbation::left).matrix(), se3::sclerp(x0, x1, 0.3L).matrix(), 1e-16));
  // The shorter turn: q1 and −q1 give the same path.
  RigidTransform<LD> x1_flipped = x1;
  x1_flipped.rotation = -x1.rotation;
  EXPECT_TRUE(near_mat(se3::sclerp(x0, x1_flipped, 0.5L).matrix(), se3::sclerp(x0, x1, 0.5L).matrix(), 1e-16));
}

}  // namespace

namespace typed {
struct World {};
struct Body {};
using Pose = quatframe::FrameTransform<Body, World, double>;  // carries World coordinates to Body
template <typename F>
using Twist = quatframe::Twist<F, double>;

TEST(Se3Typed, TheTwistsFrameChoosesTheForm) {
  const Pose x = Pose::from_rigid_transform(se3::exp(
      Eigen::Matrix<double, 6, 1>((Eigen::Matrix<double, 6, 1>() << 0.3, -1.2, 2.0, 0.4, -0.1, 0.9).finished())));
  const Eigen::Matrix<double, 6, 1> v = (Eigen::Matrix<double, 6, 1>() << 0.1, 0.2, -0.3, 0.05, 0.02, -0.04).finished();
  // In Body (To): the left form; in World (From): the right form.
  EXPECT_TRUE(
      near_mat(x.se3_plus(Twist<Body>(v)).matrix(), se3::plus(x.rigid_transform(), v, Perturbation::left).matrix(), 0));
  EXPECT_TRUE(near_mat(x.se3_plus(Twist<World>(v)).matrix(),
                       se3::plus(x.rigid_transform(), v, Perturbation::right).matrix(), 0));
  // The same motion written in either frame: the adjoint carries World to Body coordinates.
  const Twist<Body> in_body = x * Twist<World>(v);
  EXPECT_TRUE(near_mat(x.se3_plus(in_body).matrix(), x.se3_plus(Twist<World>(v)).matrix(), 1e-14));
  // ⊖ inverts ⊕ in each form, and exp inverts log.
  const Pose y = x.se3_plus(Twist<Body>(v));
  EXPECT_TRUE(near_mat(y.se3_minus<Body>(x).vector(), v, 1e-15));
  EXPECT_TRUE(near_mat(x.se3_plus(y.se3_minus<World>(x)).matrix(), y.matrix(), 1e-14));
  EXPECT_TRUE(near_mat(Pose::exp(x.log<World>()).matrix(), x.matrix(), 1e-14));
  EXPECT_TRUE(near_mat(x.log<Body>().vector(), x.log<World>().vector(), 0));
  // The parts of a twist are typed: linear a Direction, angular a Tangent of its frame.
  const quatframe::Direction<Body, double> lin = in_body.linear();
  const quatframe::Tangent<Body, double> ang = in_body.angular();
  EXPECT_TRUE(near_mat(Twist<Body>(lin, ang).vector(), in_body.vector(), 0));
  // ScLERP typed is the untyped one.
  EXPECT_TRUE(near_mat(quatframe::sclerp(x, y, 0.4).matrix(),
                       se3::sclerp(x.rigid_transform(), y.rigid_transform(), 0.4).matrix(), 0));
}
}  // namespace typed
