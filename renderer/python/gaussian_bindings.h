#pragma once
// Gaussians for Python: GaussianInterpolation and interpolate_gaussian (eqs. 16-20 and the other
// methods of math/gaussian_interpolation.h), and bhattacharyya (method.md §5).

#include <pybind11/pybind11.h>

namespace ndr::python {

void bind_gaussians(pybind11::module_& m);

}  // namespace ndr::python
