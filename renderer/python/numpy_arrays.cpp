#include "numpy_arrays.h"

#include <ndrender/core/error.h>
#include <ndrender/core/number_text.h>
#include <pybind11/eigen.h>

#include <string>

namespace ndr::python {

namespace py = pybind11;

bool is_plain_number(const py::handle& x) {
  return (PyFloat_Check(x.ptr()) || PyLong_Check(x.ptr())) && !PyBool_Check(x.ptr());
}

void check_result_size(double samples, double values_per_sample, const char* name) {
  const double bytes = samples * values_per_sample * sizeof(double);
  if (bytes <= kMaxResultBytes) return;
  throw InputError(std::string(name) + ": " + format_count(samples) + " samples of " +
                   format_count(values_per_sample) + " numbers each need about " +
                   format_bytes(bytes) + "; the limit is " + format_bytes(kMaxResultBytes) +
                   "; expected fewer samples (or several calls)");
}

Samples samples_of(const py::handle& x, const char* name, double values_per_sample) {
  Samples s;
  if (is_plain_number(x)) {
    s.values.push_back(x.cast<double>());
    return s;
  }
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  // An array's size is known before it is copied (a broadcast view of 10¹² elements holds none).
  if (py::isinstance<py::array>(x) && !py::isinstance(x, numpy_bool))
    check_result_size(static_cast<double>(py::reinterpret_borrow<py::array>(x).size()),
                      values_per_sample, name);
  const Array a = Array::ensure(x);
  if (!a || PyBool_Check(x.ptr()) || py::isinstance(x, numpy_bool)) {
    throw py::type_error(std::string(name) + ": " + std::string(py::str(py::type::of(x))) +
                         " is not a number; expected a real number or an array of them");
  }
  check_result_size(static_cast<double>(a.size()), values_per_sample, name);
  s.scalar = a.ndim() == 0;
  s.shape.assign(a.shape(), a.shape() + a.ndim());
  s.values.assign(a.data(), a.data() + a.size());
  return s;
}

py::object matrices_at(const Samples& samples, Eigen::Index rows, Eigen::Index cols,
                       const std::function<Eigen::MatrixXd(double)>& f) {
  if (samples.scalar) return py::cast(f(samples.values.front()));
  std::vector<py::ssize_t> shape = samples.shape;
  shape.push_back(rows);
  shape.push_back(cols);
  py::array_t<double> out(shape);  // allocated once, at its size; filled in C order
  double* p = out.mutable_data();
  for (const double x : samples.values) {
    const Eigen::MatrixXd m = f(x);
    NDR_DCHECK(m.rows() == rows && m.cols() == cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      for (Eigen::Index j = 0; j < cols; ++j) *p++ = m(i, j);
    }
  }
  return out;
}

}  // namespace ndr::python
