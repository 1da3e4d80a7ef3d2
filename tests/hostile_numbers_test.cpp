// Issue 26, "nothing comes back silently wrong": finite inputs at the ends of the floating-point
// range normalise, invert and measure as well as ordinary ones; every rotation that comes back is
// a unit quaternion, however far a slerp or a power extrapolates. References are hand values
// ((3, 4)·10^k has norm 5·10^k; (v, 0, 0, v) normalises to (1/√2, 0, 0, 1/√2)) and the same
// formulas in long double.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <quatframe/quatframe.hpp>
#include <quatframe/symmetry.hpp>

#if __has_include(<ceres/jet.h>)
#include <ceres/jet.h>
#define QF_HAVE_JET 1
#endif

#include "test_helpers.hpp"

namespace {

using qf_test::code_of;
using quatframe::ErrorCode;
using quatframe::Quaternion;

template <typename T>
class HostileNumbers : public ::testing::Test {};
using Reals = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(HostileNumbers, Reals);

/// Relative difference |got − want| / |want| (|got| when want = 0).
template <typename T>
T rel(T got, T want) {
  return want == T(0) ? std::abs(got) : std::abs(got - want) / std::abs(want);
}

TYPED_TEST(HostileNumbers, NormalisesAndMeasuresAtBothEndsOfTheRange) {
  using T = TypeParam;
  using L = std::numeric_limits<T>;
  const T eps = L::epsilon();
  const T r2 = T(1) / std::sqrt(T(2));
  // (v, 0, 0, v): squares that overflow (1e200 in double), that underflow to 0 (1e-200), subnormal
  // components, the largest and the smallest finite values.
  for (const T v : {std::sqrt(L::max()) * T(16), L::max(), L::max() / T(3), std::sqrt(L::min()) / T(1024), L::min(),
                    L::denorm_min(), T(L::denorm_min() * T(1000))}) {
    const Quaternion<T> n = Quaternion<T>(v, 0, 0, v).normalized();
    EXPECT_LE(rel(n.w(), r2), 2 * eps) << v;
    EXPECT_LE(rel(n.z(), r2), 2 * eps) << v;
    EXPECT_EQ(n.x(), T(0));
    EXPECT_LE(std::abs(n.norm() - T(1)), 2 * eps) << v;
  }
  // (3, 4, 0, 0)·s: norm 5s, direction (0.6, 0.8), inverse (0.12, −0.16)/s.
  for (const T s : {std::sqrt(L::max()) * T(8), std::sqrt(L::min()) / T(8), T(1) / T(1000), T(1)}) {
    const Quaternion<T> q(3 * s, 4 * s, 0, 0);
    EXPECT_LE(rel(q.norm(), T(5 * s)), 2 * eps) << s;
    const Quaternion<T> n = q.normalized();
    EXPECT_LE(rel(n.w(), T(T(3) / T(5))), 2 * eps) << s;
    EXPECT_LE(rel(n.x(), T(T(4) / T(5))), 2 * eps) << s;
    const Quaternion<T> inv = q.inverse();
    EXPECT_LE(rel(inv.w(), T(T(3) / T(25) / s)), 4 * eps) << s;
    EXPECT_LE(rel(inv.x(), T(T(-4) / T(25) / s)), 4 * eps) << s;
  }
  // What is really bad stays an error with its own code; NaN and ∞ keep their norms.
  const T nan = L::quiet_NaN(), inf = L::infinity();
  EXPECT_EQ(code_of([&] { (void)Quaternion<T>(0, 0, 0, 0).normalized(); }), ErrorCode::zero_norm);
  EXPECT_EQ(code_of([&] { (void)Quaternion<T>(0, 0, 0, 0).inverse(); }), ErrorCode::zero_norm);
  EXPECT_EQ(code_of([&] { (void)Quaternion<T>(1, nan, 0, 0).normalized(); }), ErrorCode::non_finite);
  EXPECT_EQ(code_of([&] { (void)Quaternion<T>(1, 0, inf, 0).inverse(); }), ErrorCode::non_finite);
  EXPECT_TRUE(std::isnan(Quaternion<T>(1, nan, 0, 0).norm()));
  EXPECT_EQ(Quaternion<T>(1, 0, -inf, 0).norm(), inf);
  EXPECT_EQ(Quaternion<T>(0, 0, 0, 0).norm(), T(0));
}

TEST(HostileNumbersDouble, TheIssuesCases) {
  // Measured on main before the change: (1e200, 0, 0, 1e200) normalised to 0; (1e-200, …) threw "zero".
  const double r2 = 1 / std::sqrt(2.0);
  EXPECT_NEAR(Quaternion<double>(1e200, 0, 0, 1e200).normalized().w(), r2, 1e-16);
  EXPECT_NEAR(Quaternion<double>(1e-200, 0, 0, 1e-200).normalized().z(), r2, 1e-16);
  EXPECT_NEAR(Quaternion<double>(1e200, 0, 0, 1e200).inverse().w() / 5e-201, 1, 1e-15);
  EXPECT_NEAR(Quaternion<double>(1e-200, 0, 0, 1e-200).inverse().z() / -5e199, 1, 1e-15);
  // (1e-200, 0, 0, 0) is not unit (its norm named), not zero; the rotation refuses it as such.
  EXPECT_EQ(quatframe::unit_quaternion_problem(Quaternion<double>(1e-200, 0, 0, 0)), ErrorCode::not_unit);
  try {
    quatframe::check_unit_quaternion(Quaternion<double>(1e-200, 0, 0, 0));
    ADD_FAILURE() << "accepted";
  } catch (const quatframe::Error& e) {
    EXPECT_NE(std::string(e.what()).find("1e-200"), std::string::npos) << e.what();
  }
  // Finite but too large for the result's range: a 1e-310 quaternion's inverse is 1e310, beyond
  // DBL_MAX — out_of_range naming the norm, never "NaN or infinity" and never an inf returned.
  try {
    (void)Quaternion<double>(1e-310, 0, 0, 0).inverse();
    ADD_FAILURE() << "returned";
  } catch (const quatframe::Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::out_of_range);
    EXPECT_NE(std::string(e.what()).find("1e-310"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
  // A log and an nlerp of huge values (their normalisation is the fixed one).
  EXPECT_NEAR(quatframe::nlerp(Quaternion<double>(), Quaternion<double>(0, 1, 0, 0), 1e300).norm(), 1, 4e-16);
}

/// q0 ⊗ exp(s · log(q0* ⊗ q1)) in long double (the shorter arc), the angle reduced modulo 4π.
Quaternion<long double> reference_slerp(const Quaternion<long double>& q0, Quaternion<long double> q1, long double s) {
  if (q0.wxyz().dot(q1.wxyz()) < 0) q1 = -q1;
  const Quaternion<long double> d = q0.conjugate() * q1;
  const long double vn = d.vec().norm();
  const long double half = std::atan2(vn, d.w());
  const long double a = std::fmod(s * half, 2 * 3.141592653589793238462643383279502884L);
  return q0 * Quaternion<long double>(std::cos(a), (std::sin(a) / vn) * d.vec());
}

TEST(HostileNumbersDouble, SlerpFarOutsideTheUnitIntervalStaysUnitAndOnTheGeodesic) {
  // Measured on main before: ‖slerp‖ − 1 was 4e-11 at s = 1e6, −1e-8 at −1e9, −4e-6 at 1e12, 0.07 at 1e300.
  const Quaternion<double> a = Quaternion<double>(0.8, 0.1, -0.5, 0.3).normalized();
  const Quaternion<double> b = Quaternion<double>(0.3, -0.7, 0.2, 0.6).normalized();
  const Quaternion<double> c = Quaternion<double>(1, 1e-9, 0, 0).normalized();
  for (const double s : {1e6, -1e9, 1e12, 1e300, -1e300, 3.7, -2.5, 0.0, 0.3, 1.0}) {
    for (const auto& [p, q] : {std::pair(a, b), std::pair(Quaternion<double>(), c), std::pair(a, Quaternion<double>(-b))}) {
      const Quaternion<double> r = quatframe::slerp(p, q, s);
      EXPECT_LE(std::abs(r.norm() - 1), 4e-16) << s;
      if (std::abs(s) <= 1e12) {
        // On the geodesic, at the angle s·θ up to the rounding of s·θ itself (ε·|s|·θ).
        const Quaternion<long double> want = reference_slerp(p.cast<long double>(), q.cast<long double>(), s);
        const long double err =
            std::min((r.cast<long double>().wxyz() - want.wxyz()).norm(), (r.cast<long double>().wxyz() + want.wxyz()).norm());
        EXPECT_LE(static_cast<double>(err), 1e-15 * std::max(1.0, std::abs(s)) * 4) << s;
      }
    }
  }
}

TEST(HostileNumbersDouble, PowerOfAnyFiniteExponentIsUnit) {
  // Before: power(q, 1e300) was NaN (‖t·Log q‖² overflowed).
  const Quaternion<double> b = Quaternion<double>(0.3, -0.7, 0.2, 0.6).normalized();
  for (const double t : {1e6, 1e200, 1e300, -1e300, 1.7976931348623157e308, 0.5, -3.0}) {
    const Quaternion<double> p = quatframe::power(b, t);
    EXPECT_LE(std::abs(p.norm() - 1), 4e-16) << t;
    if (std::abs(t) <= 1e6) {
      const Quaternion<long double> want = reference_slerp(Quaternion<long double>(), b.cast<long double>(), t);
      const long double err =
          std::min((p.cast<long double>().wxyz() - want.wxyz()).norm(), (p.cast<long double>().wxyz() + want.wxyz()).norm());
      EXPECT_LE(static_cast<double>(err), 1e-15 * std::max(1.0, std::abs(t)) * 4) << t;
    }
  }
}

TEST(HostileNumbersDouble, TangentExpAndLogOfHugeValues) {
  // Before: so3::exp of a 1e200 rotation vector was NaN (‖φ‖² overflowed), and so3::log of the
  // non-unit (1e200, 1e200, 0, 0) was NaN instead of the log of its direction.
  for (const double a : {1e160, 1e200, 1e300}) {
    const Quaternion<double> e = quatframe::so3::exp(Eigen::Vector3d(a, 0, 0));
    EXPECT_LE(std::abs(e.norm() - 1), 4e-16) << a;
    // The angle a is exact in double: cos(a/2) and sin(a/2) in long double are the reference.
    EXPECT_NEAR(e.w(), static_cast<double>(std::cos(static_cast<long double>(a) / 2)), 1e-15) << a;
    EXPECT_NEAR(e.x(), static_cast<double>(-std::sin(static_cast<long double>(a) / 2)), 1e-15) << a;
  }
  const Eigen::Vector3d l = quatframe::so3::log(Quaternion<double>(1e200, 1e200, 0, 0));
  EXPECT_NEAR(l.x(), -3.14159265358979323846 / 2, 4e-16);  // −(π/2)·x̂, the log of (1, 1, 0, 0)/√2
  EXPECT_EQ(l.y(), 0.0);
}

#ifdef QF_HAVE_JET
TEST(HostileNumbersDouble, JetNormalisesHugeValuesWithTheirDerivatives) {
  // d/dw of w/‖q‖ at q = (v, 0, 0, v) is (1 − w²/‖q‖²)/‖q‖ = 1/(2√2 v): the scaled path keeps it.
  using J = ceres::Jet<double, 1>;
  for (const double v : {1e200, 1e-200, 1.0}) {
    const Quaternion<J> q(J(v, 0), J(0), J(0), J(v));
    const Quaternion<J> n = q.normalized();
    EXPECT_NEAR(n.w().a, 1 / std::sqrt(2.0), 1e-16) << v;
    EXPECT_NEAR(n.w().v[0] * (2 * std::sqrt(2.0) * v), 1, 1e-15) << v;
    EXPECT_NEAR(q.norm().a / (std::sqrt(2.0) * v), 1, 1e-15) << v;
  }
}
#endif

}  // namespace
