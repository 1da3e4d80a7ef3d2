// quatframe Python bindings: numpy array helpers shared by the binding files. Nothing here knows
// a rotation convention; each caller says which layout an array has.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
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

}  // namespace quatframe::python
