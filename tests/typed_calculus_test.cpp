// The typed calculus: tangents that say their frame, Jacobians between frames, the typed spline,
// alignment, means, batch arrays and frame-graph lookups. References: the seed's ① (a frame
// turned about an axis), composition written out in the seed's order, central differences in
// long double, and the untyped layer (already checked against scipy) for the thin wrappers.
#include <random>
#include <vector>

#include "test_helpers.hpp"

#include <unsupported/Eigen/AutoDiff>  // after Eigen/Core (test_helpers.hpp)

namespace {

using namespace quatframe;
using qf_test::near_mat;
using qf_test::same_rotation;

struct G {
  static constexpr const char* name = "world";
};
struct B {
  static constexpr const char* name = "body";
};
struct S {
  static constexpr const char* name = "sensor";
};
struct Later {};  // B a little later

using LD = long double;
using V = Eigen::Vector3d;
constexpr double pi = 3.141592653589793;
constexpr double eps = 2.220446049250313e-16;

// ---- one tangent convention ----

TEST(TypedCalculus, ExpIsTheSeedsTurnAndLogGivesItBack) {
  // The seed's ①: B is A turned by θ about n (n in A) is (cos θ/2, −sin θ/2 · n); Exp of the
  // rotation vector θ·n is that rotation, whichever of the two frames the vector is written in.
  const V n = V(1, 2, 2) / 3;
  const double theta = 0.7;
  const auto by_axis = FrameRotation<B, G>::from_axis_angle(n, theta);
  const auto by_exp_g = FrameRotation<B, G>::exp(Tangent<G>(theta * n));
  const auto by_exp_b = FrameRotation<B, G>::exp(Tangent<B>(theta * n));
  const Quaternion<double> seed(std::cos(theta / 2), -std::sin(theta / 2) * n);
  EXPECT_TRUE(same_rotation(by_exp_g.quaternion(), seed, 2 * eps));
  EXPECT_TRUE(same_rotation(by_exp_b.quaternion(), by_axis.quaternion(), 2 * eps));
  EXPECT_TRUE(near_mat(by_axis.log<G>().coords(), V(theta * n), 4 * eps));
  EXPECT_TRUE(near_mat(by_axis.log<B>().coords(), by_axis.to_rotation_vector(), 4 * eps));
  // The same numbers as the untyped so3 and the representation functions: one convention.
  EXPECT_TRUE(near_mat(so3::log(by_axis.quaternion()), rotation_vector_from_quaternion(by_axis.quaternion()), 4 * eps));
}

TEST(TypedCalculus, PlusTurnsTheToFrameInEitherFramesCoordinates) {
  // ^G_B q of a body, and a gyroscope in B reading ω for dt: the body B' is B turned by ω·dt
  // about that axis of B, ^G_B' = ^B_B' ⊗ ^G_B (the seed's composition), with ^B_B' from ①.
  std::mt19937_64 gen(11);
  for (int i = 0; i < 50; ++i) {
    const auto G_to_B = FrameRotation<B, G>::random(gen);
    const V omega_dt(0.01 * i - 0.2, 0.3, -0.05 * i);
    const auto B_to_later = FrameRotation<Later, B>::from_axis_angle(omega_dt.normalized(), omega_dt.norm());
    const Quaternion<double> want = (B_to_later * G_to_B).quaternion();
    // Left form: the tangent written in B (the To frame).
    EXPECT_TRUE(same_rotation(G_to_B.plus(Tangent<B>(omega_dt)).quaternion(), want, 4 * eps)) << i;
    // Right form: the same turn written in G (the From frame): ω in G is R⁻¹·ω.
    const Tangent<G> omega_dt_in_G = G_to_B.inverse() * Tangent<B>(omega_dt);
    EXPECT_TRUE(same_rotation(G_to_B.plus(omega_dt_in_G).quaternion(), want, 4 * eps)) << i;
    // minus is the inverse of plus, in both forms.
    const auto later = G_to_B.plus(Tangent<B>(omega_dt));
    EXPECT_TRUE(near_mat(later.minus<B>(G_to_B).coords(), omega_dt, 1e-15)) << i;
    EXPECT_TRUE(near_mat(later.minus<G>(G_to_B).coords(), omega_dt_in_G.coords(), 1e-15)) << i;
  }
}

TEST(TypedCalculus, PlusKeepsTheRotationUnit) {
  auto q = FrameRotation<B, G, float>::identity();
  for (int i = 0; i < 1000000; ++i) q = q.plus(Tangent<B, float>(0.1f, -0.2f, 0.05f));
  EXPECT_NEAR(q.quaternion().norm(), 1.0f, 4 * 1.2e-7f);
}

// Central differences in long double of a typed function, in the chosen tangent frames.
template <typename F>
Eigen::Matrix3d numeric(F&& f) {
  Eigen::Matrix<LD, 3, 3> j;
  const LD h = 1e-7L;
  for (int c = 0; c < 3; ++c) {
    Eigen::Matrix<LD, 3, 1> d = Eigen::Matrix<LD, 3, 1>::Zero();
    d(c) = h;
    j.col(c) = (f(d) - f(Eigen::Matrix<LD, 3, 1>(-d))) / (2 * h);
  }
  return j.cast<double>();
}

TEST(TypedCalculus, JacobiansMatchCentralDifferencesInBothForms) {
  using L = LD;
  using RL = FrameRotation<B, G, L>;
  using R2 = FrameRotation<S, B, L>;
  using T3 = Eigen::Matrix<L, 3, 1>;
  std::mt19937_64 gen(5);
  for (int i = 0; i < 20; ++i) {
    const RL x = RL::random(gen);
    const RL y = RL::random(gen);
    const R2 a = R2::random(gen);
    const T3 phi(0.3L - 0.05L * i, 0.2L, -0.4L);
    const Point<G, L> v(1.5L, -0.5L, 2.0L);
    // Left form: tangents in B (To); right form: tangents in G (From).
    {
      Jacobian<B, B, L> jx, jphi;
      const RL out = x.plus(Tangent<B, L>(phi), jx, jphi);
      EXPECT_TRUE(same_rotation(out.quaternion(), x.plus(Tangent<B, L>(phi)).quaternion(), 1e-18));
      EXPECT_TRUE(near_mat(jx.matrix().cast<double>(), numeric([&](const T3& d) {
                             return x.plus(Tangent<B, L>(d)).plus(Tangent<B, L>(phi)).template minus<B>(out).coords();
                           }),
                           1e-9));
      EXPECT_TRUE(near_mat(jphi.matrix().cast<double>(), numeric([&](const T3& d) {
                             return x.plus(Tangent<B, L>(T3(phi + d))).template minus<B>(out).coords();
                           }),
                           1e-9));
      Jacobian<G, G, L> jxr, jphir;
      const RL outr = x.plus(Tangent<G, L>(phi), jxr, jphir);
      EXPECT_TRUE(near_mat(jxr.matrix().cast<double>(), numeric([&](const T3& d) {
                             return x.plus(Tangent<G, L>(d)).plus(Tangent<G, L>(phi)).template minus<G>(outr).coords();
                           }),
                           1e-9));
      EXPECT_TRUE(near_mat(jphir.matrix().cast<double>(), numeric([&](const T3& d) {
                             return x.plus(Tangent<G, L>(T3(phi + d))).template minus<G>(outr).coords();
                           }),
                           1e-9));
    }
    {
      Jacobian<B, B, L> jy, jx;
      const Tangent<B, L> d0 = y.minus<B>(x, jy, jx);
      EXPECT_TRUE(near_mat(jy.matrix().cast<double>(),
                           numeric([&](const T3& d) { return y.plus(Tangent<B, L>(d)).template minus<B>(x).coords(); }),
                           1e-9));
      EXPECT_TRUE(near_mat(jx.matrix().cast<double>(),
                           numeric([&](const T3& d) { return y.template minus<B>(x.plus(Tangent<B, L>(d))).coords(); }),
                           1e-9));
      EXPECT_TRUE(near_mat(d0.coords().cast<double>(), y.minus<B>(x).coords().cast<double>(), 0));
      Jacobian<G, G, L> jl;
      (void)x.log<G>(jl);
      EXPECT_TRUE(near_mat(jl.matrix().cast<double>(),
                           numeric([&](const T3& d) { return x.plus(Tangent<G, L>(d)).template log<G>().coords(); }),
                           1e-9));
    }
    {
      // act: d(R·v)/d(R perturbed in B) and d(R·v)/dv.
      Jacobian<B, B, L> jr;
      Jacobian<B, G, L> jv;
      const Point<B, L> out = x.act(v, jr, jv);
      EXPECT_TRUE(near_mat(out.coords().cast<double>(), (x * v).coords().cast<double>(), 1e-15));
      EXPECT_TRUE(near_mat(jr.matrix().cast<double>(),
                           numeric([&](const T3& d) { return (x.plus(Tangent<B, L>(d)) * v).coords(); }), 1e-9));
      EXPECT_TRUE(near_mat(jv.matrix().cast<double>(), x.matrix().cast<double>(), 1e-15));
      Jacobian<B, G, L> jrr;
      (void)x.act(v, jrr, jv);
      EXPECT_TRUE(near_mat(jrr.matrix().cast<double>(),
                           numeric([&](const T3& d) { return (x.plus(Tangent<G, L>(d)) * v).coords(); }), 1e-9));
    }
    {
      // inverse: right form G → the inverse's From (B); left form B → G.
      Jacobian<B, G, L> jright;
      const FrameRotation<G, B, L> inv = x.inverse(jright);
      EXPECT_TRUE(near_mat(jright.matrix().cast<double>(), numeric([&](const T3& d) {
                             return x.plus(Tangent<G, L>(d)).inverse().template minus<B>(inv).coords();
                           }),
                           1e-9));
      Jacobian<G, B, L> jleft;
      (void)x.inverse(jleft);
      EXPECT_TRUE(near_mat(jleft.matrix().cast<double>(), numeric([&](const T3& d) {
                             return x.plus(Tangent<B, L>(d)).inverse().template minus<G>(inv).coords();
                           }),
                           1e-9));
    }
    {
      // compose a (S ← B) with x (B ← G): right form tangents in B, G, G; left form S, S, B.
      Jacobian<G, B, L> ja;
      Jacobian<G, G, L> jb;
      const FrameRotation<S, G, L> ab = compose(a, x, ja, jb);
      EXPECT_TRUE(same_rotation(ab.quaternion(), (a * x).quaternion(), 1e-18));
      EXPECT_TRUE(near_mat(
          ja.matrix().cast<double>(),
          numeric([&](const T3& d) { return (a.plus(Tangent<B, L>(d)) * x).template minus<G>(ab).coords(); }), 1e-9));
      EXPECT_TRUE(near_mat(
          jb.matrix().cast<double>(),
          numeric([&](const T3& d) { return (a * x.plus(Tangent<G, L>(d))).template minus<G>(ab).coords(); }), 1e-9));
      Jacobian<S, S, L> jal;
      Jacobian<S, B, L> jbl;
      (void)compose(a, x, jal, jbl);
      EXPECT_TRUE(near_mat(
          jal.matrix().cast<double>(),
          numeric([&](const T3& d) { return (a.plus(Tangent<S, L>(d)) * x).template minus<S>(ab).coords(); }), 1e-9));
      EXPECT_TRUE(near_mat(
          jbl.matrix().cast<double>(),
          numeric([&](const T3& d) { return (a * x.plus(Tangent<B, L>(d))).template minus<S>(ab).coords(); }), 1e-9));
      // The chain rule keeps the frames: d(ab)/d(x) · d(x)/d(φ) in the left form.
      Jacobian<B, B, L> jx, jphi;
      (void)x.plus(Tangent<B, L>(phi), jx, jphi);
      const Jacobian<S, B, L> chained = jbl * jphi;
      EXPECT_TRUE(near_mat(chained.matrix().cast<double>(), (jbl.matrix() * jphi.matrix()).cast<double>(), 0));
    }
  }
}

TEST(TypedCalculus, TransformOnSO3TimesR3) {
  const auto x = FrameTransform<G, B>(FrameRotation<G, B>::from_axis_angle(V(0, 0, 1), 0.4), Point<G>(1, 2, 3));
  const Tangent<G> turn(0.01, -0.02, 0.03);
  const Direction<G> shift(0.5, 0, -0.5);
  const auto y = x.plus(turn, shift);
  EXPECT_TRUE(same_rotation(y.rotation().quaternion(), x.rotation().plus(turn).quaternion(), 0));
  EXPECT_TRUE(near_mat(y.origin().coords(), V(1.5, 2, 2.5), 0));
  const auto d = y.minus<G>(x);
  EXPECT_TRUE(near_mat(d.turn.coords(), turn.coords(), 1e-16));
  EXPECT_TRUE(near_mat(d.shift.coords(), shift.coords(), 1e-15));
}

TEST(TypedCalculus, WhatCannotThrowIsNoexceptAndWhatValidatesIsNot) {
  const V v(0.1, 0.2, 0.3);
  const Quaternion<double> q;
  const FrameRotation<B, G> r;
  const FrameTransform<B, G> x;
  Jacobian<B, B> j;
  // Unchecked paths: noexcept for the built-in floating types.
  static_assert(noexcept(q * q)&& noexcept(q.conjugate())&& noexcept(canonical(q))&& noexcept(renormalized(q)));
  static_assert(
      noexcept(transform(q, v))&& noexcept(matrix_from_quaternion(q))&& noexcept(rotation_vector_from_quaternion(q)));
  static_assert(noexcept(so3::exp(v))&& noexcept(so3::log(q))&& noexcept(so3::right_jacobian(v)));
  static_assert(noexcept(r * r)&& noexcept(r.inverse())&& noexcept(r * v)&& noexcept(r.plus(Tangent<B>(v))));
  static_assert(noexcept(r.minus<G>(r))&& noexcept(r.plus(Tangent<B>(v), j, j))&& noexcept(r.matrix()));
  static_assert(noexcept(x * x)&& noexcept(x * Point<G>(v))&& noexcept(x.inverse())&& noexcept(angular_distance(r, r)));
  static_assert(noexcept(FrameRotation<B, G>::try_from_quaternion(q)));
  // Validating paths may throw.
  static_assert(!noexcept(q.normalized()) && !noexcept(FrameRotation<B, G>::from_quaternion(q)));
  static_assert(!noexcept(quaternion_from_rotation_vector(v)) && !noexcept(r.to_gibbs()));
  // An automatic-differentiation scalar gets no promise (it may allocate).
  static_assert(!noexcept(so3::exp(Eigen::Matrix<Eigen::AutoDiffScalar<Eigen::VectorXd>, 3, 1>())));
  SUCCEED();
}

// ---- the estimation parts, typed ----

TEST(TypedEstimation, SplineAgreesWithTheUntypedOneAndSaysItsFrames) {
  const V rate(0.3, -0.2, 0.5);  // B turns at `rate`, written in B
  std::vector<double> times;
  std::vector<FrameRotation<B, G>> keys;
  for (int i = 0; i < 6; ++i) {
    times.push_back(0.7 * i);
    keys.push_back(FrameRotation<B, G>::exp(Tangent<B>(rate * times.back())));
  }
  const RotationSpline<B, G> spline(times, keys);
  for (double t : {0.0, 0.33, 1.4, 3.5}) {
    EXPECT_TRUE(same_rotation(spline.rotation(t).quaternion(),
                              FrameRotation<B, G>::exp(Tangent<B>(rate * t)).quaternion(), 1e-15));
    const Tangent<B> w = spline.angular_velocity(t);
    EXPECT_TRUE(near_mat(w.coords(), rate, 1e-14)) << t;
    // About a fixed axis, the rate written in G is the same vector.
    const Tangent<G> w_g = spline.angular_velocity<G>(t);
    EXPECT_TRUE(near_mat(w_g.coords(), rate, 1e-14)) << t;
    EXPECT_TRUE(near_mat(spline.angular_acceleration(t).coords(), V::Zero(), 1e-13)) << t;
  }
  // A turning key set: the typed velocity in G is R⁻¹ times the one in B, and integrating it
  // with plus in G form follows the spline.
  std::vector<FrameRotation<B, G>> turning = {FrameRotation<B, G>::identity()};
  for (int i = 1; i < 6; ++i) turning.push_back(turning.back().plus(Tangent<B>(0.3, 0.1 * i, -0.2)));
  const RotationSpline<B, G> s2(times, turning);
  const double t = 1.9, h = 1e-6;
  const Tangent<G> w_g = s2.angular_velocity<G>(t);
  EXPECT_TRUE(near_mat(w_g.coords(), (s2.rotation(t).inverse() * s2.angular_velocity<B>(t)).coords(), 1e-15));
  const Tangent<G> numeric_g = s2.rotation(t + h).minus<G>(s2.rotation(t - h)) / (2 * h);
  EXPECT_TRUE(near_mat(w_g.coords(), numeric_g.coords(), 1e-8));
}

TEST(TypedEstimation, AlignReturnsTheRotationOfTheNamedFrames) {
  const auto truth = FrameRotation<S, B>::from_euler(V(0.3, -0.7, 1.1), EulerSequence::zyx(), EulerFrame::intrinsic);
  std::vector<Direction<B>> in_body = {Direction<B>(1, 0, 0), Direction<B>(0, 1, 0), Direction<B>(0.6, 0, 0.8)};
  const std::vector<Direction<S>> in_sensor = {truth * in_body[0], truth * in_body[1], truth * in_body[2]};
  const FrameAlignment<S, B> r = align_directions(in_body, in_sensor);
  const FrameRotation<S, B> estimate = r.rotation;
  EXPECT_TRUE(same_rotation(estimate.quaternion(), truth.quaternion(), 4 * eps));
  EXPECT_TRUE(r.unique);
  EXPECT_LT(r.rssd, 1e-15);
  EXPECT_TRUE(r.covariance.has_value());
}

TEST(TypedEstimation, MeansOfRotationsOfTheSameFrames) {
  const auto centre = FrameRotation<B, G>::exp(Tangent<G>(0.5, -1.0, 2.0));
  std::vector<FrameRotation<B, G>> rs = {centre.plus(Tangent<B>(0.1, 0, 0)), centre.plus(Tangent<B>(-0.1, 0, 0))};
  const FrameRotation<B, G> chordal = chordal_mean(rs);
  EXPECT_TRUE(same_rotation(chordal.quaternion(), centre.quaternion(), 4 * eps));
  const auto g = geodesic_mean(rs, {1.0, 1.0});
  EXPECT_TRUE(g.converged);
  EXPECT_TRUE(same_rotation(g.mean.quaternion(), centre.quaternion(), 4 * eps));
  // Weighted 3:1 on one axis: the weighted mean turn, 0.1·(3 − 1)/4 along it.
  const auto w = geodesic_mean(rs, {3.0, 1.0});
  EXPECT_TRUE(near_mat(w.mean.minus<B>(centre).coords(), V(0.05, 0, 0), 1e-15));
}

TEST(TypedEstimation, ErrorStateFilterInFrames) {
  // docs/calculus.md's example, run: the body turns at a known rate (read exactly by the gyroscope),
  // the estimate starts 0.2 rad off, and a camera mounted in the body sees two stars each step.
  struct World {};
  struct Body {};
  struct Camera {};
  const V gyro(0.2, -0.1, 0.3);
  const double dt = 0.1;
  const auto mount =
      FrameRotation<Camera, Body>::from_euler(V(0.1, 0.5, -0.3), EulerSequence::zyx(), EulerFrame::intrinsic);
  const std::vector<Direction<World>> stars = {Direction<World>(0, 0, 1), Direction<World>(V(1, 1, 0).normalized())};
  auto truth = FrameRotation<Body, World>::from_axis_angle(V(0, 1, 0), 0.8);
  FrameRotation<Body, World> attitude = truth.plus(Tangent<Body>(0.12, -0.1, 0.12));  // 0.2 rad off
  Eigen::Matrix3d P = 0.04 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Q = 1e-6 * Eigen::Matrix3d::Identity();  // keeps the gain: no overconfidence
  const Eigen::Matrix3d R = 1e-8 * Eigen::Matrix3d::Identity();
  const double start_error = attitude.minus<Body>(truth).norm();
  for (int step = 0; step < 30; ++step) {
    truth = truth.plus(Tangent<Body>(gyro * dt));
    Jacobian<Body, Body> F, G;
    attitude = attitude.plus(Tangent<Body>(gyro * dt), F, G);
    P = F.matrix() * P * F.matrix().transpose() + G.matrix() * Q * G.matrix().transpose();
    for (const Direction<World>& star_in_world : stars) {
      const Direction<Camera> seen_in_camera = mount * (truth * star_in_world);
      Jacobian<Body, Body> J_att;
      Jacobian<Body, World> J_star;
      const Direction<Camera> predicted = mount * attitude.act(star_in_world, J_att, J_star);
      const Jacobian<Camera, Body> H = Jacobian<Camera, Body>(mount.matrix()) * J_att;
      const Eigen::Matrix3d S = H.matrix() * P * H.matrix().transpose() + R;
      const Eigen::Matrix3d K = P * H.matrix().transpose() * S.inverse();
      attitude = attitude.plus(Tangent<Body>(K * (seen_in_camera - predicted).coords()));
      P = (Eigen::Matrix3d::Identity() - K * H.matrix()) * P;
    }
  }
  EXPECT_GT(start_error, 0.19);
  EXPECT_LT(attitude.minus<Body>(truth).norm(), 1e-12);  // about 100 times smaller each step
  EXPECT_LT(P.trace(), 1e-7);                            // and the filter knows it
}

// ---- batch arrays of typed values ----

TEST(TypedBatch, ArraysOfFrameValuesGoThroughTheKernels) {
  std::mt19937_64 gen(9);
  std::normal_distribution<double> g;
  const auto B_from_G = FrameRotation<B, G>::random(gen);
  const auto S_from_B = FrameTransform<S, B>(FrameRotation<S, B>::random(gen), Point<S>(1, -2, 3));
  std::vector<Point<G>> points;
  std::vector<Direction<B>> dirs;
  for (int i = 0; i < 37; ++i) {
    points.emplace_back(g(gen), g(gen), g(gen));
    dirs.emplace_back(g(gen), g(gen), g(gen));
  }
  std::vector<Point<B>> points_b(points.size());
  transform_vectors(B_from_G, points.data(), points_b.data(), points.size());
  std::vector<Direction<S>> dirs_s(dirs.size());
  transform_vectors(S_from_B, dirs.data(), dirs_s.data(), dirs.size());
  std::vector<Point<S>> points_s(points.size());
  transform_vectors(S_from_B, points_b.data(), points_s.data(), points_b.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_TRUE(near_mat(points_b[i].coords(), (B_from_G * points[i]).coords(), 4 * eps * 4));
    EXPECT_TRUE(near_mat(dirs_s[i].coords(), (S_from_B * dirs[i]).coords(), 4 * eps * 4));
    EXPECT_TRUE(near_mat(points_s[i].coords(), (S_from_B * points_b[i]).coords(), 4 * eps * 8));
  }
  std::vector<FrameRotation<S, B>> a;
  std::vector<FrameRotation<B, G>> b;
  for (int i = 0; i < 21; ++i) {
    a.push_back(FrameRotation<S, B>::random(gen));
    b.push_back(FrameRotation<B, G>::random(gen));
  }
  std::vector<FrameRotation<S, G>> ab(a.size());
  compose_rotations(a.data(), b.data(), ab.data(), a.size());
  std::vector<double> angles(3 * ab.size());
  euler_from_rotations(ab.data(), angles.data(), ab.size(), EulerSequence::zyx(), EulerFrame::intrinsic);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(same_rotation(ab[i].quaternion(), (a[i] * b[i]).quaternion(), 4 * eps));
    const auto e = ab[i].to_euler(EulerSequence::zyx(), EulerFrame::intrinsic);
    EXPECT_TRUE(near_mat(Eigen::Map<const V>(&angles[3 * i]), e.angles, 16 * eps));
  }
}

// ---- the frame graph with named tags ----

TEST(TypedFrameGraph, LookupByTagsGivesTheTransformOfThoseFrames) {
  FrameGraph graph;
  graph.add_root(G::name);
  const auto G_from_B =
      FrameTransform<G, B>(FrameRotation<G, B>::from_axis_angle(V(0, 0, 1), pi / 2), Point<G>(1, 0, 0));
  const auto B_from_S =
      FrameTransform<B, S>(FrameRotation<B, S>::from_axis_angle(V(0, 1, 0), pi / 2), Point<B>(0, 0, 2));
  graph.add_frame(G_from_B);
  graph.add_frame(B_from_S);
  const FrameTransform<G, S> G_from_S = graph.lookup<G, S>();
  const Point<S> p(0.1, 0.2, 0.3);
  EXPECT_TRUE(near_mat((G_from_S * p).coords(), (G_from_B * (B_from_S * p)).coords(), 4 * eps));
  const FrameTransform<S, G> S_from_G = graph.lookup<S, G>();
  EXPECT_TRUE(near_mat((S_from_G * (G_from_S * p)).coords(), p.coords(), 8 * eps));
  EXPECT_EQ(graph.parent(S::name), "body");
}

TEST(TypedFrameGraph, SamplesOfMovingFramesAreCheckedAgainstTheParent) {
  FrameGraph graph;
  graph.add_root(G::name);
  graph.add_moving_frame(B::name, G::name, 10.0);
  graph.add_sample(0.0, FrameTransform<G, B>());
  graph.add_sample(1.0, FrameTransform<G, B>(FrameRotation<G, B>::from_axis_angle(V(0, 0, 1), 1.0), Point<G>(2, 0, 0)));
  const auto half = graph.lookup<G, B>(0.5);
  EXPECT_NEAR(half.rotation().to_axis_angle().angle, 0.5, 4 * eps);
  EXPECT_TRUE(near_mat(half.origin().coords(), V(1, 0, 0), 4 * eps));
  graph.add_frame(FrameTransform<B, S>());
  EXPECT_EQ(qf_test::code_of([&] { graph.add_sample(2.0, FrameTransform<G, S>()); }), ErrorCode::unknown_frame);
  EXPECT_EQ(qf_test::code_of([&] { (void)graph.lookup<G, B>(5.0); }), ErrorCode::out_of_range);
}

}  // namespace
