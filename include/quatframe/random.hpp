// quatframe representations: uniformly random rotations.
#pragma once

#include <cmath>
#include <random>

#include "quaternion.hpp"

namespace quatframe {

/// A rotation drawn uniformly (Haar measure on SO(3)) with the caller's generator, by
/// Shoemake's method ("Uniform random rotations", Graphics Gems III, 1992): with u1, u2, u3
/// uniform in [0, 1), q = (√(1−u1) sin 2πu2, √(1−u1) cos 2πu2, √u1 sin 2πu3, √u1 cos 2πu3).
/// The same seeded generator gives the same sequence. The sign of w is free (not canonical).
template <typename T = double, typename Generator>
[[nodiscard]] Quaternion<T> random_rotation(Generator& generator) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const T u1 = T(uniform(generator)), u2 = T(uniform(generator)), u3 = T(uniform(generator));
  const T two_pi = T(2) * detail::constant<T>(EIGEN_PI);
  const T a = sqrt(T(1) - u1), b = sqrt(u1);
  return Quaternion<T>(a * sin(two_pi * u2), a * cos(two_pi * u2), b * sin(two_pi * u3), b * cos(two_pi * u3));
}

}  // namespace quatframe
