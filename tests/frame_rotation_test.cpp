// The frame layer: FrameRotation<To, From, T> and relative_rotation, for float and double.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <type_traits>

#include "test_helpers.hpp"

namespace {

using quatframe::EulerFrame;
using quatframe::EulerSequence;
using quatframe::FrameRotation;

struct World {};
struct Body {};
struct Camera {};

template <typename T>
class FrameRotationTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(FrameRotationTest, Scalars);

template <typename T>
double tol() {
  return 16 * static_cast<double>(std::numeric_limits<T>::epsilon());
}

TYPED_TEST(FrameRotationTest, TypesChainAndInvert) {
  using T = TypeParam;
  using V = quatframe::Vector3<T>;
  const auto Body_from_World = FrameRotation<Body, World, T>::from_axis_angle(V(0, 0, 1), T(0.3));
  const auto Camera_from_Body = FrameRotation<Camera, Body, T>::from_axis_angle(V(1, 0, 0), T(-1.2));
  const auto Camera_from_World = Camera_from_Body * Body_from_World;
  static_assert(std::is_same_v<std::decay_t<decltype(Camera_from_World)>, FrameRotation<Camera, World, T>>);
  static_assert(std::is_same_v<decltype(Camera_from_World.inverse()), FrameRotation<World, Camera, T>>);
  // A vector carried World → Body → Camera equals the composition applied once.
  const V v_in_World(T(0.2), T(-1.5), T(3));
  EXPECT_TRUE(qf_test::near_mat(Camera_from_World * v_in_World, Camera_from_Body * (Body_from_World * v_in_World),
                                tol<T>() * 4));
  EXPECT_TRUE(
      qf_test::near_mat(Camera_from_World.inverse() * (Camera_from_World * v_in_World), v_in_World, tol<T>() * 4));
  EXPECT_TRUE(
      qf_test::near_mat(Camera_from_World.matrix(), Camera_from_Body.matrix() * Body_from_World.matrix(), tol<T>()));
}

TYPED_TEST(FrameRotationTest, NamedConstructorsAgree) {
  using T = TypeParam;
  using V = quatframe::Vector3<T>;
  using Q = quatframe::Quaternion<T>;
  // Body = World turned 90° about World's z: the seed's ① (cos 45°, 0, 0, −sin 45°).
  const T h = std::sqrt(T(2)) / 2;
  const T right = T(EIGEN_PI) / 2;
  const auto r_aa = FrameRotation<Body, World, T>::from_axis_angle(V(0, 0, 1), right);
  const auto r_q = FrameRotation<Body, World, T>::from_quaternion(Q(h, 0, 0, -h));
  quatframe::Matrix3<T> m;
  m << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  const auto r_m = FrameRotation<Body, World, T>::from_matrix(m);
  const auto r_rv = FrameRotation<Body, World, T>::from_rotation_vector(V(0, 0, right));
  const auto r_e =
      FrameRotation<Body, World, T>::from_euler(V(right, 0, 0), EulerSequence::zyx(), EulerFrame::intrinsic);
  for (const auto& r : {r_q, r_m, r_rv, r_e}) {
    EXPECT_TRUE(quatframe::is_approx(r, r_aa, T(tol<T>())));
  }
  EXPECT_NEAR(r_aa.to_axis_angle().angle, right, tol<T>());
  EXPECT_TRUE(qf_test::near_mat(r_aa.to_rotation_vector(), V(0, 0, right), tol<T>() * 2));
  const auto e = r_aa.to_euler(EulerSequence::zyx(), EulerFrame::intrinsic);
  EXPECT_TRUE(qf_test::near_mat(e.angles, V(right, 0, 0), tol<T>() * 2));
  EXPECT_FALSE(e.gimbal_lock);
}

TYPED_TEST(FrameRotationTest, ConstructorsValidate) {
  using T = TypeParam;
  using Q = quatframe::Quaternion<T>;
  using R = FrameRotation<Body, World, T>;
  EXPECT_THROW((void)R::from_quaternion(Q(0, 0, 0, 0)), quatframe::Error);
  EXPECT_THROW((void)R::from_quaternion(Q(2, 0, 0, 0)), quatframe::Error);
  EXPECT_THROW((void)R::from_quaternion(Q(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0)), quatframe::Error);
  // Inside the tolerance: accepted and normalised exactly.
  const R r = R::from_quaternion(Q(T(1) + quatframe::default_tolerance<T>() / 2, 0, 0, 0));
  EXPECT_EQ(r.quaternion(), Q(1, 0, 0, 0));
  EXPECT_THROW((void)R::from_axis_angle(quatframe::Vector3<T>(0, 0, 0), T(1)), quatframe::Error);
  EXPECT_THROW((void)R::from_matrix(quatframe::Matrix3<T>::Zero()), quatframe::Error);
}

TYPED_TEST(FrameRotationTest, CastKeepsFrames) {
  using T = TypeParam;
  const auto r = FrameRotation<Body, World, T>::from_axis_angle(quatframe::Vector3<T>(0, 1, 0), T(0.5));
  const FrameRotation<Body, World, long double> wide = r.template cast<long double>();
  EXPECT_NEAR(static_cast<double>(wide.quaternion().y()), static_cast<double>(r.quaternion().y()), 0.0);
}

TEST(RelativeRotation, AxisInGlobalAndInFirst) {
  using V = quatframe::Vector3<double>;
  // A = World turned 90° about x; B = A turned 0.7 rad about A's own y.
  const auto A_from_World = FrameRotation<Body, World>::from_axis_angle(V(1, 0, 0), std::acos(-1.0) / 2);
  const auto B_from_A = FrameRotation<Camera, Body>::from_axis_angle(V(0, 1, 0), 0.7);
  const auto World_from_A = A_from_World.inverse();
  const auto World_from_B = (B_from_A * A_from_World).inverse();
  const auto rel = quatframe::relative_rotation(World_from_A, World_from_B);
  EXPECT_NEAR(rel.angle, 0.7, 1e-15);
  EXPECT_TRUE(qf_test::near_mat(rel.axis_in_first, V(0, 1, 0), 1e-15));
  // A's y written in World: World_from_A · (0, 1, 0) = (0, 0, 1).
  EXPECT_TRUE(qf_test::near_mat(rel.axis_in_global, V(0, 0, 1), 1e-15));
  const auto same = quatframe::relative_rotation(World_from_A, World_from_A);
  EXPECT_EQ(same.angle, 0.0);
  EXPECT_EQ(same.axis_in_global, V(1, 0, 0));
}

}  // namespace

namespace {

// The class invariant "unit within a few ε" kept through any number of compositions (Sophus's
// testUnity, scipy's test_multiplication_stability): composition renormalises.
template <typename T>
class CompositionStaysUnit : public ::testing::Test {};
TYPED_TEST_SUITE(CompositionStaysUnit, Scalars);

TYPED_TEST(CompositionStaysUnit, AMillionSelfCompositions) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  const auto step = FrameRotation<World, World, T>::from_axis_angle(quatframe::Vector3<T>(T(1), T(2), T(3)).normalized(),
                                                                    T(0.1));
  auto x = FrameRotation<World, World, T>::identity();
  T worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    x = x * step;
    worst = std::max(worst, std::abs(x.quaternion().norm() - T(1)));
  }
  EXPECT_LE(worst, 4 * eps);
  // The drifting product is still accepted at the default tolerance (it was refused: 9e-6 off in
  // float after 1000 products).
  EXPECT_NO_THROW((void)(FrameRotation<World, World, T>::from_quaternion(x.quaternion())));
}

TYPED_TEST(CompositionStaysUnit, SquaringFortyTimesKeepsLengths) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  auto x = FrameRotation<World, World, T>::from_euler(quatframe::Vector3<T>(T(0.3), T(-0.2), T(0.9)),
                                                      EulerSequence::zyx(), EulerFrame::intrinsic);
  for (int i = 0; i < 40; ++i) x = x * x;
  EXPECT_LE(std::abs(x.quaternion().norm() - T(1)), 4 * eps);
  const quatframe::Vector3<T> v(T(3), T(-4), T(12));  // length 13
  EXPECT_LE(std::abs((x * v).norm() - T(13)), 13 * 8 * eps);
}

TYPED_TEST(CompositionStaysUnit, SophusUnityOfRandomProducts) {
  // Sophus test_so3 testUnity: products of random rotations stay rotations (9000 in float).
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  std::mt19937_64 rng(2026);
  auto x = FrameRotation<World, World, T>::identity();
  for (int i = 0; i < 9000; ++i) {
    x = FrameRotation<World, World, T>::random(rng) * x;
    ASSERT_LE(std::abs(x.quaternion().squared_norm() - T(1)), 8 * eps) << i;
  }
}

TYPED_TEST(CompositionStaysUnit, TransformsStayRigid) {
  using T = TypeParam;
  const T eps = std::numeric_limits<T>::epsilon();
  quatframe::RigidTransform<T> step{
      quatframe::quaternion_from_axis_angle(quatframe::Vector3<T>(T(0), T(0.6), T(0.8)), T(0.1)),
      quatframe::Vector3<T>(T(0.1), T(0), T(0))};
  quatframe::RigidTransform<T> x = quatframe::RigidTransform<T>::identity();
  T worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    x = x * step;
    worst = std::max(worst, std::abs(x.rotation.norm() - T(1)));
  }
  EXPECT_LE(worst, 4 * eps);
}

}  // namespace

namespace {

struct TryA {};
struct TryB {};
using TryR = quatframe::FrameRotation<TryB, TryA>;

/// The ErrorCode the throwing call throws, or nothing.
template <typename F>
std::optional<quatframe::ErrorCode> thrown(F&& f) {
  try {
    (void)f();
  } catch (const quatframe::Error& e) {
    return e.code();
  }
  return std::nullopt;
}

template <typename V>
std::optional<quatframe::ErrorCode> reported(const quatframe::Result<V>& r) {
  if (r) return std::nullopt;
  return r.error();
}

}  // namespace

TEST(TryForms, ReportWhatTheThrowingFormsThrow) {
  using Q = quatframe::Quaternion<double>;
  using V = quatframe::Vector3<double>;
  using M = quatframe::Matrix3<double>;
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  for (const Q& q : {Q(0.5, -0.5, -0.5, 0.5), Q(nan, 0, 0, 0), Q(0, 0, 0, 0), Q(1.1, 0, 0, 0), Q(1 + 1e-9, 0, 0, 0)}) {
    EXPECT_EQ(reported(TryR::try_from_quaternion(q)), thrown([&] { return TryR::from_quaternion(q); }));
  }
  M reflection = M::Identity();
  reflection(2, 2) = -1;
  M with_inf = M::Identity();
  with_inf(0, 1) = inf;
  for (const M& m : {M(M::Identity()), reflection, M(2 * M::Identity()), with_inf}) {
    EXPECT_EQ(reported(TryR::try_from_matrix(m)), thrown([&] { return TryR::from_matrix(m); }));
  }
  for (const V& axis : {V(0, 0, 1), V(0, 0, 0), V(0, 2, 0), V(nan, 0, 0)}) {
    for (double angle : {1.0, inf}) {
      EXPECT_EQ(reported(TryR::try_from_axis_angle(axis, angle)), thrown([&] { return TryR::from_axis_angle(axis, angle); }));
    }
  }
  const double big = std::numeric_limits<double>::max();
  for (const V& v : {V(0.1, 0.2, 0.3), V(big, big, 0), V(nan, 0, 0), V(0, inf, 0)}) {
    EXPECT_EQ(reported(TryR::try_from_rotation_vector(v)), thrown([&] { return TryR::from_rotation_vector(v); }));
    EXPECT_EQ(reported(TryR::try_from_mrp(v)), thrown([&] { return TryR::from_mrp(v); }));
    EXPECT_EQ(reported(TryR::try_from_gibbs(v)), thrown([&] { return TryR::from_gibbs(v); }));
    const auto seq = quatframe::EulerSequence::zyx();
    EXPECT_EQ(reported(TryR::try_from_euler(v, seq, quatframe::EulerFrame::intrinsic)),
              thrown([&] { return TryR::from_euler(v, seq, quatframe::EulerFrame::intrinsic); }));
  }
  for (const Q& q : {Q(0, 1, 0, 0), Q(0.5, -0.5, -0.5, 0.5)}) {
    const auto r = TryR::from_quaternion(q);
    EXPECT_EQ(reported(r.try_to_gibbs()), thrown([&] { return r.to_gibbs(); }));
  }
  for (const char* name : {"zyx", "ZXZ", "zzx", "", "xyzw"}) {
    EXPECT_EQ(reported(quatframe::EulerSequence::try_parse(name)), thrown([&] { return quatframe::EulerSequence::parse(name); }));
  }
  // A Result's value() throws the ErrorCode it carries.
  const auto bad = TryR::try_from_quaternion(Q(0, 0, 0, 0));
  EXPECT_EQ(thrown([&] { return bad.value(); }), quatframe::ErrorCode::zero_norm);
}
