// Batch kernels agree with the one-at-a-time functions (which the other tests check against
// independent references), in every layout.
#include <limits>
#include <random>
#include <vector>

#include <quatframe/batch.hpp>

#include "test_helpers.hpp"

namespace {

using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();

TEST(Batch, OneRotationAoSAndSoA) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  const Q q = quatframe::random_rotation(rng);
  const std::size_t count = 1001;
  std::vector<double> aos(3 * count), out(3 * count), x(count), y(count), z(count), ox(count), oy(count), oz(count);
  for (std::size_t i = 0; i < count; ++i) {
    x[i] = aos[3 * i] = n(rng);
    y[i] = aos[3 * i + 1] = n(rng);
    z[i] = aos[3 * i + 2] = n(rng);
  }
  quatframe::transform_vectors(q, aos.data(), out.data(), count);
  quatframe::transform_vectors(q, x.data(), y.data(), z.data(), ox.data(), oy.data(), oz.data(), count);
  for (std::size_t i = 0; i < count; ++i) {
    const V want = quatframe::transform(q, V(x[i], y[i], z[i]));
    EXPECT_TRUE(qf_test::near_mat(V(out[3 * i], out[3 * i + 1], out[3 * i + 2]), want, 16 * eps * (1 + want.norm())));
    EXPECT_TRUE(qf_test::near_mat(V(ox[i], oy[i], oz[i]), want, 16 * eps * (1 + want.norm())));
  }
  // in place
  quatframe::transform_vectors(q, aos.data(), aos.data(), count);
  EXPECT_EQ(aos, out);
}

TEST(Batch, PerVectorRotationsAndEuler) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n;
  const std::size_t count = 513;
  std::vector<double> qs(4 * count), in(3 * count), out(3 * count), angles(3 * count), back(4 * count);
  for (std::size_t i = 0; i < count; ++i) {
    const Q q = quatframe::random_rotation(rng);
    for (int k = 0; k < 4; ++k) qs[4 * i + k] = q.wxyz()(k);
    for (int k = 0; k < 3; ++k) in[3 * i + k] = n(rng);
  }
  quatframe::transform_vectors(qs.data(), in.data(), out.data(), count);
  const auto seq = quatframe::EulerSequence::parse("zxz");
  std::vector<char> lock(count);
  quatframe::euler_from_quaternions(qs.data(), angles.data(), count, seq, quatframe::EulerFrame::extrinsic,
                                    reinterpret_cast<bool*>(lock.data()));
  quatframe::quaternions_from_euler(angles.data(), back.data(), count, seq, quatframe::EulerFrame::extrinsic);
  for (std::size_t i = 0; i < count; ++i) {
    const Q q(qs[4 * i], qs[4 * i + 1], qs[4 * i + 2], qs[4 * i + 3]);
    EXPECT_TRUE(qf_test::near_mat(V(out[3 * i], out[3 * i + 1], out[3 * i + 2]),
                                  quatframe::transform(q, V(in[3 * i], in[3 * i + 1], in[3 * i + 2])), 0.0));
    const auto e = quatframe::euler_from_quaternion(q, seq, quatframe::EulerFrame::extrinsic);
    EXPECT_EQ(V(angles[3 * i], angles[3 * i + 1], angles[3 * i + 2]), e.angles);
    EXPECT_EQ(lock[i] != 0, e.gimbal_lock);
    EXPECT_TRUE(qf_test::same_rotation(Q(back[4 * i], back[4 * i + 1], back[4 * i + 2], back[4 * i + 3]), q, 8 * eps));
  }
}

}  // namespace
