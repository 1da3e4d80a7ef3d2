// quatframe Python bindings: the extension module quatframe._core. A thin layer over the C++
// library: each binding checks an array's shape, hands its memory to the library or its batch
// kernels, and returns numpy arrays the library wrote. quatframe::Error (a std::invalid_argument)
// reaches Python as ValueError with the library's one-sentence message.
#include <pybind11/pybind11.h>

#include <quatframe/batch.hpp>

namespace quatframe::python {
namespace py = pybind11;
void bind_scipy_rotation(py::module_& m);
void bind_native(py::module_& m);
}  // namespace quatframe::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "quatframe's compiled core (use the packages quatframe and quatframe.scipy).";
  py::module_ scipy = m.def_submodule("scipy", "The compiled half of quatframe.scipy.");
  quatframe::python::bind_scipy_rotation(scipy);
  quatframe::python::bind_native(m);
  m.def(
      "batch_target",
      [] {
        switch (quatframe::batch_target()) {
          case quatframe::BatchTarget::baseline:
            return "baseline";
          case quatframe::BatchTarget::avx2:
            return "avx2";
          case quatframe::BatchTarget::avx512:
            return "avx512";
        }
        return "unknown";
      },
      "The instruction set the batch kernels run on: baseline, avx2 or avx512.");
}
