// Algebra: Quaternion<T> for float and double. References are hand-computed values.
#include <cmath>
#include <limits>

#include "test_helpers.hpp"

namespace {

using quatframe::ErrorCode;

template <typename T>
class QuaternionTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(QuaternionTest, Scalars);

template <typename T>
double tol() {
  return 8 * static_cast<double>(std::numeric_limits<T>::epsilon());
}

TYPED_TEST(QuaternionTest, DefaultIsIdentityAndStorageIsScalarFirst) {
  using Q = quatframe::Quaternion<TypeParam>;
  const Q id;
  EXPECT_EQ(id, Q(1, 0, 0, 0));
  const Q q(1, 2, 3, 4);
  EXPECT_EQ(q.w(), TypeParam(1));
  EXPECT_EQ(q.vec(), quatframe::Vector3<TypeParam>(2, 3, 4));
  EXPECT_EQ(q.wxyz(), quatframe::Vector4<TypeParam>(1, 2, 3, 4));
  EXPECT_EQ(Q::from_wxyz(q.wxyz()), q);
}

TYPED_TEST(QuaternionTest, UnitsMultiplyAsHamilton) {
  using Q = quatframe::Quaternion<TypeParam>;
  const Q i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1), one(1, 0, 0, 0);
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(i * j * k, -one);
}

TYPED_TEST(QuaternionTest, ConjugateNormInverse) {
  using Q = quatframe::Quaternion<TypeParam>;
  const Q q(1, -2, 3, -4);
  EXPECT_EQ(q.conjugate(), Q(1, 2, -3, 4));
  EXPECT_EQ(q.squared_norm(), TypeParam(30));
  EXPECT_NEAR(q.norm(), std::sqrt(30.0), tol<TypeParam>() * 6);
  EXPECT_TRUE(qf_test::near_quat(q * q.inverse(), Q(1, 0, 0, 0), tol<TypeParam>()));
  EXPECT_TRUE(qf_test::near_quat(q.inverse() * q, Q(1, 0, 0, 0), tol<TypeParam>()));
  EXPECT_TRUE(qf_test::near_quat(
      q.inverse(), Q(TypeParam(1) / 30, TypeParam(2) / 30, TypeParam(-3) / 30, TypeParam(4) / 30), tol<TypeParam>()));
  // (ab)* = b* a*
  const Q p(0.5, 0.25, -1, 2);
  EXPECT_TRUE(qf_test::near_quat((q * p).conjugate(), p.conjugate() * q.conjugate(), tol<TypeParam>() * 10));
}

TYPED_TEST(QuaternionTest, Normalize) {
  using Q = quatframe::Quaternion<TypeParam>;
  Q q(0, 3, 0, 4);
  EXPECT_TRUE(qf_test::near_quat(q.normalized(), Q(0, TypeParam(0.6), 0, TypeParam(0.8)), tol<TypeParam>()));
  q.normalize();
  EXPECT_NEAR(q.norm(), 1.0, tol<TypeParam>());
}

TYPED_TEST(QuaternionTest, ZeroAndNonFiniteAreRejected) {
  using Q = quatframe::Quaternion<TypeParam>;
  const TypeParam nan = std::numeric_limits<TypeParam>::quiet_NaN();
  const TypeParam inf = std::numeric_limits<TypeParam>::infinity();
  using qf_test::code_of;
  EXPECT_EQ(code_of([] { (void)Q(0, 0, 0, 0).inverse(); }), ErrorCode::zero_norm);
  EXPECT_EQ(code_of([] { (void)Q(0, 0, 0, 0).normalized(); }), ErrorCode::zero_norm);
  EXPECT_EQ(code_of([&] { (void)Q(1, nan, 0, 0).normalized(); }), ErrorCode::non_finite);
  EXPECT_EQ(code_of([&] { (void)Q(inf, 0, 0, 0).inverse(); }), ErrorCode::non_finite);
  EXPECT_EQ(code_of([] { (void)quatframe::log(Q(0, 0, 0, 0)); }), ErrorCode::zero_norm);
}

TYPED_TEST(QuaternionTest, ExpAndLog) {
  using Q = quatframe::Quaternion<TypeParam>;
  using V = quatframe::Vector3<TypeParam>;
  const double t = 0.75;
  // exp(0, t·n) = (cos t, sin t · n) for unit n = (2, −1, 2)/3.
  const V n = V(2, -1, 2) / TypeParam(3);
  const Q e = quatframe::exp(Q(0, TypeParam(t) * n));
  EXPECT_TRUE(qf_test::near_quat(e, Q(TypeParam(std::cos(t)), TypeParam(std::sin(t)) * n), tol<TypeParam>()));
  // exp(ln 2, 0) = 2
  EXPECT_TRUE(
      qf_test::near_quat(quatframe::exp(Q(TypeParam(std::log(2.0)), 0, 0, 0)), Q(2, 0, 0, 0), tol<TypeParam>() * 2));
  const Q l = quatframe::log(e);
  EXPECT_TRUE(qf_test::near_quat(l, Q(0, TypeParam(t) * n), tol<TypeParam>() * 2));
  // Tiny vector parts keep full relative precision.
  const Q tiny = quatframe::exp(Q(0, TypeParam(1e-20), 0, 0));
  EXPECT_EQ(tiny.x(), TypeParam(1e-20));
  EXPECT_EQ(quatframe::log(tiny).x(), TypeParam(1e-20));
  EXPECT_TRUE(qf_test::near_quat(quatframe::log(Q(-1, 0, 0, 0)), Q(0, TypeParam(EIGEN_PI), 0, 0), tol<TypeParam>()));
}

TYPED_TEST(QuaternionTest, ExpAndLogOverTheWholeRange) {
  // Squares that would underflow or overflow are rescaled: the answers are the closed forms.
  using Q = quatframe::Quaternion<TypeParam>;
  using Lim = std::numeric_limits<TypeParam>;
  const TypeParam small = std::sqrt((Lim::min)()) / TypeParam(16);  // its square underflows
  const TypeParam large = std::sqrt((Lim::max)()) * TypeParam(4);   // its square overflows
  const TypeParam rel = 4 * Lim::epsilon();
  // ‖(s, 0, 0, 0)‖ = s, so log = (ln s, 0, 0, 0); log 0 alone is an error.
  const Q ls = quatframe::log(Q(small, 0, 0, 0));
  EXPECT_NEAR(ls.w(), std::log(small), rel * std::abs(std::log(small)));
  EXPECT_EQ(ls.vec(), quatframe::Vector3<TypeParam>::Zero());
  // (L, L, 0, 0) = √2·L at 45°: log = (ln(√2·L), π/4, 0, 0).
  const Q ll = quatframe::log(Q(large, large, 0, 0));
  EXPECT_NEAR(ll.w(), std::log(std::sqrt(TypeParam(2))) + std::log(large), rel * std::abs(std::log(large)));
  EXPECT_NEAR(ll.x(), TypeParam(EIGEN_PI / 4), rel);
  // A vector part whose square underflows: exp(0, s, s, 0) = (1, s, s, 0) to rounding, log back.
  const Q es = quatframe::exp(Q(0, small, small, 0));
  EXPECT_EQ(es.w(), TypeParam(1));
  EXPECT_NEAR(es.x(), small, rel * small);
  EXPECT_NEAR(quatframe::log(es).y(), small, rel * small);
}

}  // namespace
