// Compile-time frame checks. Built once as is (must compile) and once per macro (must not).
#include <quatframe/quatframe.hpp>

struct A {};
struct B {};
struct C {};

int main() {
  using quatframe::FrameRotation;
  const auto B_from_A = FrameRotation<B, A>::from_axis_angle({0, 0, 1}, 1.0);
  const auto C_from_B = FrameRotation<C, B>::from_axis_angle({0, 1, 0}, 1.0);
  const FrameRotation<C, A> C_from_A = C_from_B * B_from_A;  // chains: C←B←A
  const FrameRotation<A, C> A_from_C = C_from_A.inverse();
  (void)A_from_C;
#if defined(QUATFRAME_MISMATCHED_PRODUCT)
  (void)(B_from_A * C_from_B);  // B←A then C←B: A ≠ C, does not chain
#endif
#if defined(QUATFRAME_MISMATCHED_ASSIGNMENT)
  const FrameRotation<A, C> wrong = C_from_B * B_from_A;  // it is C←A, not A←C
  (void)wrong;
#endif
#if defined(QUATFRAME_INVERSE_AS_SAME_TYPE)
  const FrameRotation<B, A> wrong = B_from_A.inverse();  // the inverse is A←B
  (void)wrong;
#endif
  return 0;
}
