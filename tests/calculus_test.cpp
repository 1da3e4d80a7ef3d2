// Interpolation, averaging and alignment: against scipy's Slerp, RotationSpline, Rotation.mean
// and Rotation.align_vectors (tests/reference/scipy_calculus_reference.json, written by
// make_scipy_calculus_reference.py, which documents how scipy's values map onto quatframe's),
// against hand-solved cases, and on the degenerate inputs where libraries go wrong.
#include <cmath>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <quatframe/alignment.hpp>
#include <quatframe/averaging.hpp>
#include <quatframe/spline.hpp>

#include "test_helpers.hpp"

namespace {

using quatframe::ErrorCode;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using M = quatframe::Matrix3<double>;
using qf_test::code_of;
using qf_test::near_mat;
using qf_test::same_rotation;
namespace so3 = quatframe::so3;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = std::acos(-1.0);

const nlohmann::json& reference() {
  static const nlohmann::json data = [] {
    std::ifstream in(QUATFRAME_REFERENCE_DIR "/scipy_calculus_reference.json");
    if (!in) throw std::runtime_error("cannot open " QUATFRAME_REFERENCE_DIR "/scipy_calculus_reference.json");
    return nlohmann::json::parse(in);
  }();
  return data;
}

V vec3(const nlohmann::json& j) { return V(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }
Q quat(const nlohmann::json& j) {
  return Q(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>());
}
M mat3(const nlohmann::json& j) {
  M m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j[r][c].get<double>();
  return m;
}
std::vector<Q> quats(const nlohmann::json& j) {
  std::vector<Q> out;
  for (const auto& q : j) out.push_back(quat(q));
  return out;
}
std::vector<double> numbers(const nlohmann::json& j) {
  std::vector<double> out;
  if (!j.is_null())
    for (const auto& x : j) out.push_back(x.get<double>());
  return out;
}

TEST(CalculusReference, IsThere) {
  EXPECT_GE(reference()["slerp"].size(), 20u);
  EXPECT_GE(reference()["spline"].size(), 5u);
  EXPECT_GE(reference()["mean"].size(), 10u);
  EXPECT_GE(reference()["align"].size(), 9u);
}

// ---- slerp ----

TEST(Slerp, MatchesScipy) {
  for (const auto& c : reference()["slerp"]) {
    const Q q0 = quat(c["q0"]), q1 = quat(c["q1"]);
    for (std::size_t i = 0; i < c["t"].size(); ++i) {
      const double t = c["t"][i].get<double>();
      EXPECT_TRUE(same_rotation(quatframe::slerp(q0, q1, t), quat(c["result"][i]), 8 * eps)) << c["kind"] << " t=" << t;
    }
  }
}

TEST(Slerp, ShortestPathAndStableAtTheExtremes) {
  const Q q0 = so3::exp(V(0.3, -0.2, 0.9));
  // The same rotation with the other sign: slerp stays put instead of turning a full circle.
  for (double t : {0.0, 0.3, 1.0}) EXPECT_TRUE(same_rotation(quatframe::slerp(q0, Q(-q0), t), q0, 4 * eps));
  // Nearly equal: from the identity, the midpoint of a 1e-13 rad turn has half its vector part,
  // to relative precision (no 0/0 in sin((1−s)Ω)/sin Ω).
  const V tiny(1e-13, -2e-13, 3e-13);
  const Q mid_tiny = quatframe::slerp(Q(1, 0, 0, 0), so3::exp(tiny), 0.5);
  EXPECT_TRUE(near_mat(mid_tiny.vec(), V(-tiny / 4), 2 * eps * 1e-13));  // Exp(φ) ≈ (1, −φ/2)
  // Away from the identity the inputs hold a small turn only to their rounding (absolute ε).
  const Q q1 = q0 * so3::exp(tiny);
  EXPECT_TRUE(near_mat(so3::minus(quatframe::slerp(q0, q1, 0.5), q0, so3::Perturbation::right), V(tiny / 2), 4 * eps));
  // Nearly opposite (a turn of π − 1e-9): the midpoint is π/2 − 5e-10 along the same axis.
  const V axis = V(1, 2, -2).normalized();
  const Q far = q0 * so3::exp(V((pi - 1e-9) * axis));
  const V mid = so3::minus(quatframe::slerp(q0, far, 0.5), q0, so3::Perturbation::right);
  EXPECT_TRUE(near_mat(mid, V((pi / 2 - 5e-10) * axis), 4 * eps));
  // Constant rate: the angle to q0 grows linearly.
  const Q q2 = q0 * so3::exp(V(0.4, 0.1, -1.0));
  for (double t : {0.1, 0.25, 0.6}) {
    EXPECT_NEAR(so3::minus(quatframe::slerp(q0, q2, t), q0, so3::Perturbation::right).norm(),
                t * V(0.4, 0.1, -1.0).norm(), 4 * eps);
  }
}

// ---- mean ----

TEST(Mean, ChordalMatchesScipy) {
  for (const auto& c : reference()["mean"]) {
    const Q mean = quatframe::chordal_mean(quats(c["quats"]), numbers(c["weights"]));
    EXPECT_TRUE(same_rotation(mean, quat(c["mean"]), 1e-14)) << c["kind"];
  }
}

TEST(Mean, SignInvariantAndHandSolved) {
  // Two turns about z by ±θ, q± = (c, 0, 0, ±s) with c = cos θ/2, s = sin θ/2. Unweighted the mean
  // is the identity, whatever their signs. Weighted w₊, w₋, the (w, z) block of Σ w q qᵀ is
  // [[(w₊+w₋)c², (w₊−w₋)cs], [(w₊−w₋)cs, (w₊+w₋)s²]], whose top eigenvector is at the angle
  // ψ = ½·atan2(2(w₊−w₋)cs, (w₊+w₋)(c² − s²)).
  const double theta = 0.8, c = std::cos(theta / 2), s = std::sin(theta / 2);
  const Q plus(c, 0, 0, s), minus(c, 0, 0, -s);
  EXPECT_TRUE(same_rotation(quatframe::chordal_mean<double>({plus, minus}), Q(1, 0, 0, 0), 4 * eps));
  EXPECT_TRUE(same_rotation(quatframe::chordal_mean<double>({plus, Q(-minus)}), Q(1, 0, 0, 0), 4 * eps));
  const double psi = 0.5 * std::atan2(2 * (3 - 1) * c * s, (3 + 1) * (c * c - s * s));
  EXPECT_TRUE(same_rotation(quatframe::chordal_mean<double>({plus, minus}, {3, 1}),
                            Q(std::cos(psi), 0, 0, std::sin(psi)), 4 * eps));
  // Geodesic mean of ±θ weighted 3:1 about one axis: the weighted mean angle, θ·(3 − 1)/4.
  const auto g = quatframe::geodesic_mean<double>({plus, minus}, {3, 1});
  EXPECT_TRUE(g.converged);
  // (q₊ = (c, 0, 0, s) is the frame turned by −θ about z: Exp(−θ·z).)
  EXPECT_TRUE(same_rotation(g.mean, so3::exp(V(0, 0, -theta * 2 / 4)), 4 * eps));
}

TEST(Mean, GeodesicIsTheKarcherMean) {
  std::mt19937_64 gen(7);
  std::normal_distribution<double> noise(0, 0.3);
  const Q centre = so3::exp(V(0.5, -1.0, 2.0));
  std::vector<Q> qs;
  std::vector<double> w;
  for (int i = 0; i < 25; ++i) {
    const Q q = centre * so3::exp(V(noise(gen), noise(gen), noise(gen)));
    qs.push_back(i % 2 ? q : Q(-q));
    w.push_back(0.5 + i % 3);
  }
  const auto g = quatframe::geodesic_mean(qs, w);
  ASSERT_TRUE(g.converged);
  // The first-order condition: Σ wᵢ Log(μ⁻¹ qᵢ) = 0.
  V sum = V::Zero();
  for (std::size_t i = 0; i < qs.size(); ++i) sum += w[i] * so3::minus(qs[i], g.mean, so3::Perturbation::right);
  EXPECT_LE(sum.norm(), 1e-13);
  // Near the chordal mean for clustered data, but not equal.
  const Q chordal = quatframe::chordal_mean(qs, w);
  const double apart = so3::minus(chordal, g.mean, so3::Perturbation::right).norm();
  EXPECT_LT(apart, 1e-2);
  EXPECT_GT(apart, 1e-8);
}

TEST(Mean, StreamingAccumulatorEqualsTheBatch) {
  quatframe::ChordalMean<double> acc;
  for (const auto& c : reference()["mean"]) {
    if (c["kind"] != "random weighted 30") continue;
    const auto qs = quats(c["quats"]);
    const auto w = numbers(c["weights"]);
    for (std::size_t i = 0; i < qs.size(); ++i) acc.add(qs[i], w[i]);
    EXPECT_EQ(acc.count(), qs.size());
    EXPECT_TRUE(same_rotation(acc.mean(), quatframe::chordal_mean(qs, w), 0));
  }
  EXPECT_EQ(acc.count(), 30u);
}

TEST(Mean, AddAllIsTheSameAsAddingOneByOne) {
  for (const auto& c : reference()["mean"]) {
    if (c["kind"] != "random weighted 30") continue;
    const auto qs = quats(c["quats"]);
    const auto w = numbers(c["weights"]);
    std::vector<double> rows;
    for (const Q& q : qs) {
      for (int k = 0; k < 4; ++k) rows.push_back(q.wxyz()(k));
    }
    quatframe::ChordalMean<double> all;
    all.add_all(rows.data(), w.data(), 10);  // in two parts, as a caller with chunks does
    all.add_all(rows.data() + 40, w.data() + 10, qs.size() - 10);
    EXPECT_EQ(all.count(), qs.size());
    EXPECT_NEAR(all.total_weight(), std::accumulate(w.begin(), w.end(), 0.0), 1e-13);
    EXPECT_TRUE(same_rotation(all.mean(), quat(c["mean"]), 1e-14));  // scipy's mean of these
    // A bad row anywhere: the error names it, and nothing of the call is added.
    rows[4 * 7 + 2] = std::nan("");
    quatframe::ChordalMean<double> partial;
    try {
      partial.add_all(rows.data(), w.data(), qs.size());
      ADD_FAILURE() << "a NaN row was accepted";
    } catch (const quatframe::Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::non_finite);
      EXPECT_NE(std::string(e.what()).find("rotation 7"), std::string::npos) << e.what();
    }
    EXPECT_EQ(partial.count(), 0u);
    std::vector<double> negative = w;
    negative[3] = -1;
    EXPECT_EQ(code_of([&] { partial.add_all(rows.data(), negative.data(), 5); }), ErrorCode::bad_weight);
    EXPECT_EQ(code_of([&] { (void)partial.mean(); }), ErrorCode::too_few);
  }
}

TEST(So3Minus, OfARotationAndItselfIsExactlyZero) {
  // y ⊗ x* written as (yw xw + yv·xv, xw yv − yw xv ∓ yv × xv): the vector part cancels term by
  // term for y = x, where the component-wise product left about 1e-17 (scipy's spline tests ask
  // for exactly 0 angular rate through constant keys).
  std::mt19937_64 gen(41);
  for (int i = 0; i < 1000; ++i) {
    const Q x = quatframe::random_rotation<double>(gen);
    for (const auto form : {so3::Perturbation::left, so3::Perturbation::right}) {
      EXPECT_EQ(so3::minus(x, x, form), V::Zero());
    }
  }
}

TEST(Align, OnePairHasTheExactResidual) {
  const V a(1, -1, 1), b(1, 1, -1);  // antiparallel in two coordinates, equal lengths
  const auto fit = quatframe::align_directions<double>({a}, {b}, {4.0});
  EXPECT_FALSE(fit.unique);
  EXPECT_EQ(fit.rssd, 0.0);
  EXPECT_TRUE(near_mat(quatframe::matrix_from_quaternion(fit.rotation) * a, b, 4 * eps));
  const auto longer = quatframe::align_directions<double>({a}, {3.0 * b});
  EXPECT_NEAR(longer.rssd, 2 * std::sqrt(3.0), 4 * eps * 3);  // |‖3b‖ − ‖a‖|
}

TEST(Mean, BadInputIsRejected) {
  quatframe::ChordalMean<double> acc;
  EXPECT_EQ(code_of([&] { (void)acc.mean(); }), ErrorCode::too_few);
  EXPECT_EQ(code_of([&] { acc.add(Q(1, 0, 0, 0), -1); }), ErrorCode::bad_weight);
  EXPECT_EQ(code_of([&] { acc.add(Q(1, 0, 0, 0), std::nan("")); }), ErrorCode::bad_weight);
  EXPECT_EQ(code_of([&] { acc.add(Q(2, 0, 0, 0)); }), ErrorCode::not_unit);
  EXPECT_EQ(code_of([&] { acc.add(Q(0, 0, 0, 0)); }), ErrorCode::zero_norm);
  EXPECT_EQ(acc.count(), 0u);  // nothing was added by the failed calls
  acc.add(Q(1, 0, 0, 0), 0);
  EXPECT_EQ(code_of([&] { (void)acc.mean(); }), ErrorCode::too_few);  // zero total weight
  // Two rotations a half turn apart, equal weights: every point between is as near.
  EXPECT_EQ(code_of([] {
              (void)quatframe::chordal_mean<double>({Q(1, 0, 0, 0), Q(0, 1, 0, 0)});
            }),
            ErrorCode::singular);
  EXPECT_EQ(code_of([] { (void)quatframe::chordal_mean<double>({Q(1, 0, 0, 0)}, {1, 2}); }), ErrorCode::too_few);
}

// ---- alignment ----

TEST(Align, MatchesScipy) {
  for (const auto& c : reference()["align"]) {
    std::vector<V> a, b;
    for (const auto& x : c["a"]) a.push_back(vec3(x));
    for (const auto& x : c["b"]) b.push_back(vec3(x));
    const std::vector<double> w = numbers(c["weights"]);
    const auto r = quatframe::align_directions(a, b, w);
    ASSERT_TRUE(r.unique) << c["kind"];
    EXPECT_TRUE(same_rotation(r.rotation, quat(c["quat"]), 1e-13)) << c["kind"];
    // scipy's rssd comes from √(Σw(‖a‖² + ‖b‖²) − 2Σs), which cancels to ~1e-8 for exact data.
    const double scipy_rssd = c["rssd"].get<double>();
    if (c["kind"] == "exact, unnormalised") {
      EXPECT_LE(r.rssd, 1e-14);
      EXPECT_LE(scipy_rssd, 1e-6);
    } else {
      EXPECT_NEAR(r.rssd, scipy_rssd, 1e-12 * (1 + scipy_rssd)) << c["kind"];
    }
    ASSERT_TRUE(r.covariance.has_value());
    double mean_w = 1;
    if (!w.empty()) {
      mean_w = 0;
      for (double x : w) mean_w += x;
      mean_w /= static_cast<double>(w.size());
    }
    EXPECT_TRUE(near_mat(M(mean_w * *r.covariance), mat3(c["sensitivity"]), 1e-10 * mat3(c["sensitivity"]).norm()))
        << c["kind"];
  }
}

TEST(Align, ExactDataGivesTheRotationAndZeroResidual) {
  const Q truth = so3::exp(V(-0.4, 2.2, 0.7));
  const M m = quatframe::matrix_from_quaternion(truth);
  std::vector<V> a = {V(1, 0, 0), V(0, 1, 0), V(0.3, -0.4, 0.8)}, b;
  for (const V& x : a) b.push_back(m * x);
  const auto r = quatframe::align_directions(a, b);
  EXPECT_TRUE(same_rotation(r.rotation, truth, 4 * eps));
  EXPECT_LE(r.rssd, 4 * eps);
  // Two pairs suffice.
  a.pop_back(), b.pop_back();
  EXPECT_TRUE(same_rotation(quatframe::align_directions(a, b).rotation, truth, 4 * eps));
}

TEST(Align, OnePairAndParallelPairsGiveTheMinimalRotation) {
  const V a(1, 2, 3), b(-2, 0.5, 1);
  const auto r = quatframe::align_directions<double>({a}, {b});
  EXPECT_FALSE(r.unique);
  EXPECT_FALSE(r.covariance.has_value());
  EXPECT_TRUE(same_rotation(r.rotation, quatframe::minimal_rotation(a, b), 4 * eps));
  // The minimal rotation turns about a × b.
  const V axis = so3::log(r.rotation);
  EXPECT_LE(axis.normalized().cross(a.cross(b).normalized()).norm(), 4 * eps);
  // Parallel copies (weighted, scaled, one reversed in both frames) change nothing.
  const auto r2 = quatframe::align_directions<double>(
      {a, 2 * a, -a}, {b.normalized() * a.norm(), 2 * b.normalized() * a.norm(), -b.normalized() * a.norm()},
      {1, 0.5, 3});
  EXPECT_FALSE(r2.unique);
  EXPECT_TRUE(same_rotation(r2.rotation, r.rotation, 8 * eps));
  EXPECT_LE(r2.rssd, 1e-14);
}

TEST(Align, AntiparallelDirectionsGiveAHalfTurnNotTheIdentity) {
  // scipy issue #20660: a = −b returned the identity.
  for (const V& a : {V(1, 0, 0), V(0, 0, -2), V(0.3, -0.2, 0.9)}) {
    const auto r = quatframe::align_directions<double>({a}, {V(-a)});
    const M m = quatframe::matrix_from_quaternion(r.rotation);
    EXPECT_TRUE(near_mat(m * a, V(-a), 4 * eps * a.norm())) << a.transpose();
    EXPECT_NEAR(so3::log(r.rotation).norm(), pi, 4 * eps);
    EXPECT_LE(r.rssd, 8 * eps * a.norm());
  }
  // With a second, perpendicular pair the half turn is fully determined (scipy #20555's data,
  // with finite weights): b = (0, −1, 0) for a = (0, 1, 0) and (−1, 0, 0) for itself → π about x.
  const auto r = quatframe::align_directions<double>({V(0, 1, 0), V(-1, 0, 0)}, {V(0, -1, 0), V(-1, 0, 0)}, {1e6, 1});
  EXPECT_TRUE(r.unique);
  EXPECT_TRUE(same_rotation(r.rotation, Q(0, 1, 0, 0), 4 * eps));
}

TEST(Align, CovarianceMatchesTheScatterOfNoisyEstimates) {
  // Monte Carlo: the spread of the estimate's error over noisy repetitions ≈ the covariance.
  std::mt19937_64 gen(11);
  const double sigma = 1e-3;
  std::normal_distribution<double> noise(0, sigma);
  const Q truth = so3::exp(V(0.2, 0.3, -0.1));
  const M m = quatframe::matrix_from_quaternion(truth);
  const std::vector<V> a = {V(1, 0, 0), V(0, 1, 0), V(0, 0.6, 0.8), V(0.6, 0, 0.8)};
  const std::vector<double> w(a.size(), 1 / (sigma * sigma));
  M scatter = M::Zero();
  M predicted = M::Zero();
  const int runs = 4000;
  for (int k = 0; k < runs; ++k) {
    std::vector<V> b;
    b.reserve(a.size());
    for (const V& x : a) b.push_back(m * x + V(noise(gen), noise(gen), noise(gen)));
    const auto r = quatframe::align_directions(a, b, w);
    const V e = so3::minus(truth, r.rotation, so3::Perturbation::left);  // in B coordinates
    scatter += e * e.transpose();
    predicted += *r.covariance;
  }
  scatter /= runs;
  predicted /= runs;
  EXPECT_TRUE(near_mat(scatter, predicted, 0.1 * predicted.norm())) << scatter << "\n" << predicted;
}

TEST(Align, BadInputIsRejected) {
  EXPECT_EQ(code_of([] { (void)quatframe::align_directions<double>({}, {}); }), ErrorCode::too_few);
  EXPECT_EQ(code_of([] { (void)quatframe::align_directions<double>({V(1, 0, 0)}, {}); }), ErrorCode::too_few);
  EXPECT_EQ(code_of([] { (void)quatframe::align_directions<double>({V(1, 0, 0)}, {V(1, 0, 0)}, {-1}); }),
            ErrorCode::bad_weight);
  EXPECT_EQ(code_of([] { (void)quatframe::align_directions<double>({V(1, 0, 0)}, {V(1, 0, 0)}, {0}); }),
            ErrorCode::too_few);
  EXPECT_EQ(code_of([] { (void)quatframe::align_directions<double>({V(0, 0, 0)}, {V(1, 0, 0)}); }),
            ErrorCode::zero_norm);
  EXPECT_EQ(code_of([] { (void)quatframe::align_directions<double>({V(std::nan(""), 0, 0)}, {V(1, 0, 0)}); }),
            ErrorCode::non_finite);
  EXPECT_EQ(code_of([] { (void)quatframe::minimal_rotation(V(0, 0, 0), V(1, 0, 0)); }), ErrorCode::zero_norm);
}

TEST(MinimalRotation, CarriesOneDirectionOntoTheOther) {
  std::mt19937_64 gen(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 200; ++i) {
    const V a(g(gen), g(gen), g(gen));
    V b(g(gen), g(gen), g(gen));
    if (i % 10 == 0) b = -a + 1e-9 * b;  // nearly antiparallel
    if (i % 10 == 1) b = a + 1e-12 * b;  // nearly parallel
    const Q q = quatframe::minimal_rotation(a, b);
    EXPECT_NEAR(q.norm(), 1, 2 * eps);
    EXPECT_TRUE(near_mat(quatframe::matrix_from_quaternion(q) * a.normalized(), b.normalized(), 8 * eps)) << i;
    // No turn about a: the axis is perpendicular to both.
    const V phi = so3::log(q);
    if (phi.norm() > 1e-6) {
      EXPECT_LE(std::abs(phi.normalized().dot(a.normalized())), 1e-6) << i;
    }
  }
  // The matrix turns x onto y: coordinates turned +90° about z, the frame −90°.
  EXPECT_TRUE(same_rotation(quatframe::minimal_rotation(V(1, 0, 0), V(0, 1, 0)), so3::exp(V(0, 0, -pi / 2)), 2 * eps));
  EXPECT_TRUE(same_rotation(quatframe::minimal_rotation(V(0, 0, 5), V(0, 0, 1)), Q(1, 0, 0, 0), 0));
}

// ---- spline ----

TEST(Spline, MatchesScipyRotationSpline) {
  for (const auto& c : reference()["spline"]) {
    const quatframe::QuaternionSpline<double> spline(numbers(c["times"]), quats(c["keys"]));
    for (std::size_t i = 0; i < c["t"].size(); ++i) {
      const double t = c["t"][i].get<double>();
      // scipy iterates its angular rates only to 1e-9 (RotationSpline.TOL).
      EXPECT_TRUE(same_rotation(spline.rotation(t), quat(c["rotation"][i]), 1e-9)) << c["kind"] << " t=" << t;
      const V rate = vec3(c["rate"][i]), acc = vec3(c["acceleration"][i]);
      EXPECT_TRUE(near_mat(spline.angular_velocity(t), rate, 1e-8 * (1 + rate.norm()))) << c["kind"] << " t=" << t;
      EXPECT_TRUE(near_mat(spline.angular_acceleration(t), acc, 1e-7 * (1 + acc.norm()))) << c["kind"] << " t=" << t;
    }
  }
}

TEST(Spline, PassesThroughTheKeysWithContinuousVelocityAndAcceleration) {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> times = {0};
  std::vector<Q> keys = {so3::exp(V(0.1, 0.2, 0.3))};
  for (int i = 1; i < 12; ++i) {
    times.push_back(times.back() + 0.3 + 0.5 * (u(gen) + 1));
    keys.push_back(keys.back() * so3::exp(V(u(gen), u(gen), u(gen))));
  }
  const quatframe::QuaternionSpline<double> spline(times, keys);
  EXPECT_GT(spline.iterations(), 1);
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_TRUE(same_rotation(spline.rotation(times[i]), keys[i], 1e-14)) << i;
  double h = 1e-9;  // across each key: a jump would be O(1), smooth change is O(h)
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    const double t = times[i];
    EXPECT_TRUE(near_mat(spline.angular_velocity(t - h), spline.angular_velocity(t + h), 1e-5)) << i;
    EXPECT_TRUE(near_mat(spline.angular_acceleration(t - h), spline.angular_acceleration(t + h), 1e-5)) << i;
  }
  h = 1e-7;
  // ω is the derivative of the rotation: q(t + h) ≈ Exp(−ω h) ⊗ q(t) (B's velocity in B: left form).
  for (double t : {0.5, 2.0, 4.4}) {
    const V numeric = so3::minus(spline.rotation(t + h), spline.rotation(t - h), so3::Perturbation::left) / (2 * h);
    EXPECT_TRUE(near_mat(spline.angular_velocity(t), numeric, 1e-7)) << t;
    const V dw = (spline.angular_velocity(t + h) - spline.angular_velocity(t - h)) / (2 * h);
    EXPECT_TRUE(near_mat(spline.angular_acceleration(t), dw, 1e-6)) << t;
  }
}

TEST(Spline, UniformRotationIsReproduced) {
  // Keys of a constant-rate turn: the spline is that turn, ω constant, α zero.
  const V rate(0.3, -0.2, 0.5);
  std::vector<double> times;
  std::vector<Q> keys;
  for (int i = 0; i < 6; ++i) {
    times.push_back(0.7 * i);
    keys.push_back(so3::exp(V(rate * times.back())));  // B turns at `rate` (in B): q = Exp(ω t)
  }
  const quatframe::QuaternionSpline<double> spline(times, keys);
  for (double t : {0.0, 0.33, 1.4, 2.9, 3.5}) {
    EXPECT_TRUE(same_rotation(spline.rotation(t), so3::exp(V(rate * t)), 1e-15)) << t;
    EXPECT_TRUE(near_mat(spline.angular_velocity(t), rate, 1e-14)) << t;
    EXPECT_TRUE(near_mat(spline.angular_acceleration(t), V::Zero(), 1e-13)) << t;
  }
}

TEST(Spline, IsScaleFreeInTime) {
  // The same keys at times scaled by 1e-300 and 1e300: the same rotations at the same fractions,
  // angular velocities scaled by the inverse (found by fuzzing: the cubic's coefficients once
  // divided by h² and overflowed).
  const std::vector<double> times = {0, 0.4, 1.0, 1.9};
  const std::vector<Q> keys = {so3::exp(V(0.1, 0, 0)), so3::exp(V(0.3, 0.4, 0)), so3::exp(V(0.2, 0.9, -0.3)),
                               so3::exp(V(-0.2, 1.1, 0.1))};
  const quatframe::QuaternionSpline<double> unit(times, keys);
  for (double scale : {1e-300, 1e300}) {
    std::vector<double> scaled;
    scaled.reserve(times.size());
    for (double t : times) scaled.push_back(t * scale);
    const quatframe::QuaternionSpline<double> spline(scaled, keys);
    for (double t : {0.0, 0.2, 0.7, 1.9}) {
      EXPECT_TRUE(same_rotation(spline.rotation(t * scale), unit.rotation(t), 1e-14)) << scale << " " << t;
      EXPECT_TRUE(near_mat(V(spline.angular_velocity(t * scale) * scale), unit.angular_velocity(t), 1e-13));
    }
  }
}

TEST(Spline, BadInputIsRejected) {
  using S = quatframe::QuaternionSpline<double>;
  const Q id(1, 0, 0, 0);
  EXPECT_EQ(code_of([&] { S({0}, {id}); }), ErrorCode::too_few);
  EXPECT_EQ(code_of([&] { S({0, 1}, {id}); }), ErrorCode::too_few);
  EXPECT_EQ(code_of([&] { S({0, 0}, {id, id}); }), ErrorCode::not_increasing);
  EXPECT_EQ(code_of([&] { S({1, 0}, {id, id}); }), ErrorCode::not_increasing);
  EXPECT_EQ(code_of([&] { S({0, std::nan("")}, {id, id}); }), ErrorCode::non_finite);
  EXPECT_EQ(code_of([&] { S({0, 1}, {id, Q(2, 0, 0, 0)}); }), ErrorCode::not_unit);
  // Gaps too uneven for double: 1e-320 beside 1.
  EXPECT_EQ(code_of([&] { S({0, 1e-320, 1}, {id, id, so3::exp(V(0, 0, 1))}); }), ErrorCode::singular);
  const S spline({0, 1}, {id, so3::exp(V(0, 0, 1))});
  EXPECT_EQ(code_of([&] { (void)spline.rotation(1.5); }), ErrorCode::out_of_range);
  EXPECT_EQ(code_of([&] { (void)spline.angular_velocity(-0.1); }), ErrorCode::out_of_range);
}

}  // namespace
