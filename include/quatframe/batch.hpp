// quatframe batch: many vectors or rotations at once, over contiguous memory. Hot paths: nothing
// is validated (the rotations must be unit), nothing allocates, nothing throws.
//
// Layouts: array of structures (AoS) `x0 y0 z0 x1 y1 z1 …`, quaternions `w0 x0 y0 z0 w1 …`
// (scalar first, as everywhere in quatframe); structure of arrays (SoA) as separate x, y, z arrays.
//
// For float and double these are compiled functions of the batch component (CMake target
// quatframe::batch, src/batch/): each has a version per instruction set (baseline x86-64, AVX2 +
// FMA, AVX-512), and one dispatcher picks the best the CPU has at run time, so that a program
// built for baseline x86-64 uses AVX-512 where it runs on it, and translation units built with
// different -m flags share one definition. Nothing in this header depends on compiler flags.
// Other scalar types (long double, automatic-differentiation scalars) take the header templates
// below, plain loops.
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>

#include "detail/batch_kernels.hpp"
#include "euler.hpp"
#include "frame_rotation.hpp"
#include "matrix.hpp"
#include "transform.hpp"

namespace quatframe {

/// The instruction sets the batch component has kernels for.
enum class BatchTarget { baseline, avx2, avx512 };

/// The target the batch functions use now: the best this CPU has, unless the environment variable
/// QUATFRAME_BATCH_TARGET (baseline, avx2, avx512; read once, at the first batch call) or
/// set_batch_target chose another that the CPU has.
[[nodiscard]] BatchTarget batch_target() noexcept;
/// Whether this CPU (and its operating system) can run `target`'s kernels.
[[nodiscard]] bool batch_target_supported(BatchTarget target) noexcept;
/// Makes every later batch call, in any thread, use `target`; returns false and changes nothing
/// when the CPU cannot run it. For tests and measurements: the default is already the best.
[[nodiscard]] bool set_batch_target(BatchTarget target) noexcept;
/// "baseline", "avx2" or "avx512".
[[nodiscard]] const char* batch_target_name(BatchTarget target) noexcept;

namespace detail {
template <typename T>
inline constexpr bool compiled_batch_scalar = std::is_same_v<T, float> || std::is_same_v<T, double>;
template <typename T>
using if_header_batch = std::enable_if_t<!compiled_batch_scalar<T>, int>;
}  // namespace detail

/// out[i] = ^A_B q · in[i] for n AoS vectors (coordinates in A → in B), through the matrix of q,
/// computed once. `in` and `out` may be the same array. With AVX2 or AVX-512 and more than 8 MiB
/// of output, the output is written with streaming stores (it would not stay in cache).
void transform_vectors(const Quaternion<double>& q_A_B, const double* in_xyz, double* out_xyz, std::size_t n) noexcept;
void transform_vectors(const Quaternion<float>& q_A_B, const float* in_xyz, float* out_xyz, std::size_t n) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void transform_vectors(const Quaternion<T>& q_A_B, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
  detail::rotate_aos(matrix_from_quaternion(q_A_B), in_xyz, out_xyz, 0, n);
}

/// The same for SoA vectors: (x[i], y[i], z[i]) → (ox[i], oy[i], oz[i]).
void transform_vectors(const Quaternion<double>& q_A_B, const double* x, const double* y, const double* z, double* ox,
                       double* oy, double* oz, std::size_t n) noexcept;
void transform_vectors(const Quaternion<float>& q_A_B, const float* x, const float* y, const float* z, float* ox,
                       float* oy, float* oz, std::size_t n) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void transform_vectors(const Quaternion<T>& q_A_B, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                       std::size_t n) noexcept {
  detail::rotate_soa(matrix_from_quaternion(q_A_B), x, y, z, ox, oy, oz, n);
}

/// out[i] = q[i] ⊗ in[i] ⊗ q[i]* for n AoS vectors, each with its own unit quaternion (`q_wxyz`
/// holds 4n scalars, scalar first): v + 2w(u × v) + 2u × (u × v). Streaming stores above 8 MiB of
/// output, as for one rotation.
void transform_vectors(const double* q_wxyz, const double* in_xyz, double* out_xyz, std::size_t n) noexcept;
void transform_vectors(const float* q_wxyz, const float* in_xyz, float* out_xyz, std::size_t n) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void transform_vectors(const T* q_wxyz, const T* in_xyz, T* out_xyz, std::size_t n) noexcept {
  detail::rotate_each_aos(q_wxyz, in_xyz, out_xyz, 0, n);
}

/// Euler angles (3n, in sequence order) of n unit quaternions ^A_B q (4n, scalar first); see
/// euler_from_quaternion for the ranges and the gimbal-lock rule. `gimbal_lock` (n flags) may be
/// null; a flag is set when the middle angle is within `lock_tolerance` (radians) of its lock.
/// Blocks of 8 (double) or 16 (float) quaternions share their 3 × 8 or 3 × 16 atan2 calls, which
/// the compiled kernels send to SLEEF's SIMD atan2 (2, 4 or 8 doubles per register by target;
/// the tail goes one at a time). The results are those of euler_from_quaternion on each
/// quaternion to within an ulp: SLEEF's atan2 is within 1 ulp of the true angle, the header's
/// (detail/atan2.hpp, the scalar call's) within 0.9.
void euler_from_quaternions(const double* q_wxyz, double* angles, std::size_t n, EulerSequence sequence,
                            EulerFrame frame, bool* gimbal_lock = nullptr,
                            double lock_tolerance = gimbal_lock_tolerance<double>()) noexcept;
void euler_from_quaternions(const float* q_wxyz, float* angles, std::size_t n, EulerSequence sequence, EulerFrame frame,
                            bool* gimbal_lock = nullptr,
                            float lock_tolerance = gimbal_lock_tolerance<float>()) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void euler_from_quaternions(const T* q_wxyz, T* angles, std::size_t n, EulerSequence sequence, EulerFrame frame,
                            bool* gimbal_lock = nullptr, T lock_tolerance = gimbal_lock_tolerance<T>()) noexcept {
  detail::euler_blocks<detail::OneByOneAtan2>(q_wxyz, angles, n, detail::EulerPlan(sequence, frame), gimbal_lock,
                                              lock_tolerance);
}

/// out[i] = a[i] ⊗ b[i] for n pairs of quaternions (4n each, scalar first): with a[i] = ^B_C q and
/// b[i] = ^A_B q, out[i] = ^A_C q (the seed's order, right to left). `out` may be `a` or `b`. Not renormalised (a batch
/// of products of unit quaternions is unit to a few ε; FrameRotation's product renormalises).
void compose_rotations(const double* a_wxyz, const double* b_wxyz, double* out_wxyz, std::size_t n) noexcept;
void compose_rotations(const float* a_wxyz, const float* b_wxyz, float* out_wxyz, std::size_t n) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void compose_rotations(const T* a_wxyz, const T* b_wxyz, T* out_wxyz, std::size_t n) noexcept {
  detail::compose_plain(a_wxyz, b_wxyz, out_wxyz, 0, n);
}

/// Matrices ^A_B M (9n, each row by row) of n unit quaternions ^A_B q (4n, scalar first); see
/// matrix_from_quaternion.
void matrices_from_quaternions(const double* q_wxyz, double* m_rows, std::size_t n) noexcept;
void matrices_from_quaternions(const float* q_wxyz, float* m_rows, std::size_t n) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void matrices_from_quaternions(const T* q_wxyz, T* m_rows, std::size_t n) noexcept {
  detail::matrices_plain(q_wxyz, m_rows, n);
}

/// Quaternions ^A_B q (4n, scalar first) of n rotation matrices ^A_B M (9n, each row by row), by
/// quaternion_from_matrix_unchecked: the matrices are not validated and the results not
/// normalised (unit to a few ε for an orthonormal input).
void quaternions_from_matrices(const double* m_rows, double* q_wxyz, std::size_t n) noexcept;
void quaternions_from_matrices(const float* m_rows, float* q_wxyz, std::size_t n) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void quaternions_from_matrices(const T* m_rows, T* q_wxyz, std::size_t n) noexcept {
  detail::quaternions_from_matrices_plain(m_rows, q_wxyz, n);
}

/// Frame quaternions (4n, scalar first) of n sets of Euler angles (3n); see quaternion_from_euler.
/// Angles must be finite (not checked).
void quaternions_from_euler(const double* angles, double* q_wxyz, std::size_t n, EulerSequence sequence,
                            EulerFrame frame) noexcept;
void quaternions_from_euler(const float* angles, float* q_wxyz, std::size_t n, EulerSequence sequence,
                            EulerFrame frame) noexcept;
template <typename T, detail::if_header_batch<T> = 0>
void quaternions_from_euler(const T* angles, T* q_wxyz, std::size_t n, EulerSequence sequence,
                            EulerFrame frame) noexcept {
  detail::quaternions_from_euler_plain(angles, q_wxyz, n, sequence, frame);
}

// Eigen forms. A 3 × N matrix (Matrix3X, or a Map of a buffer) holds one vector per column: the
// AoS layout x0 y0 z0 x1 …; an N × 3 matrix (column-major) holds one per row: the SoA layout, x
// then y then z. A 4 × N matrix holds one quaternion (w x y z) per column. Any unit-inner-stride
// block binds (Eigen::Ref); sizes that differ ::quatframe::detail::raise(size_mismatch), before anything is
// written.

template <typename T>
using Matrix3X = Eigen::Matrix<T, 3, Eigen::Dynamic>;
template <typename T>
using MatrixX3 = Eigen::Matrix<T, Eigen::Dynamic, 3>;
template <typename T>
using Matrix4X = Eigen::Matrix<T, 4, Eigen::Dynamic>;

namespace detail {
template <typename T>
struct non_deduced {
  using type = T;
};
template <typename T>
using non_deduced_t = typename non_deduced<T>::type;

inline void require_same_size(Eigen::Index a, Eigen::Index b, const char* what) {
  if (a != b) {
    ::quatframe::detail::raise(ErrorCode::size_mismatch, std::string(what) + ": " + std::to_string(a) + " in, " +
                                                             std::to_string(b) + " out (they must be equal)");
  }
}
}  // namespace detail

/// out.col(i) = ^A_B q · in.col(i) (coordinates in A → in B), for 3 × N matrices; as the pointer
/// form when the columns are contiguous, column by column otherwise. `in` and `out` may be one.
template <typename T>
void transform_columns(const Quaternion<T>& q_A_B, const detail::non_deduced_t<Eigen::Ref<const Matrix3X<T>>>& in,
                       detail::non_deduced_t<Eigen::Ref<Matrix3X<T>>> out) {
  detail::require_same_size(in.cols(), out.cols(), "transform_columns: numbers of columns differ");
  if (in.outerStride() == 3 && out.outerStride() == 3) {
    transform_vectors(q_A_B, in.data(), out.data(), static_cast<std::size_t>(in.cols()));
    return;
  }
  const Matrix3<T> m = matrix_from_quaternion(q_A_B);
  for (Eigen::Index i = 0; i < in.cols(); ++i) out.col(i) = m * in.col(i);
}

/// out.row(i) = (^A_B q · in.row(i)ᵀ)ᵀ for N × 3 column-major matrices (the SoA layout).
template <typename T>
void transform_rows(const Quaternion<T>& q_A_B, const detail::non_deduced_t<Eigen::Ref<const MatrixX3<T>>>& in,
                    detail::non_deduced_t<Eigen::Ref<MatrixX3<T>>> out) {
  detail::require_same_size(in.rows(), out.rows(), "transform_rows: numbers of rows differ");
  transform_vectors(q_A_B, in.col(0).data(), in.col(1).data(), in.col(2).data(), out.col(0).data(), out.col(1).data(),
                    out.col(2).data(), static_cast<std::size_t>(in.rows()));
}

/// out.col(i) = q.col(i) ⊗ in.col(i) ⊗ q.col(i)*: one unit quaternion per vector (4 × N, w x y z;
/// a Matrix4X, a Map, or any 4-row expression, the scalar type taken from it).
template <typename DerivedQ, typename T = typename DerivedQ::Scalar>
void transform_columns(const Eigen::MatrixBase<DerivedQ>& quaternions,
                       const detail::non_deduced_t<Eigen::Ref<const Matrix3X<T>>>& in,
                       detail::non_deduced_t<Eigen::Ref<Matrix3X<T>>> out) {
  static_assert(DerivedQ::RowsAtCompileTime == 4 || DerivedQ::RowsAtCompileTime == Eigen::Dynamic,
                "transform_columns: the quaternions are the columns of a 4 x N matrix (w x y z)");
  if (quaternions.rows() != 4) {
    ::quatframe::detail::raise(ErrorCode::size_mismatch, "transform_columns: quaternions need 4 rows (w x y z), got " +
                                                             std::to_string(quaternions.rows()));
  }
  const Eigen::Ref<const Matrix4X<T>> q_wxyz(quaternions.derived());
  detail::require_same_size(q_wxyz.cols(), in.cols(), "transform_columns: quaternions and vectors differ in number");
  detail::require_same_size(in.cols(), out.cols(), "transform_columns: numbers of columns differ");
  if (q_wxyz.outerStride() == 4 && in.outerStride() == 3 && out.outerStride() == 3) {
    transform_vectors(q_wxyz.data(), in.data(), out.data(), static_cast<std::size_t>(in.cols()));
    return;
  }
  for (Eigen::Index i = 0; i < in.cols(); ++i) {
    const auto c = q_wxyz.col(i);
    out.col(i) = transform(Quaternion<T>(c(0), c(1), c(2), c(3)), Vector3<T>(in.col(i)));
  }
}

// ---- Typed forms: arrays of FrameVector and FrameRotation (a pointer and a count, as a span) ----
// The frames are checked at compile time; the data go to the same kernels without a copy
// (FrameVector<F, K, T> is laid out as three T, FrameRotation as four: asserted below).

namespace detail {
template <typename T, typename F, typename K>
const T* coords_of(const FrameVector<F, K, T>* v) noexcept {
  static_assert(sizeof(FrameVector<F, K, T>) == 3 * sizeof(T) && std::is_standard_layout_v<FrameVector<F, K, T>>,
                "quatframe: FrameVector is expected to be three scalars");
  return reinterpret_cast<const T*>(v);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast): layout asserted
}
template <typename T, typename F, typename K>
T* coords_of(FrameVector<F, K, T>* v) noexcept {
  return const_cast<T*>(coords_of(static_cast<const FrameVector<F, K, T>*>(v)));  // NOLINT
}
template <typename T, typename To, typename From>
const T* wxyz_of(const FrameRotation<To, From, T>* r) noexcept {
  static_assert(
      sizeof(FrameRotation<To, From, T>) == 4 * sizeof(T) && std::is_standard_layout_v<FrameRotation<To, From, T>>,
      "quatframe: FrameRotation is expected to be four scalars (w x y z)");
  return reinterpret_cast<const T*>(r);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast): layout asserted
}
}  // namespace detail

/// out[i] = rotation · in[i] for n points or directions of From, written as To. `in` and `out`
/// may be one array only when From and To are the same type.
template <typename To, typename From, typename T, typename FIn, typename FOut, typename KIn, typename KOut>
void transform_vectors(const FrameRotation<To, From, T>& rotation, const FrameVector<FIn, KIn, T>* in,
                       FrameVector<FOut, KOut, T>* out, std::size_t n) noexcept {
  static_assert(std::is_same_v<FIn, From>, "quatframe: the input vectors are not in the rotation's From frame");
  static_assert(std::is_same_v<FOut, To>, "quatframe: the output vectors are not in the rotation's To frame");
  static_assert(std::is_same_v<KIn, KOut>, "quatframe: a rotation keeps a point a point and a direction a direction");
  transform_vectors(rotation.quaternion(), detail::coords_of(in), detail::coords_of(out), n);
}

/// out[i] = transform · in[i]: points are rotated and moved, directions only rotated.
template <typename To, typename From, typename T, typename FIn, typename FOut, typename KIn, typename KOut>
void transform_vectors(const FrameTransform<To, From, T>& transform, const FrameVector<FIn, KIn, T>* in,
                       FrameVector<FOut, KOut, T>* out, std::size_t n) noexcept {
  static_assert(std::is_same_v<FIn, From>, "quatframe: the input vectors are not in the transform's From frame");
  static_assert(std::is_same_v<FOut, To>, "quatframe: the output vectors are not in the transform's To frame");
  static_assert(std::is_same_v<KIn, KOut>, "quatframe: a transform keeps a point a point and a direction a direction");
  transform_vectors(transform.rigid_transform().rotation, detail::coords_of(in), detail::coords_of(out), n);
  if constexpr (std::is_same_v<KIn, point_kind>) {
    T* o = detail::coords_of(out);
    const Vector3<T>& t = transform.rigid_transform().translation;
    for (std::size_t i = 0; i < n; ++i) {
      o[3 * i] += t.x();
      o[3 * i + 1] += t.y();
      o[3 * i + 2] += t.z();
    }
  }
}

/// out[i] = a[i] · b[i] for FrameRotation<C, B> and FrameRotation<B, A>: out[i] is
/// FrameRotation<C, A>. Each product is unit to a few ε (one product, not renormalised).
template <typename C, typename B, typename B2, typename A, typename C2, typename A2, typename T>
void compose_rotations(const FrameRotation<C, B, T>* a, const FrameRotation<B2, A, T>* b, FrameRotation<C2, A2, T>* out,
                       std::size_t n) noexcept {
  static_assert(std::is_same_v<B, B2>,
                "quatframe: frames do not chain: a[i] is FrameRotation<C, B> and b[i] FrameRotation<B, A>");
  static_assert(!std::is_same_v<B, B2> || (std::is_same_v<C, C2> && std::is_same_v<A, A2>),
                "quatframe: the output is FrameRotation<C, A> for a[i] of <C, B> and b[i] of <B, A>");
  compose_rotations(detail::wxyz_of(a), detail::wxyz_of(b),
                    const_cast<T*>(detail::wxyz_of(static_cast<const FrameRotation<C2, A2, T>*>(out))),  // NOLINT
                    n);
}

/// Euler angles of n FrameRotation<To, From> (angles: 3n), as euler_from_quaternions.
template <typename To, typename From, typename T>
void euler_from_rotations(const FrameRotation<To, From, T>* rotations, T* angles, std::size_t n, EulerSequence sequence,
                          EulerFrame frame, bool* gimbal_locks = nullptr,
                          T lock_tolerance = gimbal_lock_tolerance<T>()) noexcept {
  euler_from_quaternions(detail::wxyz_of(rotations), angles, n, sequence, frame, gimbal_locks, lock_tolerance);
}

}  // namespace quatframe
