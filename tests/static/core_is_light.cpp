// <quatframe/core.hpp> brings no heavy Eigen module into a translation unit (the estimation parts
// are in <quatframe/estimation.hpp>), and is usable on its own. Built as a control only.
#include <quatframe/core.hpp>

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
  return moved.coords().size() == 3 ? 0 : 1;
}
