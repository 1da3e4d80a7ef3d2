// ceres' Jet (Debian libceres-dev, header only) through quatframe: the calculus's closed-form
// Jacobians, untyped and typed, against Jet's forward-mode derivatives; the spline and the matrix
// conversions differentiated by Jet against central differences in long double.
#include <ceres/jet.h>

#include <random>
#include <vector>

#include "test_helpers.hpp"

namespace {

using namespace quatframe;
using qf_test::near_mat;
using J = ceres::Jet<double, 3>;
using JV = Eigen::Matrix<J, 3, 1>;
using V = Eigen::Vector3d;
using M = Eigen::Matrix3d;
constexpr so3::Perturbation forms[] = {so3::Perturbation::right, so3::Perturbation::left};

struct A {};
struct B {};
struct C {};

/// δ = 0 as three independent variables.
JV variables() {
  JV d;
  for (int i = 0; i < 3; ++i) d(i) = J(0.0, i);
  return d;
}
M derivatives(const JV& out) {
  M j;
  for (int r = 0; r < 3; ++r) j.row(r) = out(r).v.transpose();
  return j;
}
Quaternion<J> lift(const Quaternion<double>& q) { return Quaternion<J>(J(q.w()), J(q.x()), J(q.y()), J(q.z())); }
JV lift(const V& v) { return JV(J(v.x()), J(v.y()), J(v.z())); }

std::vector<V> tangents() {
  return {V(0, 0, 0), V(1e-9, -2e-9, 3e-9), V(0.3, -1.2, 0.5), V(2.9, 0.1, -0.4), V(0, 0, 3.0), V(-1.0, 2.0, 0.5)};
}

TEST(Jet, So3JacobiansAreJetsDerivatives) {
  const V v(0.7, -1.3, 2.1);
  for (const V& phi : tangents()) {
    const Quaternion<double> q = so3::exp(phi);
    const Quaternion<double> p = so3::exp(V(0.4, 0.2, -0.9));
    for (so3::Perturbation form : forms) {
      M ja, jb;
      // Exp: Exp(φ + δ) ⊖ Exp(φ)
      (void)so3::exp(phi, form, ja);
      EXPECT_TRUE(near_mat(derivatives(so3::minus(so3::exp(JV(lift(phi) + variables())), lift(q), form)), ja, 1e-13))
          << phi.transpose();
      // Log: Log(q ⊕ δ)
      (void)so3::log(q, form, ja);
      if (phi.norm() < 3.0) {
        EXPECT_TRUE(near_mat(derivatives(so3::log(so3::plus(lift(q), variables(), form))), ja, 1e-12))
            << phi.transpose();
      }
      // act: M(q ⊕ δ)·v
      (void)so3::act(q, v, form, ja, jb);
      EXPECT_TRUE(near_mat(derivatives(transform(so3::plus(lift(q), variables(), form), lift(v))), ja, 1e-13));
      // compose: (q ⊕ δ) ⊗ p ⊖ q ⊗ p and q ⊗ (p ⊕ δ) ⊖ q ⊗ p
      (void)so3::compose(q, p, form, ja, jb);
      const Quaternion<J> qp = lift(q * p);
      EXPECT_TRUE(
          near_mat(derivatives(so3::minus(so3::plus(lift(q), variables(), form) * lift(p), qp, form)), ja, 1e-13));
      EXPECT_TRUE(
          near_mat(derivatives(so3::minus(lift(q) * so3::plus(lift(p), variables(), form), qp, form)), jb, 1e-13));
      // inverse: (q ⊕ δ)⁻¹ ⊖ q⁻¹
      (void)so3::inverse(q, form, ja);
      EXPECT_TRUE(near_mat(
          derivatives(so3::minus(so3::plus(lift(q), variables(), form).conjugate(), lift(q.conjugate()), form)), ja,
          1e-13));
    }
  }
}

TEST(Jet, TypedJacobiansAreJetsDerivatives) {
  std::mt19937_64 gen(4);
  for (int i = 0; i < 10; ++i) {
    const auto x = FrameRotation<B, A>::random(gen);
    const auto y = FrameRotation<B, A>::random(gen);
    const auto xj = FrameRotation<B, A, J>::from_unit_quaternion_unchecked(lift(x.quaternion()));
    const auto yj = FrameRotation<B, A, J>::from_unit_quaternion_unchecked(lift(y.quaternion()));
    // minus in B (left form) with respect to y and x.
    Jacobian<B, B> jy, jx;
    (void)y.minus<B>(x, jy, jx);
    EXPECT_TRUE(near_mat(derivatives(yj.plus(Tangent<B, J>(variables())).minus<B>(xj).coords()), jy.matrix(), 1e-12));
    EXPECT_TRUE(near_mat(derivatives(yj.minus<B>(xj.plus(Tangent<B, J>(variables()))).coords()), jx.matrix(), 1e-12));
    // act on a point, the rotation perturbed in A (right form).
    const Point<A> p(1.0, -2.0, 0.5);
    Jacobian<B, A> jr, jv;
    (void)x.act(p, jr, jv);
    const Point<A, J> pj(lift(p.coords()));
    EXPECT_TRUE(near_mat(derivatives((xj.plus(Tangent<A, J>(variables())) * pj).coords()), jr.matrix(), 1e-13));
  }
}

TEST(Jet, SplineAndMatrixConversionsDifferentiateAsCentralDifferences) {
  // d rotation(t) / d (the second key turned by δ in B), by Jet and by central differences.
  const std::vector<double> times = {0.0, 1.0, 2.5, 3.0};
  const std::vector<V> turns = {V(0.1, 0.2, 0.3), V(0.5, -0.2, 0.1), V(0.9, 0.4, -0.3), V(1.2, 0.8, 0.0)};
  const auto spline_at = [&](const auto& delta, double t) {
    using T = typename std::decay_t<decltype(delta)>::Scalar;
    std::vector<Quaternion<T>> keys;
    for (std::size_t k = 0; k < turns.size(); ++k) {
      Quaternion<T> key = so3::exp(Vector3<T>(turns[k].cast<T>()));
      if (k == 1) key = so3::exp(delta) * key;
      keys.push_back(key);
    }
    const QuaternionSpline<T> spline(std::vector<T>(times.begin(), times.end()), keys);
    return spline.rotation(T(t));
  };
  using L = long double;
  const Quaternion<long double> base = spline_at(Vector3<L>(Vector3<L>::Zero()), 1.7);
  const Quaternion<J> with_jet = spline_at(variables(), 1.7);
  M numeric;
  const L h = 1e-6L;
  for (int c = 0; c < 3; ++c) {
    Vector3<L> d = Vector3<L>::Zero();
    d(c) = h;
    const Vector3<L> plus = so3::minus(spline_at(d, 1.7), base, so3::Perturbation::left);
    const Vector3<L> minus = so3::minus(spline_at(Vector3<L>(-d), 1.7), base, so3::Perturbation::left);
    numeric.col(c) = ((plus - minus) / (2 * h)).cast<double>();
  }
  const Quaternion<J> base_j = lift(base.cast<double>());
  EXPECT_TRUE(near_mat(derivatives(so3::minus(with_jet, base_j, so3::Perturbation::left)), numeric, 1e-8));
  EXPECT_GT(numeric.norm(), 0.1);  // the second key matters at t = 1.7

  // FrameRotation::from_matrix and euler_from_matrix through Jet, against central differences.
  const V phi(0.3, -0.8, 0.5);
  const auto angles_of = [&](const auto& delta) {
    using T = typename std::decay_t<decltype(delta)>::Scalar;
    const Matrix3<T> m = so3::exp_matrix(Vector3<T>(Vector3<T>(phi.cast<T>()) + delta));
    const auto r = FrameRotation<B, A, T>::from_matrix(m);
    return euler_from_matrix(r.matrix(), EulerSequence::zyx(), EulerFrame::intrinsic).angles;
  };
  const JV jet_angles = angles_of(variables());
  M numeric_e;
  for (int c = 0; c < 3; ++c) {
    Vector3<L> d = Vector3<L>::Zero();
    d(c) = h;
    numeric_e.col(c) = ((angles_of(d) - angles_of(Vector3<L>(-d))) / (2 * h)).cast<double>();
  }
  EXPECT_TRUE(near_mat(derivatives(jet_angles), numeric_e, 1e-8));
}

}  // namespace

namespace {

using J6 = ceres::Jet<double, 6>;

TEST(Jet, Se3JacobiansAreTheDerivativesOfExp) {
  // Jr and Jl of SE(3) against Jet's derivative of Exp(ξ + δ) ⊖ Exp(ξ) at δ = 0, the identity included.
  using V6 = Eigen::Matrix<double, 6, 1>;
  using V6J = Eigen::Matrix<J6, 6, 1>;
  const std::vector<V6> cases = {V6::Zero(), (V6() << 1e-9, 0, 2e-9, -1e-9, 3e-9, 0).finished(),
                                 (V6() << 0.4, -1.0, 2.0, 0.3, -1.2, 0.5).finished(),
                                 (V6() << -3.0, 0.5, 1.0, 2.9, 0.1, -0.4).finished()};
  for (const V6& xi : cases) {
    for (so3::Perturbation form : forms) {
      V6J x, d;
      for (int k = 0; k < 6; ++k) {
        x(k) = J6(xi(k));
        d(k) = J6(0.0, k);
      }
      const V6J out = se3::minus(se3::exp(V6J(x + d)), se3::exp(x), form);
      Eigen::Matrix<double, 6, 6> jac;
      for (int r = 0; r < 6; ++r) jac.row(r) = out(r).v.transpose();
      const Eigen::Matrix<double, 6, 6> want =
          form == so3::Perturbation::right ? se3::right_jacobian(xi) : se3::left_jacobian(xi);
      EXPECT_TRUE(near_mat(jac, want, 1e-12 * (1 + xi.norm()))) << xi.transpose();
    }
  }
}

}  // namespace
