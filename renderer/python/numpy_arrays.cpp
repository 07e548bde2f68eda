#include "numpy_arrays.h"

#include <pybind11/eigen.h>

#include <string>

namespace ndr::python {

namespace py = pybind11;

bool is_plain_number(const py::handle& x) {
  return (PyFloat_Check(x.ptr()) || PyLong_Check(x.ptr())) && !PyBool_Check(x.ptr());
}

Samples samples_of(const py::handle& x, const char* name) {
  Samples s;
  if (is_plain_number(x)) {
    s.values.push_back(x.cast<double>());
    return s;
  }
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Array a = Array::ensure(x);
  const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  if (!a || PyBool_Check(x.ptr()) || py::isinstance(x, numpy_bool)) {
    throw py::type_error(std::string(name) + ": " + std::string(py::str(py::type::of(x))) +
                         " is not a number; expected a real number or an array of them");
  }
  s.scalar = a.ndim() == 0;
  s.shape.assign(a.shape(), a.shape() + a.ndim());
  s.values.assign(a.data(), a.data() + a.size());
  return s;
}

py::array_t<double> stack_matrices(const std::vector<Eigen::MatrixXd>& matrices,
                                   std::vector<py::ssize_t> shape) {
  const Eigen::Index rows = matrices.empty() ? 0 : matrices.front().rows();
  const Eigen::Index cols = matrices.empty() ? 0 : matrices.front().cols();
  shape.push_back(rows);
  shape.push_back(cols);
  py::array_t<double> out(shape);
  double* p = out.mutable_data();
  for (const Eigen::MatrixXd& m : matrices) {
    for (Eigen::Index i = 0; i < rows; ++i) {
      for (Eigen::Index j = 0; j < cols; ++j) *p++ = m(i, j);
    }
  }
  return out;
}

py::object matrices_at(const Samples& samples, const std::function<Eigen::MatrixXd(double)>& f) {
  if (samples.scalar) return py::cast(f(samples.values.front()));
  std::vector<Eigen::MatrixXd> results;
  results.reserve(samples.values.size());
  for (double x : samples.values) results.push_back(f(x));
  if (results.empty()) {
    // No sample: the size comes from evaluating at 0, so the empty result still has its shape.
    results.push_back(f(0.0));
    std::vector<py::ssize_t> shape = samples.shape;
    shape.push_back(results.front().rows());
    shape.push_back(results.front().cols());
    return py::array_t<double>(shape);
  }
  return stack_matrices(results, samples.shape);
}

}  // namespace ndr::python
