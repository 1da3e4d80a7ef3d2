// Built with -fno-exceptions (tests/CMakeLists.txt): every validating constructor and conversion
// has a try_ form that reports the ErrorCode instead of throwing, and gives the same rotation as
// the throwing form on good input. Prints each failed check; exit 0 when all hold.
#include <cmath>
#include <cstdio>
#include <limits>

#include <quatframe/core.hpp>

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "this test must be built with -fno-exceptions"
#endif

namespace {

struct A {};
struct B {};
using quatframe::ErrorCode;
using R = quatframe::FrameRotation<B, A>;
using V = quatframe::Vector3<double>;
using M = quatframe::Matrix3<double>;
using Q = quatframe::Quaternion<double>;

int failures = 0;

void expect(bool ok, const char* what) {
  if (!ok) {
    std::printf("FAILED: %s\n", what);
    ++failures;
  }
}

template <typename V>
void expect_error(const quatframe::Result<V>& r, ErrorCode code, const char* what) {
  if (r.has_value()) {
    std::printf("FAILED: %s: a value, expected %s\n", what, quatframe::error_name(code));
    ++failures;
  } else if (r.error() != code) {
    std::printf("FAILED: %s: %s, expected %s\n", what, quatframe::error_name(r.error()), quatframe::error_name(code));
    ++failures;
  }
}

bool same(const R& a, const R& b) { return a.quaternion().wxyz() == b.quaternion().wxyz(); }

}  // namespace

int main() {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double pi = std::acos(-1.0);
  // Good input: the very rotation of the throwing form.
  const Q q(0.5, -0.5, -0.5, 0.5);
  expect(same(*R::try_from_quaternion(q), R::from_quaternion(q)), "try_from_quaternion equals from_quaternion");
  expect(same(*R::try_from_quaternion(Q(1 + 1e-9, 0, 0, 0)), R::identity()), "try_from_quaternion normalises");
  const M m = R::from_quaternion(q).matrix();
  expect(same(*R::try_from_matrix(m), R::from_matrix(m)), "try_from_matrix equals from_matrix");
  expect(same(*R::try_from_axis_angle(V(0, 0, 1), pi / 2), R::from_axis_angle(V(0, 0, 1), pi / 2)),
         "try_from_axis_angle equals from_axis_angle");
  expect(same(*R::try_from_rotation_vector(V(0.1, 0.2, 0.3)), R::from_rotation_vector(V(0.1, 0.2, 0.3))),
         "try_from_rotation_vector equals from_rotation_vector");
  const auto zyx = quatframe::EulerSequence::zyx();
  const auto intrinsic = quatframe::EulerFrame::intrinsic;
  expect(same(*R::try_from_euler(V(-pi / 2, pi / 2, 0), zyx, intrinsic), R::from_euler(V(-pi / 2, pi / 2, 0), zyx, intrinsic)),
         "try_from_euler equals from_euler");
  expect(same(*R::try_from_mrp(V(0.1, 0, 0)), R::from_mrp(V(0.1, 0, 0))), "try_from_mrp equals from_mrp");
  expect(same(*R::try_from_gibbs(V(0, 2, 0)), R::from_gibbs(V(0, 2, 0))), "try_from_gibbs equals from_gibbs");
  expect(*R::from_gibbs(V(0, 2, 0)).try_to_gibbs() == R::from_gibbs(V(0, 2, 0)).to_gibbs(), "try_to_gibbs equals to_gibbs");
  expect(*quatframe::EulerSequence::try_parse("ZXZ") == quatframe::EulerSequence::parse("zxz"), "try_parse");
  // Bad input: the ErrorCode the throwing form throws (tests/frame_rotation_test.cpp checks that
  // they agree with exceptions enabled).
  expect_error(R::try_from_quaternion(Q(nan, 0, 0, 0)), ErrorCode::non_finite, "NaN quaternion");
  expect_error(R::try_from_quaternion(Q(0, 0, 0, 0)), ErrorCode::zero_norm, "zero quaternion");
  expect_error(R::try_from_quaternion(Q(1.1, 0, 0, 0)), ErrorCode::not_unit, "quaternion of norm 1.1");
  M reflection = M::Identity();
  reflection(2, 2) = -1;
  expect_error(R::try_from_matrix(reflection), ErrorCode::reflection, "reflection");
  expect_error(R::try_from_matrix(M(2 * M::Identity())), ErrorCode::not_orthonormal, "scaled matrix");
  M with_nan = M::Identity();
  with_nan(1, 2) = nan;
  expect_error(R::try_from_matrix(with_nan), ErrorCode::non_finite, "matrix with NaN");
  expect_error(R::try_from_axis_angle(V(0, 0, 0), 1.0), ErrorCode::zero_norm, "zero axis");
  expect_error(R::try_from_axis_angle(V(0, 0, 2), 1.0), ErrorCode::not_unit, "axis of norm 2");
  expect_error(R::try_from_axis_angle(V(0, 0, 1), inf), ErrorCode::non_finite, "infinite angle");
  expect_error(R::try_from_rotation_vector(V(std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0)), ErrorCode::non_finite, "rotation vector overflowing");
  expect_error(R::try_from_euler(V(0, nan, 0), zyx, intrinsic), ErrorCode::non_finite, "NaN Euler angle");
  expect_error(R::try_from_mrp(V(inf, 0, 0)), ErrorCode::non_finite, "infinite MRP");
  expect_error(R::try_from_gibbs(V(nan, 0, 0)), ErrorCode::non_finite, "NaN Gibbs vector");
  expect_error(R::from_quaternion(Q(0, 1, 0, 0)).try_to_gibbs(), ErrorCode::singular, "Gibbs vector of a half turn");
  expect_error(quatframe::EulerSequence::try_parse("zzx"), ErrorCode::unknown_sequence, "sequence zzx");
  Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
  h(3, 0) = 1;
  expect_error(quatframe::FrameTransform<B, A>::try_from_matrix(h), ErrorCode::not_orthonormal, "last row not 0 0 0 1");
  h = Eigen::Matrix4d::Identity();
  h(0, 3) = nan;
  expect_error(quatframe::FrameTransform<B, A>::try_from_matrix(h), ErrorCode::non_finite, "NaN translation");
  h(0, 3) = 1;
  expect((*quatframe::FrameTransform<B, A>::try_from_matrix(h) * quatframe::Point<A>(0, 0, 0)).x() == 1,
         "try_from_matrix of a transform");
  std::printf("%s\n", failures == 0 ? "every try_ form reported what the throwing form throws" : "failures above");
  return failures == 0 ? 0 : 1;
}
