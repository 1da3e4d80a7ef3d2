// Symmetry groups, reduction and powers: each group permutes the vertices of its polygon or
// polyhedron (an independent, geometric check), has its order and is closed; reduce against
// hand-worked cases and an exhaustive search; powers against repeated products and axis–angle.
#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <quatframe/quatframe.hpp>
#include <quatframe/symmetry.hpp>

#include "test_helpers.hpp"

namespace {

using qf_test::code_of;
using qf_test::near_mat;
using qf_test::same_rotation;
using quatframe::Quaternion;
using V3 = Eigen::Vector3d;
using Group = std::vector<Quaternion<double>>;

const double pi = 3.141592653589793;
const double golden = (1 + std::sqrt(5.0)) / 2;

/// Every element's matrix maps the point set onto itself (as a set).
::testing::AssertionResult permutes(const Group& g, const std::vector<V3>& points) {
  for (std::size_t e = 0; e < g.size(); ++e) {
    const Eigen::Matrix3d m = quatframe::matrix_from_quaternion(g[e]);
    for (const V3& p : points) {
      const V3 image = m * p;
      const bool hit =
          std::any_of(points.begin(), points.end(), [&](const V3& o) { return (o - image).norm() < 1e-12; });
      if (!hit) return ::testing::AssertionFailure() << "element " << e << " sends " << p.transpose() << " off the set";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult is_group(const Group& g) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    for (std::size_t j = 0; j < g.size(); ++j) {
      const Quaternion<double> p = g[i] * g[j];
      const bool in = std::any_of(g.begin(), g.end(), [&](const Quaternion<double>& f) {
        return std::abs(std::abs(p.wxyz().dot(f.wxyz())) - 1) < 1e-12;
      });
      if (!in) return ::testing::AssertionFailure() << "product " << i << "·" << j << " is not in the group";
      if (i < j && std::abs(std::abs(g[i].wxyz().dot(g[j].wxyz())) - 1) < 1e-12) {
        return ::testing::AssertionFailure() << "elements " << i << " and " << j << " are the same rotation";
      }
    }
  }
  if (!near_mat(g[0].wxyz(), Eigen::Vector4d(1, 0, 0, 0), 0))
    return ::testing::AssertionFailure() << "identity not first";
  return ::testing::AssertionSuccess();
}

std::vector<V3> polygon(int n, const V3& axis, const V3& first, double height) {
  const V3 a = axis.normalized();
  const V3 v = a.cross(first);
  std::vector<V3> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    pts.push_back(std::cos(2 * pi * k / n) * first + std::sin(2 * pi * k / n) * v + height * a);
  }
  return pts;
}

TEST(Symmetry, CyclicAndDihedralGroupsAboutAnyAxis) {
  const V3 axis = V3(1, -2, 2) / 3;
  const V3 two_fold = V3(2, 2, 1) / 3;  // perpendicular to axis
  for (int n : {1, 2, 3, 5, 8}) {
    const Group c = quatframe::cyclic_group(n, axis);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(is_group(c));
    EXPECT_TRUE(permutes(c, polygon(n, axis, two_fold, 0.7)));  // a pyramid: C_n only
    const Group d = quatframe::dihedral_group(n, axis, two_fold);
    ASSERT_EQ(d.size(), static_cast<std::size_t>(2 * n));
    EXPECT_TRUE(is_group(d));
    // A prism with a vertex on the first two-fold axis: n points above, n below.
    std::vector<V3> prism = polygon(n, axis, two_fold, 0.7);
    const std::vector<V3> below = polygon(n, axis, two_fold, -0.7);
    prism.insert(prism.end(), below.begin(), below.end());
    EXPECT_TRUE(permutes(d, prism));
  }
  EXPECT_EQ(code_of([&] { (void)quatframe::dihedral_group(3, axis, V3(1, 0, 0)); }), quatframe::ErrorCode::bad_axes);
  EXPECT_EQ(code_of([&] { (void)quatframe::cyclic_group(0, axis); }), quatframe::ErrorCode::too_few);
  EXPECT_EQ(code_of([&] { (void)quatframe::cyclic_group(3, V3(0, 0, 2)); }), quatframe::ErrorCode::not_unit);
}

TEST(Symmetry, PolyhedralGroupsPermuteTheirPolyhedra) {
  std::vector<V3> tetra = {V3(1, 1, 1), V3(1, -1, -1), V3(-1, 1, -1), V3(-1, -1, 1)};
  std::vector<V3> cube;
  cube.reserve(8);
  for (int s = 0; s < 8; ++s) cube.push_back(V3(s & 1 ? -1 : 1, s & 2 ? -1 : 1, s & 4 ? -1 : 1));
  std::vector<V3> ico;
  for (double a : {1.0, -1.0}) {
    for (double b : {golden, -golden}) {
      ico.push_back(V3(0, a, b));
      ico.push_back(V3(a, b, 0));
      ico.push_back(V3(b, 0, a));
    }
  }
  const Group t = quatframe::tetrahedral_group<double>();
  const Group o = quatframe::octahedral_group<double>();
  const Group i = quatframe::icosahedral_group<double>();
  EXPECT_EQ(t.size(), 12u);
  EXPECT_EQ(o.size(), 24u);
  EXPECT_EQ(i.size(), 60u);
  for (const Group* g : {&t, &o, &i}) EXPECT_TRUE(is_group(*g));
  EXPECT_TRUE(permutes(t, tetra));
  EXPECT_TRUE(permutes(o, cube));
  EXPECT_FALSE(permutes(o, tetra));  // the quarter turns swap the two tetrahedra of the cube
  EXPECT_TRUE(permutes(i, ico));
  // Reoriented: the cube turned by q is permuted by the turned group.
  const Quaternion<double> q = Quaternion<double>(0.9, 0.2, -0.3, 0.1).normalized();
  const Eigen::Matrix3d m = quatframe::matrix_from_quaternion(q).transpose();  // B's axes in A (active)
  std::vector<V3> turned;
  turned.reserve(cube.size());
  for (const V3& p : cube) turned.push_back(m * p);
  EXPECT_TRUE(permutes(quatframe::reoriented(o, q), turned));
  EXPECT_FALSE(permutes(o, turned));
}

TEST(Symmetry, ReduceFindsTheSmallestEquivalentRotation) {
  // A 100° turn about z against C4 about z: 10°.
  const V3 z(0, 0, 1);
  const Group c4 = quatframe::cyclic_group(4, z);
  const Quaternion<double> q = quatframe::quaternion_from_axis_angle(z, 100 * pi / 180);
  const auto r = quatframe::reduce(q, c4, {});
  EXPECT_NEAR(quatframe::angular_distance(r.rotation, Quaternion<double>()), 10 * pi / 180, 1e-15);
  EXPECT_TRUE(same_rotation(r.rotation, c4[r.left_index] * q, 1e-15));
  EXPECT_EQ(r.right_index, 0u);
  // Cubic symmetry on both sides, against every pair.
  const Group o = quatframe::octahedral_group<double>();
  std::mt19937_64 gen(3);
  std::normal_distribution<double> n;
  for (int k = 0; k < 50; ++k) {
    const Quaternion<double> p = Quaternion<double>(n(gen), n(gen), n(gen), n(gen)).normalized();
    const auto left_only = quatframe::reduce(p, o, {});
    double best = 10;
    for (const auto& g : o) best = std::min(best, quatframe::angular_distance(g * p, Quaternion<double>()));
    EXPECT_NEAR(quatframe::angular_distance(left_only.rotation, Quaternion<double>()), best, 1e-14);
    EXPECT_LE(best, 62.8 * pi / 180);  // the cubic fundamental zone's largest angle is 62.8°
    const auto both = quatframe::reduce(p, o, o);
    EXPECT_TRUE(same_rotation(both.rotation, o[both.left_index] * p * o[both.right_index], 1e-15));
    EXPECT_LE(quatframe::angular_distance(both.rotation, Quaternion<double>()), best + 1e-15);
  }
}

TEST(Symmetry, PowersOfRotations) {
  const V3 axis = V3(0.3, -0.4, 0.5).normalized();
  const Quaternion<double> q = quatframe::quaternion_from_axis_angle(axis, 0.8);
  EXPECT_TRUE(same_rotation(quatframe::power(q, 3.0), q * q * q, 1e-15));
  EXPECT_TRUE(same_rotation(quatframe::power(q, -1.0), q.conjugate(), 1e-15));
  EXPECT_TRUE(same_rotation(quatframe::power(q, 0.0), Quaternion<double>(), 0));
  const Quaternion<double> third = quatframe::power(q, 1.0 / 3);
  EXPECT_TRUE(same_rotation(third * third * third, q, 1e-15));
  EXPECT_TRUE(same_rotation(quatframe::power(q, 0.25), quatframe::quaternion_from_axis_angle(axis, 0.2), 1e-16));
  // The shorter turn: a 300° turn is a −60° one, so its half is −30°, for q and −q alike.
  const Quaternion<double> long_way = quatframe::quaternion_from_axis_angle(axis, 300 * pi / 180);
  const Quaternion<double> want = quatframe::quaternion_from_axis_angle(axis, -30 * pi / 180);
  EXPECT_TRUE(same_rotation(quatframe::power(long_way, 0.5), want, 1e-15));
  EXPECT_TRUE(same_rotation(quatframe::power(-long_way, 0.5), want, 1e-15));
}

}  // namespace
