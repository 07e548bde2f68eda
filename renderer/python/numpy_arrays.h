#pragma once
// numpy in and out of the bindings: an argument that is a number or an array of numbers (the x of
// a power, the t of a spline), and stacks of matrices and vectors as one array.
//
// Vectorised calls follow numpy's convention: an x of shape S gives results of shape S + (n, n)
// (or S + (n,)); a plain number gives one (n, n) matrix.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace ndr::python {

// The numbers of `x` in C order, with its shape (empty for a number or a 0-d array).
struct Samples {
  std::vector<double> values;
  std::vector<pybind11::ssize_t> shape;
  bool scalar = true;
};

// Throws pybind11::type_error naming `name` if x is not a real number or an array of them.
Samples samples_of(const pybind11::handle& x, const char* name);

// True for a Python float or int (numpy's float64 is a float), the fast path of a scalar call.
bool is_plain_number(const pybind11::handle& x);

// f(x) for each sample, as one array of shape samples.shape + (rows, cols); a single matrix for a
// scalar sample. Every f(x) must have the size of the first.
pybind11::object matrices_at(const Samples& samples,
                             const std::function<Eigen::MatrixXd(double)>& f);

// An array of shape `shape` + (m.rows(), m.cols()) filled with `matrices` in C order.
pybind11::array_t<double> stack_matrices(const std::vector<Eigen::MatrixXd>& matrices,
                                         std::vector<pybind11::ssize_t> shape);

}  // namespace ndr::python
