// Property tests (RapidCheck) over random rotations, stamped out for float and double.
// Generated rotations mix uniform random ones with the edges: identity, π turns, negative w,
// 1e-8 perturbations of those.
#include <cmath>
#include <limits>

#include "test_helpers.hpp"

#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

namespace {

using quatframe::EulerFrame;
using quatframe::EulerSequence;
using quatframe::FrameRotation;

struct A {};
struct B {};
struct C {};
struct G {};

template <typename T>
T eps() {
  return std::numeric_limits<T>::epsilon();
}

/// A random unit quaternion (as double, cast later): uniform from 4 normal-ish integers, or an edge case.
rc::Gen<quatframe::Quaternion<double>> gen_rotation() {
  using Q = quatframe::Quaternion<double>;
  const auto uniform =
      rc::gen::map(rc::gen::tuple(rc::gen::inRange(-1000000, 1000001), rc::gen::inRange(-1000000, 1000001),
                                  rc::gen::inRange(-1000000, 1000001), rc::gen::inRange(-1000000, 1000001)),
                   [](const std::tuple<int, int, int, int>& t) {
                     Q q(std::get<0>(t), std::get<1>(t), std::get<2>(t), std::get<3>(t));
                     if (q.squared_norm() < 1.0) q = Q(1, 0, 0, 0);
                     return q.normalized();
                   });
  const auto edge =
      rc::gen::map(rc::gen::tuple(rc::gen::inRange(0, 8), rc::gen::inRange(0, 3), rc::gen::arbitrary<bool>()),
                   [](const std::tuple<int, int, bool>& t) {
                     const int kind = std::get<0>(t);
                     const int axis = std::get<1>(t);
                     Q q;
                     if (kind < 3) {
                       q = Q(1, 0, 0, 0);  // identity
                     } else if (kind < 6) {
                       quatframe::Vector3<double> v = quatframe::Vector3<double>::Zero();
                       v(axis) = 1;
                       q = Q(0, v);  // π about a basis axis
                     } else {
                       q = Q(0, 0.6, 0, 0.8);  // π about a general axis
                     }
                     if (kind % 2 == 1) q = Q(q.w() + 1e-8, q.x() - 1e-8, q.y() + 1e-8, q.z()).normalized();
                     return std::get<2>(t) ? -q : q;
                   });
  return rc::gen::weightedOneOf<Q>({{4, uniform}, {1, edge}});
}

template <typename T>
FrameRotation<B, A, T> random_rotation() {
  return FrameRotation<B, A, T>::from_unit_quaternion_unchecked((*gen_rotation()).template cast<T>().normalized());
}

template <typename T>
bool same_rotation(const quatframe::Quaternion<T>& a, const quatframe::Quaternion<T>& b, T tol) {
  return static_cast<bool>(qf_test::same_rotation(a, b, static_cast<double>(tol)));
}

template <typename T>
void check_matrix_round_trip() {
  const auto r = random_rotation<T>();
  const quatframe::Matrix3<T> m = r.matrix();
  RC_ASSERT((m.transpose() * m - quatframe::Matrix3<T>::Identity()).cwiseAbs().maxCoeff() <= 8 * eps<T>());
  RC_ASSERT(std::abs(m.determinant() - T(1)) <= 8 * eps<T>());
  const auto back = FrameRotation<B, A, T>::from_matrix(m);
  RC_ASSERT(back.quaternion().w() >= T(0));
  RC_ASSERT(same_rotation(back.quaternion(), r.quaternion(), 8 * eps<T>()));
}

template <typename T>
void check_axis_angle_and_rotvec_round_trip() {
  const auto r = random_rotation<T>();
  const auto aa = r.to_axis_angle();
  RC_ASSERT(aa.angle >= T(0));
  RC_ASSERT(aa.angle <= T(EIGEN_PI));
  const auto from_aa = FrameRotation<B, A, T>::from_axis_angle(aa.axis, aa.angle);
  RC_ASSERT(same_rotation(from_aa.quaternion(), r.quaternion(), 8 * eps<T>()));
  const auto from_rv = FrameRotation<B, A, T>::from_rotation_vector(r.to_rotation_vector());
  RC_ASSERT(same_rotation(from_rv.quaternion(), r.quaternion(), 8 * eps<T>()));
}

template <typename T>
void check_euler_round_trip() {
  const auto r = random_rotation<T>();
  static const char* const names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                      "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  const auto seq = EulerSequence::parse(names[*rc::gen::inRange(0, 12)]);
  const auto frame = *rc::gen::arbitrary<bool>() ? EulerFrame::intrinsic : EulerFrame::extrinsic;
  const auto e = r.to_euler(seq, frame);
  const T half_pi = T(EIGEN_PI) / 2;
  if (seq.is_proper()) {
    RC_ASSERT(e.angles(1) >= T(0));
    RC_ASSERT(e.angles(1) <= T(EIGEN_PI));
  } else {
    RC_ASSERT(e.angles(1) >= -half_pi);
    RC_ASSERT(e.angles(1) <= half_pi);
  }
  RC_ASSERT(std::abs(e.angles(0)) <= T(EIGEN_PI));
  RC_ASSERT(std::abs(e.angles(2)) <= T(EIGEN_PI));
  if (e.third_zeroed) RC_ASSERT(e.angles(2) == T(0));
  RC_ASSERT(e.gimbal_lock == (e.lock_distance <= quatframe::gimbal_lock_tolerance<T>()));
  const auto back = FrameRotation<B, A, T>::from_euler(e.angles, seq, frame);
  RC_ASSERT(same_rotation(back.quaternion(), r.quaternion(), 16 * eps<T>()));
}

template <typename T>
void check_composition() {
  const auto B_from_A = random_rotation<T>();
  const auto C_from_B = FrameRotation<C, B, T>::from_unit_quaternion_unchecked(random_rotation<T>().quaternion());
  const auto G_from_C = FrameRotation<G, C, T>::from_unit_quaternion_unchecked(random_rotation<T>().quaternion());
  // associativity
  const auto left = (G_from_C * C_from_B) * B_from_A;
  const auto right = G_from_C * (C_from_B * B_from_A);
  RC_ASSERT(same_rotation(left.quaternion(), right.quaternion(), 8 * eps<T>()));
  // matrices compose the same way
  RC_ASSERT(((C_from_B * B_from_A).matrix() - C_from_B.matrix() * B_from_A.matrix()).cwiseAbs().maxCoeff() <=
            16 * eps<T>());
  // inverse
  RC_ASSERT(same_rotation((B_from_A.inverse() * B_from_A).quaternion(), quatframe::Quaternion<T>(), 4 * eps<T>()));
  RC_ASSERT((B_from_A.inverse().matrix() - B_from_A.matrix().transpose()).cwiseAbs().maxCoeff() <= 4 * eps<T>());
}

template <typename T>
void check_transforms_agree() {
  const auto r = random_rotation<T>();
  const int cx = *rc::gen::inRange(-1000, 1001);
  const int cy = *rc::gen::inRange(-1000, 1001);
  const int cz = *rc::gen::inRange(-1000, 1001);
  const quatframe::Vector3<T> v(T(cx) / 100, T(cy) / 100, T(cz) / 100);
  const quatframe::Vector3<T> by_q = r * v;
  const quatframe::Vector3<T> by_m = r.matrix() * v;
  const quatframe::Quaternion<T> q = r.quaternion();
  const quatframe::Vector3<T> by_sandwich = (q * quatframe::Quaternion<T>::pure(v) * q.conjugate()).vec();
  const T scale = std::max(T(1), v.norm());
  RC_ASSERT((by_q - by_m).norm() <= 16 * eps<T>() * scale);
  RC_ASSERT((by_q - by_sandwich).norm() <= 16 * eps<T>() * scale);
  RC_ASSERT(std::abs(by_q.norm() - v.norm()) <= 16 * eps<T>() * scale);
}

template <typename T>
void check_relative_rotation() {
  // Attitudes of bodies A and B in G; B must equal A turned by the relative axis–angle.
  const auto G_from_A = FrameRotation<G, A, T>::from_unit_quaternion_unchecked(random_rotation<T>().quaternion());
  const auto G_from_B = FrameRotation<G, B, T>::from_unit_quaternion_unchecked(random_rotation<T>().quaternion());
  const auto rel = quatframe::relative_rotation(G_from_A, G_from_B);
  const auto B_from_A = G_from_B.inverse() * G_from_A;
  const auto rebuilt = FrameRotation<B, A, T>::from_axis_angle(rel.axis_in_first, rel.angle);
  RC_ASSERT(same_rotation(rebuilt.quaternion(), B_from_A.quaternion(), 16 * eps<T>()));
  // The two axes are the same direction, written in G and in A (compared as θ·axis: the axis
  // of a near-identity turn is ill-conditioned, its rotation vector is not).
  RC_ASSERT((G_from_A * rel.axis_in_first - rel.axis_in_global).norm() * rel.angle <= 16 * eps<T>());
  RC_ASSERT(std::abs(rel.axis_in_first.norm() - T(1)) <= 4 * eps<T>());
}

template <typename T>
void check_rodrigues_round_trips() {
  const auto r = random_rotation<T>();
  const auto q = r.quaternion();
  const quatframe::Vector3<T> p = r.to_mrp();
  RC_ASSERT(p.norm() <= T(1) + 4 * eps<T>());
  RC_ASSERT(same_rotation(FrameRotation<B, A, T>::from_mrp(p).quaternion(), q, 8 * eps<T>()));
  // Every path between rotation vector and MRP agrees: tan(θ/4)·n from θ·n.
  const quatframe::Vector3<T> rv = r.to_rotation_vector();
  const T theta = rv.norm();
  if (theta > T(1e-3)) {
    const quatframe::Vector3<T> p_from_rv = (std::tan(theta / 4) / theta) * rv;
    RC_ASSERT((p_from_rv - p).norm() <= 16 * eps<T>());
  }
  if (std::abs(canonical(q).w()) > T(1e-3)) {
    const quatframe::Vector3<T> g = r.to_gibbs();
    RC_ASSERT(same_rotation(FrameRotation<B, A, T>::from_gibbs(g).quaternion(), q, 16 * eps<T>() * (1 + g.norm())));
    // Gibbs and MRP: g = 2p / (1 − ‖p‖²)
    RC_ASSERT((g - (T(2) / (T(1) - p.squaredNorm())) * p).norm() <= 64 * eps<T>() * (1 + g.squaredNorm()));
  }
}

template <typename T>
void check_convention_round_trips() {
  const auto q = random_rotation<T>().quaternion();
  RC_ASSERT(quatframe::from_scalar_last(quatframe::to_scalar_last(q)) == q);
  RC_ASSERT(quatframe::from_jpl(quatframe::to_jpl(q)) == q);
  RC_ASSERT(quatframe::from_scipy_quat(quatframe::to_scipy_quat(q)) == q);
  RC_ASSERT(quatframe::from_eigen(quatframe::to_eigen(q)) == q);
  RC_ASSERT(quatframe::frame_from_active(quatframe::active_from_frame(q)) == q);
  // Eigen's matrix of the active quaternion is the transpose of ^A_B M.
  const quatframe::Matrix3<T> eigen_active = quatframe::to_eigen(quatframe::active_from_frame(q)).toRotationMatrix();
  RC_ASSERT((eigen_active.transpose() - quatframe::matrix_from_quaternion(q)).cwiseAbs().maxCoeff() <= 8 * eps<T>());
  // Eigen's AngleAxis of the same axis–angle is the active quaternion.
  const auto aa = quatframe::axis_angle_from_quaternion(q);
  const Eigen::Quaternion<T> from_aa(quatframe::to_eigen(aa));
  RC_ASSERT(same_rotation(quatframe::from_eigen(from_aa), quatframe::active_from_frame(q), 8 * eps<T>()));
}

template <typename T>
void check_distance() {
  const auto a = random_rotation<T>();
  const auto b = FrameRotation<B, A, T>::from_unit_quaternion_unchecked(random_rotation<T>().quaternion());
  const T d = quatframe::angular_distance(a, b);
  RC_ASSERT(d >= T(0));
  RC_ASSERT(d <= T(EIGEN_PI));
  RC_ASSERT(std::abs(d - quatframe::angular_distance(b, a)) <= 4 * eps<T>());
  // the angle of the relative turn a⁻¹ b
  RC_ASSERT(std::abs(d - (a.inverse() * b).to_axis_angle().angle) <= 16 * eps<T>());
  RC_ASSERT(quatframe::is_approx(a, a, 4 * eps<T>()));
}

RC_GTEST_PROP(PropertiesDouble, RodriguesRoundTrips, ()) { check_rodrigues_round_trips<double>(); }
RC_GTEST_PROP(PropertiesFloat, RodriguesRoundTrips, ()) { check_rodrigues_round_trips<float>(); }
RC_GTEST_PROP(PropertiesDouble, ConventionRoundTrips, ()) { check_convention_round_trips<double>(); }
RC_GTEST_PROP(PropertiesFloat, ConventionRoundTrips, ()) { check_convention_round_trips<float>(); }
RC_GTEST_PROP(PropertiesDouble, Distance, ()) { check_distance<double>(); }
RC_GTEST_PROP(PropertiesFloat, Distance, ()) { check_distance<float>(); }
RC_GTEST_PROP(PropertiesDouble, MatrixRoundTrip, ()) { check_matrix_round_trip<double>(); }
RC_GTEST_PROP(PropertiesFloat, MatrixRoundTrip, ()) { check_matrix_round_trip<float>(); }
RC_GTEST_PROP(PropertiesDouble, AxisAngleAndRotationVectorRoundTrip, ()) {
  check_axis_angle_and_rotvec_round_trip<double>();
}
RC_GTEST_PROP(PropertiesFloat, AxisAngleAndRotationVectorRoundTrip, ()) {
  check_axis_angle_and_rotvec_round_trip<float>();
}
RC_GTEST_PROP(PropertiesDouble, EulerRoundTrip, ()) { check_euler_round_trip<double>(); }
RC_GTEST_PROP(PropertiesFloat, EulerRoundTrip, ()) { check_euler_round_trip<float>(); }
RC_GTEST_PROP(PropertiesDouble, Composition, ()) { check_composition<double>(); }
RC_GTEST_PROP(PropertiesFloat, Composition, ()) { check_composition<float>(); }
RC_GTEST_PROP(PropertiesDouble, TransformsAgree, ()) { check_transforms_agree<double>(); }
RC_GTEST_PROP(PropertiesFloat, TransformsAgree, ()) { check_transforms_agree<float>(); }
RC_GTEST_PROP(PropertiesDouble, RelativeRotation, ()) { check_relative_rotation<double>(); }
RC_GTEST_PROP(PropertiesFloat, RelativeRotation, ()) { check_relative_rotation<float>(); }

}  // namespace

// Every member of the public templates compiles for both scalars (explicit instantiation).
template class quatframe::Quaternion<float>;
template class quatframe::Quaternion<double>;
template class quatframe::FrameRotation<B, A, float>;
template class quatframe::FrameRotation<B, A, double>;
