// Compile-time checks of rigid transforms, points and directions. Built once as is (must
// compile) and once per macro (must not).
#include <quatframe/quatframe.hpp>

struct A {};
struct B {};
struct C {};

int main() {
  using namespace quatframe;
  const FrameTransform<A, B> A_from_B(FrameRotation<A, B>::from_axis_angle({0, 0, 1}, 1.0), Point<A>(1, 0, 0));
  const FrameTransform<B, C> B_from_C;
  const FrameTransform<A, C> A_from_C = A_from_B * B_from_C;
  const Point<A> p = A_from_C * Point<C>(1, 2, 3);
  const Direction<A> d = A_from_C * Direction<C>(0, 0, 1);
  const Point<A> moved = p + d;
  const Direction<A> between = moved - p;
  (void)between;
#if defined(QUATFRAME_POINT_PLUS_POINT)
  (void)(p + moved);  // two positions do not add
#endif
#if defined(QUATFRAME_TRANSFORM_RAW_VECTOR)
  (void)(A_from_B * Eigen::Vector3d(1, 0, 0));  // point or direction? it must say
#endif
#if defined(QUATFRAME_POINT_WRONG_FRAME)
  (void)(A_from_B * Point<A>(1, 0, 0));  // the transform takes points in B
#endif
#if defined(QUATFRAME_TRANSFORM_MISMATCH)
  (void)(B_from_C * A_from_B);  // (B←C)·(A←B): C ≠ A, does not chain
#endif
#if defined(QUATFRAME_POINT_BECOMES_DIRECTION)
  const Direction<A> wrong = A_from_B * Point<B>(1, 0, 0);  // a point stays a point
  (void)wrong;
#endif
  return 0;
}
