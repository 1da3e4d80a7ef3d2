// Every public template of quatframe, explicitly instantiated for one scalar type: compiled (by
// GCC and by clang, every warning an error) once each for float, double, long double,
// Eigen::AutoDiffScalar<Vector3d> and ceres::Jet<double, 3> (tests/CMakeLists.txt picks the type
// with QF_SCALAR). An explicit instantiation of a class template instantiates every member that is
// not itself a template, so a member that does not compile for a scalar type fails here, not in a
// user's program; member templates and function templates are listed one by one.
#include <random>
#include <vector>

#include <quatframe/quatframe.hpp>

#if QF_SCALAR == 1
using S = float;
#elif QF_SCALAR == 2
using S = double;
#elif QF_SCALAR == 3
using S = long double;
#elif QF_SCALAR == 4
#include <unsupported/Eigen/AutoDiff>
using S = Eigen::AutoDiffScalar<Eigen::Vector3d>;
#elif QF_SCALAR == 5
#include <ceres/jet.h>
using S = ceres::Jet<double, 3>;
#else
#error "QF_SCALAR must be 1 to 5"
#endif

struct A {
  static constexpr const char* name = "a";
};
struct B {
  static constexpr const char* name = "b";
};
struct C {
  static constexpr const char* name = "c";
};

namespace quatframe {

using V3 = Vector3<S>;
using M3 = Matrix3<S>;
using Q = Quaternion<S>;

// ---- algebra (quaternion.hpp) ----
template class Quaternion<S>;
template Q operator*(const Q&, const Q&);
template Q operator+(Q, const Q&);
template Q operator-(Q, const Q&);
template Q operator*(const S&, const Q&);
template Q operator*(const Q&, const S&);
template bool operator==(const Q&, const Q&);
template bool operator!=(const Q&, const Q&);
template Q exp(const Q&);
template Q log(const Q&);

// ---- representations ----
template std::optional<ErrorCode> unit_quaternion_problem(const Q&, const S&);
template void check_unit_quaternion(const Q&, const S&);
template Q canonical(const Q&);
template Q renormalized(const Q&);
template V3 transform(const Q&, const Eigen::MatrixBase<V3>&);
template M3 matrix_from_quaternion(const Q&);
template std::optional<ErrorCode> rotation_matrix_problem(const M3&, const S&);
template void check_rotation_matrix(const M3&, const S&);
template Q quaternion_from_matrix(const M3&, const S&);
template struct AxisAngle<S>;
template std::optional<ErrorCode> unit_axis_problem(const V3&, const S&);
template void check_unit_axis(const V3&, const S&);
template Q quaternion_from_axis_angle(const V3&, const S&, const S&);
template AxisAngle<S> axis_angle_from_quaternion(const Q&);
template Q quaternion_from_rotation_vector(const V3&);
template V3 rotation_vector_from_quaternion(const Q&);
template struct EulerAngles<S>;
template Q quaternion_from_euler(const V3&, EulerSequence, EulerFrame);
template EulerAngles<S> euler_from_quaternion(const Q&, EulerSequence, EulerFrame, const S&);
template EulerAngles<S> euler_from_matrix(const M3&, EulerSequence, EulerFrame, const S&, const S&);
template M3 matrix_from_euler(const V3&, EulerSequence, EulerFrame);
template V3 mrp_from_quaternion(const Q&);
template Q quaternion_from_mrp(const V3&);
template V3 gibbs_from_quaternion(const Q&);
template Q quaternion_from_gibbs(const V3&);
template Q active_from_frame(const Q&);
template Q frame_from_active(const Q&);
template Vector4<S> to_scalar_last(const Q&);
template Q from_scalar_last(const Vector4<S>&);
template Vector4<S> to_jpl(const Q&);
template Q from_jpl(const Vector4<S>&);
template Vector4<S> jpl_product(const Vector4<S>&, const Vector4<S>&);
template Vector4<S> to_scipy_quat(const Q&);
template Q from_scipy_quat(const Vector4<S>&);
template Eigen::Quaternion<S> to_eigen(const Q&);
template Q from_eigen(const Eigen::Quaternion<S>&);
template Eigen::AngleAxis<S> to_eigen(const AxisAngle<S>&);
template AxisAngle<S> from_eigen(const Eigen::AngleAxis<S>&);
template Q random_rotation<S, std::mt19937_64>(std::mt19937_64&);
template S angular_distance(const Q&, const Q&);
template bool is_approx_rotation(const Q&, const Q&, const S&);
template Q slerp(const Q&, const Q&, const S&);
template Q nlerp(const Q&, const Q&, const S&);
template struct RelativeRotation<S>;
template RelativeRotation<S> relative_rotation(const Q&, const Q&);

// ---- the calculus (so3.hpp) ----
namespace so3 {
template M3 hat(const V3&);
template V3 vee(const M3&);
template Q exp(const V3&);
template V3 log(const Q&);
template M3 exp_matrix(const V3&);
template M3 right_jacobian(const V3&);
template M3 left_jacobian(const V3&);
template M3 right_jacobian_inverse(const V3&);
template M3 left_jacobian_inverse(const V3&);
template M3 adjoint(const Q&);
template Q plus(const Q&, const V3&, Perturbation);
template V3 minus(const Q&, const Q&, Perturbation);
template Q exp(const V3&, Perturbation, M3&);
template V3 log(const Q&, Perturbation, M3&);
template Q compose(const Q&, const Q&, Perturbation, M3&, M3&);
template Q inverse(const Q&, Perturbation, M3&);
template V3 act(const Q&, const V3&, Perturbation, M3&, M3&);
template Q plus(const Q&, const V3&, Perturbation, M3&, M3&);
template V3 minus(const Q&, const Q&, Perturbation, M3&, M3&);
}  // namespace so3

// ---- estimation ----
template class QuaternionSpline<S>;
template Q minimal_rotation(const V3&, const V3&);
template struct GeodesicMean<S>;
template struct Alignment<S>;
#if QF_SCALAR <= 3
// The chordal mean (and the geodesic mean, which starts from it) rests on Eigen's
// SelfAdjointEigenSolver and alignment on its JacobiSVD; Eigen 3.4's decompositions do not compile
// for AutoDiffScalar (no isfinite/isnan for it) nor for ceres::Jet (they assign int literals and
// read NumTraits<Jet>::infinity()). Differentiate through them by the implicit function theorem,
// not by these scalar types. See docs/calculus.md.
template class ChordalMean<S>;
template Q chordal_mean(const std::vector<Q>&, const std::vector<S>&, const S&);
template GeodesicMean<S> geodesic_mean(const std::vector<Q>&, const std::vector<S>&, int, S, const S&);
template Alignment<S> align_directions(const std::vector<V3>&, const std::vector<V3>&, const std::vector<S>&);
#endif

// ---- frames ----
template class FrameRotation<B, A, S>;
template FrameRotation<B, A, S> FrameRotation<B, A, S>::random(std::mt19937_64&);
template FrameRotation<B, A, S> FrameRotation<B, A, S>::exp(const Tangent<A, S>&);
template FrameRotation<B, A, S> FrameRotation<B, A, S>::exp(const Tangent<B, S>&);
template Tangent<A, S> FrameRotation<B, A, S>::log<A>() const;
template Tangent<B, S> FrameRotation<B, A, S>::log<B>() const;
template Tangent<A, S> FrameRotation<B, A, S>::log<A>(Jacobian<A, A, S>&) const;
template Tangent<B, S> FrameRotation<B, A, S>::log<B>(Jacobian<B, B, S>&) const;
template FrameRotation<B, A, S> FrameRotation<B, A, S>::plus(const Tangent<A, S>&) const;
template FrameRotation<B, A, S> FrameRotation<B, A, S>::plus(const Tangent<B, S>&) const;
template FrameRotation<B, A, S> FrameRotation<B, A, S>::plus(const Tangent<A, S>&, Jacobian<A, A, S>&,
                                                             Jacobian<A, A, S>&) const;
template FrameRotation<B, A, S> FrameRotation<B, A, S>::plus(const Tangent<B, S>&, Jacobian<B, B, S>&,
                                                             Jacobian<B, B, S>&) const;
template Tangent<A, S> FrameRotation<B, A, S>::minus<A>(const FrameRotation<B, A, S>&) const;
template Tangent<B, S> FrameRotation<B, A, S>::minus<B>(const FrameRotation<B, A, S>&) const;
template Tangent<A, S> FrameRotation<B, A, S>::minus<A>(const FrameRotation<B, A, S>&, Jacobian<A, A, S>&,
                                                        Jacobian<A, A, S>&) const;
template Tangent<B, S> FrameRotation<B, A, S>::minus<B>(const FrameRotation<B, A, S>&, Jacobian<B, B, S>&,
                                                        Jacobian<B, B, S>&) const;
template Point<B, S> FrameRotation<B, A, S>::act(const Point<A, S>&, Jacobian<B, A, S>&, Jacobian<B, A, S>&) const;
template Direction<B, S> FrameRotation<B, A, S>::act(const Direction<A, S>&, Jacobian<B, B, S>&,
                                                     Jacobian<B, A, S>&) const;
template FrameRotation<A, B, S> FrameRotation<B, A, S>::inverse(Jacobian<B, A, S>&) const;
template FrameRotation<A, B, S> FrameRotation<B, A, S>::inverse(Jacobian<A, B, S>&) const;
template FrameRotation<C, A, S> FrameRotation<C, B, S>::operator*(const FrameRotation<B, A, S>&) const;
template V3 FrameRotation<B, A, S>::operator*(const Eigen::MatrixBase<V3>&) const;
template FrameRotation<B, A, S> FrameRotation<B, A, S>::cast<S>() const;
#if QF_SCALAR == 1 || QF_SCALAR == 3
template FrameRotation<B, A, double> FrameRotation<B, A, S>::cast<double>() const;
#endif
template S angular_distance(const FrameRotation<B, A, S>&, const FrameRotation<B, A, S>&);
template bool is_approx(const FrameRotation<B, A, S>&, const FrameRotation<B, A, S>&, const S&);
template FrameRotation<C, A, S> compose(const FrameRotation<C, B, S>&, const FrameRotation<B, A, S>&,
                                        Jacobian<A, B, S>&, Jacobian<A, A, S>&);
template FrameRotation<C, A, S> compose(const FrameRotation<C, B, S>&, const FrameRotation<B, A, S>&,
                                        Jacobian<C, C, S>&, Jacobian<C, B, S>&);
template RelativeRotation<S> relative_rotation(const FrameRotation<C, A, S>&, const FrameRotation<C, B, S>&);

template class FrameVector<A, direction_kind, S>;  // every member of a direction
// A point refuses norm, negation and normalisation (static_assert), so its members one by one:
template const V3& FrameVector<A, point_kind, S>::coords() const noexcept;
template const S& FrameVector<A, point_kind, S>::x() const noexcept;
template FrameVector<A, point_kind, S> FrameVector<A, point_kind, S>::cast<S>() const;
template Direction<A, S> operator-(const Point<A, S>&, const Point<A, S>&);
template Direction<A, S> operator-(const Direction<A, S>&, const Direction<A, S>&);
template Point<A, S> operator+(const Point<A, S>&, const Direction<A, S>&);
template Direction<A, S> operator+(const Direction<A, S>&, const Direction<A, S>&);
template Point<A, S> operator-(const Point<A, S>&, const Direction<A, S>&);
template Point<A, S> operator+(const Direction<A, S>&, const Point<A, S>&);
template Direction<A, S> operator*(const S&, const Direction<A, S>&);
template Direction<A, S> operator*(const Direction<A, S>&, const S&);
template Direction<A, S> operator/(const Direction<A, S>&, const S&);
template S dot(const Direction<A, S>&, const Direction<A, S>&);
template Direction<A, S> cross(const Direction<A, S>&, const Direction<A, S>&);
template class Jacobian<B, A, S>;
template Direction<B, S> Jacobian<B, A, S>::operator*(const Direction<A, S>&) const;
template Jacobian<B, C, S> Jacobian<B, A, S>::operator*(const Jacobian<A, C, S>&) const;

template struct RigidTransform<S>;
template RigidTransform<S> operator*(const RigidTransform<S>&, const RigidTransform<S>&);
template RigidTransform<S> rigid_transform_from_matrix(const Eigen::Matrix<S, 4, 4>&, const S&);
template class FrameTransform<B, A, S>;
template FrameTransform<B, A, S> FrameTransform<B, A, S>::plus(const Tangent<A, S>&, const Direction<B, S>&) const;
template FrameTransform<B, A, S> FrameTransform<B, A, S>::plus(const Tangent<B, S>&, const Direction<B, S>&) const;
template FrameTransform<B, A, S>::Delta<A> FrameTransform<B, A, S>::minus<A>(const FrameTransform<B, A, S>&) const;
template FrameTransform<B, A, S>::Delta<B> FrameTransform<B, A, S>::minus<B>(const FrameTransform<B, A, S>&) const;
template FrameTransform<C, A, S> FrameTransform<C, B, S>::operator*(const FrameTransform<B, A, S>&) const;
template Point<B, S> FrameTransform<B, A, S>::operator*(const Point<A, S>&) const;
template Direction<B, S> FrameTransform<B, A, S>::operator*(const Direction<A, S>&) const;
template Point<B, S> operator*(const FrameRotation<B, A, S>&, const Point<A, S>&);
template Direction<B, S> operator*(const FrameRotation<B, A, S>&, const Direction<A, S>&);

template class BasicFrameGraph<S>;
template void BasicFrameGraph<S>::add_frame(const FrameTransform<A, B, S>&, const S&);
template void BasicFrameGraph<S>::add_sample(const S&, const FrameTransform<A, B, S>&, const S&);
template FrameTransform<A, B, S> BasicFrameGraph<S>::lookup<A, B>() const;
template FrameTransform<A, B, S> BasicFrameGraph<S>::lookup<A, B>(const S&, Extrapolation) const;

template class RotationSpline<B, A, S>;
template Tangent<A, S> RotationSpline<B, A, S>::angular_velocity<A>(const S&) const;
template Tangent<A, S> RotationSpline<B, A, S>::angular_acceleration<A>(const S&) const;
template struct FrameAlignment<B, A, S>;
template struct FrameGeodesicMean<B, A, S>;
#if QF_SCALAR <= 3  // Eigen's decompositions underneath, as above
template FrameAlignment<B, A, S> align_directions(const std::vector<Direction<A, S>>&,
                                                  const std::vector<Direction<B, S>>&, const std::vector<S>&);
template FrameRotation<B, A, S> chordal_mean(const std::vector<FrameRotation<B, A, S>>&, const std::vector<S>&);
template FrameGeodesicMean<B, A, S> geodesic_mean(const std::vector<FrameRotation<B, A, S>>&, const std::vector<S>&,
                                                  int, S);
#endif

// ---- batch (header templates for the types the compiled component does not take) ----
#if QF_SCALAR >= 3
template void transform_vectors(const Q&, const S*, S*, std::size_t) noexcept;
template void transform_vectors(const S*, const S*, S*, std::size_t) noexcept;
template void transform_vectors(const Q&, const S*, const S*, const S*, S*, S*, S*, std::size_t) noexcept;
template void euler_from_quaternions(const S*, S*, std::size_t, EulerSequence, EulerFrame, bool*, S) noexcept;
template void compose_rotations(const S*, const S*, S*, std::size_t) noexcept;
template void matrices_from_quaternions(const S*, S*, std::size_t) noexcept;
template void quaternions_from_matrices(const S*, S*, std::size_t) noexcept;
template void quaternions_from_euler(const S*, S*, std::size_t, EulerSequence, EulerFrame) noexcept;
#endif
template void transform_vectors(const FrameRotation<B, A, S>&, const Direction<A, S>*, Direction<B, S>*,
                                std::size_t) noexcept;
template void transform_vectors(const FrameTransform<B, A, S>&, const Point<A, S>*, Point<B, S>*, std::size_t) noexcept;
template void compose_rotations(const FrameRotation<C, B, S>*, const FrameRotation<B, A, S>*, FrameRotation<C, A, S>*,
                                std::size_t) noexcept;
template void euler_from_rotations(const FrameRotation<B, A, S>*, S*, std::size_t, EulerSequence, EulerFrame, bool*,
                                   S) noexcept;
template void transform_columns(const Q&, const Eigen::Ref<const Matrix3X<S>>&, Eigen::Ref<Matrix3X<S>>);
template void transform_rows(const Q&, const Eigen::Ref<const MatrixX3<S>>&, Eigen::Ref<MatrixX3<S>>);

}  // namespace quatframe

int main() { return 0; }
