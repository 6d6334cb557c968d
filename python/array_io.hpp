#pragma once
/// The numpy boundary of the extension module: Eigen vectors out as new numpy arrays, numpy (or
/// any array-like) in as checked Eigen values. Every shape or type problem is a
/// std::invalid_argument naming `what` and the shape received, which pybind11 turns into a Python
/// ValueError (never a crash).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <string>

namespace swarm::python {

namespace py = pybind11;

/// A new float32 / float64 numpy array (shape (n,)) holding v.
py::array_t<float> ToNumpy(const Eigen::Ref<const Eigen::VectorXf>& v);
py::array_t<double> ToNumpy(const Eigen::Ref<const Eigen::VectorXd>& v);
/// A new float64 numpy array of shape (rows, cols) holding m.
py::array_t<double> MatrixToNumpy(const Eigen::Ref<const Eigen::MatrixXd>& m);

/// `value` as a vector of `size` finite doubles: a 1-D array-like of that length (a scalar when
/// size is 1). Throws std::invalid_argument naming `what` otherwise.
Eigen::VectorXd VectorFrom(const py::handle& value, int size, const std::string& what);
/// As VectorFrom for any length (>= 1).
Eigen::VectorXd AnyVectorFrom(const py::handle& value, const std::string& what);
/// `value` as a (rows, cols) matrix of finite doubles; rows == -1 accepts any number of rows.
Eigen::MatrixXd MatrixFrom(const py::handle& value, int rows, int cols, const std::string& what);

/// `value` as an integer (a Python int, a numpy integer or a 0-d integer array; not a float or a
/// bool). Throws std::invalid_argument naming `what` otherwise.
long long IntegerFrom(const py::handle& value, const std::string& what);
/// True when `value` is integer-like in IntegerFrom's sense.
bool IsInteger(const py::handle& value);

/// "(2, 3)"-style text of an array-like's shape, "scalar" for one without shape.
std::string ShapeText(const py::handle& value);

}  // namespace swarm::python
