// Every try_X of the public headers against its throwing X (RapidCheck): over generated inputs —
// NaN, ±∞, zeros, huge and tiny (subnormal) values, non-unit quaternions and axes, matrices that
// are not orthonormal, reflections, 4×4 matrices with a bad last row, and mixtures of several bad
// things at once (a non-orthonormal rotation block AND a NaN translation) — try_X returns exactly
// the ErrorCode that X throws, and on success the same value. The pairs:
//   FrameRotation::try_from_quaternion / from_quaternion    try_from_matrix / from_matrix
//   try_from_axis_angle / from_axis_angle                   try_from_rotation_vector / from_rotation_vector
//   try_from_euler / from_euler    try_from_mrp / from_mrp   try_from_gibbs / from_gibbs
//   try_to_gibbs / to_gibbs        FrameTransform::try_from_matrix / from_matrix
//   EulerSequence::try_parse / parse                        FrameBuffer::try_lookup / lookup (both overloads)
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <quatframe/frame_buffer.hpp>
#include <quatframe/quatframe.hpp>

#include "test_helpers.hpp"

#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

namespace {

using quatframe::ErrorCode;
using quatframe::EulerFrame;
using quatframe::EulerSequence;

struct A {};
struct B {};
using Rot = quatframe::FrameRotation<B, A, double>;
using Tf = quatframe::FrameTransform<B, A, double>;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
using M = quatframe::Matrix3<double>;
using M4 = Eigen::Matrix<double, 4, 4>;
using L = std::numeric_limits<double>;

/// The code X throws, or nothing when it returns.
template <typename F>
std::optional<ErrorCode> thrown(F&& f) {
  try {
    (void)f();
  } catch (const quatframe::Error& e) {
    return e.code();
  }
  return std::nullopt;
}

template <typename V_>
std::optional<ErrorCode> returned(const quatframe::Result<V_>& r) {
  if (r) return std::nullopt;
  return r.error();
}

std::string show(const std::optional<ErrorCode>& c) { return c ? quatframe::error_name(*c) : "a value"; }

/// A double from the hostile set, or an ordinary one.
rc::Gen<double> gen_number() {
  const auto special = rc::gen::element<double>(0.0, -0.0, 1.0, -1.0, 0.5, L::quiet_NaN(), L::infinity(),
                                                -L::infinity(), L::max(), -L::max(), L::min(), L::denorm_min(), 1e300,
                                                -1e-300, 1e200, 1e-200, 1e-320, 1 + 1e-10, 1 + 1e-8);
  const auto ordinary = rc::gen::map(rc::gen::inRange(-1000000, 1000001), [](int i) { return i * 1e-6; });
  return rc::gen::weightedOneOf<double>({{1, special}, {2, ordinary}});
}

/// A 3-vector: hostile entries, a unit axis (good for axis–angle), or a unit axis spoiled a little.
rc::Gen<V> gen_vector() {
  const auto raw = rc::gen::map(rc::gen::tuple(gen_number(), gen_number(), gen_number()),
                                [](const std::tuple<double, double, double>& t) {
                                  return V(std::get<0>(t), std::get<1>(t), std::get<2>(t));
                                });
  const auto unit = rc::gen::map(rc::gen::tuple(rc::gen::inRange(-1000, 1001), rc::gen::inRange(-1000, 1001),
                                                rc::gen::inRange(-1000, 1001), rc::gen::inRange(0, 4)),
                                 [](const std::tuple<int, int, int, int>& t) {
                                   V v(std::get<0>(t), std::get<1>(t), std::get<2>(t) + 0.5);
                                   v /= v.norm();
                                   const double spoil[] = {0, 1e-12, 1e-9 * 1.5, 1e-3};
                                   return V(v * (1 + spoil[std::get<3>(t)]));
                                 });
  return rc::gen::oneOf(raw, unit);
}

/// A quaternion: hostile components, a unit one, or a unit one scaled off by a little or a lot.
rc::Gen<Q> gen_quaternion() {
  const auto raw = rc::gen::map(rc::gen::tuple(gen_number(), gen_number(), gen_number(), gen_number()),
                                [](const std::tuple<double, double, double, double>& t) {
                                  return Q(std::get<0>(t), std::get<1>(t), std::get<2>(t), std::get<3>(t));
                                });
  const auto scaled = rc::gen::map(
      rc::gen::tuple(gen_vector(), rc::gen::inRange(0, 7)), [](const std::tuple<V, int>& t) {
        const V& v = std::get<0>(t);
        Q q(0.3, v.x(), v.y(), v.z());
        const double n = std::sqrt(q.squared_norm());
        if (!(n > 0) || !std::isfinite(n)) return Q(1, 0, 0, 0);
        const double scale[] = {1, 1 + 1e-12, 1 + 2e-9, 1e-200, 1e200, 0.5, 2};
        return Q((scale[std::get<1>(t)] / n) * q.wxyz()(0), (scale[std::get<1>(t)] / n) * q.x(),
                 (scale[std::get<1>(t)] / n) * q.y(), (scale[std::get<1>(t)] / n) * q.z());
      });
  return rc::gen::oneOf(raw, scaled);
}

/// A 3×3 matrix: a rotation, perturbed (non-orthonormal by 1e-12 … 1e-3), a reflection, scaled,
/// with a NaN or ∞ entry, or all hostile entries; several at once.
rc::Gen<M> gen_matrix() {
  return rc::gen::map(rc::gen::tuple(gen_quaternion(), rc::gen::inRange(0, 8), rc::gen::inRange(0, 9), gen_number(),
                                     rc::gen::arbitrary<bool>()),
                      [](const std::tuple<Q, int, int, double, bool>& t) {
                        Q q = std::get<0>(t);
                        const double n = std::sqrt(q.squared_norm());
                        q = n > 0 && std::isfinite(n) ? Q((1 / n) * q.wxyz()(0), (1 / n) * q.x(), (1 / n) * q.y(),
                                                          (1 / n) * q.z())
                                                      : Q();
                        M m = quatframe::matrix_from_quaternion(q);
                        const int entry = std::get<2>(t);
                        switch (std::get<1>(t)) {
                          case 0: break;                                    // a rotation
                          case 1: m(entry) += 1e-12; break;                 // inside the tolerance
                          case 2: m(entry) += 1e-6; break;                  // not orthonormal
                          case 3: m.col(entry % 3) *= -1; break;            // a reflection
                          case 4: m *= 3; break;                            // scaled
                          case 5: m(entry) = std::get<3>(t); break;         // one hostile entry
                          case 6: m.col(0) *= -1, m(entry) += 1e-3; break;  // a reflection, also not orthonormal
                          default: m.setZero(); break;
                        }
                        if (std::get<4>(t) && std::get<1>(t) > 0) m((entry + 4) % 9) = std::get<3>(t);  // and another
                        return m;
                      });
}

/// A 4×4 homogeneous matrix: a rotation block from gen_matrix, a translation (hostile or not), and a
/// last row that is exact or spoiled (by a small amount, a NaN, ∞).
rc::Gen<M4> gen_homogeneous() {
  return rc::gen::map(rc::gen::tuple(gen_matrix(), gen_vector(), rc::gen::inRange(0, 6), gen_number()),
                      [](const std::tuple<M, V, int, double>& t) {
                        M4 h = M4::Identity();
                        h.topLeftCorner<3, 3>() = std::get<0>(t);
                        h.topRightCorner<3, 1>() = std::get<1>(t);
                        const int row = std::get<2>(t);
                        if (row < 4) h(3, row) = row == 3 ? 1.0 : 0.0;
                        if (row == 4) h(3, 1) = std::get<3>(t);
                        if (row == 5) h(3, 3) = 1 + 1e-12;
                        return h;
                      });
}

/// Exact equality of two rotations' quaternions (or both absent).
bool same(const Rot& a, const Rot& b) { return a.quaternion() == b.quaternion(); }

/// Checks that try_X and X agree; on success compares the values with `equal`.
template <typename TryF, typename ThrowF, typename Equal>
void same_outcome(const char* name, TryF&& try_f, ThrowF&& throw_f, Equal&& equal) {
  const auto result = try_f();
  const std::optional<ErrorCode> from_try = returned(result);
  std::optional<std::decay_t<decltype(result.value())>> value;
  const std::optional<ErrorCode> from_throw = thrown([&] {
    value.emplace(throw_f());
    return 0;
  });
  if (from_try != from_throw) {
    RC_FAIL(std::string(name) + ": try_ form gives " + show(from_try) + ", the throwing form " + show(from_throw));
  }
  if (!from_try) RC_ASSERT(equal(*result, *value));
}

const auto same_rotation = [](const Rot& a, const Rot& b) { return same(a, b); };

RC_GTEST_PROP(TryForms, FromQuaternion, ()) {
  const Q q = *gen_quaternion();
  same_outcome(
      "from_quaternion", [&] { return Rot::try_from_quaternion(q); }, [&] { return Rot::from_quaternion(q); },
      [](const Rot& a, const Rot& b) { return (a.quaternion().wxyz() - b.quaternion().wxyz()).norm() <= 4e-16; });
}

RC_GTEST_PROP(TryForms, FromMatrix, ()) {
  const M m = *gen_matrix();
  same_outcome(
      "from_matrix", [&] { return Rot::try_from_matrix(m); }, [&] { return Rot::from_matrix(m); }, same_rotation);
}

RC_GTEST_PROP(TryForms, FromAxisAngle, ()) {
  const V axis = *gen_vector();
  const double angle = *gen_number();
  same_outcome(
      "from_axis_angle", [&] { return Rot::try_from_axis_angle(axis, angle); },
      [&] { return Rot::from_axis_angle(axis, angle); }, same_rotation);
}

RC_GTEST_PROP(TryForms, FromRotationVector, ()) {
  const V r = *gen_vector();
  same_outcome(
      "from_rotation_vector", [&] { return Rot::try_from_rotation_vector(r); },
      [&] { return Rot::from_rotation_vector(r); }, same_rotation);
}

RC_GTEST_PROP(TryForms, FromEuler, ()) {
  const V a = *gen_vector();
  const char* names[] = {"xyz", "zyx", "zxz", "yxy"};
  const EulerSequence seq = EulerSequence::parse(names[*rc::gen::inRange(0, 4)]);
  const EulerFrame f = *rc::gen::arbitrary<bool>() ? EulerFrame::intrinsic : EulerFrame::extrinsic;
  same_outcome(
      "from_euler", [&] { return Rot::try_from_euler(a, seq, f); }, [&] { return Rot::from_euler(a, seq, f); },
      same_rotation);
}

RC_GTEST_PROP(TryForms, FromMrpAndGibbs, ()) {
  const V p = *gen_vector();
  same_outcome(
      "from_mrp", [&] { return Rot::try_from_mrp(p); }, [&] { return Rot::from_mrp(p); }, same_rotation);
  same_outcome(
      "from_gibbs", [&] { return Rot::try_from_gibbs(p); }, [&] { return Rot::from_gibbs(p); }, same_rotation);
}

RC_GTEST_PROP(TryForms, ToGibbs, ()) {
  // Rotations near and at the half turn (w = 0, w subnormal, w tiny), and ordinary ones.
  const double w = *rc::gen::element<double>(0.0, -0.0, L::denorm_min(), 1e-310, 1e-300, 1e-20, 0.3, -0.7);
  const V v = *gen_vector();
  const double vn = v.norm();
  if (!(vn > 0) || !std::isfinite(vn)) return;
  const double s = std::sqrt(1 - w * w) / vn;
  const Rot r = Rot::from_quaternion(Q(w, s * v.x(), s * v.y(), s * v.z()));
  same_outcome(
      "to_gibbs", [&] { return r.try_to_gibbs(); }, [&] { return r.to_gibbs(); },
      [](const V& a, const V& b) { return a == b; });
}

RC_GTEST_PROP(TryForms, TransformFromMatrix, ()) {
  const M4 h = *gen_homogeneous();
  same_outcome(
      "FrameTransform::from_matrix", [&] { return Tf::try_from_matrix(h); }, [&] { return Tf::from_matrix(h); },
      [](const Tf& a, const Tf& b) {
        return a.rotation().quaternion() == b.rotation().quaternion() && a.origin().coords() == b.origin().coords();
      });
}

RC_GTEST_PROP(TryForms, EulerSequenceParse, ()) {
  const std::string name = *rc::gen::oneOf(
      rc::gen::element<std::string>("zyx", "ZXZ", "xyy", "", "zy", "zyxz", "x y", "abc", "yzy"),
      rc::gen::container<std::string>(rc::gen::element('x', 'y', 'z', 'X', 'q', ' ', '\0')));
  same_outcome(
      "EulerSequence::parse", [&] { return EulerSequence::try_parse(name); },
      [&] { return EulerSequence::parse(name); }, [](const EulerSequence& a, const EulerSequence& b) { return a == b; });
}

RC_GTEST_PROP(TryForms, FrameBufferLookup, ()) {
  // try_lookup returns nothing (with the code in `why`) exactly when lookup throws, that code.
  using FB = quatframe::FrameBuffer;
  FB buffer(std::chrono::seconds(10));
  const quatframe::RigidTransform<double> pose{Q(), V(1, 2, 3)};
  (void)buffer.set_transform("world", "base", std::chrono::seconds(1), pose);
  (void)buffer.set_transform("world", "base", std::chrono::seconds(2), pose);
  buffer.set_static_transform("base", "camera", pose);
  (void)buffer.set_transform("other_root", "lonely", std::chrono::seconds(1), pose);
  const char* frames[] = {"world", "base", "camera", "lonely", "nowhere", ""};
  const std::string target = frames[*rc::gen::inRange(0, 6)];
  const std::string source = frames[*rc::gen::inRange(0, 6)];
  const auto t = std::chrono::milliseconds(*rc::gen::inRange(-1000, 4000));
  quatframe::Availability why;
  const auto got = buffer.try_lookup(target, source, t, &why);
  const std::optional<ErrorCode> from_throw = thrown([&] { return buffer.lookup(target, source, t); });
  RC_ASSERT(got.has_value() == !from_throw.has_value());
  if (from_throw) RC_ASSERT(why.code == *from_throw);
  quatframe::Availability why_latest;
  const auto latest = buffer.try_lookup(target, source, FB::Latest{}, &why_latest);
  const std::optional<ErrorCode> latest_throw = thrown([&] { return buffer.lookup(target, source, FB::Latest{}); });
  RC_ASSERT(latest.has_value() == !latest_throw.has_value());
  if (latest_throw) RC_ASSERT(why_latest.code == *latest_throw);
}

TEST(TryForms, TheIssuesMixedBadMatrix) {
  // A 4×4 matrix with a non-orthonormal rotation block AND a NaN translation: from_matrix threw
  // non_finite, try_from_matrix returned not_orthonormal (the checks ran in another order in
  // rigid_transform.hpp and transform.hpp). Now both apply rigid_transform_matrix_problem.
  M4 h = M4::Identity();
  h(0, 1) = 1e-3;
  h(1, 3) = L::quiet_NaN();
  const auto r = Tf::try_from_matrix(h);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(), ErrorCode::non_finite);
  EXPECT_EQ(qf_test::code_of([&] { (void)Tf::from_matrix(h); }), ErrorCode::non_finite);
  EXPECT_EQ(quatframe::rigid_transform_matrix_problem(h), ErrorCode::non_finite);
}

}  // namespace
