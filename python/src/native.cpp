// quatframe Python bindings: the compiled half of the native API (quatframe/__init__.py), in the
// seed's conventions. Every quaternion here is a FRAME rotation ^A_B q, SCALAR FIRST (w, x, y, z):
// it carries A coordinates to B, ^B v = q ⊗ (0, ^A v) ⊗ q*, and ^A_B M = M(q). Arrays are
// (…, width) with an optional leading N; the Python layer adds the frame names and their checks.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <quatframe/batch.hpp>
#include <quatframe/frames_file.hpp>
#include <quatframe/quatframe.hpp>

#include "arrays.hpp"

namespace quatframe::python {
namespace {

/// An input of shape (width,) or (N, width), C-contiguous T, with its row count.
template <typename T>
struct Rows {
  CArray<T> array;
  std::size_t n = 0;
  bool single = false;
  [[nodiscard]] const T* row(std::size_t i) const { return array.data() + i * width; }
  std::size_t width = 0;
  /// This input as one side of pair_rows, e.g. "3 rotations (shape (3, 4))".
  [[nodiscard]] Operand rotations() const { return rotations_of(n, shape_text(array)); }
  [[nodiscard]] Operand vectors(const char* noun = "vector", const char* nouns = "vectors") const {
    return vectors_of(n, shape_text(array), noun, nouns);
  }
};

/// The rows of `obj`, the caller's memory or a private copy (Memory::own: what is checked, or
/// becomes a FrameRotation, is computed from memory no other thread can write).
template <typename T>
Rows<T> rows(const py::object& obj, std::size_t width, const char* what, Memory memory = Memory::caller) {
  Rows<T> r;
  r.array = CArray<T>::ensure(obj);
  if (!r.array) throw py::value_error(std::string("Expected `") + what + "` to be an array of numbers.");
  if (memory == Memory::own) r.array = private_copy(std::move(r.array));
  r.width = width;
  const auto w = static_cast<py::ssize_t>(width);
  if (r.array.ndim() == 1 && r.array.shape(0) == w) {
    r.single = true;
    r.n = 1;
  } else if (r.array.ndim() == 2 && r.array.shape(1) == w) {
    r.n = static_cast<std::size_t>(r.array.shape(0));
  } else {
    throw py::value_error(std::string("Expected `") + what + "` to have shape (" + std::to_string(width) +
                          ",) or (N, " + std::to_string(width) + "), got " + shape_text(r.array) + ".");
  }
  return r;
}

/// The shape of a result of `tail` per row for inputs of `n` rows (no leading N when single).
std::vector<py::ssize_t> shape_for(std::size_t n, bool single, std::initializer_list<py::ssize_t> tail) {
  return stack_shape(n, single, tail);
}

/// The ValueError for a quatframe::Error of row i, naming `what` and the row (only for a stack).
py::value_error row_error(bool single, const char* what, std::size_t i, const Error& e) {
  if (single) return py::value_error(e.what());
  return py::value_error(std::string(what) + " " + std::to_string(i) + ": " + e.what());
}

/// Runs f(i) for every row with the GIL released; a quatframe::Error of row i becomes a
/// ValueError that names `what` and the row (only when there is more than one).
template <typename F>
void each_row(std::size_t n, bool single, const char* what, F&& f) {
  const GilRelease release(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      f(i);
    } catch (const Error& e) {
      throw row_error(single, what, i, e);
    }
  }
}

constexpr std::size_t kChunkRows = 256;  // rows copied at a time by each_private_chunk (in L1)

/// Runs f(first, count, rows) over the rows of r, a chunk of at most kChunkRows at a time, with
/// the GIL released; `rows` is a private copy of those rows (width ≤ 9). What f checks is what it
/// computes from, whatever another thread writes into the caller's array meanwhile, at the cost
/// of a copy that stays in cache (a copy of the whole input first would read and write it all).
template <typename T, typename F>
void each_private_chunk(const Rows<T>& r, F&& f) {
  std::array<T, 9 * kChunkRows> chunk;  // NOLINT(cppcoreguidelines-pro-type-member-init): written before read
  const GilRelease release(r.n);
  for (std::size_t first = 0; first < r.n; first += kChunkRows) {
    const std::size_t count = std::min(kChunkRows, r.n - first);
    std::memcpy(chunk.data(), r.row(first), count * r.width * sizeof(T));
    f(first, count, static_cast<const T*>(chunk.data()));
  }
}

/// Runs f(i, row) for every row of r, `row` a private copy of row i (each_private_chunk); errors
/// as each_row.
template <typename T, typename F>
void each_private_row(const Rows<T>& r, const char* what, F&& f) {
  each_private_chunk(r, [&](std::size_t first, std::size_t count, const T* rows) {
    for (std::size_t k = 0; k < count; ++k) {
      try {
        f(first + k, rows + k * r.width);
      } catch (const Error& e) {
        throw row_error(r.single, what, first + k, e);
      }
    }
  });
}

template <typename T>
Quaternion<T> quat_at(const T* p) {
  return Quaternion<T>(p[0], p[1], p[2], p[3]);
}
template <typename T>
void put(T* out, const Quaternion<T>& q) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
template <typename T>
void put(T* out, const Vector3<T>& v) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
template <typename T>
void put(T* out, const Matrix3<T>& m) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[3 * i + j] = m(i, j);
  }
}
Vector3<double> vec_at(const double* p) { return {p[0], p[1], p[2]}; }

bool is_float32(const py::object& obj) {
  return py::isinstance<py::array>(obj) && py::array(obj.cast<py::array>()).dtype().is(py::dtype::of<float>());
}

EulerFrame euler_frame(const std::string& frame) {
  if (frame == "intrinsic") return EulerFrame::intrinsic;
  if (frame == "extrinsic") return EulerFrame::extrinsic;
  throw py::value_error("Euler frame must be 'intrinsic' or 'extrinsic', got '" + frame + "'.");
}

so3::Perturbation perturbation(const std::string& form) {
  if (form == "left") return so3::Perturbation::left;
  if (form == "right") return so3::Perturbation::right;
  throw py::value_error("perturbation form must be 'left' or 'right', got '" + form + "'.");
}

// ---------------------------------------------------------------- representations

template <typename T>
py::array checked_quaternions(const py::object& q_in, double tol) {
  const Rows<T> q = rows<T>(q_in, 4, "q_wxyz");
  auto out = CArray<T>(shape_for(q.n, q.single, {4}));
  T* o = out.mutable_data();
  each_private_row(q, "quaternion", [&](std::size_t i, const T* row) {
    const Quaternion<T> x = quat_at(row);
    check_unit_quaternion(x, static_cast<T>(tol));
    put(o + 4 * i, x.normalized());
  });
  return std::move(out);
}

template <typename T>
py::array matrices_of(const py::object& q_in) {
  const Rows<T> q = rows<T>(q_in, 4, "q_wxyz");
  auto out = CArray<T>(shape_for(q.n, q.single, {3, 3}));
  T* o = out.mutable_data();
  const GilRelease release(q.n);
  matrices_from_quaternions(q.array.data(), o, q.n);  // the batch kernel: ^A_B M of each ^A_B q
  return std::move(out);
}

py::array quaternions_of_matrices(const py::object& m_in, double tol) {
  const MatrixStack stack = matrix_stack(m_in);
  const Rows<double> matrices{stack.array, stack.n, stack.single, 9};
  auto out = CArray<double>(shape_for(matrices.n, matrices.single, {4}));
  double* o = out.mutable_data();
  each_private_row(matrices, "matrix", [&](std::size_t i, const double* p) {
    Matrix3<double> m;
    m << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8];
    put(o + 4 * i, quaternion_from_matrix(m, tol));  // orthonormal within tol and det +1, or throws
  });
  return std::move(out);
}

template <typename T>
py::array quaternions_of_euler(const py::object& angles_in, const std::string& seq, const std::string& frame) {
  const EulerSequence sequence = EulerSequence::parse(seq);
  const EulerFrame f = euler_frame(frame);
  const Rows<T> a = rows<T>(angles_in, 3, "angles");
  auto out = CArray<T>(shape_for(a.n, a.single, {4}));
  T* o = out.mutable_data();
  each_private_chunk(a, [&](std::size_t first, std::size_t count, const T* angles) {
    require_finite_rows(angles, count, 3, "`angles`", first);
    quaternions_from_euler(angles, o + 4 * first, count, sequence, f);
  });
  return std::move(out);
}

template <typename T>
py::tuple euler_of(const py::object& q_in, const std::string& seq, const std::string& frame, double lock_tolerance) {
  const EulerSequence sequence = EulerSequence::parse(seq);
  const EulerFrame f = euler_frame(frame);
  const Rows<T> q = rows<T>(q_in, 4, "q_wxyz");
  auto out = CArray<T>(shape_for(q.n, q.single, {3}));
  py::array_t<bool> lock(shape_for(q.n, q.single, {}));
  T* o = out.mutable_data();
  bool* l = lock.mutable_data();
  {
    const GilRelease release(q.n);
    euler_from_quaternions(q.array.data(), o, q.n, sequence, f, l, static_cast<T>(lock_tolerance));
  }
  return py::make_tuple(out, lock);
}

/// Three-vector representations both ways (rotation vector, MRP, Gibbs).
template <typename F>
py::array from_three(const py::object& v_in, const char* what, F&& f) {
  const Rows<double> v = rows<double>(v_in, 3, what);
  const std::string name = std::string("`") + what + "`";
  auto out = CArray<double>(shape_for(v.n, v.single, {4}));
  double* o = out.mutable_data();
  each_private_row(v, what, [&](std::size_t i, const double* row) {
    require_finite_rows(row, 1, 3, name.c_str(), i);  // (so3::exp checks nothing)
    put(o + 4 * i, f(vec_at(row)));
  });
  return std::move(out);
}
template <typename F>
py::array to_three(const py::object& q_in, F&& f) {
  const Rows<double> q = rows<double>(q_in, 4, "q_wxyz");
  auto out = CArray<double>(shape_for(q.n, q.single, {3}));
  double* o = out.mutable_data();
  each_row(q.n, q.single, "quaternion", [&](std::size_t i) { put(o + 3 * i, f(quat_at(q.row(i)))); });
  return std::move(out);
}

py::array quaternions_of_axis_angle(const py::object& axis_in, const py::object& angle_in, double tol) {
  const Rows<double> axis = rows<double>(axis_in, 3, "axis", Memory::own);
  auto angle = CArray<double>::ensure(angle_in);
  if (!angle) throw py::value_error("Expected `angle` to be an array of numbers.");
  if (angle.ndim() > 1) {
    throw py::value_error("Expected `angle` to be a number or a 1-D array, got shape " + shape_text(angle) + ".");
  }
  angle = private_copy(std::move(angle));
  const Pairing pairing = pair_rows("from_axis_angle", axis.vectors("axis", "axes"),
                                 vectors_of(static_cast<std::size_t>(angle.size()), shape_text(angle), "angle", "angles"));
  const bool single = axis.single && angle.ndim() == 0;
  auto out = CArray<double>(shape_for(pairing.n, single, {4}));
  double* o = out.mutable_data();
  each_row(pairing.n, single, "rotation", [&](std::size_t i) {
    put(o + 4 * i, quaternion_from_axis_angle(vec_at(axis.row(pairing.first(i))), angle.data()[pairing.second(i)], tol));
  });
  return std::move(out);
}

py::tuple axis_angle_of(const py::object& q_in) {
  const Rows<double> q = rows<double>(q_in, 4, "q_wxyz");
  auto axis = CArray<double>(shape_for(q.n, q.single, {3}));
  auto angle = CArray<double>(shape_for(q.n, q.single, {}));
  double* ax = axis.mutable_data();
  double* an = angle.mutable_data();
  each_row(q.n, q.single, "quaternion", [&](std::size_t i) {
    const AxisAngle<double> aa = axis_angle_from_quaternion(quat_at(q.row(i)));
    put(ax + 3 * i, aa.axis);
    an[i] = aa.angle;
  });
  return py::make_tuple(axis, angle);
}

/// The quaternion conventions by name (the tool's --convention): frame = ^A_B q scalar first,
/// eigen = the active quaternion scalar first, scipy and ros = active scalar last, jpl = JPL.
enum class Convention { frame, eigen, scipy, jpl };

Convention convention_named(const std::string& name) {
  if (name == "frame") return Convention::frame;
  if (name == "eigen") return Convention::eigen;
  if (name == "scipy" || name == "ros") return Convention::scipy;
  if (name == "jpl") return Convention::jpl;
  throw py::value_error("convention must be one of frame, eigen, scipy, ros, jpl; got '" + name + "'.");
}

/// From quatframe's frame quaternion ^A_B q (w, x, y, z) to a convention's four numbers.
py::array to_convention(const py::object& q_in, const std::string& name) {
  const Convention convention = convention_named(name);
  const Rows<double> q = rows<double>(q_in, 4, "q_wxyz");
  auto out = CArray<double>(shape_for(q.n, q.single, {4}));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < q.n; ++i) {
    const Quaternion<double> x = quat_at(q.row(i));
    const Vector4<double> v = convention == Convention::frame   ? x.wxyz()
                              : convention == Convention::eigen ? active_from_frame(x).wxyz()
                              : convention == Convention::scipy ? to_scipy_quat(x)
                                                                : to_jpl(x);
    Eigen::Map<Vector4<double>>(o + 4 * i) = v;
  }
  return std::move(out);
}

/// From a convention's four numbers to quatframe's frame quaternion ^A_B q (w, x, y, z).
py::array from_convention(const py::object& v_in, const std::string& name) {
  const Convention convention = convention_named(name);
  const Rows<double> v = rows<double>(v_in, 4, "quaternion");
  auto out = CArray<double>(shape_for(v.n, v.single, {4}));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < v.n; ++i) {
    const Vector4<double> x = Eigen::Map<const Vector4<double>>(v.row(i));
    const Quaternion<double> q = convention == Convention::frame   ? Quaternion<double>::from_wxyz(x)
                                 : convention == Convention::eigen ? frame_from_active(Quaternion<double>::from_wxyz(x))
                                 : convention == Convention::scipy ? from_scipy_quat(x)
                                                                   : from_jpl(x);
    put(o + 4 * i, q);
  }
  return std::move(out);
}

// ---------------------------------------------------------------- operations

/// a ⊗ b per row, with a single row of either side broadcast.
template <typename T>
py::array compose_of(const py::object& a_in, const py::object& b_in) {
  const Rows<T> a = rows<T>(a_in, 4, "a_wxyz");
  const Rows<T> b = rows<T>(b_in, 4, "b_wxyz");
  const Pairing p = pair_rows("compose", a.rotations(), b.rotations());
  const std::size_t n = p.n;
  auto out = CArray<T>(shape_for(n, a.single && b.single, {4}));
  T* o = out.mutable_data();
  const GilRelease release(n);
  if (a.n == b.n) {
    compose_rotations(a.array.data(), b.array.data(), o, n);  // the batch kernel
  } else {
    for (std::size_t i = 0; i < n; ++i) put(o + 4 * i, quat_at(a.row(p.first(i))) * quat_at(b.row(p.second(i))));
  }
  return std::move(out);
}

/// q ⊗ (0, v) ⊗ q* per row: one rotation and many vectors goes to the batch kernel.
template <typename T>
py::array transform_of(const py::object& q_in, const py::object& v_in) {
  const Rows<T> q = rows<T>(q_in, 4, "q_wxyz");
  const Rows<T> v = rows<T>(v_in, 3, "vectors");
  const Pairing p = pair_rows("apply", q.rotations(), v.vectors());
  const std::size_t n = p.n;
  auto out = CArray<T>(shape_for(n, q.single && v.single, {3}));
  T* o = out.mutable_data();
  const GilRelease release(n);
  if (v.n == 1 && n != 1) {  // one vector, many rotations
    const std::array<T, 3> x{v.row(0)[0], v.row(0)[1], v.row(0)[2]};
    require_finite_rows(x.data(), 1, 3, "`vectors`", 0);
    const Vector3<T> one(x[0], x[1], x[2]);
    for (std::size_t i = 0; i < n; ++i) put(o + 3 * i, transform(quat_at(q.row(i)), one));
    return std::move(out);
  }
  // The kernels read the caller's vectors a block at a time and write the block's results, still
  // in cache, which are then checked (require_finite_results): what is checked is what was used,
  // with no copy of the input and one read of it from memory.
  constexpr std::size_t kBlock = 2048;  // vectors: 48 KiB (double) in and out, in L2
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    if (q.n == 1) {
      transform_vectors(quat_at(q.row(0)), v.row(first), o + 3 * first, count);  // through M(q)
    } else {
      transform_vectors(q.row(first), v.row(first), o + 3 * first, count);  // q[i] ⊗ v[i] ⊗ q[i]*
    }
    require_finite_results(o + 3 * first, v.row(first), count, "`vectors`", first);
  }
  return std::move(out);
}

py::array slerp_of(const py::object& q0_in, const py::object& q1_in, const py::object& s_in) {
  const Rows<double> q0 = rows<double>(q0_in, 4, "q0_wxyz");
  const Rows<double> q1 = rows<double>(q1_in, 4, "q1_wxyz");
  auto s = CArray<double>::ensure(s_in);
  if (!s || s.ndim() > 1) throw py::value_error("Expected `fractions` to be a number or a 1-D array of numbers.");
  s = private_copy(std::move(s));
  if (!q0.single || !q1.single) throw py::value_error("Expected one rotation at each end, shape (4,).");
  const auto n = static_cast<std::size_t>(s.size());
  auto out = CArray<double>(shape_for(n, s.ndim() == 0, {4}));
  double* o = out.mutable_data();
  const Quaternion<double> a = quat_at(q0.row(0));
  const Quaternion<double> b = quat_at(q1.row(0));
  each_row(n, s.ndim() == 0, "fraction", [&](std::size_t i) { put(o + 4 * i, slerp(a, b, s.data()[i])); });
  return std::move(out);
}

std::vector<Quaternion<double>> quaternion_list(const Rows<double>& q) {
  std::vector<Quaternion<double>> out(q.n);
  for (std::size_t i = 0; i < q.n; ++i) out[i] = quat_at(q.row(i));
  return out;
}
std::vector<double> weight_list(const py::object& w_in, std::size_t n) {
  if (w_in.is_none()) return {};
  const auto w = CArray<double>::ensure(w_in);
  if (!w || w.ndim() != 1 || static_cast<std::size_t>(w.shape(0)) != n) {
    throw py::value_error("Expected `weights` to be a 1-D array of " + std::to_string(n) + " numbers.");
  }
  return {w.data(), w.data() + n};
}

py::array mean_of(const py::object& q_in, const py::object& w_in, bool geodesic) {
  const Rows<double> q = rows<double>(q_in, 4, "q_wxyz");
  const auto qs = quaternion_list(q);
  const auto w = weight_list(w_in, q.n);
  Quaternion<double> m;
  {
    const GilRelease release(q.n);
    m = geodesic ? geodesic_mean(qs, w).mean : chordal_mean(qs, w);
  }
  auto out = CArray<double>(std::vector<py::ssize_t>{4});
  put(out.mutable_data(), m);
  return std::move(out);
}

py::tuple align_of(const py::object& a_in, const py::object& b_in, const py::object& w_in) {
  const Rows<double> a = rows<double>(a_in, 3, "a_in_A");
  const Rows<double> b = rows<double>(b_in, 3, "b_in_B");
  std::vector<Vector3<double>> va(a.n);
  std::vector<Vector3<double>> vb(b.n);
  for (std::size_t i = 0; i < a.n; ++i) va[i] = vec_at(a.row(i));
  for (std::size_t i = 0; i < b.n; ++i) vb[i] = vec_at(b.row(i));
  const auto fit = align_directions(va, vb, weight_list(w_in, a.n));
  auto q = CArray<double>(std::vector<py::ssize_t>{4});
  put(q.mutable_data(), fit.rotation);
  py::object covariance = py::none();
  if (fit.covariance) {
    auto c = CArray<double>(std::vector<py::ssize_t>{3, 3});
    put(c.mutable_data(), *fit.covariance);
    covariance = std::move(c);
  }
  return py::make_tuple(q, fit.rssd, fit.unique, covariance);
}

py::tuple relative_of(const py::object& g_from_a, const py::object& g_from_b) {
  const Rows<double> a = rows<double>(g_from_a, 4, "G_from_A");
  const Rows<double> b = rows<double>(g_from_b, 4, "G_from_B");
  if (!a.single || !b.single) throw py::value_error("Expected one attitude on each side, shape (4,).");
  const RelativeRotation<double> r = relative_rotation(quat_at(a.row(0)), quat_at(b.row(0)));
  auto in_g = CArray<double>(std::vector<py::ssize_t>{3});
  auto in_a = CArray<double>(std::vector<py::ssize_t>{3});
  put(in_g.mutable_data(), r.axis_in_global);
  put(in_a.mutable_data(), r.axis_in_first);
  return py::make_tuple(r.angle, in_g, in_a);
}

// ---------------------------------------------------------------- SO(3) calculus

template <typename F>
py::array vector_to_matrix(const py::object& v_in, F&& f) {
  const Rows<double> v = rows<double>(v_in, 3, "phi");
  auto out = CArray<double>(shape_for(v.n, v.single, {3, 3}));
  double* o = out.mutable_data();
  each_private_row(v, "vector", [&](std::size_t i, const double* row) {
    require_finite_rows(row, 1, 3, "`phi`", i);
    put(o + 9 * i, f(vec_at(row)));
    if (!all_finite(o + 9 * i, 9)) {  // the Jacobians square |φ|: beyond ~1e154 they overflow
      throw Error(ErrorCode::non_finite, "the matrix of this `phi` overflows (|phi| too large)");
    }
  });
  return std::move(out);
}

py::array plus_of(const py::object& x_in, const py::object& phi_in, const std::string& form) {
  const so3::Perturbation p = perturbation(form);
  const Rows<double> x = rows<double>(x_in, 4, "x_wxyz");
  const Rows<double> phi = rows<double>(phi_in, 3, "phi", Memory::own);
  const Pairing pairing = pair_rows("plus", x.rotations(), phi.vectors("tangent", "tangents"));
  require_finite_rows(phi.array.data(), phi.n, 3, "`phi`");
  auto out = CArray<double>(shape_for(pairing.n, x.single && phi.single, {4}));
  double* o = out.mutable_data();
  each_row(pairing.n, x.single && phi.single, "rotation", [&](std::size_t i) {
    put(o + 4 * i, so3::plus(quat_at(x.row(pairing.first(i))), vec_at(phi.row(pairing.second(i))), p));
  });
  return std::move(out);
}

py::array minus_of(const py::object& y_in, const py::object& x_in, const std::string& form) {
  const so3::Perturbation p = perturbation(form);
  const Rows<double> y = rows<double>(y_in, 4, "y_wxyz");
  const Rows<double> x = rows<double>(x_in, 4, "x_wxyz");
  const Pairing pairing = pair_rows("minus", y.rotations(), x.rotations());
  auto out = CArray<double>(shape_for(pairing.n, x.single && y.single, {3}));
  double* o = out.mutable_data();
  each_row(pairing.n, x.single && y.single, "rotation", [&](std::size_t i) {
    put(o + 3 * i, so3::minus(quat_at(y.row(pairing.first(i))), quat_at(x.row(pairing.second(i))), p));
  });
  return std::move(out);
}

// ---------------------------------------------------------------- spline and frame graph

class Spline {
 public:
  Spline(const py::object& times_in, const py::object& keys_in) : spline_(make(times_in, keys_in)) {}

  template <typename F>
  py::array evaluate(const py::object& t_in, std::size_t width, F&& f) const {
    const auto t = CArray<double>::ensure(t_in);
    if (!t || t.ndim() > 1) throw py::value_error("Expected `times` to be a number or a 1-D array of numbers.");
    const auto n = static_cast<std::size_t>(t.size());
    auto out = CArray<double>(shape_for(n, t.ndim() == 0, {static_cast<py::ssize_t>(width)}));
    double* o = out.mutable_data();
    each_row(n, t.ndim() == 0, "time", [&](std::size_t i) {
      const double time = t.data()[i];
      f(time, o + width * i);
      // Far outside the keys (extrapolated) or at an infinite time, the spline is not a number.
      if (!all_finite(o + width * i, width)) {
        throw Error(ErrorCode::non_finite, "the spline at time " + std::to_string(time) +
                                               " is not finite (a time too far outside the keys, or not a number)");
      }
    });
    return std::move(out);
  }
  [[nodiscard]] const QuaternionSpline<double>& get() const { return spline_; }

 private:
  static QuaternionSpline<double> make(const py::object& times_in, const py::object& keys_in) {
    const auto t = CArray<double>::ensure(times_in);
    if (!t || t.ndim() != 1) throw py::value_error("Expected `times` to be a 1-D array of numbers.");
    const Rows<double> k = rows<double>(keys_in, 4, "keys_wxyz");
    return QuaternionSpline<double>(std::vector<double>(t.data(), t.data() + t.size()), quaternion_list(k));
  }
  QuaternionSpline<double> spline_;
};

using Graph = BasicFrameGraph<double>;

RigidTransform<double> rigid(const py::object& q_in, const py::object& origin_in) {
  const Rows<double> q = rows<double>(q_in, 4, "q_wxyz");
  const Rows<double> t = rows<double>(origin_in, 3, "origin");
  if (!q.single || !t.single) throw py::value_error("Expected one rotation (4,) and one origin (3,).");
  RigidTransform<double> r;
  r.rotation = quat_at(q.row(0));
  r.translation = vec_at(t.row(0));
  return r;
}

py::tuple rigid_tuple(const RigidTransform<double>& t) {
  auto q = CArray<double>(std::vector<py::ssize_t>{4});
  auto o = CArray<double>(std::vector<py::ssize_t>{3});
  put(q.mutable_data(), t.rotation);
  put(o.mutable_data(), t.translation);
  return py::make_tuple(q, o);
}

}  // namespace

void bind_native(py::module_& m) {
  // Representations. "frame" is 'intrinsic' or 'extrinsic'; quaternions are ^A_B q, (w, x, y, z).
  m.def(
      "checked_quaternions",
      [](const py::object& q, double tol) {
        return is_float32(q) ? checked_quaternions<float>(q, tol) : checked_quaternions<double>(q, tol);
      },
      py::arg("q_wxyz"), py::arg("tolerance"));
  m.def(
      "matrices", [](const py::object& q) { return is_float32(q) ? matrices_of<float>(q) : matrices_of<double>(q); },
      py::arg("q_wxyz"));
  m.def("quaternions_from_matrices", &quaternions_of_matrices, py::arg("matrix"), py::arg("tolerance"));
  m.def(
      "quaternions_from_euler",
      [](const py::object& a, const std::string& seq, const std::string& frame) {
        return is_float32(a) ? quaternions_of_euler<float>(a, seq, frame) : quaternions_of_euler<double>(a, seq, frame);
      },
      py::arg("angles"), py::arg("seq"), py::arg("frame"));
  m.def(
      "euler",
      [](const py::object& q, const std::string& seq, const std::string& frame, double lock_tolerance) {
        return is_float32(q) ? euler_of<float>(q, seq, frame, lock_tolerance)
                             : euler_of<double>(q, seq, frame, lock_tolerance);
      },
      py::arg("q_wxyz"), py::arg("seq"), py::arg("frame"), py::arg("lock_tolerance"));
  m.def(
      "quaternions_from_rotvec",
      [](const py::object& v) {
        return from_three(v, "rotvec", [](const Vector3<double>& r) { return quaternion_from_rotation_vector(r); });
      },
      py::arg("rotvec"));
  m.def(
      "rotvec",
      [](const py::object& q) {
        return to_three(q, [](const Quaternion<double>& x) { return rotation_vector_from_quaternion(x); });
      },
      py::arg("q_wxyz"));
  m.def(
      "quaternions_from_mrp",
      [](const py::object& v) {
        return from_three(v, "mrp", [](const Vector3<double>& p) { return quaternion_from_mrp(p); });
      },
      py::arg("mrp"));
  m.def(
      "mrp",
      [](const py::object& q) {
        return to_three(q, [](const Quaternion<double>& x) { return mrp_from_quaternion(x); });
      },
      py::arg("q_wxyz"));
  m.def(
      "quaternions_from_gibbs",
      [](const py::object& v) {
        return from_three(v, "gibbs", [](const Vector3<double>& g) { return quaternion_from_gibbs(g); });
      },
      py::arg("gibbs"));
  m.def(
      "gibbs",
      [](const py::object& q) {
        return to_three(q, [](const Quaternion<double>& x) { return gibbs_from_quaternion(x); });
      },
      py::arg("q_wxyz"));
  m.def("quaternions_from_axis_angle", &quaternions_of_axis_angle, py::arg("axis"), py::arg("angle"),
        py::arg("tolerance"));
  m.def("axis_angle", &axis_angle_of, py::arg("q_wxyz"));
  m.def("to_convention", &to_convention, py::arg("q_wxyz"), py::arg("convention"));
  m.def("from_convention", &from_convention, py::arg("quaternion"), py::arg("convention"));

  // Operations.
  m.def(
      "compose",
      [](const py::object& a, const py::object& b) {
        return is_float32(a) && is_float32(b) ? compose_of<float>(a, b) : compose_of<double>(a, b);
      },
      py::arg("a_wxyz"), py::arg("b_wxyz"));
  m.def(
      "transform",
      [](const py::object& q, const py::object& v) {
        return is_float32(q) && is_float32(v) ? transform_of<float>(q, v) : transform_of<double>(q, v);
      },
      py::arg("q_wxyz"), py::arg("vectors"));
  m.def("slerp", &slerp_of, py::arg("q0_wxyz"), py::arg("q1_wxyz"), py::arg("fractions"));
  m.def("mean", &mean_of, py::arg("q_wxyz"), py::arg("weights"), py::arg("geodesic"));
  m.def("align", &align_of, py::arg("a_in_A"), py::arg("b_in_B"), py::arg("weights"));
  m.def("relative_rotation", &relative_of, py::arg("G_from_A"), py::arg("G_from_B"));
  m.def(
      "angular_distance",
      [](const py::object& a_in, const py::object& b_in) {
        const Rows<double> a = rows<double>(a_in, 4, "a_wxyz");
        const Rows<double> b = rows<double>(b_in, 4, "b_wxyz");
        const Pairing p = pair_rows("angle_to", a.rotations(), b.rotations());
        auto out = CArray<double>(shape_for(p.n, a.single && b.single, {}));
        for (std::size_t i = 0; i < p.n; ++i) {
          out.mutable_data()[i] = angular_distance(quat_at(a.row(p.first(i))), quat_at(b.row(p.second(i))));
        }
        return out;
      },
      py::arg("a_wxyz"), py::arg("b_wxyz"));
  m.def(
      "random_rotations",
      [](std::size_t n, std::uint64_t seed) {
        std::mt19937_64 generator(seed);
        auto out = CArray<double>(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), 4});
        for (std::size_t i = 0; i < n; ++i) put(out.mutable_data() + 4 * i, random_rotation<double>(generator));
        return out;
      },
      py::arg("n"), py::arg("seed"));

  // SO(3) calculus, the left/right forms of so3.hpp.
  m.def(
      "so3_exp",
      [](const py::object& v) { return from_three(v, "phi", [](const Vector3<double>& p) { return so3::exp(p); }); },
      py::arg("phi"));
  m.def(
      "so3_log",
      [](const py::object& q) { return to_three(q, [](const Quaternion<double>& x) { return so3::log(x); }); },
      py::arg("q_wxyz"));
  m.def(
      "hat",
      [](const py::object& v) { return vector_to_matrix(v, [](const Vector3<double>& p) { return so3::hat(p); }); },
      py::arg("v"));
  m.def(
      "left_jacobian",
      [](const py::object& v) {
        return vector_to_matrix(v, [](const Vector3<double>& p) { return so3::left_jacobian(p); });
      },
      py::arg("phi"));
  m.def(
      "right_jacobian",
      [](const py::object& v) {
        return vector_to_matrix(v, [](const Vector3<double>& p) { return so3::right_jacobian(p); });
      },
      py::arg("phi"));
  m.def(
      "left_jacobian_inverse",
      [](const py::object& v) {
        return vector_to_matrix(v, [](const Vector3<double>& p) { return so3::left_jacobian_inverse(p); });
      },
      py::arg("phi"));
  m.def(
      "right_jacobian_inverse",
      [](const py::object& v) {
        return vector_to_matrix(v, [](const Vector3<double>& p) { return so3::right_jacobian_inverse(p); });
      },
      py::arg("phi"));
  m.def("plus", &plus_of, py::arg("x_wxyz"), py::arg("phi"), py::arg("form"));
  m.def("minus", &minus_of, py::arg("y_wxyz"), py::arg("x_wxyz"), py::arg("form"));

  py::class_<Spline>(m, "Spline")
      .def(py::init<const py::object&, const py::object&>(), py::arg("times"), py::arg("keys_wxyz"))
      .def_property_readonly("start_time", [](const Spline& s) { return s.get().start_time(); })
      .def_property_readonly("end_time", [](const Spline& s) { return s.get().end_time(); })
      .def(
          "rotation",
          [](const Spline& s, const py::object& t, bool extrapolate) {
            const Extrapolation e = extrapolate ? Extrapolation::allow : Extrapolation::refuse;
            return s.evaluate(t, 4, [&s, e](double x, double* o) { put(o, s.get().rotation(x, e)); });
          },
          py::arg("times"), py::arg("extrapolate") = false)
      .def(
          "angular_velocity",
          [](const Spline& s, const py::object& t, bool extrapolate) {
            const Extrapolation e = extrapolate ? Extrapolation::allow : Extrapolation::refuse;
            return s.evaluate(t, 3, [&s, e](double x, double* o) { put(o, s.get().angular_velocity(x, e)); });
          },
          py::arg("times"), py::arg("extrapolate") = false)
      .def(
          "angular_acceleration",
          [](const Spline& s, const py::object& t, bool extrapolate) {
            const Extrapolation e = extrapolate ? Extrapolation::allow : Extrapolation::refuse;
            return s.evaluate(t, 3, [&s, e](double x, double* o) { put(o, s.get().angular_acceleration(x, e)); });
          },
          py::arg("times"), py::arg("extrapolate") = false);

  // The frame graph: each edge is the pose of a frame in its parent (parent_from_frame).
  py::class_<Graph>(m, "FrameGraph")
      .def(py::init<>())
      .def("add_root", &Graph::add_root, py::arg("name"))
      .def(
          "add_frame",
          [](Graph& g, const std::string& name, const std::string& parent, const py::object& q,
             const py::object& origin) { g.add_frame(name, parent, rigid(q, origin)); },
          py::arg("name"), py::arg("parent"), py::arg("q_wxyz"), py::arg("origin"))
      .def("add_moving_frame", &Graph::add_moving_frame, py::arg("name"), py::arg("parent"), py::arg("window"))
      .def(
          "add_sample",
          [](Graph& g, const std::string& name, double time, const py::object& q, const py::object& origin) {
            g.add_sample(name, time, rigid(q, origin));
          },
          py::arg("name"), py::arg("time"), py::arg("q_wxyz"), py::arg("origin"))
      .def("contains", &Graph::contains, py::arg("name"))
      .def("parent", &Graph::parent, py::arg("name"))
      .def("frames",
           [](const Graph& g) {
             py::list out;
             for (const FrameInfo& f : g.frames()) out.append(py::make_tuple(f.name, f.parent, f.moving, f.depth));
             return out;
           })
      .def("time_range", &Graph::time_range, py::arg("name"))
      .def(
          "lookup",
          [](const Graph& g, const std::string& target, const std::string& source, const py::object& time,
             bool extrapolate) {
            if (time.is_none()) return rigid_tuple(g.lookup(target, source));
            return rigid_tuple(g.lookup(target, source, time.cast<double>(),
                                        extrapolate ? Extrapolation::allow : Extrapolation::refuse));
          },
          py::arg("target"), py::arg("source"), py::arg("time") = py::none(), py::arg("extrapolate") = false);
  m.def(
      "load_frames", [](const std::string& path) { return load_frames_file<double>(path); }, py::arg("path"));
  m.def(
      "parse_frames", [](const std::string& text) { return parse_frames<double>(text); }, py::arg("text"));
}

}  // namespace quatframe::python
