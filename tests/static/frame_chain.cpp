// Compile-time frame checks of rotations. Built once as is (the control: must compile, with every
// warning as an error) and once per macro (must not, with the quatframe message of that mistake
// and no other error), by GCC and by clang.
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
  const Eigen::Vector3d v_in_B = B_from_A * Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3f v_float = B_from_A.cast<float>() * Eigen::Vector3f(1, 0, 0);
  (void)A_from_C;
  (void)v_in_B;
  (void)v_float;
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
#if defined(QUATFRAME_OTHER_FRAMES)
  const FrameRotation<C, A> wrong = B_from_A;  // B←A is not C←A
  (void)wrong;
#endif
#if defined(QUATFRAME_SCALAR_NARROWING)
  const FrameRotation<B, A, float> wrong = B_from_A;  // double to float: .cast<float>()
  (void)wrong;
#endif
#if defined(QUATFRAME_VECTOR4)
  (void)(B_from_A * Eigen::Vector4d(1, 0, 0, 1));  // the fourth component would be dropped
#endif
#if defined(QUATFRAME_VECTOR_NARROWING)
  (void)(B_from_A.cast<float>() * Eigen::Vector3d(1, 0, 0));  // a float rotation, a double vector
#endif
#if defined(QUATFRAME_UNRELATED_ERROR)
  (void)undeclared_identifier;  // for the checker's own test: an error that is not quatframe's
#endif
  return 0;
}
