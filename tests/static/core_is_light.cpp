// <quatframe/core.hpp> brings no heavy Eigen module into a translation unit (the estimation parts
// are in <quatframe/estimation.hpp>), and is usable on its own. Built as a control only.
#include <quatframe/core.hpp>

#include <array>

#if defined(EIGEN_SVD_MODULE_H) || defined(EIGEN_EIGENVALUES_MODULE_H) || defined(EIGEN_SPARSECORE_MODULE_H) || \
    defined(EIGEN_SPARSELU_MODULE_H) || defined(EIGEN_QR_MODULE_H)
#error "core.hpp includes a heavy Eigen module (SVD, Eigenvalues, Sparse or QR)"
#endif

struct A {};
struct B {};

int main() {
  using namespace quatframe;
  const auto B_from_A = FrameRotation<B, A>::from_euler({0.1, 0.2, 0.3}, EulerSequence::zyx(), EulerFrame::intrinsic);
  const auto moved = FrameTransform<B, A>::turned_and_moved(B_from_A, Point<A>(1, 2, 3)) * Point<A>(0, 0, 0);
  FrameGraph graph;
  graph.add_root("A");
  // The SE(3) calculus, dual quaternions, Davenport angles and symmetry groups are core too.
  const auto x = se3::exp(se3::twist<double>(Vector3<double>(1, 2, 3), Vector3<double>(0.1, 0.2, 0.3)));
  const auto d = sclerp(dual_quaternion_from(x), dual_quaternion_from(x.inverse()), 0.5);
  const std::array<Vector3<double>, 3> axes = {Vector3<double>(0, 0, 1), Vector3<double>(0, 1, 0),
                                               Vector3<double>(1, 0, 0)};
  const auto dav = davenport_from_quaternion(axes, d.real.normalized(), EulerFrame::intrinsic);
  const auto group = dihedral_group(3, Vector3<double>(0, 0, 1), Vector3<double>(1, 0, 0));
  if (reduce(power(dav.gimbal_lock ? x.rotation : d.real.normalized(), 0.5), group, {}).left_index > 6) return 2;
  return moved.coords().size() == 3 ? 0 : 1;
}
