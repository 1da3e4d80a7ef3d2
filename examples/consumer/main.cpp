// Uses the installed quatframe: the seed's frames B and C, and B's x axis seen in C.
#include <cmath>
#include <cstdio>

#include <quatframe/quatframe.hpp>

struct A {};
struct B {};
struct C {};

int main() {
  using quatframe::FrameRotation;
  const double pi = std::acos(-1.0);
  const auto B_from_A = FrameRotation<B, A>::from_axis_angle({0, 0, 1}, pi / 2);  // B = A turned 90° about z
  const auto C_from_A = FrameRotation<C, A>::from_axis_angle({0, 1, 0}, pi / 2);  // C = A turned 90° about y
  const FrameRotation<C, B> C_from_B = C_from_A * B_from_A.inverse();
  const Eigen::Vector3d x_B_in_C = C_from_B * Eigen::Vector3d(1, 0, 0);
  std::printf("x of B in C: (%g, %g, %g)\n", x_B_in_C.x(), x_B_in_C.y(), x_B_in_C.z());
  // The seed: y of C.
  return (x_B_in_C - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15 ? 0 : 1;
}
