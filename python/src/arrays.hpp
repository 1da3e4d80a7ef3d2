// quatframe Python bindings: numpy array helpers shared by the binding files. Nothing here knows
// a rotation convention; each caller says which layout an array has.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstring>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace quatframe::python {

namespace py = pybind11;

/// A C-contiguous array of T: a C-contiguous T input is taken as it is (no copy); any other
/// layout, dtype or a nested sequence is converted once.
template <typename T>
using CArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

/// numpy's own spelling of an array's shape, e.g. "(3,)" or "(2, 2, 4)".
inline std::string shape_text(const py::array& a) { return py::repr(a.attr("shape")).cast<std::string>(); }

/// Releases the GIL for the life of the object when a loop has `n` ≥ 1024 elements, so that other
/// threads run meanwhile; below that, releasing and taking it back costs more than the loop.
class GilRelease {
 public:
  explicit GilRelease(std::size_t n) {
    if (n >= 1024) release_.emplace();
  }

 private:
  std::optional<py::gil_scoped_release> release_;
};

/// `a` itself when its memory can be reached through nothing else (a conversion numpy made for
/// this call: no other reference, owning its data, no base), else a copy of it (one memcpy, with
/// the GIL released for a large one). What a binding checks and then computes from, with the GIL
/// released, must be such private memory: the caller's own buffer may be written by another thread
/// meanwhile, between the check and the use, and a checked invariant (finite, unit) would not hold.
/// (The large stacks use a copy that stays in cache instead, a chunk or a row at a time: native.cpp's
/// each_private_chunk, the drop-in's per-row copies; this whole copy is for the smaller inputs.)
template <typename T>
CArray<T> private_copy(CArray<T> a) {
  if (a.ref_count() == 1 && a.owndata() && !a.base()) return a;  // (no base: a null pointer)
  CArray<T> copy(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()));
  const auto n = static_cast<std::size_t>(a.size());
  const GilRelease release(n / 64);  // a memcpy is cheap per element: release it only when large
  if (n > 0) std::memcpy(copy.mutable_data(), a.data(), n * sizeof(T));
  return copy;
}

/// Whether a binding keeps the caller's memory (read only, for results the caller owns) or makes
/// it private (checked, or turned into a rotation whose invariant must hold): see private_copy.
enum class Memory { caller, own };

/// A new C-contiguous array of T with the given shape, for a kernel to write into.
template <typename T>
CArray<T> empty_array(const std::vector<py::ssize_t>& shape) {
  return CArray<T>(shape);
}

/// A stack of 3 × 3 matrices: shape (3, 3) (single) or (N, 3, 3), C-contiguous double.
struct MatrixStack {
  CArray<double> array;
  std::size_t n = 0;
  bool single = false;
};

/// The matrices of `obj`, or ValueError with scipy's wording for another shape.
inline MatrixStack matrix_stack(const py::object& obj) {
  MatrixStack m{CArray<double>::ensure(obj)};
  if (!m.array) throw py::value_error("Expected `matrix` to be an array of numbers.");
  const CArray<double>& a = m.array;
  if (a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3) {
    m.single = true;
    m.n = 1;
  } else if (a.ndim() == 3 && a.shape(1) == 3 && a.shape(2) == 3) {
    m.n = static_cast<std::size_t>(a.shape(0));
  } else {
    throw py::value_error("Expected `matrix` to have shape (3, 3) or (N, 3, 3), got " + shape_text(a));
  }
  return m;
}

/// Whether all n values are finite: x − x is 0 for a finite x and NaN for a NaN or an infinity,
/// and the sum of the differences is 0 only when all are. Four independent sums and no branch, so
/// that the scan runs at memory speed.
template <typename T>
[[nodiscard]] bool all_finite(const T* data, std::size_t n) noexcept {
  T sum[4] = {T(0), T(0), T(0), T(0)};  // NOLINT(cppcoreguidelines-avoid-c-arrays,modernize-avoid-c-arrays)
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (std::size_t k = 0; k < 4; ++k) sum[k] += data[i + k] - data[i + k];
  }
  for (; i < n; ++i) sum[0] += data[i] - data[i];
  return sum[0] + sum[1] + sum[2] + sum[3] == T(0);
}

/// Raises ValueError naming `what` and the row if any element of the rows·width values is NaN or
/// infinite; rows are numbered from `first_row` (for a block of a larger array).
template <typename T>
void require_finite_rows(const T* data, std::size_t rows, std::size_t width, const char* what,
                         std::size_t first_row = 0) {
  if (all_finite(data, rows * width)) return;
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < width; ++k) {
      const T v = data[i * width + k];
      if (!(v - v == T(0))) {
        throw py::value_error(std::string("Found a NaN or an infinity in ") + what + " (row " +
                              std::to_string(first_row + i) + ", value " + std::to_string(k) + ").");
      }
    }
  }
}

/// After rows [first, first + rows) of `in` (rows·3 values, read from the caller's array while the
/// GIL was released) were rotated into `out`: raises ValueError naming the first row whose result
/// is not finite. A rotation keeps NaN and infinity (NaN·0 is NaN), so a finite result means the
/// values the rotation read were finite, whatever another thread wrote into the caller's array
/// before or after: the check is on what was used, read from the output block still in cache
/// (no copy of the input). A finite row whose result overflows is named as such.
template <typename T>
void require_finite_results(const T* out, const T* in, std::size_t rows, const char* what, std::size_t first) {
  if (all_finite(out, 3 * rows)) return;
  for (std::size_t i = 0; i < rows; ++i) {
    if (all_finite(out + 3 * i, 3)) continue;
    require_finite_rows(in + 3 * i, 1, 3, what, first + i);
    throw py::value_error(std::string("The rotated ") + what + " (row " + std::to_string(first + i) +
                          ") overflows: its values are finite but too large to rotate.");
  }
}

/// One input of a row-by-row operation, for pair_rows: `n` rows, each one `noun` (plural
/// `nouns`), from an array of shape `shape` ("" for an object that has no array, a Rotation).
/// `rotations` marks a stack of rotations: an empty one does not pair with a single row.
struct Operand {
  std::size_t n = 0;
  const char* noun = "";
  const char* nouns = "";
  bool rotations = false;
  std::string shape;

  [[nodiscard]] std::string text() const {
    std::string t = std::to_string(n) + " " + (n == 1 ? noun : nouns);
    if (!shape.empty()) t += " (shape " + shape + ")";
    return t;
  }
};

inline Operand rotations_of(std::size_t n, std::string shape = "") {
  return {n, "rotation", "rotations", true, std::move(shape)};
}
inline Operand vectors_of(std::size_t n, std::string shape, const char* noun = "vector", const char* nouns = "vectors") {
  return {n, noun, nouns, false, std::move(shape)};
}

/// How the rows of two inputs pair up in a result of `n` rows: result row i takes row first(i) of
/// the first input and row second(i) of the second.
struct Pairing {
  std::size_t n = 0;
  bool first_repeats = false;   // the first input has one row, used for every result row
  bool second_repeats = false;  // the same for the second
  [[nodiscard]] std::size_t first(std::size_t i) const { return first_repeats ? 0 : i; }
  [[nodiscard]] std::size_t second(std::size_t i) const { return second_repeats ? 0 : i; }
};

/// The one rule for pairing the rows of two inputs (both APIs, every binary operation), scipy's:
/// equal counts pair row by row (zero with zero gives zero rows); one row pairs with each of the
/// other input's rows — a rotation applied to no vectors gives no vectors, scipy's (0, 3) — except
/// against an empty stack of rotations, which scipy 1.10 refuses. Anything else is a ValueError
/// naming the operation and both inputs, before any row is read.
inline Pairing pair_rows(const char* operation, const Operand& a, const Operand& b) {
  if (a.n == b.n) return {a.n, false, false};
  if (a.n == 1 && (b.n > 0 || !b.rotations)) return {b.n, true, false};
  if (b.n == 1 && (a.n > 0 || !a.rotations)) return {a.n, false, true};
  const bool empty_stack = (a.n == 0 && a.rotations) || (b.n == 0 && b.rotations);
  throw py::value_error(std::string(operation) + ": " + a.text() + " and " + b.text() +
                        (empty_stack && (a.n == 1 || b.n == 1)
                             ? ": an empty stack of rotations pairs only with an empty input, not with one row."
                             : ": the counts must match, or one of them be 1."));
}

/// The shape of a result of `tail` per row for `n` rows, with no leading N when `single`.
inline std::vector<py::ssize_t> stack_shape(std::size_t n, bool single, std::initializer_list<py::ssize_t> tail) {
  std::vector<py::ssize_t> s;
  if (!single) s.push_back(static_cast<py::ssize_t>(n));
  for (const py::ssize_t extent : tail) s.push_back(extent);  // (insert: a GCC 12 false warning)
  return s;
}

}  // namespace quatframe::python
