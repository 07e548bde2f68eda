#pragma once
// Rotations for Python: RotationPower (eqs. 1-12, the power of eq. 8), pose_interp (eq. 13),
// RotationSpline, nearest_rotation, check_rotation and rotation_exp; see rotation_bindings.cpp.

#include <pybind11/pybind11.h>

namespace ndr::python {

void bind_rotations(pybind11::module_& m);

}  // namespace ndr::python
