// The other translation unit of quatframe_two_tu_test, built with -mavx512f (where the CPU has
// it): the same headers, the same inline functions, another instruction set.
#include <quatframe/batch.hpp>
#include <quatframe/frame_rotation.hpp>

#include <vector>

namespace two_tu {

quatframe::BatchTarget target_seen_by_other() { return quatframe::batch_target(); }

std::vector<double> other_results(const std::vector<double>& q_wxyz) {
  const std::size_t n = q_wxyz.size() / 4;
  std::vector<double> out(3 * n + 4 * n);
  quatframe::euler_from_quaternions(q_wxyz.data(), out.data(), n, quatframe::EulerSequence::zyx(),
                                    quatframe::EulerFrame::intrinsic);
  quatframe::compose_rotations(q_wxyz.data(), q_wxyz.data(), out.data() + 3 * n, n);
  return out;
}

double other_scalar(double angle) {
  struct A {};  // a frame turned about its own z twice: A to A chains with itself
  const auto r = quatframe::FrameRotation<A, A>::from_axis_angle({0, 0, 1}, angle);
  return (r * r).to_euler(quatframe::EulerSequence::zyx(), quatframe::EulerFrame::intrinsic).angles(0);
}

}  // namespace two_tu
