// libFuzzer target: the calculus layer. Arbitrary bytes become tangent vectors, quaternions,
// direction pairs, weights and spline keys (any double: NaN, Inf, huge, subnormal). The
// validating functions either throw quatframe::Error or return finite results — unit
// rotations, residuals ≥ 0 — and Exp/Log/Jacobians stay finite for tangent vectors of moderate
// size (they are documented unchecked, so only finite inputs below 1e6 are fed to them).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <quatframe/quatframe.hpp>

#include "fuzz_input.hpp"

namespace {
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
namespace so3 = quatframe::so3;

struct Bytes : fuzz::Bytes {
  V vec() {
    const double x = number(), y = number(), z = number();
    return V(x, y, z);
  }
};
using fuzz::require;
bool unit(const Q& q) { return q.wxyz().allFinite() && std::abs(q.norm() - 1) <= 1e-12; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{{data, size}};
  const int what = in.byte() % 5;
  const auto form = in.byte() % 2 ? so3::Perturbation::right : so3::Perturbation::left;
  try {
    switch (what) {
      case 0: {  // Exp, Log and the Jacobians on a moderate tangent vector
        const V phi = in.vec();
        if (!phi.allFinite() || phi.cwiseAbs().maxCoeff() > 1e6) return 0;
        const Q q = so3::exp(phi);
        require(unit(q));
        quatframe::Matrix3<double> j;
        const V back = so3::log(q, form, j);
        require(back.allFinite() && back.norm() <= 3.1415926535897936);
        require(j.allFinite());
        require(so3::right_jacobian(phi).allFinite() && so3::left_jacobian(phi).allFinite());
        require(quatframe::angular_distance(so3::exp(back), q) <= 1e-9);
        break;
      }
      case 1: {  // Wahba alignment on up to 8 pairs
        const int n = in.byte() % 8;
        std::vector<V> a, b;
        std::vector<double> w;
        for (int i = 0; i < n; ++i) {
          a.push_back(in.vec());
          b.push_back(in.vec());
          w.push_back(in.number());
        }
        const auto r = quatframe::align_directions(a, b, in.byte() % 2 ? w : std::vector<double>{});
        require(unit(r.rotation));
        require(!(r.rssd < 0));  // may be Inf for huge inputs, never negative
        break;
      }
      case 2: {  // the minimal rotation between two directions
        const V a = in.vec(), b = in.vec();
        const Q q = quatframe::minimal_rotation(a, b);
        require(unit(q));
        const V moved = quatframe::matrix_from_quaternion(q) * a.normalized();
        if (a.allFinite() && a.norm() > 1e-150 && a.norm() < 1e150 && b.norm() > 1e-150 && b.norm() < 1e150) {
          require((moved - b.normalized()).norm() <= 1e-12);
        }
        break;
      }
      case 3: {  // chordal and geodesic means
        const int n = in.byte() % 6;
        std::vector<Q> qs;
        std::vector<double> w;
        for (int i = 0; i < n; ++i) {
          const double a = in.number(), b = in.number(), c = in.number(), d = in.number();
          qs.emplace_back(a, b, c, d);
          w.push_back(in.number());
        }
        require(unit(quatframe::chordal_mean(qs, w)));
        const auto g = quatframe::geodesic_mean(qs, w, 20);
        require(unit(g.mean));
        break;
      }
      default: {  // a rotation spline through up to 5 keys
        const int n = in.byte() % 6;
        std::vector<double> times;
        std::vector<Q> keys;
        for (int i = 0; i < n; ++i) {
          times.push_back(in.number());
          const double a = in.number(), b = in.number(), c = in.number(), d = in.number();
          keys.emplace_back(a, b, c, d);
        }
        const quatframe::QuaternionSpline<double> spline(times, keys);
        const double t = in.number();
        const Q q = spline.rotation(t);
        require(unit(q));
        break;
      }
    }
  } catch (const quatframe::Error&) {
    // Rejected with a typed error: fine.
  }
  return 0;
}
