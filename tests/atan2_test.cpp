// The header atan2 of the Euler conversions (detail/atan2.hpp) against independent references:
// glibc's long double atan2l (64-bit significand, within an ulp of long double, so 2^-11 of a
// double's ulp) for double, glibc's double atan2 (within 0.52 of double's ulp, 2^-29 of a
// float's) for float; and std::atan2's special cases, bit for bit.
#include <gtest/gtest.h>

#include <quatframe/detail/atan2.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace {

/// |got − reference| in units of the last place of `Real` at the reference.
template <typename Real, typename Wide>
double ulps(Real got, Wide reference) {
  const Real rounded = Real(reference);
  const Real magnitude = std::fabs(rounded);
  const Real ulp = std::nextafter(magnitude, std::numeric_limits<Real>::infinity()) - magnitude;
  return double(std::fabs(Wide(got) - reference) / Wide(ulp));
}

/// Pairs (y, x) that reach every octant, every cut of the reduction and a wide exponent range.
template <typename Real>
std::vector<std::pair<Real, Real>> sample_pairs(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<Real> normal;
  std::uniform_real_distribution<Real> uniform(-1, 1);
  std::uniform_int_distribution<int> exponent(-60, 60);
  const Real cuts[] = {Real(0), Real(std::tan(0.5)), Real(1), Real(2), Real(1e30)};
  std::vector<std::pair<Real, Real>> pairs;
  pairs.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    switch (i % 4) {
      case 0:
        pairs.emplace_back(normal(rng), normal(rng));
        break;
      case 1:  // ratios over 2^±60
        pairs.emplace_back(std::ldexp(uniform(rng), exponent(rng)), uniform(rng));
        break;
      case 2: {  // on the unit circle (the Euler conversion's half-angle pairs)
        const Real angle = Real(3.2) * uniform(rng);
        pairs.emplace_back(std::sin(angle), std::cos(angle));
        break;
      }
      default: {  // within a few ulps of a cut between the reduction's branches, any signs
        const Real x = std::ldexp(Real(1) + std::fabs(uniform(rng)), exponent(rng) / 4);
        Real y = cuts[std::size_t(i / 4) % 5] * x;
        for (int step = int(rng() % 9) - 4; step != 0; step += step > 0 ? -1 : 1)
          y = std::nextafter(y, step > 0 ? Real(10) * y + 1 : Real(0));
        pairs.emplace_back(rng() % 2 ? y : -y, rng() % 2 ? x : -x);
      }
    }
  }
  return pairs;
}

TEST(HeaderAtan2, DoubleIsWithinNineTenthsOfAnUlpOfLongDoubleAtan2) {
  double worst = 0;
  for (const auto& [y, x] : sample_pairs<double>(2'000'000, 7)) {
    const double error = ulps(quatframe::detail::octant_atan2(y, x), std::atan2((long double)y, (long double)x));
    if (error > worst) worst = error;
    ASSERT_LE(error, 0.9) << "atan2(" << std::hexfloat << y << ", " << x << ")";
  }
  // libm's own bound is 0.52; the reduction's last roundings cost the rest. Not vacuous: the
  // largest error seen is well above half an ulp, so the sample reaches the hard cases.
  EXPECT_GT(worst, 0.5);
}

TEST(HeaderAtan2, FloatIsCorrectlyRoundedButForNearTies) {
  double worst = 0;
  for (const auto& [y, x] : sample_pairs<float>(2'000'000, 11)) {
    const double error = ulps(quatframe::detail::octant_atan2(y, x), std::atan2(double(y), double(x)));
    if (error > worst) worst = error;
    ASSERT_LE(error, 0.502) << "atan2f(" << std::hexfloat << y << ", " << x << ")";
  }
  EXPECT_GT(worst, 0.49);
}

template <typename Real>
void expect_special_cases_as_libm() {
  const Real inf = std::numeric_limits<Real>::infinity(), nan = std::numeric_limits<Real>::quiet_NaN();
  const Real min = std::numeric_limits<Real>::min(), denorm = std::numeric_limits<Real>::denorm_min();
  const Real max = std::numeric_limits<Real>::max();
  const Real values[] = {Real(0), -Real(0), Real(1), -Real(1), Real(0.5), inf,  -inf,          nan,
                         min,     -min,     denorm,  -denorm,  max,       -max, Real(3) * min, Real(1e-30)};
  for (const Real y : values) {
    for (const Real x : values) {
      const Real got = quatframe::detail::octant_atan2(y, x), expected = std::atan2(y, x);
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(got)) << "atan2(" << y << ", " << x << ")";
      } else if (got != expected || std::signbit(got) != std::signbit(expected)) {
        // Finite ordinary pairs may differ in the last bit (both are within an ulp).
        EXPECT_LE(ulps(got, (long double)std::atan2((long double)y, (long double)x)), 0.9)
            << "atan2(" << std::hexfloat << y << ", " << x << "): " << got << " vs libm " << expected;
        EXPECT_EQ(std::signbit(got), std::signbit(expected)) << "atan2(" << y << ", " << x << ")";
      }
    }
  }
  // The cases whose answer is a rule, not a rounding: exactly libm's, signed zeros included.
  const std::pair<Real, Real> rules[] = {{Real(0), Real(1)},   {-Real(0), Real(1)}, {Real(0), -Real(0)},
                                         {-Real(0), -Real(1)}, {inf, inf},          {Real(1), -inf},
                                         {Real(1), Real(1)},   {Real(1), Real(0)},  {-Real(1), -Real(1)}};
  for (const auto& [y, x] : rules) {
    const Real got = quatframe::detail::octant_atan2(y, x), expected = std::atan2(y, x);
    EXPECT_EQ(got, expected) << "atan2(" << y << ", " << x << ")";
    EXPECT_EQ(std::signbit(got), std::signbit(expected)) << "atan2(" << y << ", " << x << ")";
  }
}

TEST(HeaderAtan2, SpecialCasesAreLibmsDouble) { expect_special_cases_as_libm<double>(); }
TEST(HeaderAtan2, SpecialCasesAreLibmsFloat) { expect_special_cases_as_libm<float>(); }

TEST(HeaderAtan2, OtherScalarsUseTheirOwnAtan2) {
  const long double y = 0.3L, x = -0.7L;
  EXPECT_EQ(quatframe::detail::atan2_one(y, x), std::atan2(y, x));  // bit for bit: libm's atan2l
}

}  // namespace
