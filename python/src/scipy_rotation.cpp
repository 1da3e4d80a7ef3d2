// quatframe Python bindings: the compiled half of quatframe.scipy.Rotation, scipy 1.10's
// Rotation on quatframe's kernels. scipy's conventions, not the seed's: a Rotation holds ACTIVE
// quaternions, scalar LAST (x, y, z, w) — the rotation that turns a vector, R(q)·v — and
// upper-case Euler sequences are intrinsic. In quatframe's words: scipy's q is the conjugate of
// the frame rotation ^A_B q of the frame that rotation turns A into, and R(q) = ^B_A M.
// The parts that are numpy indexing or random sampling are in quatframe/scipy.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <quatframe/batch.hpp>
#include <quatframe/quatframe.hpp>

#include "arrays.hpp"

namespace quatframe::python {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kChunk = 256;  // quaternions reordered per kernel call (on the stack)

/// Numbers left uninitialised by the sized constructor: a stack of 1e6 rotations is written once
/// by its kernel, not zeroed first (std::vector would write it twice). One rotation's four
/// numbers live inside the object, so that a single rotation costs no allocation of its own.
class Numbers {
 public:
  explicit Numbers(std::size_t n) : size_(n) {
    if (n > kInline) heap_.reset(new double[n]);  // NOLINT(cppcoreguidelines-owning-memory): uninitialised on purpose
  }
  Numbers(const double* first, std::size_t n) : Numbers(n) { std::copy(first, first + n, data()); }
  Numbers(std::initializer_list<double> values) : Numbers(values.size()) {
    std::copy(values.begin(), values.end(), data());
  }
  Numbers(const Numbers& o) : Numbers(o.data(), o.size()) {}
  Numbers(Numbers&& o) noexcept : heap_(std::move(o.heap_)), size_(o.size_) {
    if (!heap_) std::copy(o.inline_.begin(), o.inline_.begin() + size_, inline_.begin());  // only what was written
  }
  Numbers& operator=(const Numbers& o) { return *this = Numbers(o); }
  Numbers& operator=(Numbers&& o) noexcept {
    heap_ = std::move(o.heap_);
    size_ = o.size_;
    if (!heap_) std::copy(o.inline_.begin(), o.inline_.begin() + size_, inline_.begin());
    return *this;
  }
  ~Numbers() = default;
  [[nodiscard]] double* data() { return heap_ ? heap_.get() : inline_.data(); }
  [[nodiscard]] const double* data() const { return heap_ ? heap_.get() : inline_.data(); }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kInline = 4;
  std::array<double, kInline> inline_;  // NOLINT(cppcoreguidelines-pro-type-member-init): written before read
  std::unique_ptr<double[]> heap_;      // NOLINT(cppcoreguidelines-avoid-c-arrays): sized at run time
  std::size_t size_;
};

/// Stacks of N active quaternions, scalar last, unit to rounding; `single` as scipy's flag.
class ScipyRotation {
 public:
  ScipyRotation(Numbers xyzw, bool single) : xyzw_(std::move(xyzw)), single_(single) {}

  [[nodiscard]] std::size_t size() const { return xyzw_.size() / 4; }
  [[nodiscard]] bool single() const { return single_; }
  [[nodiscard]] const double* data() const { return xyzw_.data(); }
  [[nodiscard]] double* data() { return xyzw_.data(); }
  [[nodiscard]] const Numbers& storage() const { return xyzw_; }

 private:
  Numbers xyzw_;
  bool single_ = true;
};

/// Runs kernel(wxyz, first, count) over the stack in chunks of quaternions reordered to
/// (w, x, y, z), conjugated when `conjugate` (the frame rotation ^A_B q of quatframe's kernels).
template <typename Kernel>
void for_wxyz_chunks(const ScipyRotation& r, bool conjugate, Kernel&& kernel) {
  std::array<double, 4 * kChunk> wxyz;  // NOLINT(cppcoreguidelines-pro-type-member-init): written before read
  const double s = conjugate ? -1.0 : 1.0;
  const double* q = r.data();
  for (std::size_t first = 0; first < r.size(); first += kChunk) {
    const std::size_t count = std::min(kChunk, r.size() - first);
    for (std::size_t i = 0; i < count; ++i) {
      const double* p = q + 4 * (first + i);
      wxyz[4 * i] = p[3];
      wxyz[4 * i + 1] = s * p[0];
      wxyz[4 * i + 2] = s * p[1];
      wxyz[4 * i + 3] = s * p[2];
    }
    kernel(wxyz.data(), first, count);
  }
}

/// Stores n quaternions given as (w, x, y, z), conjugated when `conjugate`, as scipy's (x, y, z, w).
void store_from_wxyz(const double* wxyz, double* xyzw, std::size_t n, bool conjugate) {
  const double s = conjugate ? -1.0 : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    xyzw[4 * i] = s * wxyz[4 * i + 1];
    xyzw[4 * i + 1] = s * wxyz[4 * i + 2];
    xyzw[4 * i + 2] = s * wxyz[4 * i + 3];
    xyzw[4 * i + 3] = wxyz[4 * i];
  }
}

/// Writes q as scipy's (x, y, z, w).
void put_xyzw(double* out, const Quaternion<double>& q) {
  out[0] = q.x();
  out[1] = q.y();
  out[2] = q.z();
  out[3] = q.w();
}

/// (N, …) or (…) as scipy shapes its results: the leading N only for a stack.
std::vector<py::ssize_t> result_shape(const ScipyRotation& r, std::initializer_list<py::ssize_t> tail) {
  return stack_shape(r.size(), r.single(), tail);
}

/// The leading count of a (width,) or (N, width) array, or -1 when the shape is neither.
py::ssize_t rows_of(const py::array& a, py::ssize_t width, bool& single) {
  if (a.ndim() == 1 && a.shape(0) == width) {
    single = true;
    return 1;
  }
  if (a.ndim() == 2 && a.shape(1) == width) {
    single = false;
    return a.shape(0);
  }
  return -1;
}

// ---------------------------------------------------------------- construction

/// ‖q‖ of scipy's (x, y, z, w), summed in that order (scipy's bits), or through q / max|qₖ| when
/// the plain sum of squares overflows or underflows: (1e300, 0, 0, 0) and (1e-310, 0, 0, 0) are
/// finite, non-zero quaternions (scipy 1.10 makes the first zero and calls the second zero).
/// NaN for a NaN or an infinity; 0 only for the zero quaternion.
double xyzw_norm(const double* q) {
  const double plain = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (plain < std::numeric_limits<double>::infinity() && plain > 1e-150) return plain;
  const double largest = std::max(std::max(std::abs(q[0]), std::abs(q[1])), std::max(std::abs(q[2]), std::abs(q[3])));
  if (!(largest < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::quiet_NaN();
  if (largest == 0.0) return 0.0;
  const double a = q[0] / largest, b = q[1] / largest, c = q[2] / largest, d = q[3] / largest;
  return largest * std::sqrt(a * a + b * b + c * c + d * d);
}

/// q / ‖q‖ in place (q has 4 finite numbers, not all zero): through q / max|qₖ| when ‖q‖ itself
/// is out of range, where q / ‖q‖ would overflow or lose its precision.
void normalize_xyzw(double* q, double norm) {
  if (norm < std::numeric_limits<double>::infinity() && norm > 1e-150) {
    for (int k = 0; k < 4; ++k) q[k] /= norm;
    return;
  }
  const double largest = std::max(std::max(std::abs(q[0]), std::abs(q[1])), std::max(std::abs(q[2]), std::abs(q[3])));
  for (int k = 0; k < 4; ++k) q[k] /= largest;
  const double scaled = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int k = 0; k < 4; ++k) q[k] /= scaled;
}

ScipyRotation from_quat(const py::object& quat, bool normalize) {
  const auto a = CArray<double>::ensure(quat);
  if (!a) throw py::value_error("Expected `quat` to be an array of numbers.");
  bool single = false;
  const py::ssize_t n = rows_of(a, 4, single);
  if (n < 0) throw py::value_error("Expected `quat` to have shape (4,) or (N x 4), got " + shape_text(a) + ".");
  const auto count = static_cast<std::size_t>(n);
  Numbers xyzw(a.data(), 4 * count);
  {
    const GilRelease release(count);
    for (std::size_t i = 0; i < count; ++i) {
      double* q = xyzw.data() + 4 * i;  // a private copy: what is checked is what is kept
      const double norm = xyzw_norm(q);
      if (!std::isfinite(norm)) {
        throw py::value_error("Found a NaN or an infinity in `quat` (quaternion " + std::to_string(i) + ").");
      }
      if (norm == 0.0) throw py::value_error("Found zero norm quaternions in `quat`.");
      if (normalize) normalize_xyzw(q, norm);
    }
  }
  return {std::move(xyzw), single};
}

ScipyRotation from_matrix(const py::object& matrix) {
  // The caller's memory: each result is checked (finite, then normalised), not the input.
  const MatrixStack stack = matrix_stack(matrix);
  const CArray<double>& a = stack.array;
  const std::size_t n = stack.n;
  const bool single = stack.single;
  Numbers xyzw(4 * n);
  const GilRelease release(n);
  // R(q) = m: the batch kernel's Shepperd branch on the largest of the trace and the diagonal,
  // then normalised, as scipy 1.10 does for any matrix (orthonormal or not). Every entry of m
  // enters the chosen branch, so a NaN or an infinity anywhere makes the norm non-finite: that
  // is the check, at no extra pass.
  std::array<double, 4 * kChunk> wxyz;  // NOLINT(cppcoreguidelines-pro-type-member-init): written before read
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t count = std::min(kChunk, n - first);
    quaternions_from_matrices(a.data() + 9 * first, wxyz.data(), count);
    for (std::size_t i = 0; i < count; ++i) {
      const double* q = wxyz.data() + 4 * i;
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!std::isfinite(norm)) {
        throw py::value_error("Found a NaN or an infinity in `matrix` (matrix " + std::to_string(first + i) + ").");
      }
      double* out = xyzw.data() + 4 * (first + i);
      out[0] = q[1] / norm;
      out[1] = q[2] / norm;
      out[2] = q[3] / norm;
      out[3] = q[0] / norm;
    }
  }
  return {std::move(xyzw), single};
}

/// From a rotation vector or MRP: `kind` is scipy's parameter name for the messages.
template <typename Convert>
ScipyRotation from_vectors(const py::object& vectors, const char* kind, Convert&& to_frame_quaternion) {
  const auto a = CArray<double>::ensure(vectors);
  if (!a) throw py::value_error(std::string("Expected `") + kind + "` to be an array of numbers.");
  bool single = false;
  const py::ssize_t n = rows_of(a, 3, single);
  if (n < 0) {
    throw py::value_error(std::string("Expected `") + kind + "` to have shape (3,) or (N, 3), got " + shape_text(a));
  }
  const auto count = static_cast<std::size_t>(n);
  const std::string name = std::string("`") + kind + "`";
  Numbers xyzw(4 * count);
  {
    const GilRelease release(count);
    for (std::size_t i = 0; i < count; ++i) {
      // The caller's memory, read once into a copy that is checked and then used.
      std::array<double, 3> v;  // NOLINT(cppcoreguidelines-pro-type-member-init): written first
      std::memcpy(v.data(), a.data() + 3 * i, sizeof v);
      require_finite_rows(v.data(), 1, 3, name.c_str(), i);
      // quatframe's forms are frame rotations (B = A turned by the vector): scipy's active
      // quaternion is their conjugate.
      const Quaternion<double> q_A_B = to_frame_quaternion(Vector3<double>(v[0], v[1], v[2]));
      put_xyzw(xyzw.data() + 4 * i, q_A_B.conjugate());
    }
  }
  return {std::move(xyzw), single};
}

/// Checks scipy's rules for a sequence of `count` (1 to 3 when 0) axes; true when intrinsic.
bool check_sequence(const std::string& seq, std::size_t count) {
  if (count == 3 && seq.size() != 3) throw py::value_error("Expected 3 axes, got " + seq + ".");
  if (seq.empty() || seq.size() > 3) {
    throw py::value_error("Expected axis specification to be a non-empty string of upto 3 characters, got " + seq);
  }
  const bool lower = std::all_of(seq.begin(), seq.end(), [](char c) { return c == 'x' || c == 'y' || c == 'z'; });
  const bool upper = std::all_of(seq.begin(), seq.end(), [](char c) { return c == 'X' || c == 'Y' || c == 'Z'; });
  if (!lower && !upper) {
    throw py::value_error("Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], got " + seq);
  }
  for (std::size_t i = 1; i < seq.size(); ++i) {
    if (seq[i] == seq[i - 1]) throw py::value_error("Expected consecutive axes to be different, got " + seq);
  }
  return upper;
}

ScipyRotation from_euler(const std::string& seq, const py::object& angles_in, bool degrees) {
  const bool intrinsic = check_sequence(seq, 0);
  const auto axes = static_cast<py::ssize_t>(seq.size());
  const auto a = CArray<double>::ensure(angles_in);
  if (!a) throw py::value_error("Expected `angles` to be an array of numbers.");
  bool single = false;
  py::ssize_t n = -1;
  if (axes == 1) {
    if (a.ndim() == 0) {
      single = true;
      n = 1;
    } else if (a.ndim() == 1 || (a.ndim() == 2 && a.shape(1) == 1)) {
      n = a.shape(0);
    } else {
      throw py::value_error("Expected `angles` parameter to have shape (N, 1), got " + shape_text(a) + ".");
    }
  } else {
    n = rows_of(a, axes, single);
    if (n < 0) {
      throw py::value_error(
          "Expected `angles` to be at most 2-dimensional with width equal to number of axes specified, got " +
          shape_text(a) + " for shape");
    }
  }
  const auto count = static_cast<std::size_t>(n);
  const auto width = static_cast<std::size_t>(axes);
  // `angles` is the caller's memory: each angle is read once, into a buffer that is checked (a
  // NaN or an infinity stays one when scaled to radians) and then used.
  const double scale = degrees ? kPi / 180.0 : 1.0;
  Numbers xyzw(4 * count);
  const GilRelease release(count);
  if (axes == 3) {
    // quatframe's Euler angles give the frame rotation whose ^B_A M = R(first) R(second) R(third)
    // (intrinsic) — scipy's matrix — so scipy's quaternion is its conjugate.
    const EulerSequence sequence = EulerSequence::parse(seq);
    const EulerFrame frame = intrinsic ? EulerFrame::intrinsic : EulerFrame::extrinsic;
    std::array<double, 3 * kChunk> radians;  // NOLINT(cppcoreguidelines-pro-type-member-init): written first
    std::array<double, 4 * kChunk> wxyz;     // NOLINT(cppcoreguidelines-pro-type-member-init): written first
    for (std::size_t first = 0; first < count; first += kChunk) {
      const std::size_t m = std::min(kChunk, count - first);
      for (std::size_t k = 0; k < 3 * m; ++k) radians[k] = a.data()[3 * first + k] * scale;
      require_finite_rows(radians.data(), m, 3, "`angles`", first);
      quaternions_from_euler(radians.data(), wxyz.data(), m, sequence, frame);
      store_from_wxyz(wxyz.data(), xyzw.data() + 4 * first, m, true);
    }
    return {std::move(xyzw), single};
  }
  // One or two axes: the product of the elementary active turns, in the order of the matrices.
  for (std::size_t i = 0; i < count; ++i) {
    std::array<double, 2> angles{};  // one or two axes
    std::memcpy(angles.data(), a.data() + width * i, width * sizeof(double));
    require_finite_rows(angles.data(), 1, width, "`angles`", i);
    Quaternion<double> q = Quaternion<double>::identity();
    for (std::size_t k = 0; k < width; ++k) {
      const double half = 0.5 * angles[k] * scale;
      Vector3<double> axis = Vector3<double>::Zero();
      axis(static_cast<Eigen::Index>(std::tolower(seq[k]) - 'x')) = std::sin(half);
      const Quaternion<double> turn(std::cos(half), axis);
      q = intrinsic ? q * turn : turn * q;
    }
    put_xyzw(xyzw.data() + 4 * i, q);
  }
  return {std::move(xyzw), single};
}

// ---------------------------------------------------------------- representations

py::array as_quat(const ScipyRotation& r) {
  auto out = empty_array<double>(result_shape(r, {4}));
  std::copy(r.data(), r.data() + 4 * r.size(), out.mutable_data());
  return std::move(out);
}

py::array as_matrix(const ScipyRotation& r) {
  if (r.single()) {
    // One rotation, the most frequent call: no shape vector, no chunk.
    py::array_t<double> one(std::array<py::ssize_t, 2>{3, 3});
    const double* q = r.data();
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(one.mutable_data()) =
        matrix_from_quaternion(Quaternion<double>(q[3], q[0], q[1], q[2]));
    return std::move(one);
  }
  auto out = empty_array<double>(result_shape(r, {3, 3}));
  double* m = out.mutable_data();
  const GilRelease release(r.size());
  // R(q) of the active quaternion: quatframe's matrix of a quaternion is the same formula.
  for_wxyz_chunks(r, false, [m](const double* wxyz, std::size_t first, std::size_t count) {
    matrices_from_quaternions(wxyz, m + 9 * first, count);
  });
  return std::move(out);
}

template <typename Convert>
py::array as_vectors(const ScipyRotation& r, Convert&& from_frame_quaternion) {
  auto out = empty_array<double>(result_shape(r, {3}));
  double* v = out.mutable_data();
  const GilRelease release(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    // scipy's sign: the quaternion with w ≥ 0 (kept as stored at w = 0, so that a half turn keeps
    // the axis sign it was given); quatframe's functions take the frame quaternion, its conjugate.
    const double* p = r.data() + 4 * i;
    const double s = p[3] < 0 ? -1.0 : 1.0;
    const Quaternion<double> q_A_B(s * p[3], -s * p[0], -s * p[1], -s * p[2]);
    Vector3<double> e = from_frame_quaternion(q_A_B);
    if (q_A_B.w() == 0.0 && e.dot(Vector3<double>(s * p[0], s * p[1], s * p[2])) < 0) e = -e;
    v[3 * i] = e.x();
    v[3 * i + 1] = e.y();
    v[3 * i + 2] = e.z();
  }
  return std::move(out);
}

py::array as_euler(const ScipyRotation& r, const std::string& seq, bool degrees) {
  const bool intrinsic = check_sequence(seq, 3);
  const EulerSequence sequence = EulerSequence::parse(seq);
  const EulerFrame frame = intrinsic ? EulerFrame::intrinsic : EulerFrame::extrinsic;
  auto out = empty_array<double>(result_shape(r, {3}));
  double* angles = out.mutable_data();
  bool any_lock = false;
  {
    const GilRelease release(r.size());
    std::array<bool, kChunk> lock;  // NOLINT(cppcoreguidelines-pro-type-member-init): written first
    for_wxyz_chunks(r, true, [&](const double* wxyz, std::size_t first, std::size_t count) {
      euler_from_quaternions(wxyz, angles + 3 * first, count, sequence, frame, lock.data());
      any_lock = any_lock ||
                 std::any_of(lock.begin(), lock.begin() + static_cast<std::ptrdiff_t>(count), [](bool b) { return b; });
    });
    if (degrees) {
      for (std::size_t k = 0; k < 3 * r.size(); ++k) angles[k] *= 180.0 / kPi;
    }
  }
  if (any_lock) {
    // scipy's warning class and first words; quatframe's angles at a lock still rebuild the
    // rotation, and the third is zeroed only at the lock to rounding.
    if (PyErr_WarnEx(PyExc_UserWarning,
                     "Gimbal lock detected: the first and third angles are not uniquely determined "
                     "(quatframe returns angles that still rebuild the rotation).",
                     1) != 0) {
      throw py::error_already_set();
    }
  }
  return std::move(out);
}

// ---------------------------------------------------------------- operations

ScipyRotation compose(const ScipyRotation& p, const ScipyRotation& q) {
  const Pairing pairing = pair_rows("compose", rotations_of(p.size()), rotations_of(q.size()));
  const std::size_t n = pairing.n;
  Numbers xyzw(4 * n);
  {
    const GilRelease release(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double* a = p.data() + 4 * pairing.first(i);
      const double* b = q.data() + 4 * pairing.second(i);
      // scipy's p * q applies q first: the Hamilton product p ⊗ q of the active quaternions.
      // Normalised, as scipy does, so that repeated products stay unit.
      const Quaternion<double> c =
          (Quaternion<double>(a[3], a[0], a[1], a[2]) * Quaternion<double>(b[3], b[0], b[1], b[2])).normalized();
      put_xyzw(xyzw.data() + 4 * i, c);
    }
  }
  return {std::move(xyzw), p.single() && q.single()};
}

ScipyRotation inverse(const ScipyRotation& r) {
  // scipy negates the scalar part (−q*, the same inverse rotation), and so does the drop-in,
  // so that as_quat() of an inverse is scipy's to the bit.
  Numbers xyzw = r.storage();
  for (std::size_t i = 0; i < r.size(); ++i) xyzw.data()[4 * i + 3] = -xyzw.data()[4 * i + 3];
  return {std::move(xyzw), r.single()};
}

py::object magnitude(const ScipyRotation& r) {
  // The angle of the turn, in [0, π]: the library's axis–angle form (the sign of q does not matter).
  auto angle = [&r](std::size_t i) {
    const double* q = r.data() + 4 * i;
    return axis_angle_from_quaternion(Quaternion<double>(q[3], q[0], q[1], q[2])).angle;
  };
  if (r.single()) return py::float_(angle(0));
  auto out = empty_array<double>({static_cast<py::ssize_t>(r.size())});
  for (std::size_t i = 0; i < r.size(); ++i) out.mutable_data()[i] = angle(i);
  return std::move(out);
}

py::array apply(const ScipyRotation& r, const py::object& vectors, bool inverse_rotation) {
  const auto v = CArray<double>::ensure(vectors);
  if (!v) throw py::value_error("Expected `vectors` to be an array of numbers.");
  bool single_vector = false;
  const py::ssize_t nv = rows_of(v, 3, single_vector);
  if (nv < 0) throw py::value_error("Expected input of shape (3,) or (P, 3), got " + shape_text(v) + ".");
  const auto n_vectors = static_cast<std::size_t>(nv);
  const Pairing pairing = pair_rows("apply", rotations_of(r.size()), vectors_of(n_vectors, shape_text(v)));
  const std::size_t n = pairing.n;
  auto out = empty_array<double>(stack_shape(n, r.single() && single_vector, {3}));
  double* o = out.mutable_data();
  const double* in = v.data();
  const double s = inverse_rotation ? -1.0 : 1.0;
  const GilRelease release(n);
  // The kernels read the caller's vectors a block at a time and write the block's results, still
  // in cache, which are then checked (require_finite_results): what is checked is what was used,
  // with no copy of the input and one read of it from memory.
  constexpr std::size_t kBlock = 2048;  // vectors: 48 KiB in, 48 KiB out, in L2
  if (r.size() == 1) {
    // One rotation, many vectors: the batch kernel through R(q), computed once per block.
    const double* q = r.data();
    const Quaternion<double> rotation(q[3], s * q[0], s * q[1], s * q[2]);
    for (std::size_t first = 0; first < n; first += kBlock) {
      const std::size_t count = std::min(kBlock, n - first);
      transform_vectors(rotation, in + 3 * first, o + 3 * first, count);
      require_finite_results(o + 3 * first, in + 3 * first, count, "`vectors`", first);
    }
    return std::move(out);
  }
  if (n_vectors == r.size()) {
    // A rotation per vector: the batch kernel q ⊗ v ⊗ q*, on chunks reordered to (w, x, y, z).
    for_wxyz_chunks(r, inverse_rotation, [in, o](const double* wxyz, std::size_t first, std::size_t count) {
      transform_vectors(wxyz, in + 3 * first, o + 3 * first, count);
      require_finite_results(o + 3 * first, in + 3 * first, count, "`vectors`", first);
    });
    return std::move(out);
  }
  const std::array<double, 3> one{in[0], in[1], in[2]};  // one vector, many rotations: read once
  require_finite_rows(one.data(), 1, 3, "`vectors`", 0);
  const Vector3<double> x(one[0], one[1], one[2]);
  for (std::size_t i = 0; i < n; ++i) {
    const double* q = r.data() + 4 * i;
    const Vector3<double> y = transform(Quaternion<double>(q[3], s * q[0], s * q[1], s * q[2]), x);
    o[3 * i] = y.x();
    o[3 * i + 1] = y.y();
    o[3 * i + 2] = y.z();
  }
  return std::move(out);
}

ScipyRotation mean(const ScipyRotation& r, const py::object& weights_in) {
  if (r.single()) throw py::type_error("Single rotation has no len().");
  std::vector<double> weights(r.size(), 1.0);
  if (!weights_in.is_none()) {
    const auto w = CArray<double>::ensure(weights_in);
    if (!w) throw py::value_error("Expected `weights` to be an array of numbers.");
    if (w.ndim() != 1)
      throw py::value_error("Expected `weights` to be 1 dimensional, got shape " + shape_text(w) + ".");
    if (static_cast<std::size_t>(w.shape(0)) != r.size()) {
      throw py::value_error("Expected `weights` to have number of values equal to number of rotations, got " +
                            std::to_string(w.shape(0)) + " values and " + std::to_string(r.size()) + " rotations.");
    }
    weights.assign(w.data(), w.data() + w.shape(0));  // copied first: what is checked is what is used
    for (const double x : weights) {
      if (x < 0) throw py::value_error("`weights` must be non-negative.");
    }
  }
  ChordalMean<double> sum;
  {
    const GilRelease release(r.size());
    for_wxyz_chunks(r, false, [&sum, &weights](const double* wxyz, std::size_t first, std::size_t count) {
      sum.add_all(wxyz, weights.data() + first, count);  // Σ w q qᵀ, a chunk at a time
    });
  }
  const Quaternion<double> m = sum.mean();  // the principal eigenvector of Σ w q qᵀ, sign w ≥ 0
  return {Numbers{m.x(), m.y(), m.z(), m.w()}, true};
}

/// scipy's align_vectors(a, b): the active rotation C with a ≈ C·b, i.e. quatframe's frame
/// rotation carrying "b" coordinates onto "a" coordinates (align_directions(b, a)), whose
/// quaternion is also the active quaternion of C.
py::tuple align_vectors(const py::object& a_in, const py::object& b_in, const py::object& weights_in,
                        bool return_sensitivity) {
  const auto a = CArray<double>::ensure(a_in);
  const auto b = CArray<double>::ensure(b_in);
  if (!a || !b) throw py::value_error("Expected inputs `a` and `b` to be arrays of numbers.");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("Expected input `a` to have shape (N, 3), got " + shape_text(a));
  if (b.ndim() != 2 || b.shape(1) != 3)
    throw py::value_error("Expected input `b` to have shape (N, 3), got " + shape_text(b));
  if (a.shape(0) != b.shape(0)) {
    throw py::value_error("Expected inputs `a` and `b` to have same shapes, got " + shape_text(a) + " and " +
                          shape_text(b) + " respectively.");
  }
  const auto n = static_cast<std::size_t>(a.shape(0));
  std::vector<double> weights(n, 1.0);
  if (!weights_in.is_none()) {
    const auto w = CArray<double>::ensure(weights_in);
    if (!w) throw py::value_error("Expected `weights` to be an array of numbers.");
    if (w.ndim() != 1)
      throw py::value_error("Expected `weights` to be 1 dimensional, got shape " + shape_text(w) + ".");
    if (static_cast<std::size_t>(w.shape(0)) != n) {
      throw py::value_error("Expected `weights` to have number of values equal to number of input vectors, got " +
                            std::to_string(w.shape(0)) + " values and " + std::to_string(n) + " vectors.");
    }
    weights.assign(w.data(), w.data() + n);  // copied first: what is checked is what is used
    for (const double x : weights) {
      if (x < 0) throw py::value_error("`weights` may not contain negative values");
    }
  }
  std::vector<Vector3<double>> in_b(n);
  std::vector<Vector3<double>> in_a(n);
  for (std::size_t i = 0; i < n; ++i) {
    in_b[i] = Vector3<double>(b.data()[3 * i], b.data()[3 * i + 1], b.data()[3 * i + 2]);
    in_a[i] = Vector3<double>(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
  }
  if (return_sensitivity) {
    for (const double w : weights) {
      // As scipy 1.11: an infinite weight holds its pair exactly, and then has no sensitivity.
      if (std::isinf(w)) throw py::value_error("Cannot return sensitivity matrix with an infinite weight");
    }
  }
  const Alignment<double> fit = align_directions(in_b, in_a, weights);
  if (!fit.unique) {
    if (PyErr_WarnEx(PyExc_UserWarning,
                     "Optimal rotation is not uniquely or poorly defined for the given sets of vectors "
                     "(quatframe returns the minimal rotation between their common line).",
                     1) != 0) {
      throw py::error_already_set();
    }
  }
  const Quaternion<double>& q = fit.rotation;
  ScipyRotation rotation(Numbers{q.x(), q.y(), q.z(), q.w()}, true);
  if (!return_sensitivity) return py::make_tuple(rotation, fit.rssd);
  double mean_weight = 0;
  for (const double w : weights) mean_weight += w / static_cast<double>(n);
  auto sensitivity = empty_array<double>({3, 3});
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      sensitivity.mutable_data()[3 * i + j] =
          fit.covariance ? mean_weight * (*fit.covariance)(i, j) : std::numeric_limits<double>::infinity();
    }
  }
  return py::make_tuple(rotation, fit.rssd, sensitivity);
}

/// A Rotation from its pickled state (quaternions, single), checked as from_quat checks: a state
/// is data from outside (a file), so its quaternions must be finite, of unit norm to 1e-12 (they
/// are kept as they are, bit for bit) and of the shape its `single` says.
ScipyRotation from_state(const py::tuple& state) {
  if (state.size() != 2) throw py::value_error("A Rotation's state is (quaternions, single).");
  const bool single = py::bool_(state[1]);
  auto q = CArray<double>::ensure(state[0]);
  if (!q) throw py::value_error("Expected the quaternions of a Rotation's state to be an array of numbers.");
  q = private_copy(std::move(q));
  const bool shape_ok = single ? (q.ndim() == 1 && q.shape(0) == 4) : (q.ndim() == 2 && q.shape(1) == 4);
  if (!shape_ok) {
    throw py::value_error(std::string("Expected the quaternions of a ") + (single ? "single " : "stacked ") +
                          "Rotation's state to have shape " + (single ? "(4,)" : "(N, 4)") + ", got " + shape_text(q) +
                          ".");
  }
  const auto n = static_cast<std::size_t>(q.size()) / 4;
  for (std::size_t i = 0; i < n; ++i) {
    const double norm = xyzw_norm(q.data() + 4 * i);
    if (!(std::abs(norm - 1.0) <= 1e-12)) {
      throw py::value_error("Expected unit quaternions in a Rotation's state; quaternion " + std::to_string(i) +
                            " has norm " + std::to_string(norm) + ".");
    }
  }
  return {Numbers(q.data(), 4 * n), single};
}

// ---------------------------------------------------------------- the single-rotation fast path

// `Rotation.from_quat(q).as_matrix()` on one rotation is the call scipy users make most, and at
// that size pybind11's argument dispatch is a third of the time. These two entry points are plain
// CPython functions: they take the one case that needs no conversion and no error (a float64
// C-contiguous (4,) array of a finite, non-zero quaternion; a single rotation) and hand every
// other call, unchanged, to the pybind11 function of the same name, which converts and raises.
struct FastPath {
  PyObject* from_quat = nullptr;  // the pybind11 static method, owned (lives as long as the module)
  PyObject* as_matrix = nullptr;  // the pybind11 method, owned
};
FastPath& fast_path() {
  static FastPath f;
  return f;
}

/// Runs `body` and turns a C++ exception into a Python error (nullptr), as pybind11 would.
template <typename Body>
PyObject* guarded(Body&& body) noexcept {
  try {
    return body();
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
  return nullptr;
}

PyObject* fast_from_quat(PyObject* /*static*/, PyObject* quat) noexcept {
  return guarded([quat]() -> PyObject* {
    using Exact = py::array_t<double, py::array::c_style>;
    if (Exact::check_(quat)) {
      const auto a = py::reinterpret_borrow<Exact>(quat);
      if (a.ndim() == 1 && a.shape(0) == 4) {
        // Copied first, so that what is checked is what is kept; the general path's norm and
        // division, so that both give the same bits.
        std::array<double, 4> q{a.data()[0], a.data()[1], a.data()[2], a.data()[3]};
        const double norm = xyzw_norm(q.data());
        if (std::isfinite(norm) && norm != 0.0) {
          normalize_xyzw(q.data(), norm);
          return py::cast(ScipyRotation(Numbers{q[0], q[1], q[2], q[3]}, true)).release().ptr();
        }
      }
    }
    return PyObject_CallOneArg(fast_path().from_quat, quat);
  });
}

PyObject* fast_as_matrix(PyObject* self, PyObject* /*no arguments*/) noexcept {
  return guarded([self]() -> PyObject* {
    // CPython calls a method descriptor only on an instance of its class, so the cast holds.
    const auto& r = py::handle(self).cast<const ScipyRotation&>();
    if (!r.single()) return PyObject_CallOneArg(fast_path().as_matrix, self);
    py::array_t<double> one(std::array<py::ssize_t, 2>{3, 3});
    const double* q = r.data();
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(one.mutable_data()) =
        matrix_from_quaternion(Quaternion<double>(q[3], q[0], q[1], q[2]));
    return one.release().ptr();
  });
}

// The first line of each docstring is CPython's text signature (inspect.signature reads it).
PyMethodDef fast_from_quat_def =
    {  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables): CPython keeps a pointer
        "from_quat", fast_from_quat, METH_O,
        "from_quat(quat)\n--\n\nFrom active quaternions, scalar last (x, y, z, w), shape (4,) or (N, 4); normalised."};
PyMethodDef fast_as_matrix_def =
    {  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables): CPython keeps a pointer
        "as_matrix", fast_as_matrix, METH_NOARGS,
        "as_matrix($self, /)\n--\n\nMatrices R with apply(v) = R·v: shape (3, 3) or (N, 3, 3)."};

/// Puts the fast entry points in front of the pybind11 methods `from_quat` and `as_matrix`.
void install_fast_path(py::class_<ScipyRotation>& cls) {
  auto* type = reinterpret_cast<PyTypeObject*>(cls.ptr());  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast)
  FastPath& f = fast_path();
  f.from_quat = py::object(cls.attr("from_quat")).release().ptr();
  f.as_matrix = py::object(cls.attr("as_matrix")).release().ptr();
  const py::object function = py::reinterpret_steal<py::object>(PyCFunction_New(&fast_from_quat_def, nullptr));
  if (!function) throw py::error_already_set();
  const py::object static_method = py::reinterpret_steal<py::object>(PyStaticMethod_New(function.ptr()));
  if (!static_method) throw py::error_already_set();
  const py::object method = py::reinterpret_steal<py::object>(PyDescr_NewMethod(type, &fast_as_matrix_def));
  if (!method) throw py::error_already_set();
  cls.attr("from_quat") = static_method;
  cls.attr("as_matrix") = method;
}

}  // namespace

void bind_scipy_rotation(py::module_& m) {
  py::class_<ScipyRotation> cls(m, "Rotation", R"doc(
scipy 1.10's Rotation on quatframe's kernels: a single rotation or a stack of N. scipy's
conventions throughout: quaternions are ACTIVE (the rotation that turns a vector, R(q)·v) and
SCALAR LAST (x, y, z, w); matrices are R with apply(v) = R·v; Euler sequences in upper case are
intrinsic, in lower case extrinsic. See docs/python.md for where quatframe differs on purpose.)doc");
  cls.def(py::init([](const py::object& quat, bool normalize, bool /*copy*/) { return from_quat(quat, normalize); }),
          py::arg("quat"), py::arg("normalize") = true, py::arg("copy") = true,
          "Rotation(quat): active quaternions, scalar last, shape (4,) or (N, 4); normalised unless normalize=False.")
      .def_property_readonly("single", &ScipyRotation::single, "Whether this is a single rotation (not a stack).")
      .def("__len__",
           [](const ScipyRotation& r) {
             if (r.single()) throw py::type_error("Single rotation has no len().");
             return r.size();
           })
      .def("__bool__", [](const ScipyRotation&) { return true; })
      .def_static(
          "from_quat", [](const py::object& quat) { return from_quat(quat, true); }, py::arg("quat"),
          "From active quaternions, scalar last (x, y, z, w), shape (4,) or (N, 4); normalised.")
      .def_static("from_matrix", &from_matrix, py::arg("matrix"),
                  "From matrices R (apply(v) = R·v), shape (3, 3) or (N, 3, 3); a non-orthonormal matrix gives "
                  "the rotation of its Shepperd branch, normalised, as in scipy 1.10.")
      .def_static(
          "from_rotvec",
          [](const py::object& v, bool degrees) {
            const double scale = degrees ? kPi / 180.0 : 1.0;
            return from_vectors(v, "rot_vec", [scale](const Vector3<double>& r) {
              return quaternion_from_rotation_vector(Vector3<double>(r * scale));
            });
          },
          py::arg("rotvec"), py::arg("degrees") = false,
          "From rotation vectors (angle · unit axis, radians, turning vectors), shape (3,) or (N, 3).")
      .def_static(
          "from_mrp",
          [](const py::object& v) {
            return from_vectors(v, "mrp", [](const Vector3<double>& p) {
              // scipy keeps the sign of ((1 − |p|²), 2p)/(1 + |p|²): w < 0 for the shadow set |p| > 1.
              const Quaternion<double> q = quaternion_from_mrp(p);
              return (q.w() < 0) == (p.squaredNorm() > 1.0) ? q : Quaternion<double>(-q.w(), -q.x(), -q.y(), -q.z());
            });
          },
          py::arg("mrp"), "From modified Rodrigues parameters tan(θ/4) · axis, shape (3,) or (N, 3).")
      .def_static("from_euler", &from_euler, py::arg("seq"), py::arg("angles"), py::arg("degrees") = false,
                  "From Euler angles in the order of `seq` (1 to 3 axes; upper case intrinsic, lower case extrinsic).")
      .def("as_quat", &as_quat, "Active quaternions, scalar last (x, y, z, w): shape (4,) or (N, 4).")
      .def("as_matrix", &as_matrix, "Matrices R with apply(v) = R·v: shape (3, 3) or (N, 3, 3).")
      .def(
          "as_rotvec",
          [](const ScipyRotation& r, bool degrees) {
            const double scale = degrees ? 180.0 / kPi : 1.0;
            return as_vectors(r, [scale](const Quaternion<double>& q) {
              return Vector3<double>(rotation_vector_from_quaternion(q) * scale);
            });
          },
          py::arg("degrees") = false, "Rotation vectors, angle in [0, π] times the unit axis: shape (3,) or (N, 3).")
      .def(
          "as_mrp",
          [](const ScipyRotation& r) {
            return as_vectors(r, [](const Quaternion<double>& q) { return mrp_from_quaternion(q); });
          },
          "Modified Rodrigues parameters of norm ≤ 1: shape (3,) or (N, 3).")
      .def("as_euler", &as_euler, py::arg("seq"), py::arg("degrees") = false,
           "Euler angles for a 3-axis `seq` (upper case intrinsic, lower case extrinsic); a UserWarning at a gimbal "
           "lock.")
      .def("__mul__", &compose, py::is_operator(),
           "p * q: q applied first, then p (NotImplemented for a non-Rotation).")
      .def("inv", &inverse, "The inverse rotations.")
      .def("magnitude", &magnitude, "The angles of the rotations, in [0, π] radians.")
      .def("apply", &apply, py::arg("vectors"), py::arg("inverse") = false,
           "R·v for vectors of shape (3,) or (P, 3) (R⁻¹·v with inverse=True).")
      .def("mean", &mean, py::arg("weights") = py::none(), "The chordal L2 mean of the stack (weights ≥ 0).")
      .def_static("align_vectors", &align_vectors, py::arg("a"), py::arg("b"), py::arg("weights") = py::none(),
                  py::arg("return_sensitivity") = false,
                  "The rotation C with a ≈ C·b (least squares, weights ≥ 0), the root of the weighted sum of squared "
                  "residuals, and with return_sensitivity its sensitivity matrix.")
      .def_static(
          "_from_xyzw",
          [](const CArray<double>& xyzw, bool single) {
            return ScipyRotation(Numbers(xyzw.data(), static_cast<std::size_t>(xyzw.size())), single);
          },
          py::arg("xyzw"), py::arg("single"), "Internal: unit quaternions (x, y, z, w) taken as they are.")
      .def(
          "_view",
          [](const py::object& self) {
            auto& r = self.cast<ScipyRotation&>();
            const auto n = static_cast<py::ssize_t>(r.size());
            return py::array_t<double>({n, py::ssize_t{4}}, {py::ssize_t{32}, py::ssize_t{8}}, r.data(), self);
          },
          "Internal: the (N, 4) storage itself, writeable, for numpy indexing.");
  cls.def(py::pickle([](const ScipyRotation& r) { return py::make_tuple(as_quat(r), r.single()); },
                     [](const py::tuple& state) { return from_state(state); }));
  install_fast_path(cls);
}

}  // namespace quatframe::python
