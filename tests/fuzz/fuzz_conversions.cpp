// libFuzzer target: the conversion chain. Arbitrary bytes become a representation's numbers
// (any double, NaN, Inf, huge); the library either rejects them with quatframe::Error — and then
// they were invalid — or accepts them, and then every representation of the rotation is finite
// and converts back to the same rotation.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <quatframe/quatframe.hpp>

#include "fuzz_input.hpp"

namespace {
struct A {};
struct B {};
using R = quatframe::FrameRotation<B, A>;
using V = quatframe::Vector3<double>;

using fuzz::Bytes;
using fuzz::require;

bool finite(const quatframe::Quaternion<double>& q) { return q.wxyz().allFinite(); }
bool same(const R& a, const R& b) { return quatframe::angular_distance(a, b) <= 1e-9; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  const int format = in.byte() % 7;
  static const char* const names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                      "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  const auto seq = quatframe::EulerSequence::parse(names[in.byte() % 12]);
  const auto frame = in.byte() % 2 ? quatframe::EulerFrame::intrinsic : quatframe::EulerFrame::extrinsic;
  double v[9];
  for (double& x : v) x = in.number();
  R r;
  try {
    switch (format) {
      case 0: {
        const quatframe::Quaternion<double> q(v[0], v[1], v[2], v[3]);
        r = R::from_quaternion(q);
        require(std::abs(q.norm() - 1) <= quatframe::default_tolerance<double>());
        break;
      }
      case 1: {
        quatframe::Matrix3<double> m;
        m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
        r = R::from_matrix(m);
        require(m.allFinite() && m.determinant() > 0);
        break;
      }
      case 2:
        r = R::from_axis_angle(V(v[0], v[1], v[2]), v[3]);
        require(std::isfinite(v[3]) && std::abs(V(v[0], v[1], v[2]).norm() - 1) <= 1e-6);
        break;
      case 3:
        r = R::from_rotation_vector(V(v[0], v[1], v[2]));
        break;
      case 4:
        r = R::from_euler(V(v[0], v[1], v[2]), seq, frame);
        break;
      case 5:
        r = R::from_mrp(V(v[0], v[1], v[2]));
        break;
      default:
        r = R::from_gibbs(V(v[0], v[1], v[2]));
        break;
    }
  } catch (const quatframe::Error&) {
    return 0;  // rejected
  }
  // Accepted: a unit, finite rotation, and every representation of it is finite and goes back.
  require(finite(r.quaternion()) && std::abs(r.quaternion().norm() - 1) <= 1e-12);
  const auto m = r.matrix();
  require(m.allFinite());
  require(same(R::from_matrix(m), r));
  const auto aa = r.to_axis_angle();
  require(aa.axis.allFinite() && std::isfinite(aa.angle));
  require(same(R::from_axis_angle(aa.axis, aa.angle), r));
  require(same(R::from_rotation_vector(r.to_rotation_vector()), r));
  require(same(R::from_mrp(r.to_mrp()), r));
  try {
    require(same(R::from_gibbs(r.to_gibbs()), r));
  } catch (const quatframe::Error& e) {
    require(e.code() == quatframe::ErrorCode::singular);
  }
  const auto e = r.to_euler(seq, frame);
  require(e.angles.allFinite());
  require(same(R::from_euler(e.angles, seq, frame), r));
  return 0;
}
