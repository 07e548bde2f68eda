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

// The most bytes a vectorised call returns (1 GiB of float64): a larger x is refused before
// anything is allocated for it or its results.
inline constexpr double kMaxResultBytes = double(1u << 30);

// Throws ndr::InputError (ndrender.InputError, a ValueError) naming `name`, the size and the
// limit, when `samples` results of `values_per_sample` numbers each exceed kMaxResultBytes.
void check_result_size(double samples, double values_per_sample, const char* name);

// x's numbers, after check_result_size(x's size, values_per_sample, name) (an array's size is
// checked before it is copied). Throws pybind11::type_error naming `name` if x is not a real
// number or an array of them.
Samples samples_of(const pybind11::handle& x, const char* name, double values_per_sample);

// True for a Python float or int (numpy's float64 is a float), the fast path of a scalar call.
bool is_plain_number(const pybind11::handle& x);

// f(x) for each sample (each a rows × cols matrix), as one array of shape samples.shape +
// (rows, cols), written in place; a single matrix for a scalar sample.
pybind11::object matrices_at(const Samples& samples, Eigen::Index rows, Eigen::Index cols,
                             const std::function<Eigen::MatrixXd(double)>& f);

}  // namespace ndr::python
