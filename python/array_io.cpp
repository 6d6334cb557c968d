#include "python/array_io.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace swarm::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// value as a C-contiguous float64 array, or an error naming `what` for anything numpy cannot
// read as numbers (strings, None, ragged lists).
DoubleArray AsDoubles(const py::handle& value, const std::string& what) {
  if (value.is_none() || py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value)) {
    throw std::invalid_argument(what + " must be numbers, got " +
                                std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  try {
    return DoubleArray::ensure(value);
  } catch (const py::error_already_set&) {
  }
  throw std::invalid_argument(what + " must be an array of numbers, got " +
                              std::string(py::str(py::repr(value))));
}

void CheckFinite(const double* data, py::ssize_t n, const std::string& what) {
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(data[i])) {
      throw std::invalid_argument(what + " must be finite, entry " + std::to_string(i) + " is " +
                                  std::to_string(data[i]));
    }
  }
}

}  // namespace

py::array_t<float> ToNumpy(const Eigen::Ref<const Eigen::VectorXf>& v) {
  py::array_t<float> out(v.size());
  std::memcpy(out.mutable_data(), v.data(), sizeof(float) * static_cast<std::size_t>(v.size()));
  return out;
}

py::array_t<double> ToNumpy(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> out(v.size());
  std::memcpy(out.mutable_data(), v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
  return out;
}

py::array_t<double> MatrixToNumpy(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  }
  return out;
}

std::string ShapeText(const py::handle& value) {
  if (!py::hasattr(value, "shape") && !py::isinstance<py::sequence>(value)) return "scalar";
  const DoubleArray a = AsDoubles(value, "value");
  if (a.ndim() == 0) return "()";
  std::string text = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) {
    text += std::to_string(a.shape(d)) + (a.ndim() == 1 ? "," : d + 1 < a.ndim() ? ", " : "");
  }
  return text + ")";
}

Eigen::VectorXd AnyVectorFrom(const py::handle& value, const std::string& what) {
  const DoubleArray a = AsDoubles(value, what);
  if (a.ndim() != 1 || a.size() < 1) {
    throw std::invalid_argument(what + " must be a 1-D array, got shape " + ShapeText(value));
  }
  CheckFinite(a.data(), a.size(), what);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
}

Eigen::VectorXd VectorFrom(const py::handle& value, int size, const std::string& what) {
  const DoubleArray a = AsDoubles(value, what);
  const bool scalar_ok = size == 1 && a.ndim() == 0;
  if (!scalar_ok && (a.ndim() != 1 || a.size() != size)) {
    throw std::invalid_argument(what + " must have shape (" + std::to_string(size) +
                                ",), got shape " + ShapeText(value));
  }
  CheckFinite(a.data(), a.size(), what);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), size);
}

Eigen::MatrixXd MatrixFrom(const py::handle& value, int rows, int cols, const std::string& what) {
  const DoubleArray a = AsDoubles(value, what);
  const std::string want =
      "(" + (rows < 0 ? std::string("n") : std::to_string(rows)) + ", " + std::to_string(cols) + ")";
  if (a.ndim() != 2 || a.shape(1) != cols || (rows >= 0 && a.shape(0) != rows)) {
    throw std::invalid_argument(what + " must have shape " + want + ", got shape " +
                                ShapeText(value));
  }
  CheckFinite(a.data(), a.size(), what);
  // numpy is row-major; Eigen's default is column-major.
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
}

bool IsInteger(const py::handle& value) {
  if (PyBool_Check(value.ptr())) return false;
  if (PyLong_Check(value.ptr())) return true;
  if (py::isinstance<py::array>(value)) {
    const py::array a = py::reinterpret_borrow<py::array>(value);
    return a.ndim() == 0 && (a.dtype().kind() == 'i' || a.dtype().kind() == 'u');
  }
  // numpy integer scalars (np.int64(1)) are not ints but have __index__.
  return PyIndex_Check(value.ptr()) != 0 && !PyFloat_Check(value.ptr());
}

long long IntegerFrom(const py::handle& value, const std::string& what) {
  if (!IsInteger(value)) {
    throw std::invalid_argument(what + " must be an integer, got " +
                                std::string(py::str(py::repr(value))));
  }
  return py::int_(py::reinterpret_borrow<py::object>(value)).cast<long long>();
}

}  // namespace swarm::python
