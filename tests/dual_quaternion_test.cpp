// Dual quaternions: the homomorphism to RigidTransform, GLM's dualquat (an independent
// implementation, Debian libglm-dev) on the same transforms, and ScLERP through the dual-quaternion
// power against se3::sclerp and a screw motion written by hand.
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>
#include <unsupported/Eigen/AutoDiff>

#include <quatframe/dual_quaternion.hpp>
#include <quatframe/quatframe.hpp>

#include "test_helpers.hpp"

namespace {

using qf_test::near_mat;
using quatframe::DualQuaternion;
using quatframe::Quaternion;
using quatframe::RigidTransform;
using LD = long double;
namespace se3 = quatframe::se3;

template <typename T>
std::vector<RigidTransform<T>> transforms() {
  std::mt19937_64 gen(1217);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RigidTransform<T>> out = {
      RigidTransform<T>::identity(),
      {Quaternion<T>(), Eigen::Matrix<T, 3, 1>(1, -2, 3)},
      {Quaternion<T>(0, 1, 0, 0), Eigen::Matrix<T, 3, 1>(0, 0, 5)},
      {Quaternion<T>(T(1), T(1e-9), T(0), T(0)).normalized(), Eigen::Matrix<T, 3, 1>(0.5, 0, 0)}};
  for (int i = 0; i < 30; ++i) {
    const Quaternion<T> q = Quaternion<T>(T(u(gen)), T(u(gen)), T(u(gen)), T(u(gen))).normalized();
    out.push_back({q, Eigen::Matrix<T, 3, 1>(T(3 * u(gen)), T(3 * u(gen)), T(3 * u(gen)))});
  }
  return out;
}

TEST(DualQuaternion, IsAHomomorphismOfRigidTransforms) {
  const auto xs = transforms<double>();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto& x = xs[i];
    const auto& y = xs[(i + 5) % xs.size()];
    const auto dx = quatframe::dual_quaternion_from(x);
    EXPECT_TRUE(near_mat(quatframe::rigid_transform_from(dx).matrix(), x.matrix(), 4e-15));
    EXPECT_NEAR(dx.real.wxyz().dot(dx.dual.wxyz()), 0.0, 1e-15);
    const auto dxy = dx * quatframe::dual_quaternion_from(y);
    EXPECT_TRUE(near_mat(quatframe::rigid_transform_from(dxy).matrix(), (x * y).matrix(), 1e-14));
    EXPECT_TRUE(near_mat(quatframe::rigid_transform_from(dx.conjugate()).matrix(), x.inverse().matrix(), 1e-14));
    const Eigen::Vector3d p(0.3, -2.0, 1.5);
    EXPECT_TRUE(near_mat(quatframe::transform_point(dx, p), x.apply_to_point(p), 1e-14));
  }
}

TEST(DualQuaternion, AgreesWithGlmDualquat) {
  for (const auto& x : transforms<double>()) {
    const glm::dquat q(x.rotation.w(), x.rotation.x(), x.rotation.y(), x.rotation.z());
    const glm::dvec3 t(x.translation.x(), x.translation.y(), x.translation.z());
    const glm::tdualquat<double> g(q, t);
    const auto d = quatframe::dual_quaternion_from(x);
    EXPECT_TRUE(near_mat(d.real.wxyz(), Eigen::Vector4d(g.real.w, g.real.x, g.real.y, g.real.z), 0));
    EXPECT_TRUE(near_mat(d.dual.wxyz(), Eigen::Vector4d(g.dual.w, g.dual.x, g.dual.y, g.dual.z), 1e-15));
    const glm::dvec3 gp = g * glm::dvec3(0.3, -2.0, 1.5);
    EXPECT_TRUE(near_mat(quatframe::transform_point(d, Eigen::Vector3d(0.3, -2.0, 1.5)),
                         Eigen::Vector3d(gp.x, gp.y, gp.z), 1e-14));
  }
}

TEST(DualQuaternion, NormalizedRestoresAUnitDualQuaternion) {
  const auto x = transforms<double>()[7];
  auto d = quatframe::dual_quaternion_from(x);
  d.real = 3.0 * d.real;
  d.dual = Quaternion<double>::from_wxyz(Eigen::Vector4d(3.0 * d.dual.wxyz() + 0.2 * d.real.wxyz()));
  const auto n = quatframe::normalized(d);
  EXPECT_NEAR(n.real.wxyz().norm(), 1.0, 1e-15);
  EXPECT_NEAR(n.real.wxyz().dot(n.dual.wxyz()), 0.0, 1e-15);
  EXPECT_TRUE(near_mat(quatframe::rigid_transform_from(n).matrix(), x.matrix(), 1e-14));
}

TEST(DualQuaternion, ScrewInterpolationIsSe3Sclerp) {
  const auto xs = transforms<LD>();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto& x0 = xs[i];
    const auto& x1 = xs[(i + 11) % xs.size()];
    const auto d0 = quatframe::dual_quaternion_from(x0);
    const auto d1 = quatframe::dual_quaternion_from(x1);
    for (LD s : {0.0L, 0.1L, 0.5L, 0.9L, 1.0L, 2.5L, -1.0L}) {
      const auto got = quatframe::rigid_transform_from(quatframe::sclerp(d0, d1, s));
      EXPECT_TRUE(near_mat(got.matrix(), se3::sclerp(x0, x1, s).matrix(), 1e-15)) << i << " " << s;
    }
  }
}

TEST(DualQuaternion, PowersOfAPureTranslationAndOfTinyTurnsAreExact) {
  const RigidTransform<double> slide{Quaternion<double>(), Eigen::Vector3d(2, -4, 6)};
  const auto half = quatframe::rigid_transform_from(quatframe::power(quatframe::dual_quaternion_from(slide), 0.5));
  EXPECT_TRUE(near_mat(half.translation, Eigen::Vector3d(1, -2, 3), 0));
  EXPECT_TRUE(near_mat(half.rotation.wxyz(), Eigen::Vector4d(1, 0, 0, 0), 0));
  // A turn of 2e-12 rad about z through the point (0, 1, 0) (frame sense), halved.
  const RigidTransform<LD> tiny =
      se3::exp(se3::twist<LD>(Eigen::Matrix<LD, 3, 1>(2e-12L, 0, 0), Eigen::Matrix<LD, 3, 1>(0, 0, 2e-12L)));
  const auto got = quatframe::rigid_transform_from(quatframe::power(quatframe::dual_quaternion_from(tiny), 0.5L));
  const RigidTransform<LD> want =
      se3::exp(se3::twist<LD>(Eigen::Matrix<LD, 3, 1>(1e-12L, 0, 0), Eigen::Matrix<LD, 3, 1>(0, 0, 1e-12L)));
  EXPECT_TRUE(near_mat(got.matrix(), want.matrix(), 1e-30));
}

TEST(DualQuaternion, PowerIsDifferentiableAtTheIdentity) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const AD s(0.5, 1, 0);
  const DualQuaternion<AD> id = DualQuaternion<AD>::identity();
  const auto p = quatframe::power(id, s);
  EXPECT_EQ(p.real.w().value(), 1.0);
  for (const AD& c : {p.real.w(), p.real.x(), p.dual.w(), p.dual.x()}) {
    EXPECT_TRUE(std::isfinite(c.derivatives()(0)));
    EXPECT_EQ(c.derivatives()(0), 0.0);
  }
}

}  // namespace
