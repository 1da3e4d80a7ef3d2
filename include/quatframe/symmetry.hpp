// quatframe representations: rotation symmetry groups (cyclic, dihedral, tetrahedral, octahedral,
// icosahedral), reduction of a rotation against them (crystallography, symmetric objects), and
// real powers of rotations.
//
// A group is listed as frame rotations ^A_B q (the seed's sense: B is A turned by the element),
// each with w ≥ 0 (w = 0: first non-zero of x, y, z positive), the identity first. Since a group
// holds every element's inverse, the same set describes the object's symmetry whichever way its
// rotations are read. Orientation: cyclic and dihedral groups about any unit axis (dihedral: the
// first two-fold axis given, perpendicular to it); the polyhedral groups in scipy's create_group
// orientation — tetrahedral and octahedral with two-fold (T) or four-fold (O) axes along x, y, z
// and three-fold axes along (±1, ±1, ±1); icosahedral with five-fold axes along (0, ±1, ±φ) and
// its cyclic permutations — and `reoriented` turns any group to another orientation.
//
// reduce(q, left, right): the rotation g ⊗ q ⊗ h of smallest angle over g in `left` and h in
// `right`. For an orientation q = ^S_C q (sample S to crystal C), crystal symmetry acts on the
// left (C and C turned by g are the same crystal: ^C_C' ⊗ ^S_C) and sample symmetry on the right.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "axis_angle.hpp"
#include "error.hpp"
#include "so3.hpp"
#include "unit_quaternion.hpp"

namespace quatframe {

namespace detail {
/// The turn by `angle` about the unit axis, exactly (cos, sin of the half angle).
template <typename T>
[[nodiscard]] Quaternion<T> turn(const Vector3<T>& unit_axis, long double angle) {
  const long double h = angle / 2;
  return Quaternion<T>(T(std::cos(h)), Vector3<T>(T(-std::sin(h)) * unit_axis));
}

template <typename T>
void check_order(int n) {
  if (n < 1) raise(ErrorCode::too_few, "a symmetry group's order must be at least 1, got " + std::to_string(n));
}

/// Every product of the generators, each rotation once (q and −q the same), identity first.
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> closure(const std::vector<Quaternion<T>>& generators) {
  std::vector<Quaternion<T>> found = {Quaternion<T>()};
  std::size_t next = 0;
  while (next < found.size()) {
    const Quaternion<T> q = found[next++];
    for (const Quaternion<T>& g : generators) {
      const Quaternion<T> p = canonical(renormalized(g * q));
      bool known = false;
      for (const Quaternion<T>& f : found) {
        if (std::abs(std::abs(p.wxyz().dot(f.wxyz())) - T(1)) < T(1e-6)) {
          known = true;
          break;
        }
      }
      if (!known) found.push_back(p);
    }
  }
  return found;
}
}  // namespace detail

/// C_n: the n turns by 2πk/n about `axis` (unit to `tol`), k = 0 … n−1.
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> cyclic_group(int n, const Vector3<T>& axis,
                                                      const T& tol = default_tolerance<T>()) {
  detail::check_order<T>(n);
  check_unit_axis(axis, tol);
  const Vector3<T> a = axis.normalized();
  std::vector<Quaternion<T>> g;
  g.reserve(static_cast<std::size_t>(n));
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int k = 0; k < n; ++k) g.push_back(canonical(detail::turn(a, 2 * pi * k / n)));
  return g;
}

/// D_n (2n elements): C_n about `axis`, then the n half turns about the axes perpendicular to it at
/// angles πk/n from `two_fold` (unit, perpendicular to axis to `tol`: Error(bad_axes) otherwise).
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> dihedral_group(int n, const Vector3<T>& axis, const Vector3<T>& two_fold,
                                                        const T& tol = default_tolerance<T>()) {
  std::vector<Quaternion<T>> g = cyclic_group(n, axis, tol);
  check_unit_axis(two_fold, tol);
  using std::abs;
  if (!(abs(axis.dot(two_fold)) <= tol)) {
    detail::raise(ErrorCode::bad_axes,
                  "a dihedral group's two-fold axis must be perpendicular to its main axis (dot "
                  "product " +
                      detail::str(T(axis.dot(two_fold))) + ")");
  }
  const Vector3<T> a = axis.normalized();
  const Vector3<T> u = two_fold.normalized();
  const Vector3<T> v = detail::cross(a, u);
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int k = 0; k < n; ++k) {
    const long double phi = pi * k / n;
    const Vector3<T> h = T(std::cos(phi)) * u + T(std::sin(phi)) * v;
    g.push_back(canonical(detail::turn<T>(h.normalized(), pi)));
  }
  return g;
}

/// T (12 elements): the identity, the half turns about x, y, z, the third turns about (±1, ±1, ±1).
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> tetrahedral_group() {
  std::vector<Quaternion<T>> g = {Quaternion<T>(), Quaternion<T>(0, 1, 0, 0), Quaternion<T>(0, 0, 1, 0),
                                  Quaternion<T>(0, 0, 0, 1)};
  for (int s = 0; s < 8; ++s) {
    const T h(0.5);
    g.push_back(Quaternion<T>(h, (s & 1) ? -h : h, (s & 2) ? -h : h, (s & 4) ? -h : h));
  }
  return g;
}

/// O (24 elements): T and the quarter turns about x, y, z and half turns about the face diagonals.
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> octahedral_group() {
  using std::sqrt;
  std::vector<Quaternion<T>> g = tetrahedral_group<T>();
  const T r = sqrt(T(0.5));
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      for (int sign : {1, -1}) {
        Vector4<T> c = Vector4<T>::Zero();
        c(i) = r;
        c(j) = T(sign) * r;
        g.push_back(canonical(Quaternion<T>::from_wxyz(c)));
      }
    }
  }
  return g;
}

/// I (60 elements): the rotations of the icosahedron with vertices (0, ±1, ±φ) and their cyclic
/// permutations (scipy's).
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> icosahedral_group() {
  using std::sqrt;
  const long double golden = (1 + std::sqrt(5.0L)) / 2;
  const long double pi = 3.141592653589793238462643383279502884L;
  const Vector3<T> vertex = Vector3<T>(T(0), T(1), T(golden)).normalized();
  std::vector<Quaternion<T>> generators = {detail::turn<T>(Vector3<T>(1, 0, 0), pi),
                                           detail::turn<T>(Vector3<T>(1, 1, 1).normalized(), 2 * pi / 3),
                                           detail::turn<T>(vertex, 2 * pi / 5)};
  return detail::closure(generators);
}

/// The group of the object turned by q_A_B: each g becomes q ⊗ g ⊗ q⁻¹ (its axes carried by q).
template <typename T>
[[nodiscard]] std::vector<Quaternion<T>> reoriented(const std::vector<Quaternion<T>>& group,
                                                    const Quaternion<T>& q_A_B) {
  std::vector<Quaternion<T>> out;
  out.reserve(group.size());
  for (const Quaternion<T>& g : group) out.push_back(canonical(renormalized(q_A_B.conjugate() * g * q_A_B)));
  return out;
}

/// What reduce found: the reduced rotation and the elements used (indices into the groups).
template <typename T>
struct Reduced {
  Quaternion<T> rotation;  ///< left[left_index] ⊗ q ⊗ right[right_index], w ≥ 0
  std::size_t left_index;
  std::size_t right_index;
};

/// The equivalent rotation g ⊗ q ⊗ h of smallest angle over g ∈ left and h ∈ right (an empty group
/// stands for the identity alone); the first best pair in (left, right) order, as scipy.
template <typename T>
[[nodiscard]] Reduced<T> reduce(const Quaternion<T>& q, const std::vector<Quaternion<T>>& left,
                                const std::vector<Quaternion<T>>& right) {
  using std::abs;
  const std::vector<Quaternion<T>> identity = {Quaternion<T>()};
  const auto& l = left.empty() ? identity : left;
  const auto& r = right.empty() ? identity : right;
  Reduced<T> best{q, 0, 0};
  T best_w(-1);
  for (std::size_t i = 0; i < l.size(); ++i) {
    const Quaternion<T> lq = l[i] * q;
    for (std::size_t j = 0; j < r.size(); ++j) {
      const Quaternion<T> p = lq * r[j];
      const T w = abs(p.w());
      if (w > best_w) {
        best_w = w;
        best = {p, i, j};
      }
    }
  }
  best.rotation = canonical(renormalized(best.rotation));
  return best;
}

namespace detail {
/// Exp(t·φ) for a t·‖φ‖ that overflows: the angle reduced modulo 4π (the quaternion's period)
/// first. Out of line: power's rare branch.
template <typename T>
[[nodiscard]] EIGEN_DONT_INLINE Quaternion<T> power_reduced(const Vector3<T>& phi, const T& t) {
  const T four_pi = constant<T>(12.56637061435917295385057353311801154L);
  const T theta = fast_norm(phi);
  if (!(theta > T(0))) return Quaternion<T>();
  T reduced;
  if constexpr (std::is_floating_point_v<T>) {
    // θ · (t mod 4π/θ): t·θ modulo 4π to the rounding of t·θ itself, also where t·θ overflows.
    reduced = theta * std::fmod(t, four_pi / theta);
  } else {  // an automatic-differentiation scalar keeps its derivative (value exact while |angle| < 4π/ε)
    using Real = base_real_t<T>;
    const T angle = t * theta;
    const Real turns = std::floor(static_cast<Real>(plain_value(angle) / plain_value(four_pi)));
    reduced = angle - T(turns) * four_pi;
  }
  return so3::exp(Vector3<T>(phi * T(reduced / theta)));
}
}  // namespace detail

/// q^t = Exp(t·Log q) for real t: the turn of q (the shorter one, ‖Log q‖ ≤ π) scaled by t about
/// the same axis; q^0 the identity, q^1 = ±q, q^−1 = q⁻¹, q^½ the half turn. q unit (not checked);
/// the result is unit for any finite t (where t·θ overflows, the angle is first reduced modulo
/// 4π, the quaternion's period).
template <typename T>
[[nodiscard]] Quaternion<T> power(const Quaternion<T>& q, const T& t) noexcept(detail::nothrow_scalar<T>) {
  const Vector3<T> phi = so3::log(q);
  // so3::exp is unit for any finite argument (its norm rescaled past 1e154); only a t·θ that
  // overflows (a NaN result) needs the angle reduced first.
  const Quaternion<T> r = so3::exp(Vector3<T>(t * phi));
  if (!(r.w() != r.w())) return r;  // not NaN (a NaN t stays NaN below)
  return detail::power_reduced(phi, t);
}

}  // namespace quatframe
