// Rigid transforms, points and directions. References: hand-computed positions.
#include <cmath>
#include <limits>
#include <random>

#include "test_helpers.hpp"

namespace {

using quatframe::Direction;
using quatframe::FrameRotation;
using quatframe::FrameTransform;
using quatframe::Point;
using V = quatframe::Vector3<double>;
using H = Eigen::Matrix4d;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = std::acos(-1.0);

struct A {};
struct B {};
struct C {};

// B is A turned 90° about A's z, with B's origin at (1, 0, 0) in A. Its pose in A is A ← B.
const auto B_from_A_rotation = FrameRotation<B, A>::from_axis_angle(V(0, 0, 1), pi / 2);
const FrameTransform<A, B> A_from_B(B_from_A_rotation.inverse(), Point<A>(1, 0, 0));

TEST(Transform, PointsAreTranslatedDirectionsAreNot) {
  EXPECT_TRUE(qf_test::near_mat((A_from_B * Point<B>(0, 0, 0)).coords(), V(1, 0, 0), 4 * eps));  // B's origin
  EXPECT_TRUE(qf_test::near_mat((A_from_B * Point<B>(1, 0, 0)).coords(), V(1, 1, 0), 4 * eps));  // B's x is A's y
  EXPECT_TRUE(qf_test::near_mat((A_from_B * Direction<B>(1, 0, 0)).coords(), V(0, 1, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat((A_from_B * Direction<B>(0, 0, 2)).coords(), V(0, 0, 2), 4 * eps));
  // point − point is a direction, and rotates without the translation
  const auto d = Point<B>(3, 1, 0) - Point<B>(1, 1, 0);
  EXPECT_TRUE(qf_test::near_mat((A_from_B * d).coords(), V(0, 2, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat((Point<B>(1, 1, 1) + d).coords(), V(3, 1, 1), 0));
}

TEST(Transform, BuiltInTheWordsTurnedAndMoved) {
  // "B is A turned 90° about z and moved to (1, 0, 0)": the FrameTransform<B, A> of those words
  // is the inverse of A_from_B, built by hand above.
  const auto B_from_A = FrameTransform<B, A>::turned_and_moved(B_from_A_rotation, Point<A>(1, 0, 0));
  EXPECT_TRUE(qf_test::near_mat(B_from_A.matrix(), A_from_B.inverse().matrix(), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat((B_from_A * Point<A>(1, 0, 0)).coords(), V(0, 0, 0), 4 * eps));  // B's origin
  EXPECT_TRUE(qf_test::near_mat((B_from_A * Point<A>(1, 1, 0)).coords(), V(1, 0, 0), 4 * eps));  // on B's x
  EXPECT_TRUE(qf_test::near_mat((B_from_A * Direction<A>(0, 1, 0)).coords(), V(1, 0, 0), 4 * eps));
  // A chain in the same words: C is B turned 90° about B's x and moved to (0, 0, 5) of B.
  const auto C_from_B =
      FrameTransform<C, B>::turned_and_moved(FrameRotation<C, B>::from_axis_angle(V(1, 0, 0), pi / 2), Point<B>(0, 0, 5));
  const FrameTransform<C, A> C_from_A = C_from_B * B_from_A;
  // C's origin is B's (0, 0, 5), which is A's (1, 0, 5).
  EXPECT_TRUE(qf_test::near_mat((C_from_A * Point<A>(1, 0, 5)).coords(), V(0, 0, 0), 8 * eps));
}

TEST(Transform, DirectionAlgebra) {
  const Direction<A> a(1, 2, 2), b(0, 1, 0);
  EXPECT_EQ(a.norm(), 3.0);
  EXPECT_EQ(a.squared_norm(), 9.0);
  EXPECT_TRUE(qf_test::near_mat(a.normalized().coords(), V(1, 2, 2) / 3, eps));
  EXPECT_EQ((-a).coords(), V(-1, -2, -2));
  EXPECT_EQ((2.0 * a).coords(), V(2, 4, 4));
  EXPECT_EQ((a * 2.0).coords(), V(2, 4, 4));
  EXPECT_EQ((a / 2.0).coords(), V(0.5, 1, 1));
  EXPECT_EQ(quatframe::dot(a, b), 2.0);
  EXPECT_EQ(quatframe::cross(Direction<A>(1, 0, 0), b).coords(), V(0, 0, 1));  // right-handed
  EXPECT_EQ((Point<A>(1, 1, 1) - a).coords(), V(0, -1, -1));
  EXPECT_EQ((a + Point<A>(1, 1, 1)).coords(), V(2, 3, 3));
  EXPECT_EQ((a - b).coords(), V(1, 1, 2));
  // A rotation keeps lengths, dots and crosses of directions (carried into B).
  const Direction<B> a_B = B_from_A_rotation * a, b_B = B_from_A_rotation * b;
  EXPECT_NEAR(quatframe::dot(a_B, b_B), 2.0, 4 * eps);
  EXPECT_TRUE(qf_test::near_mat(quatframe::cross(a_B, b_B).coords(),
                                (B_from_A_rotation * quatframe::cross(a, b)).coords(), 8 * eps));
  EXPECT_EQ(a.cast<float>().coords(), quatframe::Vector3<float>(1, 2, 2));
}

TEST(Transform, InverseAndComposition) {
  const FrameTransform<B, A> B_from_A = A_from_B.inverse();
  EXPECT_TRUE(qf_test::near_mat((B_from_A * Point<A>(1, 1, 0)).coords(), V(1, 0, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat((B_from_A * Point<A>(1, 0, 0)).coords(), V(0, 0, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(B_from_A.origin().coords(), V(0, 1, 0), 4 * eps));  // A's origin seen from B
  // C: B turned 90° about B's x, origin at (0, 0, 5) in B.
  const FrameTransform<B, C> B_from_C(FrameRotation<C, B>::from_axis_angle(V(1, 0, 0), pi / 2).inverse(),
                                      Point<B>(0, 0, 5));
  const FrameTransform<A, C> A_from_C = A_from_B * B_from_C;
  // C's origin: (0, 0, 5) in B, which is (1, 0, 5) in A. C's y axis is B's z = A's z.
  EXPECT_TRUE(qf_test::near_mat((A_from_C * Point<C>(0, 0, 0)).coords(), V(1, 0, 5), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat((A_from_C * Direction<C>(0, 1, 0)).coords(), V(0, 0, 1), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat((A_from_C * Point<C>(0, 1, 0)).coords(), V(1, 0, 6), 8 * eps));
  EXPECT_TRUE(qf_test::near_mat(A_from_C.matrix(), A_from_B.matrix() * B_from_C.matrix(), 8 * eps));
  const auto round = (A_from_C.inverse() * A_from_C).rigid_transform();
  EXPECT_TRUE(qf_test::same_rotation(round.rotation, quatframe::Quaternion<double>(), 4 * eps));
  EXPECT_LE(round.translation.norm(), 8 * eps);
}

TEST(Transform, HomogeneousMatrix) {
  H want;
  want << 0, -1, 0, 1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;  // columns: B's axes in A, then B's origin
  EXPECT_TRUE(qf_test::near_mat(A_from_B.matrix(), want, 4 * eps));
  const auto back = FrameTransform<A, B>::from_matrix(want);
  EXPECT_TRUE(qf_test::near_mat((back * Point<B>(1, 0, 0)).coords(), V(1, 1, 0), 4 * eps));
  H bad_row = want;
  bad_row(3, 0) = 1e-3;
  using AB = FrameTransform<A, B>;
  EXPECT_THROW((void)AB::from_matrix(bad_row), quatframe::Error);
  H mirror = want;
  mirror(2, 2) = -1;
  try {
    (void)FrameTransform<A, B>::from_matrix(mirror);
    FAIL();
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), quatframe::ErrorCode::reflection);
  }
  H nan_t = want;
  nan_t(1, 3) = std::nan("");
  EXPECT_THROW((void)AB::from_matrix(nan_t), quatframe::Error);
}

TEST(Transform, RandomCompositionsAgreeWithMatrices) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i) {
    const FrameTransform<A, B> ab(FrameRotation<A, B>::random(rng), Point<A>(n(rng), n(rng), n(rng)));
    const FrameTransform<B, C> bc(FrameRotation<B, C>::random(rng), Point<B>(n(rng), n(rng), n(rng)));
    const Point<C> p(n(rng), n(rng), n(rng));
    EXPECT_TRUE(qf_test::near_mat(((ab * bc) * p).coords(), (ab * (bc * p)).coords(), 32 * eps));
    Eigen::Vector4d ph(p.coords().x(), p.coords().y(), p.coords().z(), 1);
    EXPECT_TRUE(qf_test::near_mat(((ab * bc) * p).coords(), (ab.matrix() * bc.matrix() * ph).head<3>(), 32 * eps));
    EXPECT_TRUE(qf_test::near_mat((ab.inverse() * (ab * Point<B>(p.coords()))).coords(), p.coords(), 32 * eps));
  }
}

TEST(Transform, PureRotationMovesPointsAndDirectionsAlike) {
  EXPECT_TRUE(qf_test::near_mat((B_from_A_rotation * Point<A>(1, 0, 0)).coords(), V(0, -1, 0), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat((B_from_A_rotation * Direction<A>(1, 0, 0)).coords(), V(0, -1, 0), 4 * eps));
}

TEST(Slerp, HandValuesAndEdges) {
  using Q = quatframe::Quaternion<double>;
  const Q q0;
  const Q q1 = quatframe::quaternion_from_axis_angle(V(0, 0, 1), pi / 2);
  const Q half = quatframe::slerp(q0, q1, 0.5);
  EXPECT_TRUE(qf_test::near_quat(half, Q(std::cos(pi / 8), 0, 0, -std::sin(pi / 8)), 4 * eps));
  EXPECT_TRUE(qf_test::near_quat(quatframe::slerp(q0, q1, 0.0), q0, 4 * eps));
  EXPECT_TRUE(qf_test::near_quat(quatframe::slerp(q0, q1, 1.0), q1, 4 * eps));
  // shorter arc: −q1 is the same rotation
  EXPECT_TRUE(qf_test::same_rotation(quatframe::slerp(q0, -q1, 0.5), half, 4 * eps));
  // nearly equal inputs: the midpoint of a 2e-12 rad turn is a 1e-12 rad turn
  const Q tiny = quatframe::quaternion_from_axis_angle(V(1, 0, 0), 2e-12);
  const Q mid = quatframe::slerp(q0, tiny, 0.5);
  EXPECT_NEAR(mid.x() / -std::sin(0.5e-12), 1.0, 4 * eps);
  // extrapolation continues the geodesic
  EXPECT_TRUE(qf_test::same_rotation(quatframe::slerp(q0, q1, 2.0),
                                     quatframe::quaternion_from_axis_angle(V(0, 0, 1), pi), 8 * eps));
  EXPECT_TRUE(qf_test::same_rotation(quatframe::nlerp(q0, q1, 0.5), half, 4 * eps));
}

}  // namespace
