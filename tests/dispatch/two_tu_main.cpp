// A program of two translation units that include the same quatframe headers, one built for
// baseline x86-64 and one with -mavx512f (tests/CMakeLists.txt). It must link, both must use the
// one dispatcher of the batch component (a target set here is the one the other sees), and both
// must compute the same numbers. Exit 0 when all holds.
#include <quatframe/batch.hpp>
#include <quatframe/frame_rotation.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace two_tu {
quatframe::BatchTarget target_seen_by_other();
std::vector<double> other_results(const std::vector<double>& q_wxyz);
double other_scalar(double angle);
}  // namespace two_tu

int main() {
  using quatframe::BatchTarget;
  int failures = 0;
  std::mt19937_64 rng(7);
  const std::size_t n = 1003;
  std::vector<double> q(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = quatframe::random_rotation<double>(rng).normalized();
    for (int k = 0; k < 4; ++k) q[4 * i + k] = r.wxyz()(k);
  }
  for (const BatchTarget t : {BatchTarget::baseline, BatchTarget::avx2, BatchTarget::avx512}) {
    if (!quatframe::set_batch_target(t)) {
      std::printf("%s: not on this CPU, skipped\n", quatframe::batch_target_name(t));
      continue;
    }
    if (two_tu::target_seen_by_other() != t || quatframe::batch_target() != t) {
      std::printf("%s: the other translation unit sees %s: two dispatchers\n", quatframe::batch_target_name(t),
                  quatframe::batch_target_name(two_tu::target_seen_by_other()));
      ++failures;
    }
    const std::vector<double> theirs = two_tu::other_results(q);
    std::vector<double> ours(7 * n);
    quatframe::euler_from_quaternions(q.data(), ours.data(), n, quatframe::EulerSequence::zyx(),
                                      quatframe::EulerFrame::intrinsic);
    quatframe::compose_rotations(q.data(), q.data(), ours.data() + 3 * n, n);
    if (ours != theirs) {
      std::printf("%s: the two translation units' batch results differ\n", quatframe::batch_target_name(t));
      ++failures;
    }
    // And against the scalar functions, to a few ulps.
    for (std::size_t i = 0; i < n; ++i) {
      const quatframe::Quaternion<double> qi(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      const auto e = quatframe::euler_from_quaternion(qi, quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic);
      for (int k = 0; k < 3; ++k) {
        if (std::abs(ours[3 * i + k] - e.angles(k)) > 1e-14) {
          std::printf("%s: euler %zu differs from the scalar function\n", quatframe::batch_target_name(t), i);
          ++failures;
        }
      }
    }
    std::printf("%s: one dispatcher, the same results in both translation units\n", quatframe::batch_target_name(t));
  }
  struct A {};  // a frame turned about its own z twice: A to A chains with itself
  const auto r = quatframe::FrameRotation<A, A>::from_axis_angle({0, 0, 1}, 0.4);
  const double here = (r * r).to_euler(quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic).angles(0);
  if (std::abs(here - two_tu::other_scalar(0.4)) > 1e-15 || std::abs(here - 0.8) > 1e-15) {
    std::printf("the scalar functions differ between the translation units\n");
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
