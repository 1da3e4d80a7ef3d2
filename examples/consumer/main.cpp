// Uses the installed quatframe: the seed's frames B and C, and B's x axis seen in C; with the
// batch component a batch of the same; with the frames-file component the seed's frames file.
// Every scalar type's templates are instantiated, so that a strict build sees every warning.
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include <quatframe/core.hpp>
#include <quatframe/batch.hpp>  // declarations; float and double need quatframe::batch at link time
#include <quatframe/estimation.hpp>
#if defined(CONSUMER_FRAMES_FILE)
#include <quatframe/frames_file.hpp>
#endif

struct A {};
struct B {};
struct C {};

template <typename T>
int check_scalar() {
  using quatframe::FrameRotation;
  const T pi = T(3.14159265358979323846L);
  const auto B_from_A = FrameRotation<B, A, T>::from_axis_angle({0, 0, 1}, pi / 2);  // B = A turned 90° about z
  const auto C_from_A = FrameRotation<C, A, T>::from_axis_angle({0, 1, 0}, pi / 2);  // C = A turned 90° about y
  const FrameRotation<C, B, T> C_from_B = C_from_A * B_from_A.inverse();
  const quatframe::Vector3<T> x_B_in_C = C_from_B * quatframe::Vector3<T>(1, 0, 0);
  const auto e = C_from_B.to_euler(quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic);
  const auto moved = quatframe::FrameTransform<B, A, T>::turned_and_moved(B_from_A, quatframe::Point<A, T>(1, 0, 0)) *
                     quatframe::Point<A, T>(1, 1, 0);
  const T tol = T(64) * std::numeric_limits<T>::epsilon();
  if constexpr (std::is_same_v<T, long double>) {
    // The header form of the batch functions (scalar types other than float and double): its
    // loops under the consumer's own -O3 -march=native -Werror (GCC 12 once warned on the tail).
    T q[4 * 9], angles[3 * 9];
    for (int i = 0; i < 9; ++i) {
      for (int k = 0; k < 4; ++k) q[4 * i + k] = C_from_B.quaternion().wxyz()(k);
    }
    quatframe::euler_from_quaternions(q, angles, 9, quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic);
    if (std::abs(angles[3 * 8] - e.angles(0)) > tol) return 1;
  }
  // The seed: y of C; the angles (−90°, 90°, 0) at the lock; A's (1, 1, 0) is B's (1, 0, 0).
  const bool ok = (x_B_in_C - quatframe::Vector3<T>(0, 1, 0)).norm() < tol && e.gimbal_lock &&
                  (moved.coords() - quatframe::Vector3<T>(1, 0, 0)).norm() < tol;
  return ok ? 0 : 1;
}

int main() {
  int failures = check_scalar<float>() + check_scalar<double>() + check_scalar<long double>();
  const auto B_from_A = quatframe::FrameRotation<B, A>::from_axis_angle({0, 0, 1}, std::acos(-1.0) / 2);
  const quatframe::Vector3<double> x_A_in_B = B_from_A * quatframe::Vector3<double>(1, 0, 0);
  std::printf("x of A in B: (%g, %g, %g)\n", x_A_in_B.x(), x_A_in_B.y(), x_A_in_B.z());
#if defined(CONSUMER_BATCH)
  double in[6] = {1, 0, 0, 0, 1, 0}, out[6];
  quatframe::transform_vectors(B_from_A.quaternion(), in, out, 2);
  std::printf("batch on %s kernels: (%g, %g, %g)\n", quatframe::batch_target_name(quatframe::batch_target()), out[0],
              out[1], out[2]);
  failures += std::abs(out[0] - x_A_in_B.x()) + std::abs(out[1] - x_A_in_B.y()) < 1e-15 ? 0 : 1;
#endif
#if defined(CONSUMER_FRAMES_FILE)
  const auto graph = quatframe::parse_frames<double>(
      "[frames.A]\n[frames.B]\nparent = \"A\"\naxis = [0, 0, 1]\nangle_deg = 90\n");
  const auto A_from_B = graph.lookup("A", "B");
  std::printf("frames file: %zu frames, B's x in A: (%g, %g, %g)\n", graph.frames().size(),
              A_from_B.apply_to_direction({1, 0, 0}).x(), A_from_B.apply_to_direction({1, 0, 0}).y(),
              A_from_B.apply_to_direction({1, 0, 0}).z());
  failures += graph.frames().size() == 2 ? 0 : 1;
#endif
  return failures == 0 ? 0 : 1;
}
