// Batch kernels agree with the one-at-a-time functions (which the other tests check against
// independent references), in every layout.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <quatframe/batch.hpp>

#include "test_helpers.hpp"

namespace {

using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
// The AVX2 and AVX-512 kernels use FMA instructions, so a batch result may differ from the
// one-at-a-time (baseline) function by an ulp or two; the baseline kernels equal it exactly.
// Which kernels run is the dispatcher's choice (QUATFRAME_BATCH_TARGET in the dispatch.* tests).
const double same_as_scalar = quatframe::batch_target() == quatframe::BatchTarget::baseline ? 0.0 : 4 * eps;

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

TEST(Batch, OutOfCacheBatchesMatchTheScalarFunctions) {
  // Above 8 MiB of output the AoS kernels stream their stores (when built with AVX, as
  // quatframe_batch_avx_tests is): the head, the 96-byte blocks and the tail must all be right,
  // for both scalars, at any alignment of the output.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n;
  const Q q = quatframe::random_rotation(rng);
  const std::size_t count = 800'003;
  std::vector<double> in(3 * count), qs(4 * count);
  for (auto& v : in) v = n(rng);
  for (std::size_t i = 0; i < count; ++i) {
    const Q r = i % 7 == 0 ? q : quatframe::random_rotation(rng);
    for (int k = 0; k < 4; ++k) qs[4 * i + k] = r.wxyz()(k);
  }
  for (std::size_t offset : {0, 1, 3}) {  // output starting 0, 8 or 24 bytes into a 32-byte line
    std::vector<double> buffer(3 * count + 4);
    double* out = buffer.data() + offset;
    quatframe::transform_vectors(q, in.data(), out, count);
    std::vector<double> each(3 * count + 4);
    quatframe::transform_vectors(qs.data(), in.data(), each.data() + offset, count);
    for (std::size_t i :
         {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(5), std::size_t(77777), count - 2, count - 1}) {
      const V v(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
      const V want = quatframe::transform(q, v);
      EXPECT_TRUE(qf_test::near_mat(V(out[3 * i], out[3 * i + 1], out[3 * i + 2]), want, 16 * eps * (1 + want.norm())))
          << i;
      const Q r = Q(qs[4 * i], qs[4 * i + 1], qs[4 * i + 2], qs[4 * i + 3]);
      const double* e = each.data() + offset + 3 * i;
      EXPECT_TRUE(qf_test::near_mat(V(e[0], e[1], e[2]), quatframe::transform(r, v), 16 * eps * (1 + v.norm()))) << i;
    }
    // Every vector, cheaply: the one-rotation result equals the per-vector one where q[i] = q.
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < count; i += 7) {
      for (int k = 0; k < 3; ++k) {
        if (std::abs(out[3 * i + k] - each[offset + 3 * i + k]) > 16 * eps * 8) ++mismatches;
      }
    }
    EXPECT_EQ(mismatches, 0u) << "offset " << offset;
    // The bytes around the output are untouched.
    if (offset > 0) {
      EXPECT_EQ(buffer[offset - 1], 0.0);
    }
    EXPECT_EQ(buffer[offset + 3 * count], 0.0);
  }
  // float: 8 vectors per block.
  std::vector<float> inf(in.begin(), in.end()), outf(3 * count);
  const quatframe::Quaternion<float> qf = q.cast<float>();
  quatframe::transform_vectors(qf, inf.data(), outf.data(), count);
  for (std::size_t i = 0; i < count; i += 9973) {
    const Eigen::Vector3f want = quatframe::transform(qf, Eigen::Vector3f(inf[3 * i], inf[3 * i + 1], inf[3 * i + 2]));
    EXPECT_TRUE(qf_test::near_mat(Eigen::Vector3f(outf[3 * i], outf[3 * i + 1], outf[3 * i + 2]), want, 1e-5)) << i;
  }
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
                                  quatframe::transform(q, V(in[3 * i], in[3 * i + 1], in[3 * i + 2])),
                                  same_as_scalar * (1 + V(in[3 * i], in[3 * i + 1], in[3 * i + 2]).norm())));
    const auto e = quatframe::euler_from_quaternion(q, seq, quatframe::EulerFrame::extrinsic);
    // Within an ulp or two: the batch's atan2 may be SLEEF's (1 ulp), the scalar's libm's (0.5).
    EXPECT_TRUE(qf_test::near_mat(V(angles[3 * i], angles[3 * i + 1], angles[3 * i + 2]), e.angles,
                                  4 * eps * double(EIGEN_PI)));
    EXPECT_EQ(lock[i] != 0, e.gimbal_lock);
    EXPECT_TRUE(qf_test::same_rotation(Q(back[4 * i], back[4 * i + 1], back[4 * i + 2], back[4 * i + 3]), q, 8 * eps));
  }
}

// The Euler batch works in blocks of 64 bytes of quaternions (8 double, 16 float) whose atan2 go
// to SLEEF together: every flavour, blocks and tail, gimbal locks among them, equals the scalar
// function (whose own accuracy the other tests check) to within an ulp or two.
template <typename T>
void check_euler_batch() {
  using QT = quatframe::Quaternion<T>;
  std::mt19937_64 rng(12);
  const std::size_t count = 3 * 16 + 5;
  std::vector<T> qs(4 * count), angles(3 * count);
  // SLEEF in the batch's blocks (1 ulp), libm one at a time (0.5 ulp): 4 ulps of π apart at most.
  const T tol = 4 * std::numeric_limits<T>::epsilon() * T(EIGEN_PI);
  for (const char* name : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
    const auto seq = quatframe::EulerSequence::parse(name);
    for (const auto frame : {quatframe::EulerFrame::intrinsic, quatframe::EulerFrame::extrinsic}) {
      for (std::size_t i = 0; i < count; ++i) {
        QT q = quatframe::random_rotation(rng).template cast<T>().normalized();
        if (i % 5 == 2) {  // at a lock: the middle angle at an end of its range
          const T middle = seq.is_proper() ? (i % 10 == 2 ? T(0) : T(EIGEN_PI)) : T(EIGEN_PI / 2);
          q = quatframe::quaternion_from_euler(quatframe::Vector3<T>(T(0.3), middle, T(-1.1)), seq, frame);
        }
        for (int k = 0; k < 4; ++k) qs[4 * i + k] = q.wxyz()(k);
      }
      std::vector<char> lock(count);
      quatframe::euler_from_quaternions(qs.data(), angles.data(), count, seq, frame,
                                        reinterpret_cast<bool*>(lock.data()));
      for (std::size_t i = 0; i < count; ++i) {
        const QT q(qs[4 * i], qs[4 * i + 1], qs[4 * i + 2], qs[4 * i + 3]);
        const auto e = quatframe::euler_from_quaternion(q, seq, frame);
        EXPECT_EQ(lock[i] != 0, e.gimbal_lock) << name << " " << i;
        for (int k = 0; k < 3; ++k) {
          EXPECT_NEAR(angles[3 * i + k], e.angles(k), tol) << name << " " << i << " angle " << k;
        }
      }
    }
  }
}

TEST(Batch, EulerBlocksAndTailEqualTheScalarFunctionDouble) { check_euler_batch<double>(); }
TEST(Batch, EulerBlocksAndTailEqualTheScalarFunctionFloat) { check_euler_batch<float>(); }

TEST(Batch, ComposeAndMatrixConversionsEqualTheScalarFunctions) {
  std::mt19937_64 rng(21);
  const std::size_t count = 37;
  std::vector<double> a(4 * count), b(4 * count), ab(4 * count), m(9 * count), back(4 * count);
  for (std::size_t i = 0; i < count; ++i) {
    const Q qa = quatframe::random_rotation(rng), qb = quatframe::random_rotation(rng);
    for (int k = 0; k < 4; ++k) a[4 * i + k] = qa.wxyz()(k), b[4 * i + k] = qb.wxyz()(k);
  }
  quatframe::compose_rotations(a.data(), b.data(), ab.data(), count);
  quatframe::matrices_from_quaternions(a.data(), m.data(), count);
  quatframe::quaternions_from_matrices(m.data(), back.data(), count);
  for (std::size_t i = 0; i < count; ++i) {
    const Q qa(a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]),
        qb(b[4 * i], b[4 * i + 1], b[4 * i + 2], b[4 * i + 3]);
    EXPECT_TRUE(qf_test::near_quat(Q(ab[4 * i], ab[4 * i + 1], ab[4 * i + 2], ab[4 * i + 3]), qa * qb, same_as_scalar));
    const quatframe::Matrix3<double> want = quatframe::matrix_from_quaternion(qa);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_NEAR(m[9 * i + 3 * r + c], want(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)),
                    same_as_scalar)
            << "row by row";
      }
    }
    EXPECT_TRUE(qf_test::same_rotation(Q(back[4 * i], back[4 * i + 1], back[4 * i + 2], back[4 * i + 3]), qa, 8 * eps));
  }
  // in place: out may be a
  quatframe::compose_rotations(a.data(), b.data(), a.data(), count);
  EXPECT_EQ(a, ab);
}

// The batch conversion is the scalar function bit for bit in each of Shepperd's four branches, at
// the ties between branches (90° about an axis: trace = one diagonal entry), for matrices that
// are not rotations, and for NaN.
template <typename T>
void check_matrices_to_quaternions_bit_for_bit() {
  using M3 = quatframe::Matrix3<T>;
  std::vector<M3> cases;
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> any(-2, 2);
  for (int i = 0; i < 200; ++i) {
    cases.push_back(quatframe::matrix_from_quaternion(quatframe::random_rotation<T>(rng)));
    M3 junk;
    for (Eigen::Index k = 0; k < 9; ++k) junk(k) = static_cast<T>(any(rng));
    cases.push_back(junk);
  }
  const T h = std::sqrt(T(0.5));
  for (int axis = 0; axis < 3; ++axis) {
    for (const T angle : {T(0), T(EIGEN_PI / 2), T(EIGEN_PI), T(-EIGEN_PI / 2)}) {
      quatframe::Vector3<T> n = quatframe::Vector3<T>::Zero();
      n(axis) = T(1);
      cases.push_back(quatframe::matrix_from_quaternion(quatframe::quaternion_from_axis_angle(n, angle)));
    }
    quatframe::Vector3<T> diagonal = quatframe::Vector3<T>::Constant(h);
    diagonal(axis) = T(0);
    cases.push_back(quatframe::matrix_from_quaternion(quatframe::Quaternion<T>(T(0), diagonal)));
  }
  cases.push_back(M3::Zero());
  M3 nan = M3::Identity();
  nan(1, 2) = std::numeric_limits<T>::quiet_NaN();
  cases.push_back(nan);
  std::vector<T> rows(9 * cases.size()), q(4 * cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    Eigen::Map<Eigen::Matrix<T, 3, 3, Eigen::RowMajor>>(rows.data() + 9 * i) = cases[i];
  }
  quatframe::quaternions_from_matrices(rows.data(), q.data(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const quatframe::Vector4<T> want = quatframe::quaternion_from_matrix_unchecked(cases[i]).wxyz();
    for (int k = 0; k < 4; ++k) {
      const T got = q[4 * i + static_cast<std::size_t>(k)];
      // Bit for bit: equal values of equal sign (+0 and −0 differ), or NaN on both sides.
      EXPECT_TRUE((got == want(k) && std::signbit(got) == std::signbit(want(k))) ||
                  (std::isnan(got) && std::isnan(want(k))))
          << "case " << i << " component " << k << ": " << got << " vs " << want(k);
    }
  }
}

TEST(Batch, MatricesToQuaternionsAreTheScalarFunctionBitForBitDouble) {
  check_matrices_to_quaternions_bit_for_bit<double>();
}
TEST(Batch, MatricesToQuaternionsAreTheScalarFunctionBitForBitFloat) {
  check_matrices_to_quaternions_bit_for_bit<float>();
}

TEST(Batch, ComposeInFloatEqualsTheScalarProduct) {
  using QF = quatframe::Quaternion<float>;
  std::mt19937_64 rng(23);
  const std::size_t count = 19;
  std::vector<float> a(4 * count), b(4 * count), ab(4 * count);
  for (auto* v : {&a, &b}) {
    for (std::size_t i = 0; i < count; ++i) {
      const QF q = quatframe::random_rotation(rng).cast<float>();
      for (int k = 0; k < 4; ++k) (*v)[4 * i + k] = q.wxyz()(k);
    }
  }
  quatframe::compose_rotations(a.data(), b.data(), ab.data(), count);
  const float tol = same_as_scalar > 0 ? 4 * std::numeric_limits<float>::epsilon() : 0.0f;
  for (std::size_t i = 0; i < count; ++i) {
    const QF want =
        QF(a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]) * QF(b[4 * i], b[4 * i + 1], b[4 * i + 2], b[4 * i + 3]);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(ab[4 * i + k], want.wxyz()(k), tol) << i << " " << k;
  }
}

TEST(Batch, EigenFormsColumnsRowsAndStridedBlocks) {
  std::mt19937_64 rng(22);
  const Q q = quatframe::random_rotation(rng);
  const Eigen::Index count = 29;
  const quatframe::Matrix3X<double> in = quatframe::Matrix3X<double>::Random(3, count);
  auto want = [&](Eigen::Index i) { return quatframe::transform(q, V(in.col(i))); };
  const double tol = 16 * eps * 4;
  // 3 × N, contiguous: the AoS kernel
  quatframe::Matrix3X<double> out(3, count);
  quatframe::transform_columns(q, in, out);
  for (Eigen::Index i = 0; i < count; ++i) EXPECT_TRUE(qf_test::near_mat(V(out.col(i)), want(i), tol)) << i;
  // a Map over a plain buffer, in place
  std::vector<double> buffer(in.data(), in.data() + in.size());
  Eigen::Map<quatframe::Matrix3X<double>> mapped(buffer.data(), 3, count);
  quatframe::transform_columns(q, mapped, mapped);
  for (Eigen::Index i = 0; i < count; ++i) EXPECT_TRUE(qf_test::near_mat(V(mapped.col(i)), want(i), tol)) << i;
  // the top three rows of a 4 × N matrix: outer stride 4, column by column
  Eigen::Matrix<double, 4, Eigen::Dynamic> wide = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, count);
  wide.topRows<3>() = in;
  quatframe::Matrix3X<double> strided_out(3, count);
  quatframe::transform_columns(q, wide.topRows<3>(), strided_out);
  for (Eigen::Index i = 0; i < count; ++i) EXPECT_TRUE(qf_test::near_mat(V(strided_out.col(i)), want(i), tol)) << i;
  // N × 3 column-major: the SoA kernel
  const quatframe::MatrixX3<double> rows_in = in.transpose();
  quatframe::MatrixX3<double> rows_out(count, 3);
  quatframe::transform_rows(q, rows_in, rows_out);
  for (Eigen::Index i = 0; i < count; ++i)
    EXPECT_TRUE(qf_test::near_mat(V(rows_out.row(i).transpose()), want(i), tol)) << i;
  // one quaternion per column
  quatframe::Matrix4X<double> qs(4, count);
  for (Eigen::Index i = 0; i < count; ++i) qs.col(i) = quatframe::random_rotation(rng).wxyz();
  quatframe::transform_columns(qs, in, out);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Q qi(qs(0, i), qs(1, i), qs(2, i), qs(3, i));
    EXPECT_TRUE(qf_test::near_mat(V(out.col(i)), quatframe::transform(qi, V(in.col(i))), tol)) << i;
  }
  // float binds the same way
  const quatframe::Matrix3X<float> in_f = in.cast<float>();
  quatframe::Matrix3X<float> out_f(3, count);
  quatframe::transform_columns(q.cast<float>(), in_f, out_f);
  quatframe::transform_columns(q, in, out);
  for (Eigen::Index i = 0; i < count; ++i) {
    EXPECT_TRUE(qf_test::near_mat(V(out_f.col(i).cast<double>()), V(out.col(i)), 1e-5)) << i;
  }
}

TEST(Batch, EigenFormsRejectSizesThatDiffer) {
  const Q q = Q::identity();
  const quatframe::Matrix3X<double> in = quatframe::Matrix3X<double>::Ones(3, 5);
  quatframe::Matrix3X<double> out = quatframe::Matrix3X<double>::Zero(3, 4);
  const auto code_of = [](auto&& f) {
    try {
      f();
    } catch (const quatframe::Error& e) {
      return e.code();
    }
    return quatframe::ErrorCode::non_finite;  // not thrown: any other code fails the test
  };
  EXPECT_EQ(code_of([&] { quatframe::transform_columns(q, in, out); }), quatframe::ErrorCode::size_mismatch);
  EXPECT_TRUE(out.isZero()) << "nothing written";
  quatframe::MatrixX3<double> rows_out = quatframe::MatrixX3<double>::Zero(4, 3);
  EXPECT_EQ(code_of([&] { quatframe::transform_rows(q, in.transpose(), rows_out); }),
            quatframe::ErrorCode::size_mismatch);
  const quatframe::Matrix4X<double> qs = quatframe::Matrix4X<double>::Zero(4, 4);
  EXPECT_EQ(code_of([&] { quatframe::transform_columns(qs, in, out); }), quatframe::ErrorCode::size_mismatch);
  const Eigen::MatrixXd three_rows = Eigen::MatrixXd::Zero(3, 5);
  quatframe::Matrix3X<double> out5(3, 5);
  EXPECT_EQ(code_of([&] { quatframe::transform_columns(three_rows, in, out5); }), quatframe::ErrorCode::size_mismatch);
}

}  // namespace

TEST(Batch, DispatchFollowsTheEnvironment) {
  // dispatch.<target>.batch runs these tests with QUATFRAME_BATCH_TARGET=<target>: the forced
  // target must be the one in use, and the baseline is always there.
  const char* requested = std::getenv("QUATFRAME_BATCH_TARGET");
  if (requested != nullptr) {
    EXPECT_STREQ(quatframe::batch_target_name(quatframe::batch_target()), requested);
  }
  EXPECT_TRUE(quatframe::batch_target_supported(quatframe::BatchTarget::baseline));
  const auto before = quatframe::batch_target();
  EXPECT_TRUE(quatframe::set_batch_target(quatframe::BatchTarget::baseline));
  EXPECT_EQ(quatframe::batch_target(), quatframe::BatchTarget::baseline);
  EXPECT_TRUE(quatframe::set_batch_target(before));
  EXPECT_EQ(quatframe::batch_target(), before);
}
