// Compile-time checks of the typed calculus: tangents, Jacobians, the typed estimation parts,
// batch arrays and frame-graph tags. Built once as is (the control: must compile, every warning an
// error) and once per macro (must not, with that mistake's quatframe message and no other error),
// by GCC and by clang.
#include <vector>

#include <quatframe/quatframe.hpp>

struct A {
  static constexpr const char* name = "a";
};
struct B {
  static constexpr const char* name = "b";
};
struct C {};

int main() {
  using namespace quatframe;
  const auto B_from_A = FrameRotation<B, A>::from_axis_angle({0, 0, 1}, 0.5);
  const auto C_from_B = FrameRotation<C, B>::from_axis_angle({1, 0, 0}, 0.25);
  // Tangents in To (left form) or From (right form), Jacobians between the named frames.
  Jacobian<B, B> J_out_x, J_out_phi;
  const FrameRotation<B, A> moved = B_from_A.plus(Tangent<B>(0.1, 0, 0), J_out_x, J_out_phi);
  const Tangent<A> d_in_A = moved.minus<A>(B_from_A);
  const Tangent<B> d_in_B = J_out_phi * Tangent<B>(0, 0.1, 0);
  Jacobian<A, B> J_c_a;
  Jacobian<A, A> J_c_b;
  const FrameRotation<C, A> C_from_A = compose(C_from_B, B_from_A, J_c_a, J_c_b);
  const Jacobian<A, B> chained = J_c_b * J_c_a;
  Jacobian<A, B> J_inv;
  const FrameRotation<A, B> A_from_B = B_from_A.inverse(J_inv);
  // The estimation parts, typed.
  const RotationSpline<B, A> spline({0.0, 1.0}, {B_from_A, moved});
  const Tangent<B> w = spline.angular_velocity(0.5);
  const Tangent<A> w_in_A = spline.angular_velocity<A>(0.5);
  const std::vector<Direction<A>> seen_in_A = {Direction<A>(1, 0, 0), Direction<A>(0, 1, 0)};
  const std::vector<Direction<B>> seen_in_B = {B_from_A * seen_in_A[0], B_from_A * seen_in_A[1]};
  const FrameRotation<B, A> aligned = align_directions(seen_in_A, seen_in_B).rotation;
  const FrameRotation<B, A> mean = chordal_mean(std::vector<FrameRotation<B, A>>{B_from_A, moved});
  // Batch arrays and the frame graph with named tags.
  std::vector<Direction<B>> out(seen_in_A.size());
  transform_vectors(B_from_A, seen_in_A.data(), out.data(), out.size());
  FrameGraph graph;
  graph.add_root(A::name);
  graph.add_frame(FrameTransform<A, B>(A_from_B, Point<A>(0, 0, 1)));
  const FrameTransform<B, A> looked_up = graph.lookup<B, A>();
  (void)d_in_A, (void)d_in_B, (void)C_from_A, (void)chained, (void)w, (void)w_in_A, (void)aligned, (void)mean;
  (void)looked_up;
#if defined(QUATFRAME_TANGENT_THIRD_FRAME)
  (void)B_from_A.plus(Tangent<C>(0.1, 0, 0));  // a tangent of <B, A> is in B or A
#endif
#if defined(QUATFRAME_TANGENT_SAME_FRAMES)
  (void)FrameRotation<A, A>().plus(Tangent<A>(0.1, 0, 0));  // in To or in From? the same type
#endif
#if defined(QUATFRAME_LOG_THIRD_FRAME)
  (void)B_from_A.log<C>();
#endif
#if defined(QUATFRAME_JACOBIAN_WRONG_INPUT)
  (void)(J_c_a * Tangent<A>(1, 0, 0));  // J_c_a takes changes written in B
#endif
#if defined(QUATFRAME_JACOBIAN_CHAIN)
  (void)(J_c_a * J_c_b);  // (A ← B)·(A ← A): A ≠ B
#endif
#if defined(QUATFRAME_COMPOSE_MIXED_FORMS)
  Jacobian<C, C> left_a;
  (void)compose(C_from_B, B_from_A, left_a, J_c_b);  // a left-form and a right-form Jacobian
#endif
#if defined(QUATFRAME_INVERSE_JACOBIAN)
  Jacobian<A, A> same;
  (void)B_from_A.inverse(same);  // the inverse's tangent is in the other frame
#endif
#if defined(QUATFRAME_SPLINE_THIRD_FRAME)
  (void)spline.angular_velocity<C>(0.5);
#endif
#if defined(QUATFRAME_ALIGN_SWAPPED)
  const FrameRotation<A, B> wrong = align_directions(seen_in_A, seen_in_B).rotation;  // it is <B, A>
  (void)wrong;
#endif
#if defined(QUATFRAME_BATCH_WRONG_FRAME)
  transform_vectors(B_from_A, out.data(), out.data(), out.size());  // the input is in B, not A
#endif
#if defined(QUATFRAME_BATCH_NO_CHAIN)
  std::vector<FrameRotation<C, A>> products(1);
  compose_rotations(&B_from_A, &B_from_A, products.data(), 1);  // (B ← A)·(B ← A)
#endif
#if defined(QUATFRAME_GRAPH_UNNAMED_TAG)
  (void)graph.lookup<C, A>();  // C carries no run-time name
#endif
  return 0;
}
