// Compile-time checks of rigid transforms, points and directions. Built once as is (the control:
// must compile, with every warning as an error) and once per macro (must not, with the quatframe
// message of that mistake and no other error), by GCC and by clang.
#include <quatframe/quatframe.hpp>

struct A {};
struct B {};
struct C {};

int main() {
  using namespace quatframe;
  // B is A turned 90° about z and moved to (1, 0, 0) of A: in the words, no inverse.
  const auto B_from_A = FrameTransform<B, A>::turned_and_moved(FrameRotation<B, A>::from_axis_angle({0, 0, 1}, 1.0),
                                                               Point<A>(1, 0, 0));
  const FrameTransform<A, B> A_from_B = B_from_A.inverse();
  const FrameTransform<B, C> B_from_C;
  const FrameTransform<A, C> A_from_C = A_from_B * B_from_C;
  const Point<A> p = A_from_C * Point<C>(1, 2, 3);
  const Direction<A> d = A_from_C * Direction<C>(0, 0, 1);
  const Point<A> moved = p + d;
  const Point<A> also_moved = d + p;
  const Direction<A> between = moved - also_moved;
  const Direction<A> e = -(2.0 * between / 3.0) + cross(d, between);
  const double length = e.norm() + dot(d, e) + e.normalized().squared_norm();
  const Point<A> p_again = FrameRotation<A, B>::identity() * Point<B>(p.coords());
  const Point<A, float> p_float = p.cast<float>();
  (void)length;
  (void)p_again;
  (void)p_float;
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
#if defined(QUATFRAME_TRANSFORM_SWAPPED)
  const FrameTransform<A, B> wrong = B_from_A;  // it is B←A
  (void)wrong;
#endif
#if defined(QUATFRAME_POINT_BECOMES_DIRECTION)
  const Direction<A> wrong = A_from_B * Point<B>(1, 0, 0);  // a point stays a point
  (void)wrong;
#endif
#if defined(QUATFRAME_VECTOR_OTHER_FRAME)
  const Point<A> wrong = Point<B>(1, 0, 0);  // B coordinates are not A coordinates
  (void)wrong;
#endif
#if defined(QUATFRAME_MIXED_FRAMES)
  (void)(d + Direction<B>(1, 0, 0));  // directions of two frames do not add
#endif
#if defined(QUATFRAME_POINT_SCALED)
  (void)(2.0 * p);  // a point does not scale
#endif
#if defined(QUATFRAME_POINT_NORM)
  (void)p.norm();  // a point has no length
#endif
#if defined(QUATFRAME_POINT_DOT)
  (void)dot(p, d);  // dot takes directions
#endif
  return 0;
}
