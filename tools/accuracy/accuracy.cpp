// quatframe accuracy report: the worst error of each double conversion and operation against the
// same computation in long double (64-bit significand, 11 more bits than double) on the same
// inputs, over random inputs and at the singular places. Errors are in ε = 2⁻⁵² (2.2e-16):
// "abs" is the largest coefficient or angle error divided by ε (coefficients of unit quaternions
// and matrices have scale 1), "rel" is relative to the reference's size, divided by ε.
//
//   accuracy [--samples N] [--markdown FILE] [--check]
//
// --check exits 1 when a case exceeds its bound: the regression test runs it (tests/CMakeLists).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <quatframe/quatframe.hpp>

namespace {

using namespace quatframe;
using LD = long double;
using Qd = Quaternion<double>;
using Ql = Quaternion<LD>;
using Vd = Vector3<double>;
using Vl = Vector3<LD>;
constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kPi = std::acos(-1.0);

std::mt19937_64 rng(20261214);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
Qd random_unit() { return random_rotation<double>(rng).normalized(); }
Vd random_axis() {
  std::normal_distribution<double> n;
  return Vd(n(rng), n(rng), n(rng)).normalized();
}
/// log-uniform in [lo, hi]
double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

Ql wide(const Qd& q) { return q.cast<LD>(); }
Vl wide(const Vd& v) { return v.cast<LD>(); }

template <typename A, typename B>
double abs_error(const Eigen::MatrixBase<A>& got, const Eigen::MatrixBase<B>& ref) {
  return static_cast<double>((got.template cast<LD>() - ref).cwiseAbs().maxCoeff()) / kEps;
}
double quat_error(const Qd& got, const Ql& ref) {  // sign-free
  return std::min(abs_error(got.wxyz(), ref.wxyz()), abs_error(got.wxyz(), Vector4<LD>(-ref.wxyz())));
}
template <typename A, typename B>
double rel_error(const Eigen::MatrixBase<A>& got, const Eigen::MatrixBase<B>& ref) {
  const LD size = ref.cwiseAbs().maxCoeff();
  if (size == 0) return abs_error(got, ref);
  return static_cast<double>((got.template cast<LD>() - ref).cwiseAbs().maxCoeff() / size) / kEps;
}
double angle_error(double got, LD ref) {  // modulo 2π
  LD d = std::fmod(static_cast<LD>(got) - ref, 2 * static_cast<LD>(EIGEN_PI));
  if (d > static_cast<LD>(EIGEN_PI)) d -= 2 * static_cast<LD>(EIGEN_PI);
  if (d < -static_cast<LD>(EIGEN_PI)) d += 2 * static_cast<LD>(EIGEN_PI);
  return static_cast<double>(std::abs(d)) / kEps;
}

/// ^A_B M of Euler angles in long double, as products of elementary matrices (as KDL and a user's
/// own code build one): its small entries near a lock keep their relative precision.
Eigen::Matrix<LD, 3, 3> elementary_product_A_B(const Vl& a, EulerSequence s, EulerFrame f) {
  const auto elementary = [](int axis, LD t) {
    const LD c = std::cos(t), sn = std::sin(t);
    Eigen::Matrix<LD, 3, 3> m;
    if (axis == 0) m << 1, 0, 0, 0, c, -sn, 0, sn, c;
    if (axis == 1) m << c, 0, sn, 0, 1, 0, -sn, 0, c;
    if (axis == 2) m << c, -sn, 0, sn, c, 0, 0, 0, 1;
    return m;
  };
  const auto r1 = elementary(s.axis(0), a(0)), r2 = elementary(s.axis(1), a(1)), r3 = elementary(s.axis(2), a(2));
  const Eigen::Matrix<LD, 3, 3> B_A = f == EulerFrame::intrinsic ? (r1 * r2 * r3).eval() : (r3 * r2 * r1).eval();
  return B_A.transpose();
}

struct Case {
  std::string name;
  std::string unit;  // "abs" or "rel" or "rebuild"
  double bound;
  std::function<double()> sample;  // one random input: its error
  std::string note;
};

const char* const kSequences[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"Hamilton product", "abs", 4,
               [] {
                 const Qd a = random_unit(), b = random_unit();
                 return abs_error((a * b).wxyz(), (wide(a) * wide(b)).wxyz());
               },
               ""});
  c.push_back({"transform a vector q ⊗ v ⊗ q*", "abs", 6,
               [] {
                 const Qd q = random_unit();
                 const Vd v = random_axis();
                 return abs_error(transform(q, v), transform(wide(q), wide(v)));
               },
               "unit v"});
  c.push_back({"quaternion → matrix", "abs", 4,
               [] {
                 const Qd q = random_unit();
                 return abs_error(matrix_from_quaternion(q), matrix_from_quaternion(wide(q)));
               },
               ""});
  auto matrix_case = [](double angle) {
    const Qd q = quaternion_from_axis_angle(random_axis(), angle);
    const Matrix3<double> m = matrix_from_quaternion(q);
    return quat_error(quaternion_from_matrix(m), quaternion_from_matrix(Matrix3<LD>(m.cast<LD>())));
  };
  c.push_back({"matrix → quaternion, random", "abs", 4, [=] { return matrix_case(uniform(0, kPi)); }, ""});
  c.push_back({"matrix → quaternion, near 180° (π − δ, δ in [1e-12, 1e-3])", "abs", 4,
               [=] { return matrix_case(kPi - log_uniform(1e-12, 1e-3)); }, "Shepperd's largest-component branch"});
  c.push_back({"matrix → quaternion, near 0 (1e-12 to 1e-3 rad)", "abs", 4,
               [=] { return matrix_case(log_uniform(1e-12, 1e-3)); }, ""});
  c.push_back({"axis–angle → quaternion", "abs", 4,
               [] {
                 const Vd n = random_axis();
                 const double a = uniform(-kPi, kPi);
                 return abs_error(quaternion_from_axis_angle(n, a).wxyz(),
                                  quaternion_from_axis_angle(wide(n), static_cast<LD>(a)).wxyz());
               },
               ""});
  c.push_back({"quaternion → axis–angle (angle)", "abs", 4,
               [] {
                 const Qd q = random_unit();
                 return angle_error(axis_angle_from_quaternion(q).angle, axis_angle_from_quaternion(wide(q)).angle);
               },
               ""});
  c.push_back({"rotation vector → quaternion, tiny (1e-12 to 1e-6 rad)", "rel", 4,
               [] {
                 const Vd r = log_uniform(1e-12, 1e-6) * random_axis();
                 return rel_error(quaternion_from_rotation_vector(r).vec(),
                                  quaternion_from_rotation_vector(wide(r)).vec());
               },
               "relative to the vector part"});
  c.push_back({"quaternion → rotation vector, tiny (1e-12 to 1e-6 rad)", "rel", 4,
               [] {
                 const Qd q = quaternion_from_rotation_vector(Vd(log_uniform(1e-12, 1e-6) * random_axis()));
                 return rel_error(rotation_vector_from_quaternion(q), rotation_vector_from_quaternion(wide(q)));
               },
               ""});
  c.push_back({"quaternion → rotation vector, near π (π − δ, δ in [1e-9, 1e-3])", "rel", 4,
               [] {
                 const Qd q = quaternion_from_axis_angle(random_axis(), kPi - log_uniform(1e-9, 1e-3));
                 return rel_error(rotation_vector_from_quaternion(q), rotation_vector_from_quaternion(wide(q)));
               },
               ""});
  c.push_back({"quaternion → MRP", "rel", 4,
               [] {
                 const Qd q = random_unit();
                 return rel_error(mrp_from_quaternion(q), mrp_from_quaternion(wide(q)));
               },
               ""});
  c.push_back({"quaternion → Gibbs vector (abs(w) ≥ 1e-3)", "rel", 4,
               [] {
                 Qd q = random_unit();
                 while (std::abs(q.w()) < 1e-3) q = random_unit();
                 return rel_error(gibbs_from_quaternion(q), gibbs_from_quaternion(wide(q)));
               },
               ""});
  for (const char* s : kSequences) {
    for (const bool intrinsic : {true, false}) {
      const EulerSequence seq = EulerSequence::parse(s);
      const EulerFrame f = intrinsic ? EulerFrame::intrinsic : EulerFrame::extrinsic;
      const std::string label = std::string(s) + (intrinsic ? " intrinsic" : " extrinsic");
      c.push_back({"quaternion → Euler " + label + ", random", "abs", 8,
                   [=] {
                     const Qd q = random_unit();
                     const auto e = euler_from_quaternion(q, seq, f);
                     const auto r = euler_from_quaternion(wide(q), seq, f);
                     if (e.third_zeroed != r.third_zeroed) return 1e9;
                     double worst = 0;
                     for (int i = 0; i < 3; ++i) worst = std::max(worst, angle_error(e.angles(i), r.angles(i)));
                     return worst;
                   },
                   ""});
      c.push_back(
          {"quaternion → Euler " + label + ", at and near gimbal lock (δ = 0 or in [1e-15, 1e-5])", "rebuild", 8,
           [=] {
             const double lock =
                 seq.is_proper() ? (uniform(0, 1) < 0.5 ? 0.0 : kPi) : (uniform(0, 1) < 0.5 ? -kPi / 2 : kPi / 2);
             const double delta = uniform(0, 1) < 0.2 ? 0.0 : log_uniform(1e-15, 1e-5);  // 0: on the lock
             const double middle = lock >= kPi / 2 ? lock - delta : lock + delta;
             const Vd a(uniform(-kPi, kPi), middle, uniform(-kPi, kPi));
             const Ql exact = quaternion_from_euler(Vl(a.cast<LD>()), seq, f);  // the rotation, in long double
             const Qd q = Qd(static_cast<double>(exact.w()), static_cast<double>(exact.x()),
                             static_cast<double>(exact.y()), static_cast<double>(exact.z()));
             const auto e = euler_from_quaternion(q, seq, f);
             // the angles returned must rebuild the input rotation
             return static_cast<double>(
                        angular_distance(quaternion_from_euler(Vl(e.angles.cast<LD>()), seq, f), wide(q))) /
                    kEps;
           },
           "geodesic distance of the rebuilt rotation, in ε rad; the angles themselves are ill-conditioned there"});
    }
  }
  c.push_back({"quaternion → Euler, batch of 8 (euler_from_quaternions: SLEEF's atan2), all 24 flavours", "abs", 8,
               [] {
                 const EulerSequence seq = EulerSequence::parse(kSequences[static_cast<std::size_t>(uniform(0, 12))]);
                 const EulerFrame f = uniform(0, 1) < 0.5 ? EulerFrame::intrinsic : EulerFrame::extrinsic;
                 double q8[32], a8[24];
                 for (int k = 0; k < 8; ++k) {
                   const Qd q = random_unit();
                   for (int m = 0; m < 4; ++m) q8[4 * k + m] = q.wxyz()(m);
                 }
                 euler_from_quaternions(q8, a8, 8, seq, f);
                 double worst = 0;
                 for (int k = 0; k < 8; ++k) {
                   const auto r =
                       euler_from_quaternion(wide(Qd(q8[4 * k], q8[4 * k + 1], q8[4 * k + 2], q8[4 * k + 3])), seq, f);
                   for (int i = 0; i < 3; ++i) worst = std::max(worst, angle_error(a8[3 * k + i], r.angles(i)));
                 }
                 return worst;
               },
               "eight conversions per sample, the worst of them"});
  // Matrix → Euler: the input is the long double elementary product rounded to double, the
  // reference the exact angles it was made of (long double).
  const auto matrix_euler_case = [](bool near_lock) {
    const EulerSequence seq = EulerSequence::parse(kSequences[static_cast<std::size_t>(uniform(0, 12))]);
    const EulerFrame f = uniform(0, 1) < 0.5 ? EulerFrame::intrinsic : EulerFrame::extrinsic;
    double middle = seq.is_proper() ? uniform(0, kPi) : uniform(-kPi / 2, kPi / 2);
    if (near_lock) {
      const double lock =
          seq.is_proper() ? (uniform(0, 1) < 0.5 ? 0.0 : kPi) : (uniform(0, 1) < 0.5 ? -kPi / 2 : kPi / 2);
      const double delta = log_uniform(1e-12, 1e-3);
      middle = lock > 0 ? lock - delta : lock + delta;
    }
    const Vd a(uniform(-kPi, kPi), middle, uniform(-kPi, kPi));
    const Matrix3<double> m = elementary_product_A_B(a.cast<LD>(), seq, f).cast<double>();
    const auto e = euler_from_matrix(m, seq, f);
    if (e.third_zeroed) return 1e9;
    double worst = 0;
    for (int i = 0; i < 3; ++i) worst = std::max(worst, angle_error(e.angles(i), static_cast<LD>(a(i))));
    return worst;
  };
  c.push_back({"matrix → Euler (all 24 flavours), random", "abs", 8, [=] { return matrix_euler_case(false); },
               "the matrix: exact elementary product rounded to double; reference: its angles"});
  c.push_back({"matrix → Euler (all 24 flavours), near gimbal lock (δ in [1e-12, 1e-3])", "abs", 8,
               [=] { return matrix_euler_case(true); },
               "read from the entries: the angles themselves, to the matrix's precision (KDL's cases)"});
  // Matrix → Euler of matrices with ε-level noise, near and at the lock: what is measured is the
  // rebuild, the largest entry of (the elementary product of the returned angles, in long double) −
  // (the given matrix), in ε. The old reading of both outer angles from their own product entries
  // (noise there) rebuilt such matrices with errors up to 0.98 (4e15 ε).
  const auto matrix_euler_rebuild_case = [](int noise) {
    const EulerSequence seq = EulerSequence::parse(kSequences[static_cast<std::size_t>(uniform(0, 12))]);
    const EulerFrame f = uniform(0, 1) < 0.5 ? EulerFrame::intrinsic : EulerFrame::extrinsic;
    const double lock =
        seq.is_proper() ? (uniform(0, 1) < 0.5 ? 0.0 : kPi) : (uniform(0, 1) < 0.5 ? -kPi / 2 : kPi / 2);
    const double delta = uniform(0, 1) < 0.2 ? 0.0 : log_uniform(1e-18, 1e-2);
    const double middle = lock > 0 ? lock - delta : lock + delta;
    const Vd a(uniform(-kPi, kPi), middle, uniform(-kPi, kPi));
    // Through a quaternion (sums of products: the small entries carry absolute noise ≈ ε).
    Matrix3<double> m = matrix_from_euler(a, seq, f);
    for (int i = 0; i < 9 && noise > 0; ++i) {
      m(i) += static_cast<double>(static_cast<int>(uniform(-noise, noise + 1))) * kEps * 0.5;
    }
    const auto e = euler_from_matrix(m, seq, f);
    return static_cast<double>(
               (elementary_product_A_B(Vl(e.angles.cast<LD>()), seq, f) - m.cast<LD>()).cwiseAbs().maxCoeff()) /
           kEps;
  };
  c.push_back({"matrix → Euler (all 24 flavours), from a quaternion, at and near lock (δ = 0 or in [1e-18, 1e-2])",
               "rebuild", 8, [=] { return matrix_euler_rebuild_case(0); },
               "largest entry of the rebuilt − given matrix, in ε; the given matrix is itself orthonormal only to a few ε"});
  c.push_back({"matrix → Euler (all 24 flavours), entries also moved by up to ±2ε, at and near lock", "rebuild", 12,
               [=] { return matrix_euler_rebuild_case(4); },
               "largest entry of the rebuilt − given matrix, in ε; not re-orthonormalised (the input is up to ≈ 4ε off SO(3))"});
  c.push_back({"matrix → Euler, KDL's frames test (10°, 20°, 30°): RPY, EulerZYX, EulerZYZ", "abs", 4,
               [] {
                 // KDL's RPY(a, b, c) = R_z(c) R_y(b) R_x(a) is extrinsic xyz; EulerZYX, EulerZYZ intrinsic.
                 const Vd a(10 * kPi / 180, 20 * kPi / 180, 30 * kPi / 180);
                 double worst = 0;
                 for (const auto& [name, f] : {std::pair("xyz", EulerFrame::extrinsic), std::pair("zyx", EulerFrame::intrinsic),
                                               std::pair("zyz", EulerFrame::intrinsic)}) {
                   const EulerSequence seq = EulerSequence::parse(name);
                   const Vl al = a.cast<LD>();
                   const auto e = euler_from_matrix(Matrix3<double>(elementary_product_A_B(al, seq, f).cast<double>()), seq, f);
                   for (int i = 0; i < 3; ++i) worst = std::max(worst, angle_error(e.angles(i), al(i)));
                 }
                 return worst;
               },
               "the angles of the matrix built from them (rounded to double), against the angles"});
  c.push_back({"Euler → quaternion (all 24 flavours)", "abs", 4,
               [] {
                 const EulerSequence seq = EulerSequence::parse(kSequences[static_cast<std::size_t>(uniform(0, 12))]);
                 const EulerFrame f = uniform(0, 1) < 0.5 ? EulerFrame::intrinsic : EulerFrame::extrinsic;
                 const Vd a(uniform(-kPi, kPi), uniform(-kPi, kPi), uniform(-kPi, kPi));
                 return abs_error(quaternion_from_euler(a, seq, f).wxyz(),
                                  quaternion_from_euler(Vl(a.cast<LD>()), seq, f).wxyz());
               },
               ""});
  c.push_back({"slerp, random", "abs", 8,
               [] {
                 const Qd a = random_unit(), b = random_unit();
                 const double s = uniform(0, 1);
                 return abs_error(slerp(a, b, s).wxyz(), slerp(wide(a), wide(b), static_cast<LD>(s)).wxyz());
               },
               ""});
  c.push_back({"slerp, nearly equal (1e-12 to 1e-6 rad apart)", "abs", 4,
               [] {
                 const Qd a = random_unit();
                 const Qd b = a * quaternion_from_rotation_vector(Vd(log_uniform(1e-12, 1e-6) * random_axis()));
                 const double s = uniform(0, 1);
                 return abs_error(slerp(a, b, s).wxyz(), slerp(wide(a), wide(b), static_cast<LD>(s)).wxyz());
               },
               ""});
  c.push_back({"slerp, nearly opposite (π − 1e-6 to π rad apart)", "abs", 8,
               [] {
                 const Qd a = random_unit();
                 const Qd b = a * quaternion_from_rotation_vector(Vd((kPi - log_uniform(1e-12, 1e-6)) * random_axis()));
                 const double s = uniform(0, 1);
                 return quat_error(slerp(a, b, s), slerp(wide(a), wide(b), static_cast<LD>(s)));
               },
               ""});
  c.push_back({"slerp, extrapolating (s in ±[1, 1e12], log-uniform): ‖result‖ − 1", "abs", 4,
               [] {
                 const Qd a = random_unit(), b = random_unit();
                 const double s = (uniform(0, 1) < 0.5 ? -1 : 1) * log_uniform(1, 1e12);
                 return static_cast<double>(std::abs(wide(slerp(a, b, s)).norm() - 1)) / kEps;
               },
               "the angle s·θ itself is rounded (by ε·s·θ); what is guaranteed is a unit result on the geodesic"});
  c.push_back({"normalise, components scaled by 1e-300 … 1e300 (log-uniform)", "abs", 4,
               [] {
                 const Qd q = random_unit();
                 const double scale = log_uniform(1e-300, 1e300);
                 const Qd big(q.w() * scale, q.x() * scale, q.y() * scale, q.z() * scale);
                 // the reference: the same scaled values normalised in long double (whose range is wider)
                 const Ql wq = wide(big);
                 const LD n = std::sqrt(wq.squared_norm());
                 return abs_error(big.normalized().wxyz(), Vector4<LD>(wq.wxyz() / n));
               },
               "the sum of squares over- or underflows a double beyond ≈ 1e±154: then scaled by the largest component"});
  c.push_back({"non-unit quaternion inside the tolerance → frame rotation", "abs", 4,
               [] {
                 const Qd q = random_unit() * (1 + uniform(-0.99e-6, 0.99e-6));
                 struct A {};
                 struct B {};
                 const auto r = FrameRotation<B, A>::from_quaternion(q);
                 return abs_error(r.quaternion().wxyz(), wide(q).normalized().wxyz());
               },
               ""});
  c.push_back({"quaternion log (unit)", "abs", 8,
               [] {
                 const Qd q = random_unit();
                 return abs_error(log(q).wxyz(), log(wide(q)).wxyz());
               },
               "its vector part is up to π/2 long (ulp 2 ε there): the bound of the angle outputs"});
  c.push_back({"geodesic distance, tiny (1e-12 to 1e-6 rad)", "abs", 4,
               [] {
                 const Qd a = random_unit();
                 const Qd b = a * quaternion_from_rotation_vector(Vd(log_uniform(1e-12, 1e-6) * random_axis()));
                 const LD ref = angular_distance(wide(a), wide(b));
                 return static_cast<double>(std::abs(static_cast<LD>(angular_distance(a, b)) - ref)) / kEps;
               },
               "absolute: forming a⁻¹ ⊗ b of two double inputs costs ε; 2·acos(a·b) would lose √ε"});
  c.push_back({"geodesic distance, random", "abs", 4,
               [] {
                 const Qd a = random_unit(), b = random_unit();
                 return angle_error(angular_distance(a, b), angular_distance(wide(a), wide(b)));
               },
               ""});
  // ---- SE(3), dual quaternions, the nearest rotation, Davenport angles, powers ----
  const auto random_twist = [](double max_angle, double min_angle) {
    const double angle = min_angle > 0 ? log_uniform(min_angle, max_angle) : uniform(0, max_angle);
    return se3::twist<double>(Vd(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), Vd(angle * random_axis()));
  };
  c.push_back({"SE(3) Exp, random (‖φ‖ < π, ‖ρ‖ ≤ √3)", "abs", 8,
               [=] {
                 const se3::Vector6<double> xi = random_twist(kPi, 0);
                 return abs_error(se3::exp(xi).matrix(), se3::exp(se3::Vector6<LD>(xi.cast<LD>())).matrix());
               },
               "the 4×4 matrix"});
  c.push_back({"SE(3) Exp, tiny (‖φ‖ 1e-12 to 1e-6 rad)", "abs", 4,
               [=] {
                 const se3::Vector6<double> xi = random_twist(1e-6, 1e-12);
                 return abs_error(se3::exp(xi).matrix(), se3::exp(se3::Vector6<LD>(xi.cast<LD>())).matrix());
               },
               "series branch"});
  c.push_back({"SE(3) Log, random (‖φ‖ < π − 1e-3)", "abs", 8,
               [=] {
                 const RigidTransform<double> x = se3::exp(random_twist(kPi - 1e-3, 0));
                 const RigidTransform<LD> xl{wide(x.rotation), wide(x.translation)};
                 return abs_error(se3::log(x), se3::log(xl));
               },
               "the twist (ρ, φ) of a double transform"});
  c.push_back({"SE(3) right Jacobian, random", "abs", 8,
               [=] {
                 const se3::Vector6<double> xi = random_twist(kPi, 0);
                 return abs_error(se3::right_jacobian(xi), se3::right_jacobian(se3::Vector6<LD>(xi.cast<LD>())));
               },
               "6×6, entries up to ~2"});
  c.push_back({"dual quaternion ScLERP, random", "abs", 12,
               [=] {
                 const RigidTransform<double> x0 = se3::exp(random_twist(kPi, 0));
                 const RigidTransform<double> x1 = se3::exp(random_twist(kPi, 0));
                 const double s = uniform(0, 1);
                 const auto d = rigid_transform_from(sclerp(dual_quaternion_from(x0), dual_quaternion_from(x1), s));
                 const RigidTransform<LD> l0{wide(x0.rotation), wide(x0.translation)};
                 const RigidTransform<LD> l1{wide(x1.rotation), wide(x1.translation)};
                 const auto dl = rigid_transform_from(
                     sclerp(dual_quaternion_from(l0), dual_quaternion_from(l1), static_cast<LD>(s)));
                 return abs_error(d.matrix(), dl.matrix());
               },
               "the interpolated 4×4 matrix"});
  c.push_back({"nearest rotation of a random matrix (det > 0.05)", "abs", 8,
               [] {
                 Matrix3<double> m;
                 do {
                   for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = uniform(-1, 1);
                 } while (m.determinant() < 0.05);
                 return quat_error(nearest_rotation(m).rotation, nearest_rotation(Matrix3<LD>(m.cast<LD>())).rotation);
               },
               "JacobiSVD; the polar factor's condition grows as det → 0"});
  const auto davenport_axes = [](double lambda) {
    return std::array<Vd, 3>{Vd(1, 0, 0), Vd(0, 1, 0), Vd(std::cos(lambda), 0, -std::sin(lambda))};
  };
  c.push_back({"Davenport angles → quaternion (axes e1, e2, λ-turned e1)", "abs", 4,
               [=] {
                 const auto ax = davenport_axes(uniform(0, kPi));
                 const std::array<Vl, 3> axl = {wide(ax[0]), wide(ax[1]), wide(ax[2])};
                 const Vd a(uniform(-kPi, kPi), uniform(-kPi, kPi), uniform(-kPi, kPi));
                 const EulerFrame f = uniform(0, 1) < 0.5 ? EulerFrame::intrinsic : EulerFrame::extrinsic;
                 return quat_error(quaternion_from_davenport(ax, a, f), quaternion_from_davenport(axl, wide(a), f));
               },
               ""});
  const auto davenport_case = [=](bool rebuild) {
    const auto ax = davenport_axes(uniform(0, kPi));
    const std::array<Vl, 3> axl = {wide(ax[0]), wide(ax[1]), wide(ax[2])};
    const EulerFrame f = uniform(0, 1) < 0.5 ? EulerFrame::intrinsic : EulerFrame::extrinsic;
    const Qd q = random_unit();
    const auto got = davenport_from_quaternion(ax, q, f);
    if (rebuild) {  // the geodesic distance of the rebuilt rotation, in ε rad
      const Ql back = quaternion_from_davenport(axl, Vl(got.angles.cast<LD>()), f);
      return static_cast<double>(angular_distance(back, wide(q))) / kEps;
    }
    const auto ref = davenport_from_quaternion(axl, wide(q), f);
    if (ref.lock_distance < 0.1L) return 0.0;  // ill-conditioned near the lock: see the rebuild row
    double worst = 0;
    for (int i = 0; i < 3; ++i) worst = std::max(worst, angle_error(got.angles(i), ref.angles(i)));
    return worst;
  };
  c.push_back({"quaternion → Davenport angles, random (lock distance ≥ 0.1)", "abs", 12,
               [=] { return davenport_case(false); },
               "the turn by λ about the middle axis is rounded, and the outer angles carry it ÷ lock distance"});
  c.push_back({"quaternion → Davenport angles, any (random)", "rebuild", 8, [=] { return davenport_case(true); },
               "geodesic distance of the rebuilt rotation, in ε rad"});
  c.push_back({"power q^t, random (t in [−2, 2])", "abs", 8,
               [] {
                 const Qd q = random_unit();
                 const double t = uniform(-2, 2);
                 return quat_error(power(q, t), power(wide(q), static_cast<LD>(t)));
               },
               ""});
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  long samples = 20000;
  const char* markdown = nullptr;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
      samples = std::atol(argv[++i]);
    } else if (std::strcmp(argv[i], "--markdown") == 0 && i + 1 < argc) {
      markdown = argv[++i];
    } else if (std::strcmp(argv[i], "--check") == 0) {
      check = true;
    } else {
      std::fprintf(stderr, "usage: accuracy [--samples N] [--markdown FILE] [--check]\n");
      return 2;
    }
  }
  std::string table = "| case | measure | worst error (ε) | bound (ε) | note |\n|---|---|---|---|---|\n";
  int failed = 0;
  for (const Case& c : cases()) {
    double worst = 0;
    for (long i = 0; i < samples; ++i) worst = std::max(worst, c.sample());
    const bool ok = worst <= c.bound;
    failed += ok ? 0 : 1;
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %s | %.2f | %.0f | %s%s |\n", c.name.c_str(), c.unit.c_str(), worst, c.bound,
                  ok ? "" : "**over the bound** ", c.note.c_str());
    table += row;
    std::printf("%-80s %-8s worst %8.2f ε  bound %3.0f %s\n", c.name.c_str(), c.unit.c_str(), worst, c.bound,
                ok ? "" : "OVER");
  }
  if (markdown != nullptr) {
    std::FILE* f = std::fopen(markdown, "w");
    if (f == nullptr) {
      std::fprintf(stderr, "accuracy: cannot write %s\n", markdown);
      return 2;
    }
    std::fprintf(
        f,
        "# quatframe accuracy\n\n"
        "Written by `build/tools/accuracy/accuracy --samples %ld --markdown docs/accuracy.md` (source:\n"
        "`tools/accuracy/accuracy.cpp`). Each case runs the double computation and the same computation in\n"
        "long double (11 more bits) on the same double inputs, over %ld random inputs per case, and reports\n"
        "the worst difference in ε = 2⁻⁵² ≈ 2.2e-16:\n\n"
        "- **abs**: largest coefficient or angle difference / ε (unit quaternions and matrices have scale 1);\n"
        "- **rel**: difference relative to the reference's largest component / ε;\n"
        "- **rebuild**: near a gimbal lock the angles are ill-conditioned (a 1e-15 change of the input moves\n"
        "  the first and third angle by up to 1e-15/δ), so what is measured is whether the returned angles\n"
        "  rebuild the input rotation: the geodesic distance, in ε radians (for matrix → Euler: the largest\n"
        "  entry of rebuilt − given matrix, in ε).\n\n"
        "The test `accuracy.check` runs it with fewer samples and fails when any case exceeds its bound.\n\n%s\n"
        "## What cannot be better, and why\n\n"
        "- Euler angles of a quaternion near a gimbal lock: see *rebuild* above; the quaternion's own rounding\n"
        "  moves the first and third angle by about ε/δ, so no method can return them better, and quatframe\n"
        "  guarantees the rotation instead. From a matrix built from its angles (as KDL builds one) the small\n"
        "  entries near the lock keep their relative precision, and so do the angles read from them: measured\n"
        "  (abs) there. A matrix with absolute noise (through a quaternion, or measured) is as ill-conditioned\n"
        "  as a quaternion; the third angle is read from its product entries and the first after the third's\n"
        "  turn is taken out (the well-conditioned sum or difference near the lock), so the angles rebuild the\n"
        "  matrix to a few ε at any distance from the lock (the two matrix rebuild rows).\n"
        "- Tait–Bryan middle angle near 0: the direct method computes it as 2·atan2(·) − π/2, so its error is\n"
        "  absolute (a few ε rad), not relative: a middle angle of 1e-20 rad comes back as 0 ± 1e-16.\n"
        "- A matrix just inside the orthonormality tolerance: its quaternion is Shepperd's of the given matrix,\n"
        "  which differs from the nearest rotation by O(tolerance); that is a property of the input, not an\n"
        "  error of the conversion, and is not listed.\n",
        samples, samples, table.c_str());
    std::fclose(f);
  }
  if (check && failed > 0) {
    std::fprintf(stderr, "accuracy: %d case(s) over their bound\n", failed);
    return 1;
  }
  return 0;
}
